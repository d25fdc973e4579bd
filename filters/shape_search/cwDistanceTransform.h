// Exact squared Euclidean distance transform on a regular grid (Felzenszwalb & Huttenlocher,
// "Distance Transforms of Sampled Functions", 2012): the E grid of the SSD descriptor
// (Funkhouser et al. 2004, section 5: "the square of the distance to the nearest point on the
// boundary").
//
// Why hand-written rather than OpenVDB: openvdb::tools::sdfToFogVolume / the FastSweeping and
// LevelSetUtil tools compute distances only inside a narrow band around the surface and solve
// the eikonal equation to first order (sweeping), so far from the surface they are both
// truncated and approximate. The descriptor needs E everywhere in the 64^3 box and exactly:
// <R_A, E_B> is summed over every boundary voxel of A, wherever it lies. The separable
// lower-envelope algorithm is exact (squared distances are integers in voxel units and are
// computed in exact float arithmetic) — no dependency pays for itself here. The 3D transform
// takes the envelope along y and z across whole rows of x (vectorized; about 1.5-3 ms for 64^3
// on one core, where the scalar envelope per line took 5); SquaredDistanceTransform1D is the
// scalar envelope of one line.
#ifndef cwDistanceTransform_h
#define cwDistanceTransform_h

#include "cwshapesearch_export.h"

#include <cstdint>
#include <vector>

namespace cw
{

/// Squared distance (in voxels, between voxel centres) from every voxel to the nearest voxel
/// with site[i] != 0. Grids are x-fastest: index = x + nx * (y + ny * z). With no site at all
/// every value is +infinity.
CWSHAPESEARCH_EXPORT std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& site, int nx, int ny, int nz);

/// min(squared distance, cap): exact below the cap, which saves the search for far voxels
/// where E no longer changes with the distance (a bounded transform; ComputeSsdGrid).
CWSHAPESEARCH_EXPORT std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& site, int nx, int ny, int nz, float cap);

/// One dimension of the transform: d[q] = min_p (f[p] + (q - p)^2), p, q in [0, n). f may hold
/// +infinity (then d is +infinity where no sample is finite). v (n ints) and z (n + 1
/// doubles) are scratch space.
CWSHAPESEARCH_EXPORT void SquaredDistanceTransform1D(
  const float* f, float* d, int n, int* v, double* z);

} // namespace cw

#endif
