#include "lumenDICOMSeriesLoader.h"

#include "lumenDICOMGeometry.h"
#include "lumenDICOMPixelDecoder.h"
#include "lumenDICOMTags.h"
#include "lumenError.h"
#include "lumenParallelFor.h"
#include "lumenSliceStackResampler.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>

namespace
{
using lumen::DICOMSeries;

std::string SeriesName(const DICOMSeries& s)
{
  std::string name = "series";
  if (!s.SeriesNumber.empty())
    name += " " + s.SeriesNumber;
  if (!s.SeriesDescription.empty())
    name += " '" + s.SeriesDescription + "'";
  if (!s.Frames.empty())
  {
    const std::string& f = s.Frames.front().File;
    name += " (" + f.substr(0, f.find_last_of('/') + 1) + ")";
  }
  return name;
}

// Which slice of the stack each needed frame of a file goes to.
struct FileJob
{
  std::string File;
  std::vector<std::pair<int, std::size_t>> Frames; // (frame in file, slice in stack)
  long long PixelBytesInFile = -1;
};

/**
 * One frame's stored values (lumen::StoredValue for every sample, MONOCHROME1 inverted within the
 * stored range) with their minimum and maximum. The same arithmetic as StoredValue with the
 * format's constants taken out of the loop, so that the compiler can keep it tight.
 */
template <typename Raw, typename In>
void StoredFrame(const char* src, In* dst, std::size_t n, const lumen::DICOMPixelFormat& f,
  bool invert, std::int64_t& lo, std::int64_t& hi)
{
  const int shift = f.HighBit + 1 - f.BitsStored;
  const std::int64_t mask = static_cast<std::int64_t>((std::uint64_t(1) << f.BitsStored) - 1);
  const std::int64_t signBit = f.Signed ? std::int64_t(1) << (f.BitsStored - 1) : 0;
  const std::int64_t wrap = std::int64_t(1) << f.BitsStored;
  std::int64_t rangeLow, rangeHigh;
  lumen::StoredRange(f, rangeLow, rangeHigh);
  const std::int64_t flip = invert ? rangeLow + rangeHigh : 0;
  const std::int64_t sign = invert ? -1 : 1;
  std::int64_t low = std::numeric_limits<std::int64_t>::max();
  std::int64_t high = std::numeric_limits<std::int64_t>::lowest();
  for (std::size_t p = 0; p < n; ++p)
  {
    Raw raw;
    std::memcpy(&raw, src + p * sizeof(Raw), sizeof(Raw));
    std::int64_t v = (static_cast<std::int64_t>(raw) >> shift) & mask;
    v -= (v & signBit) ? wrap : 0;
    v = flip + sign * v;
    low = std::min(low, v);
    high = std::max(high, v);
    dst[p] = static_cast<In>(v);
  }
  lo = low;
  hi = high;
}

template <typename T>
vtkSmartPointer<vtkDataArray> NewArray(std::size_t values)
{
  auto array = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
  array->SetNumberOfValues(static_cast<vtkIdType>(values));
  return array;
}

template <typename In, typename Out>
void Rescale(const In* in, Out* out, std::size_t sliceSize, const std::vector<double>& slopes,
  const std::vector<double>& intercepts, int threads, const lumen::DICOMProgress& progress)
{
  lumen::ParallelFor(
    slopes.size(), threads,
    [&](std::size_t k)
    {
      const In* src = in + k * sliceSize;
      Out* dst = out + k * sliceSize;
      const double m = slopes[k];
      const double b = intercepts[k];
      for (std::size_t p = 0; p < sliceSize; ++p)
        dst[p] = static_cast<Out>(m * static_cast<double>(src[p]) + b);
    },
    progress, "rescaling");
}

template <typename T>
bool Holds(double low, double high)
{
  return low >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
    high <= static_cast<double>(std::numeric_limits<T>::max());
}

struct Loader
{
  const DICOMSeries& Series;
  const lumen::DICOMLoadOptions& Options;
  const lumen::DICOMProgress& Progress;
  lumen::DICOMStackGeometry Geometry;
  lumen::DICOMGrid Grid;
  std::vector<FileJob> Jobs;
  std::size_t SliceSize = 0;

  lumen::DICOMProgress Stage(double from, double to) const
  {
    return [this, from, to](double f)
    { return !this->Progress || this->Progress(from + (to - from) * f); };
  }

