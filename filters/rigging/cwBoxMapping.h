// Object-aligned box mapping (Li et al. 2007, section 5.1, "Object-aligned box cutting
// volumes"): the parameter axes u, v, w map to three orthogonal model-space axes, by default
// the principal axes of points sampled on the part's convex hull (PCA), optionally the model's
// own (canonical, e.g. anatomical RAS) axes, user-given axes, or the principal axes snapped to
// the nearest canonical ones. VTK-free.
#ifndef cwBoxMapping_h
#define cwBoxMapping_h

#include "cwrigging_export.h"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace cw
{

struct CWRIGGING_EXPORT BoxMappingParameters
{
  enum class AxesMode
  {
    Principal, ///< PCA of the samples (default)
    Canonical, ///< the model's x, y, z axes
    User       ///< UserAxes
  };
  /// Where the axes come from. Default Principal.
  AxesMode Mode = AxesMode::Principal;
  /// Axes for Mode == User, in order of importance; need not be unit or exactly orthogonal:
  /// they are orthonormalised in order (Gram-Schmidt) and the third is made right-handed.
  std::array<Eigen::Vector3d, 3> UserAxes{ { Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
    Eigen::Vector3d::UnitZ() } };
  /// With Principal: replace each principal axis by the canonical axis (with sign) closest to
  /// it. Default false.
  bool SnapToCanonical = false;
};

struct CWRIGGING_EXPORT BoxMapping
{
  bool Valid = false;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero(); ///< mean of the samples
  /// Columns are the axes u', v', w': orthonormal, right-handed; for Principal sorted by
  /// decreasing variance, each axis' sign chosen so its largest-magnitude component is
  /// positive (first two), the third = first x second.
  Eigen::Matrix3d Axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d ExtentMin = Eigen::Vector3d::Zero(); ///< of the extent points, in the frame
  Eigen::Vector3d ExtentMax = Eigen::Vector3d::Zero();
  Eigen::Vector3d Variances = Eigen::Vector3d::Zero(); ///< of the samples along each axis
};

/// Fits a box frame. samples: points for the mean and PCA (e.g. convex-hull surface samples,
/// >= 1); extentPoints: points the box must enclose (e.g. the hull's vertices; the samples
/// when empty). Returns Valid == false for no samples.
CWRIGGING_EXPORT BoxMapping FitBoxMapping(const std::vector<Eigen::Vector3d>& samples,
  const std::vector<Eigen::Vector3d>& extentPoints, const BoxMappingParameters& parameters = {});

/// As FitBoxMapping, with the principal axes from a given mean and covariance (e.g. the exact
/// SurfaceMoments of the hull) instead of from samples.
CWRIGGING_EXPORT BoxMapping FitBoxMappingFromMoments(const Eigen::Vector3d& mean,
  const Eigen::Matrix3d& covariance, const std::vector<Eigen::Vector3d>& extentPoints,
  const BoxMappingParameters& parameters = {});

/// Eigen-decomposition of a covariance: variances in decreasing order and unit axes as
/// columns, with the deterministic signs described for BoxMapping::Axes.
CWRIGGING_EXPORT void AxesOfCovariance(
  const Eigen::Matrix3d& covariance, Eigen::Vector3d& variances, Eigen::Matrix3d& axes);

/// PCA of points: eigenvalues (variances) in decreasing order and the matching unit
/// eigenvectors as columns, with the deterministic signs described for BoxMapping::Axes.
CWRIGGING_EXPORT void PrincipalAxes(const std::vector<Eigen::Vector3d>& points,
  Eigen::Vector3d& mean, Eigen::Vector3d& variances, Eigen::Matrix3d& axes);

} // namespace cw

#endif
