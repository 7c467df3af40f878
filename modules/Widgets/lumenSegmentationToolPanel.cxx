#include "lumenSegmentationToolPanel.h"

#include "lumenBackgroundTask.h"
#include "lumenError.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStringList>
#include <QVBoxLayout>

#include <vtkImageData.h>

#include <initializer_list>

namespace
{
using Op = lumen::SegmentationOperation;

QDoubleSpinBox* Box(
  QWidget* parent, double low, double high, int decimals, double value, const char* name)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setValue(value);
  box->setObjectName(name);
  return box;
}

bool Is(Op op, std::initializer_list<Op> ops)
{
  for (Op o : ops)
  {
    if (o == op)
    {
      return true;
    }
  }
  return false;
}
}

lumenSegmentationToolPanel::lumenSegmentationToolPanel(
  lumen::LabelEditModel& model, QWidget* parent)
  : QWidget(parent)
  , Model(model)
  , Task(new lumenBackgroundTask(this))
{
  auto* layout = new QVBoxLayout(this);
  this->Form = new QFormLayout;
  layout->addLayout(this->Form);
  this->Operation = new QComboBox(this);
  this->Operation->setObjectName("Operation");
  for (Op op : lumen::SegmentationOperations())
  {
    this->Operation->addItem(lumen::ToString(op), static_cast<int>(op));
  }
  this->Target = new QComboBox(this);
  this->Target->setObjectName("Target");
  this->Mode = new QComboBox(this);
  this->Mode->setObjectName("Mode");
  for (lumen::ApplyMode m :
    { lumen::ApplyMode::Replace, lumen::ApplyMode::Add, lumen::ApplyMode::Remove })
  {
    this->Mode->addItem(lumen::ToString(m), static_cast<int>(m));
  }
  this->Source = new QComboBox(this);
  this->Source->setObjectName("Source");
  this->Lower = Box(this, -1e7, 1e7, 1, 250, "Lower");
  this->Upper = Box(this, -1e7, 1e7, 1, 600, "Upper");
  this->Center = Box(this, -1e7, 1e7, 1, 400, "Center");
  this->Width = Box(this, 0, 1e7, 1, 300, "Width");
  this->Confidence = new QCheckBox(tr("confidence interval instead of the range"), this);
  this->Confidence->setObjectName("Confidence");
  this->Multiplier = Box(this, 0.01, 100, 2, 2.5, "Multiplier");
  this->Iterations = new QSpinBox(this);
  this->Iterations->setObjectName("Iterations");
  this->Iterations->setRange(0, 100);
  this->Iterations->setValue(4);
  this->Connectivity = new QComboBox(this);
  this->Connectivity->setObjectName("Connectivity");
  this->Connectivity->addItem("6", 6);
  this->Connectivity->addItem("26", 26);
  this->Scales = new QLineEdit("1.5,2.5,4", this);
  this->Scales->setObjectName("Scales");
  this->Scales->setToolTip(tr("Gaussian scales in mm, comma-separated"));
  this->C = Box(this, 0, 1e6, 1, 60, "C");
  this->C->setToolTip(tr("Frangi's c in intensity units; 0 picks half the largest structureness"));
  this->Response = Box(this, 0, 1, 3, 0.05, "Response");
  this->Radius = Box(this, 0.01, 100, 2, 1.0, "Radius");
  this->Shape = new QComboBox(this);
  this->Shape->setObjectName("Shape");
  this->Shape->addItem(tr("ball"));
  this->Shape->addItem(tr("box"));
  this->Count = new QSpinBox(this);
  this->Count->setObjectName("Count");
  this->Count->setRange(1, 1000);
  this->MinimumVolume = Box(this, 0, 1e9, 1, 10, "MinimumVolume");
  this->GradientScale = Box(this, 0.01, 100, 2, 1.0, "GradientScale");

  this->Form->addRow(tr("Operation"), this->Operation);
  this->Form->addRow(tr("Into segment"), this->Target);
  this->Form->addRow(tr("Mode"), this->Mode);
  this->Form->addRow(tr("Source segment"), this->Source);
  this->Form->addRow(tr("Lower"), this->Lower);
  this->Form->addRow(tr("Upper"), this->Upper);
  this->Form->addRow(tr("Centre"), this->Center);
  this->Form->addRow(tr("Width"), this->Width);
  this->Form->addRow(QString(), this->Confidence);
  this->Form->addRow(tr("k (σ)"), this->Multiplier);
  this->Form->addRow(tr("Iterations"), this->Iterations);
  this->Form->addRow(tr("Connectivity"), this->Connectivity);
  this->Form->addRow(tr("Scales (mm)"), this->Scales);
  this->Form->addRow(tr("c"), this->C);
  this->Form->addRow(tr("Response above"), this->Response);
  this->Form->addRow(tr("Radius (mm)"), this->Radius);
  this->Form->addRow(tr("Shape"), this->Shape);
  this->Form->addRow(tr("Components"), this->Count);
  this->Form->addRow(tr("Min. volume (mm³)"), this->MinimumVolume);
  this->Form->addRow(tr("Gradient scale (mm)"), this->GradientScale);

  auto* seeds = new QHBoxLayout;
  this->SeedCount = new QLabel(this);
  this->SeedCount->setWordWrap(true);
  this->ClearSeeds = new QPushButton(tr("Clear seeds"), this);
  seeds->addWidget(this->SeedCount, 1);
  seeds->addWidget(this->ClearSeeds);
  layout->addLayout(seeds);

  auto* runRow = new QHBoxLayout;
  this->RunButton = new QPushButton(tr("Run"), this);
  this->CancelButton = new QPushButton(tr("Cancel"), this);
  this->CancelButton->setEnabled(false);
  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 1000);
  this->Progress->setValue(0);
  this->Progress->setTextVisible(false);
  runRow->addWidget(this->RunButton);
  runRow->addWidget(this->Progress, 1);
  runRow->addWidget(this->CancelButton);
  layout->addLayout(runRow);
  this->Status = new QLabel(this);
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);
  layout->addStretch(1);

  connect(this->Operation, QOverload<int>::of(&QComboBox::currentIndexChanged), this,
    &lumenSegmentationToolPanel::ShowRows);
  connect(this->Confidence, &QCheckBox::toggled, this, &lumenSegmentationToolPanel::ShowRows);
  connect(this->ClearSeeds, &QPushButton::clicked, this, [this] { this->Model.ClearSeeds(); });
  connect(this->RunButton, &QPushButton::clicked, this, [this] { this->run(); });
  connect(this->CancelButton, &QPushButton::clicked, this, &lumenSegmentationToolPanel::cancel);
  connect(this->Task, &lumenBackgroundTask::progressed, this->Progress, &QProgressBar::setValue);
  connect(this->Task, &lumenBackgroundTask::finished, this, &lumenSegmentationToolPanel::Finished);

  this->Observer = this->Model.AddObserver([this](unsigned changes) { this->Refresh(changes); });
  this->Refresh(~0u);
  this->ShowRows();
}

