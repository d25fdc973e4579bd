// Rigging one part (Li et al. 2007, section 6, first stage: "each structure is instrumented
// with the appropriate mapping", using the automatic techniques of section 5.1): merge
// coincident points, take the convex hull and sample it, measure the shape, type the part
// (or take the user's type) and build its mapping (box frame, skeletal curve or cylinder).
// VTK-free; cwRigModel applies it to every part of a Model.
#ifndef cwPartRigging_h
#define cwPartRigging_h

#include "cwBoxMapping.h"
#include "cwCylinderFit.h"
#include "cwPartTyping.h"
#include "cwRig.h"
#include "cwRiggingMesh.h"
#include "cwSkeletalCurve.h"
#include "cwrigging_export.h"

#include <cstdint>

namespace cw
{

struct CWRIGGING_EXPORT PartRiggingParameters
{
  /// Points sampled on the convex hull (the box PCA integrates the hull exactly instead, see
  /// SurfaceMoments). Default 1024; range [16, 1e6].
  int NumberOfSamples = 1024;
  /// How many of those samples the cylinder fit uses (the first ones: an unbiased subset).
  /// Default 1024; range [16, NumberOfSamples].
  int NumberOfFitSamples = 1024;
  /// Seed of the sampler (results are deterministic for a seed). Default 1.
  std::uint32_t Seed = 1;
  /// Merge distance relative to the bounding-box diagonal. Default 1e-7; range [0, 1e-2].
  double MergeTolerance = 1e-7;
  SkeletalCurveParameters Curve;
  CylinderFitParameters Cylinder;
  BoxMappingParameters Box;
  PartTypingParameters Typing;
};

struct CWRIGGING_EXPORT PartRigging
{
  PartType Type = PartType::Box;
  double Confidence = 0.0;
  bool Auto = true;
  PartTyping Typing; ///< the automatic typing, also when the user chose the type
  ShapeMeasures Measures;
  BoxMapping Box;
  SkeletalCurve Curve;
  CylinderFit Cylinder;
};

/// Rigs one part. userType (optional) overrides the automatic type. When the mapping of the
/// chosen type cannot be built (a skeletal curve of one point, a degenerate cylinder) the
/// part falls back to box. Returns Box.Valid == false for a mesh without points.
CWRIGGING_EXPORT PartRigging ComputePartRigging(const TriangleMesh& mesh,
  const PartRiggingParameters& parameters = {}, const PartType* userType = nullptr);

/// Box faces (issue 24, "box vs tube by cross-section"): the fraction of a mesh's surface area
/// whose normal lies within toleranceDegrees of one of the six directions of an orthogonal
/// frame, for the frame that maximizes it among those built from each candidate axis (the
/// columns of candidateAxes and the eigenvectors of the area-weighted normal tensor), each
/// completed by the two perpendicular directions the side normals cluster round (the angle of
/// their fourth harmonic). 1 for a cuboid of any aspect ratio (flat faces at right angles:
/// every section along any axis a rectangle), about 0.3 for a cylinder of length 4
/// diameters (caps and slivers of the side), 0.05 for a sphere; a curved sheet or tube is low.
/// Triangle orientation does not matter. 0 for a mesh without area.
CWRIGGING_EXPORT double BoxFaceFraction(const TriangleMesh& mesh,
  const Eigen::Matrix3d& candidateAxes = Eigen::Matrix3d::Identity(),
  double toleranceDegrees = 10.0);

/// The rig-file record of a rigged part.
CWRIGGING_EXPORT RigPart ToRigPart(const std::string& name, const PartRigging& rigging);

} // namespace cw

#endif
