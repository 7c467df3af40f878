#include "lumenDICOMPixelDecoder.h"

#include "lumenDICOMStructureCheck.h"
#include "lumenError.h"

#include <gdcmPixmap.h>
#include <gdcmPixmapReader.h>
#include <gdcmTransferSyntax.h>

#include <algorithm>
#include <fstream>

lumen::DecodedPixels lumen::DecodeDICOMPixels(
  const std::string& file, const DICOMSeries& series, long long pixelBytesInFile)
{
  // Checked again: the file may have changed since the scan, and GDCM aborts on corrupt ones.
  DICOMExpectedImage attributes;
  attributes.Columns = series.Columns;
  attributes.Rows = series.Rows;
  attributes.BitsAllocated = series.Format.BitsAllocated;
  attributes.Frames = static_cast<int>(std::count_if(series.Frames.begin(), series.Frames.end(),
    [&file](const DICOMFrame& frame) { return frame.File == file; }));
  DICOMNativePixels native;
  const std::string problem = CheckDICOMFileStructure(file, &attributes, nullptr, &native);
  if (!problem.empty())
    throw Error(file + ": " + problem);
  const DICOMPixelFormat& format = series.Format;
  const int bytes = format.BitsAllocated / 8;
  if (native.Offset >= 0 && format.SamplesPerPixel == 1 &&
    (format.BitsAllocated == 8 || format.BitsAllocated == 16 || format.BitsAllocated == 32))
  {
    // Uncompressed little endian: the bytes are the samples (on this little-endian host); read
    // them without GDCM, which would
    // read the whole file into memory and copy the buffer once more.
    DecodedPixels out;
    out.BytesPerSample = bytes;
    out.FrameSamples = static_cast<std::size_t>(series.Columns) * series.Rows;
    const long long frameBytes = static_cast<long long>(out.FrameSamples) * bytes;
    if (frameBytes <= 0 || native.Length < frameBytes)
    {
      throw Error(file + ": truncated: " + std::to_string(native.Length) +
        " bytes of pixel data where a frame needs " + std::to_string(frameBytes));
    }
    out.Frames = static_cast<int>(std::min<long long>(native.Length / frameBytes, 1 << 30));
    out.Buffer.resize(static_cast<std::size_t>(out.Frames) * static_cast<std::size_t>(frameBytes));
    std::ifstream in(file, std::ios::binary);
    in.seekg(native.Offset);
    if (!in.read(out.Buffer.data(), static_cast<std::streamsize>(out.Buffer.size())))
      throw Error(file + ": the pixel data cannot be read");
    return out;
  }
  // PixmapReader, not ImageReader: the pixels are all Lumen takes from GDCM (geometry and rescale
  // come from its own scan), and ImageReader's geometry code asserts on corrupt enhanced objects.
  gdcm::PixmapReader reader;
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
  DecodedPixels out;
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
  return out;
}
