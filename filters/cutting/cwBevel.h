// Bevelled cuts (Li et al. 2007, section 5.1 "Bevelled cuts" / 7.1: a bevel slider): the
// faces of a cutting volume that the viewer sees nearly edge-on are rotated toward the viewer
// by one angle, so the cut surfaces they leave on the part face the camera and read as solid.
//
// A face (plane with outward unit normal n) is bevelled when it is more than 30 degrees from
// facing the viewer or facing away (|n . v| < cos 30°, v the unit direction from the model to
// the camera): n turns away from v by the angle, in the plane of n and v,
//   n' = cos(a) n - sin(a) t,  t = (v - (v . n) n) / |v - (v . n) n|,
// about the line of the face farthest from the viewer, so the volume only grows toward the
// viewer (the cut's opening widens; nothing behind narrows, so a deep box cannot invert), and a
// cap left on it has its normal turned toward the viewer by the angle.
//  - a volume of one convex cell (box cuts): its bevelled planes are the new cell, its mesh
//    their convex hull;
//  - a volume of several cells (tube and wedge cuts): a bevelled face of the end cells (the
//    u0 and u1 section planes) gets a convex bevel cell between the face's plane and the
//    rotated one, within the cell's sides; so does each radial face of a wedge (the planes at
//    angles v0 and v1, one per slab and side, Boundary 2 in cwCuttingVolume.h), its bevel cell
//    bounded by the slab's own section planes and, across the face's other edges, by the
//    cell's outer (inner) radius plane there, or across the axis by the plane through it
//    perpendicular to the face. The slabs' faces of one plane (a straight axis) turn about the
//    same line, the one of their union farthest from the viewer (one bevel plane, no saw-tooth
//    when the view has a component along the axis), and are united as one prism; a bent axis
//    turns each slab's face about its own line. An end bevel cell next to a turned radial face
//    is bounded by the turned plane where that only widens it (the corner filled). Each cell
//    is convex on its own; the mesh is the union (CGAL corefinement, exact constructions),
//    checked to stay closed once rounded to doubles and repaired as the exact cut does. Where
//    it does not, only the end faces are bevelled; where that fails too (seen so for annular
//    wedges, w0 > 0), the volume is invalid.
// VTK-free.
#ifndef cwBevel_h
#define cwBevel_h

#include "cwCuttingVolume.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

namespace cw
{

/// The bevelled volume; degrees in [0, 60] (clamped), view the direction toward the camera
/// (need not be unit; zero gives the volume unchanged). Invalid when the union fails.
CWCUTTING_EXPORT CuttingVolume BevelCuttingVolume(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees);

} // namespace cw

#endif
