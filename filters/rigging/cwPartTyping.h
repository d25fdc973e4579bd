// Automatic part typing: box, long_tube, short_tube or shell from shape measures. Beyond Li
// et al. 2007 (section 6 types every part by hand; section 9 names automatic typing as future
// work). The measures come from the same computations the mappings need (hull PCA, the
// skeletal curve, the cylinder fit), so typing costs nothing extra.
//
// The decision is a soft tree: each test is a logistic step of a measure, taken in order,
// each branch getting the probability left by the ones before, so the four sum to 1:
//   1. solid of revolution = good cylinder fit of the hull (residual < ~6%, side samples all
//      round the axis) and the part fills its hull (solidity > ~0.6): long_tube if its
//      length / diameter > ~2.5 (rods, bolts), else short_tube (pistons, disks, washers);
//   2. rectangular = most of the surface (BoxFaces > ~0.85) faces one of six orthogonal
//      directions: flat faces at right angles, every section along the long axis a rectangle
//      (bars, plates, blocks of CAD models): box, whatever its aspect ratio (issue 24);
//   3. thin = mean cross-section radius / thickness > ~2.5: a band (long_tube: hull
//      elongation > ~1.7 or slenderness > ~6; flat tendons and ligaments) or else a shell
//      (cartilage, sheets);
//   4. ring = skeletal curve closure > ~0.3, planar, and a stubby tube (slenderness < ~15):
//      a thick C or O (menisci, gaskets), radially symmetric about its centre: short_tube;
//      a thin wire bent round (a vessel wrapping a bone) stays a long tube;
//   5. long_tube when slender (geodesic extent / cross-section diameter > ~2.4), else box.
// confidence = the probability of the chosen type, in [0.25, 1].
// The thresholds were set on the synthetic shapes of tests/unit/test_rigging.cxx and the SPL
// knee atlas (tests/unit/test_rigging_shared.cxx), so the knee agreement is a training
// figure, not a validation.
#ifndef cwPartTyping_h
#define cwPartTyping_h

#include "cwRig.h"
#include "cwrigging_export.h"

#include <array>
#include <string>

namespace cw
{

/// Measures of one part's shape (dimensionless unless stated).
struct CWRIGGING_EXPORT ShapeMeasures
{
  double Area = 0.0;      ///< surface area (model units^2)
  double Volume = 0.0;    ///< enclosed volume, open boundaries capped (model units^3)
  double Thickness = 0.0; ///< 2 volume / (area + cap area): the radius of a tube, the
                          ///< thickness of a sheet (model units)
  /// Skeletal-curve mean cross-section radius / thickness: ~1 for tubes, ~1.5 for boxes,
  /// large for sheets.
  double CrossSectionAspect = 0.0;
  /// Geodesic extent / (2 cross-section radius): how long the part is for its width.
  double Slenderness = 0.0;
  double CurveClosure = 0.0;         ///< 1 - chord / arc length of the skeletal curve (0 straight)
  double CurvePlanarity = 1.0;       ///< sqrt(smallest / middle variance) of the curve points
  double CylinderResidual = 1.0;     ///< relative RMS residual of the cylinder fit
  double CylinderSideFraction = 0.0; ///< fraction of hull samples on the cylinder's side
  double CylinderAspect = 0.0;       ///< cylinder length / diameter
  double CylinderCoverage = 0.0;     ///< angular coverage of the side samples
  double Solidity = 0.0;             ///< volume / convex-hull volume
  double Elongation = 1.0;           ///< sqrt(largest / middle hull-sample variance)
  double Flatness = 1.0;             ///< sqrt(middle / smallest hull-sample variance)
  /// Fraction of the surface facing one of six orthogonal directions (BoxFaceFraction in
  /// cwPartRigging.h): 1 for a cuboid, low for round or curved parts.
  double BoxFaces = 0.0;
};

struct CWRIGGING_EXPORT PartTypingParameters
{
  /// Cross-section aspect above which a part is a shell. Default 2.5; range (1, 100).
  double ShellAspect = 2.5;
  /// Skeletal slenderness above which a non-cylindrical part is a long tube. For a tube of
  /// length L and radius r it is about L / 2r + 1, so the default 2.4 means "longer than
  /// about 1.4 diameters"; blobs (spheres, cubes, bone ends) measure 2.0-2.3. Range (1, 100).
  double LongSlenderness = 2.4;
  /// Cylinder length / diameter above which a cylindrical part is a long tube. Default 2.5;
  /// range (0, 100).
  double LongCylinderAspect = 2.5;
  /// Relative cylinder residual below which a part counts as a cylinder. Default 0.06;
  /// range (0, 1).
  double CylinderResidual = 0.06;
  /// Curve closure above which a planar, stubby curve makes a ring. Default 0.3 (a
  /// semicircle has 0.36); range (0, 1).
  double RingClosure = 0.3;
  /// Slenderness above which a ring-like curve is a bent long tube. Default 15; range (1, 1e3).
  double RingSlenderness = 15.0;
  /// Hull elongation above which a thin part is a band (long_tube). Default 1.7; range (1, 100).
  double BandElongation = 1.7;
  /// Slenderness above which a thin part is a band (long_tube). Default 6; range (1, 1e3).
  double BandSlenderness = 6.0;
  /// Solidity above which a well-fitting cylinder counts as a solid of revolution. Default
  /// 0.6; range (0, 1).
  double CylinderSolidity = 0.6;
  /// BoxFaces above which a part (not a solid of revolution) is a box whatever its aspect
  /// ratio: its sections are rectangles. Default 0.85; range (0, 1].
  double BoxFaces = 0.85;
};

struct CWRIGGING_EXPORT PartTyping
{
  PartType Type = PartType::Box;
  double Confidence = 0.0;
  /// Indexed by PartType: box, long_tube, short_tube, shell; sums to 1.
  std::array<double, 4> Probabilities{ { 0, 0, 0, 0 } };
};

CWRIGGING_EXPORT PartTyping ClassifyPart(
  const ShapeMeasures& measures, const PartTypingParameters& parameters = {});

/// One line describing the measures, for logs and test failures.
CWRIGGING_EXPORT std::string DescribeMeasures(const ShapeMeasures& measures);

} // namespace cw

#endif
