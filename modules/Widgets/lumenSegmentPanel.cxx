#include "lumenSegmentPanel.h"

#include "lumenBackgroundTask.h"
#include "lumenError.h"
#include "lumenLabelEditModel.h"
#include "lumenLabelMap.h"
#include "lumenScalarHistogram.h"
#include "lumenSegmentTransferFunction.h"
#include "lumenTransferFunctionEditor.h"
#include "lumenVolumeFileReader.h"
#include "private/lumenLabelLoad.h"

#include <QAction>
#include <QCheckBox>
#include <QColorDialog>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <functional>
#include <map>
#include <set>

namespace
{
enum Column
{
  VisibleColumn,
  ColorColumn,
  IdColumn,
  NameColumn,
  VoxelsColumn,
  ColumnCount
};

enum Field
{
  PeakField,
  RampField,
  ShadeField
};

QColor ToQColor(const std::array<double, 3>& c)
{
  return QColor::fromRgbF(c[0], c[1], c[2]);
}

QDoubleSpinBox* ValueBox(QWidget* parent, double low, double high, int decimals, double step)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  return box;
}
}

lumenSegmentPanel::lumenSegmentPanel(lumen::LabelEditModel& model, QWidget* parent)
  : QWidget(parent)
  , Model(model)
{
  auto* layout = new QVBoxLayout(this);
  this->Table = new QTableWidget(0, ColumnCount, this);
  this->Table->setObjectName("SegmentTable");
  this->Table->setHorizontalHeaderLabels(
    { tr("Show"), tr("Colour"), tr("Id"), tr("Name"), tr("Voxels") });
  this->Table->verticalHeader()->hide();
  this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
  this->Table->setSelectionMode(QAbstractItemView::SingleSelection);
  this->Table->horizontalHeader()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
  this->Table->setMinimumHeight(150);
  layout->addWidget(this->Table);

  auto* buttons = new QHBoxLayout;
  this->AddButton = new QPushButton(tr("Add"), this);
  this->RemoveButton = new QPushButton(tr("Remove"), this);
  this->AddButton->setToolTip(tr("A new segment with the next free id"));
  this->RemoveButton->setToolTip(tr("Removes the selected segment and clears its voxels"));
  buttons->addWidget(this->AddButton);
  buttons->addWidget(this->RemoveButton);
  auto* undo = new QPushButton(tr("Undo"), this);
  auto* redo = new QPushButton(tr("Redo"), this);
  buttons->addWidget(undo);
  buttons->addWidget(redo);
  layout->addLayout(buttons);

  layout->addWidget(this->CreateTransferFunctionBox());

  auto* overlayRow = new QHBoxLayout;
  overlayRow->addWidget(new QLabel(tr("Slice overlay opacity"), this));
  this->Overlay = new QSlider(Qt::Horizontal, this);
  this->Overlay->setObjectName("OverlayOpacity");
  this->Overlay->setRange(0, 100);
  this->Overlay->setValue(50);
  overlayRow->addWidget(this->Overlay);
  layout->addLayout(overlayRow);

  auto* files = new QGridLayout;
  this->LoadTableButton = new QPushButton(tr("Load table…"), this);
  auto* saveTable = new QPushButton(tr("Save table…"), this);
  this->LoadLabelsButton = new QPushButton(tr("Load labels…"), this);
  auto* saveLabels = new QPushButton(tr("Save labels…"), this);
  files->addWidget(this->LoadTableButton, 0, 0);
  files->addWidget(saveTable, 0, 1);
  files->addWidget(this->LoadLabelsButton, 1, 0);
  files->addWidget(saveLabels, 1, 1);
  this->Resample = new QCheckBox(tr("Resample labels of another grid (nearest label)"), this);
  this->Resample->setObjectName("ResampleLabels");
  files->addWidget(this->Resample, 2, 0, 1, 2);
  layout->addLayout(files);
  this->Status = new QLabel(this);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  this->CancelLoadButton = new QPushButton(tr("Cancel loading"), this);
  this->CancelLoadButton->setObjectName("CancelLoadLabels");
  this->CancelLoadButton->setToolTip(
    tr("Stops waiting for the label map (its reader cannot stop; the labels stay as they are)"));
  this->CancelLoadButton->hide();
  layout->addWidget(this->CancelLoadButton);
  this->LoadTask = new lumenBackgroundTask(this);
  connect(this->LoadTask, &lumenBackgroundTask::finished, this, &lumenSegmentPanel::ReadEnded);
  connect(this->CancelLoadButton, &QPushButton::clicked, this, &lumenSegmentPanel::cancelLoad);
  layout->addStretch(1);

  this->CreateUndoActions(undo, redo);
  this->ConnectSegmentControls();
  connect(
    this->LoadTableButton, &QPushButton::clicked, this, [this] { this->ChooseAndLoad(true); });
  connect(
    this->LoadLabelsButton, &QPushButton::clicked, this, [this] { this->ChooseAndLoad(false); });
  connect(saveTable, &QPushButton::clicked, this, [this] { this->ChooseAndSave(true); });
  connect(saveLabels, &QPushButton::clicked, this, [this] { this->ChooseAndSave(false); });

  this->Observer = this->Model.AddObserver([this](unsigned changes) { this->Refresh(changes); });
  this->Refresh(~0u);
}

