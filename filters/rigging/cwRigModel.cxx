#include "cwRigModel.h"

#include "cwModel.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>

#include <stdexcept>

namespace cw
{

TriangleMesh ToTriangleMesh(vtkPolyData* poly)
{
  TriangleMesh mesh;
  if (!poly || !poly->GetPoints())
  {
    return mesh;
  }
  const vtkIdType n = poly->GetNumberOfPoints();
  mesh.Points.resize(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    poly->GetPoint(i, p);
    mesh.Points[static_cast<size_t>(i)] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  auto valid = [n](vtkIdType id) { return id >= 0 && id < n; };
  if (vtkCellArray* polys = poly->GetPolys())
  {
    mesh.Triangles.reserve(static_cast<size_t>(polys->GetNumberOfCells()));
    auto it = vtk::TakeSmartPointer(polys->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 1; k + 1 < size; ++k)
      {
        if (valid(ids[0]) && valid(ids[k]) && valid(ids[k + 1]))
        {
          mesh.Triangles.push_back({ { static_cast<int>(ids[0]), static_cast<int>(ids[k]),
            static_cast<int>(ids[k + 1]) } });
        }
      }
    }
  }
  if (vtkCellArray* strips = poly->GetStrips())
  {
    auto it = vtk::TakeSmartPointer(strips->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 0; k + 2 < size; ++k)
      {
        // Strips alternate orientation.
        const vtkIdType a = ids[k], b = ids[k + 1 + (k % 2)], c = ids[k + 2 - (k % 2)];
        if (valid(a) && valid(b) && valid(c))
        {
          mesh.Triangles.push_back(
            { { static_cast<int>(a), static_cast<int>(b), static_cast<int>(c) } });
        }
      }
    }
  }
  return mesh;
}

Rig RigModel(vtkPartitionedDataSetCollection* model, const std::string& modelName,
  const RigModelOptions& options, std::vector<PartRigging>* details)
{
  for (const auto& entry : options.Types)
  {
    if (FindPart(model, entry.first) < 0)
    {
      throw std::invalid_argument("no part named '" + entry.first + "' in the model");
    }
  }
  Rig rig;
  rig.Model = modelName;
  const unsigned int n = GetNumberOfParts(model);
  if (details)
  {
    details->clear();
  }
  const CancelFlag& cancel = options.Cancel ? *options.Cancel : GlobalCancel();
  for (unsigned int i = 0; i < n; ++i)
  {
    cancel.Check("rigging"); // between parts
    const std::string name = GetPartName(model, i);
    const auto user = options.Types.find(name);
    const PartRigging r = ComputePartRigging(ToTriangleMesh(GetPartMesh(model, i)), options.Parts,
      user == options.Types.end() ? nullptr : &user->second);
    rig.Parts.push_back(ToRigPart(name, r));
    if (details)
    {
      details->push_back(r);
    }
    if (options.Progress)
    {
      options.Progress(i + 1, n);
    }
  }
  return rig;
}

} // namespace cw
