#include "cwCuttingVolumeData.h"

#include "cwRigModel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace cw
{

vtkSmartPointer<vtkPolyData> CuttingVolumeToPolyData(const CuttingVolume& volume)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : volume.Mesh.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : volume.Mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  data->SetPoints(points);
  data->SetPolys(polys);
  vtkNew<vtkDoubleArray> planes;
  planes->SetName("ConvexCellPlanes");
  planes->SetNumberOfComponents(5);
  vtkNew<vtkIntArray> sizes;
  sizes->SetName("ConvexCellSizes");
  for (const ConvexCell& cell : volume.Cells)
  {
    sizes->InsertNextValue(static_cast<int>(cell.Planes.size()));
    for (size_t k = 0; k < cell.Planes.size(); ++k)
    {
      const double tuple[5] = { cell.Planes[k].x(), cell.Planes[k].y(), cell.Planes[k].z(),
        cell.Planes[k].w(), k < cell.Boundary.size() ? double(cell.Boundary[k]) : 1.0 };
      planes->InsertNextTuple(tuple);
    }
  }
  data->GetFieldData()->AddArray(planes);
  data->GetFieldData()->AddArray(sizes);
  if (!volume.TriangleFaces.empty() && volume.TriangleFaces.size() == volume.Mesh.Triangles.size())
  {
    vtkNew<vtkIntArray> faces;
    faces->SetName("ConvexCellFace");
    faces->SetNumberOfComponents(2);
    for (const auto& f : volume.TriangleFaces)
    {
      const int tuple[2] = { f[0], f[1] };
      faces->InsertNextTypedTuple(tuple);
    }
    data->GetCellData()->AddArray(faces);
  }
  return data;
}

CuttingVolume CuttingVolumeFromPolyData(vtkPolyData* data)
{
  CuttingVolume volume;
  if (!data)
  {
    return volume;
  }
  volume.Mesh = ToTriangleMesh(data);
  vtkDataArray* planes = data->GetFieldData()->GetArray("ConvexCellPlanes");
  vtkDataArray* sizes = data->GetFieldData()->GetArray("ConvexCellSizes");
  if (!planes || !sizes)
  {
    ConvexCell cell = ConvexCellOfMesh(volume.Mesh);
    if (!cell.Planes.empty())
    {
      volume.Cells.push_back(std::move(cell));
    }
    return volume;
  }
  if (planes->GetNumberOfComponents() != 5 || sizes->GetNumberOfComponents() != 1)
  {
    return volume;
  }
  vtkIdType next = 0;
  for (vtkIdType c = 0; c < sizes->GetNumberOfTuples(); ++c)
  {
    const vtkIdType n = static_cast<vtkIdType>(sizes->GetComponent(c, 0));
    if (n < 1 || next + n > planes->GetNumberOfTuples())
    {
      volume.Cells.clear();
      return volume;
    }
    ConvexCell cell;
    for (vtkIdType k = 0; k < n; ++k, ++next)
    {
      double t[5];
      planes->GetTuple(next, t);
      cell.Planes.emplace_back(t[0], t[1], t[2], t[3]);
      cell.Boundary.push_back(t[4] == 2.0 ? 2 : t[4] != 0.0 ? 1 : 0);
    }
    volume.Cells.push_back(std::move(cell));
  }
  vtkDataArray* faces = data->GetCellData()->GetArray("ConvexCellFace");
  if (faces && faces->GetNumberOfComponents() == 2 &&
    faces->GetNumberOfTuples() == static_cast<vtkIdType>(volume.Mesh.Triangles.size()) &&
    data->GetNumberOfPolys() == faces->GetNumberOfTuples() && data->GetNumberOfStrips() == 0)
  {
    volume.TriangleFaces.resize(volume.Mesh.Triangles.size());
    for (vtkIdType t = 0; t < faces->GetNumberOfTuples(); ++t)
    {
      volume.TriangleFaces[size_t(t)] = { { static_cast<int>(faces->GetComponent(t, 0)),
        static_cast<int>(faces->GetComponent(t, 1)) } };
    }
  }
  return volume;
}

} // namespace cw
