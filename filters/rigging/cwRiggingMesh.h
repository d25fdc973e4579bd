// The triangle mesh the rigging kernels work on, and the mesh utilities they share: merging
// coincident points (CAD and atlas exports duplicate vertices), connected components, surface
// measures, area-weighted surface sampling and the convex hull (CGAL). Li et al. 2007,
// section 5.1: box and short-tube mappings "sample the convex hull of the object".
// VTK-free: plain structs in and out.
#ifndef cwRiggingMesh_h
#define cwRiggingMesh_h

#include "cwrigging_export.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace cw
{

/// An indexed triangle mesh. Triangles index Points; orientation is used only for volumes.
struct CWRIGGING_EXPORT TriangleMesh
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
};

/// Points drawn on a surface, with the unit normal of the triangle each was drawn on.
struct CWRIGGING_EXPORT SurfaceSamples
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<Eigen::Vector3d> Normals;
};

/// Length of the bounding-box diagonal of the mesh's points (0 for no points).
CWRIGGING_EXPORT double BoundingDiagonal(const std::vector<Eigen::Vector3d>& points);

/// Merges points closer than tolerance (unit: model units; >= 0; 0 merges only identical
/// coordinates) by snapping to a grid of that spacing, drops triangles that become degenerate
/// and points no triangle uses. Deterministic: a merged point keeps the coordinates of its
/// first occurrence.
CWRIGGING_EXPORT TriangleMesh MergeCoincidentPoints(const TriangleMesh& mesh, double tolerance);

/// Edge-connected components: label per point (-1 for a point no triangle uses), labels
/// 0..count-1 ordered by their lowest point index.
CWRIGGING_EXPORT std::vector<int> LabelComponents(const TriangleMesh& mesh, int& count);

/// Per-point area: a third of the area of each incident triangle (sums to the surface area).
CWRIGGING_EXPORT std::vector<double> PointAreas(const TriangleMesh& mesh);

CWRIGGING_EXPORT double SurfaceArea(const TriangleMesh& mesh);

/// Enclosed volume (absolute) after closing each boundary loop with a fan around the loop's
/// centroid, so that parts cut open at the edge of an atlas volume still get a sensible
/// volume. capArea (optional) receives the area of those fans.
CWRIGGING_EXPORT double ClosedVolume(const TriangleMesh& mesh, double* capArea = nullptr);

/// count points drawn uniformly by area over the triangles (count >= 0), from a Mersenne
/// twister seeded with seed, mapped to [0,1) without std distributions so the samples are the
/// same with every standard library. Empty when the mesh has no area.
CWRIGGING_EXPORT SurfaceSamples SampleSurface(
  const TriangleMesh& mesh, int count, std::uint32_t seed);

/// Mean and covariance of the uniform (area-weighted) distribution over the surface,
/// integrated exactly per triangle: the limit of SampleSurface with infinitely many samples.
/// False (outputs untouched) when the mesh has no area.
CWRIGGING_EXPORT bool SurfaceMoments(
  const TriangleMesh& mesh, Eigen::Vector3d& mean, Eigen::Matrix3d& covariance);

/// The convex hull (CGAL convex_hull_3) as a triangle mesh with outward faces. Empty when the
/// points do not span a volume (fewer than 4, coplanar or collinear) or CGAL fails.
/// Canonical: a function of the set of points alone, not of their order or of the heap (CGAL
/// orders its work by address). Its vertices are the extreme points, sorted lexicographically;
/// each planar facet is fanned from its lexicographically smallest corner; triangles sorted.
CWRIGGING_EXPORT TriangleMesh ConvexHull(const std::vector<Eigen::Vector3d>& points);

} // namespace cw

#endif
