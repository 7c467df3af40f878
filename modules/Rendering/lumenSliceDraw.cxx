#include "lumenSliceMapperInternals.h"

#include "lumenSceneDepth.h"
#include "lumenSceneLights.h"

#include "lumenSliceClassify.h"
#include "lumenSliceFS.h"
#include "lumenSliceLabelClassify.h"
#include "lumenSliceResolveFS.h"
#include "lumenSliceVS.h"

#include <vtkCamera.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkVolumeProperty.h>
#include <vtk_glew.h>

#include <cmath>
#include <limits>

// The OpenGL phases of lumenSliceMapper::Render: the target, the program, the draws and the
// resolve over the viewport.

namespace
{
// A fragment shader's source with the shared classification code, the segment classification
// and the defines put in.
std::string WithClassify(const char* shader, const std::string& defines)
{
  std::string source = shader;
  for (const auto& [marker, text] :
    { std::pair<std::string, std::string>("//LUMEN::Defines", defines),
      std::pair<std::string, std::string>("//LUMEN::Classify", lumenSliceClassify),
      std::pair<std::string, std::string>("//LUMEN::Labels", lumenSliceLabelClassify) })
  {
    const size_t at = source.find(marker);
    if (at != std::string::npos)
    {
      source.replace(at, marker.size(), text);
    }
  }
  return source;
}

// Column-major float[9] of a row-major 3x3, as glUniformMatrix3fv takes it untransposed.
void ColumnMajor(const double m[3][3], float out[9])
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[3 * c + r] = static_cast<float>(m[r][c]);
    }
  }
}
}

// The opaque geometry's depth per viewport pixel (a scene without any keeps a cleared texture of
// the viewport's size instead of reading the z-buffer back each frame), and the float target.
bool lumenSliceMapper::PrepareTarget(vtkRenderer* ren, Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  const int* size = frame.Size;
  const int* lowerLeft = frame.LowerLeft;
  const bool geometry = lumen::SceneMayHaveDepth(ren);
  const bool sameSize = impl.Depth->GetHandle() &&
    impl.Depth->GetWidth() == static_cast<unsigned int>(size[0]) &&
    impl.Depth->GetHeight() == static_cast<unsigned int>(size[1]);
  if (geometry || !impl.DepthCleared || !sameSize)
  {
    impl.DepthPixels.assign(static_cast<size_t>(size[0]) * size[1], 1.f);
    if (geometry &&
      context->GetZbufferData(lowerLeft[0], lowerLeft[1], lowerLeft[0] + size[0] - 1,
        lowerLeft[1] + size[1] - 1, impl.DepthPixels.data()) != VTK_OK)
    {
      std::fill(impl.DepthPixels.begin(), impl.DepthPixels.end(), 1.f);
    }
    impl.Depth->SetContext(context);
    if (!impl.Depth->Create2DFromRaw(size[0], size[1], 1, VTK_FLOAT, impl.DepthPixels.data()))
    {
      impl.DepthCleared = false;
      vtkErrorMacro("cannot create the depth texture");
      return false;
    }
    impl.Depth->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Depth->SetMagnificationFilter(vtkTextureObject::Nearest);
    impl.DepthCleared = !geometry;
  }

  impl.Target->SetContext(context);
  if (impl.Target->GetWidth() != static_cast<unsigned int>(size[0]) ||
    impl.Target->GetHeight() != static_cast<unsigned int>(size[1]) || !impl.Target->GetHandle())
  {
    impl.Target->SetInternalFormat(GL_RGBA32F);
    impl.Target->SetFormat(GL_RGBA);
    if (!impl.Target->Allocate2D(size[0], size[1], 4, VTK_FLOAT))
    {
      vtkErrorMacro("cannot create a " << size[0] << "x" << size[1] << " RGBA float target");
      return false;
    }
    impl.Target->SetMinificationFilter(vtkTextureObject::Nearest);
    impl.Target->SetMagnificationFilter(vtkTextureObject::Nearest);
  }
  return true;
}

