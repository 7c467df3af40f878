#include "lumenTransferFunctionPanel.h"

#include "lumenBackgroundTask.h"
#include "lumenError.h"
#include "lumenScalarHistogram.h"
#include "lumenTransferFunctionEditor.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include <fstream>

namespace
{
// The gradient row's axis ends at this quantile of the magnitudes: the few sharpest edges
// would squeeze the rest into its first pixels.
constexpr double GradientQuantile = 0.99;
}

lumenTransferFunctionPanel::lumenTransferFunctionPanel(QWidget* parent)
  : QWidget(parent)
{
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  this->Editor = new lumenTransferFunctionEditor(this);
  this->Editor->setObjectName("VolumeTransferFunctionEditor");
  this->Editor->setMinimumHeight(210);
  layout->addWidget(this->Editor, 1);
  auto* buttons = new QVBoxLayout;
  this->LoadButton = new QPushButton(tr("Load preset…"), this);
  auto* load = this->LoadButton;
  auto* save = new QPushButton(tr("Save preset…"), this);
  load->setObjectName("LoadPreset");
  save->setObjectName("SavePreset");
  save->setToolTip(tr("Writes the edited function as a preset file (JSON)"));
  buttons->addWidget(load);
  buttons->addWidget(save);
  this->Status = new QLabel(this);
  this->Status->setObjectName("TransferFunctionStatus");
  this->Status->setWordWrap(true);
  this->Status->setMaximumWidth(220);
  buttons->addWidget(this->Status);
  this->CancelLoadButton = new QPushButton(tr("Cancel loading"), this);
  this->CancelLoadButton->setObjectName("CancelLoadPreset");
  this->CancelLoadButton->hide();
  buttons->addWidget(this->CancelLoadButton);
  buttons->addStretch(1);
  this->LoadTask = new lumenBackgroundTask(this);
  connect(
    this->LoadTask, &lumenBackgroundTask::finished, this, &lumenTransferFunctionPanel::PresetRead);
  connect(this->CancelLoadButton, &QPushButton::clicked, this,
    &lumenTransferFunctionPanel::cancelLoadPreset);
  layout->addLayout(buttons);

  // Once per gesture (a drag when released): lumen-raycast re-renders the phantom in 2 to 6 s
  // on two busy cores, too slow to follow the mouse.
  connect(this->Editor, &lumenTransferFunctionEditor::editFinished, this,
    &lumenTransferFunctionPanel::Apply);
  connect(save, &QPushButton::clicked, this,
    [this]
    {
      QString path =
        QFileDialog::getSaveFileName(this, tr("Save preset"), QString(), tr("Presets (*.json)"));
      if (path.isEmpty())
      {
        return;
      }
      if (QFileInfo(path).suffix().isEmpty())
      {
        path += ".json";
      }
      const QString error = this->savePreset(path);
      this->Status->setText(error.isEmpty() ? tr("Saved %1").arg(path) : error);
    });
  connect(load, &QPushButton::clicked, this,
    [this]
    {
      const QString path =
        QFileDialog::getOpenFileName(this, tr("Load preset"), QString(), tr("Presets (*.json)"));
      const QString error = path.isEmpty() ? QString() : this->startLoadPreset(path);
      if (!error.isEmpty())
      {
        this->Status->setText(error);
      }
    });
}

lumenTransferFunctionPanel::~lumenTransferFunctionPanel()
{
  // A read still running is abandoned, unheard, rather than waited for (it cannot stop).
  this->LoadTask->disconnect(this);
  this->LoadTask->abandon();
}

void lumenTransferFunctionPanel::setApplier(Applier applier)
{
  this->Apply_ = std::move(applier);
}

void lumenTransferFunctionPanel::setPreset(const lumen::Preset& preset)
{
  this->Applied = preset;
  this->Editor->setPreset(preset);
  this->Status->clear();
}

