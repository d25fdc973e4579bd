// The arithmetic of the Cut tool's drags (Li et al. 2007, section 7.1), free of Qt and VTK:
// from the parameters of the pressed surface point and of the point under the mouse now, the
// cut the drag gives. cw::CutDragger (cwCutDragger.h) finds those points (ray casts,
// cw::PartMapping) for vtkCwCutRepresentation; this says what the range becomes. Tests:
// tests/unit/test_cut_drag.cxx.
//
//  - An open cut, Resize (left-drag): the range bound nearest to the pressed point (model
//    units) among the screen parameters (the depth parameter, the one most along the view ray,
//    is left alone; a transverse tube cut has u only) is the face that snaps to the mouse.
//    Free, the other screen parameter's range also grows to hold the point; constrained (Ctrl
//    at the press) only the face moves.
//  - An open cut, Slide (middle-drag): the range moves by the parameter offset of the mouse
//    from the pressed point, keeping its widths (constrained or transverse: along the screen
//    parameter that moved most, in model units).
//  - A closed cut, Resize: the drag opens it from the pressed point, whatever the direction or
//    the modifier. The depth parameter gets its whole range (the cut goes through the part).
//    Free: the rectangle between the pressed point and the mouse, its narrower side widened
//    about the pressed point to the wider one's width in model units (a straight drag opens a
//    square, not an empty sliver). Constrained: the screen parameter that moved most spans
//    from the pressed point to the mouse, the other gets its whole range (a slab). Transverse:
//    u spans from the pressed point to the mouse, v and w their whole ranges.
//  - A closed cut, Slide: nothing to slide; it stays closed.
#ifndef cwCutDrag_h
#define cwCutDrag_h

#include "cwPartMapping.h"

#include <Eigen/Core>

namespace cw
{

enum class CutGesture
{
  Resize, ///< left-drag: the nearest face snaps to the point under the mouse
  Slide   ///< middle-drag: the whole range moves
};

/// A drag as pressed; BeginCutDrag fills the face.
struct CutDrag
{
  CutGesture Gesture = CutGesture::Resize;
  bool Constrained = false; ///< Ctrl at the press: one parameter only
  bool Transverse = false;  ///< a transverse tube cut: u only
  bool PeriodicV = false;   ///< tubes: v wraps round (offsets taken the short way)
  int DepthAxis = 2;        ///< the parameter along the view ray, left alone
  Eigen::Vector3d AxisLengths = Eigen::Vector3d::Ones(); ///< model units per unit parameter
  Eigen::Vector3d Pressed = Eigen::Vector3d::Zero();     ///< the pressed point's (u, v, w)
  PartCut Start;                                         ///< the cut at the press
  int FaceAxis = 0, FaceSide = 0; ///< open Resize: the snapping face (side 0: lower bound)
};

/// The drag pressed at parameters `pressed` on a part whose cut is `start`.
CutDrag BeginCutDrag(const PartCut& start, const Eigen::Vector3d& pressed, int depthAxis,
  const Eigen::Vector3d& axisLengths, CutGesture gesture, bool constrained, bool transverse,
  bool periodicV);

/// The cut with the mouse over the point of parameters q (Open set from the range).
PartCut DragCut(const CutDrag& drag, const Eigen::Vector3d& q);

} // namespace cw

#endif
