#include "cwSsdDescriptor.h"

#include "cwResourceLimits.h"

#include "cwDistanceTransform.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace cw
{

std::array<double, 3> SsdNormalization::Apply(const std::array<double, 3>& p) const
{
  const double d[3] = { p[0] - this->Center[0], p[1] - this->Center[1], p[2] - this->Center[2] };
  std::array<double, 3> g;
  for (int r = 0; r < 3; ++r)
  {
    g[r] = this->Scale *
        (this->Axes[3 * r] * d[0] + this->Axes[3 * r + 1] * d[1] + this->Axes[3 * r + 2] * d[2]) +
      0.5 * this->GridSize;
  }
  return g;
}

SsdNormalization ComputeSsdNormalization(const SurfaceMesh& mesh, const SsdParameters& parameters)
{
  CheckGridSize("SSD grid size", static_cast<uint64_t>(std::max(0, parameters.GridSize)));
  if (parameters.GridSize < 8 || parameters.GridSize > 256 || parameters.GridSize % 2 != 0)
  {
    throw std::invalid_argument("SSD grid size must be even and in 8..256");
  }
  // Moments about a provisional origin (the first point) to limit cancellation.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (!mesh.Points.empty())
  {
    origin = Eigen::Vector3d(mesh.Points[0][0], mesh.Points[0][1], mesh.Points[0][2]);
  }
  double area = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.Triangles)
  {
    const Eigen::Vector3d a =
      Eigen::Vector3d(mesh.Points[t[0]][0], mesh.Points[t[0]][1], mesh.Points[t[0]][2]) - origin;
    const Eigen::Vector3d b =
      Eigen::Vector3d(mesh.Points[t[1]][0], mesh.Points[t[1]][1], mesh.Points[t[1]][2]) - origin;
    const Eigen::Vector3d c =
      Eigen::Vector3d(mesh.Points[t[2]][0], mesh.Points[t[2]][1], mesh.Points[t[2]][2]) - origin;
    const double A = 0.5 * (b - a).cross(c - a).norm();
    if (!(A > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d s = a + b + c;
    area += A;
    first += A / 3.0 * s;
    // Exact second moment of a uniform triangle: A/12 (a a^T + b b^T + c c^T + s s^T).
    second +=
      A / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (!(area > 0.0) || !std::isfinite(area))
  {
    throw std::invalid_argument("the surface has no area (no non-degenerate triangle)");
  }
  const Eigen::Vector3d mean = first / area;
  const Eigen::Matrix3d cov = second / area - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  SsdNormalization n;
  n.GridSize = parameters.GridSize;
  const Eigen::Vector3d centre = mean + origin;
  for (int i = 0; i < 3; ++i)
  {
    n.Center[i] = centre[i];
    // Eigen sorts ascending; the largest variance goes to x.
    const Eigen::Vector3d axis = eig.eigenvectors().col(2 - i);
    n.Variances[i] = std::max(0.0, eig.eigenvalues()[2 - i]);
    for (int j = 0; j < 3; ++j)
    {
      n.Axes[3 * i + j] = axis[j];
    }
  }
  const double meanVariance = n.Variances[0] + n.Variances[1] + n.Variances[2];
  if (!(meanVariance > 0.0))
  {
    throw std::invalid_argument("the surface has no extent");
  }
  n.Scale = 0.5 * parameters.TwiceRmsRadius / std::sqrt(meanVariance);
  return n;
}

SsdRasterization RasterizeSurface(
  const SurfaceMesh& mesh, const SsdNormalization& normalization, const SsdParameters& parameters)
{
  const int n = normalization.GridSize;
  const double h = std::clamp(parameters.SampleSpacing, 1e-3, 1.0);
  std::vector<std::uint8_t> label(static_cast<std::size_t>(n) * n * n, 0);
  std::vector<std::array<double, 3>> g(mesh.Points.size());
  for (std::size_t i = 0; i < g.size(); ++i)
  {
    g[i] = normalization.Apply(mesh.Points[i]);
  }
  const bool anySelected = !mesh.Selected.empty();
  auto mark = [&](const double* p, std::uint8_t value)
  {
    const double x = std::floor(p[0]), y = std::floor(p[1]), z = std::floor(p[2]);
    if (x < 0 || y < 0 || z < 0 || x >= n || y >= n || z >= n)
    {
      return; // clipped: outlying surface beyond the grid
    }
    std::uint8_t& l = label[static_cast<std::size_t>(x) +
      n * (static_cast<std::size_t>(y) + n * static_cast<std::size_t>(z))];
    l = std::max(l, value);
  };
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const std::uint8_t value = anySelected && mesh.Selected[t] ? 2 : 1;
    // Scan the triangle in rows parallel to its longest edge p0p1, towards the opposite
    // vertex p2: about area / h^2 samples, however thin the triangle.
    const std::array<double, 3>* v[3] = { &g[mesh.Triangles[t][0]], &g[mesh.Triangles[t][1]],
      &g[mesh.Triangles[t][2]] };
    double len[3];
    for (int e = 0; e < 3; ++e)
    {
      const auto& a = *v[e];
      const auto& b = *v[(e + 1) % 3];
      len[e] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
        (a[2] - b[2]) * (a[2] - b[2]));
    }
    const int e = static_cast<int>(std::max_element(len, len + 3) - len);
    const auto& p0 = *v[e];
    const auto& p1 = *v[(e + 1) % 3];
    const auto& p2 = *v[(e + 2) % 3];
    double u[3], w[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = p1[k] - p0[k];
      w[k] = p2[k] - p0[k];
    }
    const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2],
                 cz = u[0] * w[1] - u[1] * w[0];
    const double height = len[e] > 0 ? std::sqrt(cx * cx + cy * cy + cz * cz) / len[e] : 0.0;
    if (!std::isfinite(height) || !std::isfinite(len[e]))
    {
      continue;
    }
    const int rows = std::max(1, static_cast<int>(std::ceil(height / h)));
    for (int i = 0; i <= rows; ++i)
    {
      const double s = static_cast<double>(i) / rows;
      double l[3], r[3];
      for (int k = 0; k < 3; ++k)
      {
        l[k] = p0[k] + s * (p2[k] - p0[k]);
        r[k] = p1[k] + s * (p2[k] - p1[k]);
      }
      const double rowLen = (1.0 - s) * len[e];
      const int steps = std::max(1, static_cast<int>(std::ceil(rowLen / h)));
      for (int j = 0; j <= steps; ++j)
      {
        const double a = static_cast<double>(j) / steps;
        const double p[3] = { l[0] + a * (r[0] - l[0]), l[1] + a * (r[1] - l[1]),
          l[2] + a * (r[2] - l[2]) };
        mark(p, value);
      }
    }
  }
  SsdRasterization raster;
  raster.GridSize = n;
  for (std::size_t i = 0; i < label.size(); ++i)
  {
    if (label[i])
    {
      raster.Boundary.push_back(static_cast<std::uint32_t>(i));
      if (label[i] == 2)
      {
        raster.Selected.push_back(static_cast<std::uint32_t>(i));
      }
    }
  }
  return raster;
}