  // Decodes every needed frame into stored values of type In (masked, sign-extended,
  // MONOCHROME1 inverted); per slice minimum and maximum.
  template <typename In>
  vtkSmartPointer<vtkDataArray> Decode(std::vector<double>& low, std::vector<double>& high)
  {
    const std::size_t slices = this->Geometry.Order.size();
    auto array = NewArray<In>(slices * this->SliceSize);
    In* values = static_cast<In*>(array->GetVoidPointer(0));
    low.assign(slices, 0.0);
    high.assign(slices, 0.0);
    const lumen::DICOMPixelFormat& f = this->Series.Format;
    const bool invert = f.Photometric == "MONOCHROME1";
    lumen::ParallelFor(
      this->Jobs.size(), this->Options.Threads,
      [&](std::size_t j)
      {
        const FileJob& job = this->Jobs[j];
        const lumen::DecodedPixels pixels =
          lumen::DecodeDICOMPixels(job.File, this->Series, job.PixelBytesInFile);
        for (const auto& frame : job.Frames)
        {
          if (frame.first >= pixels.Frames)
          {
            throw lumen::Error(job.File + ": frame " + std::to_string(frame.first + 1) +
              " is missing (the pixel data holds " + std::to_string(pixels.Frames) + ")");
          }
          const char* src = pixels.Frame(frame.first);
          In* dst = values + frame.second * this->SliceSize;
          std::int64_t lo = 0, hi = 0;
          if (pixels.BytesPerSample == 1)
            StoredFrame<std::uint8_t>(src, dst, this->SliceSize, f, invert, lo, hi);
          else if (pixels.BytesPerSample == 2)
            StoredFrame<std::uint16_t>(src, dst, this->SliceSize, f, invert, lo, hi);
          else
            StoredFrame<std::uint32_t>(src, dst, this->SliceSize, f, invert, lo, hi);
          low[frame.second] = static_cast<double>(lo);
          high[frame.second] = static_cast<double>(hi);
        }
      },
      this->Stage(0.0, 0.85), "loading " + SeriesName(this->Series));
    return array;
  }

  template <typename In>
  vtkSmartPointer<vtkDataArray> DecodeAndRescale()
  {
    std::vector<double> low, high;
    vtkSmartPointer<vtkDataArray> stored = this->Decode<In>(low, high);
    const std::size_t slices = this->Geometry.Order.size();
    std::vector<double> slopes(slices), intercepts(slices);
    bool identity = true, integral = true;
    double outLow = std::numeric_limits<double>::max();
    double outHigh = std::numeric_limits<double>::lowest();
    for (std::size_t k = 0; k < slices; ++k)
    {
      const auto& frame = this->Series.Frames[this->Geometry.Order[k]];
      slopes[k] = frame.RescaleSlope;
      intercepts[k] = frame.RescaleIntercept;
      identity = identity && slopes[k] == 1.0 && intercepts[k] == 0.0;
      integral = integral && slopes[k] == std::round(slopes[k]) &&
        intercepts[k] == std::round(intercepts[k]);
      for (double v : { slopes[k] * low[k] + intercepts[k], slopes[k] * high[k] + intercepts[k] })
      {
        outLow = std::min(outLow, v);
        outHigh = std::max(outHigh, v);
      }
    }
    if (identity)
      return stored;
    const In* in = static_cast<const In*>(stored->GetVoidPointer(0));
    const std::size_t n = slices * this->SliceSize;
    auto progress = this->Stage(0.85, 0.95);
    if (integral && Holds<In>(outLow, outHigh))
    {
      auto out = NewArray<In>(n);
      Rescale(in, static_cast<In*>(out->GetVoidPointer(0)), this->SliceSize, slopes, intercepts,
        this->Options.Threads, progress);
      return out;
    }
    if (integral && Holds<std::int16_t>(outLow, outHigh))
    {
      auto out = NewArray<std::int16_t>(n);
      Rescale(in, static_cast<std::int16_t*>(out->GetVoidPointer(0)), this->SliceSize, slopes,
        intercepts, this->Options.Threads, progress);
      return out;
    }
    if (integral && Holds<std::int32_t>(outLow, outHigh))
    {
      auto out = NewArray<std::int32_t>(n);
      Rescale(in, static_cast<std::int32_t*>(out->GetVoidPointer(0)), this->SliceSize, slopes,
        intercepts, this->Options.Threads, progress);
      return out;
    }
    auto out = NewArray<float>(n);
    Rescale(in, static_cast<float*>(out->GetVoidPointer(0)), this->SliceSize, slopes, intercepts,
      this->Options.Threads, progress);
    return out;
  }

  template <typename T>
  vtkSmartPointer<vtkDataArray> ResampleTyped(vtkDataArray* stack)
  {
    const std::size_t n = static_cast<std::size_t>(this->Grid.Dimensions[0]) *
      this->Grid.Dimensions[1] * this->Grid.Dimensions[2];
    auto out = NewArray<T>(n);
    double range[2];
    stack->GetRange(range, 0);
    lumen::ResampleSliceStack(static_cast<const T*>(stack->GetVoidPointer(0)), this->Series.Columns,
      this->Series.Rows, this->Geometry, this->Grid, range[0],
      static_cast<T*>(out->GetVoidPointer(0)), this->Options.Threads);
    return out;
  }

