#include "lumenHeadlessDisplay.h"

#include "lumenError.h"

#include <X11/Xlib.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

struct lumen::HeadlessDisplay::Internals
{
  pid_t Server = -1;
};

namespace
{
bool CanOpen(const std::string& name)
{
  Display* display = XOpenDisplay(name.c_str());
  if (!display)
  {
    return false;
  }
  XCloseDisplay(display);
  return true;
}
}

lumen::HeadlessDisplay::HeadlessDisplay()
  : Impl(new Internals)
{
  if (const char* display = std::getenv("DISPLAY"))
  {
    if (*display)
    {
      if (!CanOpen(display))
      {
        throw lumen::Error("cannot open X display '" + std::string(display) +
          "' (unset DISPLAY to use a private Xvfb)");
      }
      return;
    }
  }

  int fds[2];
  if (pipe(fds) != 0)
  {
    throw lumen::Error(std::string("cannot start Xvfb: pipe: ") + std::strerror(errno));
  }
  const std::string fd = std::to_string(fds[1]);
  const char* argv[] = { "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1200x24",
    "-nolisten", "tcp", "-noreset", nullptr };
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "Xvfb", &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0)
  {
    close(fds[0]);
    throw lumen::Error("no X display: DISPLAY is unset and Xvfb could not be started (" +
      std::string(std::strerror(rc)) + "); install xvfb or set DISPLAY");
  }
  this->Impl->Server = pid;

  // Xvfb writes the display number and a newline once it accepts connections.
  std::string number;
  pollfd p{ fds[0], POLLIN, 0 };
  for (int waited = 0; waited < 20000;)
  {
    if (poll(&p, 1, 250) > 0)
    {
      char c;
      const ssize_t n = read(fds[0], &c, 1);
      if (n <= 0 || c == '\n')
      {
        break;
      }
      number += c;
    }
    else
    {
      waited += 250;
      int status;
      if (waitpid(pid, &status, WNOHANG) == pid)
      {
        this->Impl->Server = -1;
        break;
      }
    }
  }
  close(fds[0]);
  if (number.empty() || this->Impl->Server < 0)
  {
    if (this->Impl->Server > 0)
    {
      kill(this->Impl->Server, SIGTERM);
      int status;
      waitpid(this->Impl->Server, &status, 0);
    }
    throw lumen::Error("no X display: DISPLAY is unset and the private Xvfb did not start");
  }
  setenv("DISPLAY", (":" + number).c_str(), 1);
}

lumen::HeadlessDisplay::~HeadlessDisplay()
{
  if (this->Impl->Server > 0)
  {
    kill(this->Impl->Server, SIGTERM);
    int status;
    waitpid(this->Impl->Server, &status, 0);
    unsetenv("DISPLAY");
  }
}
