#include "lumenRenderSettingsPanel.h"

#include "lumenBuiltinRenderingMethods.h"
#include "lumenVolumeScene.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QStringList>
#include <QVBoxLayout>

#include <vtkImageData.h>

#include <algorithm>
#include <functional>

namespace
{
// The data of a list's "preset default" entry; the others hold their enum value.
constexpr int PresetDefault = -1;

// The early-termination opacity offered when the user first leaves the mapper's default.
constexpr double SuggestedEarlyTermination = 0.95;

const lumen::BlendMode Blends[] = { lumen::BlendMode::Composite, lumen::BlendMode::MaximumIntensity,
  lumen::BlendMode::MinimumIntensity, lumen::BlendMode::AverageIntensity,
  lumen::BlendMode::Additive, lumen::BlendMode::IsoSurface };
const lumen::Interpolation Interpolations[] = { lumen::Interpolation::Nearest,
  lumen::Interpolation::Linear, lumen::Interpolation::Cubic };
const lumen::Classification Classifications[] = { lumen::Classification::Pre,
  lumen::Classification::Post };
const lumen::GradientMode Gradients[] = { lumen::GradientMode::Central,
  lumen::GradientMode::Forward };

template <class Enum>
int Data(Enum value)
{
  return static_cast<int>(value);
}

// Adds an entry for each mode, with the enum value as its data.
template <class Enum, std::size_t N>
void AddModes(QComboBox* combo, const Enum (&modes)[N])
{
  for (Enum mode : modes)
  {
    combo->addItem(QString::fromUtf8(lumen::ToString(mode)), Data(mode));
  }
}

void Select(QComboBox* combo, int data)
{
  combo->setCurrentIndex(combo->findData(data));
}

/**
 * Enables the entries of a list that `supported` accepts (by their data) and disables the others
 * with a tooltip naming the mapper. Returns the texts of the disabled entries.
 */
QStringList MarkEntries(QComboBox* combo, const std::function<bool(int)>& supported,
  const QString& mapper, int& enabledCount)
{
  auto* model = qobject_cast<QStandardItemModel*>(combo->model());
  QStringList lacking;
  enabledCount = 0;
  for (int i = 0; i < combo->count(); ++i)
  {
    const bool ok = supported(combo->itemData(i).toInt());
    if (QStandardItem* item = model ? model->item(i) : nullptr)
    {
      item->setEnabled(ok);
      item->setToolTip(ok ? QString()
                          : lumenRenderSettingsPanel::tr("Mapper %1 does not support %2.")
                              .arg(mapper, item->text()));
    }
    if (ok)
    {
      ++enabledCount;
    }
    else
    {
      lacking << combo->itemText(i);
    }
  }
  return lacking;
}

// The tooltip of a control whose feature the mapper lacks.
QString Lacks(const QString& mapper, const QString& what)
{
  return lumenRenderSettingsPanel::tr("Mapper %1 does not support %2.").arg(mapper, what);
}

QLabel* NewLabel(const QString& text, QWidget* parent)
{
  auto* label = new QLabel(text, parent);
  label->setWordWrap(true);
  return label;
}
}

lumenRenderSettingsPanel::lumenRenderSettingsPanel(QWidget* parent)
  : QWidget(parent)
{
  this->CreateControls();
  this->UpdateControls();
}

lumenRenderSettingsPanel::~lumenRenderSettingsPanel() = default;

void lumenRenderSettingsPanel::CreateControls()
{
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(this->CreateMethodBox());
  layout->addWidget(this->CreateBlendingBox());
  layout->addWidget(this->CreateSamplingBox());
  layout->addWidget(this->CreateShadingBox());
  layout->addWidget(this->CreateSlicingBox());

  this->Error = NewLabel(QString(), this);
  this->Error->setObjectName("error");
  this->Error->setStyleSheet("color: #d04040;");
  this->Error->setTextInteractionFlags(Qt::TextSelectableByMouse);
  this->Error->hide();
  layout->addWidget(this->Error);
  layout->addStretch(1);

  for (QLabel* label : { this->BlendLabel, this->IsoLabel, this->EarlyTerminationLabel,
         this->SampleDistanceLabel, this->ImageSampleDistanceLabel, this->InterpolationLabel,
         this->ClassificationLabel, this->ShadeLabel, this->GradientLabel, this->SlicesLabel })
  {
    this->ToolTips[label] = QString();
  }

  // User changes only: combo boxes report `activated` and check boxes `clicked`; a spin box's
  // valueChanged also follows UpdateControls, which the Updating flag filters out.
  this->ConnectBlending();
  this->ConnectSampling();
  this->ConnectShading();
  this->ConnectSlicing();
}

