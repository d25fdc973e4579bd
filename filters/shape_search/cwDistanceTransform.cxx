#include "cwDistanceTransform.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

namespace
{
constexpr int Block = 64; // lanes that stop together: a far corner keeps only its block going

// min(o, min(lo, hi) + k2) over one block of Block lanes; returns the block's largest value.
// Written so that it vectorizes without -ffast-math (elementwise min/max, an explicit tree
// for the largest).
inline float BlockStep(float* o, const float* lo, const float* hi, float k2)
{
  float v[Block];
  for (int x = 0; x < Block; ++x)
  {
    v[x] = std::min(o[x], std::min(lo[x], hi[x]) + k2);
    o[x] = v[x];
  }
  for (int half = Block / 2; half >= 4; half /= 2)
  {
    for (int x = 0; x < half; ++x)
    {
      v[x] = std::max(v[x], v[x + half]);
    }
  }
  return std::max(std::max(v[0], v[1]), std::max(v[2], v[3]));
}

// One pass of the transform over `rows` rows of `width` values (row r at in + r * stride):
// out[r][x] = min_p (in[p][x] + (r - p)^2), taken across rows for a block of x at once (x is
// contiguous). finite[p] says whether row p holds any finite value (a row of +infinity adds
// nothing). For each output block the rows are visited nearest first and the search stops at
// distance k once k^2 reaches the block's largest value, or the cap: every farther row adds
// at least k^2. Values are integers below 2^24 (or +infinity), so every sum and minimum is
// exact in float: the result is the exact minimum (as the parabola envelope's,
// SquaredDistanceTransform1D) wherever that is below the cap, and at least the cap elsewhere.
void EnvelopeAcrossRows(const float* in, std::size_t stride, int rows, int width,
  const std::vector<char>& finite, float cap, float* out)
{
  const float inf = std::numeric_limits<float>::infinity();
  for (int r = 0; r < rows; ++r)
  {
    float* o = out + static_cast<std::size_t>(width) * r;
    if (finite[r])
    {
      std::copy_n(in + stride * r, width, o);
    }
    else
    {
      std::fill_n(o, width, inf);
    }
    const int reach = std::max(r, rows - 1 - r);
    for (int x0 = 0; x0 < width; x0 += Block)
    {
      const int w = std::min(Block, width - x0);
      float* ob = o + x0;
      float largest = 0.0f;
      for (int x = 0; x < w; ++x)
      {
        largest = std::max(largest, ob[x]);
      }
      for (int k = 1; k <= reach; ++k)
      {
        const float k2 = static_cast<float>(k) * static_cast<float>(k);
        if (!(k2 < std::min(largest, cap)))
        {
          break;
        }
        const bool below = r - k >= 0 && finite[r - k];
        const bool above = r + k < rows && finite[r + k];
        if (!below && !above)
        {
          continue;
        }
        // A missing row is stood in for by the block itself: min(o, o + k^2) = o.
        const float* lo = below ? in + stride * (r - k) + x0 : ob;
        const float* hi = above ? in + stride * (r + k) + x0 : ob;
        if (w == Block)
        {
          largest = BlockStep(ob, lo, hi, k2);
          continue;
        }
        largest = 0.0f;
        for (int x = 0; x < w; ++x)
        {
          ob[x] = std::min(ob[x], std::min(lo[x], hi[x]) + k2);
          largest = std::max(largest, ob[x]);
        }
      }
    }
  }
}
} // namespace

std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& site, int nx, int ny, int nz)
{
  return SquaredDistanceTransform(site, nx, ny, nz, std::numeric_limits<float>::infinity());
}

std::vector<float> SquaredDistanceTransform(
  const std::vector<std::uint8_t>& site, int nx, int ny, int nz, float cap)
{
  // Separable (Felzenszwalb & Huttenlocher): the exact 1D transform along x, then along y of
  // that, then along z. Along x the input is binary, so the 1D transform is the squared
  // distance to the nearest site on the line (two sweeps). Along y and z the minimum is taken
  // across rows of x (EnvelopeAcrossRows), which vectorizes, its search bounded by the
  // distances found and the cap. Capping is exact: a value at or above the cap after one pass
  // can only give values at or above it after the next. The re-rank of a search computes one
  // transform per candidate it cannot prune: this is the search's inner loop (issue 22).
  const float inf = std::numeric_limits<float>::infinity();
  const std::size_t total = static_cast<std::size_t>(nx) * ny * nz;
  std::vector<float> grid(total, inf);
  if (total == 0)
  {
    return grid;
  }
  const std::size_t slab = static_cast<std::size_t>(nx) * ny;
  // x lines.
  std::vector<char> lineFinite(static_cast<std::size_t>(ny) * nz, 0);
  for (std::size_t line = 0; line < lineFinite.size(); ++line)
  {
    const std::uint8_t* s = site.data() + static_cast<std::size_t>(nx) * line;
    float* g = grid.data() + static_cast<std::size_t>(nx) * line;
    int last = -1;
    for (int x = 0; x < nx; ++x)
    {
      if (s[x])
      {
        last = x;
      }
      if (last >= 0)
      {
        g[x] = static_cast<float>(x - last) * static_cast<float>(x - last);
      }
    }
    if (last < 0)
    {
      continue; // no site on this line: +infinity throughout
    }
    lineFinite[line] = 1;
    int next = -1;
    for (int x = nx - 1; x >= 0; --x)
    {
      if (s[x])
      {
        next = x;
      }
      if (next >= 0)
      {
        g[x] = std::min(g[x], static_cast<float>(next - x) * static_cast<float>(next - x));
      }
    }
  }
  // y: within each z slab, across its rows. A slab with a site is finite throughout after it.
  std::vector<char> slabFinite(nz, 0);
  std::vector<float> scratch(std::max(slab, static_cast<std::size_t>(nx) * nz));
  for (int z = 0; z < nz; ++z)
  {
    const std::vector<char> finite(lineFinite.begin() + static_cast<std::ptrdiff_t>(ny) * z,
      lineFinite.begin() + static_cast<std::ptrdiff_t>(ny) * (z + 1));
    if (std::find(finite.begin(), finite.end(), 1) == finite.end())
    {
      continue;
    }
    slabFinite[z] = 1;
    float* base = grid.data() + slab * z;
    EnvelopeAcrossRows(base, nx, ny, nx, finite, cap, scratch.data());
    std::copy_n(scratch.data(), slab, base);
  }
  if (std::find(slabFinite.begin(), slabFinite.end(), 1) == slabFinite.end())
  {
    return grid; // no site at all: +infinity everywhere
  }
  // z: for each y, across the x rows of the slabs; capped values become the cap.
  for (int y = 0; y < ny; ++y)
  {
    float* base = grid.data() + static_cast<std::size_t>(nx) * y;
    EnvelopeAcrossRows(base, slab, nz, nx, slabFinite, cap, scratch.data());
    for (int z = 0; z < nz; ++z)
    {
      const float* from = scratch.data() + static_cast<std::size_t>(nx) * z;
      float* to = base + slab * z;
      for (int x = 0; x < nx; ++x)
      {
        to[x] = std::min(from[x], cap);
      }
    }
  }
  return grid;
}

} // namespace cw
