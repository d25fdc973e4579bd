// Optimal alignment of two surfaces (Funkhouser et al. 2004, section 6.1, Fig. 2e), and the
// PCA baseline it is compared with in section 8.3. VTK-free kernel; the VTK adaptor is
// vtkCwOptimalAligner.
//
// The transform minimizing the sum of squared distances between the surfaces (both ways):
//  - translation: the source's area-weighted centre of mass onto the target's;
//  - scale: isotropic, the source's mean variance (RMS distance from the centre) onto the
//    target's (Horn 1987);
//  - rotation and mirror: globally, without an initial guess. Both surfaces are rasterized
//    (R) with their squared distance transforms (E) on 64^3 grids by filters/shape_search, and
//    d(g) = <R_A o g^-1, E_B> + <E_A o g^-1, R_B>, the SSD distance of section 5 with the
//    source turned by g, is computed for every g on a (2B)^3 grid of SO(3) at once by the
//    SO(3) correlation of cwSo3Correlation.h (O(B^4)); the reflected source is correlated as
//    well. The best local minima of both are then refined on the exact voxel form of d (the
//    voxel-space ICP the paper describes: trilinear E, pattern search over rotations) to
//    sub-degree steps, and the lowest wins; a surface ICP (rotation and translation, scale
//    kept) finishes it when it lowers the SSD distance.
//
// PCA baseline (section 8.3, after Elad et al. 2001): the principal axes of both surfaces,
// each axis directed to its "heavier" side (positive third moment of the area along it), and
// the rotation (or reflection: the frames may differ in handedness) that maps one frame onto
// the other.
#ifndef cwOptimalAlignment_h
#define cwOptimalAlignment_h

#include "cwalignment_export.h"

