//VTK::System::Dec
// lumenSliceMapper: one slice polygon (3D mode: cut from a brick on the CPU; 2D mode: a voxel
// plane of the chosen stack), in world coordinates with its texture coordinates.

in vec3 vertexWC;   // world coordinates (mm)
in vec3 texCoordIn; // texture coordinates of the draw's texture
uniform mat4 worldToClip;
out vec3 texCoord;
out vec3 positionWC;

void main()
{
  texCoord = texCoordIn;
  positionWC = vertexWC;
  gl_Position = worldToClip * vec4(vertexWC, 1.0);
}
