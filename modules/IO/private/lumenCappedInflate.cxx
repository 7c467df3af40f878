#include "lumenCappedInflate.h"

#include "lumenError.h"

#include <zlib.h>

#include <cstdio>
#include <memory>

namespace
{
constexpr std::size_t Chunk = 256 * 1024;

struct FileCloser
{
  void operator()(std::FILE* f) const { std::fclose(f); }
};

struct Inflater
{
  z_stream Stream{};
  bool Open = false;
  ~Inflater()
  {
    if (this->Open)
      inflateEnd(&this->Stream);
  }
};

// An uninitialised byte buffer.
struct Buffer
{
  explicit Buffer(std::size_t n)
    : Data(new unsigned char[n])
    , Size(n)
  {
  }
  unsigned char* data() { return this->Data.get(); }
  unsigned char& operator[](std::size_t i) { return this->Data[i]; }
  std::size_t size() const { return this->Size; }
  std::unique_ptr<unsigned char[]> Data;
  std::size_t Size;
};

std::string Count(std::uint64_t n)
{
  return std::to_string(n);
}
}

lumen::InflateCount lumen::InflateCapped(const std::string& path, std::uint64_t offset,
  std::int64_t length, std::uint64_t expected, const std::string& what,
  const std::function<void(const unsigned char*, std::size_t)>& sink)
{
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file)
    throw Error(path + ": cannot open");
  if (fseeko(file.get(), static_cast<off_t>(offset), SEEK_SET) != 0)
    throw Error(path + ": cannot seek to the compressed data at byte " + Count(offset));

  Inflater inflater;
  // 47: a zlib or a gzip header, detected from the first bytes.
  if (inflateInit2(&inflater.Stream, 47) != Z_OK)
    throw Error(path + ": cannot start zlib");
  inflater.Open = true;

  // Buffers no larger than the stream and its promised output need (a VTI zlib block is 32 KiB),
  // left uninitialised: zeroing 512 KiB per block cost more than inflating it.
  const std::size_t inSize = length >= 0 && static_cast<std::uint64_t>(length) < Chunk
    ? static_cast<std::size_t>(length) + 2
    : Chunk;
  const std::size_t outSize = expected < Chunk ? static_cast<std::size_t>(expected) + 1 : Chunk;
  Buffer in(inSize);
  Buffer out(outSize);
  InflateCount count;
  std::uint64_t left = length < 0 ? UINT64_MAX : static_cast<std::uint64_t>(length);
  bool gzip = false;
  bool first = true;
  bool ended = false;
  while (!ended)
  {
    if (inflater.Stream.avail_in == 0)
    {
      const std::size_t want = left < in.size() ? static_cast<std::size_t>(left) : in.size();
      const std::size_t got = want ? std::fread(in.data(), 1, want, file.get()) : 0;
      if (got == 0)
        break; // the input ends before the stream does
      if (first)
      {
        gzip = got >= 2 && in[0] == 0x1f && in[1] == 0x8b;
        first = false;
      }
      left -= got;
      count.Consumed += got;
      inflater.Stream.next_in = in.data();
      inflater.Stream.avail_in = static_cast<uInt>(got);
    }
    inflater.Stream.next_out = out.data();
    inflater.Stream.avail_out = static_cast<uInt>(out.size());
    const int status = inflate(&inflater.Stream, Z_NO_FLUSH);
    const std::size_t produced = out.size() - inflater.Stream.avail_out;
    count.Produced += produced;
    if (count.Produced > expected)
    {
      throw Error(path + ": " + what + " decompresses to more than the " + Count(expected) +
        " bytes the header promises");
    }
    if (produced && sink)
      sink(out.data(), produced);
    if (status == Z_STREAM_END)
    {
      // Another gzip member may follow (gzread reads them all); a zlib stream ends here.
      if (!gzip)
        break;
      if (inflater.Stream.avail_in < 2)
      {
        // Keep the byte left over (if any) and read on, to see the next member's magic.
        const std::size_t kept = inflater.Stream.avail_in;
        if (kept)
          in[0] = inflater.Stream.next_in[0];
        const std::size_t room = in.size() - kept;
        const std::size_t want = left < room ? static_cast<std::size_t>(left) : room;
        const std::size_t got = want ? std::fread(in.data() + kept, 1, want, file.get()) : 0;
        left -= got;
        count.Consumed += got;
        inflater.Stream.next_in = in.data();
        inflater.Stream.avail_in = static_cast<uInt>(kept + got);
      }
      if (inflater.Stream.avail_in < 2 || inflater.Stream.next_in[0] != 0x1f ||
        inflater.Stream.next_in[1] != 0x8b)
        ended = true; // trailing bytes that are no gzip member: gzread ignores them too
      else
        inflateReset(&inflater.Stream);
      continue;
    }
    if (status == Z_BUF_ERROR && inflater.Stream.avail_in == 0)
      continue; // needs more input
    if (status != Z_OK)
    {
      const char* reason = inflater.Stream.msg ? inflater.Stream.msg : zError(status);
      throw Error(path + ": " + what + " is corrupt after " + Count(count.Produced) +
        " bytes (zlib: " + reason + ")");
    }
  }
  if (count.Produced < expected)
  {
    throw Error(path + ": " + what + " ends after " + Count(count.Produced) + " of the " +
      Count(expected) + " bytes the header promises");
  }
  return count;
}
