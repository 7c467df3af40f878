// The main window's segment panel and segmentation tools on a synthetic volume, offscreen Qt:
// the widgets drive lumen::LabelEditModel, and a tool run through the panel gives the label map
// the headless call gives. Also the MPR label overlay's colours and rendering, and ctrl + click
// seeds in a slice view (these two need a display).
#include "lumenLabelEditModel.h"
#include "lumenLabelMap.h"
#include "lumenPhantom.h"
#include "lumenPresetLibrary.h"
#include "lumenQtTestApplication.h"
#include "lumenSceneVolumes.h"
#include "lumenSegmentPanel.h"
#include "lumenSegmentationTool.h"
#include "lumenSegmentationToolPanel.h"
#include "lumenSliceInteractorStyle.h"
#include "lumenSliceScene.h"
#include "lumenTestSupport.h"
#include "lumenTransferFunctionEditor.h"
#include "lumenTransferFunctionPanel.h"
#include "lumenVoxelValues.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>

#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>

namespace
{
using lumen::scenes::Hash01;
using lumen::scenes::MakeVolume;
using lumen::test::Values;

QApplication& App()
{
  return lumen::test::QtApplication();
}

const std::array<int, 3> Dims{ { 40, 36, 30 } };
const std::array<double, 3> Spacing{ { 0.7, 0.8, 1.25 } };
const std::array<double, 3> Origin{ { -20, 12, -40 } };

bool InTube(int i, int j, int)
{
  return std::pow(i - 12, 2) + std::pow(j - 18, 2) <= 16; // a tube along k, radius 4 voxels
}
bool InSlab(int i, int, int)
{
  return i >= 28 && i < 34;
}

// A tube at 350 and a slab at 900 over a background near 0.
vtkSmartPointer<vtkImageData> Image()
{
  return MakeVolume(Dims, Spacing, Origin, VTK_SHORT,
    [](int i, int j, int k)
    {
      return (InTube(i, j, k)      ? 350
                 : InSlab(i, j, k) ? 900
                                   : 0) +
        std::floor(30 * Hash01(i, j, k, 9));
    });
}

lumen::SegmentTable Table()
{
  lumen::SegmentTable table;
  const char* names[] = { "vessel", "bone", "other" };
  for (std::uint16_t id = 1; id <= 3; ++id)
  {
    lumen::Segment s;
    s.Id = id;
    s.Name = names[id - 1];
    s.Color = { { id == 1 ? 1.0 : 0.2, id == 2 ? 1.0 : 0.2, id == 3 ? 1.0 : 0.2 } };
    s.TransferFunction.Color = { { -1000, 1, 1, 1 }, { 3000, 1, 1, 1 } };
    s.TransferFunction.Opacity = { { 0, 0 }, { 120, 0 }, { 250, 0.5 }, { 3000, 0.9 } };
    table.Segments.push_back(s);
  }
  return table;
}

std::string Folder()
{
  const std::string dir =
    std::string(LUMEN_TEST_OUTPUT_DIR) + "/widgets/" + lumen::test::CurrentTestName();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool WaitForTool(lumenSegmentationToolPanel& panel, bool& ok, QString& message)
{
  bool done = false;
  const auto connection = QObject::connect(&panel, &lumenSegmentationToolPanel::toolFinished,
    [&](bool success, const QString& text)
    {
      done = true;
      ok = success;
      message = text;
    });
  QElapsedTimer timer;
  timer.start();
  while (!done && timer.elapsed() < 60000)
  {
    App().processEvents(QEventLoop::AllEvents, 20);
  }
  QObject::disconnect(connection);
  return done;
}

// Runs the event loop (without spinning: the worker gets the CPU) until `signal` of `sender`
// tells how a load ended, at most 60 s.
template <typename Sender, typename Signal>
bool WaitForLoad(Sender& sender, Signal signal, bool& applied, QString& message)
{
  QEventLoop loop;
  bool done = false;
  const auto connection = QObject::connect(&sender, signal, &loop,
    [&](bool ok, const QString& text)
    {
      done = true;
      applied = ok;
      message = text;
      loop.quit();
    });
  QTimer::singleShot(60000, &loop, &QEventLoop::quit);
  loop.exec();
  QObject::disconnect(connection);
  return done;
}

bool WaitForLabels(lumenSegmentPanel& panel, bool& applied, QString& message)
{
  return WaitForLoad(panel, &lumenSegmentPanel::loadFinished, applied, message);
}

bool WaitForPreset(lumenTransferFunctionPanel& panel, bool& applied, QString& message)
{
  return WaitForLoad(panel, &lumenTransferFunctionPanel::presetLoadFinished, applied, message);
}

// An uncompressed MetaImage of uint8 labels written byte by byte: `header` lines after the
// dimensions, then `bytes` voxels from `voxel` (fewer than the header claims: a truncated file).
void WriteMetaImage(const std::string& path, const std::array<int, 3>& dims,
  const std::string& spacing, std::size_t bytes, const std::function<char(std::size_t)>& voxel)
{
  std::ofstream out(path, std::ios::binary);
  out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
      << "CompressedData = False\nDimSize = " << dims[0] << " " << dims[1] << " " << dims[2]
      << "\nElementSpacing = " << spacing << "\nOffset = " << Origin[0] << " " << Origin[1] << " "
      << Origin[2] << "\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
  std::vector<char> buffer(bytes);
  for (std::size_t i = 0; i < bytes; ++i)
  {
    buffer[i] = voxel(i);
  }
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

// A label map on a finer grid over the volume (0.1 mm, 400 x 400 x 300: 48 MB, a read that
// takes a while): label 7 where x < 0 mm, else 0. Loaded with resampling.
std::string WriteLargeLabels(const std::string& dir)
{
  const std::string path = dir + "/large.mha";
  WriteMetaImage(path, { { 400, 400, 300 } }, "0.1 0.1 0.1", 400u * 400u * 300u,
    [](std::size_t i) { return static_cast<char>(i % 400 < 200 ? 7 : 0); });
  return path;
}

std::array<double, 3> World(int i, int j, int k)
{
  return { { Origin[0] + Spacing[0] * i, Origin[1] + Spacing[1] * j, Origin[2] + Spacing[2] * k } };
}
}

TEST(SegmentPanel, VisibilityNameAndUndoEditTheTable)
{
  App();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentPanel panel(model);
  auto* table = panel.findChild<QTableWidget*>("SegmentTable");
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rowCount(), 3);
  EXPECT_EQ(table->item(1, 3)->text(), "bone");
  EXPECT_EQ(table->item(1, 0)->checkState(), Qt::Checked);

  table->item(1, 0)->setCheckState(Qt::Unchecked);
  EXPECT_FALSE(model.GetTable().Find(2)->Visible);
  EXPECT_TRUE(model.GetTable().Find(1)->Visible);
  EXPECT_EQ(model.UndoText(), "hide bone");
  EXPECT_TRUE(panel.undoAction()->isEnabled());
  EXPECT_EQ(panel.undoAction()->text(), "&Undo hide bone");

  table->item(2, 3)->setText("calcium");
  EXPECT_EQ(model.GetTable().Find(3)->Name, "calcium");

  panel.undoAction()->trigger();
  EXPECT_EQ(model.GetTable().Find(3)->Name, "other");
  panel.undoAction()->trigger();
  EXPECT_TRUE(model.GetTable().Find(2)->Visible);
  EXPECT_EQ(table->item(1, 0)->checkState(), Qt::Checked);
  EXPECT_FALSE(panel.undoAction()->isEnabled());
  panel.redoAction()->trigger();
  EXPECT_FALSE(model.GetTable().Find(2)->Visible);
  EXPECT_EQ(table->item(1, 0)->checkState(), Qt::Unchecked);
}

TEST(SegmentPanel, TransferFunctionControlsEditTheSelectedSegment)
{
  App();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentPanel panel(model);
  auto* peak = panel.findChild<QDoubleSpinBox*>("PeakOpacity");
  auto* lower = panel.findChild<QDoubleSpinBox*>("RampLower");
  auto* upper = panel.findChild<QDoubleSpinBox*>("RampUpper");
  auto* shade = panel.findChild<QCheckBox*>("Shade");
  ASSERT_TRUE(peak && lower && upper && shade);
  EXPECT_EQ(panel.selectedSegment(), 0);
  EXPECT_FALSE(peak->isEnabled());
  panel.selectSegment(2);
  EXPECT_EQ(panel.selectedSegment(), 2);
  // The ramp read from the points: 0 up to 120, the peak 0.9 at 3000.
  EXPECT_DOUBLE_EQ(peak->value(), 0.9);
  EXPECT_DOUBLE_EQ(lower->value(), 120);
  EXPECT_DOUBLE_EQ(upper->value(), 3000);

  peak->setValue(0.45);
  const auto& bone = model.GetTable().Find(2)->TransferFunction;
  ASSERT_EQ(bone.Opacity.size(), 4u);
  EXPECT_DOUBLE_EQ(bone.Opacity[2].Alpha, 0.25);
  EXPECT_DOUBLE_EQ(bone.Opacity[3].Alpha, 0.45);
  lower->setValue(300);
  upper->setValue(1200);
  const auto& ramp = model.GetTable().Find(2)->TransferFunction.Opacity;
  ASSERT_EQ(ramp.size(), 2u);
  EXPECT_EQ(ramp[0].Value, 300);
  EXPECT_EQ(ramp[0].Alpha, 0);
  EXPECT_EQ(ramp[1].Value, 1200);
  EXPECT_DOUBLE_EQ(ramp[1].Alpha, 0.45);
  shade->setChecked(true);
  EXPECT_TRUE(model.GetTable().Find(2)->TransferFunction.Shade);
  // Other segments untouched.
  EXPECT_EQ(model.GetTable().Find(1)->TransferFunction.Opacity.size(), 4u);
  EXPECT_FALSE(model.GetTable().Find(1)->TransferFunction.Shade);

  panel.setSegmentColor(3, QColor::fromRgbF(0.25, 0.5, 0.75));
  const lumen::Segment& other = *model.GetTable().Find(3);
  EXPECT_NEAR(other.Color[1], 0.5, 1e-4); // QColor keeps 16 bits a channel
  ASSERT_EQ(other.TransferFunction.Color.size(), 2u);
  EXPECT_NEAR(other.TransferFunction.Color[0].B, 0.75, 1e-4);
  EXPECT_EQ(model.UndoCount(), 5u); // opacity, lower, upper, shading, colour

  // A function whose colour points were edited into a ramp keeps them; the display colour
  // changes alone.
  lumen::SegmentTable table = model.GetTable();
  table.Find(3)->TransferFunction.Color = { { 0, 1, 0, 0 }, { 500, 0, 0, 1 } };
  model.SetTable(table, "ramp");
  panel.setSegmentColor(3, QColor::fromRgbF(0.1, 0.9, 0.1));
  const lumen::Segment& ramped = *model.GetTable().Find(3);
  EXPECT_NEAR(ramped.Color[1], 0.9, 1e-4);
  ASSERT_EQ(ramped.TransferFunction.Color.size(), 2u);
  EXPECT_EQ(ramped.TransferFunction.Color[0].R, 1);
  EXPECT_EQ(ramped.TransferFunction.Color[1].B, 1);
}

TEST(SegmentPanel, AddRemoveAndFiles)
{
  App();
  const std::string dir = Folder();
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  lumenSegmentPanel panel(model);
  QPushButton *add = nullptr, *remove = nullptr;
  for (QPushButton* b : panel.findChildren<QPushButton*>())
  {
    add = b->text() == "Add" ? b : add;
    remove = b->text() == "Remove" ? b : remove;
  }
  ASSERT_TRUE(add && remove);
  add->click();
  ASSERT_NE(model.GetTable().Find(4), nullptr);
  EXPECT_EQ(panel.selectedSegment(), 4);
  EXPECT_EQ(model.GetTable().Find(4)->Name, "segment 4");
  // Give segment 4 some voxels, then remove it: the voxels go back to 0.
  auto slab = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InSlab(i, j, k) ? 1.0 : 0.0; });
  model.ApplyMask(slab, 4, lumen::ApplyMode::Replace, "slab");
  EXPECT_GT(model.CountVoxels(4), 0u);
  auto* table = panel.findChild<QTableWidget*>("SegmentTable");
  EXPECT_EQ(table->item(3, 4)->text().toULongLong(), model.CountVoxels(4));
  panel.selectSegment(4);
  remove->click();
  EXPECT_EQ(model.GetTable().Find(4), nullptr);
  EXPECT_EQ(model.CountVoxels(4), 0u);
  model.Undo();

  // Save and load: the table and the labels come back; a label without a segment gets one.
  EXPECT_EQ(panel.saveTable(QString::fromStdString(dir + "/table.json")), "");
  EXPECT_EQ(panel.saveLabels(QString::fromStdString(dir + "/labels.mha")), "");
  const std::vector<double> saved = Values(model.GetLabels());
  lumen::SegmentTable smaller = Table();
  smaller.Segments.resize(2);
  model.SetTable(smaller, "smaller");
  EXPECT_EQ(panel.loadLabels(QString::fromStdString(dir + "/labels.mha")), "");
  EXPECT_EQ(Values(model.GetLabels()), saved);
  EXPECT_FALSE(model.CanUndo()); // a new history
  ASSERT_NE(model.GetTable().Find(4), nullptr);
  EXPECT_EQ(model.GetTable().Find(4)->Name, "label 4");
  EXPECT_FALSE(model.GetTable().Find(4)->Visible); // the table had segments: added hidden
  EXPECT_EQ(model.GetTable().Find(3), nullptr);    // no voxels of 3: no segment made for it
  EXPECT_EQ(panel.loadTable(QString::fromStdString(dir + "/table.json")), "");
  ASSERT_EQ(model.GetTable().Segments.size(), 4u);
  EXPECT_EQ(model.GetTable().Find(4)->Name, "segment 4");
  // A map one voxel off in x is refused, or resampled by nearest label when asked.
  auto shifted = MakeVolume(Dims, Spacing, { { Origin[0] + Spacing[0], Origin[1], Origin[2] } },
    VTK_UNSIGNED_CHAR, [](int i, int, int) { return i == 5 ? 1.0 : 0.0; });
  lumen::WriteLabelMap(shifted, dir + "/shifted.mha");
  const QString shiftedPath = QString::fromStdString(dir + "/shifted.mha");
  EXPECT_TRUE(panel.loadLabels(shiftedPath).contains("grid"))
    << panel.loadLabels(shiftedPath).toStdString();
  EXPECT_EQ(panel.loadLabels(shiftedPath, true), "");
  EXPECT_EQ(model.LabelAt(6, 3, 3), 1);
  EXPECT_EQ(model.LabelAt(5, 3, 3), 0);
  EXPECT_EQ(model.CountVoxels(1), static_cast<std::size_t>(Dims[1] * Dims[2]));
  EXPECT_NE(panel.loadTable(QString::fromStdString(dir + "/missing.json")), "");
  EXPECT_NE(panel.loadLabels(QString::fromStdString(dir + "/table.json")), "");
}

