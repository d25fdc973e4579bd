#include "cwModel.h"

#include <vtkCompositeDataSet.h>
#include <vtkDataAssembly.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSet.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <map>
#include <set>

namespace cw
{

std::vector<std::string> MakeUniqueNames(const std::vector<std::string>& names)
{
  std::vector<std::string> out(names.size());
  std::set<std::string> taken;
  // First pass: every non-empty name's first occurrence keeps its name, so that renaming
  // a later duplicate never steals a name that appears verbatim elsewhere in the file.
  std::set<std::string> verbatim(names.begin(), names.end());
  std::map<std::string, int> repeats;
  for (size_t i = 0; i < names.size(); ++i)
  {
    std::string base = names[i].empty() ? "part_" + std::to_string(i + 1) : names[i];
    std::string name = base;
    if (taken.count(name) || (names[i].empty() && verbatim.count(name)))
    {
      int& k = repeats[base];
      if (k < 1)
      {
        k = 1;
      }
      do
      {
        name = base + "_" + std::to_string(++k);
      } while (taken.count(name) || verbatim.count(name));
    }
    taken.insert(name);
    out[i] = name;
  }
  return out;
}

std::string MakeValidNodeName(const std::string& name)
{
  std::string s;
  for (unsigned char c : name)
  {
    s += (std::isalnum(c) || c == '_' || c == '-' || c == '.') ? static_cast<char>(c) : '_';
  }
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '-' || s[0] == '.')
  {
    s = "_" + s;
  }
  std::string lower = s.substr(0, 3);
  std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
  if (lower == "xml")
  {
    s = "_" + s;
  }
  return s;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> BuildModel(const std::vector<RawPart>& parts)
{
  std::vector<std::string> names;
  names.reserve(parts.size());
  for (const auto& p : parts)
  {
    names.push_back(p.Name);
  }
  names = MakeUniqueNames(names);

  auto model = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  vtkNew<vtkDataAssembly> assembly;
  assembly->SetRootNodeName("Model");
  model->SetNumberOfPartitionedDataSets(static_cast<unsigned int>(parts.size()));

  std::map<std::vector<std::string>, int> groupNodes;
  groupNodes[{}] = vtkDataAssembly::GetRootNode();
  for (size_t i = 0; i < parts.size(); ++i)
  {
    const RawPart& p = parts[i];
    auto idx = static_cast<unsigned int>(i);
    vtkNew<vtkPartitionedDataSet> pds;
    pds->SetNumberOfPartitions(1);
    pds->SetPartition(0, p.Mesh);
    model->SetPartitionedDataSet(idx, pds);
    model->GetMetaData(idx)->Set(vtkCompositeDataSet::NAME(), names[i].c_str());
    // The same colour already there is left alone: rewriting it would touch the mesh's MTime,
    // and every mapper drawing the mesh would upload it again (the studio rebuilds models of
    // shared meshes on every edit and every drag frame).
    vtkDataArray* had = p.HasColor && p.Mesh ? p.Mesh->GetFieldData()->GetArray("Color") : nullptr;
    const bool same = had && had->GetNumberOfComponents() == 3 && had->GetNumberOfTuples() == 1 &&
      had->GetComponent(0, 0) == p.Color[0] && had->GetComponent(0, 1) == p.Color[1] &&
      had->GetComponent(0, 2) == p.Color[2];
    if (p.HasColor && p.Mesh && !same)
    {
      vtkNew<vtkDoubleArray> color;
      color->SetName("Color");
      color->SetNumberOfComponents(3);
      color->InsertNextTuple(p.Color.data());
      p.Mesh->GetFieldData()->RemoveArray("Color");
      p.Mesh->GetFieldData()->AddArray(color);
    }
    if (!p.DisplayName.empty() && p.Mesh)
    {
      // As the colour: the same name already there is left alone.
      auto* hadName =
        vtkStringArray::SafeDownCast(p.Mesh->GetFieldData()->GetAbstractArray("DisplayName"));
      if (!hadName || hadName->GetNumberOfValues() != 1 || hadName->GetValue(0) != p.DisplayName)
      {
        vtkNew<vtkStringArray> displayName;
        displayName->SetName("DisplayName");
        displayName->InsertNextValue(p.DisplayName);
        p.Mesh->GetFieldData()->RemoveArray("DisplayName");
        p.Mesh->GetFieldData()->AddArray(displayName);
      }
    }

    std::vector<std::string> path;
    int parent = vtkDataAssembly::GetRootNode();
    for (const auto& g : p.Groups)
    {
      path.push_back(g);
      auto it = groupNodes.find(path);
      if (it == groupNodes.end())
      {
        int node = assembly->AddNode(MakeValidNodeName(g).c_str(), parent);
        assembly->SetAttribute(node, "label", g.c_str());
        assembly->SetAttribute(node, "kind", "group");
        it = groupNodes.emplace(path, node).first;
      }
      parent = it->second;
    }
    int leaf = assembly->AddNode(MakeValidNodeName(names[i]).c_str(), parent);
    assembly->SetAttribute(leaf, "label", names[i].c_str());
    assembly->SetAttribute(leaf, "kind", "part");
    assembly->AddDataSetIndex(leaf, idx);
  }
  model->SetDataAssembly(assembly);
  return model;
}

unsigned int GetNumberOfParts(vtkPartitionedDataSetCollection* model)
{
  return model ? model->GetNumberOfPartitionedDataSets() : 0;
}

std::string GetPartName(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  if (!model || i >= model->GetNumberOfPartitionedDataSets() || !model->HasMetaData(i))
  {
    return std::string();
  }
  const char* name = model->GetMetaData(i)->Get(vtkCompositeDataSet::NAME());
  return name ? name : "";
}

vtkPolyData* GetPartMesh(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  if (!model || i >= model->GetNumberOfPartitionedDataSets())
  {
    return nullptr;
  }
  vtkPartitionedDataSet* pds = model->GetPartitionedDataSet(i);
  return pds && pds->GetNumberOfPartitions() > 0 ? vtkPolyData::SafeDownCast(pds->GetPartition(0))
                                                 : nullptr;
}

bool GetPartColor(vtkPartitionedDataSetCollection* model, unsigned int i, double rgb[3])
{
  vtkPolyData* mesh = GetPartMesh(model, i);
  vtkDataArray* color = mesh ? mesh->GetFieldData()->GetArray("Color") : nullptr;
  if (!color || color->GetNumberOfComponents() != 3 || color->GetNumberOfTuples() < 1)
  {
    return false;
  }
  color->GetTuple(0, rgb);
  return true;
}

std::vector<std::string> GetPartGroups(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  std::vector<std::string> groups;
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (!assembly)
  {
    return groups;
  }
  for (int node : assembly->GetChildNodes(vtkDataAssembly::GetRootNode(), true))
  {
    auto ids = assembly->GetDataSetIndices(node, false);
    if (std::find(ids.begin(), ids.end(), i) == ids.end())
    {
      continue;
    }
    for (int p = assembly->GetParent(node); p > vtkDataAssembly::GetRootNode();
         p = assembly->GetParent(p))
    {
      const char* label = assembly->GetAttributeOrDefault(p, "label", assembly->GetNodeName(p));
      groups.insert(groups.begin(), label);
    }
    break;
  }
  return groups;
}

std::vector<std::vector<std::string>> GetAllPartGroups(vtkPartitionedDataSetCollection* model)
{
  const unsigned int n = GetNumberOfParts(model);
  std::vector<std::vector<std::string>> groups(n);
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (!assembly)
  {
    return groups;
  }
  // As GetPartGroups: a part's groups come from the first node (depth first) that lists it.
  std::vector<bool> seen(n, false);
  std::map<int, std::vector<std::string>> paths; // node -> its groups, outermost first
  for (int node : assembly->GetChildNodes(vtkDataAssembly::GetRootNode(), true))
  {
    const std::vector<unsigned int> ids = assembly->GetDataSetIndices(node, false);
    if (ids.empty())
    {
      continue;
    }
    const int parent = assembly->GetParent(node);
    auto path = paths.find(parent);
    if (path == paths.end())
    {
      std::vector<std::string> above;
      for (int p = parent; p > vtkDataAssembly::GetRootNode(); p = assembly->GetParent(p))
      {
        above.insert(
          above.begin(), assembly->GetAttributeOrDefault(p, "label", assembly->GetNodeName(p)));
      }
      path = paths.emplace(parent, std::move(above)).first;
    }
    for (unsigned int i : ids)
    {
      if (i < n && !seen[i])
      {
        seen[i] = true;
        groups[i] = path->second;
      }
    }
  }
  return groups;
}

int FindPart(vtkPartitionedDataSetCollection* model, const std::string& name)
{
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    if (GetPartName(model, i) == name)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

vtkIdType GetNumberOfTriangles(vtkPartitionedDataSetCollection* model)
{
  vtkIdType n = 0;
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    if (vtkPolyData* mesh = GetPartMesh(model, i))
    {
      n += mesh->GetNumberOfPolys();
    }
  }
  return n;
}

} // namespace cw
