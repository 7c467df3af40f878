#include "lumenImageQuad.h"

#include "lumenImageFS.h"
#include "lumenImageVS.h"

#include <vtkNew.h>
#include <vtkOpenGLQuadHelper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLShaderCache.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkShaderProgram.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

struct lumen::ImageQuad::Internals
{
  vtkNew<vtkTextureObject> Texture;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkOpenGLRenderWindow* Context = nullptr;
};

lumen::ImageQuad::ImageQuad()
  : Impl(new Internals)
{
}

lumen::ImageQuad::~ImageQuad() = default;

const char* lumen::ImageQuad::Draw(
  vtkRenderer* renderer, int width, int height, const ImagePart& part, const unsigned char* rgba)
{
  Internals& impl = *this->Impl;
  if (part.Empty())
  {
    return "";
  }
  if (part.X < 0 || part.Y < 0 || part.X + part.Width > width || part.Y + part.Height > height)
  {
    return "the image part to draw lies outside the image";
  }
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!context)
  {
    return "drawing the image needs an OpenGL render window";
  }
  if (impl.Context && impl.Context != context)
  {
    this->ReleaseGraphicsResources(impl.Context);
  }
  impl.Context = context;
  impl.Texture->SetContext(context);
  if (!impl.Texture->Create2DFromRaw(
        part.Width, part.Height, 4, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(rgba)))
  {
    return "cannot create the image texture";
  }
  const bool sameSize = [&]
  {
    int size[2], origin[2];
    renderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
    return size[0] == width && size[1] == height;
  }();
  const int filter = sameSize ? vtkTextureObject::Nearest : vtkTextureObject::Linear;
  impl.Texture->SetMinificationFilter(filter);
  impl.Texture->SetMagnificationFilter(filter);
  impl.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  impl.Texture->SetWrapT(vtkTextureObject::ClampToEdge);

  if (!impl.Quad)
  {
    impl.Quad.reset(new vtkOpenGLQuadHelper(context, lumenImageVS, lumenImageFS, ""));
  }
  else
  {
    context->GetShaderCache()->ReadyShaderProgram(impl.Quad->Program);
  }
  if (!impl.Quad->Program)
  {
    return "the image shader does not compile in this OpenGL context";
  }
  vtkOpenGLState* state = context->GetState();
  vtkOpenGLState::ScopedglBlendFuncSeparate savedBlend(state);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(state);
  vtkOpenGLState::ScopedglEnableDisable savedBlending(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedDepthTest(state, GL_DEPTH_TEST);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  impl.Texture->Activate();
  impl.Quad->Program->SetUniformi("image", impl.Texture->GetTextureUnit());
  // The part's edges in the viewport's NDC: the image's pixel columns [0, width) span [−1, 1].
  const float bounds[4] = { -1.f + 2.f * static_cast<float>(part.X) / static_cast<float>(width),
    -1.f + 2.f * static_cast<float>(part.Y) / static_cast<float>(height),
    -1.f + 2.f * static_cast<float>(part.X + part.Width) / static_cast<float>(width),
    -1.f + 2.f * static_cast<float>(part.Y + part.Height) / static_cast<float>(height) };
  impl.Quad->Program->SetUniform4f("partBounds", bounds);
  impl.Quad->Render();
  impl.Texture->Deactivate();
  return "";
}

void lumen::ImageQuad::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Impl->Texture->ReleaseGraphicsResources(window);
  this->Impl->Quad.reset();
  this->Impl->Context = nullptr;
}
