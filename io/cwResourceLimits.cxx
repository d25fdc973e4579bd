#include "cwResourceLimits.h"
#include "cwCancelPoll.h"

#include "cwInputError.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace cw
{

uint64_t ParseSize(const std::string& text)
{
  size_t pos = 0;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])))
  {
    ++pos;
  }
  if (pos == 0 || pos > 19)
  {
    throw std::invalid_argument("bad size '" + text + "' (expected e.g. 500000, 64K, 512M, 2G)");
  }
  uint64_t value = std::stoull(text.substr(0, pos));
  std::string unit = text.substr(pos);
  for (auto& c : unit)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  if (unit.size() > 1 && (unit == "b" || unit.substr(1) == "b" || unit.substr(1) == "ib"))
  {
    unit = unit.substr(0, 1);
  }
  int shift = 0;
  if (unit.empty() || unit == "b")
    shift = 0;
  else if (unit == "k")
    shift = 10;
  else if (unit == "m")
    shift = 20;
  else if (unit == "g")
    shift = 30;
  else if (unit == "t")
    shift = 40;
  else
    throw std::invalid_argument("bad size '" + text + "' (expected e.g. 500000, 64K, 512M, 2G)");
  if (shift > 0 && value > (std::numeric_limits<uint64_t>::max() >> shift))
  {
    throw std::invalid_argument("size '" + text + "' is too large");
  }
  return value << shift;
}

std::string FormatSize(uint64_t bytes)
{
  const char* units[] = { "KiB", "MiB", "GiB", "TiB" };
  if (bytes < 1024)
  {
    return std::to_string(bytes) + " bytes";
  }
  double v = static_cast<double>(bytes);
  int u = -1;
  while (v >= 1024.0 && u < 3)
  {
    v /= 1024.0;
    ++u;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f %s", v, units[u]);
  return buf;
}

ResourceLimits ResourceLimits::FromEnvironment()
{
  ResourceLimits l;
  auto read = [](const char* name, uint64_t& value)
  {
    if (const char* v = std::getenv(name))
    {
      try
      {
        value = ParseSize(v);
      }
      catch (const std::invalid_argument& e)
      {
        throw std::invalid_argument(std::string(name) + ": " + e.what());
      }
    }
  };
  read("CUTAWAY_MAX_FILE_SIZE", l.MaxFileBytes);
  read("CUTAWAY_MAX_TRIANGLES", l.MaxTriangles);
  read("CUTAWAY_MAX_GRID", l.MaxGridSize);
  read("CUTAWAY_MAX_IMAGE", l.MaxImageSize);
  return l;
}

ResourceLimits& Limits()
{
  static ResourceLimits limits = ResourceLimits::FromEnvironment();
  return limits;
}

void CheckFileSize(const std::string& file, uint64_t bytes)
{
  const uint64_t cap = Limits().MaxFileBytes;
  if (bytes > cap)
  {
    throw InputError(file, "",
      "file is " + FormatSize(bytes) + " (" + std::to_string(bytes) +
        " bytes), over the file size cap of " + FormatSize(cap) +
        "; raise it with --max-file-size SIZE or CUTAWAY_MAX_FILE_SIZE");
  }
}

void CheckTriangles(const std::string& file, uint64_t triangles, const std::string& part)
{
  const uint64_t cap = Limits().MaxTriangles;
  if (triangles > cap)
  {
    throw InputError(file, part,
      "holds " + std::to_string(triangles) + " triangles or more, over the triangle cap of " +
        std::to_string(cap) + "; raise it with --max-triangles N or CUTAWAY_MAX_TRIANGLES");
  }
}

void CheckGridSize(const std::string& what, uint64_t size)
{
  const uint64_t cap = Limits().MaxGridSize;
  if (size > cap)
  {
    throw std::invalid_argument(what + " " + std::to_string(size) +
      " is over the voxel grid cap of " + std::to_string(cap) +
      " per side; raise it with --max-grid N or CUTAWAY_MAX_GRID");
  }
}

void CheckImageSize(uint64_t width, uint64_t height)
{
  const uint64_t cap = Limits().MaxImageSize;
  if (width > cap || height > cap)
  {
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
      std::to_string(height) + " is over the image cap of " + std::to_string(cap) +
      " pixels per side; raise it with --max-image N or CUTAWAY_MAX_IMAGE");
  }
}

Cancelled::Cancelled(const std::string& what)
  : std::runtime_error(what)
{
}

void CancelFlag::Throw(const char* what)
{
  throw Cancelled(std::string(what) + " cancelled");
}

CancelFlag& GlobalCancel()
{
  static CancelFlag flag;
  return flag;
}

namespace
{
std::atomic<const CancelPollHook*> PollHook{ nullptr };
}

void SetCancelPollHook(CancelPollHook hook)
{
  const CancelPollHook* next = hook ? new CancelPollHook(std::move(hook)) : nullptr;
  delete PollHook.exchange(next); // no poll runs while the hook is set (see the header)
}

bool CancelRequested(const CancelFlag* flag, const char* what)
{
  const CancelFlag& f = CancelOf(flag);
  if (const CancelPollHook* hook = PollHook.load(std::memory_order_acquire))
  {
    (*hook)(what, f);
  }
  return f.IsCancelled();
}

void KeepFreedMemoryForReuse(std::size_t keepBytes)
{
#if defined(__GLIBC__)
  // M_MMAP_THRESHOLD's largest value on 64-bit glibc is 32 MB; setting it (or the trim
  // threshold) also turns off glibc's own adjustment of both.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(std::min<std::size_t>(keepBytes, 1u << 30)));
#else
  (void)keepBytes;
#endif
}

} // namespace cw
