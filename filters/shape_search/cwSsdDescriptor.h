// The SSD ("sum of squared distances") shape descriptor of Funkhouser et al. 2004, section 5,
// with the normalization and axial-flip search of section 7.2. VTK-free kernel; the VTK
// adaptor is vtkCwSsdDescriptor.
//
// A model becomes two grids: R, its rasterized surface (1 on boundary voxels, w on voxels of
// selected faces) and E, the squared Euclidean distance transform of the boundary, both scaled
// to unit L2 norm. d(A, B) = <R_A, E_B> + <E_A, R_B> is the weighted sum of squared distances
// from each surface to the other; a model matches itself at 0 whatever faces are selected.
//
// Axial flips (section 7.2, after Kazhdan 2004): principal axes fix the frame only up to the
// sign of each axis. Each grid is split into 8 components, even or odd under reflection of
// each axis (an orthonormal Walsh-Hadamard transform of the 8 mirror images of an octant).
// Reflecting B by flip s multiplies component c by chi_c(s) = (-1)^popcount(c & s), so the
// distance at all 8 flips comes from 8 component dot products, not 8 grid passes.
#ifndef cwSsdDescriptor_h
#define cwSsdDescriptor_h

#include "cwshapesearch_export.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cw
{

/// A triangle surface, with an optional selection of faces (part-in-whole queries).
struct CWSHAPESEARCH_EXPORT SurfaceMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<std::uint32_t, 3>> Triangles;
  /// Empty (nothing selected) or one flag per triangle.
  std::vector<std::uint8_t> Selected;
};

struct CWSHAPESEARCH_EXPORT SsdParameters
{
  /// Voxels per side of the cubic grid. Default 64 (section 7.2); even, 8..256.
  int GridSize = 64;
  /// Value of R on voxels of selected faces (1 elsewhere on the surface). Default 10
  /// (section 7.2); >= 1.
  double Weight = 10.0;
  /// The model is scaled so that twice its "mean variance" is this many voxels, read as
  /// twice the RMS distance of the surface from its centre of mass (a length, as a voxel
  /// count must be). Default 32 (section 7.2): the RMS radius is a quarter of the grid, so
  /// all but outlying pieces of the surface fall inside it; > 0, voxels.
  double TwiceRmsRadius = 32.0;
  /// Spacing of the surface samples that rasterize a triangle, in voxels. Default 0.5; (0, 1].
  double SampleSpacing = 0.5;
};

/// Maps model coordinates to grid coordinates (voxel i covers [i, i + 1)):
/// g = Scale * Axes * (p - Center) + GridSize / 2. Axes rows are the principal axes, largest
/// variance first.
struct CWSHAPESEARCH_EXPORT SsdNormalization
{
  std::array<double, 3> Center{ { 0, 0, 0 } };
  std::array<double, 9> Axes{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  std::array<double, 3> Variances{ { 0, 0, 0 } }; ///< along each axis, model units squared
  double Scale = 1.0;
  int GridSize = 64;

  std::array<double, 3> Apply(const std::array<double, 3>& p) const;
};

/// Area-weighted centre of mass, principal axes and scale of the surface (section 7.2).
/// Throws std::invalid_argument when the surface has no area.
CWSHAPESEARCH_EXPORT SsdNormalization ComputeSsdNormalization(
  const SurfaceMesh& mesh, const SsdParameters& parameters = {});

/// The boundary voxels of a normalized surface: sorted, unique voxel indices
/// x + n * (y + n * z). Selected lists those touched by selected faces (a subset). Surface
/// outside the grid is clipped.
struct CWSHAPESEARCH_EXPORT SsdRasterization
{
  int GridSize = 64;
  std::vector<std::uint32_t> Boundary;
  std::vector<std::uint32_t> Selected;
};

CWSHAPESEARCH_EXPORT SsdRasterization RasterizeSurface(const SurfaceMesh& mesh,
  const SsdNormalization& normalization, const SsdParameters& parameters = {});

/// R and E as 8 axial-flip components each, every component an (n/2)^3 block over the octant
/// x, y, z >= n/2, x fastest. The transform is orthonormal: the sum of the component dot
/// products equals the grid dot product.
struct CWSHAPESEARCH_EXPORT SsdDescriptor
{
  int GridSize = 0;
  std::vector<float> R; ///< 8 * ComponentSize(), unit L2 norm
  std::vector<float> E; ///< 8 * ComponentSize(), unit L2 norm

