#include "cwPartNames.h"

#include "cwModel.h"

#include <vtkAbstractArray.h>
#include <vtkDataAssembly.h>
#include <vtkFieldData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace cw
{
namespace
{

std::string NodeLabel(vtkDataAssembly* assembly, int node)
{
  return assembly->GetAttributeOrDefault(node, "label", assembly->GetNodeName(node));
}

bool IsGroup(vtkDataAssembly* assembly, int node)
{
  // Models built by BuildModel mark their groups; any other assembly: a node with children.
  const std::string kind = assembly->GetAttributeOrDefault(node, "kind", "");
  return kind == "group" || (kind.empty() && assembly->GetNumberOfChildren(node) > 0);
}

} // namespace

std::string LowerCase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string ReadablePartName(const std::string& name)
{
  std::string s = name;
  // File extension (part names taken from file names).
  static const char* extensions[] = { ".vtk", ".vtp", ".stl", ".ply", ".obj", ".off", ".wrl",
    ".glb", ".gltf" };
  for (const char* ext : extensions)
  {
    const std::string e(ext);
    if (s.size() > e.size())
    {
      std::string tail = s.substr(s.size() - e.size());
      std::transform(tail.begin(), tail.end(), tail.begin(),
        [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (tail == e)
      {
        s.erase(s.size() - e.size());
        break;
      }
    }
  }
  auto isDigit = [](char c) { return c >= '0' && c <= '9'; };
  // Slicer atlases: "Model_<n>_rest".
  if (s.compare(0, 6, "Model_") == 0)
  {
    size_t i = 6;
    while (i < s.size() && isDigit(s[i]))
    {
      ++i;
    }
    if (i > 6 && i < s.size() && (s[i] == '_' || s[i] == ' '))
    {
      s.erase(0, i + 1);
    }
  }
  // BodyParts3D files: "FJ806_BP62274_FMA9710_Vomer" -- their concept, part and FMA ids
  // (letters then digits) before the name.
  {
    size_t i = 0;
    for (const char* id : { "FJ", "BP", "FMA" })
    {
      const size_t n = std::strlen(id);
      size_t j = i + n;
      if (s.compare(i, n, id) != 0 || j >= s.size() || !isDigit(s[j]))
      {
        continue;
      }
      while (j < s.size() && isDigit(s[j]))
      {
        ++j;
      }
      if (j + 1 < s.size() && (s[j] == '_' || s[j] == ' '))
      {
        i = j + 1;
      }
    }
    s.erase(0, i);
  }
  // A bare numeric prefix "12_rest".
  {
    size_t i = 0;
    while (i < s.size() && isDigit(s[i]))
    {
      ++i;
    }
    if (i > 0 && i + 1 < s.size() && (s[i] == '_' || s[i] == ' '))
    {
      s.erase(0, i + 1);
    }
  }
  std::string out;
  for (size_t i = 0; i < s.size(); ++i)
  {
    char c = s[i];
    if (c == '_')
    {
      c = ' ';
    }
    // camelCase -> "camel case"; acronyms (ACL) stay together.
    if (i > 0 && std::isupper(static_cast<unsigned char>(c)) &&
      std::islower(static_cast<unsigned char>(s[i - 1])))
    {
      out += ' ';
      if (i + 1 < s.size() && std::islower(static_cast<unsigned char>(s[i + 1])))
      {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      }
    }
    if (c == ' ' && (out.empty() || out.back() == ' '))
    {
      continue;
    }
    out += c;
  }
  while (!out.empty() && out.back() == ' ')
  {
    out.pop_back();
  }
  return out.empty() ? name : out;
}

std::string GetStoredDisplayName(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  vtkPolyData* mesh = GetPartMesh(model, i);
  vtkStringArray* names = mesh
    ? vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("DisplayName"))
    : nullptr;
  if (!names || names->GetNumberOfValues() < 1)
  {
    return std::string();
  }
  return names->GetValue(0);
}

std::string PartDisplayName(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  if (i >= GetNumberOfParts(model))
  {
    return std::string();
  }
  const std::string stored = GetStoredDisplayName(model, i);
  return stored.empty() ? ReadablePartName(GetPartName(model, i)) : stored;
}

std::vector<int> FindParts(vtkPartitionedDataSetCollection* model, const std::string& query)
{
  const int exact = FindPart(model, query);
  if (exact >= 0)
  {
    return { exact };
  }
  std::vector<int> found;
  const std::string wanted = LowerCase(query);
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    if (LowerCase(PartDisplayName(model, i)) == wanted)
    {
      found.push_back(static_cast<int>(i));
    }
  }
  return found;
}

std::vector<int> FindGroups(vtkPartitionedDataSetCollection* model, const std::string& name)
{
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (!assembly)
  {
    return {};
  }
  std::vector<int> exact, loose;
  const std::string wanted = LowerCase(name);
  for (int node : assembly->GetChildNodes(vtkDataAssembly::GetRootNode(), true))
  {
    if (!IsGroup(assembly, node))
    {
      continue;
    }
    const std::string label = NodeLabel(assembly, node);
    if (label == name)
    {
      exact.push_back(node);
    }
    else if (LowerCase(label) == wanted)
    {
      loose.push_back(node);
    }
  }
  return exact.empty() ? loose : exact;
}

std::vector<int> GroupParts(vtkPartitionedDataSetCollection* model, int node)
{
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (!assembly || node < 0)
  {
    return {};
  }
  std::vector<int> parts;
  for (unsigned int i : assembly->GetDataSetIndices(node, true))
  {
    if (i < GetNumberOfParts(model))
    {
      parts.push_back(static_cast<int>(i));
    }
  }
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  return parts;
}

std::string GroupPath(vtkPartitionedDataSetCollection* model, int node)
{
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  std::string path;
  for (int p = node; assembly && p > vtkDataAssembly::GetRootNode(); p = assembly->GetParent(p))
  {
    path = NodeLabel(assembly, p) + (path.empty() ? "" : "/" + path);
  }
  return path;
}

std::vector<std::string> GroupLabels(vtkPartitionedDataSetCollection* model)
{
  std::vector<std::string> labels;
  vtkDataAssembly* assembly = model ? model->GetDataAssembly() : nullptr;
  if (!assembly)
  {
    return labels;
  }
  for (int node : assembly->GetChildNodes(vtkDataAssembly::GetRootNode(), true))
  {
    if (IsGroup(assembly, node))
    {
      labels.push_back(NodeLabel(assembly, node));
    }
  }
  return labels;
}

} // namespace cw
