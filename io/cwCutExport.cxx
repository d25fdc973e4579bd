#include "cwCutExport.h"

#include "cwAtomicFile.h"
#include "cwModelWriter.h"

#include <nlohmann/json.hpp>

#include <vtkPolyData.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace cw
{

namespace
{

/// The part's file stem; "parts" and "camera" would collide with the export's own files.
std::string SafeFileStem(const std::string& part)
{
  const std::string s = PartFileStem(part);
  return (s == "parts" || s == "camera") ? "_" + s : s;
}

} // namespace

std::string CutExportToJson(const CutExport& cut, const std::vector<std::string>& fileNames)
{
  nlohmann::ordered_json j;
  j["parts"] = nlohmann::ordered_json::object();
  for (size_t i = 0; i < cut.Parts.size() && i < fileNames.size(); ++i)
  {
    j["parts"][cut.Parts[i].first] = fileNames[i];
  }
  j["removed"] = cut.Removed;
  return j.dump(2) + "\n";
}

void WriteCutExport(const CutExport& cut, const std::string& dir)
{
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
  {
    throw WriteError(dir + ": cannot create the export folder" + (ec ? ": " + ec.message() : ""));
  }
  std::set<std::string> used;
  std::vector<std::string> fileNames;
  for (const auto& [name, mesh] : cut.Parts)
  {
    const std::string base = SafeFileStem(name);
    std::string stem = base;
    for (int k = 2; used.count(stem); ++k)
    {
      stem = base + "_" + std::to_string(k);
    }
    used.insert(stem);
    fileNames.push_back(stem + ".vtp");
    vtkSmartPointer<vtkPolyData> out = mesh ? mesh : vtkSmartPointer<vtkPolyData>::New();
    WritePartMesh(out, (fs::path(dir) / fileNames.back()).string());
  }
  if (cut.HasCamera)
  {
    WriteCamera(cut.Camera, (fs::path(dir) / "camera.json").string());
  }
  AtomicWriteBytes((fs::path(dir) / "parts.json").string(), CutExportToJson(cut, fileNames));
}

} // namespace cw
