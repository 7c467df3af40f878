// lumenSliceMapper: the shared core's 1D classification table as the fragment shaders read it
// (lumen::Classifier::Position and its linear lookup, entry for entry). Inserted where a shader
// says //LUMEN::Classify.
uniform sampler2D table;    // RGBA32F: colour and opacity
uniform int tableWidth;     // entries per row of `table`
uniform int tableLast;      // index of the last entry
uniform float tableMinimum; // the value of entry 0
uniform float tableScale;   // entries per unit of value

vec4 Entry(int i)
{
  return texelFetch(table, ivec2(i % tableWidth, i / tableWidth), 0);
}

// Colour and opacity at a value, linear between the table's entries.
vec4 Classify(float value)
{
  float x = clamp((value - tableMinimum) * tableScale, 0.0, float(tableLast));
  int i = int(x);
  int j = min(i + 1, tableLast);
  return mix(Entry(i), Entry(j), x - float(i));
}
