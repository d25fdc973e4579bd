#include "cwCutDragger.h"

#include <vtkCellLocator.h>
#include <vtkGenericCell.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

namespace cw
{

bool CutDragger::Hit(
  const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Eigen::Vector3d& point) const
{
  if (!this->Locator)
  {
    return false;
  }
  const double length = 1e3 * std::max(1.0, this->Mesh->GetLength());
  Eigen::Vector3d end = origin + length * direction.normalized();
  double t = 0, x[3], pc[3];
  int sub = 0;
  vtkIdType cell = -1;
  vtkNew<vtkGenericCell> gc;
  // A small tolerance relative to the part's size: with none the locator misses rays running
  // exactly along a mesh edge (a dome's meridians seen from above), both triangles rejecting it.
  const double tolerance = 1e-6 * std::max(this->Mesh->GetLength(), 1e-300);
  if (this->Locator->IntersectWithLine(
        origin.data(), end.data(), tolerance, t, x, pc, sub, cell, gc.GetPointer()) == 0)
  {
    return false;
  }
  point = Eigen::Vector3d(x[0], x[1], x[2]);
  return true;
}

bool CutDragger::Begin(const CutTarget& target, const Eigen::Vector3d& origin,
  const Eigen::Vector3d& direction, CutGesture gesture, bool constrained)
{
  this->End();
  if (!target.Mesh || target.Mesh->GetNumberOfCells() == 0 || !target.Mapping.IsCuttable())
  {
    return false;
  }
  this->Mesh = target.Mesh;
  this->Locator = vtkSmartPointer<vtkCellLocator>::New();
  this->Locator->SetDataSet(this->Mesh);
  this->Locator->BuildLocator();
  Eigen::Vector3d p;
  if (!this->Hit(origin, direction, p))
  {
    this->End();
    return false;
  }
  const PartMapping& mapping = target.Mapping;
  this->Mapping = mapping;
  this->Cut = target.Cut;
  this->Pressed = p;
  const Eigen::Vector3d pressed = mapping.ToParameters(p, target.Cut.Phase);
  // The depth parameter: the one that changes most (in model units) along the view ray.
  const double eps = 1e-3 * std::max(1e-9, this->Mesh->GetLength());
  const Eigen::Vector3d q =
    mapping.ToParameters(p + eps * direction.normalized(), target.Cut.Phase);
  Eigen::Vector3d along = (q - pressed).cwiseAbs().cwiseProduct(mapping.AxisLengths());
  if (mapping.IsTube() && std::abs(q[1] - pressed[1]) > 0.5)
  {
    along[1] = (1.0 - std::abs(q[1] - pressed[1])) * mapping.AxisLengths()[1];
  }
  int depth = 2;
  along.maxCoeff(&depth);
  this->State = BeginCutDrag(target.Cut, pressed, depth, mapping.AxisLengths(), gesture,
    constrained, target.Transverse, mapping.IsTube());
  return true;
}

const PartCut& CutDragger::Move(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction)
{
  if (!this->Locator)
  {
    return this->Cut;
  }
  Eigen::Vector3d p;
  if (!this->Hit(origin, direction, p))
  {
    // Off the part: the point of the ray at the pressed point's depth.
    const Eigen::Vector3d d = direction.normalized();
    p = origin + d * (this->Pressed - origin).dot(d);
  }
  this->Cut = DragCut(this->State, this->Mapping.ToParameters(p, this->State.Start.Phase));
  return this->Cut;
}

void CutDragger::End()
{
  this->Locator = nullptr;
  this->Mesh = nullptr;
}

} // namespace cw