// Load labels… reads on the panel's worker thread: the event loop runs meanwhile, the result is
// applied once the read has ended, and it equals the synchronous (command-line) load.
TEST(SegmentPanel, InteractiveLabelLoadRunsOnTheWorker)
{
  App();
  const std::string dir = Folder();
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  lumenSegmentPanel panel(model);
  const QString large = QString::fromStdString(WriteLargeLabels(dir));

  int ticksWhileLoading = 0;
  QTimer timer;
  timer.setInterval(5);
  QObject::connect(
    &timer, &QTimer::timeout, [&] { ticksWhileLoading += panel.isLoading() ? 1 : 0; });
  timer.start();
  ASSERT_EQ(panel.startLoadLabels(large, true), "");
  EXPECT_TRUE(panel.isLoading());
  EXPECT_TRUE(panel.findChild<QPushButton*>("CancelLoadLabels")->isVisibleTo(&panel));
  EXPECT_NE(panel.startLoadLabels(large, true), ""); // one read at a time
  EXPECT_EQ(model.CountVoxels(7), 0u);               // nothing applied before the read ends
  bool applied = false;
  QString message;
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  timer.stop();
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_GT(ticksWhileLoading, 0); // the GUI thread ran its timer during the read
  EXPECT_FALSE(panel.isLoading());
  EXPECT_FALSE(panel.findChild<QPushButton*>("CancelLoadLabels")->isVisibleTo(&panel));
  EXPECT_FALSE(model.CanUndo());
  ASSERT_NE(model.GetTable().Find(7), nullptr);
  EXPECT_EQ(model.GetTable().Find(7)->Name, "label 7");
  EXPECT_GT(model.CountVoxels(7), 0u);
  EXPECT_LT(model.CountVoxels(7), static_cast<std::size_t>(Dims[0] * Dims[1] * Dims[2]));
  const std::vector<double> interactive = Values(model.GetLabels());

  // The synchronous load (lumen --labels) is the same two parts: the same labels.
  model.Reset(image, nullptr, Table());
  EXPECT_EQ(panel.loadLabels(large, true), "");
  EXPECT_EQ(Values(model.GetLabels()), interactive);
  std::filesystem::remove(large.toStdString());
}

