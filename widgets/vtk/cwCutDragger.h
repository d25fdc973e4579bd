// The Cut tool's drag from view rays (Li et al. 2007, section 7.1), free of Qt and of
// rendering: screen motion to a change of the cut's parameter range. At the press, the surface
// point under the mouse (a ray cast on the part's mesh as its cut step sees it) is mapped to
// the part's parameters (cw::PartMapping) and the depth parameter is the one that changes most,
// in model units, along the view ray; at each move the point under the mouse (off the part:
// the ray's point at the pressed point's depth) gives the cut cw::DragCut says (cwCutDrag.h).
// vtkCwCutRepresentation drags with it, from the rays of its renderer's camera; so does
// qCwStudioCutEditor's ray API. Tests: tests/unit/test_cut_drag.cxx.
#ifndef cwCutDragger_h
#define cwCutDragger_h

#include "cwCutDrag.h"
#include "cwPartMapping.h"
#include "cwvtkwidgets_export.h"

#include <Eigen/Core>

#include <vtkSmartPointer.h>

class vtkCellLocator;
class vtkPolyData;

namespace cw
{

/// What a press on a part drags: its mesh, its mapping and its cut as they are now.
struct CWVTKWIDGETS_EXPORT CutTarget
{
  vtkSmartPointer<vtkPolyData> Mesh; ///< the part as its cut step sees it (rays are cast on it)
  PartMapping Mapping;               ///< the part's mapping (IsCuttable)
  PartCut Cut;                       ///< the cut at the press
  bool Transverse = false;           ///< a transverse tube cut: u only
};

class CWVTKWIDGETS_EXPORT CutDragger
{
public:
  /// Starts a drag of target by the view ray origin + t direction (model coordinates). False,
  /// and no drag, when the ray misses the mesh, the mesh is empty or the mapping is not
  /// cuttable.
  bool Begin(const CutTarget& target, const Eigen::Vector3d& origin,
    const Eigen::Vector3d& direction, CutGesture gesture, bool constrained);
  /// The cut with the mouse over the ray now (the last cut again when no drag runs).
  const PartCut& Move(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);
  /// Drops the mesh and its locator; Current() keeps the last cut.
  void End();

  bool IsDragging() const { return this->Locator != nullptr; }
  /// The cut as the drag has it now (the start cut right after Begin).
  const PartCut& Current() const { return this->Cut; }
  /// The drag's arithmetic as pressed (gesture, face, depth axis, pressed parameters).
  const CutDrag& Drag() const { return this->State; }
  /// The pressed surface point (model coordinates).
  const Eigen::Vector3d& PressedPoint() const { return this->Pressed; }
  /// The first point of the mesh on the ray; false when it misses (or no drag runs).
  bool Hit(
    const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Eigen::Vector3d& point) const;

private:
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkCellLocator> Locator;
  PartMapping Mapping;
  CutDrag State;
  PartCut Cut;
  Eigen::Vector3d Pressed = Eigen::Vector3d::Zero();
};

} // namespace cw

#endif
