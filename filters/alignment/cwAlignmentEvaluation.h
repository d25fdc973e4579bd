// The random-copy alignment trial (issue 10; the paper's section 8.3 measures the same error,
// the angle of the residual rotation, on human-aligned pairs): a model against a copy of
// itself that is randomly turned (uniform on SO(3)), optionally mirrored, scaled, moved,
// re-tessellated (every triangle split in four at its edge midpoints) and noised. Used by
// the unit tests, tests/bench/bench_alignment.cxx and `cutaway eval-align`. VTK-free.
#ifndef cwAlignmentEvaluation_h
#define cwAlignmentEvaluation_h

#include "cwalignment_export.h"

#include "cwOptimalAlignment.h"

#include <array>
#include <random>

namespace cw
{

/// p -> Scale * Q p + Translation, Q = Rotation (proper) times diag(-1, 1, 1) when Mirror.
struct CWALIGNMENT_EXPORT Similarity
{
  std::array<double, 9> Rotation{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  double Scale = 1.0;
  std::array<double, 3> Translation{ { 0, 0, 0 } };
  bool Mirror = false;

  std::array<double, 9> Orthonormal() const;
  std::array<double, 16> Matrix() const;
};

/// A uniformly random rotation, scale in [0.5, 2], translation in [-extent, extent]^3.
CWALIGNMENT_EXPORT Similarity RandomSimilarity(std::mt19937& rng, bool mirror, double extent = 5.0);

/// Every triangle split into four at its edge midpoints (shared midpoints merged).
CWALIGNMENT_EXPORT SurfaceMesh SubdivideMidpoints(const SurfaceMesh& mesh);

/// Every point moved by isotropic Gaussian noise of standard deviation sigma.
CWALIGNMENT_EXPORT SurfaceMesh AddNoise(SurfaceMesh mesh, std::mt19937& rng, double sigma);

/// RMS distance of the surface (area-weighted) from its centre of mass.
CWALIGNMENT_EXPORT double RmsRadius(const SurfaceMesh& mesh);

struct CWALIGNMENT_EXPORT AlignmentTrial
{
  Similarity Truth;
  AlignmentResult Ssd, Pca;
  double SsdError = 180.0; ///< degrees (RotationErrorDegrees against the truth)
  double PcaError = 180.0;
  double TruthDistance = 0.0; ///< SSD distance at the true transform
  /// SSD distance of the truth turned by 5 (10) degrees about the target's centre, averaged
  /// over the x, y and z axes: a placement that fits at least this well is as good as one
  /// within 5 (10) degrees, whichever symmetry of the model it picked.
  double Distance5 = 0.0, Distance10 = 0.0;
  double SsdSeconds = 0.0, PcaSeconds = 0.0;
};

/// One trial: the copy is re-tessellated (SubdivideMidpoints, when the mesh has at most
/// subdivideBelow triangles), noised (noise times the RMS radius), then moved by a random
/// similarity (mirrored when asked); both aligners place the original onto it.
CWALIGNMENT_EXPORT AlignmentTrial RunAlignmentTrial(const SurfaceMesh& mesh, std::mt19937& rng,
  bool mirror, const AlignmentParameters& parameters = {}, double noise = 0.005,
  std::size_t subdivideBelow = 200000);

} // namespace cw

#endif
