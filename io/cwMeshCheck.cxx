#include "cwMeshCheck.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolygon.h>

#include <cmath>
#include <sstream>

namespace cw
{
namespace
{

void CheckConnectivity(vtkCellArray* cells, vtkIdType numPoints, const char* what,
  const std::string& file, const std::string& part)
{
  if (!cells)
  {
    return;
  }
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  vtkIdType cellId = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= numPoints)
      {
        std::ostringstream msg;
        msg << what << " " << cellId << " refers to point " << ids[k] << " but there are only "
            << numPoints << " points";
        throw InputError(file, part, msg.str());
      }
    }
  }
}

double TriangleArea2(const double a[3], const double b[3], const double c[3])
{
  double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0] };
  return n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
}

} // namespace

vtkSmartPointer<vtkPolyData> CleanPartMesh(
  vtkPolyData* mesh, const std::string& file, const std::string& part, Diagnostics& diag)
{
  if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPoints() == 0 ||
    (mesh->GetNumberOfPolys() == 0 && mesh->GetNumberOfStrips() == 0))
  {
    diag.Warn(file, part, "empty part (no triangles), skipped");
    return nullptr;
  }

  vtkPoints* points = mesh->GetPoints();
  const vtkIdType numPoints = points->GetNumberOfPoints();
  // Coordinates read straight from float or double storage, the values GetPoint gives (its
  // virtual call per vertex was most of these checks on the knee atlas, issue 7).
  auto* floats = vtkFloatArray::FastDownCast(points->GetData());
  auto* doubles = vtkDoubleArray::FastDownCast(points->GetData());
  auto corner = [&](vtkIdType id, double p[3])
  {
    if (floats)
    {
      const float* v = floats->GetPointer(3 * id);
      p[0] = v[0];
      p[1] = v[1];
      p[2] = v[2];
    }
    else if (doubles)
    {
      const double* v = doubles->GetPointer(3 * id);
      p[0] = v[0];
      p[1] = v[1];
      p[2] = v[2];
    }
    else
    {
      points->GetPoint(id, p);
    }
  };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[3];
    corner(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      std::ostringstream msg;
      msg << "point " << i << " has a non-finite coordinate (" << p[0] << ", " << p[1] << ", "
          << p[2] << ")";
      throw InputError(file, part, msg.str());
    }
  }
  CheckConnectivity(mesh->GetPolys(), numPoints, "polygon", file, part);
  CheckConnectivity(mesh->GetStrips(), numPoints, "triangle strip", file, part);
  CheckConnectivity(mesh->GetLines(), numPoints, "line", file, part);
  CheckConnectivity(mesh->GetVerts(), numPoints, "vertex cell", file, part);

  if (mesh->GetNumberOfVerts() > 0 || mesh->GetNumberOfLines() > 0)
  {
    diag.Warn(file, part,
      std::to_string(mesh->GetNumberOfVerts() + mesh->GetNumberOfLines()) +
        " vertex/line cells ignored (only surfaces are parts)");
  }

  // The common case, a clean triangle mesh (every polygon a triangle with three points and an
  // area, no strips, no cell data): the output is the input's cell array as it is. Rebuilding
  // it cell by cell was 6% of opening the knee atlas (issue 7). Anything else goes the long
  // way below, which gives the same triangles for such a mesh.
  if (mesh->GetNumberOfStrips() == 0 && mesh->GetCellData()->GetNumberOfArrays() == 0)
  {
    bool clean = true;
    auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); clean && !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      if (n != 3 || ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
      {
        clean = false;
        break;
      }
      double pa[3], pb[3], pc[3];
      corner(ids[0], pa);
      corner(ids[1], pb);
      corner(ids[2], pc);
      clean = TriangleArea2(pa, pb, pc) != 0.0;
    }
    if (clean && mesh->GetNumberOfPolys() > 0)
    {
      auto out = vtkSmartPointer<vtkPolyData>::New();
      out->SetPoints(points);
      out->GetPointData()->ShallowCopy(mesh->GetPointData());
      out->GetFieldData()->ShallowCopy(mesh->GetFieldData());
      out->SetPolys(mesh->GetPolys());
      return out;
    }
  }

  vtkNew<vtkCellArray> triangles;
  triangles->AllocateEstimate(mesh->GetNumberOfPolys(), 3);
  vtkIdType degenerate = 0;
  // Cell arrays (e.g. the cut-surface flags of an exported cut) follow their cells: each output
  // triangle copies the values of the polygon or strip it came from. VTK numbers cells verts,
  // lines, polys, strips.
  vtkCellData* inCells = mesh->GetCellData();
  const bool keepCellData =
    inCells->GetNumberOfArrays() > 0 && inCells->GetNumberOfTuples() == mesh->GetNumberOfCells();
  vtkNew<vtkCellData> outCells;
  if (keepCellData)
  {
    outCells->CopyAllocate(inCells, mesh->GetNumberOfPolys());
  }
  vtkIdType sourceCell = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  auto addTriangle = [&](vtkIdType a, vtkIdType b, vtkIdType c)
  {
    double pa[3], pb[3], pc[3];
    points->GetPoint(a, pa);
    points->GetPoint(b, pb);
    points->GetPoint(c, pc);
    if (a == b || b == c || a == c || TriangleArea2(pa, pb, pc) == 0.0)
    {
      ++degenerate;
      return;
    }
    const vtkIdType tri[3] = { a, b, c };
    const vtkIdType id = triangles->InsertNextCell(3, tri);
    if (keepCellData)
    {
      outCells->CopyData(inCells, sourceCell, id);
    }
  };

  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> triIds;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCurrentCell(n, ids);
    sourceCell = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines() + polys->GetCurrentCellId();
    if (n < 3)
    {
      ++degenerate;
    }
    else if (n == 3)
    {
      addTriangle(ids[0], ids[1], ids[2]);
    }
    else
    {
      // Ear-cut triangulation handles concave polygons (CAD faces, OBJ n-gons).
      polygon->GetPointIds()->SetNumberOfIds(n);
      polygon->GetPoints()->SetNumberOfPoints(n);
      for (vtkIdType k = 0; k < n; ++k)
      {
        polygon->GetPointIds()->SetId(k, ids[k]);
        polygon->GetPoints()->SetPoint(k, points->GetPoint(ids[k]));
      }
      if (polygon->Triangulate(triIds) && triIds->GetNumberOfIds() >= 3)
      {
        for (vtkIdType t = 0; t + 2 < triIds->GetNumberOfIds(); t += 3)
        {
          addTriangle(ids[triIds->GetId(t)], ids[triIds->GetId(t + 1)], ids[triIds->GetId(t + 2)]);
        }
      }
      else
      {
        for (vtkIdType k = 1; k + 1 < n; ++k) // degenerate polygon: fall back to a fan
        {
          addTriangle(ids[0], ids[k], ids[k + 1]);
        }
      }
    }
  }
  auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    strips->GetCurrentCell(n, ids);
    sourceCell = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines() + mesh->GetNumberOfPolys() +
      strips->GetCurrentCellId();
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      if (k % 2 == 0)
      {
        addTriangle(ids[k], ids[k + 1], ids[k + 2]);
      }
      else
      {
        addTriangle(ids[k + 1], ids[k], ids[k + 2]);
      }
    }
  }

  if (degenerate > 0)
  {
    diag.Warn(file, part, std::to_string(degenerate) + " degenerate triangles removed");
  }
  if (triangles->GetNumberOfCells() == 0)
  {
    diag.Warn(file, part, "empty part (no non-degenerate triangles), skipped");
    return nullptr;
  }

  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(points);
  out->GetPointData()->ShallowCopy(mesh->GetPointData());
  out->GetFieldData()->ShallowCopy(mesh->GetFieldData());
  out->SetPolys(triangles);
  if (keepCellData)
  {
    outCells->Squeeze();
    out->GetCellData()->ShallowCopy(outCells);
  }
  return out;
}

} // namespace cw
