// The light field descriptor (Chen, Tian, Shen, Ouhyoung 2003, "On visual similarity based 3D
// model retrieval", sections 3-4), the second descriptor of shape search beside SSD (issue 22
// item 1): orthographic silhouettes of a model seen from the 20 vertices of a dodecahedron
// (10 distinct images: the silhouettes from v and -v are mirror images), each image reduced to
// the magnitudes of its Zernike moments (invariant to in-plane rotation and mirroring), and the
// distance of two models the minimum, over the 60 rotations of the dodecahedron (each maps the
// 10 views onto themselves), of the summed L1 distances of corresponding images.
//
// Silhouettes without a renderer: the images are projections of the model's SSD rasterization
// (cwSsdDescriptor.h: its surface voxels in the normalized frame, triangles sampled at 0.5
// voxel), each voxel splatted as a disk of half its diagonal. The projection of a surface is
// its silhouette (every ray through the inside of a closed surface meets it), and
// 26-connected voxels splatted so leave no gap. This needs no display (Debian's VTK is built
// for X only, and a render per view costs far more than the splat), works from what every
// index record already holds (so the descriptor of an index made before it is computed from
// its records, and a query's from its grid), and shares SSD's frame: the image is the grid's
// inscribed disk (radius GridSize / 2 voxels, one pixel a voxel at 64^3), surface outside the
// grid is clipped as SSD clips it. VTK has no headless polygon fill here, so the splat is
// hand-written (a few lines); the Zernike moments are a precomputed table (no library).
//
// Differences from Chen et al.: the model is already in SSD's PCA frame, so one light field
// (the dodecahedron in the frame's axes, whose 60 rotations include the 8 axial flips and the
// cyclic axis permutations) and not 10 differently rotated ones; 36 Zernike magnitudes of
// order <= 10 (Z_00, the silhouette's area, kept: the frame fixes the scale), no Fourier
// descriptor of the contour, no 8-bit quantization.
#ifndef cwLightField_h
#define cwLightField_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <array>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace cw
{

/// Views (distinct silhouettes) of a light field and Zernike magnitudes per view.
constexpr int LightFieldViews = 10;
constexpr int ZernikeOrder = 10;
constexpr int ZernikeCoefficients = 36; ///< (n, m), 0 <= m <= n <= 10, n - m even
constexpr int LightFieldSize = LightFieldViews * ZernikeCoefficients;

/// The 10 view directions: one of each antipodal pair of the vertices of the dodecahedron
/// (+-1, +-1, +-1), (0, +-1/phi, +-phi), (+-1/phi, +-phi, 0), (+-phi, 0, +-1/phi), unit length.
CWSHAPESEARCH_EXPORT const std::array<std::array<double, 3>, LightFieldViews>&
LightFieldDirections();

/// The 60 rotations of the dodecahedron (row-major 3 x 3, the identity first).
CWSHAPESEARCH_EXPORT const std::vector<std::array<double, 9>>& DodecahedronRotations();

/// For each of the 60 rotations G: view v seen on the model turned by G is view
/// permutation[v] of the model (G^T d_v = +-d_perm[v]).
CWSHAPESEARCH_EXPORT const std::vector<std::array<int, LightFieldViews>>&
DodecahedronViewPermutations();

/// Zernike moments of a square binary image (size x size, row-major, nonzero = inside) over
/// its inscribed unit disk: Z_nm = (n + 1) / pi * sum f(x, y) V*_nm(rho, theta) dA, at pixel
/// centres. In the order (n, m) by n then m. Throws std::invalid_argument when the image is
/// not size x size or size < 8.
CWSHAPESEARCH_EXPORT std::vector<std::complex<double>> ZernikeMoments(
  const std::vector<std::uint8_t>& image, int size);
/// |Z_nm| of ZernikeMoments: invariant to rotating (and mirroring) the image about its centre.
CWSHAPESEARCH_EXPORT std::array<float, ZernikeCoefficients> ZernikeMagnitudes(
  const std::vector<std::uint8_t>& image, int size);

/// Chen et al.'s second image descriptor, in a simple form: the silhouette's radial signature
/// (the farthest inside pixel from its centroid in each of 64 angular sectors, in unit-disk
/// units) and the magnitudes |F_k| / |F_0|, k = 1..10, of its discrete Fourier transform
/// (invariant to turning and mirroring the image). All 0 for an empty image.
constexpr int FourierCoefficients = 10;
CWSHAPESEARCH_EXPORT std::array<float, FourierCoefficients> SilhouetteFourierDescriptor(
  const std::vector<std::uint8_t>& image, int size);

struct CWSHAPESEARCH_EXPORT LightFieldParameters
{
  /// Pixels per side of each silhouette. Default 64; 8..512.
  int ImageSize = 64;
  /// Radius of the image's disk in point units; for a rasterization in voxels of a 64^3 grid
  /// (scaled with the grid: the default is the grid's inscribed disk). Default 32; > 0.
  double Radius = 32.0;
  /// Radius of the disk each point is drawn as, point units. Default sqrt(3)/2 (half a
  /// voxel's diagonal); >= 0.
  double SplatRadius = 0.8660254037844386;
};

/// The orthographic silhouette of points (centred, point units) seen along direction (unit):
/// size x size, 1 where a point's splat covers the pixel centre. The image axes are any
/// orthonormal pair perpendicular to the direction (the magnitudes do not depend on them).
CWSHAPESEARCH_EXPORT std::vector<std::uint8_t> Silhouette(
  const std::vector<std::array<double, 3>>& points, const std::array<double, 3>& direction,
  const LightFieldParameters& parameters = {});

/// A model's light field: LightFieldViews x ZernikeCoefficients magnitudes, view-major.
using LightField = std::array<float, LightFieldSize>;

/// The light field of centred points. Throws std::invalid_argument when there are no points
/// or the parameters are out of range.
CWSHAPESEARCH_EXPORT LightField ComputeLightField(
  const std::vector<std::array<double, 3>>& points, const LightFieldParameters& parameters = {});

/// The light field of a rasterization's boundary voxels: voxel centres about the grid centre,
/// the image disk of radius parameters.Radius * gridSize / 64 voxels. Throws
/// std::invalid_argument naming the problem for an empty rasterization.
CWSHAPESEARCH_EXPORT LightField ComputeLightField(const std::vector<std::uint32_t>& boundary,
  int gridSize, const LightFieldParameters& parameters = {});

/// Chen et al.'s several light fields of one model: the first `count` of a fixed list of
/// rotations (the identity first, then rotations spread over SO(3) by a fixed seed) applied to
/// the voxel centres, a light field each. A query's several fields against a database model's
/// one cover rotations the 60 of the dodecahedron miss (LightFieldDistance of a list).
/// count 1..64. Throws as ComputeLightField does.
CWSHAPESEARCH_EXPORT std::vector<LightField> ComputeRotatedLightFields(
  const std::vector<std::uint32_t>& boundary, int gridSize, int count,
  const LightFieldParameters& parameters = {});

/// min over the 60 dodecahedral rotations of sum_v |a_v - b_perm(v)|_1 (Chen et al. 2003,
/// section 4). 0 for a model and itself; symmetric.
CWSHAPESEARCH_EXPORT double LightFieldDistance(const float* a, const float* b);
inline double LightFieldDistance(const LightField& a, const LightField& b)
{
  return LightFieldDistance(a.data(), b.data());
}

/// The same distance for per-view descriptors of any length (e.g. Zernike magnitudes followed
/// by SilhouetteFourierDescriptor): views x perView floats each.
CWSHAPESEARCH_EXPORT double LightFieldDistance(const float* a, const float* b, int perView);

/// The silhouettes of a rasterization's boundary voxels (as ComputeLightField sees them), one
/// per view, each parameters.ImageSize^2.
CWSHAPESEARCH_EXPORT std::vector<std::vector<std::uint8_t>> LightFieldSilhouettes(
  const std::vector<std::uint32_t>& boundary, int gridSize,
  const LightFieldParameters& parameters = {});

/// min over the fields of a of LightFieldDistance(a_r, b).
CWSHAPESEARCH_EXPORT double LightFieldDistance(const std::vector<LightField>& a, const float* b);

/// The light fields of an index (filters/shape_search/README.md, "lightfield-<G>.bin"):
/// "CWLFDESC", u32 version (1), u32 count, u32 views, u32 coefficients, count x views x
/// coefficients f32 (rows in catalog order), u64 FNV-1a of everything before it. fields holds
/// count x LightFieldSize floats. Write is atomic (throws cw::WriteError); Read returns false
/// for a missing, truncated or corrupt file, or one of another count or layout.
CWSHAPESEARCH_EXPORT void WriteLightFieldFile(
  const std::string& path, const std::vector<float>& fields);
CWSHAPESEARCH_EXPORT bool ReadLightFieldFile(
  const std::string& path, std::size_t count, std::vector<float>& fields);

/// The finite values of row[0, size) other than index skip (skip >= size: none), in order.
CWSHAPESEARCH_EXPORT std::vector<double> FiniteValuesExcept(
  const double* row, std::size_t size, std::size_t skip);

/// The median of the finite values of a row other than index skip (skip >= size: none);
/// 1 when there is none or it is 0. The scale that makes two descriptors' distances
/// comparable (CombineDistances).
CWSHAPESEARCH_EXPORT double RowMedian(const double* row, std::size_t size, std::size_t skip);

/// SSD and light field combined (issue 22): ssd / ssdScale + weight * lfd / lfdScale, each
/// scale the median of the query's distances to the database (RowMedian), so the weight is
/// the light field's share in units of a typical distance. weight 0: SSD alone (scaled).
inline double CombineDistances(
  double ssd, double ssdScale, double lfd, double lfdScale, double weight)
{
  return ssd / ssdScale + weight * lfd / lfdScale;
}

} // namespace cw

#endif