// The mapper list and the chosen mapper's description.
QGroupBox* lumenRenderSettingsPanel::CreateMethodBox()
{
  auto* methodBox = new QGroupBox(tr("Rendering method"), this);
  auto* methodForm = new QFormLayout(methodBox);
  this->Mapper = new QComboBox(methodBox);
  this->Mapper->setObjectName("mapper");
  const lumen::RenderingMethodRegistry& registry = lumen::BuiltinRenderingMethods();
  for (const std::string& name : registry.Names())
  {
    const QString text = QString::fromStdString(name);
    this->Mapper->addItem(text, text);
    this->Mapper->setItemData(this->Mapper->count() - 1,
      QString::fromStdString(registry.Get(name).Description), Qt::ToolTipRole);
  }
  methodForm->addRow(tr("Mapper:"), this->Mapper);
  this->MapperDescription = NewLabel(QString(), methodBox);
  this->MapperDescription->setObjectName("mapperDescription");
  methodForm->addRow(this->MapperDescription);
  return methodBox;
}

// Blend, iso-value, early termination and back-to-front compositing.
QGroupBox* lumenRenderSettingsPanel::CreateBlendingBox()
{
  auto* blendBox = new QGroupBox(tr("Blending"), this);
  auto* blendForm = new QFormLayout(blendBox);
  this->BlendLabel = NewLabel(tr("Blend:"), blendBox);
  this->Blend = new QComboBox(blendBox);
  this->Blend->setObjectName("blend");
  this->Blend->addItem(QString(), PresetDefault);
  AddModes(this->Blend, Blends);
  this->ToolTips[this->Blend] = tr("How the samples along a ray are combined (--blend)");
  blendForm->addRow(this->BlendLabel, this->Blend);

  this->IsoLabel = NewLabel(tr("Iso-value:"), blendBox);
  this->IsoValue = new QDoubleSpinBox(blendBox);
  this->IsoValue->setObjectName("isoValue");
  this->IsoValue->setRange(-1e9, 1e9);
  this->IsoValue->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  this->IsoValue->setKeyboardTracking(false);
  this->ToolTips[this->IsoValue] = tr("The scalar value of the isosurface (--iso)");
  blendForm->addRow(this->IsoLabel, this->IsoValue);

  this->EarlyTerminationLabel = NewLabel(tr("Early termination:"), blendBox);
  auto* earlyTermination = new QWidget(blendBox);
  auto* earlyTerminationLayout = new QVBoxLayout(earlyTermination);
  earlyTerminationLayout->setContentsMargins(0, 0, 0, 0);
  this->EarlyTerminationDefault = new QCheckBox(tr("mapper default"), earlyTermination);
  this->EarlyTerminationDefault->setObjectName("earlyTerminationDefault");
  this->EarlyTermination = new QDoubleSpinBox(earlyTermination);
  this->EarlyTermination->setObjectName("earlyTermination");
  this->EarlyTermination->setRange(0.5, 1.0);
  this->EarlyTermination->setDecimals(3);
  this->EarlyTermination->setSingleStep(0.01);
  this->EarlyTermination->setKeyboardTracking(false);
  this->EarlyTermination->setValue(SuggestedEarlyTermination);
  earlyTerminationLayout->addWidget(this->EarlyTerminationDefault);
  earlyTerminationLayout->addWidget(this->EarlyTermination);
  this->ToolTips[this->EarlyTerminationDefault] =
    tr("Front-to-back compositing stops at the mapper's own opacity threshold");
  this->ToolTips[this->EarlyTermination] =
    tr("Front-to-back compositing stops at this opacity, 0.5 to 1 (--early-termination)");
  blendForm->addRow(this->EarlyTerminationLabel, earlyTermination);

  this->BackToFront = new QCheckBox(tr("Composite back to front"), blendBox);
  this->BackToFront->setObjectName("backToFront");
  this->ToolTips[this->BackToFront] =
    tr("Composite back to front instead of front to back, to verify (--back-to-front)");
  blendForm->addRow(this->BackToFront);
  return blendBox;
}

