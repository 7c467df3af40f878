#include "lumenRenderingMethodRegistry.h"

#include "lumenError.h"
#include "lumenVolumePropertyBuilder.h"

void lumen::RenderingMethodRegistry::Register(RenderingMethod method)
{
  if (method.Name.empty() || !method.Create || !method.Configure)
  {
    throw lumen::Error("rendering method registry: a method needs a name, Create and Configure");
  }
  if (!method.Capabilities.LabelBlends.empty() && !method.ConfigureLabels)
  {
    throw lumen::Error(
      "rendering method registry: '" + method.Name + "' takes labels but has no ConfigureLabels");
  }
  if (this->Find(method.Name))
  {
    throw lumen::Error("rendering method registry: '" + method.Name + "' is registered already");
  }
  this->Methods.push_back(std::move(method));
}

const lumen::RenderingMethod* lumen::RenderingMethodRegistry::Find(const std::string& name) const
{
  for (const auto& m : this->Methods)
  {
    if (m.Name == name)
    {
      return &m;
    }
  }
  return nullptr;
}

const lumen::RenderingMethod& lumen::RenderingMethodRegistry::Get(const std::string& name) const
{
  if (const RenderingMethod* m = this->Find(name))
  {
    return *m;
  }
  std::string known;
  for (const auto& m : this->Methods)
  {
    known += (known.empty() ? "" : ", ") + m.Name;
  }
  throw lumen::Error("unknown mapper '" + name + "' (known: " + known + ")");
}

std::vector<std::string> lumen::RenderingMethodRegistry::Names() const
{
  std::vector<std::string> names;
  for (const auto& m : this->Methods)
  {
    names.push_back(m.Name);
  }
  return names;
}

