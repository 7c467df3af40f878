// The transfer-function editor driven with synthetic mouse and key events (offscreen Qt): each
// gesture gives the preset that lumen::TransferFunctionEditing gives for the same operation at
// the positions the test works out from the editor's axis and areas; the volume's panel applies
// every edit and saves presets; the segment panel's editor writes into the segment table as
// undo steps.
#include "lumenError.h"
#include "lumenLabelEditModel.h"
#include "lumenQtTestApplication.h"
#include "lumenScalarHistogram.h"
#include "lumenSegmentPanel.h"
#include "lumenTestSupport.h"
#include "lumenTransferFunctionEditing.h"
#include "lumenTransferFunctionEditor.h"
#include "lumenTransferFunctionPanel.h"

#include <QAction>
#include <QApplication>
#include <QColorDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMouseEvent>
#include <QTimer>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

namespace
{
using lumen::TransferFunctionCurve;
namespace Editing = lumen::TransferFunctionEditing;

lumen::Preset ThreePoints()
{
  lumen::Preset p;
  p.Name = "three";
  p.Color = { { 0, 0, 0, 0 }, { 100, 1, 0, 0 }, { 200, 1, 1, 1 } };
  p.Opacity = { { 0, 0 }, { 100, 0.5 }, { 200, 1 } };
  p.GradientOpacity = { { 0, 0.2 }, { 100, 1 } }; // kept by every edit here
  return p;
}

void Mouse(QWidget& w, QEvent::Type type, const QPointF& at, Qt::MouseButton button,
  Qt::MouseButtons buttons)
{
  QMouseEvent event(type, at, button, buttons, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &event);
}

void Drag(QWidget& w, const QPointF& from, const QPointF& to)
{
  Mouse(w, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int step = 1; step <= 4; ++step)
  {
    Mouse(w, QEvent::MouseMove, from + (to - from) * (step / 4.0), Qt::NoButton, Qt::LeftButton);
  }
  Mouse(w, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

void Click(QWidget& w, const QPointF& at, Qt::MouseButton button = Qt::LeftButton)
{
  Mouse(w, QEvent::MouseButtonPress, at, button, button);
  Mouse(w, QEvent::MouseButtonRelease, at, button, Qt::NoButton);
}

void DoubleClick(QWidget& w, const QPointF& at)
{
  Click(w, at);
  Mouse(w, QEvent::MouseButtonDblClick, at, Qt::LeftButton, Qt::LeftButton);
  Mouse(w, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

void Key(QWidget& w, int key)
{
  QKeyEvent press(QEvent::KeyPress, key, Qt::NoModifier);
  QCoreApplication::sendEvent(&w, &press);
}

// The preset emitted by each signal, in order.
struct Recorder
{
  std::vector<lumen::Preset> Changed;
  std::vector<lumen::Preset> Finished;
  explicit Recorder(lumenTransferFunctionEditor& editor)
  {
    QObject::connect(&editor, &lumenTransferFunctionEditor::changed,
      [this](const lumen::Preset& p) { this->Changed.push_back(p); });
    QObject::connect(&editor, &lumenTransferFunctionEditor::editFinished,
      [this](const lumen::Preset& p) { this->Finished.push_back(p); });
  }
};

// The editor over a histogram of [0, 200] (the points' range too), 401 x 221 pixels.
struct EditorFixture
{
  QApplication& App = lumen::test::QtApplication(); // before any widget
  lumenTransferFunctionEditor Editor;
  EditorFixture()
  {
    this->Editor.resize(401, 221);
    lumen::ScalarHistogram h;
    h.Low = 0;
    h.High = 200;
    h.Counts = { 10, 1000, 3, 0, 50 };
    h.Total = 1063;
    this->Editor.setHistogram(h);
    this->Editor.setPreset(ThreePoints());
  }
  // The value and alpha at a pixel, from the axis ends and the opacity area.
  double Value(double x) const
  {
    const QRectF a = this->Editor.opacityArea();
    return 0.0 + (x - a.left()) / a.width() * 200.0;
  }
  double Alpha(double y) const
  {
    const QRectF a = this->Editor.opacityArea();
    return (a.bottom() - y) / a.height();
  }
  QPointF At(double value, double alpha) const
  {
    const QRectF a = this->Editor.opacityArea();
    return { a.left() + value / 200.0 * a.width(), a.bottom() - alpha * a.height() };
  }
};

std::string Json(const lumen::Preset& p)
{
  return lumen::WritePreset(p);
}
}

TEST(TransferFunctionEditor, AxisAndHandlesFollowThePreset)
{
  EditorFixture f;
  EXPECT_EQ(f.Editor.axisLow(), 0.0);
  EXPECT_EQ(f.Editor.axisHigh(), 200.0);
  const QPointF h = f.Editor.opacityHandle(1);
  EXPECT_NEAR(h.x(), f.At(100, 0.5).x(), 1e-9);
  EXPECT_NEAR(h.y(), f.At(100, 0.5).y(), 1e-9);
  // Points beyond the histogram widen the axis.
  lumen::Preset wide = ThreePoints();
  wide.Opacity.push_back({ 400, 1 });
  f.Editor.setPreset(wide);
  EXPECT_EQ(f.Editor.axisHigh(), 400.0);
}

TEST(TransferFunctionEditor, DraggingAHandleMovesThePointAsTheModelDoes)
{
  EditorFixture f;
  Recorder r(f.Editor);
  const QPointF to = f.At(150, 0.8) + QPointF(0.3, -0.2);
  Drag(f.Editor, f.Editor.opacityHandle(1), to);
  ASSERT_EQ(r.Changed.size(), 4u); // live: each move
  ASSERT_EQ(r.Finished.size(), 1u);
  lumen::Preset expected = ThreePoints();
  Editing::MoveOpacityPoint(
    expected, TransferFunctionCurve::Opacity, 1, f.Value(to.x()), f.Alpha(to.y()));
  EXPECT_EQ(Json(r.Finished.back()), Json(expected));
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  EXPECT_NEAR(f.Editor.preset().Opacity[1].Value, 150, 0.5);
  EXPECT_NEAR(f.Editor.preset().Opacity[1].Alpha, 0.8, 0.01);
  EXPECT_EQ(f.Editor.selectedPoint(), 1);
}

TEST(TransferFunctionEditor, DraggingPastANeighbourStopsBeforeIt)
{
  EditorFixture f;
  Recorder r(f.Editor);
  Drag(f.Editor, f.Editor.opacityHandle(1), f.At(190, 0.5) + QPointF(60, -500));
  const auto& o = f.Editor.preset().Opacity;
  ASSERT_EQ(o.size(), 3u);
  EXPECT_LT(o[1].Value, 200.0);
  EXPECT_GT(o[1].Value, 199.9);
  EXPECT_EQ(o[1].Alpha, 1.0);
  EXPECT_NO_THROW(lumen::ParsePreset(Json(f.Editor.preset()), "dragged"));
}

TEST(TransferFunctionEditor, DoubleClickOnEmptySpaceAddsAPoint)
{
  EditorFixture f;
  Recorder r(f.Editor);
  const QPointF at = f.At(50, 0.75);
  DoubleClick(f.Editor, at);
  ASSERT_EQ(r.Finished.size(), 1u);
  lumen::Preset expected = ThreePoints();
  Editing::AddOpacityPoint(
    expected, TransferFunctionCurve::Opacity, f.Value(at.x()), f.Alpha(at.y()));
  EXPECT_EQ(Json(r.Finished.back()), Json(expected));
  ASSERT_EQ(f.Editor.preset().Opacity.size(), 4u);
  EXPECT_NEAR(f.Editor.preset().Opacity[1].Value, 50, 1e-9);
  EXPECT_NEAR(f.Editor.preset().Opacity[1].Alpha, 0.75, 1e-9);
  EXPECT_EQ(f.Editor.selectedCurve(), TransferFunctionCurve::Opacity);
  EXPECT_EQ(f.Editor.selectedPoint(), 1);
  // A double-click on a handle adds nothing.
  DoubleClick(f.Editor, f.Editor.opacityHandle(2));
  EXPECT_EQ(f.Editor.preset().Opacity.size(), 4u);
  EXPECT_EQ(r.Finished.size(), 1u);
}

TEST(TransferFunctionEditor, DeleteAndRightClickRemoveDownToOnePoint)
{
  EditorFixture f;
  Recorder r(f.Editor);
  Click(f.Editor, f.Editor.opacityHandle(1));
  EXPECT_EQ(f.Editor.selectedPoint(), 1);
  EXPECT_TRUE(r.Changed.empty()); // a click without a move edits nothing
  Key(f.Editor, Qt::Key_Delete);
  lumen::Preset expected = ThreePoints();
  ASSERT_TRUE(Editing::RemovePoint(expected, TransferFunctionCurve::Opacity, 1));
  ASSERT_EQ(r.Finished.size(), 1u);
  EXPECT_EQ(Json(r.Finished.back()), Json(expected));
  EXPECT_EQ(f.Editor.selectedPoint(), -1);
  // Delete with nothing selected does nothing.
  Key(f.Editor, Qt::Key_Delete);
  EXPECT_EQ(r.Finished.size(), 1u);

  Click(f.Editor, f.Editor.opacityHandle(0), Qt::RightButton);
  ASSERT_TRUE(Editing::RemovePoint(expected, TransferFunctionCurve::Opacity, 0));
  ASSERT_EQ(r.Finished.size(), 2u);
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  ASSERT_EQ(f.Editor.preset().Opacity.size(), 1u);
  // The last point stays.
  Click(f.Editor, f.Editor.opacityHandle(0));
  Key(f.Editor, Qt::Key_Delete);
  Click(f.Editor, f.Editor.opacityHandle(0), Qt::RightButton);
  EXPECT_EQ(f.Editor.preset().Opacity.size(), 1u);
  EXPECT_EQ(r.Finished.size(), 2u);
}

TEST(TransferFunctionEditor, ColourBarHandlesDragAddAndRemove)
{
  EditorFixture f;
  Recorder r(f.Editor);
  // Drag the red point from 100 to about 60.
  const QPointF to(f.At(60, 0).x(), f.Editor.colorBar().center().y());
  Drag(f.Editor, f.Editor.colorHandle(1), to);
  lumen::Preset expected = ThreePoints();
  Editing::MoveColorPoint(expected, 1, f.Value(to.x()));
  ASSERT_EQ(r.Finished.size(), 1u);
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  EXPECT_NEAR(f.Editor.preset().Color[1].Value, 60, 1e-9);
  EXPECT_EQ(f.Editor.preset().Opacity.size(), 3u); // the opacity points stay

  // A double-click on the bar between points adds the colour found there.
  const QPointF add(f.At(130, 0).x(), f.Editor.colorBar().center().y());
  DoubleClick(f.Editor, add);
  Editing::AddColorPoint(expected, f.Value(add.x()));
  ASSERT_EQ(r.Finished.size(), 2u);
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  ASSERT_EQ(f.Editor.preset().Color.size(), 4u);
  // Between (1, 0, 0) at 60 and (1, 1, 1) at 200: 70 / 140 of the way.
  EXPECT_NEAR(f.Editor.preset().Color[2].G, 0.5, 1e-9);
  EXPECT_EQ(f.Editor.selectedCurve(), TransferFunctionCurve::Color);

  Key(f.Editor, Qt::Key_Delete);
  EXPECT_EQ(f.Editor.preset().Color.size(), 3u);
}

TEST(TransferFunctionEditor, DoubleClickOnAColourHandleOpensTheColourDialog)
{
  EditorFixture f;
  Recorder r(f.Editor);
  bool sawDialog = false;
  QTimer::singleShot(0,
    [&]
    {
      for (QWidget* w : QApplication::topLevelWidgets())
      {
        if (auto* dialog = qobject_cast<QColorDialog*>(w); dialog && dialog->isVisible())
        {
          sawDialog = true;
          dialog->setCurrentColor(QColor(0, 128, 255)); // the dialog works in 8 bits
          dialog->accept();
        }
      }
    });
  DoubleClick(f.Editor, f.Editor.colorHandle(0));
  EXPECT_TRUE(sawDialog);
  ASSERT_EQ(r.Finished.size(), 1u);
  const lumen::ColorPoint& c = f.Editor.preset().Color[0];
  EXPECT_EQ(c.Value, 0.0);
  EXPECT_NEAR(c.R, 0.0, 1e-4);
  EXPECT_NEAR(c.G, 128 / 255.0, 1e-4);
  EXPECT_NEAR(c.B, 1.0, 1e-4);
}

TEST(TransferFunctionEditor, GradientRowEditsTheGradientOpacityPoints)
{
  EditorFixture f;
  lumen::ScalarHistogram g;
  g.High = 400; // value per mm
  g.Counts = { 500, 20, 3, 1 };
  g.Total = 524;
  f.Editor.setGradientHistogram(g);
  EXPECT_EQ(f.Editor.gradientAxisHigh(), 400.0);
  Recorder r(f.Editor);
  const QRectF area = f.Editor.gradientArea();
  const auto gradientAt = [&area](const QPointF& p)
  { return (p.x() - area.left()) / area.width() * 400; };
  const auto alphaAt = [&area](const QPointF& p)
  { return (area.bottom() - p.y()) / area.height(); };
  // The point at 100 /mm, alpha 1, dragged left and down.
  const QPointF from = f.Editor.gradientHandle(1);
  EXPECT_NEAR(from.x(), area.left() + area.width() / 4, 1e-9);
  EXPECT_NEAR(from.y(), area.top(), 1e-9);
  const QPointF to = from + QPointF(-20.3, 15.2);
  Drag(f.Editor, from, to);
  lumen::Preset expected = ThreePoints();
  Editing::MoveOpacityPoint(
    expected, TransferFunctionCurve::GradientOpacity, 1, gradientAt(to), alphaAt(to));
  ASSERT_EQ(r.Finished.size(), 1u);
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  EXPECT_EQ(f.Editor.selectedCurve(), TransferFunctionCurve::GradientOpacity);

  // A double-click adds a point there; Delete removes down to none (no modulation) and a
  // double-click adds one back.
  const QPointF add(area.left() + area.width() * 0.7, area.center().y());
  DoubleClick(f.Editor, add);
  Editing::AddOpacityPoint(
    expected, TransferFunctionCurve::GradientOpacity, gradientAt(add), alphaAt(add));
  EXPECT_EQ(Json(f.Editor.preset()), Json(expected));
  ASSERT_EQ(f.Editor.preset().GradientOpacity.size(), 3u);
  for (int n = 3; n > 0; --n)
  {
    Click(f.Editor, f.Editor.gradientHandle(0));
    Key(f.Editor, Qt::Key_Delete);
    EXPECT_EQ(f.Editor.preset().GradientOpacity.size(), static_cast<std::size_t>(n - 1));
  }
  EXPECT_NO_THROW(lumen::ParsePreset(Json(f.Editor.preset()), "no gradient modulation"));
  DoubleClick(f.Editor, add);
  ASSERT_EQ(f.Editor.preset().GradientOpacity.size(), 1u);
  EXPECT_NEAR(f.Editor.preset().GradientOpacity[0].Value, 280, 1e-9);
  EXPECT_NEAR(f.Editor.preset().GradientOpacity[0].Alpha, 0.5, 1e-9);
  // The scalar opacity and colour points were not touched.
  EXPECT_EQ(f.Editor.preset().Opacity.size(), 3u);
  EXPECT_EQ(f.Editor.preset().Color.size(), 3u);
}

TEST(TransferFunctionEditor, ShowsTheValueUnderTheCursor)
{
  EditorFixture f;
  Mouse(f.Editor, QEvent::MouseMove, f.At(50, 0.25), Qt::NoButton, Qt::NoButton);
  EXPECT_EQ(f.Editor.cursorText(), "value 50   opacity 0.250");
  Mouse(f.Editor, QEvent::MouseMove, QPointF(f.At(150, 0).x(), f.Editor.colorBar().center().y()),
    Qt::NoButton, Qt::NoButton);
  EXPECT_EQ(f.Editor.cursorText(), "value 150   colour 1.00, 0.50, 0.50");
}

TEST(TransferFunctionPanel, EditsGoThroughTheApplierAndSaveAsAPreset)
{
  lumen::test::QtApplication();
  lumenTransferFunctionPanel panel;
  std::vector<lumen::Preset> applied;
  bool refuse = false;
  panel.setApplier(
    [&](const lumen::Preset& p)
    {
      if (refuse)
      {
        throw lumen::Error("refused");
      }
      applied.push_back(p);
    });
  panel.setPreset(ThreePoints());
  EXPECT_TRUE(applied.empty());
  lumenTransferFunctionEditor& editor = *panel.editor();
  editor.resize(401, 221);
  const QPointF from = editor.opacityHandle(1);
  Drag(editor, from, from + QPointF(20, -10));
  EXPECT_EQ(applied.size(), 1u); // once, on the release
  EXPECT_EQ(Json(applied.back()), Json(editor.preset()));

  // A refused edit puts the last applied preset back.
  const std::string before = Json(editor.preset());
  refuse = true;
  DoubleClick(editor, editor.opacityHandle(0) + QPointF(40, -30));
  EXPECT_EQ(Json(editor.preset()), before);
  EXPECT_FALSE(panel.findChild<QLabel*>("TransferFunctionStatus")->text().isEmpty());
  refuse = false;

  const std::string dir = std::string(LUMEN_TEST_OUTPUT_DIR) + "/widgets/TransferFunctionPanel";
  std::filesystem::create_directories(dir);
  const QString path = QString::fromStdString(dir + "/edited-angio.json");
  EXPECT_EQ(panel.savePreset(path), QString());
  const lumen::Preset read = lumen::ReadPresetFile(path.toStdString());
  EXPECT_EQ(read.Name, "edited-angio");
  lumen::Preset named = editor.preset();
  named.Name = "edited-angio";
  EXPECT_EQ(Json(read), Json(named));
  EXPECT_FALSE(panel.savePreset(QString::fromStdString(dir + "/no/such/dir/x.json")).isEmpty());

  applied.clear();
  EXPECT_EQ(panel.loadPreset(QString::fromStdString(
              std::string(LUMEN_SOURCE_DIR) + "/resources/presets/ct-bone.json")),
    QString());
  ASSERT_EQ(applied.size(), 1u);
  EXPECT_EQ(applied[0].Name, "ct-bone");
  EXPECT_EQ(panel.preset().Name, "ct-bone");
  EXPECT_FALSE(panel.loadPreset(QString::fromStdString(dir + "/missing.json")).isEmpty());
  EXPECT_EQ(panel.preset().Name, "ct-bone");
}

namespace
{
// 20 x 20 x 10 voxels, value 10 i; label 1 where i < 8, 2 elsewhere, 3 nowhere.
vtkSmartPointer<vtkImageData> RampImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(20, 20, 10);
  image->AllocateScalars(VTK_SHORT, 1);
  auto* v = static_cast<short*>(image->GetScalarPointer());
  for (int n = 0; n < 20 * 20 * 10; ++n)
  {
    v[n] = static_cast<short>(10 * (n % 20));
  }
  return image;
}

vtkSmartPointer<vtkImageData> RampLabels()
{
  auto labels = vtkSmartPointer<vtkImageData>::New();
  labels->SetDimensions(20, 20, 10);
  labels->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* l = static_cast<unsigned char*>(labels->GetScalarPointer());
  for (int n = 0; n < 20 * 20 * 10; ++n)
  {
    l[n] = n % 20 < 8 ? 1 : 2;
  }
  return labels;
}

lumen::SegmentTable TwoSegments()
{
  lumen::SegmentTable table;
  for (std::uint16_t id = 1; id <= 3; ++id)
  {
    lumen::Segment s;
    s.Id = id;
    s.Name = "s" + std::to_string(id);
    s.TransferFunction = ThreePoints();
    s.TransferFunction.Name.clear();
    s.TransferFunction.Shade = true;
    table.Segments.push_back(s);
  }
  return table;
}
}

TEST(SegmentPanel, TransferFunctionEditorWritesIntoTheSegmentTable)
{
  lumen::test::QtApplication();
  lumen::LabelEditModel model;
  model.Reset(RampImage(), RampLabels(), TwoSegments());
  lumenSegmentPanel panel(model);
  lumenTransferFunctionEditor& editor = *panel.transferFunctionEditor();
  EXPECT_FALSE(editor.isEnabled());
  panel.selectSegment(2);
  EXPECT_TRUE(editor.isEnabled());
  EXPECT_EQ(Json(editor.preset()), Json(model.GetTable().Find(2)->TransferFunction));
  // The histogram of segment 2's voxels: i = 8 ... 19, 20 x 10 each, on the volume's [0, 190].
  EXPECT_EQ(editor.histogram().Total, 12u * 20 * 10);
  EXPECT_EQ(editor.histogram().Low, 0.0);
  EXPECT_EQ(editor.histogram().High, 190.0);
  EXPECT_TRUE(panel.findChild<QLabel*>("SegmentHistogramNote")->text().contains("2400"));

  editor.resize(401, 221);
  const std::size_t steps = model.UndoCount();
  const QPointF from = editor.opacityHandle(1);
  Drag(editor, from, from + QPointF(30, -25));
  // One undo step for the whole drag, and the table holds what the editor shows.
  EXPECT_EQ(model.UndoCount(), steps + 1);
  EXPECT_EQ(model.UndoText(), "transfer function of s2");
  const lumen::Preset& stored = model.GetTable().Find(2)->TransferFunction;
  EXPECT_EQ(Json(stored), Json(editor.preset()));
  EXPECT_GT(stored.Opacity[1].Value, 100.0);
  EXPECT_GT(stored.Opacity[1].Alpha, 0.5);
  EXPECT_TRUE(stored.Shade); // what the editor does not edit stays
  EXPECT_EQ(Json(model.GetTable().Find(1)->TransferFunction),
    Json(TwoSegments().Segments[0].TransferFunction));

  DoubleClick(editor, QPointF(editor.colorHandle(0).x() + 40, editor.colorBar().center().y()));
  EXPECT_EQ(model.GetTable().Find(2)->TransferFunction.Color.size(), 4u);
  EXPECT_EQ(model.UndoCount(), steps + 2);

  // The gradient row writes the segment's gradient-opacity points.
  Click(editor, editor.gradientHandle(0), Qt::RightButton);
  EXPECT_EQ(model.GetTable().Find(2)->TransferFunction.GradientOpacity.size(), 1u);
  EXPECT_EQ(model.UndoCount(), steps + 3);
  panel.undoAction()->trigger();
  EXPECT_EQ(model.GetTable().Find(2)->TransferFunction.GradientOpacity.size(), 2u);

  panel.undoAction()->trigger();
  EXPECT_EQ(model.GetTable().Find(2)->TransferFunction.Color.size(), 3u);
  EXPECT_EQ(editor.preset().Color.size(), 3u);
  panel.undoAction()->trigger();
  EXPECT_EQ(Json(model.GetTable().Find(2)->TransferFunction),
    Json(TwoSegments().Segments[1].TransferFunction));
  EXPECT_EQ(Json(editor.preset()), Json(TwoSegments().Segments[1].TransferFunction));

  // A segment without voxels shows the whole volume's histogram.
  panel.selectSegment(3);
  EXPECT_EQ(editor.histogram().Total, 20u * 20 * 10);
  EXPECT_TRUE(panel.findChild<QLabel*>("SegmentHistogramNote")->text().contains("whole volume"));
}
