#include "cwSo3Correlation.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace cw
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

// FFTW's planner is not thread-safe; fftw_execute on distinct arrays is.
std::mutex& PlannerMutex()
{
  static std::mutex m;
  return m;
}

void CheckBandwidth(int bandwidth)
{
  if (bandwidth < 2 || bandwidth > 128)
  {
    throw std::invalid_argument("SO(3) bandwidth must be in 2..128");
  }
}

double Beta(int j, int bandwidth)
{
  return Pi * (2 * j + 1) / (4.0 * bandwidth);
}

// The Wigner-d tables at the 2B beta (= theta) samples, shared by every call of a bandwidth.
std::shared_ptr<const std::vector<WignerTable>> Tables(int bandwidth)
{
  static std::mutex m;
  static std::map<int, std::shared_ptr<const std::vector<WignerTable>>> cache;
  std::lock_guard<std::mutex> lock(m);
  auto& entry = cache[bandwidth];
  if (!entry)
  {
    auto tables = std::make_shared<std::vector<WignerTable>>();
    tables->reserve(2 * bandwidth);
    for (int j = 0; j < 2 * bandwidth; ++j)
    {
      tables->emplace_back(bandwidth, Beta(j, bandwidth));
    }
    entry = tables;
  }
  return entry;
}

// Driscoll-Healy quadrature weights for int_0^pi g(theta) sin(theta) dtheta on the 2B samples
// theta_j = pi (2j + 1) / 4B, exact for g a polynomial in cos(theta) of degree < 2B.
std::vector<double> QuadratureWeights(int bandwidth)
{
  std::vector<double> w(2 * bandwidth);
  for (int j = 0; j < 2 * bandwidth; ++j)
  {
    const double theta = Beta(j, bandwidth);
    double sum = 0.0;
    for (int k = 0; k < bandwidth; ++k)
    {
      sum += std::sin((2 * k + 1) * theta) / (2 * k + 1);
    }
    w[j] = 2.0 / bandwidth * std::sin(theta) * sum;
  }
  return w;
}

void FillNegativeOrders(ShellCoefficients& c, int bandwidth)
{
  // f real: f_l,-m = (-1)^m conj(f_lm).
  for (int l = 0; l < bandwidth; ++l)
  {
    for (int m = 1; m <= l; ++m)
    {
      const std::complex<double> v = std::conj(c[HarmonicIndex(l, m)]);
      c[HarmonicIndex(l, -m)] = (m & 1) ? -v : v;
    }
  }
}
} // namespace

double Trilinear(const std::vector<float>& g, int n, double x, double y, double z)
{
  x = std::clamp(x - 0.5, 0.0, n - 1.0);
  y = std::clamp(y - 0.5, 0.0, n - 1.0);
  z = std::clamp(z - 0.5, 0.0, n - 1.0);
  const int i = std::min(static_cast<int>(x), n - 2);
  const int j = std::min(static_cast<int>(y), n - 2);
  const int k = std::min(static_cast<int>(z), n - 2);
  const double fx = x - i, fy = y - j, fz = z - k;
  const std::size_t n2 = static_cast<std::size_t>(n) * n;
  const std::size_t o = i + n * static_cast<std::size_t>(j) + n2 * k;
  const double c00 = g[o] * (1 - fx) + g[o + 1] * fx;
  const double c10 = g[o + n] * (1 - fx) + g[o + n + 1] * fx;
  const double c01 = g[o + n2] * (1 - fx) + g[o + n2 + 1] * fx;
  const double c11 = g[o + n2 + n] * (1 - fx) + g[o + n2 + n + 1] * fx;
  return (c00 * (1 - fy) + c10 * fy) * (1 - fz) + (c01 * (1 - fy) + c11 * fy) * fz;
}