std::vector<float> AxialFlipComponents(const std::vector<float>& grid, int n)
{
  const int h = n / 2;
  const std::size_t m = static_cast<std::size_t>(h) * h * h;
  std::vector<float> out(8 * m);
  const float norm = static_cast<float>(1.0 / std::sqrt(8.0));
  auto at = [&](int x, int y, int z)
  {
    return grid[static_cast<std::size_t>(x) +
      n * (static_cast<std::size_t>(y) + n * static_cast<std::size_t>(z))];
  };
  std::size_t o = 0;
  for (int z = 0; z < h; ++z)
  {
    const int zp = h + z, zm = h - 1 - z;
    for (int y = 0; y < h; ++y)
    {
      const int yp = h + y, ym = h - 1 - y;
      for (int x = 0; x < h; ++x, ++o)
      {
        const int xp = h + x, xm = h - 1 - x;
        // f[s]: bit 0 mirrors x, bit 1 y, bit 2 z.
        float f[8] = { at(xp, yp, zp), at(xm, yp, zp), at(xp, ym, zp), at(xm, ym, zp),
          at(xp, yp, zm), at(xm, yp, zm), at(xp, ym, zm), at(xm, ym, zm) };
        // Walsh-Hadamard butterflies: F[c] = sum_s (-1)^popcount(c & s) f[s].
        for (int bit = 1; bit < 8; bit <<= 1)
        {
          for (int s = 0; s < 8; ++s)
          {
            if (!(s & bit))
            {
              const float a = f[s], b = f[s | bit];
              f[s] = a + b;
              f[s | bit] = a - b;
            }
          }
        }
        for (int c = 0; c < 8; ++c)
        {
          out[c * m + o] = f[c] * norm;
        }
      }
    }
  }
  return out;
}