// Sample distance, image sample distance, interpolation and jitter.
QGroupBox* lumenRenderSettingsPanel::CreateSamplingBox()
{
  auto* samplingBox = new QGroupBox(tr("Sampling"), this);
  auto* samplingForm = new QFormLayout(samplingBox);
  this->SampleDistanceLabel = NewLabel(tr("Sample distance:"), samplingBox);
  auto* sampleDistance = new QWidget(samplingBox);
  auto* sampleDistanceLayout = new QVBoxLayout(sampleDistance);
  sampleDistanceLayout->setContentsMargins(0, 0, 0, 0);
  this->SampleDistanceDefault =
    new QCheckBox(tr("default (half the smallest spacing)"), sampleDistance);
  this->SampleDistanceDefault->setObjectName("sampleDistanceDefault");
  this->SampleDistance = new QDoubleSpinBox(sampleDistance);
  this->SampleDistance->setObjectName("sampleDistance");
  this->SampleDistance->setRange(0.001, 1000.0);
  this->SampleDistance->setDecimals(3);
  this->SampleDistance->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
  this->SampleDistance->setSuffix(tr(" mm"));
  this->SampleDistance->setKeyboardTracking(false);
  sampleDistanceLayout->addWidget(this->SampleDistanceDefault);
  sampleDistanceLayout->addWidget(this->SampleDistance);
  this->ToolTips[this->SampleDistanceDefault] =
    tr("Step along the ray of half the smallest voxel spacing, the same for every mapper");
  this->ToolTips[this->SampleDistance] = tr("Step along the ray in mm (--sample-distance)");
  samplingForm->addRow(this->SampleDistanceLabel, sampleDistance);

  this->ImageSampleDistanceLabel = NewLabel(tr("Image sample distance:"), samplingBox);
  this->ImageSampleDistance = new QSpinBox(samplingBox);
  this->ImageSampleDistance->setObjectName("imageSampleDistance");
  this->ImageSampleDistance->setRange(1, 16);
  this->ImageSampleDistance->setSuffix(tr(" px"));
  this->ImageSampleDistance->setKeyboardTracking(false);
  this->ToolTips[this->ImageSampleDistance] =
    tr("One ray per N×N pixels, upsampled; 1 casts a ray per pixel (--image-sample-distance)");
  samplingForm->addRow(this->ImageSampleDistanceLabel, this->ImageSampleDistance);

  this->InterpolationLabel = NewLabel(tr("Interpolation:"), samplingBox);
  this->InterpolationMode = new QComboBox(samplingBox);
  this->InterpolationMode->setObjectName("interpolation");
  this->InterpolationMode->addItem(QString(), PresetDefault);
  AddModes(this->InterpolationMode, Interpolations);
  this->ToolTips[this->InterpolationMode] =
    tr("How the volume is sampled between voxel centres (--interpolation)");
  samplingForm->addRow(this->InterpolationLabel, this->InterpolationMode);

  this->Jitter = new QCheckBox(tr("Jitter the ray start"), samplingBox);
  this->Jitter->setObjectName("jitter");
  this->ToolTips[this->Jitter] =
    tr("Deterministic per-pixel offset of the ray start, against wood-grain artefacts (--jitter)");
  samplingForm->addRow(this->Jitter);
  return samplingBox;
}

