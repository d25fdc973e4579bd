#include "cwDistanceTransform.h"

#include <cmath>
#include <limits>

namespace cw
{

void SquaredDistanceTransform1D(const float* f, float* d, int n, int* v, double* z)
{
  const double inf = std::numeric_limits<double>::infinity();
  // Lower envelope of the parabolas rooted at the finite samples; infinite samples have no
  // parabola (skipping them keeps the intersection arithmetic finite). f holds integers below
  // 2^24 and q - p <= 2^10, so each breakpoint s is a ratio of small integers: when it is an
  // integer it is exact in double, otherwise it is far (>= 1 / 2^11) from every integer, so
  // the comparisons below are decided exactly and d is the exact minimum.
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    if (std::isinf(f[q]))
    {
      continue;
    }
    const double fq = static_cast<double>(f[q]) + static_cast<double>(q) * q;
    double s = -inf;
    while (k >= 0)
    {
      const int p = v[k];
      s = (fq - (static_cast<double>(f[p]) + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k])
      {
        break;
      }
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -inf : s;
    z[k + 1] = inf;
  }
  if (k < 0)
  {
    for (int q = 0; q < n; ++q)
    {
      d[q] = std::numeric_limits<float>::infinity();
    }
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q)
  {
    while (z[j + 1] < q)
    {
      ++j;
    }
    const int p = v[j];
    d[q] = static_cast<float>(static_cast<double>(f[p]) + static_cast<double>(q - p) * (q - p));
  }
}

std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& site, int nx, int ny, int nz)
{
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t total = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<float> grid(total);
  for (std::size_t i = 0; i < total; ++i)
  {
    grid[i] = site[i] ? 0.0f : inf;
  }
  const int nmax = nx > ny ? (nx > nz ? nx : nz) : (ny > nz ? ny : nz);
  std::vector<float> f(nmax), d(nmax);
  std::vector<double> z(nmax + 1);
  std::vector<int> v(nmax);
  // x lines are contiguous: transform in place.
  for (int zz = 0; zz < nz; ++zz)
  {
    for (int y = 0; y < ny; ++y)
    {
      float* line =
        grid.data() + static_cast<std::size_t>(nx) * (y + static_cast<std::size_t>(ny) * zz);
      SquaredDistanceTransform1D(line, d.data(), nx, v.data(), z.data());
      for (int x = 0; x < nx; ++x)
      {
        line[x] = d[x];
      }
    }
  }
  // y lines, stride nx.
  for (int zz = 0; zz < nz; ++zz)
  {
    for (int x = 0; x < nx; ++x)
    {
      float* base = grid.data() + x + static_cast<std::size_t>(nx) * ny * zz;
      for (int y = 0; y < ny; ++y)
      {
        f[y] = base[static_cast<std::size_t>(nx) * y];
      }
      SquaredDistanceTransform1D(f.data(), d.data(), ny, v.data(), z.data());
      for (int y = 0; y < ny; ++y)
      {
        base[static_cast<std::size_t>(nx) * y] = d[y];
      }
    }
  }
  // z lines, stride nx * ny.
  const std::size_t slab = static_cast<std::size_t>(nx) * ny;
  for (int y = 0; y < ny; ++y)
  {
    for (int x = 0; x < nx; ++x)
    {
      float* base = grid.data() + x + static_cast<std::size_t>(nx) * y;
      for (int zz = 0; zz < nz; ++zz)
      {
        f[zz] = base[slab * zz];
      }
      SquaredDistanceTransform1D(f.data(), d.data(), nz, v.data(), z.data());
      for (int zz = 0; zz < nz; ++zz)
      {
        base[slab * zz] = d[zz];
      }
    }
  }
  return grid;
}

} // namespace cw
