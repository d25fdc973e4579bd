#include "cwDisplay.h"

#include <X11/Xlib.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace cw
{
namespace
{

pid_t XvfbPid = -1;

void StopXvfb()
{
  if (XvfbPid > 0)
  {
    ::kill(XvfbPid, SIGTERM);
    int status;
    ::waitpid(XvfbPid, &status, 0);
    XvfbPid = -1;
  }
}

std::string FindXvfb()
{
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size())
  {
    size_t end = dirs.find(':', start);
    std::string dir =
      dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    std::string candidate = (dir.empty() ? "." : dir) + "/Xvfb";
    if (::access(candidate.c_str(), X_OK) == 0)
    {
      return candidate;
    }
    if (end == std::string::npos)
    {
      break;
    }
    start = end + 1;
  }
  return std::string();
}

} // namespace

void UseSoftwareRendering()
{
  ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  ::setenv("GALLIUM_DRIVER", "llvmpipe", 0);
}

/// True when an X server answers at DISPLAY (a stale DISPLAY would abort VTK's first render).
bool DisplayAnswers(const char* name)
{
  if (!name)
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      return false;
    }
  }
  Display* d = XOpenDisplay(name);
  if (!d)
  {
    return false;
  }
  XCloseDisplay(d);
  return true;
}

std::string EnsureDisplay()
{
  if (XvfbPid > 0)
  {
    return std::string();
  }
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
  {
    if (DisplayAnswers())
    {
      return std::string();
    }
    // DISPLAY names a server that is gone (an ssh session's forward, a killed Xvfb): use our own.
    ::unsetenv("DISPLAY");
  }
  const std::string xvfb = FindXvfb();
  if (xvfb.empty())
  {
    return "no DISPLAY is set and Xvfb is not installed (apt-get install xvfb), so nothing can "
           "be rendered";
  }
  int fds[2];
  if (::pipe(fds) != 0)
  {
    return std::string("cannot start Xvfb: ") + std::strerror(errno);
  }
  pid_t pid = ::fork();
  if (pid < 0)
  {
    return std::string("cannot start Xvfb: ") + std::strerror(errno);
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM); // never outlive the program it serves
    int devnull = ::open("/dev/null", O_RDWR);
    if (devnull >= 0)
    {
      ::dup2(devnull, STDIN_FILENO);
      ::dup2(devnull, STDOUT_FILENO);
      ::dup2(devnull, STDERR_FILENO);
    }
    const std::string fd = std::to_string(fds[1]);
    ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1920x1200x24",
      "-nolisten", "tcp", "-noreset", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  std::string number;
  struct pollfd pfd = { fds[0], POLLIN, 0 };
  for (int waited = 0; waited < 20000;)
  {
    int r = ::poll(&pfd, 1, 250);
    waited += 250;
    if (r > 0)
    {
      char buf[32];
      ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n <= 0)
      {
        break;
      }
      number.append(buf, static_cast<size_t>(n));
      if (number.find('\n') != std::string::npos)
      {
        break;
      }
    }
    int status;
    if (::waitpid(pid, &status, WNOHANG) == pid)
    {
      ::close(fds[0]);
      return "no DISPLAY is set and Xvfb (" + xvfb + ") exited at start";
    }
  }
  ::close(fds[0]);
  while (!number.empty() && (number.back() == '\n' || number.back() == ' '))
  {
    number.pop_back();
  }
  if (number.empty())
  {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    return "no DISPLAY is set and Xvfb did not report a display within 20 s";
  }
  XvfbPid = pid;
  std::atexit(StopXvfb);
  ::setenv("DISPLAY", (":" + number).c_str(), 1);
  return std::string();
}

} // namespace cw
