//VTK::System::Dec
// lumen::ImageQuad: a premultiplied RGBA image drawn over the viewport, texel centres on pixel
// centres (nearest when the image has the viewport's size, linear when it is coarser); the
// texture holds the drawn part of the image (lumenImageVS.glsl).

in vec2 texCoord;
uniform sampler2D image;

//VTK::Output::Dec

void main()
{
  gl_FragData[0] = texture(image, texCoord);
}