// A bad label map read on the worker reports its one-line error naming the file; the labels,
// the table and the volume stay as they were.
TEST(SegmentPanel, InteractiveLabelLoadErrorsKeepWhatWasLoaded)
{
  App();
  const std::string dir = Folder();
  auto image = Image();
  lumen::LabelEditModel model;
  model.Reset(image, nullptr, Table());
  lumenSegmentPanel panel(model);
  const std::string good = dir + "/good.mha";
  lumen::WriteLabelMap(MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
                         [](int i, int j, int k) { return InTube(i, j, k) ? 1.0 : 0.0; }),
    good);
  bool applied = false;
  QString message;
  ASSERT_EQ(panel.startLoadLabels(QString::fromStdString(good)), "");
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  ASSERT_TRUE(applied) << message.toStdString();
  const std::vector<double> labels = Values(model.GetLabels());
  const std::size_t segments = model.GetTable().Segments.size();
  ASSERT_GT(model.CountVoxels(1), 0u);

  const std::size_t voxels = static_cast<std::size_t>(Dims[0] * Dims[1] * Dims[2]);
  const std::string spacing = std::to_string(Spacing[0]) + " " + std::to_string(Spacing[1]) + " " +
    std::to_string(Spacing[2]);
  const std::string truncated = dir + "/truncated.mha";
  WriteMetaImage(truncated, Dims, spacing, voxels / 3, [](std::size_t) { return char(2); });
  const std::string flat = dir + "/zero-spacing.mha";
  WriteMetaImage(flat, Dims, "0.7 0 1.25", voxels, [](std::size_t) { return char(2); });
  for (const std::string& bad : { truncated, flat, dir + "/missing.mha" })
  {
    QString reported;
    const auto connection = QObject::connect(
      &panel, &lumenSegmentPanel::errorOccurred, [&](const QString& text) { reported = text; });
    ASSERT_EQ(panel.startLoadLabels(QString::fromStdString(bad)), "") << bad;
    ASSERT_TRUE(WaitForLabels(panel, applied, message)) << bad;
    QObject::disconnect(connection);
    EXPECT_FALSE(applied) << bad;
    EXPECT_TRUE(message.contains(QString::fromStdString(bad))) << message.toStdString();
    EXPECT_FALSE(message.contains('\n')) << message.toStdString();
    EXPECT_EQ(reported, message);
    EXPECT_EQ(model.GetImage(), image.Get()) << bad;
    EXPECT_EQ(Values(model.GetLabels()), labels) << bad;
    EXPECT_EQ(model.GetTable().Segments.size(), segments) << bad;
    EXPECT_EQ(model.CountVoxels(2), 0u) << bad;
  }
}

