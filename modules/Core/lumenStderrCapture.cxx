#include "lumenStderrCapture.h"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>

#include <fcntl.h>
#include <unistd.h>

namespace
{
std::mutex& CaptureMutex()
{
  static std::mutex m;
  return m;
}

void FlushAll()
{
  std::cerr.flush();
  std::clog.flush();
  std::fflush(stderr);
}

// A crash while capturing (a GDCM assertion aborts) must not take its text with it: the handler
// puts stderr back, copies what was captured there, and re-raises with the previous handler.
// Only async-signal-safe calls; one capture at a time, so the state is global.
const int CrashSignals[] = { SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL };
constexpr int CrashSignalCount = sizeof(CrashSignals) / sizeof(CrashSignals[0]);
struct sigaction PreviousActions[CrashSignalCount];
volatile int CrashSaved = -1;
volatile int CrashCapture = -1;

void OnCrash(int signal)
{
  if (CrashSaved >= 0)
  {
    dup2(CrashSaved, 2);
    char buffer[1024];
    off_t at = 0;
    ssize_t n;
    while ((n = pread(CrashCapture, buffer, sizeof buffer, at)) > 0)
    {
      if (write(2, buffer, static_cast<std::size_t>(n)) != n)
        break;
      at += n;
    }
    CrashSaved = -1;
  }
  for (int i = 0; i < CrashSignalCount; ++i)
    if (CrashSignals[i] == signal)
      sigaction(signal, &PreviousActions[i], nullptr);
  raise(signal);
}

bool CaptureWanted()
{
  const char* value = std::getenv("LUMEN_STDERR_CAPTURE");
  return !value || std::string(value) != "0";
}
}

lumen::StderrCapture::StderrCapture()
{
  if (!CaptureWanted() || !CaptureMutex().try_lock())
    return; // turned off, or another capture is active
  char name[] = "/tmp/lumen-stderr-XXXXXX";
  const int fd = mkostemp(name, O_CLOEXEC);
  if (fd < 0)
  {
    CaptureMutex().unlock();
    return;
  }
  unlink(name);
  FlushAll();
  const int saved = fcntl(2, F_DUPFD_CLOEXEC, 3);
  if (saved < 0 || dup2(fd, 2) < 0)
  {
    if (saved >= 0)
      close(saved);
    close(fd);
    CaptureMutex().unlock();
    return;
  }
  this->Saved = saved;
  this->Capture = fd;
  CrashSaved = saved;
  CrashCapture = fd;
  struct sigaction action = {};
  action.sa_handler = OnCrash;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (int i = 0; i < CrashSignalCount; ++i)
    sigaction(CrashSignals[i], &action, &PreviousActions[i]);
}

lumen::StderrCapture::~StderrCapture()
{
  this->Finish();
}

std::string lumen::StderrCapture::Finish()
{
  if (this->Saved < 0)
    return {};
  FlushAll();
  for (int i = 0; i < CrashSignalCount; ++i)
    sigaction(CrashSignals[i], &PreviousActions[i], nullptr);
  CrashSaved = -1;
  CrashCapture = -1;
  dup2(this->Saved, 2);
  close(this->Saved);
  this->Saved = -1;
  std::string text;
  if (lseek(this->Capture, 0, SEEK_SET) == 0)
  {
    char buffer[4096];
    while (text.size() < MaxBytes)
    {
      const ssize_t n = read(this->Capture, buffer, sizeof buffer);
      if (n <= 0)
        break;
      text.append(buffer, static_cast<std::size_t>(n));
    }
    if (text.size() > MaxBytes)
      text.resize(MaxBytes);
  }
  close(this->Capture);
  this->Capture = -1;
  CaptureMutex().unlock();
  return text;
}

std::string lumen::OneLine(const std::string& text, std::size_t maxChars)
{
  std::string out, previous;
  std::size_t start = 0;
  while (start < text.size())
  {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos)
      end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    for (char& c : line)
      if (c == '\r' || c == '\t' || static_cast<unsigned char>(c) < 0x20)
        c = ' ';
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string::npos)
      continue;
    line = line.substr(first, line.find_last_not_of(' ') - first + 1);
    if (line == previous)
      continue;
    previous = line;
    out += (out.empty() ? "" : "; ") + line;
    if (out.size() > maxChars)
      break;
  }
  if (out.size() > maxChars)
    out = out.substr(0, maxChars > 3 ? maxChars - 3 : 0) + "...";
  return out;
}
