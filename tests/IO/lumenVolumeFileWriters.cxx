#include "lumenVolumeFileWriters.h"

#include "lumenError.h"
#include "lumenTestSupport.h"
#include "lumenVolumeFileReader.h"

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace
{
template <typename T>
void Put(std::string& bytes, std::size_t offset, T value)
{
  std::memcpy(&bytes[offset], &value, sizeof(T));
}
}

std::string lumen::test::VolumePath(const std::string& name)
{
  const std::string dir = OutputDirectory() + "/volume-headers";
  mkdir(dir.c_str(), 0755);
  return dir + "/" + name;
}

void lumen::test::WriteBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string lumen::test::Zlib(const std::string& bytes)
{
  uLongf size = compressBound(static_cast<uLong>(bytes.size()));
  std::string out(size, '\0');
  compress2(reinterpret_cast<Bytef*>(&out[0]), &size, reinterpret_cast<const Bytef*>(bytes.data()),
    static_cast<uLong>(bytes.size()), 6);
  out.resize(size);
  return out;
}

std::string lumen::test::Gzip(const std::string& bytes)
{
  z_stream s{};
  deflateInit2(&s, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&s, static_cast<uLong>(bytes.size())) + 32, '\0');
  s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  s.avail_in = static_cast<uInt>(bytes.size());
  s.next_out = reinterpret_cast<Bytef*>(&out[0]);
  s.avail_out = static_cast<uInt>(out.size());
  deflate(&s, Z_FINISH);
  out.resize(s.total_out);
  deflateEnd(&s);
  return out;
}

void lumen::test::WriteGzipWithZeros(
  const std::string& path, const std::string& prefix, std::uint64_t zeros)
{
  gzFile file = gzopen(path.c_str(), "wb9");
  ASSERT_NE(file, nullptr) << path;
  gzwrite(file, prefix.data(), static_cast<unsigned>(prefix.size()));
  const std::string block(1 << 20, '\0');
  for (std::uint64_t left = zeros; left > 0;)
  {
    const unsigned n = static_cast<unsigned>(left < block.size() ? left : block.size());
    gzwrite(file, block.data(), n);
    left -= n;
  }
  gzclose(file);
}

std::string lumen::test::Int16Ramp(std::size_t count)
{
  std::string bytes(2 * count, '\0');
  for (std::size_t i = 0; i < count; ++i)
    Put(bytes, 2 * i, static_cast<std::int16_t>(i));
  return bytes;
}

std::string lumen::test::Nifti1::Bytes() const
{
  std::string h(352, '\0');
  Put<std::int32_t>(h, 0, 348);
  for (int i = 0; i < 8; ++i)
  {
    Put(h, 40 + 2 * i, this->Dim[i]);
    Put(h, 76 + 4 * i, this->PixDim[i]);
  }
  Put(h, 70, this->DataType);
  Put(h, 72, this->BitPix);
  Put(h, 108, this->VoxOffset);
  Put(h, 112, this->Slope);
  Put(h, 116, this->Intercept);
  Put<std::int16_t>(h, 252, 0); // qform_code
  Put<std::int16_t>(h, 254, 0); // sform_code
  std::memcpy(&h[344], "n+1\0", 4);
  return h;
}

std::string lumen::test::Nifti2::Bytes() const
{
  std::string h(544, '\0');
  Put<std::int32_t>(h, 0, 540);
  std::memcpy(&h[4], "n+2\0\r\n\032\n", 8);
  Put(h, 12, this->DataType);
  Put(h, 14, this->BitPix);
  for (int i = 0; i < 8; ++i)
  {
    Put(h, 16 + 8 * i, this->Dim[i]);
    Put(h, 104 + 8 * i, this->PixDim[i]);
  }
  Put(h, 168, this->VoxOffset);
  Put(h, 176, this->Slope);
  Put(h, 184, this->Intercept);
  return h;
}

std::string lumen::test::ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string lumen::test::ReplaceFirst(
  std::string text, const std::string& from, const std::string& to)
{
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the file";
  if (at != std::string::npos)
    text.replace(at, from.size(), to);
  return text;
}

std::string lumen::test::ReadError(const std::string& path)
{
  try
  {
    lumen::ReadVolumeFile(path);
  }
  catch (const lumen::Error& e)
  {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return "";
}

lumen::test::ScopedMemoryLimit::ScopedMemoryLimit(const char* value)
{
  if (const char* previous = std::getenv("LUMEN_VOLUME_MEMORY_LIMIT"))
  {
    this->Previous = previous;
    this->HadPrevious = true;
  }
  setenv("LUMEN_VOLUME_MEMORY_LIMIT", value, 1);
}

lumen::test::ScopedMemoryLimit::~ScopedMemoryLimit()
{
  if (this->HadPrevious)
    setenv("LUMEN_VOLUME_MEMORY_LIMIT", this->Previous.c_str(), 1);
  else
    unsetenv("LUMEN_VOLUME_MEMORY_LIMIT");
}