lumenSegmentationToolPanel::~lumenSegmentationToolPanel()
{
  this->Model.RemoveObserver(this->Observer);
}

void lumenSegmentationToolPanel::Refresh(unsigned changes)
{
  using Model = lumen::LabelEditModel;
  if (changes & Model::TableChanged)
  {
    const std::uint16_t target = this->targetSegment();
    const std::uint16_t source = this->sourceSegment();
    this->Target->clear();
    this->Source->clear();
    this->Source->addItem(tr("every labelled voxel"), 0u);
    for (const lumen::Segment& s : this->Model.GetTable().Segments)
    {
      const QString text = QString("%1 %2").arg(s.Id).arg(QString::fromStdString(s.Name));
      this->Target->addItem(text, static_cast<unsigned>(s.Id));
      this->Source->addItem(text, static_cast<unsigned>(s.Id));
    }
    this->setTargetSegment(target);
    this->setSourceSegment(source);
  }
  if (changes & (Model::SeedsChanged | Model::TableChanged))
  {
    const auto& seeds = this->Model.GetSeeds();
    QStringList where;
    for (const lumen::EditSeed& s : seeds)
    {
      where << QString("(%1, %2, %3)→%4")
                 .arg(s.Voxel[0])
                 .arg(s.Voxel[1])
                 .arg(s.Voxel[2])
                 .arg(s.Segment);
    }
    this->SeedCount->setText(seeds.empty()
        ? tr("No seeds: ctrl + click in a slice view adds one for the target segment")
        : tr("%n seed(s): %1", "", static_cast<int>(seeds.size())).arg(where.join(", ")));
    this->ClearSeeds->setEnabled(!seeds.empty());
  }
  if (changes & Model::ImageChanged)
  {
    this->RunButton->setEnabled(this->Model.GetImage() != nullptr && !this->isRunning());
  }
}

