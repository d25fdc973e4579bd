#include "cwSmoothModel.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace cw
{

bool IsUniformlyTriangulated(vtkPolyData* mesh)
{
  if (!mesh || !mesh->GetPoints())
  {
    return false;
  }
  std::vector<double> lengths;
  vtkIdType npts;
  const vtkIdType* pts;
  auto add = [&](vtkIdType a, vtkIdType b)
  {
    double pa[3], pb[3];
    mesh->GetPoint(a, pa);
    mesh->GetPoint(b, pb);
    const double l = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) +
      (pa[1] - pb[1]) * (pa[1] - pb[1]) + (pa[2] - pb[2]) * (pa[2] - pb[2]));
    if (std::isfinite(l))
    {
      lengths.push_back(l);
    }
  };
  // Every k-th polygon, at most about 100 000: the same answer every time, quickly.
  vtkCellArray* polys = mesh->GetPolys();
  const vtkIdType stride = std::max<vtkIdType>(1, mesh->GetNumberOfPolys() / 100000);
  vtkIdType k = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts); ++k)
  {
    if (k % stride != 0 || npts < 3)
    {
      continue;
    }
    for (vtkIdType j = 0; j < npts; ++j)
    {
      add(pts[j], pts[(j + 1) % npts]);
    }
  }
  vtkCellArray* strips = mesh->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(npts, pts);)
  {
    for (vtkIdType j = 0; j + 1 < npts; ++j)
    {
      add(pts[j], pts[j + 1]);
    }
  }
  if (lengths.empty())
  {
    return false;
  }
  auto quantile = [&](double q)
  {
    auto it = lengths.begin() + static_cast<std::ptrdiff_t>(q * (lengths.size() - 1));
    std::nth_element(lengths.begin(), it, lengths.end());
    return *it;
  };
  const double median = quantile(0.5);
  return quantile(0.95) <= 4.0 * median;
}

SmoothReport SmoothModel(vtkPartitionedDataSetCollection* model, const SmoothParameters& par)
{
  if (par.Iterations < 1 || par.Iterations > 500)
  {
    throw std::invalid_argument(
      "smoothing iterations must be in [1, 500], not " + std::to_string(par.Iterations));
  }
  if (!(par.PassBand > 0.0 && par.PassBand <= 2.0))
  {
    throw std::invalid_argument(
      "smoothing pass band must be in (0, 2], not " + std::to_string(par.PassBand));
  }
  SmoothReport report;
  const unsigned int n = model ? GetNumberOfParts(model) : 0;
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh || mesh->GetNumberOfPoints() == 0 ||
      mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0 ||
      (!par.AllParts && !IsUniformlyTriangulated(mesh)))
    {
      ++report.Skipped;
      continue;
    }
    // The surface alone (no verts or lines, whose points the filter would pin).
    vtkNew<vtkPolyData> surface;
    surface->SetPoints(mesh->GetPoints());
    surface->SetPolys(mesh->GetPolys());
    surface->SetStrips(mesh->GetStrips());
    vtkNew<vtkWindowedSincPolyDataFilter> smoother;
    smoother->SetInputData(surface);
    smoother->SetNumberOfIterations(par.Iterations);
    smoother->SetPassBand(par.PassBand);
    smoother->BoundarySmoothingOff();
    smoother->FeatureEdgeSmoothingOff();
    smoother->NonManifoldSmoothingOn();
    smoother->NormalizeCoordinatesOn();
    smoother->Update();
    vtkPoints* smoothed = smoother->GetOutput()->GetPoints();
    if (!smoothed || smoothed->GetNumberOfPoints() != mesh->GetNumberOfPoints())
    {
      ++report.Skipped; // never seen: the filter keeps every point
      continue;
    }
    vtkNew<vtkPoints> points;
    points->SetDataType(mesh->GetPoints()->GetDataType());
    points->DeepCopy(smoothed);
    mesh->SetPoints(points);
    mesh->GetPointData()->SetNormals(nullptr); // stale now
    mesh->Modified();
    ++report.Smoothed;
  }
  if (report.Smoothed > 0)
  {
    model->Modified();
  }
  return report;
}

} // namespace cw