namespace
{
// The fragment shader's defines for a frame.
std::string SliceDefines(bool twoD, lumen::BlendMode blend, bool gradient, bool pre,
  bool preIntegrate, bool shade, bool gradientOpacity, bool correct, bool labelled)
{
  std::string defines;
  auto define = [&](bool on, const char* name)
  {
    if (on)
    {
      defines += std::string("#define ") + name + "\n";
    }
  };
  define(twoD, "LUMEN_2D");
  define(blend == lumen::BlendMode::MaximumIntensity || blend == lumen::BlendMode::MinimumIntensity,
    "LUMEN_PROJECTION");
  define(blend == lumen::BlendMode::AverageIntensity, "LUMEN_AVERAGE");
  define(gradient, "LUMEN_LATTICE");
  define(pre, "LUMEN_PRE");
  define(preIntegrate, "LUMEN_PREINTEGRATE");
  define(shade, "LUMEN_SHADE");
  define(gradientOpacity, "LUMEN_GRADIENT_OPACITY");
  define(correct, "LUMEN_CORRECT");
  define(labelled, "LUMEN_LABELS");
  return defines;
}

// The blending that combines the slices in the float target.
void SetSliceBlending(vtkOpenGLState* state, lumen::BlendMode blend)
{
  switch (blend)
  {
    case lumen::BlendMode::Composite:
    case lumen::BlendMode::IsoSurface:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      break;
    case lumen::BlendMode::Additive:
    case lumen::BlendMode::AverageIntensity:
      state->vtkglBlendEquation(GL_FUNC_ADD);
      state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
      break;
    case lumen::BlendMode::MaximumIntensity:
      state->vtkglBlendEquation(GL_MAX);
      break;
    case lumen::BlendMode::MinimumIntensity:
      state->vtkglBlendEquation(GL_MIN);
      break;
  }
}
}