QGroupBox* lumenSegmentPanel::CreateTransferFunctionBox()
{
  auto* tf = new QGroupBox(tr("Transfer function of the selected segment"), this);
  auto* form = new QFormLayout(tf);
  this->Peak = ValueBox(tf, 0.0, 1.0, 3, 0.05);
  this->Peak->setObjectName("PeakOpacity");
  this->Peak->setToolTip(tr("Scales the segment's opacity points so that the largest is this"));
  this->Lower = ValueBox(tf, -1e7, 1e7, 1, 10.0);
  this->Lower->setObjectName("RampLower");
  this->Upper = ValueBox(tf, -1e7, 1e7, 1, 10.0);
  this->Upper->setObjectName("RampUpper");
  const QString rampTip =
    tr("Opacity 0 up to Lower, rising to the peak at Upper; editing replaces the opacity points");
  this->Lower->setToolTip(rampTip);
  this->Upper->setToolTip(rampTip);
  this->Shade = new QCheckBox(tr("Shading"), tf);
  this->Shade->setObjectName("Shade");
  form->addRow(tr("Opacity"), this->Peak);
  form->addRow(tr("Ramp lower"), this->Lower);
  form->addRow(tr("Ramp upper"), this->Upper);
  form->addRow(QString(), this->Shade);
  this->Editor = new lumenTransferFunctionEditor(tf);
  this->Editor->setObjectName("SegmentTransferFunctionEditor");
  this->Editor->setMinimumHeight(230);
  form->addRow(this->Editor);
  this->HistogramNote = new QLabel(tf);
  this->HistogramNote->setObjectName("SegmentHistogramNote");
  this->HistogramNote->setWordWrap(true);
  form->addRow(this->HistogramNote);
  return tf;
}

void lumenSegmentPanel::CreateUndoActions(QPushButton* undo, QPushButton* redo)
{
  this->UndoAction = new QAction(tr("&Undo"), this);
  this->UndoAction->setShortcut(QKeySequence::Undo);
  this->RedoAction = new QAction(tr("&Redo"), this);
  this->RedoAction->setShortcut(QKeySequence::Redo);
  connect(this->UndoAction, &QAction::triggered, this, [this] { this->Model.Undo(); });
  connect(this->RedoAction, &QAction::triggered, this, [this] { this->Model.Redo(); });
  connect(undo, &QPushButton::clicked, this->UndoAction, &QAction::trigger);
  connect(redo, &QPushButton::clicked, this->RedoAction, &QAction::trigger);
  connect(this->UndoAction, &QAction::changed, undo,
    [this, undo] { undo->setEnabled(this->UndoAction->isEnabled()); });
  connect(this->RedoAction, &QAction::changed, redo,
    [this, redo] { redo->setEnabled(this->RedoAction->isEnabled()); });
}

