// The D2 shape distribution (Osada, Funkhouser, Chazelle and Dobkin 2002): the histogram of
// distances between random pairs of surface points. The baseline descriptor that
// `cutaway eval-retrieval` scores side by side with the SSD descriptor (Funkhouser et al.
// 2004, section 5 compares against "traditional" feature-vector descriptors; on the Princeton
// Shape Benchmark D2 reaches 31% nearest neighbour).
#ifndef cwShapeDistribution_h
#define cwShapeDistribution_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <cstdint>
#include <vector>

namespace cw
{

struct CWSHAPESEARCH_EXPORT ShapeDistributionParameters
{
  /// Random point pairs. Default 2^17; >= 1024.
  int Pairs = 1 << 17;
  /// Histogram bins. Default 64; 8..1024.
  int Bins = 64;
  /// The histogram spans [0, Range * mean pair distance] (scale invariance); longer
  /// distances fall in the last bin. Default 3; > 1.
  double Range = 3.0;
  /// Seed of the (deterministic) sampler. Default 1.
  std::uint32_t Seed = 1;
};

/// The D2 histogram, normalized to sum 1. Throws std::invalid_argument when the surface has
/// no area.
CWSHAPESEARCH_EXPORT std::vector<float> ComputeShapeDistribution(
  const SurfaceMesh& mesh, const ShapeDistributionParameters& parameters = {});

/// L1 distance of two histograms (Osada et al. found L1 among the best norms for D2).
CWSHAPESEARCH_EXPORT double ShapeDistributionDistance(
  const std::vector<float>& a, const std::vector<float>& b);

} // namespace cw

#endif