// Classification, pre-integration, shading and gradient.
QGroupBox* lumenRenderSettingsPanel::CreateShadingBox()
{
  auto* shadingBox = new QGroupBox(tr("Classification and shading"), this);
  auto* shadingForm = new QFormLayout(shadingBox);
  this->ClassificationLabel = NewLabel(tr("Classification:"), shadingBox);
  this->ClassificationMode = new QComboBox(shadingBox);
  this->ClassificationMode->setObjectName("classification");
  AddModes(this->ClassificationMode, Classifications);
  this->ToolTips[this->ClassificationMode] =
    tr("pre: classify the voxels, then interpolate; post: interpolate, then classify "
       "(--classification)");
  shadingForm->addRow(this->ClassificationLabel, this->ClassificationMode);
  this->PreIntegration = new QCheckBox(tr("Pre-integrated classification"), shadingBox);
  this->PreIntegration->setObjectName("preIntegration");
  this->ToolTips[this->PreIntegration] =
    tr("Classify each segment or slab by the values at its front and back (Engel, Kraus and "
       "Ertl), against the artefacts of steep transfer functions at coarse steps "
       "(--pre-integration)");
  shadingForm->addRow(this->PreIntegration);

  this->ShadeLabel = NewLabel(tr("Shading:"), shadingBox);
  this->Shade = new QComboBox(shadingBox);
  this->Shade->setObjectName("shade");
  this->Shade->addItem(QString(), PresetDefault);
  this->Shade->addItem(tr("on"), 1);
  this->Shade->addItem(tr("off"), 0);
  this->ToolTips[this->Shade] = tr("Gradient shading of the samples (--shade, --no-shade)");
  shadingForm->addRow(this->ShadeLabel, this->Shade);

  this->GradientLabel = NewLabel(tr("Gradient:"), shadingBox);
  this->Gradient = new QComboBox(shadingBox);
  this->Gradient->setObjectName("gradient");
  AddModes(this->Gradient, Gradients);
  this->ToolTips[this->Gradient] =
    tr("Finite differences of the gradient for shading and gradient opacity (--gradient)");
  shadingForm->addRow(this->GradientLabel, this->Gradient);
  return shadingBox;
}

// Texture slicing: the slice count and opacity correction.
QGroupBox* lumenRenderSettingsPanel::CreateSlicingBox()
{
  auto* slicingBox = new QGroupBox(tr("Texture slicing"), this);
  auto* slicingForm = new QFormLayout(slicingBox);
  this->SlicesLabel = NewLabel(tr("Slices:"), slicingBox);
  auto* slices = new QWidget(slicingBox);
  auto* slicesLayout = new QVBoxLayout(slices);
  slicesLayout->setContentsMargins(0, 0, 0, 0);
  this->SlicesDefault = new QCheckBox(tr("from the sample distance"), slices);
  this->SlicesDefault->setObjectName("slicesDefault");
  this->Slices = new QSpinBox(slices);
  this->Slices->setObjectName("slices");
  this->Slices->setRange(1, 16384);
  this->Slices->setValue(256);
  this->Slices->setKeyboardTracking(false);
  slicesLayout->addWidget(this->SlicesDefault);
  slicesLayout->addWidget(this->Slices);
  this->ToolTips[this->SlicesDefault] = tr("View-aligned slices the sample distance apart");
  this->ToolTips[this->Slices] =
    tr("View-aligned slices across the volume's depth, instead of a sample distance (--slices)");
  slicingForm->addRow(this->SlicesLabel, slices);
  this->OpacityCorrection = new QCheckBox(tr("Opacity correction"), slicingBox);
  this->OpacityCorrection->setObjectName("opacityCorrection");
  this->ToolTips[this->OpacityCorrection] =
    tr("Correct the opacity for the slab length along each ray; off shows the brightness "
       "changes of uncorrected slices (--no-opacity-correction)");
  slicingForm->addRow(this->OpacityCorrection);
  return slicingBox;
}

