// Writing a model's names, colours and groups as an Open Anatomy atlasStructure.json beside
// its part files (issue 21), so that Open Anatomy's browser, 3D Slicer's Open Anatomy tooling
// and cw::ReadModel read a saved folder as the atlas it came from. The spelling is the one of
// the SPL knee atlas (lower-case "@type", "members", "renderOptions", "root": true on the
// outermost groups); the ids are deterministic ("datasource-<n>", "structure-<n>",
// "group-<n>"), so saving the same model twice writes the same bytes.
#include "cwAtomicFile.h"
#include "cwModel.h"
#include "cwModelWriter.h"
#include "cwPartNames.h"

#include <vtkDataAssembly.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;

namespace cw
{

void WriteAtlasStructure(vtkPartitionedDataSetCollection* model, const std::string& path,
  const std::vector<std::string>& partFiles)
{
  using ordered_json = nlohmann::ordered_json;
  const unsigned int n = GetNumberOfParts(model);
  if (partFiles.size() != n)
  {
    throw WriteError(path + ": " + std::to_string(partFiles.size()) + " part files for " +
      std::to_string(n) + " parts");
  }
  ordered_json doc = ordered_json::array();
  doc.push_back(
    { { "@type", "header" }, { "name", fs::path(path).parent_path().filename().string() },
      { "comment", "written by Cutaway" } });
  for (unsigned int i = 0; i < n; ++i)
  {
    const std::string k = std::to_string(i + 1);
    doc.push_back({ { "@id", "datasource-" + k }, { "@type", "datasource" },
      { "mimeType", "application/octet-stream" }, { "source", partFiles[i] } });
    ordered_json s = { { "@id", "structure-" + k }, { "@type", "structure" },
      { "annotation", { { "name", PartDisplayName(model, i) } } },
      { "sourceSelector", { { "dataSource", "datasource-" + k } } } };
    double rgb[3];
    if (GetPartColor(model, i, rgb))
    {
      auto c = [](double v)
      { return std::to_string(static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255))); };
      s["renderOptions"] = { { "color",
        "rgb(" + c(rgb[0]) + "," + c(rgb[1]) + "," + c(rgb[2]) + ")" } };
    }
    doc.push_back(s);
  }
  // Groups: every group node of the assembly, depth first; its members are its child groups
  // and the parts of its leaves, in the assembly's order.
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (assembly)
  {
    const int root = vtkDataAssembly::GetRootNode();
    auto isGroup = [&](int node)
    {
      const std::string kind = assembly->GetAttributeOrDefault(node, "kind", "");
      return kind == "group" || (kind.empty() && assembly->GetNumberOfChildren(node) > 0);
    };
    std::map<int, std::string> ids;
    for (int node : assembly->GetChildNodes(root, true))
    {
      if (isGroup(node))
      {
        ids[node] = "group-" + std::to_string(ids.size() + 1);
      }
    }
    for (int node : assembly->GetChildNodes(root, true))
    {
      if (!isGroup(node))
      {
        continue;
      }
      ordered_json members = ordered_json::array();
      for (unsigned int i : assembly->GetDataSetIndices(node, false))
      {
        members.push_back("structure-" + std::to_string(i + 1));
      }
      for (int child : assembly->GetChildNodes(node, false))
      {
        if (isGroup(child))
        {
          members.push_back(ids[child]);
          continue;
        }
        for (unsigned int i : assembly->GetDataSetIndices(child, true))
        {
          if (i < n)
          {
            members.push_back("structure-" + std::to_string(i + 1));
          }
        }
      }
      ordered_json g = { { "@id", ids[node] }, { "@type", "group" },
        { "annotation",
          { { "name",
            assembly->GetAttributeOrDefault(node, "label", assembly->GetNodeName(node)) } } },
        { "members", members } };
      if (assembly->GetParent(node) == root)
      {
        g["root"] = true;
      }
      doc.push_back(g);
    }
  }
  AtomicWriteBytes(path, doc.dump(4) + "\n");
}

} // namespace cw
