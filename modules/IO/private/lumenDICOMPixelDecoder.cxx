#include "lumenDICOMPixelDecoder.h"

#include "lumenDICOMStructureCheck.h"
#include "lumenError.h"

#include <gdcmPixmap.h>
#include <gdcmPixmapReader.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <limits>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

lumen::DICOMPixelSource lumen::InspectDICOMPixels(const std::string& file,
  const DICOMSeries& series, int framesInFile, const std::vector<char>* contents)
{
  DICOMExpectedImage attributes;
  attributes.Columns = series.Columns;
  attributes.Rows = series.Rows;
  attributes.BitsAllocated = series.Format.BitsAllocated;
  attributes.Frames = framesInFile;
  DICOMNativePixels native;
  const std::string problem = contents
    ? CheckDICOMStructure(reinterpret_cast<const std::uint8_t*>(contents->data()), contents->size(),
        &attributes, nullptr, &native)
    : CheckDICOMFileStructure(file, &attributes, nullptr, &native);
  if (!problem.empty())
    throw Error(file + ": " + problem);
  DICOMPixelSource source;
  source.PaddingOffset = native.PaddingOffset;
  const DICOMPixelFormat& format = series.Format;
  if (native.Offset < 0 || format.SamplesPerPixel != 1 ||
    (format.BitsAllocated != 8 && format.BitsAllocated != 16 && format.BitsAllocated != 32))
    return source;
  // Uncompressed little endian: the bytes are the samples (on this little-endian host), read
  // without GDCM, which would read the whole file into memory and copy the buffer once more.
  source.Native = true;
  source.Offset = native.Offset;
  source.FrameBytes =
    static_cast<long long>(series.Columns) * series.Rows * (format.BitsAllocated / 8);
  if (source.FrameBytes <= 0 || native.Length < source.FrameBytes)
  {
    throw Error(file + ": truncated: " + std::to_string(native.Length) +
      " bytes of pixel data where a frame needs " + std::to_string(source.FrameBytes));
  }
  source.NativeFrames =
    static_cast<int>(std::min<long long>(native.Length / source.FrameBytes, 1 << 30));
  return source;
}

bool lumen::ReadDICOMFile(const std::string& file, std::size_t limit, std::vector<char>& out)
{
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw Error(file + ": cannot be opened");
  struct stat st;
  if (::fstat(fd, &st) != 0)
  {
    ::close(fd);
    throw Error(file + ": cannot be read");
  }
  const std::size_t size = static_cast<std::size_t>(st.st_size);
  if (size > limit)
  {
    ::close(fd);
    return false;
  }
  out.resize(size);
  std::size_t done = 0;
  while (done < size)
  {
    const ssize_t n = ::pread(fd, out.data() + done, size - done, static_cast<off_t>(done));
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
    {
      ::close(fd);
      throw Error(file + ": cannot be read (" +
        std::string(n == 0 ? "it became shorter while being read" : "read error") + ")");
    }
    done += static_cast<std::size_t>(n);
  }
  ::close(fd);
  return true;
}

void lumen::PrefetchDICOMFile(const std::string& file, long long offset, long long length)
{
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return;
  ::posix_fadvise(fd, static_cast<off_t>(offset), static_cast<off_t>(length), POSIX_FADV_WILLNEED);
  ::close(fd);
}

void lumen::CheckNativeDICOMFrame(
  const std::string& file, const DICOMPixelSource& source, int frame)
{
  if (frame < 0 || frame >= source.NativeFrames)
  {
    throw Error(file + ": frame " + std::to_string(frame + 1) +
      " is missing (the pixel data holds " + std::to_string(source.NativeFrames) + ")");
  }
}

void lumen::ReadNativeDICOMFrame(
  const std::string& file, const DICOMPixelSource& source, int frame, char* out)
{
  CheckNativeDICOMFrame(file, source, frame);
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw Error(file + ": cannot be opened to read its pixel data");
  long long done = 0;
  const long long start = source.Offset + static_cast<long long>(frame) * source.FrameBytes;
  while (done < source.FrameBytes)
  {
    const ssize_t n = ::pread(fd, out + done, static_cast<std::size_t>(source.FrameBytes - done),
      static_cast<off_t>(start + done));
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
    {
      ::close(fd);
      throw Error(file + ": the pixel data cannot be read (" +
        (n == 0 ? std::string("the file ends early; it changed since it was checked?")
                : std::string("read error")) +
        ")");
    }
    done += n;
  }
  ::close(fd);
}