#include "cwSsdDescriptor.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace cw
{
class CancelFlag; // cwResourceLimits.h

struct CWALIGNMENT_EXPORT AlignmentParameters
{
  /// Voxels per side of the SSD grids. Default 64 (section 7.2); even, 16..256.
  int GridSize = 64;
  /// SO(3) bandwidth B: harmonics of degree < B, a (2B)^3 rotation grid (360 / 2B degrees in
  /// the two z angles). Default 16; 4..32 (the Wigner-d tables, cached per bandwidth, take
  /// 22 MB at 32 and grow as B^4).
  int Bandwidth = 16;
  /// Consider reflected sources (mirror). Default true.
  bool AllowMirror = true;
  /// Local minima of the correlation refined (the lowest after refinement wins). Default 6;
  /// 1..64.
  int Candidates = 6;
  /// Smallest step of the voxel refinement, degrees. Default 0.05; (0, 10].
  double RefineTolerance = 0.05;
  /// Finish with symmetric point-to-plane ICP on the surfaces (cwSurfaceIcp.h), kept only
  /// when it lowers the SSD distance. Default true.
  bool Icp = true;
  /// Surface samples per side for ICP. Default 4000; >= 100.
  int IcpSamples = 4000;
  /// Then fit an affine map by ICP (stretch within IcpParameters::MaxAnisotropy) and take the
  /// rotation of its polar decomposition, with Horn's scale: the source may be a stretched
  /// member of the target's class, whose best rigid fit is turned to make up for the stretch.
  /// Kept when the affine fit's SSD distance is at most the rigid one's. Default true.
  bool Anisotropic = true;
  /// Anisotropic: each principal stretch of the affine fit within [s / x, s x] of their mean.
  /// Default 1.6; [1, 4].
  double MaxAnisotropy = 1.6;
  /// Candidates taken through the surface ICP after the fine voxel refinement (the lowest SSD
  /// distance after ICP wins). Default 1 (the lowest voxel distance); 1..8.
  int Finish = 1;
  /// Polled between the stages (grids, each harmonic expansion, each correlation), per step
  /// of the voxel refinement (a batch of 6 rotations) and per ICP iteration: ~1 ms apart at
  /// the defaults. When set, AlignOptimal throws cw::Cancelled("align cancelled"). Null
  /// (default): cw::GlobalCancel() (the CLI's Ctrl-C).
  const CancelFlag* Cancel = nullptr;
  /// Told what the alignment does (rasterizing each surface, the harmonic expansions, the
  /// correlations, each candidate's refinement, the surface ICP) with a rough fraction of the
  /// whole in [0, 1] (fixed shares of the stages, rising, 1 at the end), on the calling thread
  /// (the CLI's progress line). Empty (default): nothing is told.
  std::function<void(const std::string& step, double fraction)> Progress;
};

/// p_target = Scale * Rotation * p_source + Translation; Matrix is the same as a row-major
/// 4 x 4. Rotation is orthonormal, with determinant -1 exactly when Mirror.
struct CWALIGNMENT_EXPORT AlignmentResult
{
  std::array<double, 16> Matrix{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
  std::array<double, 9> Rotation{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  std::array<double, 3> Translation{ { 0, 0, 0 } };
  double Scale = 1.0;
  bool Mirror = false;
  /// The SSD distance d(A, B) of section 5 at the result: the moved source rasterized in the
  /// target's grid, unit-norm R and E, <R_A, E_B> + <E_A, R_B> (0 for a perfect match).
  double Distance = 0.0;
  /// The correlation minimum before refinement (band-limited estimate of the same distance).
  double CorrelationDistance = 0.0;
  /// The affine fit whose rotation was taken (row-major 4 x 4); Matrix when none was.
  std::array<double, 16> AffineMatrix{ { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
};

/// The optimal alignment of section 6.1. Throws std::invalid_argument for a surface without
/// area or bad parameters.
CWALIGNMENT_EXPORT AlignmentResult AlignOptimal(
  const SurfaceMesh& source, const SurfaceMesh& target, const AlignmentParameters& parameters = {});

/// The count best distinct placements (issue 23: a symmetric target has several equally good
/// ones): AlignOptimal's steps for up to 3 count + 3 of at least 4 count correlation minima,
/// ordered by SSD distance, each kept when the source it places lies at least `distinct` RMS
/// radii (PlacementError, cwAlignmentEvaluation.h) from every placement kept before it, so
/// that rotations putting a symmetric source on the same surface count once. AlignOptimal's
/// two best candidates are among those finished for count <= 4, so the first then fits at
/// least as well as its answer. Fewer when fewer are distinct.
/// count in 1..16; distinct default 0.05 (about 10 degrees on a compact part). Throws
/// std::invalid_argument as AlignOptimal does.
CWALIGNMENT_EXPORT std::vector<AlignmentResult> AlignAlternatives(const SurfaceMesh& source,
  const SurfaceMesh& target, int count, const AlignmentParameters& parameters = {},
  double distinct = 0.05);

/// The PCA baseline with heaviest-side axis flips (section 8.3). Distance is measured as in
/// AlignOptimal, so the two can be compared.
CWALIGNMENT_EXPORT AlignmentResult AlignPca(
  const SurfaceMesh& source, const SurfaceMesh& target, const AlignmentParameters& parameters = {});

/// The SSD distance (as AlignmentResult::Distance) of the source moved by the row-major 4 x 4
/// matrix onto the target.
CWALIGNMENT_EXPORT double SsdDistanceAtMatrix(const SurfaceMesh& source, const SurfaceMesh& target,
  const std::array<double, 16>& matrix, const AlignmentParameters& parameters = {});

/// Angle in degrees of the rotation taking the orthonormal matrix a to b (a^T b); 180 when
/// their determinants differ (one mirrors, the other does not).
CWALIGNMENT_EXPORT double RotationErrorDegrees(
  const std::array<double, 9>& a, const std::array<double, 9>& b);

/// The closed surface of a box (12 outward triangles): centre, edge lengths along its axes,
/// axes as the rows of an orthonormal matrix. A target for "align to an inserted box"
/// (section 3, Fig. 2b, e); several boxes make one target when their surfaces are appended.
CWALIGNMENT_EXPORT SurfaceMesh BoxSurface(const std::array<double, 3>& centre,
  const std::array<double, 3>& size,
  const std::array<double, 9>& axes = { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } });

/// A copy of the surface with every point mapped by the row-major 4 x 4 matrix (triangles
/// reversed when it mirrors, so normals stay outward).
CWALIGNMENT_EXPORT SurfaceMesh TransformSurface(
  const SurfaceMesh& mesh, const std::array<double, 16>& matrix);

} // namespace cw

#endif
