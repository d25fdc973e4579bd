#include "cwMeshInfo.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace cw
{
namespace
{

struct PointKey
{
  double X, Y, Z;
  bool operator==(const PointKey& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
};

struct PointHash
{
  size_t operator()(const PointKey& k) const
  {
    // +0.0 and -0.0 compare equal, so hash them alike.
    auto h = [](double v)
    {
      if (v == 0.0)
      {
        v = 0.0;
      }
      uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      return std::hash<uint64_t>()(bits);
    };
    return h(k.X) ^ (h(k.Y) * 0x9e3779b97f4a7c15ULL) ^ (h(k.Z) * 0xc2b2ae3d27d4eb4fULL);
  }
};

} // namespace

bool IsClosedSurface(vtkPolyData* mesh)
{
  if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPolys() == 0)
  {
    return false;
  }
  vtkPoints* points = mesh->GetPoints();
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<vtkIdType> merged(static_cast<size_t>(n));
  std::unordered_map<PointKey, vtkIdType, PointHash> index;
  index.reserve(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    points->GetPoint(i, p);
    merged[i] = index.emplace(PointKey{ p[0], p[1], p[2] }, static_cast<vtkIdType>(index.size()))
                  .first->second;
  }

  std::vector<std::pair<vtkIdType, vtkIdType>> edges;
  edges.reserve(static_cast<size_t>(mesh->GetNumberOfPolys()) * 3);
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType m;
    const vtkIdType* ids;
    it->GetCurrentCell(m, ids);
    for (vtkIdType k = 0; k < m; ++k)
    {
      vtkIdType a = merged[ids[k]], b = merged[ids[(k + 1) % m]];
      if (a == b)
      {
        return false; // collapsed by merging: not a clean closed surface
      }
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    if (j - i != 2)
    {
      return false;
    }
    i = j;
  }
  return true;
}

} // namespace cw
