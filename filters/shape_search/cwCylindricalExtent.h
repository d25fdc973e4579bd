// A cylindrical-extent descriptor in the manner of the SDM part of PANORAMA (Papadakis,
// Pratikakis, Theoharis, Perantonis 2010, "PANORAMA: a 3D shape descriptor based on panoramic
// views"), measured as a third descriptor beside SSD and the light field (issue 22 item 1;
// `cutaway eval-retrieval --cylindrical-extent`, not stored by the index). For each axis of
// SSD's frame, a panoramic image over the cylinder about that axis through the grid centre:
// 64 heights (the grid's extent along the axis) x 128 angles (cells centred on multiples of
// 2 pi / 128), each cell the largest distance
// from the axis of a boundary voxel centre in it (over half the grid; 0 where none). Each image
// is reduced to the magnitudes of its lowest 2D Fourier coefficients, u <= 8 along the height
// and v <= 8 along the angle, |F(u, v)| and |F(u, -v)| averaged: invariant to turning the model
// about the axis (a cyclic shift of the angle), to mirroring it in a plane through the axis and
// to flipping the axis (mirrors in angle and height). Distance: L1.
//
// A prototype of the idea, not PANORAMA: no normal-deviation map, no wavelet features, one
// (PCA) alignment. From the rasterization, as the light field is (cwLightField.h): no mesh and no
// renderer. Hand-written: 81 of the 64 x 128 coefficients are needed, which a direct separable
// sum gives for less than a full FFT and without FFTW's planner (not thread-safe).
#ifndef cwCylindricalExtent_h
#define cwCylindricalExtent_h

#include "cwshapesearch_export.h"

#include <cstdint>
#include <vector>

namespace cw
{

constexpr int CylindricalExtentHeights = 64;
constexpr int CylindricalExtentAngles = 128;
constexpr int CylindricalExtentFrequencies = 9; ///< u, v in 0..8
constexpr int CylindricalExtentSize =
  3 * CylindricalExtentFrequencies * CylindricalExtentFrequencies;

/// The panoramic extent image about axis (0, 1, 2) of a rasterization's boundary voxels:
/// CylindricalExtentHeights x CylindricalExtentAngles, height-major. Throws
/// std::invalid_argument for an empty rasterization or a bad axis or grid size.
CWSHAPESEARCH_EXPORT std::vector<double> CylindricalExtentImage(
  const std::vector<std::uint32_t>& boundary, int gridSize, int axis);

/// (|F(u, v)| + |F(u, -v)|) / 2 over the image's size, u, v in 0..frequencies - 1, u-major:
/// the DFT of a heights x angles image (height-major). Throws std::invalid_argument when the
/// image is not heights x angles or frequencies exceed half of either.
CWSHAPESEARCH_EXPORT std::vector<float> LowFourierMagnitudes(
  const std::vector<double>& image, int heights, int angles, int frequencies);

/// The descriptor: the three axes' LowFourierMagnitudes, CylindricalExtentSize floats.
/// Throws as CylindricalExtentImage does.
CWSHAPESEARCH_EXPORT std::vector<float> ComputeCylindricalExtent(
  const std::vector<std::uint32_t>& boundary, int gridSize);

/// L1 distance of two descriptors of CylindricalExtentSize floats.
CWSHAPESEARCH_EXPORT double CylindricalExtentDistance(const float* a, const float* b);

} // namespace cw

#endif
