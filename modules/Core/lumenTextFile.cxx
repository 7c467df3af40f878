#include "lumenTextFile.h"

#include "lumenError.h"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
// What a non-regular file is, for the message.
const char* KindOf(mode_t mode)
{
  if (S_ISDIR(mode))
  {
    return "a directory";
  }
  if (S_ISFIFO(mode))
  {
    return "a FIFO";
  }
  if (S_ISCHR(mode))
  {
    return "a character device";
  }
  if (S_ISBLK(mode))
  {
    return "a block device";
  }
  if (S_ISSOCK(mode))
  {
    return "a socket";
  }
  return "not a plain file";
}

// Closes the descriptor on every path out of ReadTextFile.
struct Descriptor
{
  int Fd = -1;
  ~Descriptor()
  {
    if (this->Fd >= 0)
    {
      ::close(this->Fd);
    }
  }
};
}

std::string lumen::DescribeBytes(std::size_t bytes)
{
  if (bytes >= (std::size_t(1) << 20) && bytes % (std::size_t(1) << 20) == 0)
  {
    return std::to_string(bytes >> 20) + " MiB";
  }
  if (bytes >= 1024 && bytes % 1024 == 0)
  {
    return std::to_string(bytes >> 10) + " KiB";
  }
  return std::to_string(bytes) + " bytes";
}

std::string lumen::ReadTextFile(
  const std::string& path, const std::string& what, std::size_t maximumBytes)
{
  const std::string name = what + " " + path;
  auto fail = [&](const std::string& reason) { throw lumen::Error(name + ": " + reason); };
  auto notRegular = [&](mode_t mode)
  { fail(std::string("not a regular file (") + KindOf(mode) + ")"); };
  auto tooLarge = [&]()
  {
    fail("larger than the " + DescribeBytes(maximumBytes) + " limit of a " + what +
      " file (shipped ones are a few KB)");
  };

  // The type first, so that opening a FIFO cannot wait for a writer, nor a socket fail vaguely.
  struct stat info
  {
  };
  if (::stat(path.c_str(), &info) != 0)
  {
    fail(std::string("cannot open file (") + std::strerror(errno) + ")");
  }
  if (!S_ISREG(info.st_mode))
  {
    notRegular(info.st_mode);
  }
  // O_NONBLOCK: should the path have become a FIFO since, open returns at once (and fstat
  // refuses it).
  Descriptor file;
  file.Fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (file.Fd < 0)
  {
    fail(std::string("cannot open file (") + std::strerror(errno) + ")");
  }
  if (::fstat(file.Fd, &info) != 0)
  {
    fail(std::string("cannot read file (") + std::strerror(errno) + ")");
  }
  if (!S_ISREG(info.st_mode))
  {
    notRegular(info.st_mode);
  }
  if (info.st_size < 0 || static_cast<unsigned long long>(info.st_size) > maximumBytes)
  {
    tooLarge();
  }

  std::string text;
  text.reserve(static_cast<std::size_t>(info.st_size));
  char buffer[65536];
  for (;;)
  {
    const ssize_t n = ::read(file.Fd, buffer, sizeof(buffer));
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n < 0)
    {
      fail(std::string("cannot read file (") + std::strerror(errno) + ")");
    }
    if (n == 0)
    {
      break;
    }
    if (static_cast<std::size_t>(n) > maximumBytes - text.size())
    {
      tooLarge(); // the file grew, or reports a size it does not have (/proc)
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}
