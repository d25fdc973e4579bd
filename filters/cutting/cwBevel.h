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
//  - tube and wedge cuts (volumes with an ExtrusionProfile): built directly, the same polygon
//    through the same sections with its vertices moved onto the turned faces (cwBevel.cxx,
//    BevelProfile): the end faces, a wedge's radial faces (one plane for a straight axis) and
//    an annular wedge's inner radius face (the outer one too where w1 < 1; a curved face turns
//    vertex by vertex, by the full angle where it is seen edge-on). Closed by construction;
//    checked free of self-intersections;
//  - window cuts (volumes with WindowSheets, cwWindowCut.h: freeform and four-sided): built
//    directly, the rim's side faces (the quads sewn between the two offset copies of R) turned
//    toward the viewer: each rim column turns by the angle about its far copy, its near copy
//    moved outward along the surface in the column's plane (fully where the rim is seen
//    within 50 degrees of edge-on, smoothly to nothing at 60), so the opening facing the
//    viewer is wider than the far one by depth·tan(angle); the near sheet's inner points
//    follow (inverse squared distance to the rim, along the surface) so it stretches evenly.
//    Closed by construction (same connectivity), cells rebuilt on the moved points, checked
//    to cross itself no more than the unbevelled volume (sheets offset past the surface's
//    radius of curvature fold already; the exact cut's winding numbers take that);
//  - other volumes of several cells: a convex bevel cell per turned face united with the
//    volume (CGAL corefinement, exact constructions), checked closed once rounded.
// Where a bevel cannot be built (the turned faces fold the volume over itself, a union that
// is not manifold) the status says so and the volume comes back unbevelled (or, for a union,
// with its end faces only bevelled): never silently.
// VTK-free.
#ifndef cwBevel_h
#define cwBevel_h

#include "cwCuttingVolume.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <string>

namespace cw
{

struct CWCUTTING_EXPORT BevelResult
{
  /// The bevelled volume; where the bevel could not be built, the volume unbevelled (or with
  /// its end faces only bevelled). Valid whenever the input is.
  CuttingVolume Volume;
  /// False where the bevel is not the one asked for; Problem says what (one line).
  bool Complete = true;
  std::string Problem;
};

/// The bevelled volume; degrees in [0, 60] (clamped), view the direction toward the camera
/// (need not be unit; zero gives the volume unchanged).
CWCUTTING_EXPORT BevelResult BevelCuttingVolumeWithStatus(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees);

/// BevelCuttingVolumeWithStatus(...).Volume: callers that must tell the user when the bevel
/// is incomplete use the status form.
CWCUTTING_EXPORT CuttingVolume BevelCuttingVolume(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees);

} // namespace cw

#endif
