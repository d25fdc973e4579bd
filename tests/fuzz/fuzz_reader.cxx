// libFuzzer target for one model reader: the input bytes become a file with the format's
// extension (CW_FUZZ_EXT, set per target by CMake) and go through cw::ReadModel, the same path
// the CLI takes. Anything but a model or a cw::InputError is a finding: a crash, a sanitizer
// report, a hang (libFuzzer's -timeout) or another exception type (the abort below).
#include "cwModelReader.h"

#include <vtkLogger.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace
{

std::string TempPath()
{
  const char* dir = std::getenv("CW_FUZZ_TMP");
  static const std::string path =
    std::string(dir ? dir : "/tmp") + "/cw-fuzz-" + std::to_string(::getpid()) + CW_FUZZ_EXT;
  return path;
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const std::string path = TempPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try
  {
    cw::Diagnostics diag;
    auto model = cw::ReadModel(path, &diag);
    // A model that loads must be safe to use: touch every part's geometry.
    for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(model, i);
      if (!mesh || mesh->GetNumberOfPolys() == 0)
      {
        std::abort();
      }
      double b[6];
      mesh->GetBounds(b);
    }
  }
  catch (const cw::InputError&)
  {
  }
  catch (const std::bad_alloc&)
  {
    // Allocation limits (libFuzzer's -rss_limit_mb/-malloc_limit_mb) report these.
  }
  std::remove(path.c_str());
  return 0;
}
