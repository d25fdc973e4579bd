#include "cwStudioOverlays.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>

#include <cmath>

namespace cw
{

vtkSmartPointer<vtkPolyData> OverlayPolyline(
  const std::vector<std::array<double, 3>>& points, bool closed)
{
  vtkNew<vtkPoints> p;
  for (const auto& q : points)
  {
    p->InsertNextPoint(q.data());
  }
  vtkNew<vtkCellArray> lines;
  if (points.size() >= 2)
  {
    const vtkIdType n = vtkIdType(points.size());
    lines->InsertNextCell(closed ? n + 1 : n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      lines->InsertCellPoint(i);
    }
    if (closed)
    {
      lines->InsertCellPoint(0);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(p);
  pd->SetLines(lines);
  return pd;
}

vtkSmartPointer<vtkActor2D> MakeOverlay2D(double r, double g, double b, double width)
{
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(OverlayPolyline({}, false));
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  return actor;
}

void SetOverlay2DLine(
  vtkActor2D* actor, const std::vector<std::array<double, 2>>& points, bool closed)
{
  std::vector<std::array<double, 3>> flat;
  flat.reserve(points.size());
  for (const auto& p : points)
  {
    flat.push_back({ { p[0], p[1], 0 } });
  }
  static_cast<vtkPolyDataMapper2D*>(actor->GetMapper())
    ->SetInputData(OverlayPolyline(flat, closed));
}

std::vector<std::array<double, 2>> ScreenCircle(
  const std::array<double, 2>& centre, double r, int n)
{
  std::vector<std::array<double, 2>> out;
  out.reserve(std::size_t(n));
  for (int k = 0; k < n; ++k)
  {
    const double a = 2 * M_PI * k / n;
    out.push_back({ { centre[0] + r * std::cos(a), centre[1] + r * std::sin(a) } });
  }
  return out;
}

} // namespace cw
