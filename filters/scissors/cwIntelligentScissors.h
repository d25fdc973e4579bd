// Intelligent scissors (Funkhouser et al. 2004, section 4): from one sloppy paint stroke, the
// least-cost closed cut along the mesh's natural seams, refined by over-draw strokes, and the
// split of the mesh into parts along it. VTK-free; vtkCwScissorCut is its VTK adaptor.
//
// Where to begin reading: IntelligentScissors::Cut (4.2), then OverDraw (4.3).
//
// Edge cost (4.1): cost(e) = c_len c_ang^alpha c_dist^beta c_vis^gamma c_dot^delta with
//  - c_len  the edge's length;
//  - c_ang  = theta / 2 pi, theta the dihedral angle outside the surface (pi flat, smaller in
//    a concave crease, so valleys are cheap);
//  - c_dist grows with d, the larger distance in pixels of the edge's projected ends from the
//    stroke's centreline: CentreFactor + (1 - CentreFactor) min(d / r, 1). The paper prints
//    (r - d) / r, which is 1 on the centreline and 0 at the border, the opposite of its own
//    text ("less cost for edges ... closer to the center of the stroke") and negative
//    outside the stroke; we follow the text and keep the factor gentle so that, within the
//    stroke's uncertainty, the seam terms decide;
//  - c_vis  = 1 if both ends were visible when the stroke was drawn, InvisibleFactor (0.5)
//    otherwise (software depth buffer, cwStrokeView.h);
//  - c_dot  = (1 + V.N) / 2, V the unit vector to the eye, N the edge's normal: 1 facing the
//    viewer, 0 facing away.
// c_ang and c_dot are floored at MinimumFactor so that no edge is free and lengths still
// count on the back side.
//
// Finding the cut (4.2): the caps C1, C2 are the visible vertices within r pixels of the
// stroke's first and last points. For every vertex s of the smaller cap (in parallel), one
// Dijkstra inside the stroke (visible vertices within r of the centreline) gives the least
// cost to every vertex t of the other cap, and one Dijkstra outside the stroke gives the
// least cost back; the pair (s, t) of least total is the closed contour. Deviation from the
// paper: the return path may not run inside the stroke (it leaves s and reaches t through
// vertices outside it). Otherwise, for short strokes whose caps touch, the least-cost
// "contour" is the constrained path walked back along itself, which cuts nothing. For the
// same reason only cap vertices with a neighbour outside the stroke can end the two halves.
//
// Speed (same result as the paper's k1 plain Dijkstras): one multi-source Dijkstra from C2
// gives every vertex's exact cost to the nearest vertex of C2 along return paths; it is the
// A* potential of the per-source return searches, which then follow the cheap way back
// instead of flooding the mesh, and with the constrained halves it bounds each source's best
// total from below, so sources are tried most promising first and the others are skipped or
// cut short once their bound exceeds the best total found by any thread. Pruning is strict
// (only totals above the best are dropped), so the result does not depend on thread timing.
//
// Over-draw (4.3): V1, V2 are the contour's visible vertices nearest the over-draw stroke's
// ends; one layered Dijkstra finds the least-cost path V1 -> C1 -> (within the stroke) -> C2
// -> V2, and it replaces the contour's arc between V1 and V2 that lies under the stroke (the
// arc with more of its vertices visible within 2r of the centreline; the shorter on a tie).
//
// Laser mode (Fig. 3, "screen-space lasso"): every surface under the stroke is cut, visible
// or not: edges between faces lying within r of the centreline on opposite sides of it.
#ifndef cwIntelligentScissors_h
#define cwIntelligentScissors_h

#include "cwScissorGraph.h"
#include "cwStroke.h"
#include "cwStrokeView.h"
#include "cwscissors_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// Parameters of the cut (section 4.1 names); every default is the paper's where it has one.
struct CWSCISSORS_EXPORT ScissorParameters
{
  double Alpha = 1.0; ///< exponent of c_ang (dihedral angle); [0, 10]
  double Beta = 1.0;  ///< exponent of c_dist (distance to the centreline); [0, 10]
  double Gamma = 1.0; ///< exponent of c_vis (visibility when drawn); [0, 10]
  double Delta = 1.0; ///< exponent of c_dot (facing); [0, 10]
  /// c_vis of an edge hidden when the stroke was drawn; (0, 1]; paper 0.5.
  double InvisibleFactor = 0.5;
  /// c_dist on the centreline (1 at the stroke's border and outside); (0, 1].
  double CentreFactor = 0.5;
  /// Floor of c_ang and c_dot; (0, 1].
  double MinimumFactor = 0.05;
  /// Points closer than this fraction of the bounding-box diagonal are merged; [0, 1e-2].
  double MergeTolerance = 1e-7;
  /// A vertex is visible when nothing lies more than this many mean edge lengths in front of
  /// it in the depth buffer; [0, 100].
  double DepthTolerance = 0.5;
  /// Worker threads for the per-cap-vertex searches; 0: one per hardware thread.
  int NumberOfThreads = 0;
};

