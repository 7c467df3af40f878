#include "lumenDICOMSeriesLoader.h"

#include "lumenDICOMFrameConversion.h"
#include "lumenDICOMGeometry.h"
#include "lumenDICOMPixelDecoder.h"
#include "lumenDICOMTags.h"
#include "lumenError.h"
#include "lumenParallelFor.h"
#include "lumenSliceStackResampler.h"
#include "lumenStderrCapture.h"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkType.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <new>
#include <type_traits>

#ifdef __linux__
#include <sys/mman.h>
#endif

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

// Files up to this size are read into memory whole (once) when one frame of them is needed.
constexpr std::size_t MaxFileInMemory = std::size_t(64) << 20;

// Which slices of the stack each file provides, and where its pixels are.
struct FileJob
{
  std::string File;
  std::vector<std::pair<int, std::size_t>> Frames; // (frame in file, slice in stack)
  long long PixelBytesInFile = -1;
  lumen::DICOMPixelSource Source;
};

// One unit of decoding: one frame of a native file (so that the frames of one multi-frame file
// are read in parallel), or every needed frame of a file that GDCM decodes.
struct WorkItem
{
  std::size_t Job = 0;
  std::size_t First = 0; // into FileJob::Frames
  std::size_t Count = 0;
};

// Calls f with a null pointer of the C++ type of a VTK scalar type (the types a series loads as).
template <typename F>
void WithScalarType(int type, F&& f)
{
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      f(static_cast<signed char*>(nullptr));
      break;
    case VTK_UNSIGNED_CHAR:
      f(static_cast<unsigned char*>(nullptr));
      break;
    case VTK_SHORT:
      f(static_cast<short*>(nullptr));
      break;
    case VTK_UNSIGNED_SHORT:
      f(static_cast<unsigned short*>(nullptr));
      break;
    case VTK_INT:
      f(static_cast<int*>(nullptr));
      break;
    case VTK_UNSIGNED_INT:
      f(static_cast<unsigned int*>(nullptr));
      break;
    default:
      f(static_cast<float*>(nullptr));
      break;
  }
}

bool TypeHolds(int type, double low, double high)
{
  bool holds = false;
  WithScalarType(type,
    [&](auto* tag)
    {
      using T = std::remove_pointer_t<decltype(tag)>;
      holds = low >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
        high <= static_cast<double>(std::numeric_limits<T>::max());
    });
  return holds;
}