const lumen::Preset& lumenTransferFunctionPanel::preset() const
{
  return this->Editor->preset();
}

void lumenTransferFunctionPanel::setImage(vtkImageData* image)
{
  lumen::ScalarHistogram histogram, gradient;
  if (image)
  {
    try
    {
      histogram = lumen::ComputeScalarHistogram(image, 256);
      gradient = lumen::ComputeGradientMagnitudeHistogram(image, 128, GradientQuantile);
    }
    catch (const lumen::Error& e)
    {
      this->Status->setText(tr("No histogram: %1").arg(QString::fromUtf8(e.what())));
    }
  }
  this->Editor->setHistogram(histogram);
  this->Editor->setGradientHistogram(gradient);
}

void lumenTransferFunctionPanel::Apply(const lumen::Preset& preset)
{
  try
  {
    if (this->Apply_)
    {
      this->Apply_(preset);
    }
    this->Applied = preset;
    this->Status->clear();
  }
  catch (const lumen::Error& e)
  {
    this->Editor->setPreset(this->Applied);
    this->Status->setText(tr("Not applied: %1").arg(QString::fromUtf8(e.what())));
  }
}

QString lumenTransferFunctionPanel::savePreset(const QString& path)
{
  lumen::Preset preset = this->Editor->preset();
  preset.Name = QFileInfo(path).completeBaseName().toStdString();
  std::ofstream out(path.toStdString(), std::ios::binary | std::ios::trunc);
  out << lumen::WritePreset(preset);
  out.close();
  if (!out)
  {
    return tr("%1: cannot write the preset").arg(path);
  }
  return QString();
}

QString lumenTransferFunctionPanel::loadPreset(const QString& path)
{
  lumen::Preset preset;
  try
  {
    preset = lumen::ReadPresetFile(path.toStdString());
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  return this->ApplyLoaded(preset);
}

QString lumenTransferFunctionPanel::ApplyLoaded(const lumen::Preset& preset)
{
  try
  {
    if (this->Apply_)
    {
      this->Apply_(preset);
    }
    this->setPreset(preset);
  }
  catch (const lumen::Error& e)
  {
    return QString::fromUtf8(e.what());
  }
  return QString();
}

struct lumenTransferFunctionPanel::PendingPreset
{
  QString Path;
  lumen::Preset Result;
};

QString lumenTransferFunctionPanel::startLoadPreset(const QString& path)
{
  if (this->LoadTask->isRunning())
  {
    return tr("%1: a preset is being loaded already").arg(path);
  }
  auto pending = std::make_shared<PendingPreset>();
  pending->Path = path;
  const std::string file = path.toStdString();
  this->LoadTask->start([pending, file](const lumenBackgroundTask::Progress&)
    { pending->Result = lumen::ReadPresetFile(file); },
    path);
  this->Pending = pending;
  this->LoadButton->setEnabled(false);
  this->CancelLoadButton->show();
  this->Status->setText(tr("Loading %1…").arg(path));
  return QString();
}

bool lumenTransferFunctionPanel::isLoadingPreset() const
{
  return this->LoadTask->isRunning();
}

void lumenTransferFunctionPanel::cancelLoadPreset()
{
  this->LoadTask->abandon(); // finished(false, true, "") now; nothing when idle
}

void lumenTransferFunctionPanel::PresetRead(bool ok, bool cancelled, const QString& error)
{
  const std::shared_ptr<PendingPreset> pending = std::move(this->Pending);
  this->LoadButton->setEnabled(true);
  this->CancelLoadButton->hide();
  if (!pending)
  {
    return;
  }
  QString message = cancelled
    ? tr("%1: loading cancelled; the preset is unchanged").arg(pending->Path)
    : (ok ? this->ApplyLoaded(pending->Result) : error);
  this->Status->setText(message.isEmpty() ? tr("Preset from %1").arg(pending->Path) : message);
  emit this->presetLoadFinished(message.isEmpty(), message);
}