void lumenSegmentPanel::ConnectSegmentControls()
{
  connect(this->Table, &QTableWidget::cellChanged, this, &lumenSegmentPanel::CellChanged);
  connect(this->Table, &QTableWidget::cellClicked, this, &lumenSegmentPanel::CellClicked);
  connect(
    this->Table, &QTableWidget::itemSelectionChanged, this, &lumenSegmentPanel::RefreshEditor);
  connect(this->AddButton, &QPushButton::clicked, this,
    [this]
    {
      try
      {
        double range[2] = { 0, 1 };
        if (vtkImageData* image = this->Model.GetImage())
        {
          image->GetScalarRange(range);
        }
        const int n = static_cast<int>(this->Model.GetTable().Segments.size()) + 1;
        const auto color = lumen::DefaultSegmentColor(n);
        const std::uint16_t id = this->Model.AddSegment("segment " + std::to_string(n), color,
          lumen::DefaultSegmentFunction(range[0], range[1], color));
        this->selectSegment(id);
      }
      catch (const lumen::Error& e)
      {
        emit this->errorOccurred(QString::fromUtf8(e.what()));
      }
    });
  connect(this->RemoveButton, &QPushButton::clicked, this,
    [this]
    {
      if (const std::uint16_t id = this->selectedSegment())
      {
        this->Model.RemoveSegment(id);
      }
    });
  connect(this->Peak, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this] { this->EditSelected("opacity", PeakField); });
  connect(this->Lower, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this] { this->EditSelected("opacity ramp", RampField); });
  connect(this->Upper, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this] { this->EditSelected("opacity ramp", RampField); });
  connect(
    this->Shade, &QCheckBox::toggled, this, [this] { this->EditSelected("shading", ShadeField); });
  connect(
    this->Editor, &lumenTransferFunctionEditor::editFinished, this, &lumenSegmentPanel::EditPoints);
  connect(this->Overlay, &QSlider::valueChanged, this,
    [this](int value) { emit this->overlayOpacityChanged(value / 100.0); });
}

lumenSegmentPanel::~lumenSegmentPanel()
{
  // A read still running is abandoned, unheard (the task waits for it at most 5 s), rather than
  // waited for to its end: the readers cannot stop.
  this->LoadTask->disconnect(this);
  this->LoadTask->abandon();
  this->Model.RemoveObserver(this->Observer);
}

std::uint16_t lumenSegmentPanel::selectedSegment() const
{
  const QList<QTableWidgetItem*> items = this->Table->selectedItems();
  if (items.isEmpty())
  {
    return 0;
  }
  const QTableWidgetItem* id = this->Table->item(items.first()->row(), IdColumn);
  return id ? static_cast<std::uint16_t>(id->data(Qt::UserRole).toUInt()) : 0;
}

void lumenSegmentPanel::selectSegment(std::uint16_t id)
{
  for (int row = 0; row < this->Table->rowCount(); ++row)
  {
    if (this->Table->item(row, IdColumn)->data(Qt::UserRole).toUInt() == id)
    {
      this->Table->selectRow(row);
      return;
    }
  }
}