// A read whose volume is replaced meanwhile is dropped with a message; Cancel abandons a read
// and nothing is applied when its thread ends later.
TEST(SegmentPanel, InteractiveLabelLoadDropsStaleAndCancelledReads)
{
  App();
  const std::string dir = Folder();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentPanel panel(model);
  const QString large = QString::fromStdString(WriteLargeLabels(dir));

  ASSERT_EQ(panel.startLoadLabels(large, true), "");
  auto other = Image(); // a new volume (same grid) loaded while the labels are read
  model.Reset(other, nullptr, Table());
  bool applied = true;
  QString message;
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  EXPECT_FALSE(applied);
  EXPECT_TRUE(message.contains("the volume changed")) << message.toStdString();
  EXPECT_TRUE(message.startsWith(large)) << message.toStdString();
  EXPECT_EQ(model.GetImage(), other.Get());
  EXPECT_EQ(model.CountVoxels(7), 0u);

  ASSERT_EQ(panel.startLoadLabels(large, true), "");
  bool finished = false;
  const auto connection = QObject::connect(&panel, &lumenSegmentPanel::loadFinished,
    [&](bool ok, const QString& text)
    {
      finished = true;
      applied = ok;
      message = text;
    });
  panel.findChild<QPushButton*>("CancelLoadLabels")->click();
  QObject::disconnect(connection);
  EXPECT_TRUE(finished); // at once
  EXPECT_FALSE(applied);
  EXPECT_TRUE(message.contains("cancelled")) << message.toStdString();
  EXPECT_FALSE(panel.isLoading());
  QElapsedTimer timer;
  timer.start();
  while (timer.elapsed() < 3000)
  {
    App().processEvents(QEventLoop::AllEvents, 20);
  }
  EXPECT_EQ(model.CountVoxels(7), 0u); // the abandoned read ended unseen
  EXPECT_EQ(model.GetImage(), other.Get());
  std::filesystem::remove(large.toStdString());
}

