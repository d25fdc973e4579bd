// The random-copy alignment trial (issue 10; the paper's section 8.3 measures the same error,
// the angle of the residual rotation, on human-aligned pairs): a model against a copy of
// itself that is randomly turned (uniform on SO(3)), optionally mirrored, scaled, moved,
// re-tessellated (every triangle split in four at its edge midpoints) and noised. With a
// ClassMemberDeformation (issue 23) the copy is first deformed the way members of one class
// differ (anisotropic scale, a bend, a piece cut away), a stand-in for the paper's pairs of
// different models in a human's alignment; the truth is still the similarity. Used by the
// unit tests, tests/bench/bench_alignment.cxx and `cutaway eval-align [--deform]`. VTK-free.
#ifndef cwAlignmentEvaluation_h
#define cwAlignmentEvaluation_h

#include "cwalignment_export.h"

#include "cwOptimalAlignment.h"

#include <array>
#include <memory>
#include <random>
#include <vector>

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

/// How a class member differs from the model (applied about its centre, in its own frame).
struct CWALIGNMENT_EXPORT ClassMemberDeformation
{
  /// Scale factors uniform in [1 - a, 1 + a] along three random orthogonal axes. Default 0.33;
  /// [0, 0.9].
  double Anisotropy = 0.33;
  /// A parabolic bend: points move along a random direction d by k t^2 rho, t the distance along
  /// a random axis perpendicular to d in RMS radii rho, k uniform in [Bend / 2, Bend]. Default
  /// 0.15 (a deflection of 0.075-0.15 rho one radius out); [0, 1].
  double Bend = 0.15;
  /// Fraction of the surface area cut away: the triangles farthest along a random direction (a
  /// cap). Default 0.08; [0, 0.5].
  double CutAway = 0.08;
};

/// The model deformed as a class member (see ClassMemberDeformation); the cut leaves it open.
/// Throws std::invalid_argument for parameters out of range or a surface without area.
CWALIGNMENT_EXPORT SurfaceMesh DeformLikeClassMember(
  const SurfaceMesh& mesh, std::mt19937& rng, const ClassMemberDeformation& deformation = {});

/// How far a placement of the source is from the true one, whichever symmetry it picked: the
/// RMS of the distances (both ways: samples of each placed surface to the other) between the
/// source placed by `matrix` and by `truth`, in RMS radii of the truly placed source. 0 when
/// the two placements give the same surface (the same rotation, or one by a symmetry).
CWALIGNMENT_EXPORT double PlacementError(const SurfaceMesh& source,
  const std::array<double, 16>& matrix, const std::array<double, 16>& truth, int samples = 1000);

/// PlacementError for many placements of one source (its AABB tree and samples built once).
class CWALIGNMENT_EXPORT PlacementMeter
{
public:
  explicit PlacementMeter(const SurfaceMesh& source, int samples = 1000);
  ~PlacementMeter();
  double operator()(
    const std::array<double, 16>& matrix, const std::array<double, 16>& truth) const;

private:
  struct Tree;
  std::unique_ptr<Tree> Search;
  std::vector<std::array<double, 3>> Samples;
  double Radius = 1.0;
};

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
  /// PlacementError of each method's rotation (mirror included) placed with the true centre
  /// and scale, in RMS radii: the orientation's error whichever symmetry it picked (centre
  /// and scale are off by the deformation for every rotation alike).
  double SsdPlacement = 1.0, PcaPlacement = 1.0;
  /// PlacementError of the truth turned by 10 degrees (mean over x, y, z): a placement error
  /// at most this is "within 10 degrees up to a symmetry".
  double Placement10 = 0.0;
  /// The angle up to a symmetry: min(angle, 10 x placement / Placement10) (the placement error
  /// grows about linearly with small angles), degrees.
  double SsdSymmetricError = 180.0, PcaSymmetricError = 180.0;
};

/// One trial: the copy is deformed (when deformation is given), re-tessellated
/// (SubdivideMidpoints, when the mesh has at most subdivideBelow triangles), noised (noise
/// times the RMS radius), then moved by a random similarity (mirrored when asked); both
/// aligners place the original onto it.
CWALIGNMENT_EXPORT AlignmentTrial RunAlignmentTrial(const SurfaceMesh& mesh, std::mt19937& rng,
  bool mirror, const AlignmentParameters& parameters = {}, double noise = 0.005,
  std::size_t subdivideBelow = 200000, const ClassMemberDeformation* deformation = nullptr);

} // namespace cw

#endif
