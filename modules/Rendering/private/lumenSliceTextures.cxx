#include "lumenSliceTextures.h"

#include "lumenClassifier.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cstdint>
#include <sstream>

namespace
{
void Clamp(vtkTextureObject* t)
{
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->SetWrapR(vtkTextureObject::ClampToEdge);
}

// Float voxels as R/RG/RGB/RGBA32F (VTK's default formats); labels as unsigned integers (R16UI,
// read with texelFetch from a usampler), nearest: integer textures cannot be filtered.
void Prepare(vtkTextureObject* t, const float*)
{
  Clamp(t);
}

void Prepare(vtkTextureObject* t, const std::uint16_t*)
{
  Clamp(t);
  t->SetInternalFormat(GL_R16UI);
  t->SetFormat(GL_RED_INTEGER);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
}

constexpr int TypeOf(const float*)
{
  return VTK_FLOAT;
}

constexpr int TypeOf(const std::uint16_t*)
{
  return VTK_UNSIGNED_SHORT;
}

const char* NameOf(const float*)
{
  return "float";
}

const char* NameOf(const std::uint16_t*)
{
  return "uint16 label";
}

// Rows of 2-byte texels need not be 4-byte aligned.
struct TightRows
{
  explicit TightRows(vtkOpenGLRenderWindow* context)
    : State(context->GetState())
  {
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &this->Saved);
    this->State->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~TightRows() { this->State->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, this->Saved); }
  TightRows(const TightRows&) = delete;
  TightRows& operator=(const TightRows&) = delete;
  vtkOpenGLState* State;
  GLint Saved = 4;
};

template <typename T>
std::string Bricks(vtkOpenGLRenderWindow* context, const T* voxels, int components,
  const int dims[3], const std::vector<lumen::SliceBrick>& bricks, lumen::TextureList& out)
{
  using lumen::SliceBrick;
  TightRows rows(context);
  out.clear();
  std::vector<T> block;
  const size_t c = static_cast<size_t>(components);
  for (const SliceBrick& b : bricks)
  {
    const int w = b.Size(0), h = b.Size(1), d = b.Size(2);
    const T* source = voxels;
    if (bricks.size() > 1)
    {
      block.resize(c * w * h * d);
      for (int k = 0; k < d; ++k)
      {
        for (int j = 0; j < h; ++j)
        {
          const size_t from =
            ((static_cast<size_t>(b.Lo[2] + k) * dims[1] + (b.Lo[1] + j)) * dims[0] + b.Lo[0]) * c;
          std::copy(voxels + from, voxels + from + c * w,
            block.begin() + ((static_cast<size_t>(k) * h + j) * w) * c);
        }
      }
      source = block.data();
    }
    auto texture = vtkSmartPointer<vtkTextureObject>::New();
    texture->SetContext(context);
    Prepare(texture, voxels);
    if (!texture->Create3DFromRaw(w, h, d, components, TypeOf(voxels), const_cast<T*>(source)))
    {
      std::ostringstream message;
      message << "cannot create a " << w << "x" << h << "x" << d << " " << NameOf(voxels)
              << " 3D texture of " << components << " components in this OpenGL context";
      out.clear();
      return message.str();
    }
    out.push_back(texture);
  }
  return {};
}

