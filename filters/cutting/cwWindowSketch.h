// Sketched window boundaries (Li et al. 2007, section 5.1, last paragraph of "Window cutting
// volumes", Figure 11): "the user can draw the initial, outermost bounding curve directly on
// the surface of the part", and for four-sided windows "sketch two curves that roughly denote
// the extent of the window. The system projects the sketched curves onto the structure (again
// using the current viewpoint) and discards the portions that do not project onto the surface.
// The system then computes the four bounding curve segments by connecting the endpoints of the
// projected curves using paths that either follow geodesics or hug the silhouette of the
// surface [...] A silhouette curve is chosen only if the corresponding endpoints are near the
// silhouette and the length of the silhouette curve is within a threshold of the geodesic
// distance between the endpoints."
//
// A stroke (io/cwStroke.h: camera, viewport, pixels) is projected by casting each sample's view
// ray (cw::StrokeView::Ray, the inverse of the scissors' projection) against the part's
// triangles (CGAL AABB tree, first hit). Samples that miss split the stroke into pieces;
// consecutive hits are joined on the surface: over the shared edge of neighbouring faces (the
// shortest crossing), otherwise by the chord while they are at most 8 samples' width apart (on
// a fine mesh a pixel's step crosses several triangles); a larger jump (a fold, another layer)
// starts a new piece, and pieces are joined by the exact geodesic (CGAL
// Surface_mesh_shortest_path on the whole part). The result is a
// rig window mapping (io/cwRig.h RigWindow) that cwRigWindow.h cuts. VTK-free.
#ifndef cwWindowSketch_h
#define cwWindowSketch_h

#include "cwRig.h"
#include "cwRiggingMesh.h"
#include "cwStroke.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// A silhouette path is taken over the geodesic only when it is at most this many times the
/// geodesic's length (the paper's "within a threshold of the geodesic distance").
inline constexpr double SilhouettePathLengthRatio = 1.5;

struct CWCUTTING_EXPORT WindowSketchParameters
{
  /// Spacing of the stroke's samples along its centreline, pixels (the stroke is resampled
  /// before its rays are cast). Default 1; range (0, 100].
  double SampleSpacing = 1.0;
  /// An endpoint is near the silhouette when a silhouette vertex lies within this many pixels
  /// of it in the stroke's view; 0 (default) takes the stroke's radius (at least 3 pixels).
  double SilhouettePixels = 0.0;
  /// Half thickness of the window volume written into the mapping (RigWindow::Offset); 0
  /// (default): the part's mean edge length.
  double Offset = 0.0;
};

/// A stroke projected onto a part: the pieces where its rays hit, each a polyline on the
/// surface in stroke order (consecutive hits joined along the surface).
struct CWCUTTING_EXPORT ProjectedStroke
{
  std::vector<std::vector<Eigen::Vector3d>> Pieces;
  int Samples = 0; ///< rays cast
  int Hits = 0;    ///< rays that hit the part
};

/// Casts the stroke's rays onto mesh (first hit) and joins the hits along the surface. Throws
/// std::invalid_argument for a stroke StrokeView refuses (empty viewport, no points).
CWCUTTING_EXPORT ProjectedStroke ProjectStrokeOntoPart(
  const TriangleMesh& mesh, const Stroke& stroke, const WindowSketchParameters& parameters = {});

/// How a four-sided sketch's endpoints were connected.
enum class SketchConnection
{
  Geodesic,
  Silhouette
};

struct CWCUTTING_EXPORT WindowSketchResult
{
  bool Ok = false;
  std::string Error; ///< why there is no window (what missed, what encloses nothing)
  /// The window mapping: the closed curve on the surface, corners for a four-sided window, the
  /// direction toward the stroke's camera, the offset.
  RigWindow Window;
  /// Four-sided: how the end of the first stroke is joined to the second (Connections[0]) and
  /// the second stroke back to the start of the first (Connections[1]); the points of each
  /// connection (from its first endpoint to its second).
  std::array<SketchConnection, 2> Connections{ { SketchConnection::Geodesic,
    SketchConnection::Geodesic } };
  std::array<std::vector<Eigen::Vector3d>, 2> ConnectionPaths;
};

/// A freeform window from one closed stroke: every projected piece in order, consecutive pieces
/// and the last back to the first joined by the geodesic. Not Ok when nothing lands on the part
/// or the curve encloses no area.
CWCUTTING_EXPORT WindowSketchResult SketchFreeformWindow(
  const TriangleMesh& mesh, const Stroke& stroke, const WindowSketchParameters& parameters = {});

/// A four-sided window from two strokes (Figure 11): each projected (its pieces joined by
/// geodesics), the end of the first joined to the nearer end of the second and the other end
/// back to the start of the first, each join the silhouette path where both endpoints are near
/// the silhouette of the surface in that stroke's view and it is at most
/// SilhouettePathLengthRatio times the geodesic, else the geodesic. Corners: the four endpoints.
CWCUTTING_EXPORT WindowSketchResult SketchFourSidedWindow(const TriangleMesh& mesh,
  const Stroke& first, const Stroke& second, const WindowSketchParameters& parameters = {});

} // namespace cw

#endif
