#include "cwShapeSearchModel.h"

#include "cwModel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

namespace cw
{

namespace
{

// Appends mesh's polygons; returns the number of triangles added.
std::size_t AppendPolys(vtkPolyData* mesh, SurfaceMesh& out, vtkDataArray* selection)
{
  const std::uint32_t base = static_cast<std::uint32_t>(out.Points.size());
  const vtkIdType np = mesh->GetNumberOfPoints();
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    out.Points.push_back({ { p[0], p[1], p[2] } });
  }
  std::size_t added = 0;
  vtkCellArray* polys = mesh->GetPolys();
  if (!polys)
  {
    return 0;
  }
  const vtkIdType firstPoly = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  vtkIdType cell = 0;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++cell)
  {
    const bool selected = selection && selection->GetTuple1(firstPoly + cell) != 0.0;
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      out.Triangles.push_back(
        { { base + static_cast<std::uint32_t>(pts[0]), base + static_cast<std::uint32_t>(pts[k]),
          base + static_cast<std::uint32_t>(pts[k + 1]) } });
      out.Selected.push_back(selected ? 1 : 0);
      ++added;
    }
  }
  return added;
}

} // namespace

SurfaceMesh SurfaceFromPolyData(vtkPolyData* mesh, const char* selectionArray)
{
  SurfaceMesh out;
  if (!mesh)
  {
    return out;
  }
  vtkDataArray* selection =
    selectionArray ? mesh->GetCellData()->GetArray(selectionArray) : nullptr;
  AppendPolys(mesh, out, selection);
  if (std::find(out.Selected.begin(), out.Selected.end(), 1) == out.Selected.end())
  {
    out.Selected.clear();
  }
  return out;
}

SurfaceMesh SurfaceFromModel(vtkPartitionedDataSetCollection* model,
  const std::vector<std::string>& selectedParts, const std::vector<std::int64_t>& selectedFaces)
{
  SurfaceMesh out;
  std::set<unsigned int> parts;
  for (const auto& name : selectedParts)
  {
    const int i = FindPart(model, name);
    if (i < 0)
    {
      std::string known;
      for (unsigned int j = 0; j < GetNumberOfParts(model) && j < 20; ++j)
      {
        known += (j ? ", " : "") + GetPartName(model, j);
      }
      throw std::invalid_argument("no part named '" + name + "' (parts: " + known + ")");
    }
    parts.insert(static_cast<unsigned int>(i));
  }
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    const std::size_t first = out.Triangles.size();
    AppendPolys(GetPartMesh(model, i), out, nullptr);
    if (parts.count(i))
    {
      std::fill(out.Selected.begin() + static_cast<std::ptrdiff_t>(first), out.Selected.end(), 1);
    }
  }
  for (auto f : selectedFaces)
  {
    if (f < 0 || static_cast<std::size_t>(f) >= out.Triangles.size())
    {
      throw std::invalid_argument("selected face " + std::to_string(f) +
        " is out of range (the model has " + std::to_string(out.Triangles.size()) + " triangles)");
    }
    out.Selected[static_cast<std::size_t>(f)] = 1;
  }
  if (std::find(out.Selected.begin(), out.Selected.end(), 1) == out.Selected.end())
  {
    out.Selected.clear();
  }
  return out;
}

std::vector<std::string> KeywordTokens(const std::string& text)
{
  std::vector<std::string> words;
  std::string w;
  auto flush = [&]()
  {
    if (!w.empty())
    {
      words.push_back(w);
      w.clear();
    }
  };
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (!std::isalnum(c))
    {
      flush();
      continue;
    }
    if (!w.empty())
    {
      const unsigned char prev = static_cast<unsigned char>(text[i - 1]);
      const bool camel = std::isupper(c) && std::islower(prev);
      const bool digitBoundary = (std::isdigit(c) != 0) != (std::isdigit(prev) != 0);
      if (camel || digitBoundary)
      {
        flush();
      }
    }
    w.push_back(static_cast<char>(std::tolower(c)));
  }
  flush();
  return words;
}

std::vector<std::string> ModelKeywords(
  const std::string& relativePath, vtkPartitionedDataSetCollection* model)
{
  std::set<std::string> words;
  const std::filesystem::path rel(relativePath);
  for (const auto& folder : rel.parent_path())
  {
    for (auto& t : KeywordTokens(folder.string()))
    {
      words.insert(t);
    }
  }
  for (auto& t : KeywordTokens(rel.stem().string()))
  {
    words.insert(t);
  }
  if (model)
  {
    for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
    {
      for (auto& t : KeywordTokens(GetPartName(model, i)))
      {
        words.insert(t);
      }
      for (const auto& g : GetPartGroups(model, i))
      {
        for (auto& t : KeywordTokens(g))
        {
          words.insert(t);
        }
      }
    }
  }
  return { words.begin(), words.end() };
}

} // namespace cw
