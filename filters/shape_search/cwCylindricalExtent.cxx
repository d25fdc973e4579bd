#include "cwCylindricalExtent.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace cw
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
} // namespace

std::vector<double> CylindricalExtentImage(
  const std::vector<std::uint32_t>& boundary, int gridSize, int axis, bool inner)
{
  if (gridSize < 2 || axis < 0 || axis > 2)
  {
    throw std::invalid_argument("cylindrical extent: grid size >= 2 and axis 0, 1 or 2");
  }
  if (boundary.empty())
  {
    throw std::invalid_argument("cylindrical extent: the rasterization is empty (no boundary "
                                "voxel): the model has no surface inside the grid");
  }
  const int H = CylindricalExtentHeights, A = CylindricalExtentAngles;
  const std::size_t n = static_cast<std::size_t>(gridSize);
  const double c = gridSize / 2.0;
  std::vector<double> image(static_cast<std::size_t>(H) * A, 0.0);
  for (const std::uint32_t v : boundary)
  {
    const double p[3] = { static_cast<double>(v % n) + 0.5 - c,
      static_cast<double>((v / n) % n) + 0.5 - c, static_cast<double>(v / (n * n)) + 0.5 - c };
    const double t = p[axis], x = p[(axis + 1) % 3], y = p[(axis + 2) % 3];
    const int h = std::min(H - 1, std::max(0, static_cast<int>((t + c) / gridSize * H)));
    // Angle cells centred on multiples of 2 pi / A, so that mirrors and quarter turns of the
    // frame (which map voxel centres on the diagonals onto each other) map cells onto cells.
    const int a = static_cast<int>(std::floor((std::atan2(y, x) + Pi) / (2.0 * Pi) * A + 0.5)) % A;
    double& cell = image[static_cast<std::size_t>(h) * A + a];
    const double r = std::sqrt(x * x + y * y) / c; // < sqrt(2): the inner value 2 - r > 0
    cell = std::max(cell, inner ? 2.0 - r : r);
  }
  return image;
}

std::vector<float> LowFourierMagnitudes(
  const std::vector<double>& image, int heights, int angles, int frequencies)
{
  if (heights < 2 || angles < 2 || image.size() != static_cast<std::size_t>(heights) * angles ||
    frequencies < 1 || frequencies > heights / 2 || frequencies > angles / 2)
  {
    throw std::invalid_argument("low Fourier magnitudes: a heights x angles image and "
                                "1 <= frequencies <= half of either");
  }
  // Along the angle first: row h's coefficients e^{-2 pi i v a / A} for v in 0..F-1 ...
  const int F = frequencies;
  std::vector<std::complex<double>> rows(static_cast<std::size_t>(heights) * F);
  for (int h = 0; h < heights; ++h)
  {
    const double* row = image.data() + static_cast<std::size_t>(h) * angles;
    for (int v = 0; v < F; ++v)
    {
      std::complex<double> s = 0.0;
      for (int a = 0; a < angles; ++a)
      {
        if (row[a] != 0.0)
        {
          s += row[a] * std::polar(1.0, -2.0 * Pi * v * a / angles);
        }
      }
      rows[static_cast<std::size_t>(h) * F + v] = s;
    }
  }
  // ... then along the height, for +v and for -v (the conjugate of the row sums of +v, as the
  // image is real): F(u, v) and F(u, -v).
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(F) * F);
  const double size = static_cast<double>(heights) * angles;
  for (int u = 0; u < F; ++u)
  {
    for (int v = 0; v < F; ++v)
    {
      std::complex<double> plus = 0.0, minus = 0.0;
      for (int h = 0; h < heights; ++h)
      {
        const std::complex<double> e = std::polar(1.0, -2.0 * Pi * u * h / heights);
        const std::complex<double>& r = rows[static_cast<std::size_t>(h) * F + v];
        plus += e * r;
        minus += e * std::conj(r);
      }
      out.push_back(static_cast<float>((std::abs(plus) + std::abs(minus)) / 2.0 / size));
    }
  }
  return out;
}

std::vector<float> ComputeCylindricalExtent(
  const std::vector<std::uint32_t>& boundary, int gridSize, const CylindricalExtentParameters& p)
{
  if (p.Frequencies < 1 || p.Frequencies > 32)
  {
    throw std::invalid_argument("cylindrical extent: frequencies in 1..32");
  }
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(p.Size()));
  for (int image = 0; image < (p.Inner ? 6 : 3); ++image)
  {
    const auto m =
      LowFourierMagnitudes(CylindricalExtentImage(boundary, gridSize, image % 3, image >= 3),
        CylindricalExtentHeights, CylindricalExtentAngles, p.Frequencies);
    out.insert(out.end(), m.begin(), m.end());
  }
  return out;
}

double CylindricalExtentDistance(const float* a, const float* b, std::size_t size)
{
  double s = 0.0;
  for (std::size_t k = 0; k < size; ++k)
  {
    s += std::abs(static_cast<double>(a[k]) - b[k]);
  }
  return s;
}

} // namespace cw