  std::size_t ComponentSize() const
  {
    const std::size_t h = static_cast<std::size_t>(this->GridSize / 2);
    return h * h * h;
  }
  const float* RComponent(int c) const { return this->R.data() + c * this->ComponentSize(); }
  const float* EComponent(int c) const { return this->E.data() + c * this->ComponentSize(); }
};

/// The component descriptor of a rasterized surface: ToComponents(ComputeSsdGrid(...)).
/// (E from the unweighted boundary; R weighted).
/// Throws std::invalid_argument when the rasterization is empty.
CWSHAPESEARCH_EXPORT SsdDescriptor ComputeSsdDescriptor(
  const SsdRasterization& raster, double weight = 10.0);

/// Normalize, rasterize, transform. raster, when given, receives the rasterization.
CWSHAPESEARCH_EXPORT SsdDescriptor ComputeSsdDescriptor(const SurfaceMesh& mesh,
  const SsdParameters& parameters = {}, SsdRasterization* raster = nullptr);

/// Splits a full n^3 grid into its 8 orthonormal axial-flip components (see the header).
CWSHAPESEARCH_EXPORT std::vector<float> AxialFlipComponents(const std::vector<float>& grid, int n);

/// The 8 per-component terms p_c = <R_A,c, E_B,c> + <E_A,c, R_B,c>.
CWSHAPESEARCH_EXPORT std::array<double, 8> ComponentDots(
  const SsdDescriptor& a, const SsdDescriptor& b);

/// chi_c(s) = (-1)^popcount(c & s): the sign of component c under flip s (bit k of s flips
/// axis k).
inline int FlipSign(int component, int flip)
{
  return __builtin_popcount(static_cast<unsigned>(component & flip)) & 1 ? -1 : 1;
}

struct CWSHAPESEARCH_EXPORT FlipDistance
{
  double Distance = 0.0;
  int Flip = 0; ///< bit k set: axis k of B reflected
};

/// The descriptor as grids: R sparse (its boundary voxels and values), E dense (n^3, x
/// fastest), both at unit L2 norm. This is the exact form: distances computed from it are
/// exactly 0 between a model and itself (E vanishes on the model's own boundary), which the
/// floating-point component form only approximates. Search re-ranks with it.
struct CWSHAPESEARCH_EXPORT SsdGrid
{
  int GridSize = 0;
  std::vector<std::uint32_t> Voxels; ///< boundary voxels (sorted)
  std::vector<float> Values;         ///< R at Voxels
  std::vector<float> E;              ///< n^3
};

/// What E holds as a function of the distance d (voxels) to the nearest boundary voxel
/// (issue 22). Squared (default) is the paper's d^2 (section 5): unbounded, so a piece of
/// surface far from the other model dominates the sum. The bounded forms cap what one
/// voxel can cost, as GEDT (the Gaussian of the Euclidean distance transform, Kazhdan et al.
/// 2003) bounds its function:
///  - Truncated: min(d^2, W^2);
///  - Gaussian: 1 - exp(-d^2 / (2 W^2)), about d^2 / (2 W^2) near the surface, 1 far away.
/// Either way E is still 0 exactly on the boundary (a model matches itself at 0), grows with
/// d, and is scaled to unit L2 norm like the squared form.
struct CWSHAPESEARCH_EXPORT SsdDistanceTransform
{
  enum Kind
  {
    Squared,
    Truncated,
    Gaussian
  };
  Kind Type = Squared;
  /// W, voxels: the truncation distance or the Gaussian's standard deviation. > 0 for the
  /// bounded forms; ignored by Squared.
  double Width = 0.0;
  /// How R and E are scaled. UnitNorm (default, section 7.2): both to unit L2 norm. Mean: R
  /// sums to 1 (weights w / sum) and E stays in voxel units, so d(A, B) is the mean (not a
  /// norm-weighted sum) of what each surface's points cost on the other, and a model with
  /// more boundary voxels is not charged more for it (with unit-norm R, <E_A, R_B> grows as
  /// the square root of B's voxel count).
  enum Scaling
  {
    UnitNorm,
    Mean
  };
  Scaling Scale = UnitNorm;