// The mapper and the controls of the Blending box.
void lumenRenderSettingsPanel::ConnectBlending()
{
  connect(this->Mapper, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      const std::string name = this->Mapper->itemData(index).toString().toStdString();
      if (name != this->Settings.Mapper)
      {
        this->Settings.Mapper = name;
        this->Commit();
      }
    });
  connect(this->Blend, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      const int data = this->Blend->itemData(index).toInt();
      this->Settings.Blend.reset();
      if (data != PresetDefault)
      {
        this->Settings.Blend = static_cast<lumen::BlendMode>(data);
      }
      this->SyncIsoValue();
      this->Commit();
    });
  connect(this->IsoValue, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double value)
    {
      if (!this->Updating && this->EffectiveBlend() == lumen::BlendMode::IsoSurface)
      {
        this->Settings.IsoValue = value;
        this->Commit();
      }
    });
  connect(this->EarlyTerminationDefault, &QCheckBox::clicked, this,
    [this](bool useDefault)
    {
      this->Settings.EarlyTermination.reset();
      if (!useDefault)
      {
        this->Settings.EarlyTermination = this->EarlyTermination->value();
      }
      this->Commit();
    });
  connect(this->EarlyTermination, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double value)
    {
      if (!this->Updating && this->Settings.EarlyTermination)
      {
        this->Settings.EarlyTermination = value;
        this->Commit();
      }
    });
  connect(this->BackToFront, &QCheckBox::clicked, this,
    [this](bool on)
    {
      this->Settings.BackToFront = on;
      this->Commit();
    });
}

// The controls of the Sampling box.
void lumenRenderSettingsPanel::ConnectSampling()
{
  connect(this->SampleDistanceDefault, &QCheckBox::clicked, this,
    [this](bool useDefault)
    {
      this->Settings.SampleDistance.reset();
      if (!useDefault)
      {
        this->Settings.SampleDistance = this->SampleDistance->value();
        this->Settings.Slices.reset(); // the two exclude each other
      }
      this->Commit();
    });
  connect(this->SampleDistance, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double value)
    {
      if (!this->Updating && this->Settings.SampleDistance)
      {
        this->Settings.SampleDistance = value;
        this->Commit();
      }
    });
  connect(this->ImageSampleDistance, QOverload<int>::of(&QSpinBox::valueChanged), this,
    [this](int value)
    {
      if (this->Updating)
      {
        return;
      }
      // One ray per pixel is what every mapper does without the option.
      this->Settings.ImageSampleDistance.reset();
      if (value != 1)
      {
        this->Settings.ImageSampleDistance = value;
      }
      this->Commit();
    });
  connect(this->InterpolationMode, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      const int data = this->InterpolationMode->itemData(index).toInt();
      this->Settings.InterpolationMode.reset();
      if (data != PresetDefault)
      {
        this->Settings.InterpolationMode = static_cast<lumen::Interpolation>(data);
      }
      this->Commit();
    });
  connect(this->Jitter, &QCheckBox::clicked, this,
    [this](bool on)
    {
      this->Settings.Jitter = on;
      this->Commit();
    });
}

// The controls of the Classification and shading box.
void lumenRenderSettingsPanel::ConnectShading()
{
  connect(this->ClassificationMode, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      this->Settings.ClassificationMode =
        static_cast<lumen::Classification>(this->ClassificationMode->itemData(index).toInt());
      this->Commit();
    });
  connect(this->PreIntegration, &QCheckBox::clicked, this,
    [this](bool on)
    {
      this->Settings.PreIntegration = on;
      this->Commit();
    });
  connect(this->Shade, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      const int data = this->Shade->itemData(index).toInt();
      this->Settings.Shade.reset();
      if (data != PresetDefault)
      {
        this->Settings.Shade = data == 1;
      }
      this->Commit();
    });
  connect(this->Gradient, QOverload<int>::of(&QComboBox::activated), this,
    [this](int index)
    {
      this->Settings.Gradient =
        static_cast<lumen::GradientMode>(this->Gradient->itemData(index).toInt());
      this->Commit();
    });
}

