// lumen::ImageQuad draws only the covered part of a CPU mapper's image: the same window image as
// drawing the whole, at the viewport's size and magnified from coarser grids.
#include "lumenBatchRender.h"
#include "lumenImageQuad.h"
#include "lumenTestSupport.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cstdint>
#include <string>
#include <vector>

namespace
{
constexpr int ViewportWidth = 97, ViewportHeight = 83;

// Draws an image, or a part of it, over the renderer after its props (EndEvent).
struct QuadDrawing
{
  lumen::ImageQuad Quad;
  int Width = 0, Height = 0;
  lumen::ImagePart Part;
  std::vector<unsigned char> Pixels; // the part's pixels
  std::string Error;

  static void Draw(vtkObject* caller, unsigned long, void* self, void*)
  {
    auto& d = *static_cast<QuadDrawing*>(self);
    d.Error = d.Quad.Draw(static_cast<vtkRenderer*>(caller), d.Width, d.Height, d.Part,
      d.Pixels.empty() ? nullptr : d.Pixels.data());
  }
};

// A width × height premultiplied image, transparent outside `inner` (a rectangle of pixels) and
// pseudo-random inside it.
std::vector<unsigned char> MakeImage(int width, int height, const lumen::ImagePart& inner)
{
  std::vector<unsigned char> image(4 * static_cast<size_t>(width) * height, 0);
  std::uint32_t state = 12345u;
  for (int y = inner.Y; y < inner.Y + inner.Height; ++y)
  {
    for (int x = inner.X; x < inner.X + inner.Width; ++x)
    {
      state = state * 1664525u + 1013904223u;
      const unsigned char alpha = static_cast<unsigned char>(state >> 24);
      unsigned char* p = &image[4 * (static_cast<size_t>(y) * width + x)];
      for (int c = 0; c < 3; ++c)
      {
        state = state * 1664525u + 1013904223u;
        p[c] = static_cast<unsigned char>((state >> 24) % (alpha + 1u));
      }
      p[3] = alpha;
    }
  }
  return image;
}

// Renders a window of the viewport's size whose renderer draws `drawing` after its props, and
// returns the window's image.
vtkSmartPointer<vtkImageData> RenderDrawing(QuadDrawing& drawing)
{
  lumen::test::EnsureDisplay();
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.25, 0.5, 0.75);
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(&QuadDrawing::Draw);
  callback->SetClientData(&drawing);
  renderer->AddObserver(vtkCommand::EndEvent, callback);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(ViewportWidth, ViewportHeight);
  window->AddRenderer(renderer);
  window->Render();
  auto captured = lumen::CaptureWindow(window);
  drawing.Quad.ReleaseGraphicsResources(window);
  return captured;
}

// The window's image after drawing `part` of `image` (or the whole image) over a grey-blue
// background.
vtkSmartPointer<vtkImageData> Drawn(
  int width, int height, const std::vector<unsigned char>& image, const lumen::ImagePart& part)
{
  QuadDrawing drawing;
  drawing.Width = width;
  drawing.Height = height;
  drawing.Part = part;
  for (int y = part.Y; y < part.Y + part.Height; ++y)
  {
    const auto row = image.begin() + 4 * (static_cast<std::ptrdiff_t>(y) * width + part.X);
    drawing.Pixels.insert(drawing.Pixels.end(), row, row + 4 * part.Width);
  }
  auto captured = RenderDrawing(drawing);
  EXPECT_EQ(drawing.Error, "");
  return captured;
}

void ExpectPartDrawsAsWhole(int width, int height, const lumen::ImagePart& inner)
{
  // The part: the inner rectangle with a transparent margin of one pixel, clipped to the image
  // (as the ray caster's covered rectangle).
  lumen::ImagePart part;
  part.X = std::max(inner.X - 1, 0);
  part.Y = std::max(inner.Y - 1, 0);
  part.Width = std::min(inner.X + inner.Width + 1, width) - part.X;
  part.Height = std::min(inner.Y + inner.Height + 1, height) - part.Y;
  const auto image = MakeImage(width, height, inner);
  lumen::ImagePart whole;
  whole.Width = width;
  whole.Height = height;
  const auto all = Drawn(width, height, image, whole);
  const auto some = Drawn(width, height, image, part);
  double maximum = 0;
  const double mean = lumen::test::MeanAbsoluteDifference(all, some, &maximum);
  EXPECT_EQ(maximum, 0.0) << width << " x " << height << " image, part at " << part.X << ", "
                          << part.Y << " of " << part.Width << " x " << part.Height
                          << "; mean difference " << mean;
  // And the image was drawn at all: it differs from the background alone.
  const std::vector<unsigned char> empty(image.size(), 0);
  const auto background = Drawn(width, height, empty, whole);
  EXPECT_GT(lumen::test::MeanAbsoluteDifference(all, background), 0.01);
}
}

TEST(ImageQuad, APartDrawsAsTheWholeImageAtTheViewportsSize)
{
  ExpectPartDrawsAsWhole(ViewportWidth, ViewportHeight, { 20, 11, 40, 50 });
  // Touching the image's edges, where there is no margin.
  ExpectPartDrawsAsWhole(ViewportWidth, ViewportHeight, { 0, 0, 30, 83 });
  ExpectPartDrawsAsWhole(ViewportWidth, ViewportHeight, { 60, 40, 37, 43 });
}

TEST(ImageQuad, APartDrawsAsTheWholeImageMagnified)
{
  // Image sample distances 2 and 3: grids that do not divide the viewport.
  ExpectPartDrawsAsWhole(49, 42, { 10, 5, 20, 25 });
  ExpectPartDrawsAsWhole(49, 42, { 0, 30, 15, 12 });
  ExpectPartDrawsAsWhole(33, 28, { 7, 3, 11, 13 });
  ExpectPartDrawsAsWhole(33, 28, { 20, 0, 13, 28 });
}

TEST(ImageQuad, AnEmptyPartDrawsNothingAndAPartOutsideTheImageIsAnError)
{
  lumen::test::EnsureDisplay();
  const std::vector<unsigned char> image(4 * 10 * 10, 255);
  const auto background =
    Drawn(10, 10, std::vector<unsigned char>(image.size(), 0), { 0, 0, 10, 10 });
  EXPECT_EQ(
    lumen::test::MeanAbsoluteDifference(Drawn(10, 10, image, { 3, 3, 0, 5 }), background), 0.0);

  QuadDrawing drawing;
  drawing.Width = drawing.Height = 10;
  drawing.Part = { 5, 5, 6, 2 };
  drawing.Pixels.assign(4 * 6 * 2, 0);
  RenderDrawing(drawing);
  EXPECT_EQ(drawing.Error, std::string("the image part to draw lies outside the image"));
}
