// The cut (Li et al. 2007, section 5.1: "Our system cuts the model by removing volumetric
// regions - cutting volumes - using CSG subtraction"): part minus cutting volume, with the
// cut surface capped so the part reads as solid (Fig. 13, 15). Exact path, for export and
// for the reference picture; VTK-free (CGAL corefinement).
//
// It works on real parts that are not closed (CAD exports, cracked anatomy surfaces):
//  1. the part and the (closed) volume are corefined (CGAL PMP::corefine, which needs no
//     closed input), so both are split along their intersection polyline with identical
//     vertices there;
//  2. a part face is kept when its centroid lies outside the volume (side_of_triangle_mesh:
//     the volume is closed, so this is exact);
//  3. a volume face becomes a cap face, reversed so it faces out of the remaining part (kept
//     as is for an inside-out part, w < 0, so caps follow the part's orientation), when
//     its centroid lies inside the part. "Inside" for a part that may be open is decided by
//     the generalized winding number (Jacobson et al. 2013) of the part's triangles, in their
//     input orientation: |w| > WindingThreshold. For a closed part w is exactly 1 inside and 0
//     outside, so this is the ordinary boolean difference; for an open part w degrades
//     gracefully (a cracked surface still has w near 1 inside), and a cap is never made far
//     outside the part, where w tends to 0. |w| accepts consistently inside-out parts.
// Output vertices closer than 1e-10 of the part's bounding diagonal are merged (corefinement
// leaves a part vertex on the volume's surface and the volume's vertex there equal only up to
// rounding), so for closed inputs the result is closed. The intersection polyline splits both
// surfaces into regions wholly on one side of the other, so part faces (and, for closed parts,
// volume faces) are classified once per region. Self-intersecting input is reported as an error,
// never a crash.
#ifndef cwCut_h
#define cwCut_h

#include "cwResourceLimits.h"
#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <functional>
#include <string>
#include <vector>

namespace cw
{

struct CWCUTTING_EXPORT CutParameters
{
  /// A volume face is a cap where |generalized winding number| of the part at its centroid
  /// exceeds this. Dimensionless; default 0.5; range (0, 1).
  double WindingThreshold = 0.5;
  /// Seconds the corefinement may run before the cut gives up (an error, "time limit");
  /// 0 (default) for no limit. Range [0, inf). Near-degenerate CAD input can take minutes.
  double TimeLimit = 0.0;
  /// Asked while corefining; true abandons the cut (an error, "aborted"). Optional.
  std::function<bool()> Abort;
  /// Polled before, during (from CGAL's corefinement visitor: filtering intersections,
  /// edge-face and coplanar intersections, triangulating faces, building the output) and after
  /// corefinement (while classifying faces); when set, CutPart throws cw::Cancelled("cut
  /// cancelled") within one visitor step. The input meshes are const and never touched. Null
  /// (default): cw::GlobalCancel() (the CLI's Ctrl-C).
  const CancelFlag* Cancel = nullptr;
  /// The interactive cut (cwInteractiveCut.h) classifies the volume faces its part does not
  /// cross together, by region of the volume's surface, where the volume says which of its
  /// triangles lie on which face (CuttingVolume::TriangleFaces). false: each face alone, the
  /// same caps at a higher cost (tests compare the two). Default true.
  bool ClassifyByRegion = true;
};

struct CWCUTTING_EXPORT CutResult
{
  bool Ok = false;
  std::string Error; ///< why not Ok
  TriangleMesh Mesh; ///< remaining part surface, then the cap faces
  /// One per triangle: 1 for cap (cut surface) faces, 0 for the part's own.
  std::vector<unsigned char> CutSurface;
  int NumberOfCapTriangles = 0;
};

/// part minus volume. volume must be closed and outward-oriented (a CuttingVolume); part may
/// be open. An empty part gives an empty, Ok result; a volume missing the part gives the part.
/// Throws cw::Cancelled when parameters.Cancel (or GlobalCancel()) is set, mid-cut included.
CWCUTTING_EXPORT CutResult CutPart(
  const TriangleMesh& part, const TriangleMesh& volume, const CutParameters& parameters = {});

/// Generalized winding number of the triangles at q (Jacobson et al. 2013): the signed solid
/// angle they subtend over 4 pi; 1 inside and 0 outside a closed, outward-oriented mesh.
CWCUTTING_EXPORT double GeneralizedWindingNumber(
  const TriangleMesh& mesh, const Eigen::Vector3d& q);

/// True when every edge is shared by exactly two triangles, traversed once in each direction.
CWCUTTING_EXPORT bool IsClosedAndOriented(const TriangleMesh& mesh);

} // namespace cw

#endif