// The segment tables and presets the docks load, at the input limits (16 MiB, 65535 segments;
// 65536 opacity and gradient points, 4096 colour points): read on the workers (the GUI thread's
// timer fires meanwhile), they load whole. The times are printed for the record, not asserted.
TEST(SegmentPanel, TablesAndPresetsAtTheInputLimitsLoadOnTheWorkers)
{
  App();
  const std::string dir = Folder();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentPanel panel(model);
  lumen::SegmentTable many;
  for (int id = 1; id <= 65535; ++id)
  {
    lumen::Segment s;
    s.Id = static_cast<std::uint16_t>(id);
    s.Name = "s" + std::to_string(id);
    s.Color = { { 0.5, 0.5, 0.5 } };
    s.TransferFunction.Color = { { 0, 1, 1, 1 }, { 1000, 1, 1, 1 } };
    s.TransferFunction.Opacity = { { 0, 0 }, { 1000, 1 } };
    many.Segments.push_back(s);
  }
  const std::string table = dir + "/many.json";
  lumen::WriteSegmentTableFile(many, table);
  {
    // Compact (no indentation), as a table at the size limit would be: 65535 segments in 16 MiB.
    std::ifstream in(table, std::ios::binary);
    std::string text(std::filesystem::file_size(table), '\0');
    in.read(&text[0], static_cast<std::streamsize>(text.size()));
    text.erase(std::remove_if(text.begin(), text.end(),
                 [](char c) { return c == ' ' || c == '\n' || c == '\r'; }),
      text.end());
    std::ofstream(table, std::ios::binary | std::ios::trunc) << text;
  }
  EXPECT_LE(std::filesystem::file_size(table), 16u << 20);
  QElapsedTimer clock;
  // The dock reads it on the worker: a timer on the GUI thread fires meanwhile.
  bool loading = false;
  int ticksWhileLoading = 0;
  QTimer ticker;
  ticker.setInterval(5);
  QObject::connect(&ticker, &QTimer::timeout, [&] { ticksWhileLoading += loading ? 1 : 0; });
  ticker.start();
  loading = true;
  clock.restart();
  ASSERT_EQ(panel.startLoadTable(QString::fromStdString(table)), "");
  EXPECT_NE(panel.startLoadLabels(QString::fromStdString(table)), ""); // one load at a time
  bool applied = false;
  QString message;
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  const qint64 tableMs = clock.elapsed();
  loading = false;
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_GT(ticksWhileLoading, 0);
  EXPECT_EQ(model.GetTable().Segments.size(), 65535u);
  EXPECT_EQ(panel.findChild<QTableWidget*>("SegmentTable")->rowCount(), 65535);

  lumen::Preset preset;
  for (int i = 0; i < 4096; ++i)
  {
    preset.Color.push_back({ i * 0.25, (i % 7) / 7.0, (i % 5) / 5.0, (i % 3) / 3.0 });
  }
  for (int i = 0; i < 65536; ++i)
  {
    preset.Opacity.push_back({ i * 0.015625, (i % 101) / 100.0 });
    preset.GradientOpacity.push_back({ i * 0.0078125, (i % 97) / 96.0 });
  }
  const std::string presetPath = dir + "/points.json";
  {
    std::ofstream out(presetPath, std::ios::binary);
    out << lumen::WritePreset(preset);
  }
  lumenTransferFunctionPanel tf;
  ticksWhileLoading = 0;
  loading = true;
  clock.restart();
  ASSERT_EQ(tf.startLoadPreset(QString::fromStdString(presetPath)), "");
  EXPECT_TRUE(tf.isLoadingPreset());
  ASSERT_TRUE(WaitForPreset(tf, applied, message));
  const qint64 presetMs = clock.elapsed();
  loading = false;
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_GT(ticksWhileLoading, 0);
  EXPECT_EQ(tf.preset().Opacity.size(), 65536u);
  EXPECT_EQ(tf.preset().GradientOpacity.size(), 65536u);
  EXPECT_EQ(tf.preset().Color.size(), 4096u);
  std::cout << "segment table " << std::filesystem::file_size(table)
            << " bytes, 65535 segments: " << tableMs << " ms; preset "
            << std::filesystem::file_size(presetPath) << " bytes at the point limits: " << presetMs
            << " ms (read on the worker and applied)\n";
}

