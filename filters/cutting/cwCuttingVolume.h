// Cutting volumes (Li et al. 2007, section 5.1, "Cutaway representation"): a cut is an
// axis-aligned range in a part's parameter space; this maps it to a closed, outward-oriented
// polyhedral solid in model space that CutPart subtracts from the part.
//
// Parameters are normalized to [0, 1] over the mapping's maximum extents:
//  - box: u, v, w along the frame's axes from extent_min to extent_max ("Object-aligned box
//    cutting volumes");
//  - tubes: u along the axis by arc length from its first to its last point, v the angle as
//    a fraction of a full turn from the frame's normal (towards the binormal), w the radius as
//    a fraction of the largest radius ("Tubular cutting volumes"). A transverse cut is a u
//    range: rectangles in the normal planes at uniformly spaced points of the axis, large
//    enough to enclose the cross-section, connected and capped. A wedge is a (u, v, w) box: a
//    planar wedge (annular sector when w0 > 0) extruded along the axis.
// A range that reaches a maximum extent (0 or 1) is pushed past it by a margin, so a cut at
// the extent goes cleanly through the part instead of leaving faces coplanar with its ends.
// VTK-free.
#ifndef cwCuttingVolume_h
#define cwCuttingVolume_h

#include "cwRig.h"
#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <array>
#include <vector>