// A volume is written once, front to back, right after it is allocated: with transparent huge
// pages (Linux, "madvise" mode) the kernel maps it in 2 MiB pages instead of faulting in every
// 4 KiB one, which on a virtual machine is a large part of the load time. Only a hint.
void AdviseHugePages(void* data, std::size_t bytes)
{
#ifdef __linux__
  const std::uintptr_t page = 4096;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) & ~(page - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(page - 1);
  if (bytes >= (std::size_t(4) << 20) && end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

vtkSmartPointer<vtkDataArray> NewArray(int type, std::size_t values)
{
  vtkSmartPointer<vtkDataArray> array;
  WithScalarType(type,
    [&](auto* tag)
    {
      using T = std::remove_pointer_t<decltype(tag)>;
      auto typed = vtkSmartPointer<vtkAOSDataArrayTemplate<T>>::New();
      // VTK reports a failed allocation on stderr and returns false: the load says so instead.
      if (!typed->SetNumberOfValues(static_cast<vtkIdType>(values)))
        throw std::bad_alloc();
      AdviseHugePages(typed->GetVoidPointer(0), values * sizeof(T));
      array = typed;
    });
  return array;
}

/**
 * The output array, whose type is the first of `Types` that holds every rescaled value (the
 * stored type, int16, int32, float). The range is known only once every frame is decoded, so
 * frames are converted into the first type that holds the values seen so far, each frame
 * straight from its samples; a frame that does not fit is converted again (from the samples
 * still at hand) into the type that holds it, and once every frame is in, the frames left in a
 * narrower type are widened into the final one. Each value is thus computed once from its sample
 * and is exactly what a second pass over the whole stack would have given.
 */
class OutputLevels
{
public:
  OutputLevels(std::vector<int> types, std::size_t sliceSize, std::size_t slices)
    : Types(std::move(types))
    , Arrays(this->Types.size())
    , SliceSize(sliceSize)
    , Slices(slices)
    , SliceLevel(slices, 0)
  {
    this->Allocate(0);
  }

  int Current() const { return this->Level.load(); }
  int Type(int level) const { return this->Types[static_cast<std::size_t>(level)]; }
  bool Single() const { return this->Types.size() == 1; }

  void* Slice(int level, std::size_t k) const
  {
    vtkDataArray* array = this->Arrays[static_cast<std::size_t>(level)];
    return static_cast<char*>(array->GetVoidPointer(0)) +
      k * this->SliceSize * static_cast<std::size_t>(array->GetDataTypeSize());
  }

  /**
   * Slice k, written at `written`, holds rescaled values in [low, high]. Returns the level it
   * must be converted into (`written` when they fit its type) and records where it is.
   */
  int Record(int written, std::size_t k, double low, double high)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Low = std::min(this->Low, low);
    this->High = std::max(this->High, high);
    int level = this->Level.load();
    const int last = static_cast<int>(this->Types.size()) - 1;
    while (level < last && !TypeHolds(this->Type(level), this->Low, this->High))
      ++level;
    this->Allocate(level);
    this->Level.store(level);
    const int target =
      written == last || TypeHolds(this->Type(written), low, high) ? written : level;
    this->SliceLevel[k] = target;
    return target;
  }

  /** The final array: slices left in narrower types are widened into it. */
  vtkSmartPointer<vtkDataArray> Finish(int threads, const lumen::DICOMProgress& progress)
  {
    const int final = this->Level.load();
    std::vector<std::size_t> narrow;
    for (std::size_t k = 0; k < this->Slices; ++k)
      if (this->SliceLevel[k] != final)
        narrow.push_back(k);
    lumen::ParallelFor(
      narrow.size(), threads,
      [&](std::size_t i)
      {
        const std::size_t k = narrow[i];
        const int from = this->SliceLevel[k];
        WithScalarType(this->Type(from),
          [&](auto* inTag)
          {
            using In = std::remove_pointer_t<decltype(inTag)>;
            WithScalarType(this->Type(final),
              [&](auto* outTag)
              {
                using Out = std::remove_pointer_t<decltype(outTag)>;
                const In* in = static_cast<const In*>(this->Slice(from, k));
                Out* out = static_cast<Out*>(this->Slice(final, k));
                for (std::size_t p = 0; p < this->SliceSize; ++p)
                  out[p] = static_cast<Out>(in[p]);
              });
          });
      },
      progress, "widening");
    return this->Arrays[static_cast<std::size_t>(final)];
  }

private:
  void Allocate(int level)
  {
    auto& array = this->Arrays[static_cast<std::size_t>(level)];
    if (!array)
      array = NewArray(this->Type(level), this->SliceSize * this->Slices);
  }

  const std::vector<int> Types;
  std::vector<vtkSmartPointer<vtkDataArray>> Arrays;
  const std::size_t SliceSize;
  const std::size_t Slices;
  std::vector<int> SliceLevel; // each slice written by one thread, read after the join
  std::atomic<int> Level{ 0 };
  std::mutex Mutex;
  double Low = std::numeric_limits<double>::max();
  double High = std::numeric_limits<double>::lowest();
};

struct Loader
{
  const DICOMSeries& Series;
  const lumen::DICOMLoadOptions& Options;
  const lumen::DICOMProgress& Progress;
  lumen::DICOMStackGeometry Geometry;
  lumen::DICOMGrid Grid;
  std::vector<FileJob> Jobs;
  std::size_t SliceSize = 0;
  // With Tolerant, a file whose check, read or decoding fails is recorded here (by job: the
  // work item that failed first in index order, and its one-line error) instead of ending the
  // load; the caller then loads the series again without those files (docs/dicom.md).
  bool Tolerant = false;
  std::mutex FailureMutex;
  std::map<std::size_t, std::pair<std::size_t, std::string>> Failures;

  // Runs one file's part of the work (item `item` of job `job`), recording its lumen::Error
  // when Tolerant. Cancelled always ends the load.
  template <typename F>
  void PerFile(std::size_t job, std::size_t item, F&& work)
  {
    try
    {
      work();
    }
    catch (const lumen::Cancelled&)
    {
      throw;
    }
    catch (const lumen::Error& e)
    {
      if (!this->Tolerant)
        throw;
      std::lock_guard<std::mutex> lock(this->FailureMutex);
      auto it = this->Failures.find(job);
      if (it == this->Failures.end() || item < it->second.first)
        this->Failures[job] = { item, e.what() };
    }
  }

  bool Failed(std::size_t job)
  {
    std::lock_guard<std::mutex> lock(this->FailureMutex);
    return this->Failures.count(job) > 0;
  }

  /**
   * Files whose uncompressed pixel data (the bytes after its header, from the scan) is shorter
   * than the frames taken from them need: found before any memory is allocated for those frames,
   * since a corrupt header may promise gigabytes that the file does not hold.
   */
  void CheckPixelBytes()
  {
    const lumen::DICOMPixelFormat& f = this->Series.Format;
    const long long frameBytes = static_cast<long long>(this->Series.Columns) * this->Series.Rows *
      f.SamplesPerPixel * f.BitsAllocated / 8;
    for (std::size_t j = 0; j < this->Jobs.size(); ++j)
    {
      const FileJob& job = this->Jobs[j];
      if (job.PixelBytesInFile < 0)
        continue;
      int last = 0;
      for (const auto& frame : job.Frames)
        last = std::max(last, frame.first);
      const long long promised = (static_cast<long long>(last) + 1) * frameBytes;
      if (job.PixelBytesInFile < promised)
        this->PerFile(j, 0,
          [&]
          {
            throw lumen::Error(job.File + ": truncated: " + std::to_string(job.PixelBytesInFile) +
              " bytes of pixel data where the header promises " + std::to_string(promised));
          });
    }
  }

  lumen::DICOMProgress Stage(double from, double to) const
  {
    return [this, from, to](double f)
    { return !this->Progress || this->Progress(from + (to - from) * f); };
  }

  // Converts the samples of slice k (bytesPerSample wide) at `level`; returns the level it ended
  // in (a wider one when its values did not fit).
  int Convert(OutputLevels& levels, int level, std::size_t k, const char* samples,
    int bytesPerSample, const lumen::DICOMStoredForm& form,
    const std::vector<lumen::DICOMRescale>& rescales)
  {
    std::int64_t low = 0, high = 0;
    WithScalarType(levels.Type(level),
      [&](auto* tag)
      {
        using Out = std::remove_pointer_t<decltype(tag)>;
        Out* dst = static_cast<Out*>(levels.Slice(level, k));
        if (bytesPerSample == 1)
          lumen::ConvertDICOMFrame<std::uint8_t>(
            samples, dst, this->SliceSize, form, rescales[k], low, high);
        else if (bytesPerSample == 2)
          lumen::ConvertDICOMFrame<std::uint16_t>(
            samples, dst, this->SliceSize, form, rescales[k], low, high);
        else
          lumen::ConvertDICOMFrame<std::uint32_t>(
            samples, dst, this->SliceSize, form, rescales[k], low, high);
      });
    if (levels.Single())
      return level;
    const lumen::DICOMRescale& r = rescales[k];
    const double a = r.Slope * static_cast<double>(low) + r.Intercept;
    const double b = r.Slope * static_cast<double>(high) + r.Intercept;
    const int target = levels.Record(level, k, std::min(a, b), std::max(a, b));
    if (target != level)
      this->Convert(levels, target, k, samples, bytesPerSample, form, rescales);
    return target;
  }

  vtkSmartPointer<vtkDataArray> Pixels()
  {
    const lumen::DICOMPixelFormat& f = this->Series.Format;
    const std::size_t slices = this->Geometry.Order.size();
    const int bytes = f.BitsAllocated <= 8 ? 1 : f.BitsAllocated <= 16 ? 2 : 4;
    int storedType = VTK_FLOAT;
    if (bytes == 1)
      storedType = f.Signed ? VTK_SIGNED_CHAR : VTK_UNSIGNED_CHAR;
    else if (bytes == 2)
      storedType = f.Signed ? VTK_SHORT : VTK_UNSIGNED_SHORT;
    else
      storedType = f.Signed ? VTK_INT : VTK_UNSIGNED_INT;

    std::vector<lumen::DICOMRescale> rescales(slices);
    bool identity = true, integral = true;
    for (std::size_t k = 0; k < slices; ++k)
    {
      const auto& frame = this->Series.Frames[this->Geometry.Order[k]];
      lumen::DICOMRescale& r = rescales[k];
      r.Slope = frame.RescaleSlope;
      r.Intercept = frame.RescaleIntercept;
      r.IntegerOffset = r.Slope == 1.0 && r.Intercept == std::round(r.Intercept) &&
        std::abs(r.Intercept) <= double(1 << 30);
      identity = identity && r.Slope == 1.0 && r.Intercept == 0.0;
      integral =
        integral && r.Slope == std::round(r.Slope) && r.Intercept == std::round(r.Intercept);
    }
    // The output type: the stored type without rescale; float for non-integral rescale; else
    // the first of these that holds every rescaled value.
    std::vector<int> types;
    if (identity)
      types = { storedType };
    else if (!integral)
      types = { VTK_FLOAT };
    else
      for (int t : { storedType, VTK_SHORT, VTK_INT, VTK_FLOAT })
        if (std::find(types.begin(), types.end(), t) == types.end())
          types.push_back(t);
    OutputLevels levels(types, this->SliceSize, slices);
    const lumen::DICOMStoredForm form = lumen::MakeDICOMStoredForm(f, bytes);
    // Uncompressed samples that are already the output values are read into it directly.
    const bool direct = identity && form.Plain;

    // Every file is read whole from here on: its reading starts now, for all files at once.
    for (const FileJob& job : this->Jobs)
      lumen::PrefetchDICOMFile(job.File, 0, 0);
    std::map<std::string, int> framesInFile;
    for (const lumen::DICOMFrame& frame : this->Series.Frames)
      ++framesInFile[frame.File];
    // A file with one frame of the stack is read into memory once, checked there and converted
    // from there (one read, no mapping). Files with several frames are checked first, so that
    // the frames of one multi-frame file are then read in parallel.
    auto single = [](const FileJob& job) { return job.Frames.size() == 1; };
    std::vector<std::size_t> several;
    for (std::size_t j = 0; j < this->Jobs.size(); ++j)
      if (!single(this->Jobs[j]))
        several.push_back(j);
    lumen::ParallelFor(
      several.size(), this->Options.Threads,
      [&](std::size_t i)
      {
        FileJob& job = this->Jobs[several[i]];
        this->PerFile(several[i], 0,
          [&] {
            job.Source =
              lumen::InspectDICOMPixels(job.File, this->Series, framesInFile.at(job.File));
          });
      },
      this->Stage(0.0, 0.05), "checking " + SeriesName(this->Series));

    std::vector<WorkItem> items;
    for (std::size_t j = 0; j < this->Jobs.size(); ++j)
    {
      const FileJob& job = this->Jobs[j];
      if (this->Failed(j))
        continue;
      if (!single(job) && job.Source.Native)
        for (std::size_t i = 0; i < job.Frames.size(); ++i)
          items.push_back({ j, i, 1 });
      else
        items.push_back({ j, 0, job.Frames.size() });
    }
    // A native frame: copied into the output when its samples are the output values, else
    // converted.
    auto native = [&](const lumen::DICOMPixelSource& source,
                    const std::pair<int, std::size_t>& frame, const char* samples)
    {
      if (direct)
        std::memcpy(
          levels.Slice(0, frame.second), samples, static_cast<std::size_t>(source.FrameBytes));
      else
        this->Convert(levels, levels.Current(), frame.second, samples, bytes, form, rescales);
    };
    // One work item: its frames read or decoded into the output.
    auto decode = [&](const WorkItem& item)
    {
      const FileJob& job = this->Jobs[item.Job];
      thread_local std::vector<char> contents, samples;
      lumen::DICOMPixelSource source = job.Source;
      if (single(job))
      {
        const auto& frame = job.Frames.front();
        if (lumen::ReadDICOMFile(job.File, MaxFileInMemory, contents))
        {
          source =
            lumen::InspectDICOMPixels(job.File, this->Series, framesInFile.at(job.File), &contents);
          if (source.Native)
          {
            lumen::CheckNativeDICOMFrame(job.File, source, frame.first);
            native(source, frame,
              contents.data() + source.Offset +
                static_cast<long long>(frame.first) * source.FrameBytes);
            return;
          }
        }
        else
          source = lumen::InspectDICOMPixels(job.File, this->Series, framesInFile.at(job.File));
      }
      if (source.Native)
      {
        const auto& frame = job.Frames[item.First];
        samples.resize(static_cast<std::size_t>(source.FrameBytes));
        lumen::ReadNativeDICOMFrame(job.File, source, frame.first, samples.data());
        native(source, frame, samples.data());
        return;
      }
      thread_local lumen::DecodedPixels pixels;
      lumen::DecodeDICOMPixels(
        job.File, this->Series, job.PixelBytesInFile, pixels, source.PaddingOffset);
      for (std::size_t i = item.First; i < item.First + item.Count; ++i)
      {
        const auto& frame = job.Frames[i];
        if (frame.first >= pixels.Frames)
        {
          throw lumen::Error(job.File + ": frame " + std::to_string(frame.first + 1) +
            " is missing (the pixel data holds " + std::to_string(pixels.Frames) + ")");
        }
        this->Convert(levels, levels.Current(), frame.second, pixels.Frame(frame.first),
          pixels.BytesPerSample, form, rescales);
      }
    };
    lumen::ParallelFor(
      items.size(), this->Options.Threads,
      [&](std::size_t w) { this->PerFile(items[w].Job, w, [&] { decode(items[w]); }); },
      this->Stage(0.05, 0.85), "loading " + SeriesName(this->Series));
    return levels.Finish(this->Options.Threads, this->Stage(0.85, 0.95));
  }

  template <typename T>
  vtkSmartPointer<vtkDataArray> ResampleTyped(vtkDataArray* stack)
  {
    const std::size_t n = static_cast<std::size_t>(this->Grid.Dimensions[0]) *
      this->Grid.Dimensions[1] * this->Grid.Dimensions[2];
    auto out = NewArray(stack->GetDataType(), n);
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
};
}

namespace
{
/** The files of a series skipped so far, over the passes of one load. */
struct SkippedFiles
{
  std::size_t Files = 0;                                   // in the series as scanned
  std::vector<std::pair<std::string, std::string>> Failed; // file, its one-line error
};

lumen::DICOMVolume LoadSeries(const DICOMSeries& series, const lumen::DICOMLoadOptions& options,
  const lumen::DICOMProgress& progress, SkippedFiles* skipped);

/**
 * The policy for files of a series that fail their check, read or decoding (docs/dicom.md, "One
 * bad file in a series"): they are skipped and the series is loaded again from the others (so
 * that the geometry, the gaps reported as missing slices and the output type are those of the
 * files that load; a file that fails only in that pass is skipped the same way) -- unless every
 * file failed, more than one file in ten (at least one) failed, or fewer than two slices would
 * remain of a stack: then one error naming the series and the first failed file.
 */
lumen::DICOMVolume LoadWithoutFailedFiles(const DICOMSeries& series, const Loader& loader,
  const lumen::DICOMLoadOptions& options, const lumen::DICOMProgress& progress,
  SkippedFiles& skipped)
{
  using namespace lumen;
  std::map<std::string, bool> now;
  for (const auto& failure : loader.Failures)
  {
    skipped.Failed.emplace_back(loader.Jobs[failure.first].File, failure.second.second);
    now[loader.Jobs[failure.first].File] = true;
  }
  const std::size_t files = skipped.Files;
  const std::size_t failed = skipped.Failed.size();
  const std::string& first = skipped.Failed.front().second;
  const std::string more =
    failed > 1 ? " (and " + std::to_string(failed - 1) + " more files that fail)" : "";
  if (loader.Failures.size() == loader.Jobs.size())
  {
    if (files == 1)
      throw Error(first);
    throw Error(SeriesName(series) + ": none of its " + std::to_string(files) +
      " files can be loaded; " + first + more);
  }
  const std::size_t allowed = std::max<std::size_t>(1, files / 10);
  if (failed > allowed)
  {
    throw Error(SeriesName(series) + ": " + std::to_string(failed) + " of its " +
      std::to_string(files) + " files cannot be loaded (at most " + std::to_string(allowed) +
      " may be skipped); " + first + more);
  }
  DICOMSeries rest = series;
  rest.Frames.clear();
  for (const DICOMFrame& frame : series.Frames)
    if (!now.count(frame.File))
      rest.Frames.push_back(frame);
  rest.NumberOfFiles = series.NumberOfFiles - static_cast<int>(now.size());
  if (loader.Geometry.Order.size() >= 2 && AnalyzeDICOMStack(rest).Order.size() < 2)
  {
    throw Error(
      SeriesName(series) + ": " + first + " (without this file, fewer than two slices remain)");
  }
  return LoadSeries(rest, options, progress, &skipped);
}

lumen::DICOMVolume LoadSeries(const DICOMSeries& series, const lumen::DICOMLoadOptions& options,
  const lumen::DICOMProgress& progress, SkippedFiles* skipped)
{
  using namespace lumen;
  if (!series.Loadable)
    throw Error(SeriesName(series) + ": cannot be loaded as a volume: " + series.NotLoadableReason);
  if (series.Frames.empty() || series.Columns <= 0 || series.Rows <= 0)
    throw Error(SeriesName(series) + ": holds no image");
  DICOMVolume volume;
  Loader loader{ series, options, progress, AnalyzeDICOMStack(series), {}, {}, 0, false, {}, {} };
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
      loader.Jobs.push_back({ frame.File, {}, frame.PixelBytesInFile, {} });
    }
    loader.Jobs[it->second].Frames.emplace_back(frame.Frame, k);
  }

  // A file of several that fails is skipped (LoadWithoutFailedFiles); one file alone fails as
  // it always did, with its own error.
  if (skipped && skipped->Files == 0)
    skipped->Files = loader.Jobs.size();
  loader.Tolerant = skipped && skipped->Files > 1;
  loader.CheckPixelBytes();
  if (!loader.Failures.empty())
    return LoadWithoutFailedFiles(series, loader, options, progress, *skipped);
  vtkSmartPointer<vtkDataArray> scalars = loader.Pixels();
  if (!loader.Failures.empty())
  {
    scalars = nullptr; // the next pass allocates its own
    return LoadWithoutFailedFiles(series, loader, options, progress, *skipped);
  }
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
}