// A bad segment table or preset read on the worker reports its error and changes nothing.
TEST(SegmentPanel, InteractiveTableAndPresetErrorsChangeNothing)
{
  App();
  const std::string dir = Folder();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentPanel panel(model);
  lumen::SegmentTable two = Table();
  two.Segments.resize(2);
  lumen::WriteSegmentTableFile(two, dir + "/two.json");
  const std::string bad = dir + "/bad.json";
  std::ofstream(bad) << "{ \"segments\": [ { \"id\": ";
  bool applied = false;
  QString message;
  ASSERT_EQ(panel.startLoadTable(QString::fromStdString(dir + "/two.json")), "");
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_EQ(model.GetTable().Segments.size(), 2u);
  const std::size_t steps = model.UndoCount();
  ASSERT_EQ(panel.startLoadTable(QString::fromStdString(bad)), "");
  ASSERT_TRUE(WaitForLabels(panel, applied, message));
  EXPECT_FALSE(applied);
  EXPECT_TRUE(message.contains(QString::fromStdString(bad))) << message.toStdString();
  EXPECT_EQ(model.GetTable().Segments.size(), 2u);
  EXPECT_EQ(model.UndoCount(), steps);

  lumenTransferFunctionPanel tf;
  lumen::Preset first;
  first.Color = { { 0, 1, 0, 0 }, { 100, 0, 1, 0 } };
  first.Opacity = { { 0, 0 }, { 100, 0.5 } };
  const std::string good = dir + "/first.json";
  std::ofstream(good) << lumen::WritePreset(first);
  ASSERT_EQ(tf.startLoadPreset(QString::fromStdString(good)), "");
  EXPECT_NE(tf.startLoadPreset(QString::fromStdString(good)), ""); // one load at a time
  ASSERT_TRUE(WaitForPreset(tf, applied, message));
  EXPECT_TRUE(applied) << message.toStdString();
  EXPECT_EQ(tf.preset().Opacity.size(), 2u);
  ASSERT_EQ(tf.startLoadPreset(QString::fromStdString(bad)), "");
  ASSERT_TRUE(WaitForPreset(tf, applied, message));
  EXPECT_FALSE(applied);
  EXPECT_TRUE(message.contains(QString::fromStdString(bad))) << message.toStdString();
  EXPECT_EQ(tf.preset().Opacity.size(), 2u);
  EXPECT_EQ(tf.preset().Color[1].G, 1.0);
}

TEST(SegmentationToolPanel, ThresholdAndGrowThroughThePanelEqualTheHeadlessCalls)
{
  App();
  auto image = Image();
  auto labels = MakeVolume(
    Dims, Spacing, Origin, VTK_UNSIGNED_CHAR, [](int, int, int k) { return k < 5 ? 3.0 : 0.0; });
  lumen::LabelEditModel model;
  model.Reset(image, labels, Table());
  lumenSegmentationToolPanel panel(model);
  lumen::LabelEditModel headless;
  headless.Reset(image, labels, Table());

  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Threshold;
  p.Lower = 800;
  p.Upper = 1000;
  panel.setParameters(p);
  panel.setTargetSegment(2);
  panel.setMode(lumen::ApplyMode::Add);
  EXPECT_EQ(panel.parameters().Lower, 800);
  EXPECT_EQ(panel.parameters().Operation, lumen::SegmentationOperation::Threshold);
  ASSERT_TRUE(panel.run());
  EXPECT_TRUE(panel.isRunning());
  bool ok = false;
  QString message;
  ASSERT_TRUE(WaitForTool(panel, ok, message));
  EXPECT_TRUE(ok) << message.toStdString();
  auto result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(headless, p.Operation, 0));
  lumen::ApplyToolResult(headless, p, result, 2, 0, lumen::ApplyMode::Add);
  EXPECT_EQ(Values(model.GetLabels()), Values(headless.GetLabels()));
  EXPECT_EQ(model.CountVoxels(2), headless.CountVoxels(2));
  EXPECT_GT(model.CountVoxels(2), 0u);

  // Grow from a seed picked for segment 1 (as ctrl + click does), replace mode.
  panel.setTargetSegment(1);
  const auto seed = World(12, 18, 15);
  panel.addSeed(seed[0] + 0.2, seed[1], seed[2] - 0.3);
  ASSERT_EQ(model.GetSeeds().size(), 1u);
  EXPECT_EQ(model.GetSeeds()[0].Segment, 1);
  EXPECT_EQ(model.GetSeeds()[0].Voxel, (std::array<int, 3>{ { 12, 18, 15 } }));
  p.Operation = lumen::SegmentationOperation::Grow;
  p.Lower = 300;
  p.Upper = 420;
  panel.setParameters(p);
  panel.setMode(lumen::ApplyMode::Replace);
  ASSERT_TRUE(panel.run());
  ASSERT_TRUE(WaitForTool(panel, ok, message));
  EXPECT_TRUE(ok) << message.toStdString();
  headless.AddSeed({ { seed[0] + 0.2, seed[1], seed[2] - 0.3 } }, 1);
  result = lumen::RunSegmentationTool(p, lumen::MakeToolInput(headless, p.Operation, 0));
  lumen::ApplyToolResult(headless, p, result, 1, 0, lumen::ApplyMode::Replace);
  EXPECT_EQ(Values(model.GetLabels()), Values(headless.GetLabels()));
  // Replace: segment 1 is the tube, taken from segment 3 in the first five slices too.
  std::size_t tube = 0;
  for (int k = 0; k < Dims[2]; ++k)
    for (int j = 0; j < Dims[1]; ++j)
      for (int i = 0; i < Dims[0]; ++i)
        tube += InTube(i, j, k);
  EXPECT_EQ(model.CountVoxels(1), tube);
  EXPECT_EQ(model.UndoCount(), 2u);
}