double WignerSmallD(int j, int mp, int m, double beta)
{
  if (std::abs(mp) > j || std::abs(m) > j)
  {
    return 0.0;
  }
  const double c = std::cos(0.5 * beta), s = std::sin(0.5 * beta);
  const double lf = 0.5 *
    (std::lgamma(j + mp + 1.0) + std::lgamma(j - mp + 1.0) + std::lgamma(j + m + 1.0) +
      std::lgamma(j - m + 1.0));
  double sum = 0.0;
  for (int k = std::max(0, m - mp); k <= std::min(j + m, j - mp); ++k)
  {
    const double denominator = std::lgamma(j + m - k + 1.0) + std::lgamma(k + 1.0) +
      std::lgamma(mp - m + k + 1.0) + std::lgamma(j - mp - k + 1.0);
    const int pc = 2 * j + m - mp - 2 * k, ps = mp - m + 2 * k;
    const double term = std::exp(lf - denominator) * std::pow(c, pc) * std::pow(s, ps);
    sum += ((mp - m + k) & 1) ? -term : term;
  }
  return sum;
}

WignerTable::WignerTable(int bandwidth, double beta)
  : B(bandwidth)
{
  CheckBandwidth(bandwidth);
  this->Values.assign(Offset(bandwidth), 0.0);
  const double cb = std::cos(beta);
  for (int mp = -(bandwidth - 1); mp < bandwidth; ++mp)
  {
    for (int m = -(bandwidth - 1); m < bandwidth; ++m)
    {
      const int l0 = std::max(std::abs(mp), std::abs(m));
      auto at = [&](int l) -> double&
      { return this->Values[Offset(l) + (mp + l) * (2 * l + 1) + (m + l)]; };
      double previous = 0.0;
      double current = WignerSmallD(l0, mp, m, beta);
      at(l0) = current;
      for (int J = l0; J + 1 < bandwidth; ++J)
      {
        double next;
        if (J == 0)
        {
          next = cb; // d^1_00
        }
        else
        {
          // J sqrt(((J+1)^2 - m'^2)((J+1)^2 - m^2)) d^{J+1}
          //   = (2J + 1)(J (J + 1) cos(beta) - m' m) d^J - (J + 1) sqrt((J^2 - m'^2)(J^2 - m^2))
          //   d^{J-1}
          const double J1 = J + 1.0;
          const double a = J * std::sqrt((J1 * J1 - mp * mp) * (J1 * J1 - m * m));
          const double b = (2.0 * J + 1.0) * (J * J1 * cb - static_cast<double>(mp) * m);
          const double c = J1 * std::sqrt((static_cast<double>(J) * J - mp * mp) * (J * J - m * m));
          next = (b * current - c * previous) / a;
        }
        previous = current;
        current = next;
        at(J + 1) = current;
      }
    }
  }
}

ShellHarmonics DenseShellHarmonics(const std::vector<float>& grid, int n, int bandwidth)
{
  CheckBandwidth(bandwidth);
  if (n < 4 || grid.size() != static_cast<std::size_t>(n) * n * n)
  {
    throw std::invalid_argument("DenseShellHarmonics: grid is not n^3");
  }
  const int N = 2 * bandwidth;
  const auto tables = Tables(bandwidth);
  const std::vector<double> weights = QuadratureWeights(bandwidth);
  ShellHarmonics out;
  out.Bandwidth = bandwidth;
  out.Shells.assign(n / 2, ShellCoefficients(bandwidth * bandwidth));

  double* in = fftw_alloc_real(N);
  fftw_complex* spectrum = fftw_alloc_complex(N / 2 + 1);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    plan = fftw_plan_dft_r2c_1d(N, in, spectrum, FFTW_ESTIMATE);
  }
  std::vector<double> st(N), ct(N), sp(N), cp(N);
  for (int j = 0; j < N; ++j)
  {
    st[j] = std::sin(Beta(j, bandwidth));
    ct[j] = std::cos(Beta(j, bandwidth));
    sp[j] = std::sin(2.0 * Pi * j / N);
    cp[j] = std::cos(2.0 * Pi * j / N);
  }
  const double centre = 0.5 * n;
  std::vector<std::complex<double>> rows(static_cast<std::size_t>(N) * bandwidth);
  for (int k = 0; k < n / 2; ++k)
  {
    const double rho = k + 0.5;
    for (int j = 0; j < N; ++j)
    {
      for (int q = 0; q < N; ++q)
      {
        in[q] = Trilinear(grid, n, centre + rho * st[j] * cp[q], centre + rho * st[j] * sp[q],
          centre + rho * ct[j]);
      }
      fftw_execute(plan);
      for (int m = 0; m < bandwidth; ++m)
      {
        rows[static_cast<std::size_t>(j) * bandwidth + m] =
          std::complex<double>(spectrum[m][0], spectrum[m][1]);
      }
    }
    ShellCoefficients& c = out.Shells[k];
    // f_lm = int f conj(Y_lm) = (pi / B) sum_j w_j N_l d^l_m0(theta_j) F_j[m].
    for (int l = 0; l < bandwidth; ++l)
    {
      const double norm = std::sqrt((2.0 * l + 1.0) / (4.0 * Pi)) * Pi / bandwidth;
      for (int m = 0; m <= l; ++m)
      {
        std::complex<double> sum = 0.0;
        for (int j = 0; j < N; ++j)
        {
          sum +=
            weights[j] * (*tables)[j](l, m, 0) * rows[static_cast<std::size_t>(j) * bandwidth + m];
        }
        c[HarmonicIndex(l, m)] = norm * sum;
      }
    }
    FillNegativeOrders(c, bandwidth);
  }
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(spectrum);
  return out;
}

