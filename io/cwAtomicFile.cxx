#include "cwAtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <random>

#include <fcntl.h>
#include <unistd.h>

namespace cw
{

namespace
{

std::mutex FaultMutex;
int FaultError = 0;
std::string FaultPathPart;

/// The simulated errno for a write to path, 0 = none.
int FaultFor(const std::string& path)
{
  std::lock_guard<std::mutex> lock(FaultMutex);
  return FaultError != 0 && path.find(FaultPathPart) != std::string::npos ? FaultError : 0;
}

/// Writes all of bytes to fd; errno on failure.
int WriteAll(int fd, const char* data, size_t size)
{
  while (size > 0)
  {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      return errno;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return 0;
}

} // namespace

void SetWriteFaultForTesting(int error, const std::string& pathPart)
{
  std::lock_guard<std::mutex> lock(FaultMutex);
  FaultError = error;
  FaultPathPart = pathPart;
}

void AtomicWrite(const std::string& path, const std::function<bool(const std::string&)>& write)
{
  std::random_device rd;
  // Same folder (rename is atomic only within a file system), hidden, and with the target's
  // extension kept: some VTK writers append theirs otherwise.
  const std::filesystem::path target(path);
  const std::string tmp = (target.parent_path() /
    ("." + target.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
      std::to_string(rd() % 100000) + target.extension().string()))
                            .string();
  bool ok = false;
  std::string why;
  try
  {
    ok = write(tmp);
  }
  catch (const std::exception& e)
  {
    why = e.what();
  }
  if (ok)
  {
    if (const int fault = FaultFor(path))
    {
      ok = false;
      why = std::strerror(fault);
    }
  }
  if (!ok)
  {
    std::remove(tmp.c_str());
    throw WriteError(path + ": cannot write" + (why.empty() ? std::string() : ": " + why));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
  {
    const std::string err = std::strerror(errno);
    std::remove(tmp.c_str());
    throw WriteError(path + ": cannot write: " + err);
  }
}

void AtomicWriteBytes(const std::string& path, const std::string& bytes)
{
  const int fault = FaultFor(path);
  AtomicWrite(path,
    [&](const std::string& tmp)
    {
      const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
      if (fd < 0)
      {
        throw std::runtime_error(std::strerror(errno));
      }
      // A simulated full device takes half of the bytes, like a real one part-way through.
      const size_t size = fault ? bytes.size() / 2 : bytes.size();
      int err = WriteAll(fd, bytes.data(), size);
      if (err == 0 && fault)
      {
        err = fault;
      }
      // Data on the disk before the rename makes the new name visible: a crash (power loss)
      // right after the rename leaves the new file whole, not empty.
      if (err == 0 && ::fsync(fd) != 0)
      {
        err = errno;
      }
      if (::close(fd) != 0 && err == 0)
      {
        err = errno;
      }
      if (err != 0)
      {
        throw std::runtime_error(std::strerror(err));
      }
      return true;
    });
}

} // namespace cw