TEST(SegmentationToolPanel, ErrorsAndCancelChangeNothing)
{
  App();
  lumen::LabelEditModel model;
  model.Reset(MakeVolume({ { 96, 96, 96 } }, { { 1, 1, 1 } }, VTK_SHORT,
                [](int i, int j, int k) { return 1000 * Hash01(i, j, k, 1); }),
    nullptr, Table());
  lumenSegmentationToolPanel panel(model);
  bool ok = true;
  QString message;
  QObject::connect(&panel, &lumenSegmentationToolPanel::toolFinished,
    [&](bool success, const QString& text)
    {
      ok = success;
      message = text;
    });
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Grow;
  panel.setParameters(p);
  EXPECT_FALSE(panel.run()); // no seeds
  EXPECT_FALSE(ok);
  EXPECT_TRUE(message.contains("no seeds")) << message.toStdString();

  p.Operation = lumen::SegmentationOperation::Vesselness;
  p.Scales = { 1, 2, 3, 4 };
  p.Lower = 0;
  p.Upper = 1000;
  panel.setParameters(p);
  panel.setTargetSegment(1);
  ASSERT_TRUE(panel.run());
  EXPECT_FALSE(panel.run()); // one at a time
  panel.cancel();
  ASSERT_TRUE(WaitForTool(panel, ok, message));
  EXPECT_FALSE(ok);
  EXPECT_TRUE(message.contains("cancelled")) << message.toStdString();
  EXPECT_FALSE(model.CanUndo());
  EXPECT_EQ(model.CountVoxels(0), 96u * 96 * 96);
}

TEST(SegmentationToolPanel, ShowsTheRowsOfTheOperation)
{
  App();
  lumen::LabelEditModel model;
  model.Reset(Image(), nullptr, Table());
  lumenSegmentationToolPanel panel(model);
  const auto visible = [&panel](const char* name)
  { return panel.findChild<QWidget*>(name)->isVisibleTo(&panel); };
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Threshold;
  panel.setParameters(p);
  EXPECT_TRUE(visible("Lower"));
  EXPECT_FALSE(visible("Radius"));
  EXPECT_FALSE(visible("Source"));
  EXPECT_TRUE(visible("Target"));
  p.Operation = lumen::SegmentationOperation::Dilate;
  panel.setParameters(p);
  EXPECT_FALSE(visible("Lower"));
  EXPECT_TRUE(visible("Radius"));
  EXPECT_TRUE(visible("Source"));
  p.Operation = lumen::SegmentationOperation::Split;
  panel.setParameters(p);
  EXPECT_FALSE(visible("Target"));
  EXPECT_TRUE(visible("GradientScale"));
  p.Operation = lumen::SegmentationOperation::Grow;
  p.Confidence = true;
  panel.setParameters(p);
  EXPECT_FALSE(visible("Lower"));
  EXPECT_TRUE(visible("Multiplier"));
}

TEST(SliceOverlay, LabelColoursFollowTheTable)
{
  lumen::SliceScene scene(lumen::SliceOrientation::Axial);
  auto image = Image();
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InTube(i, j, k) ? 1.0
                                : InSlab(i, j, k)    ? 2.0
                                                     : 7.0; });
  scene.SetImage(image);
  lumen::SegmentTable table = Table();
  table.Segments[1].Visible = false;
  scene.SetLabels(labels, table);
  EXPECT_EQ(scene.GetLabelColor(0)[3], 0.0);
  EXPECT_EQ(scene.GetLabelColor(1), (std::array<double, 4>{ { 1.0, 0.2, 0.2, 1.0 } }));
  EXPECT_EQ(scene.GetLabelColor(2)[3], 0.0); // hidden
  EXPECT_EQ(scene.GetLabelColor(3)[3], 1.0);
  EXPECT_EQ(scene.GetLabelColor(7)[3], 0.0); // no segment
  scene.SetLabelOpacity(1.7);
  EXPECT_EQ(scene.GetLabelOpacity(), 1.0);
}

