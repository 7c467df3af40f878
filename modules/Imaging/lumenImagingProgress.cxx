#include "lumenImagingProgress.h"

#include <algorithm>
#include <utility>

lumen::ProgressStage::ProgressStage(
  const ImagingProgress& progress, std::string what, double start, double span)
  : Progress(progress)
  , Name(std::move(what))
  , Start(start)
  , Span(span)
{
}

void lumen::ProgressStage::Report(double fraction) const
{
  if (this->Progress && !this->Progress(this->Start + this->Span * std::clamp(fraction, 0.0, 1.0)))
  {
    throw Cancelled(this->Name);
  }
}

lumen::ProgressStage lumen::ProgressStage::Sub(double from, double span) const
{
  return ProgressStage(
    this->Progress, this->Name, this->Start + this->Span * from, this->Span * span);
}

lumen::ImagingProgress lumen::ProgressStage::Callback() const
{
  if (!this->Progress)
  {
    return {};
  }
  const ProgressStage self = *this;
  return [self](double fraction)
  { return self.Progress(self.Start + self.Span * std::clamp(fraction, 0.0, 1.0)); };
}
