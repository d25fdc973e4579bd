// Rotational correlation of functions on R^3 through spherical harmonics on concentric shells
// and the SO(3) Fourier transform (Funkhouser et al. 2004, section 6.1, after Kostelec and
// Rockmore 2003 / SOFT 1.0 and Kazhdan's spherical-harmonic shape descriptors). VTK-free.
//
// A function f on the voxel grid is split into shells of one voxel width about the grid centre;
// on shell k it is expanded in spherical harmonics, f_k = sum_lm f_k,lm Y_lm, l < B (the
// bandwidth). For the rotation R (Euler angles z-y-z: R = Rz(alpha) Ry(beta) Rz(gamma)),
//   <f o R^-1, h> = sum_k sum_l sum_m',m D^l_m'm(R) f_k,lm conj(h_k,lm')
// with D^l_m'm(alpha, beta, gamma) = exp(-i m' alpha) d^l_m'm(beta) exp(-i m gamma). On the
// (2B)^3 grid alpha_a = 2 pi a / 2B, beta_j = pi (2j + 1) / 4B, gamma_c = 2 pi c / 2B the sum
// over l is done per beta_j with Wigner-d tables (three-term recurrence in l), and the sum
// over (m', m) is one 2-D FFT (FFTW) per beta_j: O(B^4) for the whole grid instead of the
// O(B^6) of evaluating every rotation separately.
//
// Conventions (checked by tests/unit/test_alignment.cxx against direct evaluation):
// Y_lm(theta, phi) = sqrt((2l + 1) / 4 pi) d^l_m0(theta) exp(i m phi), orthonormal; d^l is
// Wigner's small d (Wikipedia's sign convention); reflecting a real function through the
// plane x = 0 maps f_lm to f_l,-m.
#ifndef cwSo3Correlation_h
#define cwSo3Correlation_h

#include "cwalignment_export.h"

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

namespace cw
{

/// Wigner's small d^j_m'm(beta), |m'|, |m| <= j, by its explicit sum (Wikipedia's convention).
/// Exact for small j; the tables below use it only where the sum has one term.
CWALIGNMENT_EXPORT double WignerSmallD(int j, int mp, int m, double beta);

/// d^l_m'm(beta) for all l < B, |m'|, |m| <= l, at one beta, by the three-term recurrence in l
/// (Kostelec and Rockmore 2003), started from the one-term closed forms at l = max(|m'|,|m|).
class CWALIGNMENT_EXPORT WignerTable
{
public:
  WignerTable(int bandwidth, double beta);
  int Bandwidth() const { return this->B; }
  double operator()(int l, int mp, int m) const
  {
    return this->Values[Offset(l) + (mp + l) * (2 * l + 1) + (m + l)];
  }
  /// Index of the (2l+1) x (2l+1) block of degree l: sum_{k<l} (2k+1)^2.
  static std::size_t Offset(int l)
  {
    return static_cast<std::size_t>(l) * (2 * l - 1) * (2 * l + 1) / 3;
  }
  const std::vector<double>& Data() const { return this->Values; }

private:
  int B;
  std::vector<double> Values;
};

/// Spherical-harmonic coefficients of one shell, l < B, m = -l..l: index l^2 + l + m.
using ShellCoefficients = std::vector<std::complex<double>>;

inline std::size_t HarmonicIndex(int l, int m)
{
  return static_cast<std::size_t>(l * l + l + m);
}

/// A function on a cubic voxel grid (n^3, x fastest, voxel i centred at i + 0.5, centre of
/// rotation at n / 2) as spherical-harmonic coefficients on shells k = 0 .. n/2 - 1 (radii
/// [k, k + 1) voxels).
struct CWALIGNMENT_EXPORT ShellHarmonics
{
  int Bandwidth = 0;
  std::vector<ShellCoefficients> Shells;
};

/// Dense, smooth grids (the distance transform E): each shell sampled on the Driscoll-Healy
/// grid theta_j = pi (2j + 1) / 4B, phi_k = 2 pi k / 2B at radius k + 0.5 by trilinear
/// interpolation, transformed with an FFT in phi (FFTW) and Wigner-d quadrature in theta.
CWALIGNMENT_EXPORT ShellHarmonics DenseShellHarmonics(
  const std::vector<float>& grid, int n, int bandwidth);

/// Sparse point masses (the rasterization R: value at voxel centres): each voxel adds
/// value * conj(Y_lm(direction)) to the shell of its radius, so the coefficients represent
/// sum_v value_v delta(x - x_v) and <f, R> over shells is sum_v value_v f(x_v) (up to the
/// band limit), without resampling the thin boundary.
CWALIGNMENT_EXPORT ShellHarmonics SparseShellHarmonics(
  const std::vector<std::uint32_t>& voxels, const std::vector<float>& values, int n, int bandwidth);

/// The harmonics of f(P x), P the reflection x -> -x through the grid centre (f real).
CWALIGNMENT_EXPORT ShellHarmonics ReflectX(const ShellHarmonics& f);

/// One correlation term: sum over shells of f_k,lm conj(h_k,lm'), per degree l a
/// (2l+1) x (2l+1) block indexed (m' + l) * (2l + 1) + (m + l) (layout of WignerTable).
/// Adds into terms (size WignerTable::Offset(B)).
CWALIGNMENT_EXPORT void AccumulateCorrelationTerms(
  const ShellHarmonics& f, const ShellHarmonics& h, std::vector<std::complex<double>>& terms);

/// C(alpha_a, beta_j, gamma_c) = sum_l sum_m',m D^l_m'm terms^l_m'm on the (2B)^3 grid, stored
/// [j][a][c] (c fastest). Real part (the correlation of real functions is real).
CWALIGNMENT_EXPORT std::vector<double> InverseSo3Transform(
  const std::vector<std::complex<double>>& terms, int bandwidth);

/// Euler angles of grid point (a, j, c) of bandwidth B.
CWALIGNMENT_EXPORT std::array<double, 3> So3GridAngles(int a, int j, int c, int bandwidth);

/// Rz(alpha) Ry(beta) Rz(gamma), row-major.
CWALIGNMENT_EXPORT std::array<double, 9> EulerZyzMatrix(double alpha, double beta, double gamma);

/// Trilinear interpolation of a cubic grid of side n at (x, y, z) in grid coordinates (voxel i
/// centred at i + 0.5), clamped to the outermost voxel centres. Shared by the shell sampling and
/// the voxel refinement.
CWALIGNMENT_EXPORT double Trilinear(
  const std::vector<float>& g, int n, double x, double y, double z);

} // namespace cw

#endif
