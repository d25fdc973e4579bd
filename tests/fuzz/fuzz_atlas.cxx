// libFuzzer targets for the files that name and group a folder's meshes (issue 21), one per
// CW_FUZZ_FOLDER_FILE (set per target by CMake):
//   atlas — the input is a folder's atlasStructure.json (Open Anatomy's JSON-LD: structures,
//           groups, data sources, colours);
//   ctbl  — the input is a folder's 3D Slicer colour table (colors.ctbl).
// At start-up a folder of two small Slicer-named meshes (Model_1_femur.off, Model_2_tibia.off,
// and meshes/Model_3_patella.off below it, for the look-up by file name) is made; each input
// becomes the file and the folder is read with cw::ReadModel, the path the CLI and the studio
// take. Anything but a model or a cw::InputError is a finding: a crash, a sanitizer report, a
// hang (libFuzzer's -timeout) or another exception type (the abort below).
#include "cwModelReader.h"
#include "cwPartNames.h"

#include <vtkLogger.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;

namespace
{

fs::path Folder()
{
  const char* dir = std::getenv("CW_FUZZ_TMP");
  static const fs::path path =
    fs::path(dir ? dir : "/tmp") / ("cw-fuzz-folder-" + std::to_string(::getpid()));
  return path;
}

void WriteTetrahedron(const fs::path& path, double offset)
{
  std::ofstream out(path);
  out << "OFF\n4 4 0\n"
      << offset << " 0 0\n"
      << offset + 1 << " 0 0\n"
      << offset << " 1 0\n"
      << offset << " 0 1\n"
      << "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  fs::create_directories(Folder() / "meshes");
  WriteTetrahedron(Folder() / "Model_1_femur.off", 0);
  WriteTetrahedron(Folder() / "Model_2_tibia.off", 2);
  WriteTetrahedron(Folder() / "meshes" / "Model_3_patella.off", 4);
  std::atexit(
    []()
    {
      std::error_code ec;
      fs::remove_all(Folder(), ec);
    });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  const fs::path file = Folder() / CW_FUZZ_FOLDER_FILE;
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try
  {
    cw::Diagnostics diag;
    auto model = cw::ReadModel(Folder().string(), &diag);
    // A model that loads must be safe to use: every part's mesh, name, display name, groups.
    for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(model, i);
      if (!mesh || mesh->GetNumberOfPolys() == 0)
      {
        std::abort();
      }
      double b[6];
      mesh->GetBounds(b);
      (void)cw::PartDisplayName(model, i);
      (void)cw::GetPartGroups(model, i);
    }
    for (const std::string& g : cw::GroupLabels(model))
    {
      for (int node : cw::FindGroups(model, g))
      {
        (void)cw::GroupParts(model, node);
        (void)cw::GroupPath(model, node);
      }
    }
  }
  catch (const cw::InputError&)
  {
  }
  catch (const std::bad_alloc&)
  {
    // Allocation limits (libFuzzer's -rss_limit_mb/-malloc_limit_mb) report these.
  }
  std::error_code ec;
  fs::remove(file, ec);
  return 0;
}