void WeightSsdGrid(SsdGrid& grid, const std::vector<std::uint32_t>& selected, double weight)
{
  grid.Values.assign(grid.Voxels.size(), 1.0f);
  const double w = std::max(1.0, weight);
  // Both lists are sorted: one merge pass marks the selected voxels.
  std::size_t j = 0;
  std::size_t marked = 0;
  for (std::size_t i = 0; i < grid.Voxels.size() && j < selected.size(); ++i)
  {
    while (j < selected.size() && selected[j] < grid.Voxels[i])
    {
      ++j;
    }
    if (j < selected.size() && selected[j] == grid.Voxels[i])
    {
      grid.Values[i] = static_cast<float>(w);
      ++marked;
    }
  }
  const double rNorm = std::sqrt(
    static_cast<double>(grid.Voxels.size() - marked) + static_cast<double>(marked) * w * w);
  for (float& v : grid.Values)
  {
    v = static_cast<float>(v / rNorm);
  }
}

std::string SsdDistanceTransform::Name() const
{
  const std::string scale = this->Scale == Mean ? "/mean" : "";
  if (this->Type == Squared)
  {
    return "squared" + scale;
  }
  char width[32];
  std::snprintf(width, sizeof(width), "%g", this->Width);
  return std::string(this->Type == Truncated ? "truncated:" : "gaussian:") + width + scale;
}

double SsdDistanceTransform::Apply(double d2) const
{
  switch (this->Type)
  {
    case Truncated:
      return std::min(d2, this->Width * this->Width);
    case Gaussian:
      return -std::expm1(-d2 / (2.0 * this->Width * this->Width));
    case Squared:
    default:
      return d2;
  }
}

SsdDistanceTransform ParseSsdDistanceTransform(const std::string& full)
{
  SsdDistanceTransform t;
  std::string text = full;
  const std::string mean = "/mean";
  if (text.size() > mean.size() && text.compare(text.size() - mean.size(), mean.size(), mean) == 0)
  {
    t.Scale = SsdDistanceTransform::Mean;
    text.resize(text.size() - mean.size());
  }
  if (text == "squared")
  {
    return t;
  }
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "truncated" && kind != "gaussian"))
  {
    throw std::invalid_argument("distance transform '" + full +
      "': expected squared, truncated:W or gaussian:W (W > 0, voxels), each optionally "
      "with /mean");
  }
  t.Type = kind == "truncated" ? SsdDistanceTransform::Truncated : SsdDistanceTransform::Gaussian;
  const std::string width = text.substr(colon + 1);
  char* end = nullptr;
  t.Width = std::strtod(width.c_str(), &end);
  if (width.empty() || end != width.c_str() + width.size() || !(t.Width > 0.0) ||
    !std::isfinite(t.Width))
  {
    throw std::invalid_argument(
      "distance transform '" + full + "': the width W must be a number > 0 (voxels)");
  }
  return t;
}

namespace
{
// R of a /mean grid: its values sum to 1.
void ScaleToUnitSum(std::vector<float>& values)
{
  double sum = 0.0;
  for (float v : values)
  {
    sum += v;
  }
  for (float& v : values)
  {
    v = static_cast<float>(v / sum);
  }
}
} // namespace

