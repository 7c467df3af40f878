// lumen-dicom-bench: load time and throughput of whole DICOM series, Lumen's loader against
// vtkGDCMImageReader (libvtkgdcm-dev, linked only here) on the same files, warm and cold cache.
// Not a ctest test: timings depend on the machine, so nothing here has a threshold.
#include "lumenDICOMScanner.h"
#include "lumenDICOMSeriesLoader.h"
#include "lumenError.h"
#include "lumenSyntheticDICOM.h"

#include <vtkGDCMImageReader.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const Usage =
  R"(usage: lumen-dicom-bench [--data-dir DIR] [--work-dir DIR] [--runs N] [--threads N]
                         [--slices N] [--case NAME]

Loads whole DICOM series with Lumen's loader (lumen::ScanDICOM + lumen::LoadDICOMSeries:
scanning, grouping, structure checks, sorting, decoding, rescale, and the default resampling of
uneven or tilted stacks; once more with that resampling off: Keep, tilt kept) and with
vtkGDCMImageReader given the same files in Lumen's sorted order, and prints a Markdown table of
the median, smallest and largest load time and the MB/s at the median (decoded output bytes,
10^6 per second) over N runs, with the file cache warm (after one untimed run of each) and cold
(posix_fadvise(POSIX_FADV_DONTNEED) on every file before each run: the kernel drops clean
cached pages it is not otherwise holding). The three readers take turns run by run.

  --data-dir DIR  the third-party data (default: the build's LUMEN_DATA_DIR)
  --work-dir DIR  where archives are extracted and the synthetic series is written
                  (default: ./lumen-dicom-bench-work)
  --runs N        timed runs per case and cache state, 1..100 (default 5)
  --threads N     Lumen's decoding threads, 0 = one per hardware thread (default 0)
  --slices N      slices of the synthetic 512 x 512 int16 series, 2..2000 (default 300)
  --case NAME     only one: ge-tilt, s2010, abdomen-j2k, synthetic
)";

struct Case
{
  std::string Name;
  std::string Directory;
  std::string What;
};

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void DropFromCache(const std::vector<std::string>& files)
{
  for (const auto& file : files)
  {
    const int fd = ::open(file.c_str(), O_RDONLY);
    if (fd < 0)
      throw lumen::Error(file + ": cannot be opened to drop it from the cache");
    ::fdatasync(fd);
    ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
    ::close(fd);
  }
}

std::string Extract(const std::string& data, const std::string& archive, const std::string& work,
  const std::string& inner)
{
  const std::string source = data + "/" + archive;
  if (!fs::exists(source))
    return "";
  const std::string dir = work + "/" + archive + ".d";
  if (!fs::exists(dir + "/" + inner))
  {
    fs::create_directories(dir);
    const std::string command =
      "cd '" + dir + "' && '" LUMEN_CMAKE_COMMAND "' -E tar xf '" + source + "'";
    if (std::system(command.c_str()) != 0)
      throw lumen::Error(source + ": cannot be extracted");
  }
  return dir + "/" + inner;
}

std::string Synthetic(const std::string& work, int slices)
{
  const std::string dir = work + "/synthetic-512x512x" + std::to_string(slices);
  if (fs::exists(dir + "/done"))
    return dir;
  fs::remove_all(dir);
  fs::create_directories(dir);
  lumen::test::SyntheticSeries s;
  s.Directory = dir;
  s.Columns = 512;
  s.Rows = 512;
  s.Positions.clear();
  for (int k = 0; k < slices; ++k)
    s.Positions.push_back({ { 0, 0, 1.25 * k } });
  s.Intercepts.assign(static_cast<std::size_t>(slices), -1024);
  lumen::test::WriteSyntheticSeries(s);
  std::FILE* done = std::fopen((dir + "/done").c_str(), "w");
  if (done)
    std::fclose(done);
  return dir;
}

/** The series' files in Lumen's order: by position along the slice normal. */
std::vector<std::string> SortedFiles(const lumen::DICOMSeries& series)
{
  std::vector<lumen::DICOMFrame> frames = series.Frames;
  const auto& o = frames.front().Orientation;
  const double n[3] = { o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5],
    o[0] * o[4] - o[1] * o[3] };
  std::stable_sort(frames.begin(), frames.end(),
    [&n](const lumen::DICOMFrame& a, const lumen::DICOMFrame& b)
    {
      return a.Position[0] * n[0] + a.Position[1] * n[1] + a.Position[2] * n[2] <
        b.Position[0] * n[0] + b.Position[1] * n[1] + b.Position[2] * n[2];
    });
  std::vector<std::string> files;
  for (const auto& f : frames)
    if (files.empty() || files.back() != f.File)
      files.push_back(f.File);
  return files;
}

struct Timing
{
  double Seconds = 0;
  double Bytes = 0;
};

Timing TimeLumen(const std::string& dir, int threads, bool resample)
{
  const auto start = Clock::now();
  const lumen::DICOMScanResult scan = lumen::ScanDICOM(dir);
  lumen::DICOMLoadOptions options;
  options.Threads = threads;
  if (!resample)
  {
    options.UnevenSpacing = lumen::UnevenSpacingPolicy::Keep;
    options.ResampleTilt = false;
  }
  const lumen::DICOMVolume v =
    lumen::LoadDICOMSeries(lumen::SelectDICOMSeries(scan, "", dir), options);
  Timing t;
  t.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  t.Bytes = static_cast<double>(v.Image->GetNumberOfPoints()) * v.Image->GetScalarSize();
  return t;
}

