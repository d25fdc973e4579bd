#include "cwModelFragments.h"

#include "cwModel.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace cw
{

std::vector<RasterMesh> ModelRasterMeshes(vtkPartitionedDataSetCollection* model)
{
  const unsigned int n = model ? GetNumberOfParts(model) : 0;
  std::vector<RasterMesh> out(n);
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfCells() == 0)
    {
      continue;
    }
    RasterMesh& m = out[i];
    const vtkIdType np = mesh->GetNumberOfPoints();
    m.Points.resize(static_cast<size_t>(np));
    for (vtkIdType k = 0; k < np; ++k)
    {
      mesh->GetPoint(k, m.Points[k].data());
    }
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    auto valid = [np](vtkIdType id) { return id >= 0 && id < np; };
    if (vtkCellArray* polys = mesh->GetPolys())
    {
      for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
      {
        for (vtkIdType k = 2; k < count; ++k)
        {
          if (valid(ids[0]) && valid(ids[k - 1]) && valid(ids[k]))
          {
            m.Triangles.push_back({ { static_cast<int>(ids[0]), static_cast<int>(ids[k - 1]),
              static_cast<int>(ids[k]) } });
          }
        }
      }
    }
    if (vtkCellArray* strips = mesh->GetStrips())
    {
      for (strips->InitTraversal(); strips->GetNextCell(count, ids);)
      {
        for (vtkIdType k = 2; k < count; ++k)
        {
          if (valid(ids[k - 2]) && valid(ids[k - 1]) && valid(ids[k]))
          {
            m.Triangles.push_back({ { static_cast<int>(ids[k - 2]), static_cast<int>(ids[k - 1]),
              static_cast<int>(ids[k]) } });
          }
        }
      }
    }
  }
  return out;
}

OcclusionGraph ComputeFragmentGraph(vtkPartitionedDataSetCollection* model,
  const CameraParameters& camera, int width, int height, const OcclusionGraphParameters& parameters)
{
  FragmentBufferParameters raster;
  raster.Width = width;
  raster.Height = height;
  raster.Cancel = parameters.Cancel;
  FragmentVisibility measurement(ModelRasterMeshes(model), camera, raster);
  return ComputeOcclusionGraph(measurement, parameters);
}

} // namespace cw