  /// "squared", "truncated:W", "gaussian:W", each with "/mean" for Scale = Mean (what
  /// ParseSsdDistanceTransform reads).
  std::string Name() const;
  /// The value of E (before the unit-norm scaling) at squared distance d2, voxels^2.
  double Apply(double d2) const;
};

/// Reads "squared", "truncated:W" or "gaussian:W" (W > 0, voxels), optionally followed by
/// "/mean". Throws
/// std::invalid_argument naming the text otherwise.
CWSHAPESEARCH_EXPORT SsdDistanceTransform ParseSsdDistanceTransform(const std::string& text);

/// R and E of a rasterized surface (E from the unweighted boundary; R is weight on the
/// selected voxels, 1 on the rest). Throws std::invalid_argument when the rasterization is
/// empty or the transform's width is not positive.
CWSHAPESEARCH_EXPORT SsdGrid ComputeSsdGrid(
  const SsdRasterization& raster, double weight = 10.0, const SsdDistanceTransform& transform = {});

/// The grid with its E recomputed under transform from its boundary voxels, its R weights kept
/// (scaled to unit sum for /mean): a query grid made with the default (squared) E, as an
/// index of another transform holds its models.
CWSHAPESEARCH_EXPORT SsdGrid WithDistanceTransform(
  const SsdGrid& grid, const SsdDistanceTransform& transform);

/// Sets R of a grid for a part-in-whole query (section 5): weight on the voxels of selected
/// (sorted; those not on the boundary are ignored), 1 on the other boundary voxels, scaled to
/// unit L2 norm. E is untouched (it is the unweighted boundary's), so one grid serves every
/// selection: ComputeSsdGrid(raster, w) equals ComputeSsdGrid(raster, 1) reweighted with
/// raster.Selected. weight < 1 counts as 1.
CWSHAPESEARCH_EXPORT void WeightSsdGrid(
  SsdGrid& grid, const std::vector<std::uint32_t>& selected, double weight);

/// The 8 axial-flip components of both grids.
CWSHAPESEARCH_EXPORT SsdDescriptor ToComponents(const SsdGrid& grid);

/// d(A, B) minimized over the 8 axial flips, summed over the sparse boundaries:
/// d_s = sum_{v in A} R_A(v) E_B(s v) + sum_{u in B} R_B(u) E_A(s u).
CWSHAPESEARCH_EXPORT FlipDistance SsdDistance(const SsdGrid& a, const SsdGrid& b);

/// A lower bound of SsdDistance(a, b) that needs only b's boundary (b.E is not read): the
/// minimum over the flips of the second term, sum_{u in B} R_B(u) E_A(s u), since the first,
/// <R_A, E_B>, is >= 0. The exact re-rank skips the distance transform of a candidate whose
/// bound is already above the distances it keeps.
CWSHAPESEARCH_EXPORT double SsdDistanceLowerBound(const SsdGrid& a, const SsdGrid& b);

/// A query grid prepared for many distances (the exact re-rank of a search): its voxels'
/// indices under the 8 flips are computed once. Distance and LowerBound equal SsdDistance and
/// SsdDistanceLowerBound (the same sums in the same order). Holds a reference to the grid,
/// which must outlive it.
class CWSHAPESEARCH_EXPORT SsdFlippedQuery
{
public:
  explicit SsdFlippedQuery(const SsdGrid& a);
  FlipDistance Distance(const SsdGrid& b) const;
  double LowerBound(const SsdGrid& b) const;

private:
  const SsdGrid& Query;
  std::vector<std::uint32_t> Flipped; ///< flip s of voxel i at [s * m + i]
};

/// min over the 8 flips s of sum_c chi_c(s) p_c.
CWSHAPESEARCH_EXPORT FlipDistance MinimumOverFlips(const std::array<double, 8>& componentDots);

/// d(A, B) minimized over the 8 axial flips.
CWSHAPESEARCH_EXPORT FlipDistance SsdDistance(const SsdDescriptor& a, const SsdDescriptor& b);

} // namespace cw

#endif