namespace cw
{

/// An axis-aligned box in a mapping's normalized parameter space. Each range in [0, 1],
/// lower <= upper. Defaults: the whole space.
struct CWCUTTING_EXPORT ParameterRange
{
  double U0 = 0.0, U1 = 1.0;
  double V0 = 0.0, V1 = 1.0;
  double W0 = 0.0, W1 = 1.0;
};

/// A convex piece of a cutting volume: the intersection of half-spaces n . x <= d, each plane
/// stored as (n, d) with n a unit vector pointing out of the piece. Boundary[k] is 1 where
/// plane k's face lies on the volume's boundary (a cap can form there) and 0 where it is
/// shared with a neighbouring piece (a tube's inner section planes); 2 on a wedge's radial
/// sides (the planes at angles v0 and v1, one face per slab), which the bevel turns too
/// (cwBevel.h). Any non-zero value is a boundary face.
struct CWCUTTING_EXPORT ConvexCell
{
  std::vector<Eigen::Vector4d> Planes;
  std::vector<unsigned char> Boundary;
};

/// How a tube cut's volume was extruded, kept so that the bevel (cwBevel.h) can build the
/// bevelled volume directly: the same polygon through the same sections, some faces turned.
/// Empty for volumes that are not extrusions (boxes, windows).
struct CWCUTTING_EXPORT ExtrusionProfile
{
  struct Frame
  {
    Eigen::Vector3d Point, Tangent, Normal, Binormal; ///< Tangent = Normal x Binormal
  };
  /// Polygon edge kinds (the edge from vertex e to vertex e + 1).
  enum EdgeKind : unsigned char
  {
    Side = 1,     ///< a side left as it is by the bevel (a transverse rectangle, outer arc)
    Radial = 2,   ///< a wedge's radial side (angle v0 or v1): planar, turned
    InnerArc = 3, ///< an annular wedge's inner radius face (w0 > 0): turned
    OuterArc = 4  ///< a wedge's outer radius face inside the part (w1 < 1): turned
  };
  std::vector<Frame> Sections;
  std::vector<Eigen::Vector2d> Polygon; ///< counter-clockwise in (Normal, Binormal)
  std::vector<std::array<int, 3>> CapTriangles;
  std::vector<std::vector<int>> Pieces; ///< convex pieces, counter-clockwise vertex indices
  std::vector<unsigned char> Edges;     ///< EdgeKind per polygon edge
  bool Empty() const { return this->Sections.size() < 2 || this->Polygon.size() < 3; }
};

/// How a window cut's volume was sewn (cwWindowCut.h), kept so that the bevel (cwBevel.h) can
/// build the bevelled volume directly: Mesh.Points[i] and Mesh.Points[Points + i] (i < Points)
/// are one point of the region R offset to either side of the shell; Rim lists R's boundary
/// points (indices < Points) in order around it, its quads the volume's side faces. Empty for
/// volumes that are not windows.
struct CWCUTTING_EXPORT WindowSheets
{
  int Points = 0;
  std::vector<int> Rim;
  bool Empty() const { return this->Points <= 0 || this->Rim.size() < 3; }
};

/// A closed, outward-oriented triangle mesh in model space (section 5.1: "polyhedral solids"),
/// and the same solid as a union of convex cells, which the interactive cut clips against
/// (cwInteractiveCut.h). The cells' faces coincide with the mesh's where those are planar
/// (box faces, section planes, a straight axis' wedge sides); a quad between two sections of a
/// bent axis, triangulated in the mesh, is the plane through its corners' centroid with their
/// Newell normal in the cell. Those faces lie outside the part by construction
/// (RectangleScale, OuterRadiusScale), so the two agree where the part is cut.
struct CWCUTTING_EXPORT CuttingVolume
{
  TriangleMesh Mesh;
  std::vector<ConvexCell> Cells;
  /// Transverse and wedge cuts: the extrusion (Mesh and Cells are ExtrudeProfile of it).
  ExtrusionProfile Profile;
  /// Window cuts: the two sheets and the rim between them.
  WindowSheets Sheets;
  /// Per triangle of Mesh, the face it lies on: (cell, plane) into Cells, or (-1, -1); empty
  /// when not known. With it the interactive cut sees the volume as one closed solid: cell
  /// faces that the part does not cross and that meet along Mesh's edges are one region of
  /// the solid's surface, classified once (window volumes: a prism per triangle of R, whose
  /// two sheets were otherwise classified face by face).
  std::vector<std::array<int, 2>> TriangleFaces;
  bool IsValid() const { return !this->Mesh.Triangles.empty(); }
};

/// The volume of a profile with its polygon's vertices at points (section-major: section i,
/// vertex j at i * polygon size + j; each section's points on a plane, the section plane or
/// the end planes given) instead of in the sections' frames. endPlanes (outward (n, d), or
/// null for the section planes) bound the first and last cells. Cells' side faces are the
/// planes through their quads' corners (Newell normal), as for a bent axis; Profile is kept.
CWCUTTING_EXPORT CuttingVolume ExtrudeProfile(const ExtrusionProfile& profile,
  const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4d* firstEnd = nullptr,
  const Eigen::Vector4d* lastEnd = nullptr);

/// The polygon's vertices in the sections' frames (section-major, as ExtrudeProfile takes).
CWCUTTING_EXPORT std::vector<Eigen::Vector3d> ProfilePoints(const ExtrusionProfile& profile);

/// The convex cell of a closed mesh that is convex (its faces' planes, all on the boundary);
/// empty (no planes) when the mesh is not convex within tolerance (fraction of its diagonal).
CWCUTTING_EXPORT ConvexCell ConvexCellOfMesh(const TriangleMesh& mesh, double tolerance = 1e-9);

struct CWCUTTING_EXPORT BoxCutParameters
{
  /// How far a range reaching 0 or 1 is pushed past the extent, as a fraction of that axis'
  /// extent length. Default 0.01; range [0, 1].
  double EndMargin = 0.01;
};

struct CWCUTTING_EXPORT TubeCutParameters
{
  /// Sections (rectangles or wedges) placed uniformly by arc length over the u range, at
  /// least 2. Default 32; range [2, 4096].
  int Sections = 32;
  /// Largest radius of the tube (model units), the w = 1 extent; 0 (default) takes the
  /// largest of the axis' Radii. Range [0, inf).
  double Radius = 0.0;
  /// Transverse cuts: half the side of the rectangle, as a multiple of the largest radius,
  /// so that it encloses the cross-section. Default 1.5; range [1, 100].
  double RectangleScale = 1.5;
  /// Wedges: the outer radius when w1 = 1, as a multiple of the largest radius, so that the
  /// wedge cuts clean through the surface. Default 1.5; range [1, 100].
  double OuterRadiusScale = 1.5;
  /// Wedges: segments of the arc for a full turn. Default 128; range [8, 4096].
  int SegmentsPerTurn = 128;
  /// How far a u range reaching 0 or 1 is extended along the end tangent, as a fraction of
  /// the curve length. Default 0.05; range [0, 1].
  double EndMargin = 0.05;
};

/// The box (u, v, w) range of a box frame as an oriented box (12 triangles). Invalid for an
/// empty range or a degenerate frame.
CWCUTTING_EXPORT CuttingVolume BoxCuttingVolume(
  const RigBoxFrame& frame, const ParameterRange& range, const BoxCutParameters& parameters = {});

/// Transverse cut of a long tube over [range.U0, range.U1] (v and w ignored: their maximum
/// extents). Invalid for fewer than 2 axis points, an empty u range or no radius.
CWCUTTING_EXPORT CuttingVolume TransverseTubeCuttingVolume(
  const RigTubeAxis& axis, const ParameterRange& range, const TubeCutParameters& parameters = {});

/// Wedge cut of a tube: (u, v, w) range; v1 - v0 = 1 with w0 = 0 gives a round transverse
/// cut. Invalid as TransverseTubeCuttingVolume, or for w1 <= w0, or a full turn with w0 > 0
/// (a ring is not a wedge).
CWCUTTING_EXPORT CuttingVolume WedgeCuttingVolume(
  const RigTubeAxis& axis, const ParameterRange& range, const TubeCutParameters& parameters = {});

/// The frame of a tube axis at fraction f in [0, 1] of its segment (points segment and
/// segment + 1): the point and tangent interpolated linearly (the tangent normalized), the
/// normal rotated about that tangent from the first point's normal toward the second's by f
/// times the signed angle between them, each first carried onto the tangent by the smallest
/// rotation (parallel transport). Linear interpolation of the normals themselves passes near
/// zero between nearly opposite normals (a Frenet frame flipping at an inflection) and swings
/// the frame by up to 90 degrees within a tiny f; this turns it at a constant rate and never
/// through zero. Binormal = Tangent x Normal. Tangents, Normals and Points must have at least
/// segment + 2 entries.
CWCUTTING_EXPORT ExtrusionProfile::Frame InterpolateAxisFrame(
  const RigTubeAxis& axis, size_t segment, double f);

/// A short tube's axis as a two-point tube axis (frames from the direction; Radii = radius),
/// so its cuts are the long-tube cuts.
CWCUTTING_EXPORT RigTubeAxis TubeAxisOfCylinder(const RigCylinderAxis& cylinder);

/// Signed enclosed volume (divergence theorem); positive for outward-oriented closed meshes.
CWCUTTING_EXPORT double SignedVolume(const TriangleMesh& mesh);

} // namespace cw

#endif