// The controls of the Texture slicing box.
void lumenRenderSettingsPanel::ConnectSlicing()
{
  connect(this->SlicesDefault, &QCheckBox::clicked, this,
    [this](bool useDefault)
    {
      this->Settings.Slices.reset();
      if (!useDefault)
      {
        this->Settings.Slices = this->Slices->value();
        this->Settings.SampleDistance.reset(); // the two exclude each other
      }
      this->Commit();
    });
  connect(this->Slices, QOverload<int>::of(&QSpinBox::valueChanged), this,
    [this](int value)
    {
      if (!this->Updating && this->Settings.Slices)
      {
        this->Settings.Slices = value;
        this->Commit();
      }
    });
  connect(this->OpacityCorrection, &QCheckBox::clicked, this,
    [this](bool on)
    {
      this->Settings.OpacityCorrection = on;
      this->Commit();
    });
}

void lumenRenderSettingsPanel::setSettings(const lumen::RenderSettings& settings)
{
  lumen::BuiltinRenderingMethods().Get(settings.Mapper);
  this->Settings = settings;
  this->UpdateControls();
}

const lumen::RenderSettings& lumenRenderSettingsPanel::settings() const
{
  return this->Settings;
}

void lumenRenderSettingsPanel::setPreset(const lumen::Preset& preset)
{
  this->Preset = preset;
  this->UpdateControls();
}

void lumenRenderSettingsPanel::setImage(vtkImageData* image)
{
  this->DefaultSampleDistance = lumen::VolumeScene::DefaultSampleDistance(image);
  this->HaveScalarRange = image != nullptr;
  if (image)
  {
    image->GetScalarRange(this->ScalarRange);
    if (!this->Settings.IsoValue)
    {
      // Until the user picks one: the middle of the range, a surface for most CT and MR.
      this->Updating = true;
      this->IsoValue->setRange(this->ScalarRange[0], this->ScalarRange[1]);
      this->IsoValue->setValue(0.5 * (this->ScalarRange[0] + this->ScalarRange[1]));
      this->Updating = false;
    }
  }
  this->UpdateControls();
}

void lumenRenderSettingsPanel::setError(const QString& message)
{
  this->Error->setText(message);
  this->Error->setVisible(!message.isEmpty());
}

lumen::BlendMode lumenRenderSettingsPanel::EffectiveBlend() const
{
  return lumen::EffectivePreset(this->Preset, this->Settings)
    .Blend.value_or(lumen::BlendMode::Composite);
}

void lumenRenderSettingsPanel::SyncIsoValue()
{
  if (this->EffectiveBlend() != lumen::BlendMode::IsoSurface)
  {
    this->Settings.IsoValue.reset();
  }
  else if (!this->Settings.IsoValue)
  {
    this->Settings.IsoValue = this->IsoValue->value();
  }
}

void lumenRenderSettingsPanel::Commit()
{
  this->UpdateControls();
  emit this->settingsChanged(this->Settings);
}

void lumenRenderSettingsPanel::SetSupported(
  std::initializer_list<QWidget*> widgets, bool supported, const QString& why)
{
  for (QWidget* widget : widgets)
  {
    widget->setEnabled(supported);
    widget->setToolTip(supported ? this->ToolTips.value(widget) : why);
  }
}

void lumenRenderSettingsPanel::UpdateControls()
{
  const lumen::RenderingMethod& method =
    lumen::BuiltinRenderingMethods().Get(this->Settings.Mapper);
  this->Updating = true;
  this->Mapper->setCurrentIndex(this->Mapper->findData(QString::fromStdString(method.Name)));
  this->Mapper->setToolTip(QString::fromStdString(method.Description));
  this->MapperDescription->setText(QString::fromStdString(method.Description));
  this->UpdateBlending(method);
  this->UpdateSampling(method);
  this->UpdateShading(method);
  this->UpdateSlicing(method);
  this->Updating = false;
}

void lumenRenderSettingsPanel::UpdateList(QLabel* label, QComboBox* combo,
  const std::function<bool(int)>& supported, const QString& option, const QString& mapper)
{
  int enabled = 0;
  const QStringList lacking = MarkEntries(combo, supported, mapper, enabled);
  if (enabled <= 1)
  {
    this->SetSupported({ label, combo }, false,
      tr("Mapper %1 supports %2 %3 only.").arg(mapper, combo->currentText(), option));
    return;
  }
  this->SetSupported({ label, combo }, true, QString());
  if (!lacking.isEmpty())
  {
    combo->setToolTip(this->ToolTips.value(combo) + "\n" +
      tr("Mapper %1 does not support %2.").arg(mapper, lacking.join(", ")));
  }
}