ShellHarmonics SparseShellHarmonics(
  const std::vector<std::uint32_t>& voxels, const std::vector<float>& values, int n, int bandwidth)
{
  CheckBandwidth(bandwidth);
  if (voxels.size() != values.size())
  {
    throw std::invalid_argument("SparseShellHarmonics: one value per voxel");
  }
  ShellHarmonics out;
  out.Bandwidth = bandwidth;
  out.Shells.assign(n / 2, ShellCoefficients(bandwidth * bandwidth));
  std::vector<double> norm(bandwidth);
  for (int l = 0; l < bandwidth; ++l)
  {
    norm[l] = std::sqrt((2.0 * l + 1.0) / (4.0 * Pi));
  }
  std::vector<double> d(bandwidth);
  const std::uint32_t un = static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < voxels.size(); ++i)
  {
    const std::uint32_t v = voxels[i];
    const double x = (v % un) + 0.5 - 0.5 * n;
    const double y = ((v / un) % un) + 0.5 - 0.5 * n;
    const double z = (v / (un * un)) + 0.5 - 0.5 * n;
    const double rho = std::sqrt(x * x + y * y + z * z);
    const int k = static_cast<int>(rho);
    if (k >= n / 2 || !(rho > 0.0))
    {
      continue;
    }
    const double ct = z / rho;
    const double st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
    const double phi = std::atan2(y, x);
    ShellCoefficients& c = out.Shells[k];
    // d^m_m0(theta) = (-1)^m sqrt((2m)!) / m! (sin(theta) / 2)^m, then up in l:
    // sqrt((J+1)^2 - m^2) d^{J+1} = (2J + 1) cos(theta) d^J - sqrt(J^2 - m^2) d^{J-1}.
    double start = 1.0;
    for (int m = 0; m < bandwidth; ++m)
    {
      if (m > 0)
      {
        start *= -0.5 * st * std::sqrt(2.0 * m * (2.0 * m - 1.0)) / m;
      }
      const std::complex<double> phase = std::polar(static_cast<double>(values[i]), -m * phi);
      double previous = 0.0, current = start;
      for (int l = m; l < bandwidth; ++l)
      {
        c[HarmonicIndex(l, m)] += norm[l] * current * phase;
        const double next = ((2.0 * l + 1.0) * ct * current -
                              std::sqrt(static_cast<double>(l) * l - m * m) * previous) /
          std::sqrt((l + 1.0) * (l + 1.0) - static_cast<double>(m) * m);
        previous = current;
        current = next;
      }
    }
  }
  for (auto& c : out.Shells)
  {
    FillNegativeOrders(c, bandwidth);
  }
  return out;
}

ShellHarmonics ReflectX(const ShellHarmonics& f)
{
  ShellHarmonics out = f;
  for (std::size_t k = 0; k < f.Shells.size(); ++k)
  {
    for (int l = 0; l < f.Bandwidth; ++l)
    {
      for (int m = -l; m <= l; ++m)
      {
        out.Shells[k][HarmonicIndex(l, m)] = f.Shells[k][HarmonicIndex(l, -m)];
      }
    }
  }
  return out;
}