Timing TimeGDCMReader(const std::vector<std::string>& files)
{
  const auto start = Clock::now();
  vtkNew<vtkStringArray> names;
  for (const auto& f : files)
    names->InsertNextValue(f);
  vtkNew<vtkGDCMImageReader> reader;
  reader->SetFileNames(names);
  reader->Update();
  Timing t;
  t.Seconds = std::chrono::duration<double>(Clock::now() - start).count();
  vtkImageData* image = reader->GetOutput();
  t.Bytes = static_cast<double>(image->GetNumberOfPoints()) * image->GetScalarSize();
  if (t.Bytes <= 0)
    throw lumen::Error("vtkGDCMImageReader read nothing from " + files.front());
  return t;
}

bool ParseInt(const std::string& text, int low, int high, int& value)
{
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  value = std::stoi(text);
  return value >= low && value <= high;
}
}

int main(int argc, char* argv[])
{
  std::string data = LUMEN_DATA_DIR, work = "lumen-dicom-bench-work", only;
  int runs = 5, threads = 0, slices = 300;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      return 0;
    }
    const bool known = arg == "--data-dir" || arg == "--work-dir" || arg == "--runs" ||
      arg == "--threads" || arg == "--slices" || arg == "--case";
    if (!known)
    {
      std::cerr << "lumen-dicom-bench: " << arg << ": unknown option (see --help)\n";
      return 2;
    }
    if (i + 1 >= argc || std::string(argv[i + 1]).empty())
    {
      std::cerr << "lumen-dicom-bench: " << arg << ": missing value\n";
      return 2;
    }
    const std::string value = argv[++i];
    bool ok = true;
    if (arg == "--data-dir")
      data = value;
    else if (arg == "--work-dir")
      work = value;
    else if (arg == "--case")
      ok = (only = value) == "ge-tilt" || only == "s2010" || only == "abdomen-j2k" ||
        only == "synthetic";
    else if (arg == "--runs")
      ok = ParseInt(value, 1, 100, runs);
    else if (arg == "--threads")
      ok = ParseInt(value, 0, 1024, threads);
    else
      ok = ParseInt(value, 2, 2000, slices);
    if (!ok)
    {
      std::cerr << "lumen-dicom-bench: " << arg << ": '" << value << "' is out of range\n";
      return 2;
    }
  }
  // vtkGDCMImageReader turns GDCM's warnings on whenever VTK's are (S2010 has no
  // PhotometricInterpretation, and GDCM says so for every file); the table is the output.
  vtkObject::GlobalWarningDisplayOff();
  try
  {
    fs::create_directories(work);
    std::vector<Case> cases;
    const auto add = [&](const std::string& name, const std::string& dir, const std::string& what)
    {
      if (!only.empty() && only != name)
        return;
      if (dir.empty())
        std::cerr << "lumen-dicom-bench: " << name << ": skipped, its archive is not in " << data
                  << "\n";
      else
        cases.push_back({ name, dir, what });
    };
    add("ge-tilt", Extract(data, "ct-head-ge-tilt.tar.xz", work, "GE"),
      "28 x 512², int16, explicit LE, gantry tilt + uneven spacing (Lumen resamples)");
    add("s2010", Extract(data, "ct-head-phantom-philips.tar.xz", work, "S2010"),
      "28 x 512², int16, rescale -1024");
    add("abdomen-j2k",
      Extract(data, "ct-abdomen-totalseg.tar.xz", work, "ct-abdomen-totalseg/dicom"),
      "20 x 512², JPEG 2000 lossless, empty UIDs");
    if (only.empty() || only == "synthetic")
      cases.push_back({ "synthetic", Synthetic(work, slices),
        std::to_string(slices) + " x 512², int16, explicit LE, written by the benchmark" });
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    const int lumenThreads = threads > 0 ? threads : static_cast<int>(hardware);
    std::cout << "| series | what | reader | threads | cache | median s | min - max s | MB/s |\n"
              << "|---|---|---|---|---|---|---|---|\n";
    for (const Case& c : cases)
    {
      const lumen::DICOMScanResult scan = lumen::ScanDICOM(c.Directory);
      const std::vector<std::string> files =
        SortedFiles(lumen::SelectDICOMSeries(scan, "", c.Directory));
      const std::vector<std::pair<std::string, std::function<Timing()>>> readers{
        { "Lumen (scan + load)", [&]() { return TimeLumen(c.Directory, threads, true); } },
        { "Lumen, no resampling", [&]() { return TimeLumen(c.Directory, threads, false); } },
        { "vtkGDCMImageReader", [&]() { return TimeGDCMReader(files); } }
      };
      for (const bool cold : { false, true })
      {
        // The readers take turns run by run, so that a change in the machine's load (other
        // processes) falls on all of them alike.
        std::vector<std::vector<double>> seconds(readers.size());
        std::vector<double> bytes(readers.size(), 0.0);
        if (!cold)
          for (const auto& reader : readers)
            reader.second(); // warms the cache
        for (int r = 0; r < runs; ++r)
          for (std::size_t i = 0; i < readers.size(); ++i)
          {
            if (cold)
              DropFromCache(files);
            const Timing t = readers[i].second();
            seconds[i].push_back(t.Seconds);
            bytes[i] = t.Bytes;
          }
        for (std::size_t i = 0; i < readers.size(); ++i)
        {
          const double median = Median(seconds[i]);
          const auto range = std::minmax_element(seconds[i].begin(), seconds[i].end());
          char line[512];
          std::snprintf(line, sizeof(line),
            "| %s | %s | %s | %d | %s | %.3f | %.3f - %.3f | %.0f |\n", c.Name.c_str(),
            c.What.c_str(), readers[i].first.c_str(), readers[i].first[0] == 'L' ? lumenThreads : 1,
            cold ? "cold" : "warm", median, *range.first, *range.second, bytes[i] / median / 1e6);
          std::cout << line << std::flush;
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "lumen-dicom-bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