// Blend and iso-value, early termination and back-to-front.
void lumenRenderSettingsPanel::UpdateBlending(const lumen::RenderingMethod& method)
{
  const lumen::RenderingCapabilities& c = method.Capabilities;
  const QString mapper = QString::fromStdString(method.Name);
  const lumen::RenderSettings& s = this->Settings;
  const lumen::Preset& preset = this->Preset;
  const lumen::BlendMode presetBlend = preset.Blend.value_or(lumen::BlendMode::Composite);
  this->Blend->setItemText(
    0, tr("preset default (%1)").arg(QString::fromUtf8(lumen::ToString(presetBlend))));
  Select(this->Blend, s.Blend ? Data(*s.Blend) : PresetDefault);
  this->UpdateList(
    this->BlendLabel, this->Blend,
    [&](int data)
    {
      return c.Blends.count(
               data == PresetDefault ? presetBlend : static_cast<lumen::BlendMode>(data)) > 0;
    },
    tr("the blend"), mapper);
  const lumen::BlendMode blend = this->EffectiveBlend();
  if (this->HaveScalarRange)
  {
    double lo = this->ScalarRange[0], hi = this->ScalarRange[1];
    if (s.IsoValue)
    {
      lo = std::min(lo, *s.IsoValue);
      hi = std::max(hi, *s.IsoValue);
    }
    const double span = hi - lo;
    this->IsoValue->setDecimals(span <= 1.0 ? 4 : (span <= 100.0 ? 2 : 1));
    this->IsoValue->setRange(lo, hi);
  }
  if (s.IsoValue)
  {
    this->IsoValue->setValue(*s.IsoValue);
  }
  this->SetSupported({ this->IsoLabel, this->IsoValue }, blend == lumen::BlendMode::IsoSurface,
    tr("The iso-value applies to the isosurface blend only."));

  // Early termination and back-to-front
  this->EarlyTerminationDefault->setChecked(!s.EarlyTermination);
  if (s.EarlyTermination)
  {
    this->EarlyTermination->setValue(*s.EarlyTermination);
  }
  this->SetSupported(
    { this->EarlyTerminationLabel, this->EarlyTerminationDefault, this->EarlyTermination },
    c.EarlyTermination, Lacks(mapper, "--early-termination"));
  if (c.EarlyTermination)
  {
    this->EarlyTermination->setEnabled(s.EarlyTermination.has_value());
  }
  this->BackToFront->setChecked(s.BackToFront);
  if (!c.BackToFront)
  {
    this->SetSupported({ this->BackToFront }, false, Lacks(mapper, "--back-to-front"));
  }
  else
  {
    // Left enabled while checked, so that a request the blend refuses can be taken back.
    this->SetSupported({ this->BackToFront }, blend == lumen::BlendMode::Composite || s.BackToFront,
      tr("Back-to-front compositing applies to the composite blend only."));
  }
}