  vtkSmartPointer<vtkDataArray> Resample(vtkDataArray* stack)
  {
    switch (stack->GetDataType())
    {
      case VTK_SIGNED_CHAR:
        return this->ResampleTyped<signed char>(stack);
      case VTK_UNSIGNED_CHAR:
        return this->ResampleTyped<unsigned char>(stack);
      case VTK_SHORT:
        return this->ResampleTyped<short>(stack);
      case VTK_UNSIGNED_SHORT:
        return this->ResampleTyped<unsigned short>(stack);
      case VTK_INT:
        return this->ResampleTyped<int>(stack);
      case VTK_UNSIGNED_INT:
        return this->ResampleTyped<unsigned int>(stack);
      default:
        return this->ResampleTyped<float>(stack);
    }
  }

  vtkSmartPointer<vtkDataArray> Pixels()
  {
    const lumen::DICOMPixelFormat& f = this->Series.Format;
    if (f.BitsAllocated == 8)
      return f.Signed ? this->DecodeAndRescale<std::int8_t>()
                      : this->DecodeAndRescale<std::uint8_t>();
    if (f.BitsAllocated <= 16)
      return f.Signed ? this->DecodeAndRescale<std::int16_t>()
                      : this->DecodeAndRescale<std::uint16_t>();
    return f.Signed ? this->DecodeAndRescale<std::int32_t>()
                    : this->DecodeAndRescale<std::uint32_t>();
  }
};
}

lumen::DICOMVolume lumen::LoadDICOMSeries(
  const DICOMSeries& series, const DICOMLoadOptions& options, const DICOMProgress& progress)
{
  InitializeDICOMLibrary();
  if (!series.Loadable)
    throw Error(SeriesName(series) + ": cannot be loaded as a volume: " + series.NotLoadableReason);
  if (series.Frames.empty() || series.Columns <= 0 || series.Rows <= 0)
    throw Error(SeriesName(series) + ": holds no image");
  DICOMVolume volume;
  Loader loader{ series, options, progress, AnalyzeDICOMStack(series), {}, {}, 0 };
  volume.Warnings = loader.Geometry.Warnings;
  loader.Grid =
    ChooseDICOMGrid(loader.Geometry, series.Columns, series.Rows, options, volume.Warnings);
  volume.Warnings.insert(volume.Warnings.end(), series.Notes.begin(), series.Notes.end());
  loader.SliceSize = static_cast<std::size_t>(series.Columns) * series.Rows;

  std::map<std::string, std::size_t> jobOf;
  for (std::size_t k = 0; k < loader.Geometry.Order.size(); ++k)
  {
    const DICOMFrame& frame = series.Frames[loader.Geometry.Order[k]];
    auto it = jobOf.find(frame.File);
    if (it == jobOf.end())
    {
      it = jobOf.emplace(frame.File, loader.Jobs.size()).first;
      loader.Jobs.push_back({ frame.File, {}, frame.PixelBytesInFile });
    }
    loader.Jobs[it->second].Frames.emplace_back(frame.Frame, k);
  }

  vtkSmartPointer<vtkDataArray> scalars = loader.Pixels();
  if (loader.Grid.Resample)
    scalars = loader.Resample(scalars);
  if (progress && !progress(1.0))
    throw Cancelled("loading " + SeriesName(series));

  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(loader.Grid.Dimensions.data());
  image->SetSpacing(loader.Grid.Spacing.data());
  image->SetOrigin(loader.Grid.Origin.data());
  vtkNew<vtkMatrix3x3> direction;
  direction->DeepCopy(loader.Grid.Direction.data());
  image->SetDirectionMatrix(direction);
  scalars->SetName("DICOM");
  image->GetPointData()->SetScalars(scalars);
  volume.Image = image;

  // The default window: the middle slice's, else the first slice's that has one.
  const auto& order = loader.Geometry.Order;
  std::vector<std::size_t> candidates{ order[order.size() / 2] };
  candidates.insert(candidates.end(), order.begin(), order.end());
  for (std::size_t i : candidates)
  {
    const DICOMFrame& frame = series.Frames[i];
    if (frame.WindowWidth > 0)
    {
      volume.HasWindow = true;
      volume.WindowCenter = frame.WindowCenter;
      volume.WindowWidth = frame.WindowWidth;
      if (series.Format.Photometric == "MONOCHROME1")
      {
        std::int64_t low, high;
        StoredRange(series.Format, low, high);
        volume.WindowCenter = frame.RescaleSlope * static_cast<double>(low + high) +
          2 * frame.RescaleIntercept - frame.WindowCenter;
      }
      break;
    }
  }
  return volume;
}
