// Least-squares cylinder fit for short, radially symmetric tubes (Li et al. 2007, section
// 5.1: "the system samples the convex hull of the part and then computes the cylinder that
// best fits (in a least-squares sense) the resulting point cloud").
//
// Hull samples on the caps of a cylinder are not at the radius, so a fit to all samples is
// biased: only "side" samples, whose hull-facet normal is nearly perpendicular to the current
// axis, take part, and the selection is refined with the axis. Initial axes: the three
// principal axes of the samples and the odd-one-out eigenvector of the normal tensor
// sum(n n^T) (for a cylinder the two radial eigenvalues are equal, the axial one differs);
// each is refined by Levenberg-Marquardt over (axis direction, axis point, radius) and the
// best relative residual wins, among candidates whose side samples surround the axis (a
// gently curved face is fitted well by a cylinder of huge radius whose axis lies far outside
// the part). VTK-free.
#ifndef cwCylinderFit_h
#define cwCylinderFit_h

#include "cwRiggingMesh.h"
#include "cwrigging_export.h"

#include <Eigen/Core>

#include <vector>

namespace cw
{

struct CWRIGGING_EXPORT CylinderFitParameters
{
  /// Levenberg-Marquardt iterations per refit. Default 50; range [1, 1000].
  int MaximumIterations = 50;
  /// Rounds of (select side samples, refit). Default 4; range [1, 20].
  int Refits = 4;
  /// A sample is a side sample when its normal is within this angle of perpendicular to the
  /// axis. Unit degrees; default 30; range [1, 90] (90 uses every sample).
  double SideAngle = 30.0;
};

struct CWRIGGING_EXPORT CylinderFit
{
  bool Valid = false;
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();     ///< centre of the base (lowest end)
  Eigen::Vector3d Direction = Eigen::Vector3d::UnitZ(); ///< unit; largest component positive
  double Radius = 0.0;
  double Length = 0.0; ///< extent of the extent points along the axis
  /// RMS of (distance to axis - radius) over the side samples, divided by the radius.
  double RelativeResidual = 1.0;
  double SideFraction = 0.0; ///< fraction of samples used as side samples
  /// Fraction of 16 equal angular sectors around the axis that hold side samples: ~1 for a
  /// cylinder, small for a huge-radius "cylinder" fitted to a gently curved face (whose
  /// radius-relative residual is small too, misleadingly).
  double AngularCoverage = 0.0;
  int Iterations = 0; ///< LM iterations of the winning candidate
};

/// Fits a cylinder to samples (normals optional: empty = every sample is a side sample).
/// extentPoints (e.g. hull vertices; the samples when empty) give the length. Invalid for
/// fewer than 6 samples.
CWRIGGING_EXPORT CylinderFit FitCylinder(const SurfaceSamples& samples,
  const std::vector<Eigen::Vector3d>& extentPoints, const CylinderFitParameters& parameters = {});

} // namespace cw

#endif
