#ifndef lumenSliceMapperInternals_h
#define lumenSliceMapperInternals_h
// Private to lumenSliceMapper's two files (lumenSliceMapper.cxx: the preparation phases;
// lumenSliceDraw.cxx: the OpenGL draw): its resident GPU and CPU state and one frame's.

#include "lumenPreIntegration.h"
#include "lumenSliceGeometry.h"
#include "lumenSliceLabels.h"
#include "lumenSliceMapper.h"
#include "lumenSliceTextures.h"

#include <vtkNew.h>
#include <vtkOpenGLBufferObject.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLVertexArrayObject.h>
#include <vtkTextureObject.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lumen
{
// A texture list and what it was made from.
struct SliceResident
{
  lumen::TextureList Textures;
  std::string Key;
};
}

struct lumenSliceMapper::Internals
{
  // CPU side: the arrays the textures are made from.
  std::vector<float> Lattice;
  std::string LatticeKey;
  std::vector<float> PreClassified;
  std::string PreClassifiedKey;
  lumen::PreIntegrationTable PreIntegrated;

  // GPU side.
  vtkOpenGLRenderWindow* Context = nullptr;
  lumen::SliceResident Bricks, BricksPre;
  lumen::SliceResident Stacks[3], StacksPre[3];
  vtkNew<vtkTextureObject> Table;
  std::string TableKey;
  int TableWidth = 0, TableEntries = 0;
  vtkNew<vtkTextureObject> GradientTable;
  std::string GradientKey;
  int GradientWidth = 0, GradientEntries = 0;
  vtkNew<vtkTextureObject> PreTable;
  std::string PreTableKey;
  lumen::SliceLabels LabelTextures;
  vtkNew<vtkTextureObject> Depth;
  bool DepthCleared = false; // Depth holds 1 everywhere (no geometry was read into it)
  vtkNew<vtkTextureObject> Target;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkOpenGLBufferObject> Vertices;
  vtkNew<vtkOpenGLVertexArrayObject> Layout;
  vtkShaderProgram* LayoutProgram = nullptr;
  std::unique_ptr<vtkOpenGLQuadHelper> ResolveQuad;
  std::map<std::string, std::string> FragmentSources; // by the defines they were made with
  std::vector<float> DepthPixels;

  void ReleaseTextures(vtkWindow* window)
  {
    for (lumen::SliceResident* r :
      { &this->Bricks, &this->BricksPre, &this->Stacks[0], &this->Stacks[1], &this->Stacks[2],
        &this->StacksPre[0], &this->StacksPre[1], &this->StacksPre[2] })
    {
      for (auto& t : r->Textures)
      {
        t->ReleaseGraphicsResources(window);
      }
      r->Textures.clear();
      r->Key.clear();
    }
  }
};

// One frame of Render: what each phase leaves for the next.
struct lumenSliceMapper::Frame
{
  PreparedVolume Volume;
  lumen::BlendMode Blend = lumen::BlendMode::Composite;
  bool Emission = true; // composite or additive
  bool TwoD = false;
  bool Shade = false;
  bool GradientOpacity = false;
  bool Gradient = false; // the textures carry lattice differences
  int Components = 1;
  double Inverse[3][3]; // world to index, the linear part
  double Direction[3], Eye[3];
  std::vector<lumen::SliceBrick> Bricks;
  lumen::SliceStack Stack;
  double Ratio = 1.0; // slab spacing over the unit distance
  std::string Partition;
  lumen::SliceResident* Values = nullptr;
  lumen::SliceResident* Classified = nullptr;
  int TableMode = 0; // 0: uncorrected tables, 1: corrected for the slab
  float TableScale = 0.f;
  int Size[2] = { 0, 0 }, LowerLeft[2] = { 0, 0 };
  float Empty = 0.f; // the target's clear value
};

#endif
