#include "lumenFuzzSupport.h"

#include "lumenError.h"

#include <zlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace
{
lumen::fuzz::Outcome Last = lumen::fuzz::Outcome::Refused;
std::string& Directory()
{
  static std::string directory;
  return directory;
}

void RemoveOwnDirectory()
{
  std::error_code ignored;
  std::filesystem::remove_all(Directory(), ignored);
}
}

void lumen::fuzz::Record(Outcome outcome)
{
  Last = outcome;
}

lumen::fuzz::Outcome lumen::fuzz::LastOutcome()
{
  return Last;
}

void lumen::fuzz::ResetOutcome()
{
  Last = Outcome::Refused;
}

void lumen::fuzz::Guarded(const std::function<void()>& work)
{
  try
  {
    work();
    Record(Outcome::Accepted);
  }
  catch (const lumen::Error&)
  {
    Record(Outcome::Refused);
  }
}

void lumen::fuzz::SetInputDirectory(const std::string& directory)
{
  Directory() = directory;
}

std::string lumen::fuzz::InputDirectory()
{
  if (Directory().empty())
  {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::path base =
      fs::is_directory("/dev/shm", error) ? fs::path("/dev/shm") : fs::temp_directory_path();
    Directory() = (base / ("lumen-fuzz-" + std::to_string(::getpid()))).string();
    fs::create_directories(Directory());
    std::atexit(RemoveOwnDirectory);
  }
  return Directory();
}

std::string lumen::fuzz::WriteInput(
  const std::uint8_t* data, std::size_t size, const std::string& name)
{
  const std::string path = InputDirectory() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

std::string lumen::fuzz::WriteGzipInput(
  const std::uint8_t* data, std::size_t size, const std::string& name)
{
  const std::string path = InputDirectory() + "/" + name;
  gzFile out = gzopen(path.c_str(), "wb1");
  if (out)
  {
    // gzwrite takes an unsigned length; the inputs are far below 4 GiB (-max_len).
    if (size > 0)
      gzwrite(out, data, static_cast<unsigned>(size));
    gzclose(out);
  }
  return path;
}

void lumen::fuzz::RemoveInput(const std::string& path)
{
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

void lumen::fuzz::Initialize()
{
  static const bool once = setenv("LUMEN_STDERR_CAPTURE", "0", 0) == 0;
  (void)once;
}