void lumen::RenderingMethodRegistry::Validate(
  const RenderingMethod& method, const Preset& effective, const RenderSettings& settings)
{
  const RenderingCapabilities& c = method.Capabilities;
  auto fail = [&](const std::string& what)
  { throw lumen::Error("mapper " + method.Name + " does not support " + what); };
  const BlendMode blend = effective.Blend.value_or(BlendMode::Composite);
  if (!c.Blends.count(blend))
  {
    fail(std::string("--blend ") + ToString(blend));
  }
  const Interpolation interpolation = effective.InterpolationMode.value_or(Interpolation::Nearest);
  if (!c.Interpolations.count(interpolation))
  {
    fail(std::string("--interpolation ") + ToString(interpolation));
  }
  if (settings.ClassificationMode && !c.Classifications.count(*settings.ClassificationMode))
  {
    fail(std::string("--classification ") + ToString(*settings.ClassificationMode));
  }
  if (settings.Gradient && !c.Gradients.count(*settings.Gradient))
  {
    fail(std::string("--gradient ") + ToString(*settings.Gradient));
  }
  if (effective.Shade && !c.Shading)
  {
    fail("shading");
  }
  if (!effective.GradientOpacity.empty() && !c.GradientOpacity)
  {
    fail("gradient opacity (preset " + effective.Name + ")");
  }
  if (!effective.TransferFunction2D.empty() && !c.TransferFunction2D)
  {
    fail("2D transfer functions (preset " + effective.Name + ")");
  }
  if (!effective.TransferFunction2D.empty() && !effective.GradientOpacity.empty())
  {
    throw lumen::Error(TransferFunction2DWithGradientOpacity(effective.Name));
  }
  if (settings.ClassificationMode == Classification::Pre && interpolation == Interpolation::Cubic)
  {
    throw lumen::Error("--classification pre interpolates classified voxels trilinearly; it "
                       "needs --interpolation nearest or linear, not cubic");
  }
  if (!effective.TransferFunction2D.empty() && settings.ClassificationMode == Classification::Pre)
  {
    throw lumen::Error("--classification pre classifies voxels by value alone; the 2D transfer "
                       "function of preset " +
      effective.Name + " needs post");
  }
  if (effective.IsoContour && !c.IsoContourOpacity)
  {
    fail("iso-contour opacity (preset " + effective.Name + ")");
  }
  if (settings.SampleDistance && !c.SampleDistance)
  {
    fail("--sample-distance");
  }
  if (settings.ImageSampleDistance && !c.ImageSampleDistance)
  {
    fail("--image-sample-distance");
  }
  if (settings.Jitter && !c.Jitter)
  {
    fail("--jitter");
  }
  if (settings.EarlyTermination && !c.EarlyTermination)
  {
    fail("--early-termination");
  }
  if (settings.BackToFront && !c.BackToFront)
  {
    fail("--back-to-front");
  }
  if (settings.DoublePrecision && !c.DoublePrecision)
  {
    fail("double-precision accumulation");
  }
  if (settings.Slices && !c.Slices)
  {
    fail("--slices");
  }
  if (settings.PreIntegration && !c.PreIntegration)
  {
    fail("--pre-integration");
  }
  if (!settings.OpacityCorrection && !c.OpacityCorrectionSwitch)
  {
    fail("--no-opacity-correction");
  }
  if (settings.PreIntegration)
  {
    if (blend != BlendMode::Composite && blend != BlendMode::Additive)
    {
      throw lumen::Error("--pre-integration applies to --blend composite and additive only");
    }
    if (settings.ClassificationMode == Classification::Pre)
    {
      throw lumen::Error("--pre-integration and --classification pre exclude each other");
    }
    if (!settings.OpacityCorrection)
    {
      throw lumen::Error("--pre-integration needs opacity correction (drop "
                         "--no-opacity-correction)");
    }
    if (!effective.GradientOpacity.empty())
    {
      throw lumen::Error("--pre-integration does not implement gradient opacity (preset " +
        effective.Name + " has gradient_opacity)");
    }
    if (!effective.TransferFunction2D.empty() || effective.IsoContour)
    {
      throw lumen::Error("--pre-integration needs a 1D transfer function; preset " +
        effective.Name + " has a 2D or iso-contour one");
    }
    if (settings.BackToFront)
    {
      throw lumen::Error("--pre-integration and --back-to-front exclude each other (the slab "
                         "table composites front to back)");
    }
  }
  if (settings.Slices && settings.SampleDistance)
  {
    throw lumen::Error("--slices and --sample-distance exclude each other (both set the slice "
                       "distance)");
  }
  if (settings.BackToFront && blend != BlendMode::Composite)
  {
    throw lumen::Error("--back-to-front applies to --blend composite only");
  }
  if (blend == BlendMode::IsoSurface && !settings.IsoValue)
  {
    throw lumen::Error("--blend isosurface needs --iso VALUE");
  }
  if (settings.IsoValue && blend != BlendMode::IsoSurface)
  {
    throw lumen::Error("--iso applies to --blend isosurface only");
  }
  if (!settings.Labels.empty() || !settings.Segments.empty())
  {
    ValidateLabels(method, effective, settings, false);
  }
}

void lumen::RenderingMethodRegistry::ValidateLabels(
  const RenderingMethod& method, const Preset& effective, const RenderSettings& settings, bool wide)
{
  const RenderingCapabilities& c = method.Capabilities;
  auto fail = [&](const std::string& what)
  { throw lumen::Error("mapper " + method.Name + " does not support " + what); };
  if (c.LabelBlends.empty())
  {
    fail("label maps (--labels, --segments)");
  }
  if (wide && !c.WideLabels)
  {
    fail("uint16 label maps (it renders uint8 labels only)");
  }
  const BlendMode blend = effective.Blend.value_or(BlendMode::Composite);
  if (!c.LabelBlends.count(blend))
  {
    fail(std::string("label maps with --blend ") + ToString(blend));
  }
  if (settings.ClassificationMode == Classification::Pre ||
    effective.InterpolationMode == Interpolation::Cubic)
  {
    throw lumen::Error("label maps need --classification post and --interpolation nearest or "
                       "linear");
  }
  if (!effective.TransferFunction2D.empty() || effective.IsoContour)
  {
    throw lumen::Error("label maps need a 1D transfer function for the volume; preset " +
      effective.Name + " has a 2D or iso-contour one");
  }
  if (settings.PreIntegration)
  {
    throw lumen::Error("label maps do not combine with --pre-integration (one slab table per "
                       "segment is not implemented)");
  }
}