void lumen::DecodeDICOMPixels(const std::string& file, const DICOMSeries& series,
  long long pixelBytesInFile, DecodedPixels& out, long long paddingOffset)
{
  // PixmapReader, not ImageReader: the pixels are all Lumen takes from GDCM (geometry and rescale
  // come from its own scan), and ImageReader's geometry code asserts on corrupt enhanced objects.
  gdcm::PixmapReader reader;
  // A padded file is given to GDCM without its padding, from memory.
  std::vector<char> unpadded;
  std::istringstream stream;
  if (paddingOffset >= 0)
  {
    if (!ReadDICOMFile(file, std::numeric_limits<std::size_t>::max(), unpadded) ||
      static_cast<long long>(unpadded.size()) < paddingOffset)
      throw Error(file + ": cannot be read (it changed since it was checked?)");
    stream.str(std::string(unpadded.data(), static_cast<std::size_t>(paddingOffset)));
    unpadded = std::vector<char>();
    reader.SetStream(stream);
  }
  else
    reader.SetFileName(file.c_str());
  if (!reader.Read())
  {
    throw Error(file + ": cannot be read as a DICOM image (truncated or corrupt pixel data?)");
  }
  const gdcm::Pixmap& image = reader.GetPixmap();
  const unsigned int* dims = image.GetDimensions();
  if (static_cast<int>(dims[0]) != series.Columns || static_cast<int>(dims[1]) != series.Rows)
  {
    throw Error(file + ": " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " pixels where the series has " + std::to_string(series.Columns) + " x " +
      std::to_string(series.Rows));
  }
  // The header's BitsStored, HighBit and PixelRepresentation govern: GDCM reports a JPEG 2000
  // codestream's own precision here, which may be wider.
  if (image.GetPixelFormat().GetSamplesPerPixel() != 1)
    throw Error(file + ": colour pixel data in a monochrome series");
  const DICOMPixelFormat& f = series.Format;
  out.Frames = image.GetNumberOfDimensions() > 2 ? static_cast<int>(dims[2]) : 1;
  out.FrameSamples = static_cast<std::size_t>(dims[0]) * dims[1];
  const unsigned long length = image.GetBufferLength();
  const std::size_t samples = out.FrameSamples * static_cast<std::size_t>(out.Frames);
  if (samples == 0 || length % samples != 0)
  {
    throw Error(file + ": " + std::to_string(length) + " bytes of pixel data for " +
      std::to_string(samples) + " pixels");
  }
  out.BytesPerSample = static_cast<int>(length / samples);
  const int expected = f.BitsAllocated <= 8 ? 1 : f.BitsAllocated <= 16 ? 2 : 4;
  if (out.BytesPerSample != expected)
  {
    throw Error(file + ": decoded " + std::to_string(out.BytesPerSample) +
      " bytes per pixel where " + std::to_string(f.BitsAllocated) + " bits are allocated");
  }
  // Uncompressed data shorter than the frames: GDCM would hand out whatever memory held.
  if (pixelBytesInFile >= 0 && static_cast<unsigned long long>(pixelBytesInFile) < length)
  {
    throw Error(file + ": truncated: " + std::to_string(std::max(0LL, pixelBytesInFile)) +
      " bytes of pixel data where " + std::to_string(length) + " are needed");
  }
  out.Buffer.resize(length);
  if (!image.GetBuffer(out.Buffer.data()))
  {
    const gdcm::TransferSyntax& ts = image.GetTransferSyntax();
    throw Error(file + ": the pixel data cannot be decoded (transfer syntax " +
      std::string(ts.GetString() ? ts.GetString() : "unknown") + "; truncated or corrupt?)");
  }
}
