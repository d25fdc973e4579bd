#include "cwAxisPermutation.h"

#include <algorithm>

namespace cw
{

const std::array<std::array<int, 3>, 6>& AxisPermutations()
{
  static const std::array<std::array<int, 3>, 6> permutations = { {
    { { 0, 1, 2 } },
    { { 1, 0, 2 } },
    { { 0, 2, 1 } },
    { { 2, 1, 0 } },
    { { 1, 2, 0 } },
    { { 2, 0, 1 } },
  } };
  return permutations;
}

int PermutedComponent(int c, const std::array<int, 3>& p)
{
  int out = 0;
  for (int k = 0; k < 3; ++k)
  {
    out |= ((c >> p[k]) & 1) << k;
  }
  return out;
}

void PermuteOctantBlock(const float* in, int h, const std::array<int, 3>& p, float* out)
{
  const std::size_t H = static_cast<std::size_t>(h);
  const std::size_t stride[3] = { 1, H, H * H };
  // u is the new voxel; v[p[k]] = u[k], so stepping u[k] steps v along axis p[k].
  const std::size_t step[3] = { stride[p[0]], stride[p[1]], stride[p[2]] };
  std::size_t o = 0;
  for (std::size_t z = 0; z < H; ++z)
  {
    for (std::size_t y = 0; y < H; ++y)
    {
      const float* row = in + y * step[1] + z * step[2];
      for (std::size_t x = 0; x < H; ++x)
      {
        out[o++] = row[x * step[0]];
      }
    }
  }
}

SsdDescriptor PermuteAxes(const SsdDescriptor& d, const std::array<int, 3>& p)
{
  SsdDescriptor out;
  out.GridSize = d.GridSize;
  const std::size_t D = d.ComponentSize();
  out.R.assign(d.R.size(), 0.0f);
  out.E.assign(d.E.size(), 0.0f);
  for (int c = 0; c < 8; ++c)
  {
    const std::size_t to = static_cast<std::size_t>(PermutedComponent(c, p)) * D;
    if (d.R.size() == 8 * D)
    {
      PermuteOctantBlock(d.RComponent(c), d.GridSize / 2, p, out.R.data() + to);
    }
    if (d.E.size() == 8 * D)
    {
      PermuteOctantBlock(d.EComponent(c), d.GridSize / 2, p, out.E.data() + to);
    }
  }
  return out;
}

std::array<double, 3> BoundaryAxisVariances(const SsdGrid& grid)
{
  std::array<double, 3> v{ { 0, 0, 0 } };
  const std::uint32_t n = static_cast<std::uint32_t>(grid.GridSize);
  if (grid.Voxels.empty() || n == 0)
  {
    return v;
  }
  const double c = 0.5 * n;
  for (std::uint32_t i : grid.Voxels)
  {
    const double x = i % n + 0.5 - c, y = (i / n) % n + 0.5 - c, z = i / (n * n) + 0.5 - c;
    v[0] += x * x;
    v[1] += y * y;
    v[2] += z * z;
  }
  for (auto& a : v)
  {
    a /= static_cast<double>(grid.Voxels.size());
  }
  return v;
}

unsigned NearDegeneratePermutations(const std::array<double, 3>& variances, double ratio)
{
  auto near = [&](int i, int j)
  {
    if (i == j)
    {
      return true;
    }
    const double lo = std::min(variances[i], variances[j]);
    const double hi = std::max(variances[i], variances[j]);
    return hi > 0.0 && lo / hi >= ratio;
  };
  unsigned mask = 1;
  const auto& all = AxisPermutations();
  for (std::size_t k = 1; k < all.size(); ++k)
  {
    const auto& p = all[k];
    if (near(0, p[0]) && near(1, p[1]) && near(2, p[2]))
    {
      mask |= 1u << k;
    }
  }
  return mask;
}

} // namespace cw