/// Per-stroke measurements on the graph (exposed for tests and the studio's brush preview).
struct CWSCISSORS_EXPORT StrokeCosts
{
  std::vector<ProjectedPoint> Projected; ///< per vertex
  std::vector<unsigned char> Visible;    ///< per vertex
  std::vector<double> Distance;          ///< per vertex, pixels to the centreline (+inf far)
  std::vector<unsigned char> InStroke;   ///< per vertex: visible and Distance < r
  std::vector<double> EdgeCost;          ///< per edge, section 4.1
  std::vector<int> FirstCap, LastCap;    ///< C1, C2 (sorted vertex ids)
};

CWSCISSORS_EXPORT StrokeCosts ComputeStrokeCosts(
  const ScissorGraph& graph, const StrokeView& view, const ScissorParameters& parameters);

/// The parts of a cut mesh and the cut itself.
struct CWSCISSORS_EXPORT ScissorResult
{
  std::vector<int> TriangleParts; ///< per input triangle; -1 for a degenerate one
  int NumberOfParts = 0;
  std::vector<int> PartTriangles;
  std::vector<double> PartAreas;
  /// The cut as polylines of merged points: one closed loop (scissors) or the chains of a
  /// laser cut (closed ones with the first point not repeated).
  std::vector<std::vector<std::array<double, 3>>> Contours;
  std::vector<bool> ContourClosed;
  double Cost = 0; ///< total edge cost of the scissors contour
  /// The cut adds parts: more than the mesh's connected components before it. A part of
  /// several components can have NumberOfParts >= 2 from a cut that separates nothing.
  bool Separated = false;
  std::vector<std::string> Warnings;
};

/// Why a Split() result must not be applied to the part it was computed on; empty when it may
/// be (the studio's Accept and the CLI ask this one question).
CWSCISSORS_EXPORT std::string SplitRefusal(const ScissorResult& result);

/// A scissors session on one mesh: a first stroke proposes a cut, over-draw strokes refine it,
/// Split() applies it. The studio keeps one per tool use; the CLI and the filter run one.
class CWSCISSORS_EXPORT IntelligentScissors
{
public:
  /// Throws std::invalid_argument for an empty or invalid mesh.
  IntelligentScissors(const IndexedMesh& mesh, const ScissorParameters& parameters);

  /// The least-cost closed contour through the stroke (4.2); replaces any previous contour.
  /// Throws std::invalid_argument when a cap holds no visible vertex or no closed contour
  /// exists.
  void Cut(const Stroke& stroke);
  /// Splices the least-cost path through the over-draw stroke into the contour (4.3).
  /// Requires a contour (Cut first). Throws std::invalid_argument.
  void OverDraw(const Stroke& stroke);
  /// Adds a laser cut through everything under the stroke. Throws std::invalid_argument.
  void Laser(const Stroke& stroke);

  const ScissorGraph& GetGraph() const { return this->Graph; }
  /// The closed contour as merged vertex ids (first not repeated); empty before Cut.
  const std::vector<int>& GetContour() const { return this->Contour; }
  /// Total edge cost of the contour: each edge at its cost under the stroke that placed it.
  double GetContourCost() const { return this->ContourCost; }

  /// Parts along the contour and the laser cuts.
  ScissorResult Split() const;

private:
  ScissorParameters Parameters;
  ScissorGraph Graph;
  std::vector<int> Contour;
  double ContourCost = 0;
  /// Per edge: its cost under the stroke that put it on the contour (the first stroke, or the
  /// over-draw that spliced it in), so that ContourCost is the whole loop's after an over-draw.
  std::vector<double> ContourEdgeCost;
  void SumContourCost();
  std::vector<unsigned char> LaserCut; // per edge
};

/// One call: laser ? every stroke a laser cut : Cut(strokes[0]) then OverDraw(the rest).
CWSCISSORS_EXPORT ScissorResult ScissorCut(const IndexedMesh& mesh,
  const std::vector<Stroke>& strokes, const ScissorParameters& parameters, bool laser = false);

} // namespace cw

#endif