SsdGrid ComputeSsdGrid(
  const SsdRasterization& raster, double weight, const SsdDistanceTransform& transform)
{
  const int n = raster.GridSize;
  if (raster.Boundary.empty())
  {
    throw std::invalid_argument("the surface covers no voxel of the grid");
  }
  if (transform.Type != SsdDistanceTransform::Squared &&
    !(transform.Width > 0.0 && std::isfinite(transform.Width)))
  {
    throw std::invalid_argument(
      "distance transform " + transform.Name() + ": the width must be > 0 voxels");
  }
  const std::size_t total = static_cast<std::size_t>(n) * n * n;
  std::vector<std::uint8_t> site(total, 0);
  for (auto i : raster.Boundary)
  {
    site[i] = 1;
  }
  SsdGrid g;
  g.GridSize = n;
  g.Voxels = raster.Boundary;
  WeightSsdGrid(g, raster.Selected, weight);
  const bool squared = transform.Type == SsdDistanceTransform::Squared;
  // Squared distances between voxel centres are integers (exact in float, at most 3 n^2): a
  // bounded transform is applied once per value, then looked up per voxel (the index applies
  // it to every model's 262,144 voxels, a search to every candidate it re-ranks).
  std::vector<float> table;
  float cap = std::numeric_limits<float>::infinity();
  if (!squared)
  {
    table.resize(3 * static_cast<std::size_t>(n) * n + 1);
    for (std::size_t d2 = 0; d2 < table.size(); ++d2)
    {
      table[d2] = static_cast<float>(transform.Apply(static_cast<double>(d2)));
    }
    // Where the table no longer changes (a truncated E at W^2, a Gaussian where it rounds to
    // 1), the distance transform need not search further: capped there, E is the same.
    std::size_t flat = table.size() - 1;
    while (flat > 0 && table[flat - 1] == table.back())
    {
      --flat;
    }
    cap = static_cast<float>(flat);
  }
  g.E = SquaredDistanceTransform(site, n, n, n, cap);
  if (!squared)
  {
    // Every value is an integer from 0 to the cap (exact squared distances; not +infinity,
    // since the boundary is not empty), and the cap indexes the table.
    const auto last = static_cast<std::int32_t>(table.size() - 1);
    for (float& v : g.E)
    {
      v = table[std::min(static_cast<std::int32_t>(v), last)];
    }
  }
  // ||E||^2 in 8 interleaved partial sums, added pairwise: a fixed order (the same result on
  // every run and machine) that vectorizes, where one running sum waits on every addition.
  constexpr std::size_t Lanes = 8;
  std::array<double, Lanes> partial{};
  std::size_t i = 0;
  for (; i + Lanes <= g.E.size(); i += Lanes)
  {
    for (std::size_t l = 0; l < Lanes; ++l)
    {
      partial[l] += static_cast<double>(g.E[i + l]) * g.E[i + l];
    }
  }
  for (; i < g.E.size(); ++i)
  {
    partial[i % Lanes] += static_cast<double>(g.E[i]) * g.E[i];
  }
  for (std::size_t half = Lanes / 2; half > 0; half /= 2)
  {
    for (std::size_t l = 0; l < half; ++l)
    {
      partial[l] += partial[l + half];
    }
  }
  const double eNorm2 = partial[0];
  if (transform.Scale == SsdDistanceTransform::Mean)
  {
    ScaleToUnitSum(g.Values);
    return g;
  }
  const double eScale = eNorm2 > 0 ? 1.0 / std::sqrt(eNorm2) : 1.0;
  for (float& v : g.E)
  {
    v = static_cast<float>(v * eScale);
  }
  return g;
}

SsdDescriptor ToComponents(const SsdGrid& grid)
{
  const int n = grid.GridSize;
  std::vector<float> r(static_cast<std::size_t>(n) * n * n, 0.0f);
  for (std::size_t i = 0; i < grid.Voxels.size(); ++i)
  {
    r[grid.Voxels[i]] = grid.Values[i];
  }
  SsdDescriptor d;
  d.GridSize = n;
  d.R = AxialFlipComponents(r, n);
  d.E = AxialFlipComponents(grid.E, n);
  return d;
}

SsdDescriptor ComputeSsdDescriptor(const SsdRasterization& raster, double weight)
{
  return ToComponents(ComputeSsdGrid(raster, weight));
}

namespace
{
// The voxels under each of the 8 flips, flip s at [s * m, (s + 1) * m): index arithmetic once
// per voxel (its coordinates), not once per voxel and flip.
std::vector<std::uint32_t> FlippedVoxels(const std::vector<std::uint32_t>& voxels, int n)
{
  const std::size_t m = voxels.size();
  std::vector<std::uint32_t> out(8 * m);
  const auto un = static_cast<std::uint32_t>(n);
  for (std::size_t i = 0; i < m; ++i)
  {
    const std::uint32_t v = voxels[i];
    const std::uint32_t x = v % un, y = (v / un) % un, z = v / (un * un);
    // The shift of the index when each axis is reflected about the grid centre (bit k of the
    // flip reflects axis k).
    const std::int64_t dx = static_cast<std::int64_t>(un - 1 - x) - x;
    const std::int64_t dy = (static_cast<std::int64_t>(un - 1 - y) - y) * un;
    const std::int64_t dz = (static_cast<std::int64_t>(un - 1 - z) - z) * un * un;
    for (int f = 0; f < 8; ++f)
    {
      out[f * m + i] =
        static_cast<std::uint32_t>(v + (f & 1 ? dx : 0) + (f & 2 ? dy : 0) + (f & 4 ? dz : 0));
    }
  }
  return out;
}

// sum_i values[i] * e[flipped[i]], i in order (the sums SsdDistance always took).
inline double Gather(const std::vector<float>& values, const std::uint32_t* flipped, const float* e)
{
  double d = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    d += static_cast<double>(values[i]) * e[flipped[i]];
  }
  return d;
}

