// Skeletal curve of a long, narrow part: its primary axis with a frame per vertex (Li et al.
// 2007, section 5.1, "Tubular cutting volumes"; Verroust and Lazarus 2000, "Extracting
// skeletal curves from 3D scattered data").
//
// The curve is the locus of centroids of level sets of geodesic distance from an extremal
// point. Here:
//  - geodesic distance = shortest paths (Dijkstra) along the edges of the mesh graph, after
//    coincident points are merged (CAD and atlas meshes duplicate vertices along seams);
//  - a part of several connected components is made one graph by "bridge" edges along a
//    minimum spanning tree of the (approximate) closest-point distances between components,
//    so a vessel or muscle broken into pieces still gets one curve through all of them;
//  - the extremal point is the vertex farthest from an arbitrary vertex (the first);
//  - level-set intervals are bins of equal width of the distance from the extremal point; an
//    interval whose vertices fall into several edge-connected clusters (a branch, a bend seen
//    from the side) contributes only its largest cluster (by area); each cluster's centroid
//    is area-weighted, so dense and sparse regions of the mesh count by surface, not by
//    vertex count;
//  - intervals within about two tube radii of either end (caps, whose centroids hook towards
//    the extremal point) are dropped, and the curve is extended along its end tangents to
//    the part's extremes;
//  - the polyline of centroids is smoothed (Laplacian, end points fixed), extended,
//    resampled to one point per interval uniformly by arc length, and smoothed again;
//  - frames (ComputeCurveFrames): rotation-minimizing by default (parallel transport, double
//    reflection of Wang et al. 2008, along the whole curve, turned by one angle to agree best
//    with the Frenet normals where it bends), so an S-shaped tube's frame does not flip at
//    the inflection and its wedges do not twist; Frenet frames (where the curve bends;
//    transported where it is straight) on request (FrameMode::Frenet, `cutaway rig --frames
//    frenet`).
// VTK-free; vtkCwTubeAxisFilter is its VTK adaptor.
#ifndef cwSkeletalCurve_h
#define cwSkeletalCurve_h

#include "cwRiggingMesh.h"
#include "cwrigging_export.h"

#include <Eigen/Core>

#include <vector>

namespace cw
{

/// How frames are chosen along a curve.
enum class FrameMode
{
  /// Frenet frames (normal towards the centre of curvature) where the curve bends; parallel
  /// transport of the neighbouring frame where it is straight (the paper's frames, made
  /// continuous on straight stretches). The normal can turn quickly where a straight stretch
  /// meets a bend, and flips side at an inflection, as Frenet frames do.
  Frenet,
  /// Rotation-minimizing frames along the whole curve (the default), turned about the
  /// tangent by the one angle that best aligns them with the Frenet normals where the curve
  /// bends (so a planar arc's normal points to its centre): always continuous, never
  /// twisting about the tangent, no flip at an inflection.
  RotationMinimizing
};

struct CWRIGGING_EXPORT SkeletalCurveParameters
{
  /// Number of level-set intervals; 0 (default) chooses it from the part: the geodesic
  /// extent divided by the tube radius estimated as area / (2 pi extent), clamped to
  /// [MinimumIntervals, MaximumIntervals]. Range 0 or [2, 4096].
  int NumberOfIntervals = 0;
  /// Bounds of the adaptive interval count. Defaults 8 and 64; range [2, 4096].
  int MinimumIntervals = 8;
  int MaximumIntervals = 64;
  /// Laplacian smoothing passes over the curve (end points fixed). Default 3; range [0, 1000].
  int SmoothingIterations = 3;
  /// Fraction of the way each vertex moves to its neighbours' mean per pass. Default 0.5;
  /// range (0, 1].
  double SmoothingFactor = 0.5;
  /// Default RotationMinimizing (issue 24: Frenet normals flip at inflections).
  FrameMode Frames = FrameMode::RotationMinimizing;
  /// Curvature times curve length below which a vertex counts as straight and its frame is
  /// transported instead of Frenet (dimensionless: 0.5 = bending at a rate that would turn
  /// the tangent by 0.5 rad over the whole curve). Curvature is measured over a window of
  /// about 1/16 of the curve, so centroid noise does not count as bending. Default 0.5;
  /// range [0, 1e6].
  double CurvatureThreshold = 0.5;
  /// Level-set intervals within EndTrim x the mean cross-section radius (geodesically) of
  /// either end are caps, whose centroids hook towards the extremal point: they are dropped
  /// and the curve is extended along its end tangents to the farthest surface point there
  /// instead. At most a quarter of the extent is trimmed at each end. Unit: cross-section
  /// radii; default 2; range [0, 100] (0 keeps every centroid, no extension).
  double EndTrim = 2.0;
  /// Merge coincident points first (disable when the mesh was merged already). Default true.
  bool MergePoints = true;
  /// Merge distance relative to the bounding-box diagonal. Default 1e-7; range [0, 1e-2].
  double MergeTolerance = 1e-7;
};

struct CWRIGGING_EXPORT SkeletalCurve
{
  std::vector<Eigen::Vector3d> Points;    ///< ordered from the extremal point
  std::vector<Eigen::Vector3d> Tangents;  ///< unit, along the curve
  std::vector<Eigen::Vector3d> Normals;   ///< unit, perpendicular to the tangent
  std::vector<Eigen::Vector3d> Binormals; ///< tangent x normal
  std::vector<double> Radii;              ///< per point: largest distance of its cluster's vertices
  double Length = 0.0;                    ///< arc length of the polyline (model units)
  double GeodesicExtent = 0.0;            ///< largest geodesic distance from the extremal point
  double MeanRadius = 0.0; ///< area-weighted RMS distance of cluster vertices to centroids
  double SurfaceArea = 0.0;
  Eigen::Vector3d ExtremalPoint = Eigen::Vector3d::Zero();
  int NumberOfIntervals = 0;  ///< intervals used
  int NumberOfComponents = 0; ///< connected components of the (merged) mesh
  int NumberOfBridges = 0;    ///< edges added to connect them

  bool IsValid() const { return this->Points.size() >= 2; }
};

/// The skeletal curve of a mesh. A mesh without area or with a single centroid gives an
/// invalid curve (fewer than 2 points).
CWRIGGING_EXPORT SkeletalCurve ExtractSkeletalCurve(
  const TriangleMesh& mesh, const SkeletalCurveParameters& parameters = {});

/// Fills curve.Tangents, Normals and Binormals from curve.Points (see FrameMode).
CWRIGGING_EXPORT void ComputeCurveFrames(
  SkeletalCurve& curve, FrameMode mode, double curvatureThreshold);

/// Geodesic distances (shortest paths along mesh edges, plus the given extra edges) from
/// source to every point; unreachable points get +infinity.
CWRIGGING_EXPORT std::vector<double> GraphDistances(
  const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& extraEdges, int source);

} // namespace cw

#endif
