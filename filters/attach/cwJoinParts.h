// Part attachment (Funkhouser et al. 2004, section 6.2, after Kanai et al. 1999; Fig. 8):
// stitch two parts along an open boundary contour of each into one watertight surface.
// VTK-free kernel; the VTK adaptor is vtkCwJoinParts.
//
//  1. Boundary contours: the loops of edges used by one triangle only (a hole cut with the
//     scissors, or the open end of a part). Unless given, the contours C1 of A and C2 of B
//     are the pair of loops with the closest vertices.
//  2. The closest pair of vertices V1 on C1, V2 on C2 starts the seam.
//  3. Orientation: the paper compares the vectors from V1 to V1' (the vertex 10% of the length
//     of C1 around it) and from V2 to V2' (likewise on C2); when their dot product is
//     negative, C2 runs the other way. That local test is fooled by a contour that doubles
//     back near V2, so here the loops' vector areas (1/2 sum p_i x p_i+1, in their faces'
//     order) decide, and the 10% test only where the loops are nearly perpendicular (|cos| <
//     0.3) or degenerate. Parts facing each other consistently have loops running opposite
//     ways; when they run the same way, C2 is walked in its faces' order and B's faces are
//     reversed with it, the one way the result is consistently oriented.
//  4. Greedy correspondence: from (V1, V2), advance the current vertex on C1 or on C2,
//     whichever leaves the two current vertices closer (Euclidean), until both contours are
//     used up; each step is one fillet triangle (the quadrilaterals between corresponding
//     vertex pairs, split). Added: a step that would put one contour more than 20% of its
//     length ahead of the other is not taken (the nearest rule alone can walk all of one
//     loop while the other waits at V2, and the fillet folds onto itself).
//  5. Optional blending: vertices within a distance of the seam are moved towards the
//     average of their neighbours, p <- (1 - w) p + w mean(neighbours), for some iterations.
//
// The fillet uses the contours' own vertices: no triangle is split (section 7.4), and the
// junction is watertight whenever A and B are closed apart from C1 and C2.
#ifndef cwJoinParts_h
#define cwJoinParts_h

#include "cwattach_export.h"

#include "cwScissorGraph.h"

#include <cstdint>
#include <vector>

namespace cw
{

/// A closed loop of boundary vertices, in the order of the triangles' edges.
using BoundaryLoop = std::vector<int>;

/// The boundary loops of a triangle mesh (edges used by exactly one triangle), each in its
/// triangles' edge order. Throws std::invalid_argument when the boundary is not a set of
/// simple loops (a vertex with several boundary edges out).
CWATTACH_EXPORT std::vector<BoundaryLoop> BoundaryLoops(const IndexedMesh& mesh);

struct CWATTACH_EXPORT JoinParameters
{
  /// Boundary loop of A / of B to join (index into BoundaryLoops), or -1: the pair of loops
  /// with the closest vertices. Default -1.
  int LoopA = -1;
  int LoopB = -1;
  /// Vertices within this distance of a seam vertex are blended (model units; 0: none).
  /// Default 0; >= 0.
  double SmoothingDistance = 0.0;
  /// Weight w of the neighbours' average. Default 0.5; [0, 1].
  double SmoothingWeight = 0.5;
  /// Blending iterations. Default 10; >= 0.
  int SmoothingIterations = 10;
};

struct CWATTACH_EXPORT JoinResult
{
  IndexedMesh Mesh; ///< A's points, then B's; A's triangles, B's, then the fillet's
  /// Per triangle: 0 from A, 1 from B, 2 fillet.
  std::vector<std::uint8_t> Origin;
  int FilletTriangles = 0;
  bool FlippedB = false; ///< B's faces were reversed to match A's orientation
  int V1 = -1, V2 = -1;  ///< the closest pair (V2 indexed in the joined mesh)
  int SmoothedVertices = 0;
};

/// Joins B to A along a boundary contour of each. Throws std::invalid_argument when a mesh
/// has no boundary loop or a loop index is out of range.
CWATTACH_EXPORT JoinResult JoinParts(
  const IndexedMesh& a, const IndexedMesh& b, const JoinParameters& parameters = {});

} // namespace cw

#endif