// Draws the planes into the float target with the program for this combination of settings,
// then (Resolve) the target over the viewport. The OpenGL state is restored on return.
bool lumenSliceMapper::DrawSlices(vtkRenderer* ren, Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  const std::string defines = SliceDefines(frame.TwoD, frame.Blend, frame.Gradient,
    this->PreClassification, this->PreIntegration, frame.Shade, frame.GradientOpacity,
    this->OpacityCorrection, frame.Volume.Labelled);
  // The fragment shader's source per combination of defines, made once.
  std::string& fragment = impl.FragmentSources[defines];
  if (fragment.empty())
  {
    fragment = WithClassify(lumenSliceFS, defines);
  }

  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglViewport savedViewport(state);
  vtkOpenGLState::ScopedglScissor savedScissor(state);
  vtkOpenGLState::ScopedglClearColor savedClear(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglEnableDisable savedBlending(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable savedScissorTest(state, GL_SCISSOR_TEST);

  state->PushFramebufferBindings();
  impl.Framebuffer->SetContext(context);
  impl.Framebuffer->Bind();
  impl.Framebuffer->AddColorAttachment(0, impl.Target);
  impl.Framebuffer->ActivateDrawBuffers(1);
  if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
  {
    state->PopFramebufferBindings();
    vtkErrorMacro("this OpenGL context cannot render into an RGBA float target");
    return false;
  }
  const float big = std::numeric_limits<float>::max();
  frame.Empty = frame.Blend == lumen::BlendMode::MaximumIntensity ? -big
    : frame.Blend == lumen::BlendMode::MinimumIntensity           ? big
                                                                  : 0.f;
  state->vtkglViewport(0, 0, frame.Size[0], frame.Size[1]);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglClearColor(frame.Empty, frame.Empty, frame.Empty, frame.Empty);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  SetSliceBlending(state, frame.Blend);

  vtkShaderProgram* program =
    context->GetShaderCache()->ReadyShaderProgram(lumenSliceVS, fragment.c_str(), "");
  if (!program)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
    state->PopFramebufferBindings();
    vtkErrorMacro("the slicing shaders do not compile in this OpenGL context");
    return false;
  }
  this->SetUniforms(ren, program, frame);
  this->BindVertices(program, frame);
  this->DrawPlanes(program, frame);
  impl.Layout->Release();
  if (this->PreIntegration)
  {
    impl.PreTable->Deactivate();
  }
  if (frame.Volume.Labelled)
  {
    impl.LabelTextures.Deactivate();
  }
  else if (frame.GradientOpacity)
  {
    impl.GradientTable->Deactivate();
  }
  impl.Depth->Deactivate();
  state->vtkglBlendEquation(GL_FUNC_ADD);
  state->PopFramebufferBindings();

  // The slices over the viewport, premultiplied.
  state->vtkglViewport(frame.LowerLeft[0], frame.LowerLeft[1], frame.Size[0], frame.Size[1]);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  return this->Resolve(frame);
}

// The program's uniforms for the frame: camera, tables, slab, gradients and lights.
void lumenSliceMapper::SetUniforms(vtkRenderer* ren, vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  const PreparedVolume& volume = frame.Volume;
  vtkCamera* camera = ren->GetActiveCamera();
  vtkMatrix4x4* projection =
    camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1);
  vtkNew<vtkMatrix4x4> worldToClip; // transposed: vtkShaderProgram uploads row-major data
  vtkMatrix4x4::Transpose(projection, worldToClip);
  program->SetUniformMatrix("worldToClip", worldToClip);
  impl.Depth->Activate();
  program->SetUniformi("sceneDepth", impl.Depth->GetTextureUnit());
  impl.Table->Activate();
  program->SetUniformi("table", impl.Table->GetTextureUnit());
  program->SetUniformi("tableWidth", impl.TableWidth);
  program->SetUniformi("tableLast", impl.TableEntries - 1);
  program->SetUniformf("tableMinimum", static_cast<float>(volume.Range[0]));
  program->SetUniformf("tableScale", frame.TableScale);
  if (volume.Labelled)
  {
    impl.LabelTextures.Activate(program, this->NearestLabels);
  }
  else if (frame.GradientOpacity)
  {
    impl.GradientTable->Activate();
    program->SetUniformi("gradientTable", impl.GradientTable->GetTextureUnit());
    program->SetUniformi("gradientWidth", impl.GradientWidth);
    program->SetUniformi("gradientLast", impl.GradientEntries - 1);
    program->SetUniformf("gradientScale", volume.Tables->GetGradientScale());
  }
  if (this->PreIntegration)
  {
    impl.PreTable->Activate();
    program->SetUniformi("preintegrated", impl.PreTable->GetTextureUnit());
    program->SetUniformf(
      "preintegratedSize", static_cast<float>(impl.PreIntegrated.GetResolution()));
  }
  const bool perspective = !camera->GetParallelProjection();
  program->SetUniformi("perspective", perspective ? 1 : 0);
  const double* eye = frame.Eye;
  const double* direction = frame.Direction;
  const double* normal = frame.Stack.Normal;
  const float eyeWC[3] = { static_cast<float>(eye[0]), static_cast<float>(eye[1]),
    static_cast<float>(eye[2]) };
  const float viewWC[3] = { static_cast<float>(direction[0]), static_cast<float>(direction[1]),
    static_cast<float>(direction[2]) };
  const float normalWC[3] = { static_cast<float>(normal[0]), static_cast<float>(normal[1]),
    static_cast<float>(normal[2]) };
  program->SetUniform3f("eyeWC", eyeWC);
  program->SetUniform3f("viewDirectionWC", viewWC);
  program->SetUniform3f("slabNormalWC", normalWC);
  program->SetUniformf("slabCosine", static_cast<float>(std::abs(vtkMath::Dot(direction, normal))));
  program->SetUniformf("slabSpacing", static_cast<float>(frame.Stack.Spacing));
  program->SetUniformf(
    "extraRatio", this->PreClassification ? static_cast<float>(frame.Ratio) : 1.f);
  if (frame.Gradient)
  {
    float m[9];
    ColumnMajor(volume.GradientToWorld, m); // the inverse transpose of the Jacobian
    program->SetUniformMatrix3x3("gradientToWorld", m);
  }
  if (frame.Shade)
  {
    std::vector<lumen::ShadingLight> lights;
    this->GatherLights(ren, 16, lights);
    float dirs[16][3] = {}, diffuse[16][3] = {}, specular[16][3] = {};
    for (size_t i = 0; i < lights.size(); ++i)
    {
      for (int a = 0; a < 3; ++a)
      {
        dirs[i][a] = static_cast<float>(lights[i].Direction[a]);
        diffuse[i][a] = static_cast<float>(lights[i].Diffuse[a]);
        specular[i][a] = static_cast<float>(lights[i].Specular[a]);
      }
    }
    vtkVolumeProperty* property = volume.Property;
    program->SetUniformi("lightCount", static_cast<int>(lights.size()));
    program->SetUniform3fv("lightDirection", 16, dirs);
    program->SetUniform3fv("lightDiffuse", 16, diffuse);
    program->SetUniform3fv("lightSpecular", 16, specular);
    program->SetUniformf("ambient", static_cast<float>(property->GetAmbient()));
    program->SetUniformf("diffuse", static_cast<float>(property->GetDiffuse()));
    program->SetUniformf("specular", static_cast<float>(property->GetSpecular()));
    program->SetUniformf("specularPower", static_cast<float>(property->GetSpecularPower()));
    program->SetUniformi("twoSided", ren->GetTwoSidedLighting() ? 1 : 0);
  }
}