lumen::DICOMVolume lumen::LoadDICOMSeries(
  const DICOMSeries& series, const DICOMLoadOptions& options, const DICOMProgress& progress)
{
  InitializeDICOMLibrary();
  // What the decoders inside GDCM print on stderr (on every thread) joins the error or the
  // warnings as one line, so that a command's output stays one line.
  StderrCapture capture;
  DICOMVolume volume;
  SkippedFiles skipped;
  try
  {
    volume = LoadSeries(series, options, progress, &skipped);
  }
  catch (const Cancelled&)
  {
    const std::string said = OneLine(capture.Finish());
    if (!said.empty())
      std::cerr << SeriesName(series) << ": the decoder reported: " << said << "\n";
    throw;
  }
  catch (const Error& e)
  {
    const std::string said = OneLine(capture.Finish());
    if (said.empty())
      throw;
    throw Error(std::string(e.what()) + " (the decoder reported: " + said + ")");
  }
  catch (const std::bad_alloc&)
  {
    const std::string said = OneLine(capture.Finish());
    std::size_t frames = series.Frames.size();
    throw Error(SeriesName(series) + ": out of memory for a volume of " +
      std::to_string(series.Columns) + " x " + std::to_string(series.Rows) + " x " +
      std::to_string(frames) + " voxels or more" +
      (said.empty() ? std::string() : " (the decoder reported: " + said + ")"));
  }
  catch (...)
  {
    const std::string said = OneLine(capture.Finish());
    if (!said.empty())
      std::cerr << SeriesName(series) << ": the decoder reported: " << said << "\n";
    throw;
  }
  const std::string said = OneLine(capture.Finish());
  if (!said.empty())
    volume.Warnings.push_back(SeriesName(series) + ": the decoder reported: " + said);
  // The skipped files come first: they are what a reader of the warnings must see.
  std::vector<std::string> warnings;
  for (const auto& failure : skipped.Failed)
    warnings.push_back(failure.second + "; skipped: the series is loaded without this file (" +
      std::to_string(skipped.Failed.size()) + " of " + std::to_string(skipped.Files) +
      " files skipped)");
  volume.Warnings.insert(volume.Warnings.begin(), warnings.begin(), warnings.end());
  return volume;
}