void lumenSegmentPanel::Refresh(unsigned changes)
{
  using Model = lumen::LabelEditModel;
  this->UndoAction->setEnabled(this->Model.CanUndo());
  this->RedoAction->setEnabled(this->Model.CanRedo());
  this->UndoAction->setText(this->Model.CanUndo()
      ? tr("&Undo %1").arg(QString::fromStdString(this->Model.UndoText()))
      : tr("&Undo"));
  this->RedoAction->setText(this->Model.CanRedo()
      ? tr("&Redo %1").arg(QString::fromStdString(this->Model.RedoText()))
      : tr("&Redo"));
  this->setEnabled(this->Model.GetImage() != nullptr);
  if (changes & (Model::LabelsChanged | Model::ImageChanged))
  {
    this->HistogramSegment = 0; // the segment's voxels or the volume changed
  }
  if (!(changes & (Model::TableChanged | Model::LabelsChanged)))
  {
    return;
  }
  const std::uint16_t selected = this->selectedSegment();
  const std::map<std::uint16_t, std::size_t> counts = lumen::CountLabels(this->Model.GetLabels());
  const lumen::SegmentTable& table = this->Model.GetTable();
  this->Updating = true;
  this->Table->setRowCount(static_cast<int>(table.Segments.size()));
  for (int row = 0; row < this->Table->rowCount(); ++row)
  {
    const lumen::Segment& s = table.Segments[static_cast<std::size_t>(row)];
    auto* visible = new QTableWidgetItem;
    visible->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsUserCheckable);
    visible->setCheckState(s.Visible ? Qt::Checked : Qt::Unchecked);
    auto* color = new QTableWidgetItem;
    color->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    color->setBackground(ToQColor(s.Color));
    color->setToolTip(lumen::HasUniformColor(s.TransferFunction)
        ? tr("Click to choose the colour (of the list, the slice overlay and the 3D rendering)")
        : tr("Click to choose the colour of the list and the slice overlay; the 3D colours are "
             "the transfer function's own points (edit them in the segment's function editor "
             "below)"));
    auto* id = new QTableWidgetItem(QString::number(s.Id));
    id->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    id->setData(Qt::UserRole, static_cast<unsigned>(s.Id));
    auto* name = new QTableWidgetItem(QString::fromStdString(s.Name));
    name->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
    const auto count = counts.find(s.Id);
    auto* voxels = new QTableWidgetItem(
      QString::number(count == counts.end() ? 0 : static_cast<qulonglong>(count->second)));
    voxels->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    this->Table->setItem(row, VisibleColumn, visible);
    this->Table->setItem(row, ColorColumn, color);
    this->Table->setItem(row, IdColumn, id);
    this->Table->setItem(row, NameColumn, name);
    this->Table->setItem(row, VoxelsColumn, voxels);
  }
  this->Updating = false;
  this->selectSegment(selected);
  this->RefreshEditor();
}

void lumenSegmentPanel::RefreshEditor()
{
  const lumen::Segment* s = this->Model.GetTable().Find(this->selectedSegment());
  this->RemoveButton->setEnabled(s != nullptr);
  for (QWidget* w : std::initializer_list<QWidget*>{
         this->Peak, this->Lower, this->Upper, this->Shade, this->Editor })
  {
    w->setEnabled(s != nullptr);
  }
  if (!s)
  {
    this->HistogramSegment = 0;
    this->Editor->setHistogram({});
    this->HistogramNote->clear();
    return;
  }
  if (s->Id != this->HistogramSegment)
  {
    this->RefreshHistogram();
  }
  const lumen::OpacityRamp ramp = lumen::OpacityRampOf(s->TransferFunction);
  this->Updating = true;
  this->Peak->setValue(ramp.Peak);
  this->Lower->setValue(ramp.Lower);
  this->Upper->setValue(ramp.Upper);
  this->Shade->setChecked(s->TransferFunction.Shade);
  this->Editor->setPreset(s->TransferFunction);
  this->Updating = false;
}