TEST(SliceOverlay, RendersSegmentsOverTheSliceAndCtrlClickPicksSeeds)
{
  lumen::test::EnsureDisplay();
  lumen::SliceScene scene(lumen::SliceOrientation::Axial);
  auto image = Image();
  auto labels = MakeVolume(Dims, Spacing, Origin, VTK_UNSIGNED_CHAR,
    [](int i, int j, int k) { return InTube(i, j, k) ? 1.0
                                : InSlab(i, j, k)    ? 2.0
                                                     : 0.0; });
  scene.SetImage(image);
  lumen::SegmentTable table = Table();
  table.Segments[1].Visible = false; // the slab (bone) hidden
  scene.SetLabels(labels, table);
  scene.SetLabelOpacity(0.5);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(300, 300);
  window->SetNumberOfLayers(2);
  window->AddRenderer(scene.GetRenderer());
  window->AddRenderer(scene.GetOverlayRenderer());
  window->Render();
  // The display position of a voxel centre on the cursor's plane.
  const auto displayOf = [&scene](int i, int j)
  {
    const auto c = scene.GetCursor();
    vtkRenderer* r = scene.GetRenderer();
    r->SetWorldPoint(Origin[0] + Spacing[0] * i, Origin[1] + Spacing[1] * j, c[2], 1.0);
    r->WorldToDisplay();
    const double* d = r->GetDisplayPoint();
    return std::array<int, 2>{ { static_cast<int>(std::lround(d[0])),
      static_cast<int>(std::lround(d[1])) } };
  };
  vtkNew<vtkUnsignedCharArray> pixels;
  window->GetPixelData(0, 0, 299, 299, 0, pixels, 0);
  const auto rgb = [&pixels](const std::array<int, 2>& p)
  {
    const vtkIdType at = 3 * (static_cast<vtkIdType>(p[1]) * 300 + p[0]);
    return std::array<int, 3>{ { pixels->GetValue(at), pixels->GetValue(at + 1),
      pixels->GetValue(at + 2) } };
  };
  const auto tube = rgb(displayOf(12, 18));  // vessel, red overlay over grey
  const auto slab = rgb(displayOf(31, 18));  // hidden bone: grey only
  const auto empty = rgb(displayOf(20, 30)); // unlabelled: grey only
  EXPECT_GT(tube[0], tube[1] + 60) << tube[0] << " " << tube[1];
  EXPECT_LE(std::abs(slab[0] - slab[1]), 2) << slab[0] << " " << slab[1];
  EXPECT_LE(std::abs(empty[0] - empty[1]), 2);
  EXPECT_GT(slab[0], empty[0] + 60); // the slab's 900 HU shows brighter than the background

  // Ctrl + click gives a seed at the picked point without moving the cursor; a plain click
  // moves the cursor.
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  vtkNew<lumenSliceInteractorStyle> style;
  style->SetScene(&scene);
  interactor->SetInteractorStyle(style);
  std::vector<std::array<double, 3>> seeds;
  int cursorMoves = 0;
  style->SetSeedPickedCallback([&seeds](const std::array<double, 3>& w) { seeds.push_back(w); });
  style->SetCursorMovedCallback([&cursorMoves](const std::array<double, 3>&) { ++cursorMoves; });
  const auto cursor = scene.GetCursor();
  const auto at = displayOf(12, 18);
  interactor->SetEventInformation(at[0], at[1], 1, 0);
  style->OnLeftButtonDown();
  style->OnLeftButtonUp();
  ASSERT_EQ(seeds.size(), 1u);
  EXPECT_EQ(cursorMoves, 0);
  EXPECT_EQ(scene.GetCursor(), cursor);
  EXPECT_NEAR(seeds[0][0], Origin[0] + Spacing[0] * 12, 0.3);
  EXPECT_NEAR(seeds[0][1], Origin[1] + Spacing[1] * 18, 0.3);
  EXPECT_NEAR(seeds[0][2], cursor[2], 1e-9);
  interactor->SetEventInformation(at[0], at[1], 0, 0);
  style->OnLeftButtonDown();
  style->OnLeftButtonUp();
  EXPECT_EQ(seeds.size(), 1u);
  EXPECT_EQ(cursorMoves, 1);
  style->SetScene(nullptr);
}

TEST(SegmentationToolPanel, PhantomVesselWorkflowOfTheReadme)
{
  // README "Vessel workflow", GUI steps 1-4 through the panels, on the phantom.
  App();
  const lumen::Phantom phantom = lumen::MakePhantom();
  lumen::LabelEditModel model;
  model.Reset(phantom.Image, nullptr, lumen::SegmentTable());
  lumenSegmentPanel segments(model);
  lumenSegmentationToolPanel tools(model);
  ASSERT_EQ(
    segments.loadTable(QString::fromStdString(lumen::SegmentTablePath("vessels-over-bone"))), "");
  bool ok = false;
  QString message;
  const auto run = [&](const lumen::SegmentationToolParameters& p, std::uint16_t target,
                     std::uint16_t source, lumen::ApplyMode mode)
  {
    tools.setParameters(p);
    tools.setTargetSegment(target);
    tools.setSourceSegment(source);
    tools.setMode(mode);
    ASSERT_TRUE(tools.run());
    ASSERT_TRUE(WaitForTool(tools, ok, message));
    ASSERT_TRUE(ok) << message.toStdString();
  };
  lumen::SegmentationToolParameters p;
  p.Operation = lumen::SegmentationOperation::Threshold;
  p.Lower = 200;
  p.Upper = 3071;
  run(p, 2, 0, lumen::ApplyMode::Replace);
  const std::size_t bright = model.CountVoxels(2);
  tools.setTargetSegment(3);
  double world[3];
  phantom.Image->TransformIndexToPhysicalPoint(128, 130, 136, world);
  tools.addSeed(world[0], world[1], world[2]);
  p.Operation = lumen::SegmentationOperation::Grow;
  p.Lower = 250;
  p.Upper = 600;
  run(p, 3, 0, lumen::ApplyMode::Add);
  p.Operation = lumen::SegmentationOperation::FillHoles;
  run(p, 3, 3, lumen::ApplyMode::Add);
  p.Operation = lumen::SegmentationOperation::KeepLargest;
  run(p, 3, 3, lumen::ApplyMode::Replace);
  EXPECT_EQ(model.UndoCount(), 5u); // the table, four tools

  // The vessels against the phantom's ground truth (3 vessel, 4 aneurysm): docs/segmentation.md
  // measured Dice 0.982 for this pipeline; bone keeps the rest of the bright voxels.
  const std::vector<double> truth = Values(phantom.Labels);
  const std::vector<double> ours = Values(model.GetLabels());
  std::size_t both = 0, inTruth = 0, inOurs = 0;
  for (std::size_t n = 0; n < truth.size(); ++n)
  {
    const bool t = truth[n] == 3 || truth[n] == 4, o = ours[n] == 3;
    both += t && o;
    inTruth += t;
    inOurs += o;
  }
  const double dice = 2.0 * both / (inTruth + inOurs);
  EXPECT_GT(dice, 0.98);
  EXPECT_EQ(model.CountVoxels(2) + model.CountVoxels(3), bright);
  EXPECT_GT(model.CountVoxels(2), 0u);
}
