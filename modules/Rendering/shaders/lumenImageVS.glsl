//VTK::System::Dec
// lumen::ImageQuad: the quad of the part of the image that is drawn, in normalized device
// coordinates; its texture coordinates span that part's texture.

in vec4 ndCoordIn;
in vec2 texCoordIn;
out vec2 texCoord;
// The drawn part's lower-left and upper-right corners (x0, y0, x1, y1) in NDC.
uniform vec4 partBounds;

void main()
{
  // The helper's quad spans [-1, 1]²: its corners become the part's.
  gl_Position = vec4(mix(partBounds.xy, partBounds.zw, 0.5 * ndCoordIn.xy + 0.5), 0.0, 1.0);
  texCoord = texCoordIn;
}
