// The interactive cut (Li et al. 2007, sections 5.1 and 7.1: cuts are dragged, so each
// change of a cut's range re-cuts the part): part minus cutting volume with caps, fast enough
// to follow the mouse, giving the picture of the exact path (cwCut.h) up to tessellation.
//
// The cutting volume is a union of convex cells (CuttingVolume::Cells: one for a box, one per
// section slab of a transverse tube, one per slab and convex piece of a wedge). Then:
//  1. part triangles are clipped directly: a triangle (found through a bounding-volume
//     hierarchy over the part) minus one convex cell is the pieces of it outside each plane
//     in turn (Sutherland-Hodgman), cell after cell; untouched triangles are copied;
//  2. caps: on each face of a cell that lies on the volume's boundary, the part's
//     cross-section segments in that plane, clipped to the face, and the face's outline are
//     the constraints of a constrained Delaunay triangulation (CGAL, intersecting constraints
//     allowed: CAD seams cross); a triangle of it is a cap where the part's generalized winding
//     number at its centroid has |w| > WindingThreshold, as in the exact path. w comes from the
//     fast winding-number hierarchy (Barill et al. 2018, cwFastWindingNumber.h), built once
//     per part, one value per triangle (a region between constraints can pass from inside to
//     outside through a hole of an open part).
// Caps face out of the remaining solid (into the cut), reversed for an inside-out part, as in
// the exact path. Where two cells overlap (sections of a sharply bent axis) a boundary face
// inside the neighbouring cell is not removed; cells' side faces lie outside the part by
// construction, so this shows only where an axis bends more sharply than the cut's rectangle
// is wide. VTK-free.
#ifndef cwInteractiveCut_h
#define cwInteractiveCut_h

#include "cwCut.h"
#include "cwCuttingVolume.h"
#include "cwFastWindingNumber.h"
#include "cwcutting_export.h"

#include <memory>

namespace cw
{

/// A part prepared for repeated cuts (the hierarchy is built once).
class CWCUTTING_EXPORT InteractiveCutter
{
public:
  explicit InteractiveCutter(const TriangleMesh& part);

  /// part minus volume (volume.Cells must be set: the cutting-volume kernels set them; see
  /// ConvexCellOfMesh for another convex mesh). Not Ok for a volume without cells.
  CutResult Cut(const CuttingVolume& volume, const CutParameters& parameters = {}) const;

  const FastWindingNumber& Winding() const { return this->Hierarchy; }
  /// The part has no boundary (every edge used as often in one direction as in the other):
  /// its winding number is constant between crossings of its surface, so a region of the
  /// volume's surface that the part does not cross is classified by three samples.
  bool IsClosed() const { return this->Closed; }
  /// A bound on the gradient of the part's winding number over the box [lo, hi] (from its
  /// boundary edges' lengths and distances to the box; infinite when one touches it, zero for
  /// a closed part): on an open part, where a region is far from the part's holes and cracks,
  /// neighbouring faces or triangles are classified together.
  double WindingGradientBound(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;
  /// The part's winding number at p, remembered (by p's exact coordinates, up to 2^20 points,
  /// thread-safe) for the next cuts: a drag re-cuts a window volume that is the same away from
  /// its rim, and the faces of its sheets are classified at the same points again (most of a
  /// re-cut's time on an open atlas part went to those queries). Copies of the cutter share it.
  double RememberedWinding(const Eigen::Vector3d& p) const;

private:
  struct Memory;
  struct BoundaryEdge
  {
    Eigen::Vector3d A, B;
    double Weight = 0.0; ///< |uses| * length
  };
  FastWindingNumber Hierarchy;
  std::vector<BoundaryEdge> Boundary;
  bool Closed = false;
  double Tolerance = 0.0;
  std::shared_ptr<Memory> Remembered;
};

/// The face of a convex cell on its plane k, counter-clockwise about the plane's normal:
/// a square of half-side size about center's projection, clipped by the other planes. Empty
/// when the face is empty (size must exceed the cell's extent).
CWCUTTING_EXPORT std::vector<Eigen::Vector3d> ConvexCellFace(
  const ConvexCell& cell, size_t k, const Eigen::Vector3d& center, double size);

/// One-shot form of InteractiveCutter(part).Cut(volume, parameters).
CWCUTTING_EXPORT CutResult CutPartInteractive(
  const TriangleMesh& part, const CuttingVolume& volume, const CutParameters& parameters = {});

} // namespace cw

#endif