void AccumulateCorrelationTerms(
  const ShellHarmonics& f, const ShellHarmonics& h, std::vector<std::complex<double>>& terms)
{
  const int B = f.Bandwidth;
  if (h.Bandwidth != B || f.Shells.size() != h.Shells.size())
  {
    throw std::invalid_argument("correlation of harmonics of different bandwidths or shells");
  }
  terms.resize(WignerTable::Offset(B), 0.0);
  for (std::size_t k = 0; k < f.Shells.size(); ++k)
  {
    const ShellCoefficients& a = f.Shells[k];
    const ShellCoefficients& b = h.Shells[k];
    for (int l = 0; l < B; ++l)
    {
      std::complex<double>* t = terms.data() + WignerTable::Offset(l);
      for (int mp = -l; mp <= l; ++mp)
      {
        const std::complex<double> hb = std::conj(b[HarmonicIndex(l, mp)]);
        for (int m = -l; m <= l; ++m, ++t)
        {
          *t += a[HarmonicIndex(l, m)] * hb;
        }
      }
    }
  }
}

std::vector<double> InverseSo3Transform(
  const std::vector<std::complex<double>>& terms, int bandwidth)
{
  CheckBandwidth(bandwidth);
  if (terms.size() != WignerTable::Offset(bandwidth))
  {
    throw std::invalid_argument("InverseSo3Transform: wrong number of terms");
  }
  const int N = 2 * bandwidth;
  const auto tables = Tables(bandwidth);
  fftw_complex* in = fftw_alloc_complex(static_cast<std::size_t>(N) * N);
  fftw_complex* out = fftw_alloc_complex(static_cast<std::size_t>(N) * N);
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    plan = fftw_plan_dft_2d(N, N, in, out, FFTW_FORWARD, FFTW_ESTIMATE);
  }
  std::vector<double> c(static_cast<std::size_t>(N) * N * N);
  for (int j = 0; j < N; ++j)
  {
    std::fill(in[0], in[0] + 2 * static_cast<std::size_t>(N) * N, 0.0);
    const std::vector<double>& d = (*tables)[j].Data();
    for (int l = 0; l < bandwidth; ++l)
    {
      const std::size_t o = WignerTable::Offset(l);
      for (int mp = -l; mp <= l; ++mp)
      {
        const std::size_t row = static_cast<std::size_t>((mp + N) % N) * N;
        const std::size_t base = o + static_cast<std::size_t>(mp + l) * (2 * l + 1);
        for (int m = -l; m <= l; ++m)
        {
          const std::complex<double> v = d[base + m + l] * terms[base + m + l];
          fftw_complex& cell = in[row + (m + N) % N];
          cell[0] += v.real();
          cell[1] += v.imag();
        }
      }
    }
    // sum_m',m S[m'][m] exp(-i (m' alpha_a + m gamma_c)): FFTW's forward transform.
    fftw_execute(plan);
    for (std::size_t i = 0; i < static_cast<std::size_t>(N) * N; ++i)
    {
      c[static_cast<std::size_t>(j) * N * N + i] = out[i][0];
    }
  }
  {
    std::lock_guard<std::mutex> lock(PlannerMutex());
    fftw_destroy_plan(plan);
  }
  fftw_free(in);
  fftw_free(out);
  return c;
}

std::array<double, 3> So3GridAngles(int a, int j, int c, int bandwidth)
{
  const int N = 2 * bandwidth;
  return { { 2.0 * Pi * a / N, Beta(j, bandwidth), 2.0 * Pi * c / N } };
}

std::array<double, 9> EulerZyzMatrix(double alpha, double beta, double gamma)
{
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  // Rz(a) Ry(b) Rz(g)
  return { { ca * cb * cg - sa * sg, -ca * cb * sg - sa * cg, ca * sb, sa * cb * cg + ca * sg,
    -sa * cb * sg + ca * cg, sa * sb, -sb * cg, sb * sg, cb } };
}

} // namespace cw