void lumenSegmentPanel::RefreshHistogram()
{
  const std::uint16_t id = this->selectedSegment();
  this->HistogramSegment = id;
  vtkImageData* image = this->Model.GetImage();
  lumen::ScalarHistogram histogram;
  QString note;
  try
  {
    if (image && id)
    {
      histogram = lumen::ComputeScalarHistogram(image, 256, this->Model.GetLabels(), id);
      note = tr("Histogram of the segment's %1 voxels").arg(histogram.Total);
      if (histogram.Total == 0)
      {
        histogram = lumen::ComputeScalarHistogram(image, 256);
        note = tr("Histogram of the whole volume (the segment has no voxels)");
      }
    }
  }
  catch (const lumen::Error& e)
  {
    histogram = {};
    note = tr("No histogram: %1").arg(QString::fromUtf8(e.what()));
  }
  this->Editor->setHistogram(histogram);
  this->HistogramNote->setText(note);
  // The gradient row: the whole volume's magnitudes (up to their 0.99 quantile), once a volume.
  if (image != this->GradientImage || (image && image->GetMTime() != this->GradientImageTime))
  {
    this->GradientImage = image;
    this->GradientImageTime = image ? image->GetMTime() : 0;
    lumen::ScalarHistogram gradient;
    try
    {
      if (image)
      {
        gradient = lumen::ComputeGradientMagnitudeHistogram(image, 128, 0.99);
      }
    }
    catch (const lumen::Error&)
    {
      // The scalar histogram above reported the same problem.
    }
    this->Editor->setGradientHistogram(gradient);
  }
}

void lumenSegmentPanel::EditPoints(const lumen::Preset& edited)
{
  if (this->Updating)
  {
    return;
  }
  lumen::SegmentTable table = this->Model.GetTable();
  lumen::Segment* s = table.Find(this->selectedSegment());
  if (!s)
  {
    return;
  }
  s->TransferFunction.Color = edited.Color;
  s->TransferFunction.Opacity = edited.Opacity;
  s->TransferFunction.GradientOpacity = edited.GradientOpacity;
  this->Model.SetTable(table, "transfer function of " + s->Name);
}

void lumenSegmentPanel::CellChanged(int row, int column)
{
  if (this->Updating || row < 0 || row >= this->Table->rowCount())
  {
    return;
  }
  lumen::SegmentTable table = this->Model.GetTable();
  lumen::Segment& s = table.Segments[static_cast<std::size_t>(row)];
  if (column == VisibleColumn)
  {
    const bool visible = this->Table->item(row, column)->checkState() == Qt::Checked;
    if (visible == s.Visible)
    {
      return;
    }
    s.Visible = visible;
    this->Model.SetTable(table, (visible ? "show " : "hide ") + s.Name);
  }
  else if (column == NameColumn)
  {
    const std::string name = this->Table->item(row, column)->text().toStdString();
    if (name == s.Name)
    {
      return;
    }
    s.Name = name;
    this->Model.SetTable(table, "rename segment " + std::to_string(s.Id));
  }
}

void lumenSegmentPanel::CellClicked(int row, int column)
{
  if (column != ColorColumn || row < 0 || row >= this->Table->rowCount())
  {
    return;
  }
  const lumen::Segment& s = this->Model.GetTable().Segments[static_cast<std::size_t>(row)];
  const std::uint16_t id = s.Id;
  const QColor color =
    QColorDialog::getColor(ToQColor(s.Color), this, tr("Colour of %1").arg(s.Name.c_str()));
  if (color.isValid())
  {
    this->setSegmentColor(id, color);
  }
}

void lumenSegmentPanel::setSegmentColor(std::uint16_t id, const QColor& color)
{
  lumen::SegmentTable table = this->Model.GetTable();
  lumen::Segment* s = table.Find(id);
  if (!s)
  {
    return;
  }
  lumen::SetSegmentColor(*s, { { color.redF(), color.greenF(), color.blueF() } });
  this->Model.SetTable(table, "colour of " + s->Name);
}