void CheckSameSize(const SsdGrid& a, const SsdGrid& b)
{
  if (a.GridSize != b.GridSize)
  {
    throw std::invalid_argument("SSD grids of different sizes");
  }
}
} // namespace

SsdFlippedQuery::SsdFlippedQuery(const SsdGrid& a)
  : Query(a)
  , Flipped(FlippedVoxels(a.Voxels, a.GridSize))
{
}

FlipDistance SsdFlippedQuery::Distance(const SsdGrid& b) const
{
  CheckSameSize(this->Query, b);
  const std::vector<std::uint32_t> flippedB = FlippedVoxels(b.Voxels, b.GridSize);
  const std::size_t ma = this->Query.Voxels.size(), mb = b.Voxels.size();
  FlipDistance best;
  best.Distance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 8; ++s)
  {
    double d = Gather(this->Query.Values, this->Flipped.data() + s * ma, b.E.data());
    // Continues the same sum (not a second one added): the order SsdDistance always had.
    for (std::size_t i = 0; i < mb; ++i)
    {
      d += static_cast<double>(b.Values[i]) * this->Query.E[flippedB[s * mb + i]];
    }
    if (d < best.Distance)
    {
      best.Distance = d;
      best.Flip = s;
    }
  }
  return best;
}

double SsdFlippedQuery::LowerBound(const SsdGrid& b) const
{
  CheckSameSize(this->Query, b);
  const std::vector<std::uint32_t> flippedB = FlippedVoxels(b.Voxels, b.GridSize);
  const std::size_t mb = b.Voxels.size();
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 8; ++s)
  {
    best = std::min(best, Gather(b.Values, flippedB.data() + s * mb, this->Query.E.data()));
  }
  return best;
}

FlipDistance SsdDistance(const SsdGrid& a, const SsdGrid& b)
{
  CheckSameSize(a, b);
  return SsdFlippedQuery(a).Distance(b);
}

SsdGrid WithDistanceTransform(const SsdGrid& grid, const SsdDistanceTransform& transform)
{
  SsdRasterization raster;
  raster.GridSize = grid.GridSize;
  raster.Boundary = grid.Voxels;
  SsdGrid out = ComputeSsdGrid(raster, 1.0, transform);
  out.Values = grid.Values;
  if (transform.Scale == SsdDistanceTransform::Mean)
  {
    ScaleToUnitSum(out.Values);
  }
  return out;
}

double SsdDistanceLowerBound(const SsdGrid& a, const SsdGrid& b)
{
  CheckSameSize(a, b);
  return SsdFlippedQuery(a).LowerBound(b);
}

SsdDescriptor ComputeSsdDescriptor(
  const SurfaceMesh& mesh, const SsdParameters& parameters, SsdRasterization* rasterOut)
{
  const SsdNormalization n = ComputeSsdNormalization(mesh, parameters);
  SsdRasterization raster = RasterizeSurface(mesh, n, parameters);
  SsdDescriptor d = ComputeSsdDescriptor(raster, parameters.Weight);
  if (rasterOut)
  {
    *rasterOut = std::move(raster);
  }
  return d;
}

std::array<double, 8> ComponentDots(const SsdDescriptor& a, const SsdDescriptor& b)
{
  if (a.GridSize != b.GridSize || a.R.size() != b.R.size())
  {
    throw std::invalid_argument("SSD descriptors of different grid sizes");
  }
  std::array<double, 8> p{};
  const std::size_t m = a.ComponentSize();
  for (int c = 0; c < 8; ++c)
  {
    const float* ra = a.RComponent(c);
    const float* ea = a.EComponent(c);
    const float* rb = b.RComponent(c);
    const float* eb = b.EComponent(c);
    double sum = 0.0;
    for (std::size_t i = 0; i < m; ++i)
    {
      sum += static_cast<double>(ra[i]) * eb[i] + static_cast<double>(ea[i]) * rb[i];
    }
    p[c] = sum;
  }
  return p;
}

FlipDistance MinimumOverFlips(const std::array<double, 8>& p)
{
  FlipDistance best;
  best.Distance = std::numeric_limits<double>::infinity();
  for (int s = 0; s < 8; ++s)
  {
    double d = 0.0;
    for (int c = 0; c < 8; ++c)
    {
      d += FlipSign(c, s) * p[c];
    }
    if (d < best.Distance)
    {
      best.Distance = d;
      best.Flip = s;
    }
  }
  return best;
}

FlipDistance SsdDistance(const SsdDescriptor& a, const SsdDescriptor& b)
{
  return MinimumOverFlips(ComponentDots(a, b));
}

} // namespace cw