// The planes' vertices, and their layout for this program.
void lumenSliceMapper::BindVertices(vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  impl.Vertices->Upload(frame.Stack.Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  impl.Layout->Bind();
  if (impl.LayoutProgram == program)
  {
    return;
  }
  impl.Layout->ReleaseGraphicsResources();
  impl.Layout->Bind();
  const int stride = 6 * sizeof(float);
  if (!impl.Layout->AddAttributeArray(
        program, impl.Vertices, "vertexWC", 0, stride, VTK_FLOAT, 3, false) ||
    !impl.Layout->AddAttributeArray(
      program, impl.Vertices, "texCoordIn", 3 * sizeof(float), stride, VTK_FLOAT, 3, false))
  {
    vtkErrorMacro("cannot bind the slice vertices to the shader");
  }
  impl.LayoutProgram = program;
}

// The draws, back to front, each with its brick's or plane's textures.
void lumenSliceMapper::DrawPlanes(vtkShaderProgram* program, const Frame& frame)
{
  Internals& impl = *this->Impl;
  const lumen::SliceStack& stack = frame.Stack;
  const bool twoD = frame.TwoD;
  const bool labelled = frame.Volume.Labelled;
  for (size_t d = 0; d < stack.Draws.size(); ++d)
  {
    const lumen::SliceDraw& draw = stack.Draws[d];
    vtkTextureObject* v = frame.Values->Textures[draw.Texture];
    vtkTextureObject* back = nullptr;
    if (twoD && this->PreIntegration)
    {
      // The slab from this plane to the one behind it; the farthest plane has none.
      if (draw.Back < 0)
      {
        continue;
      }
      back = frame.Values->Textures[draw.Back];
    }
    v->Activate();
    program->SetUniformi("volume", v->GetTextureUnit());
    if (back)
    {
      back->Activate();
      program->SetUniformi("volumeBack", back->GetTextureUnit());
    }
    vtkTextureObject* c =
      this->PreClassification ? frame.Classified->Textures[draw.Texture].Get() : nullptr;
    if (c)
    {
      c->Activate();
      program->SetUniformi("classified", c->GetTextureUnit());
    }
    vtkTextureObject* l =
      labelled ? impl.LabelTextures.Texture(twoD, stack.Axis, draw.Texture) : nullptr;
    vtkTextureObject* cells =
      labelled ? impl.LabelTextures.CellTexture(twoD, stack.Axis, draw.Texture) : nullptr;
    if (l && cells)
    {
      l->Activate();
      program->SetUniformi("labels", l->GetTextureUnit());
      cells->Activate();
      program->SetUniformi("labelCells", cells->GetTextureUnit());
    }
    if (this->PreIntegration)
    {
      // World direction -> texture-coordinate step of this draw's texture.
      double toTexture[3][3];
      for (int a = 0; a < 3; ++a)
      {
        double scale;
        int row = a;
        if (twoD)
        {
          const int p = stack.Axis == 0 ? 1 : 0, q = stack.Axis == 2 ? 1 : 2;
          row = a == 0 ? p : (a == 1 ? q : stack.Axis);
          const lumen::SliceBrick& tile =
            frame.Bricks[draw.Texture / frame.Volume.Dims[stack.Axis]];
          scale = a == 2 ? 1.0 : 1.0 / tile.Size(row);
        }
        else
        {
          scale = 1.0 / frame.Bricks[draw.Texture].Size(a);
        }
        for (int col = 0; col < 3; ++col)
        {
          toTexture[a][col] = frame.Inverse[row][col] * scale;
        }
      }
      float m[9];
      ColumnMajor(toTexture, m);
      program->SetUniformMatrix3x3("worldToTexture", m);
    }
    glDrawArrays(GL_TRIANGLES, draw.First, draw.Count);
    if (l && cells)
    {
      cells->Deactivate();
      l->Deactivate();
    }
    if (c)
    {
      c->Deactivate();
    }
    if (back)
    {
      back->Deactivate();
    }
    v->Deactivate();
  }
}

// The float target over the viewport, premultiplied; projections and the average classified
// here (the blending state is the caller's).
bool lumenSliceMapper::Resolve(const Frame& frame)
{
  Internals& impl = *this->Impl;
  auto* context = impl.Context;
  if (!impl.ResolveQuad)
  {
    const std::string resolveSource = WithClassify(lumenSliceResolveFS, "");
    impl.ResolveQuad.reset(new vtkOpenGLQuadHelper(context, nullptr, resolveSource.c_str(), ""));
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(impl.ResolveQuad->Program);
  }
  if (!impl.ResolveQuad->Program)
  {
    impl.Table->Deactivate();
    vtkErrorMacro("the slice resolve shader does not compile in this OpenGL context");
    return false;
  }
  vtkShaderProgram* resolve = impl.ResolveQuad->Program;
  impl.Target->Activate();
  resolve->SetUniformi("slices", impl.Target->GetTextureUnit());
  const int mode = frame.Blend == lumen::BlendMode::Composite ? 0
    : frame.Blend == lumen::BlendMode::Additive               ? 1
    : frame.Blend == lumen::BlendMode::AverageIntensity       ? 3
                                                              : 2;
  resolve->SetUniformi("resolveMode", mode);
  resolve->SetUniformf("emptyValue", frame.Empty);
  resolve->SetUniformi("table", impl.Table->GetTextureUnit());
  resolve->SetUniformi("tableWidth", impl.TableWidth);
  resolve->SetUniformi("tableLast", impl.TableEntries - 1);
  resolve->SetUniformf("tableMinimum", static_cast<float>(frame.Volume.Range[0]));
  resolve->SetUniformf("tableScale", frame.TableScale);
  impl.ResolveQuad->Render();
  impl.Target->Deactivate();
  impl.Table->Deactivate();
  return true;
}
