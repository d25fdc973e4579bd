// The mesh graph the intelligent scissors search (Funkhouser et al. 2004, section 4: "our
// current system considers only cuts along edges of the mesh"): coincident points merged
// (real meshes duplicate vertices at seams and per face), degenerate triangles dropped, every
// edge with its faces, length, dihedral angle and normal, vertex adjacency in CSR form, and
// the split of the triangles into parts along a set of cut edges.
#ifndef cwScissorGraph_h
#define cwScissorGraph_h

#include "cwscissors_export.h"

#include <array>
#include <vector>

namespace cw
{

/// A triangle mesh as plain arrays (what the scissors and the join take in). Not the rigging's
/// cw::TriangleMesh (Eigen points): both are linked into one program, so one name each.
struct CWSCISSORS_EXPORT IndexedMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 3>> Triangles; ///< indices into Points
};

struct CWSCISSORS_EXPORT ScissorGraph
{
  std::vector<std::array<double, 3>> Points; ///< merged points
  std::vector<int> PointMap;                 ///< input point -> merged point
  std::vector<std::array<int, 3>> Triangles; ///< merged, non-degenerate, outward when closed
  std::vector<int> TriangleOrigin;           ///< merged triangle -> input triangle
  std::vector<int> InputTriangleMap;         ///< input triangle -> merged triangle or -1

  std::vector<std::array<int, 2>> Edges;         ///< vertex pairs, first < second
  std::vector<int> EdgeFaceStart, EdgeFaces;     ///< CSR: faces of each edge (2 if manifold)
  std::vector<std::array<int, 3>> TriangleEdges; ///< edge of (v0 v1), (v1 v2), (v2 v0)
  std::vector<double> EdgeLength;
  /// Dihedral angle theta in (0, 2 pi) measured outside the surface: pi flat, < pi in a
  /// concave crease (valley), > pi on a convex ridge; pi on boundary / non-manifold edges.
  std::vector<double> Dihedral;
  std::vector<std::array<double, 3>> EdgeNormal; ///< mean of the faces' unit normals
  std::vector<std::array<double, 3>> FaceNormal; ///< unit

  std::vector<int> AdjacencyStart, AdjacentVertex, AdjacentEdge; ///< CSR per vertex
  double MeanEdgeLength = 0;
  /// Every edge has two faces that run it in opposite directions (watertight, oriented).
  bool Closed = false;

  int NumberOfPoints() const { return static_cast<int>(this->Points.size()); }
  int NumberOfEdges() const { return static_cast<int>(this->Edges.size()); }
  /// The edge joining a and b, or -1.
  int FindEdge(int a, int b) const;
};

/// Builds the graph. Points closer than mergeTolerance x (bounding-box diagonal) are merged
/// (0: only exact duplicates). Each connected component is oriented consistently (faces turned
/// to agree with their neighbours across manifold edges) and flipped when it encloses a
/// negative volume, so that "concave" means a valley of that solid. Throws std::invalid_argument
/// for out-of-range indices or non-finite points.
CWSCISSORS_EXPORT ScissorGraph BuildScissorGraph(const IndexedMesh& mesh, double mergeTolerance);

/// Labels merged triangles by connected component across edges that are not cut; labels are
/// 0.. in decreasing triangle count (ties: lowest triangle first). Returns the count.
CWSCISSORS_EXPORT int LabelParts(
  const ScissorGraph& graph, const std::vector<unsigned char>& cutEdge, std::vector<int>& labels);

} // namespace cw

#endif
