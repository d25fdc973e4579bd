// Axis permutations of the SSD descriptor (issue 22, item 1; Funkhouser et al. 2004, section
// 7.2 searches the 8 axial flips). Principal axes fix a frame up to the sign of each axis
// AND, where two principal variances are nearly equal, up to the order of those axes: noise
// decides which comes first, so two similar models can land with those axes swapped. Here
// a descriptor is permuted in its component form (a permutation of the axes permutes the
// parity bits of the 8 components and transposes each octant block), so a search can also
// try the permutations that near-degenerate axes allow.
#ifndef cwAxisPermutation_h
#define cwAxisPermutation_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <array>

namespace cw
{

/// The 6 permutations of the axes; entry 0 is the identity. A permutation p maps a grid G
/// to G' with G'(u) = G(v), v[p[k]] = u[k] (axis k of G' is axis p[k] of G).
CWSHAPESEARCH_EXPORT const std::array<std::array<int, 3>, 6>& AxisPermutations();

/// Component c of a descriptor becomes component PermutedComponent(c, p) of its permutation.
CWSHAPESEARCH_EXPORT int PermutedComponent(int component, const std::array<int, 3>& p);

/// Permutes one (h x h x h) octant block (x fastest) into out (h^3 floats, not in).
CWSHAPESEARCH_EXPORT void PermuteOctantBlock(
  const float* in, int h, const std::array<int, 3>& p, float* out);

/// The descriptor of the permuted grids (R and E).
CWSHAPESEARCH_EXPORT SsdDescriptor PermuteAxes(const SsdDescriptor& d, const std::array<int, 3>& p);

/// Second moments of the boundary voxels about the grid centre along the grid (principal)
/// axes, voxels^2: the principal variances as the grid holds them.
CWSHAPESEARCH_EXPORT std::array<double, 3> BoundaryAxisVariances(const SsdGrid& grid);

/// Bit i set: AxisPermutations()[i] moves only axes whose variances are near-degenerate
/// (min / max >= ratio, ratio in (0, 1]). Bit 0 (the identity) is always set.
CWSHAPESEARCH_EXPORT unsigned NearDegeneratePermutations(
  const std::array<double, 3>& variances, double ratio);

} // namespace cw

#endif