void lumenSegmentPanel::EditSelected(const char* what, int field)
{
  if (this->Updating)
  {
    return;
  }
  lumen::SegmentTable table = this->Model.GetTable();
  lumen::Segment* s = table.Find(this->selectedSegment());
  if (!s)
  {
    return;
  }
  lumen::Preset& tf = s->TransferFunction;
  switch (field)
  {
    case PeakField:
      lumen::SetPeakOpacity(tf, this->Peak->value());
      break;
    case RampField:
      lumen::SetOpacityRamp(
        tf, { this->Lower->value(), this->Upper->value(), this->Peak->value() });
      break;
    case ShadeField:
      tf.Shade = this->Shade->isChecked();
      break;
  }
  this->Model.SetTable(table, std::string(what) + " of " + s->Name);
}

QString lumenSegmentPanel::loadTable(const QString& path)
{
  try
  {
    const lumen::SegmentTable table = lumen::ReadSegmentTableFile(path.toStdString());
    this->Model.SetTable(table, "load " + path.toStdString());
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  this->Status->setText(tr("Segments from %1").arg(path));
  return QString();
}

QString lumenSegmentPanel::saveTable(const QString& path) const
{
  try
  {
    lumen::WriteSegmentTableFile(this->Model.GetTable(), path.toStdString());
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  return QString();
}

QString lumenSegmentPanel::loadLabels(const QString& path, bool resample)
{
  vtkImageData* image = this->Model.GetImage();
  if (!image)
  {
    return tr("%1: no volume to label").arg(path);
  }
  lumen::LabelLoad load;
  try
  {
    load = lumen::ReadLabelLoad(path.toStdString(), lumen::CopyGeometry(image), resample);
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  return this->ApplyLabels(path, load);
}

QString lumenSegmentPanel::ApplyLabels(const QString& path, const lumen::LabelLoad& load)
{
  vtkImageData* image = this->Model.GetImage();
  try
  {
    // Labels the table lacks get segments, added to the table as it is now (edits made while a
    // map was being read are kept).
    double range[2];
    image->GetScalarRange(range);
    this->Model.Reset(image, load.Labels,
      lumen::AddLabelSegments(this->Model.GetTable(), load.Ids, range), path.toStdString());
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  QString status = tr("Labels from %1 (a new undo history)").arg(path);
  for (const std::string& warning : load.Warnings)
  {
    status += tr("; warning: %1").arg(QString::fromStdString(warning));
  }
  this->Status->setText(status);
  return QString();
}

struct lumenSegmentPanel::PendingLoad
{
  QString Path;
  bool Table = false;                   // a segment table, else a label map
  vtkSmartPointer<vtkImageData> Volume; // the volume a label map is read for
  std::function<void(PendingLoad&)> Read;
  lumen::LabelLoad Labels;
  lumen::SegmentTable Segments;
};

QString lumenSegmentPanel::startLoadLabels(const QString& path, bool resample)
{
  vtkImageData* image = this->Model.GetImage();
  if (!image)
  {
    return tr("%1: no volume to label").arg(path);
  }
  if (this->LoadTask->isRunning())
  {
    return tr("%1: a file is being loaded already").arg(path);
  }
  auto pending = std::make_shared<PendingLoad>();
  pending->Path = path;
  pending->Volume = image;
  // The worker reads for a geometry-only copy: it never touches the live volume or the model.
  const vtkSmartPointer<vtkImageData> geometry = lumen::CopyGeometry(image);
  const std::string file = path.toStdString();
  pending->Read = [geometry, file, resample](PendingLoad& p)
  { p.Labels = lumen::ReadLabelLoad(file, geometry, resample); };
  this->StartRead(pending, tr("Loading labels from %1…").arg(path));
  return QString();
}

QString lumenSegmentPanel::startLoadTable(const QString& path)
{
  if (this->LoadTask->isRunning())
  {
    return tr("%1: a file is being loaded already").arg(path);
  }
  auto pending = std::make_shared<PendingLoad>();
  pending->Path = path;
  pending->Table = true;
  const std::string file = path.toStdString();
  pending->Read = [file](PendingLoad& p) { p.Segments = lumen::ReadSegmentTableFile(file); };
  this->StartRead(pending, tr("Loading segments from %1…").arg(path));
  return QString();
}

void lumenSegmentPanel::StartRead(const std::shared_ptr<PendingLoad>& pending, const QString& label)
{
  this->LoadTask->start(
    [pending](const lumenBackgroundTask::Progress&) { pending->Read(*pending); }, pending->Path);
  this->Pending = pending;
  this->LoadTableButton->setEnabled(false);
  this->LoadLabelsButton->setEnabled(false);
  this->CancelLoadButton->show();
  this->Status->setText(label);
  emit this->loadStarted();
}

bool lumenSegmentPanel::isLoading() const
{
  return this->LoadTask->isRunning();
}

void lumenSegmentPanel::cancelLoad()
{
  this->LoadTask->abandon(); // finished(false, true, "") now; nothing when idle
}

void lumenSegmentPanel::ReadEnded(bool ok, bool cancelled, const QString& error)
{
  const std::shared_ptr<PendingLoad> pending = std::move(this->Pending);
  this->LoadTableButton->setEnabled(true);
  this->LoadLabelsButton->setEnabled(true);
  this->CancelLoadButton->hide();
  if (!pending)
  {
    return;
  }
  QString message;
  if (cancelled)
  {
    message = tr("%1: loading cancelled; nothing changed").arg(pending->Path);
  }
  else if (!ok)
  {
    message = error;
  }
  else if (pending->Table)
  {
    try
    {
      this->Model.SetTable(pending->Segments, "load " + pending->Path.toStdString());
      this->Status->setText(tr("Segments from %1").arg(pending->Path));
    }
    catch (const lumen::Error& e)
    {
      message = QString::fromUtf8(e.what());
    }
  }
  else if (this->Model.GetImage() != pending->Volume.Get())
  {
    message = tr("%1: the volume changed while the labels were read; they were not applied")
                .arg(pending->Path);
  }
  else
  {
    message = this->ApplyLabels(pending->Path, pending->Labels);
  }
  if (!message.isEmpty())
  {
    this->Status->setText(message);
    if (!cancelled)
    {
      emit this->errorOccurred(message);
    }
  }
  emit this->loadFinished(message.isEmpty(), message);
}

QString lumenSegmentPanel::saveLabels(const QString& path) const
{
  try
  {
    if (!this->Model.GetLabels())
    {
      throw lumen::Error(path.toStdString() + ": no label map to save");
    }
    lumen::WriteLabelMap(this->Model.GetLabels(), path.toStdString());
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  return QString();
}

void lumenSegmentPanel::ChooseAndLoad(bool table)
{
  const QString path = table
    ? QFileDialog::getOpenFileName(
        this, tr("Load segment table"), QString(), tr("Segment tables (*.json)"))
    : QFileDialog::getOpenFileName(this, tr("Load label map"), QString(),
        tr("Label maps (%1)").arg(QString::fromUtf8(lumen::VolumeFilePatterns())));
  if (path.isEmpty())
  {
    return;
  }
  const QString error =
    table ? this->startLoadTable(path) : this->startLoadLabels(path, this->Resample->isChecked());
  if (!error.isEmpty())
  {
    this->Status->setText(error);
    emit this->errorOccurred(error);
  }
}

void lumenSegmentPanel::ChooseAndSave(bool table)
{
  const QString path = table ? QFileDialog::getSaveFileName(this, tr("Save segment table"),
                                 QString(), tr("Segment tables (*.json)"))
                             : QFileDialog::getSaveFileName(this, tr("Save label map"), QString(),
                                 tr("Label maps (*.mha *.vti *.nii *.nii.gz)"));
  if (path.isEmpty())
  {
    return;
  }
  const QString error = table ? this->saveTable(path) : this->saveLabels(path);
  this->Status->setText(error.isEmpty() ? tr("Saved %1").arg(path) : error);
  if (!error.isEmpty())
  {
    emit this->errorOccurred(error);
  }
}
