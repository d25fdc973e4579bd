// Freeform windows eroded along the surface (Li et al. 2007, section 5.1, "Window cutting
// volumes"): "eroding the bounding curve along the surface of the part toward the curve's
// centroid", then "triangulating the region R of the surface enclosed by the window boundary",
// two copies of it offset to either side along the surface normals and sewn into a closed
// volume.
//
// The paper moves the curve's points inward along its normal in the surface and smooths it;
// here the erosion is the geodesic offset of the curve itself: the window at erosion e is the
// part of the surface inside the curve farther than e from it (exact geodesic distances, CGAL
// Surface_mesh_shortest_path with the curve's samples as sources, on the inside alone, which
// every shortest path from an inside point to the curve stays in), lightly smoothed away from
// the curve. A level set never crosses itself, so no smoothing is needed against
// self-intersections; the field is the precomputation (the paper's curves at uniformly spaced
// u), any u one contour of it. R is triangulated on the surface: the shell's own triangles
// inside, clipped along the contour (marching triangles), so the window follows the surface
// wherever it goes (round a limb, over a saddle), unlike the planar erosion of cwWindowCut.h,
// which needs a height field over the curve's plane.
//
// Which side of the curve is the window: the two sides are found by the side of the curve each
// vertex near it lies on (its offset from the nearest curve point against the curve's tangent
// crossed with the surface normal), flooded over the rest of the surface; the window is the
// side facing Direction (area-weighted normals) when one is given, else the smaller side.
// VTK-free.
#ifndef cwSurfaceWindow_h
#define cwSurfaceWindow_h

#include "cwCuttingVolume.h"
#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace cw
{

struct CWCUTTING_EXPORT SurfaceWindowParameters
{
  /// Half thickness of the volume on each side of the surface (model units); 0 (default)
  /// takes the shell's mean edge length (the paper's). Range [0, inf).
  double Offset = 0.0;
  /// Laplacian passes over the distance field, at vertices more than two mean edges inside
  /// the curve (the curve itself stays where it is): rounds the contours' corners where the
  /// offset fronts meet. Default 2; range [0, 50].
  int SmoothingIterations = 2;
  /// The side the window faces (e.g. toward the camera the curve was found from); zero
  /// (default): the window is the smaller side of the curve. Any length.
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero();
};

/// A window's region R on the surface: points (on the shell) with their unit normals,
/// triangles (oriented as the shell, made consistent), and the boundary loops (point indices,
/// in the direction of the triangles' boundary edges).
struct CWCUTTING_EXPORT SurfaceRegion
{
  std::vector<Eigen::Vector3d> Points, Normals;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<std::vector<int>> Rims;
  double Area() const;
  bool Empty() const { return this->Triangles.empty(); }
};

class CWCUTTING_EXPORT SurfaceWindow
{
public:
  /// shell: the part's surface; curve: the closed bounding curve on (or near) it, in order,
  /// >= 3 points. Invalid when the shell is empty, the curve does not separate the surface
  /// into two sides, or the window side has no area.
  SurfaceWindow(const TriangleMesh& shell, const std::vector<Eigen::Vector3d>& curve,
    const SurfaceWindowParameters& parameters = {});
  ~SurfaceWindow();

  bool IsValid() const;
  /// The largest geodesic distance from the curve inside (before smoothing): u = 1. The
  /// smoothed field's ridge is a little lower, so the window closes slightly before u = 1.
  double MaximumErosion() const;
  double MeanEdgeLength() const;
  /// The volume's half thickness: the Offset parameter, or the mean edge length when it is 0.
  double Offset() const;
  /// R at erosion u * MaximumErosion(), u in [0, 1]: u = 0 the whole window, 1 closed (empty).
  SurfaceRegion Region(double u) const;
  /// R at u = 0 from the sides of the curve and the straight distances to it alone, before the
  /// geodesic field (which the constructor does not make: it is made, once and thread-safely,
  /// by the first call that needs it, MakeField or any of the erosion's: MaximumErosion, Region,
  /// Area, Boundary, Volume). Region(0) up to where the rim crosses edges farther than two mean
  /// edges from the curve; what the auto mode's SurfaceSheetFold and ThroughFraction look at,
  /// so that a window it gives to the planar erosion never pays for the geodesics.
  SurfaceRegion Opening() const;
  /// Makes the geodesic field now (a no-op when made).
  void MakeField() const;
  /// R's area at u.
  double Area(double u) const;
  /// The longest boundary loop of R at u (empty when closed).
  std::vector<Eigen::Vector3d> Boundary(double u) const;
  /// The closed cutting volume around R at u (invalid when closed).
  CuttingVolume Volume(double u) const;

private:
  struct Internal;
  std::unique_ptr<Internal> Impl;
};

/// The share of the region's area whose triangles, moved by +offset or -offset along their
/// points' normals (the window volume's sheets), face the other way or collapse: where the
/// offset exceeds the surface's curvature radius, so the sheets fold over and the prism cells
/// turn inside out (an offset through a solid part's depth under a convex patch). 0 for an
/// empty region.
CWCUTTING_EXPORT double SurfaceSheetFold(const SurfaceRegion& region, double offset);

/// The share of the region's area under which the part, seen along direction (toward the
/// viewer), is no deeper than depth: a ray from the region's triangle centroids into the part
/// (along -direction) leaves it, or meets nothing, within depth (the shell's triangles). 1 for
/// a thin shell cut through by a prism of half thickness depth along the view; near 0 for a
/// solid part deeper than that. Samples at most 1024 triangles of the region; 0 for an empty
/// region or a zero direction.
CWCUTTING_EXPORT double ThroughFraction(const TriangleMesh& shell, const SurfaceRegion& region,
  const Eigen::Vector3d& direction, double depth);

/// The closed volume around a region of a surface (the window volumes' last step, section
/// 5.1): points offset by +-offset along normals, the region's triangles as the two sheets,
/// quads along each rim loop (whose consecutive points must be boundary edges of triangles, in
/// their direction); one convex prism per triangle (side planes shared exactly with
/// neighbours, rim sides on the boundary), TriangleFaces, and Sheets when there is one rim.
CWCUTTING_EXPORT CuttingVolume SewWindowVolume(const std::vector<Eigen::Vector3d>& points,
  const std::vector<Eigen::Vector3d>& normals, const std::vector<std::array<int, 3>>& triangles,
  const std::vector<std::vector<int>>& rims, double offset);

} // namespace cw

#endif