// Sample distance, image sample distance, interpolation and jitter.
void lumenRenderSettingsPanel::UpdateSampling(const lumen::RenderingMethod& method)
{
  const lumen::RenderingCapabilities& c = method.Capabilities;
  const QString mapper = QString::fromStdString(method.Name);
  const lumen::RenderSettings& s = this->Settings;
  const lumen::Preset& preset = this->Preset;
  this->SampleDistanceDefault->setChecked(!s.SampleDistance);
  this->SampleDistance->setValue(s.SampleDistance.value_or(this->DefaultSampleDistance));
  this->SetSupported(
    { this->SampleDistanceLabel, this->SampleDistanceDefault, this->SampleDistance },
    c.SampleDistance, Lacks(mapper, "--sample-distance"));
  if (c.SampleDistance)
  {
    this->SampleDistance->setEnabled(s.SampleDistance.has_value());
  }
  this->ImageSampleDistance->setValue(s.ImageSampleDistance.value_or(1));
  this->SetSupported({ this->ImageSampleDistanceLabel, this->ImageSampleDistance },
    c.ImageSampleDistance, Lacks(mapper, "--image-sample-distance"));
  const lumen::Interpolation presetInterpolation =
    preset.InterpolationMode.value_or(lumen::Interpolation::Nearest);
  this->InterpolationMode->setItemText(
    0, tr("preset default (%1)").arg(QString::fromUtf8(lumen::ToString(presetInterpolation))));
  Select(this->InterpolationMode, s.InterpolationMode ? Data(*s.InterpolationMode) : PresetDefault);
  this->UpdateList(
    this->InterpolationLabel, this->InterpolationMode,
    [&](int data)
    {
      return c.Interpolations.count(data == PresetDefault
                 ? presetInterpolation
                 : static_cast<lumen::Interpolation>(data)) > 0;
    },
    tr("interpolation"), mapper);
  this->Jitter->setChecked(s.Jitter);
  this->SetSupported({ this->Jitter }, c.Jitter, Lacks(mapper, "--jitter"));
}

// Classification and shading; without a choice, the mappers classify after interpolation and
// take central differences.
void lumenRenderSettingsPanel::UpdateShading(const lumen::RenderingMethod& method)
{
  const lumen::RenderingCapabilities& c = method.Capabilities;
  const QString mapper = QString::fromStdString(method.Name);
  const lumen::RenderSettings& s = this->Settings;
  const lumen::Preset& preset = this->Preset;
  Select(
    this->ClassificationMode, Data(s.ClassificationMode.value_or(lumen::Classification::Post)));
  this->UpdateList(
    this->ClassificationLabel, this->ClassificationMode,
    [&](int data) { return c.Classifications.count(static_cast<lumen::Classification>(data)) > 0; },
    tr("classification"), mapper);
  this->Shade->setItemText(0, tr("preset default (%1)").arg(preset.Shade ? tr("on") : tr("off")));
  Select(this->Shade, s.Shade ? (*s.Shade ? 1 : 0) : PresetDefault);
  this->UpdateList(
    this->ShadeLabel, this->Shade,
    [&](int data)
    {
      const bool on = data == PresetDefault ? preset.Shade : data == 1;
      return !on || c.Shading;
    },
    tr("shading"), mapper);
  Select(this->Gradient, Data(s.Gradient.value_or(lumen::GradientMode::Central)));
  this->UpdateList(
    this->GradientLabel, this->Gradient,
    [&](int data) { return c.Gradients.count(static_cast<lumen::GradientMode>(data)) > 0; },
    tr("gradient"), mapper);
}

// Texture slicing and pre-integration. Left enabled while set, so that a request the method
// refuses can be taken back.
void lumenRenderSettingsPanel::UpdateSlicing(const lumen::RenderingMethod& method)
{
  const lumen::RenderingCapabilities& c = method.Capabilities;
  const QString mapper = QString::fromStdString(method.Name);
  const lumen::RenderSettings& s = this->Settings;
  this->SlicesDefault->setChecked(!s.Slices);
  if (s.Slices)
  {
    this->Slices->setValue(*s.Slices);
  }
  this->SetSupported({ this->SlicesLabel, this->SlicesDefault, this->Slices },
    c.Slices || s.Slices.has_value(), Lacks(mapper, "--slices"));
  if (c.Slices || s.Slices)
  {
    this->Slices->setEnabled(s.Slices.has_value());
  }
  this->PreIntegration->setChecked(s.PreIntegration);
  this->SetSupported({ this->PreIntegration }, c.PreIntegration || s.PreIntegration,
    Lacks(mapper, "--pre-integration"));
  this->OpacityCorrection->setChecked(s.OpacityCorrection);
  this->SetSupported({ this->OpacityCorrection }, c.OpacityCorrectionSwitch || !s.OpacityCorrection,
    Lacks(mapper, "--no-opacity-correction"));
}