void lumenSegmentationToolPanel::ShowRows()
{
  const Op op = static_cast<Op>(this->Operation->currentData().toInt());
  const bool confidence = this->Confidence->isChecked();
  const auto show = [this](QWidget* field, bool visible)
  {
    field->setVisible(visible);
    if (QWidget* label = this->Form->labelForField(field))
    {
      label->setVisible(visible);
    }
  };
  const bool labelOp = !lumen::TakesImage(op);
  show(this->Target, !Is(op, { Op::Split, Op::Components }));
  show(this->Mode, !Is(op, { Op::Split, Op::Components }));
  show(this->Source, labelOp);
  const bool range = Is(op, { Op::Threshold, Op::Vesselness }) || (op == Op::Grow && !confidence);
  show(this->Lower, range);
  show(this->Upper, range);
  show(this->Center, op == Op::Window);
  show(this->Width, op == Op::Window);
  show(this->Confidence, op == Op::Grow);
  show(this->Multiplier, op == Op::Grow && confidence);
  show(this->Iterations, op == Op::Grow && confidence);
  show(this->Connectivity,
    Is(op, { Op::Grow, Op::Components, Op::KeepLargest, Op::RemoveIslands, Op::Split }));
  show(this->Scales, op == Op::Vesselness);
  show(this->C, op == Op::Vesselness);
  show(this->Response, op == Op::Vesselness);
  show(this->Radius, Is(op, { Op::Dilate, Op::Erode, Op::Open, Op::Close }));
  show(this->Shape, Is(op, { Op::Dilate, Op::Erode, Op::Open, Op::Close }));
  show(this->Count, Is(op, { Op::Components, Op::KeepLargest }));
  show(this->MinimumVolume, op == Op::RemoveIslands);
  show(this->GradientScale, op == Op::Split);
}

lumen::SegmentationToolParameters lumenSegmentationToolPanel::parameters() const
{
  lumen::SegmentationToolParameters p;
  p.Operation = static_cast<Op>(this->Operation->currentData().toInt());
  p.Lower = this->Lower->value();
  p.Upper = this->Upper->value();
  p.Center = this->Center->value();
  p.Width = this->Width->value();
  p.Confidence = this->Confidence->isChecked();
  p.Multiplier = this->Multiplier->value();
  p.Iterations = this->Iterations->value();
  p.Connectivity26 = this->Connectivity->currentData().toInt() == 26;
  p.Scales.clear();
  for (const QString& part : this->Scales->text().split(',', Qt::SkipEmptyParts))
  {
    bool ok = false;
    const double v = part.trimmed().toDouble(&ok);
    // A malformed entry is passed on as 0, which Vesselness refuses with its own message.
    p.Scales.push_back(ok ? v : 0.0);
  }
  p.C = this->C->value();
  p.ResponseThreshold = this->Response->value();
  p.Radius = this->Radius->value();
  p.Box = this->Shape->currentIndex() == 1;
  p.Count = this->Count->value();
  p.MinimumVolume = this->MinimumVolume->value();
  p.GradientScale = this->GradientScale->value();
  return p;
}

void lumenSegmentationToolPanel::setParameters(const lumen::SegmentationToolParameters& p)
{
  this->Operation->setCurrentIndex(this->Operation->findData(static_cast<int>(p.Operation)));
  this->Lower->setValue(p.Lower);
  this->Upper->setValue(p.Upper);
  this->Center->setValue(p.Center);
  this->Width->setValue(p.Width);
  this->Confidence->setChecked(p.Confidence);
  this->Multiplier->setValue(p.Multiplier);
  this->Iterations->setValue(p.Iterations);
  this->Connectivity->setCurrentIndex(p.Connectivity26 ? 1 : 0);
  QStringList scales;
  for (double s : p.Scales)
  {
    scales << QString::number(s);
  }
  this->Scales->setText(scales.join(','));
  this->C->setValue(p.C);
  this->Response->setValue(p.ResponseThreshold);
  this->Radius->setValue(p.Radius);
  this->Shape->setCurrentIndex(p.Box ? 1 : 0);
  this->Count->setValue(p.Count);
  this->MinimumVolume->setValue(p.MinimumVolume);
  this->GradientScale->setValue(p.GradientScale);
  this->ShowRows();
}

std::uint16_t lumenSegmentationToolPanel::targetSegment() const
{
  return static_cast<std::uint16_t>(this->Target->currentData().toUInt());
}

void lumenSegmentationToolPanel::setTargetSegment(std::uint16_t id)
{
  const int index = this->Target->findData(static_cast<unsigned>(id));
  this->Target->setCurrentIndex(index >= 0 ? index : 0);
}