template <typename T>
std::string Stack(vtkOpenGLRenderWindow* context, const T* voxels, int components,
  const int dims[3], int axis, const std::vector<lumen::SliceBrick>& tiles, lumen::TextureList& out)
{
  using lumen::SliceBrick;
  TightRows rows(context);
  out.clear();
  const int p = axis == 0 ? 1 : 0, q = axis == 2 ? 1 : 2;
  const size_t c = static_cast<size_t>(components);
  const size_t stride[3] = { c, c * dims[0], c * dims[0] * dims[1] };
  for (const SliceBrick& tile : tiles)
  {
    const int w = tile.Size(p), h = tile.Size(q);
    std::vector<T> plane(c * w * h);
    for (int k = 0; k < dims[axis]; ++k)
    {
      for (int j = 0; j < h; ++j)
      {
        for (int i = 0; i < w; ++i)
        {
          const T* from =
            voxels + k * stride[axis] + (tile.Lo[q] + j) * stride[q] + (tile.Lo[p] + i) * stride[p];
          std::copy(from, from + c, plane.begin() + (static_cast<size_t>(j) * w + i) * c);
        }
      }
      auto texture = vtkSmartPointer<vtkTextureObject>::New();
      texture->SetContext(context);
      Prepare(texture, voxels);
      if (!texture->Create2DFromRaw(w, h, components, TypeOf(voxels), plane.data()))
      {
        std::ostringstream message;
        message << "cannot create a " << w << "x" << h << " " << NameOf(voxels)
                << " 2D texture (a slice of the stack along axis " << axis
                << ") in this OpenGL context";
        out.clear();
        return message.str();
      }
      out.push_back(texture);
    }
  }
  return {};
}
}

std::string lumen::UploadBricks(vtkOpenGLRenderWindow* context, const float* voxels, int components,
  const int dims[3], const std::vector<SliceBrick>& bricks, TextureList& out)
{
  return Bricks(context, voxels, components, dims, bricks, out);
}

std::string lumen::UploadBricks(vtkOpenGLRenderWindow* context, const std::uint16_t* labels,
  const int dims[3], const std::vector<SliceBrick>& bricks, TextureList& out)
{
  return Bricks(context, labels, 1, dims, bricks, out);
}

std::string lumen::UploadStack(vtkOpenGLRenderWindow* context, const float* voxels, int components,
  const int dims[3], int axis, const std::vector<SliceBrick>& tiles, TextureList& out)
{
  return Stack(context, voxels, components, dims, axis, tiles, out);
}

std::string lumen::UploadStack(vtkOpenGLRenderWindow* context, const std::uint16_t* labels,
  const int dims[3], int axis, const std::vector<SliceBrick>& tiles, TextureList& out)
{
  return Stack(context, labels, 1, dims, axis, tiles, out);
}

std::string lumen::UploadTable(vtkOpenGLRenderWindow* context, const std::vector<float>& texels,
  int components, int entries, int width, vtkTextureObject* out)
{
  const int rows = (entries + width - 1) / width;
  std::vector<float> padded(static_cast<size_t>(components) * width * rows, 0.f);
  std::copy(
    texels.begin(), texels.begin() + static_cast<size_t>(components) * entries, padded.begin());
  out->SetContext(context);
  if (!out->Create2DFromRaw(width, rows, components, VTK_FLOAT, padded.data()))
  {
    std::ostringstream message;
    message << "cannot create a " << width << "x" << rows << " float table texture";
    return message.str();
  }
  out->SetMinificationFilter(vtkTextureObject::Nearest);
  out->SetMagnificationFilter(vtkTextureObject::Nearest);
  return {};
}

int lumen::AppendTableTexels(const Classifier& tables, bool corrected, std::vector<float>& texels)
{
  const auto& range = tables.GetRange();
  const double span = range[1] - range[0];
  const int entries = std::max(tables.GetTableSize(), 2);
  const size_t first = texels.size();
  texels.resize(first + 4 * static_cast<size_t>(entries), 0.f);
  for (int i = 0; i < entries; ++i)
  {
    const float value =
      static_cast<float>(range[0] + (span > 0.0 ? span * i / (entries - 1) : 0.0));
    float* texel = &texels[first + 4 * static_cast<size_t>(i)];
    tables.Color(value, texel);
    texel[3] = corrected ? tables.CorrectedOpacity(value) : tables.Opacity(value);
  }
  return entries;
}

void lumen::SetFiltering(TextureList& textures, bool linear)
{
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  for (auto& t : textures)
  {
    t->SetMinificationFilter(filter);
    t->SetMagnificationFilter(filter);
  }
}
