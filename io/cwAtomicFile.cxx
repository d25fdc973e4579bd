#include "cwAtomicFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

namespace cw
{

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
  AtomicWrite(path,
    [&](const std::string& tmp)
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out)
      {
        throw std::runtime_error(std::strerror(errno));
      }
      out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
      out.flush();
      return static_cast<bool>(out);
    });
}

} // namespace cw
