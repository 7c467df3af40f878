//VTK::System::Dec
// lumenSliceMapper: the slices' float image, drawn premultiplied over the viewport. Composite
// passes it on; additive clamps it to [0, 1]; maximum/minimum projections classify the extreme
// value; the average projection classifies the sum of values over their count.

in vec2 texCoord;
uniform sampler2D slices;
uniform int resolveMode;      // 0 composite, 1 additive, 2 max/min projection, 3 average
uniform float emptyValue;     // 2: the value of a pixel no slice reached
//LUMEN::Classify

//VTK::Output::Dec

// Premultiplied colour and (uncorrected) opacity at a value.
vec4 Classified(float value)
{
  vec4 entry = Classify(value);
  float alpha = clamp(entry.a, 0.0, 1.0);
  return vec4(entry.rgb * alpha, alpha);
}

void main()
{
  vec4 s = texture(slices, texCoord);
  if (resolveMode == 0)
  {
    gl_FragData[0] = s;
  }
  else if (resolveMode == 1)
  {
    gl_FragData[0] = clamp(s, 0.0, 1.0);
  }
  else if (resolveMode == 2)
  {
    gl_FragData[0] = s.r == emptyValue ? vec4(0.0) : Classified(s.r);
  }
  else
  {
    gl_FragData[0] = s.g > 0.0 ? Classified(s.r / s.g) : vec4(0.0);
  }
}