std::uint16_t lumenSegmentationToolPanel::sourceSegment() const
{
  return static_cast<std::uint16_t>(this->Source->currentData().toUInt());
}

void lumenSegmentationToolPanel::setSourceSegment(std::uint16_t id)
{
  const int index = this->Source->findData(static_cast<unsigned>(id));
  this->Source->setCurrentIndex(index >= 0 ? index : 0);
}

lumen::ApplyMode lumenSegmentationToolPanel::mode() const
{
  return static_cast<lumen::ApplyMode>(this->Mode->currentData().toInt());
}

void lumenSegmentationToolPanel::setMode(lumen::ApplyMode mode)
{
  this->Mode->setCurrentIndex(this->Mode->findData(static_cast<int>(mode)));
}

void lumenSegmentationToolPanel::addSeed(double x, double y, double z)
{
  if (!this->Model.GetImage())
  {
    return;
  }
  const std::uint16_t segment = this->targetSegment();
  if (segment == 0)
  {
    this->Status->setText(tr("Add a segment first: a seed stands for the target segment"));
    return;
  }
  try
  {
    this->Model.AddSeed({ { x, y, z } }, segment);
  }
  catch (const lumen::Error& e)
  {
    this->Status->setText(QString::fromUtf8(e.what()));
  }
}

bool lumenSegmentationToolPanel::run()
{
  if (this->isRunning())
  {
    return false;
  }
  const lumen::SegmentationToolParameters p = this->parameters();
  const std::uint16_t target = this->targetSegment();
  const bool needsTarget = !Is(p.Operation, { Op::Split, Op::Components });
  QString error;
  lumen::SegmentationToolInput input;
  try
  {
    if (needsTarget && !this->Model.GetTable().Find(target))
    {
      throw lumen::Error(
        std::string(lumen::ToString(p.Operation)) + ": choose the segment the result goes into");
    }
    input = lumen::MakeToolInput(this->Model, p.Operation, this->sourceSegment());
  }
  catch (const lumen::Error& e)
  {
    error = QString::fromUtf8(e.what());
  }
  if (!error.isEmpty())
  {
    this->Status->setText(error);
    emit this->toolFinished(false, error);
    return false;
  }
  this->Running = p;
  this->RunningTarget = target;
  this->RunningSource = this->sourceSegment();
  this->RunningMode = this->mode();
  this->RunningImage = this->Model.GetImage();
  auto result = std::make_shared<lumen::SegmentationToolResult>();
  this->Result = result;
  this->Progress->setValue(0);
  this->Status->setText(tr("Running %1…").arg(lumen::ToString(p.Operation)));
  this->SetRunning(true);
  // The input holds its own references and copies; the model is not touched off this thread.
  this->Task->start([p, input, result](const lumenBackgroundTask::Progress& progress)
    { *result = lumen::RunSegmentationTool(p, input, progress); });
  return true;
}

void lumenSegmentationToolPanel::cancel()
{
  this->Task->cancel();
  this->Status->setText(tr("Cancelling…"));
}

bool lumenSegmentationToolPanel::isRunning() const
{
  return this->Task->isRunning();
}

void lumenSegmentationToolPanel::SetRunning(bool running)
{
  this->RunButton->setEnabled(!running && this->Model.GetImage());
  this->CancelButton->setEnabled(running);
}

void lumenSegmentationToolPanel::Finished(bool ok, bool cancelled, const QString& error)
{
  this->SetRunning(false);
  const std::shared_ptr<lumen::SegmentationToolResult> result = std::move(this->Result);
  const vtkSmartPointer<vtkImageData> image = std::move(this->RunningImage);
  const QString name = lumen::ToString(this->Running.Operation);
  QString message;
  if (cancelled)
  {
    message = tr("%1 cancelled; nothing changed").arg(name);
  }
  else if (!ok)
  {
    message = error;
  }
  else if (image != this->Model.GetImage())
  {
    ok = false;
    message = tr("%1: the volume changed while it ran; the result is dropped").arg(name);
  }
  else
  {
    try
    {
      const std::size_t changed = lumen::ApplyToolResult(this->Model, this->Running, *result,
        this->RunningTarget, this->RunningSource, this->RunningMode);
      message = tr("%1; %2 voxels changed")
                  .arg(QString::fromStdString(result->Summary))
                  .arg(static_cast<qulonglong>(changed));
    }
    catch (const lumen::Error& e)
    {
      ok = false;
      message = QString::fromUtf8(e.what());
    }
  }
  if (!ok)
  {
    this->Progress->setValue(0);
  }
  this->Status->setText(message);
  emit this->toolFinished(ok, message);
}
