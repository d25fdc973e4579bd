// Shape search (Funkhouser et al. 2004, sections 5, 7.2, 7.3): the exact distance transform,
// the SSD descriptor's invariants (self-distance 0, rotation / translation / scale of the
// query), part-in-whole weighting (Fig. 6, with synthetic chairs), compression, D2, the
// retrieval scores, the index (incremental, resumable after an interruption) and search.
#include "cwDistanceTransform.h"
#include "cwRetrievalEvaluation.h"
#include "cwShapeDistribution.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"
#include "cwSsdCompression.h"
#include "cwSsdDescriptor.h"
#include "cwTestUtil.h"
#include "vtkCwSsdDescriptor.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <set>

namespace
{

using Box = std::array<double, 6>; // x0 y0 z0 x1 y1 z1

/// Appends an axis-aligned box (12 triangles) to a mesh; its faces selected or not.
void AddBox(cw::SurfaceMesh& m, const Box& b, bool selected = false)
{
  const auto base = static_cast<std::uint32_t>(m.Points.size());
  for (int i = 0; i < 8; ++i)
  {
    m.Points.push_back({ { i & 1 ? b[3] : b[0], i & 2 ? b[4] : b[1], i & 4 ? b[5] : b[2] } });
  }
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& q : quads)
  {
    m.Triangles.push_back({ { base + q[0], base + q[1], base + q[2] } });
    m.Triangles.push_back({ { base + q[0], base + q[2], base + q[3] } });
  }
  if (selected || !m.Selected.empty())
  {
    m.Selected.resize(m.Triangles.size() - 12, 0);
    m.Selected.resize(m.Triangles.size(), selected ? 1 : 0);
  }
}

cw::SurfaceMesh Boxes(const std::vector<Box>& boxes)
{
  cw::SurfaceMesh m;
  for (const auto& b : boxes)
  {
    AddBox(m, b);
  }
  return m;
}

/// An asymmetric object with well separated principal variances: a long bar, a plate at
/// one end, a post off-centre.
cw::SurfaceMesh Asymmetric()
{
  return Boxes(
    { { 0, 0, 0, 4, 0.6, 0.4 }, { 3.2, 0, 0, 4, 2.0, 0.3 }, { 0.5, 0.1, 0.4, 0.9, 0.5, 1.3 } });
}

/// Another one, for scale: what "different" looks like.
cw::SurfaceMesh Different()
{
  return Boxes({ { 0, 0, 0, 3, 1.2, 0.4 }, { 0, 0, 0.4, 0.5, 1.2, 2.0 } });
}

cw::SurfaceMesh Transformed(cw::SurfaceMesh m, const Eigen::Matrix3d& rotation, double scale,
  const Eigen::Vector3d& translation)
{
  for (auto& p : m.Points)
  {
    const Eigen::Vector3d q = scale * (rotation * Eigen::Vector3d(p[0], p[1], p[2])) + translation;
    p = { { q[0], q[1], q[2] } };
  }
  return m;
}

cw::SsdGrid Grid(const cw::SurfaceMesh& m, double weight = 10.0)
{
  cw::SsdParameters p;
  p.Weight = weight;
  const auto n = cw::ComputeSsdNormalization(m, p);
  return cw::ComputeSsdGrid(cw::RasterizeSurface(m, n, p), weight);
}

std::vector<float> BruteForceEdt(const std::vector<std::uint8_t>& site, int nx, int ny, int nz)
{
  std::vector<float> d(site.size(), std::numeric_limits<float>::infinity());
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        for (int c = 0; c < nz; ++c)
          for (int b = 0; b < ny; ++b)
            for (int a = 0; a < nx; ++a)
              if (site[a + nx * (b + ny * c)])
              {
                float& v = d[x + nx * (y + ny * z)];
                v = std::min(
                  v, static_cast<float>((x - a) * (x - a) + (y - b) * (y - b) + (z - c) * (z - c)));
              }
  return d;
}

/// Writes a mesh as OBJ text (for index tests).
void WriteObj(const std::string& path, const cw::SurfaceMesh& m)
{
  std::ofstream out(path);
  for (const auto& p : m.Points)
  {
    out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  }
  for (const auto& t : m.Triangles)
  {
    out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
}

} // namespace

// ---------------------------------------------------------------------------------------------
// Exact squared EDT

TEST(DistanceTransform, MatchesBruteForceOnSmallGrids)
{
  std::mt19937 rng(7);
  const int sizes[][3] = { { 1, 1, 1 }, { 7, 1, 1 }, { 5, 6, 7 }, { 9, 9, 9 }, { 12, 3, 10 } };
  for (const auto& s : sizes)
  {
    for (double density : { 0.0, 0.002, 0.03, 0.3, 1.0 })
    {
      std::bernoulli_distribution site(density);
      std::vector<std::uint8_t> grid(static_cast<std::size_t>(s[0]) * s[1] * s[2]);
      for (auto& g : grid)
      {
        g = site(rng);
      }
      if (density == 0.002)
      {
        std::fill(grid.begin(), grid.end(), 0);
        grid[grid.size() - 1] = 1; // a single site in a corner: the longest distances
      }
      const auto fast = cw::SquaredDistanceTransform(grid, s[0], s[1], s[2]);
      const auto slow = BruteForceEdt(grid, s[0], s[1], s[2]);
      ASSERT_EQ(fast.size(), slow.size());
      for (std::size_t i = 0; i < fast.size(); ++i)
      {
        ASSERT_EQ(fast[i], slow[i])
          << s[0] << "x" << s[1] << "x" << s[2] << " density " << density << " voxel " << i;
      }
    }
  }
}

TEST(DistanceTransform, OneDimensionalEnvelopeWithInfinities)
{
  const float inf = std::numeric_limits<float>::infinity();
  const float f[6] = { inf, 4, inf, inf, 0, inf };
  float d[6];
  int v[6];
  double z[7];
  cw::SquaredDistanceTransform1D(f, d, 6, v, z);
  const float expect[6] = { 5, 4, 4, 1, 0, 1 };
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_EQ(d[i], expect[i]) << i;
  }
}

// The vectorized row envelope (issue 22 item 3: the re-rank's inner loop) against the scalar
// parabola envelope of each line along x, then y, then z (the transform as it was), on a
// 64^3 grid holding a surface (a sphere shell and a box, as the descriptor sees a model) plus
// scattered sites, and on grids whose x rows are not whole blocks of 64. Capped transforms are
// min(d^2, cap) of the full one.
TEST(DistanceTransform, RowEnvelopeEqualsTheLineByLineEnvelopeAndCapsExactly)
{
  const float inf = std::numeric_limits<float>::infinity();
  auto lineByLine = [&](const std::vector<std::uint8_t>& site, int nx, int ny, int nz)
  {
    std::vector<float> g(site.size());
    for (std::size_t i = 0; i < g.size(); ++i)
      g[i] = site[i] ? 0.0f : inf;
    const int dims[3] = { nx, ny, nz };
    const std::size_t strides[3] = { 1, static_cast<std::size_t>(nx),
      static_cast<std::size_t>(nx) * ny };
    const int nmax = std::max({ nx, ny, nz });
    std::vector<float> f(nmax), d(nmax);
    std::vector<int> v(nmax);
    std::vector<double> z(nmax + 1);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (std::size_t start = 0; start < g.size(); ++start)
      {
        // start is the first voxel of a line along `axis` when its coordinate there is 0.
        if ((start / strides[axis]) % dims[axis] != 0)
          continue;
        for (int k = 0; k < dims[axis]; ++k)
          f[k] = g[start + k * strides[axis]];
        cw::SquaredDistanceTransform1D(f.data(), d.data(), dims[axis], v.data(), z.data());
        for (int k = 0; k < dims[axis]; ++k)
          g[start + k * strides[axis]] = d[k];
      }
    }
    return g;
  };
  std::mt19937 rng(11);
  const int sizes[][3] = { { 64, 64, 64 }, { 70, 33, 20 }, { 20, 40, 9 }, { 1, 64, 3 } };
  for (const auto& s : sizes)
  {
    const int nx = s[0], ny = s[1], nz = s[2];
    std::vector<std::uint8_t> site(static_cast<std::size_t>(nx) * ny * nz, 0);
    std::bernoulli_distribution scatter(0.0005);
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x)
        {
          const double r = std::hypot(x - 0.4 * nx, y - 0.5 * ny, z - 0.45 * nz);
          const bool shell = std::abs(r - 0.25 * std::min({ nx, ny, nz })) < 0.5;
          const bool box = x >= nx / 2 && x < nx / 2 + 5 && y == ny / 4 && z >= nz / 3;
          site[x + nx * (y + static_cast<std::size_t>(ny) * z)] = shell || box || scatter(rng);
        }
    const auto expect = lineByLine(site, nx, ny, nz);
    const auto got = cw::SquaredDistanceTransform(site, nx, ny, nz);
    ASSERT_EQ(got.size(), expect.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      ASSERT_EQ(got[i], expect[i]) << nx << "x" << ny << "x" << nz << " voxel " << i;
    for (float cap : { 0.0f, 1.0f, 16.0f, 555.0f, 1e9f })
    {
      const auto capped = cw::SquaredDistanceTransform(site, nx, ny, nz, cap);
      for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(capped[i], std::min(expect[i], cap)) << "cap " << cap << " voxel " << i;
    }
  }
  // No site at all: +infinity everywhere, capped or not.
  const std::vector<std::uint8_t> empty(64 * 4 * 4, 0);
  for (float v : cw::SquaredDistanceTransform(empty, 64, 4, 4))
    ASSERT_EQ(v, inf);
}

// Bounded distance transforms (issue 22): E of a plane and of a single voxel, against the
// analytic distances (|z - z0| to the plane z = z0; the Euclidean distance to the voxel).
TEST(DistanceTransform, BoundedTransformsOfAPlaneAndAPointAreAnalytic)
{
  const int n = 16, z0 = 5;
  cw::SsdRasterization plane, point;
  plane.GridSize = point.GridSize = n;
  for (int y = 0; y < n; ++y)
  {
    for (int x = 0; x < n; ++x)
    {
      plane.Boundary.push_back(static_cast<std::uint32_t>(x + n * (y + n * z0)));
    }
  }
  const int px = 8, py = 8, pz = 8;
  point.Boundary.push_back(static_cast<std::uint32_t>(px + n * (py + n * pz)));
  const auto at = [n](int x, int y, int z)
  { return static_cast<std::size_t>(x + n * (y + n * z)); };
  const double W = 3.0;
  const auto gaussian = [W](double d2) { return 1.0 - std::exp(-d2 / (2 * W * W)); };
  const auto truncated = [W](double d2) { return std::min(d2, W * W); };
  const cw::SsdDistanceTransform g = cw::ParseSsdDistanceTransform("gaussian:3");
  const cw::SsdDistanceTransform t = cw::ParseSsdDistanceTransform("truncated:3");
  ASSERT_EQ(g.Type, cw::SsdDistanceTransform::Gaussian);
  ASSERT_EQ(t.Type, cw::SsdDistanceTransform::Truncated);
  EXPECT_EQ(g.Name(), "gaussian:3");
  EXPECT_EQ(t.Name(), "truncated:3");
  for (const auto& [transform, f] :
    { std::pair<cw::SsdDistanceTransform, std::function<double(double)>>{ g, gaussian },
      { t, truncated }, { cw::SsdDistanceTransform{}, [](double d2) { return d2; } } })
  {
    SCOPED_TRACE(transform.Name());
    const cw::SsdGrid e = cw::ComputeSsdGrid(plane, 1.0, transform);
    // The unit-norm scale, from the analytic values: n^2 voxels at each height z.
    double norm2 = 0.0;
    for (int z = 0; z < n; ++z)
    {
      norm2 += n * n * f((z - z0) * (z - z0)) * f((z - z0) * (z - z0));
    }
    const double scale = 1.0 / std::sqrt(norm2);
    for (int z = 0; z < n; ++z)
    {
      const double expect = f((z - z0) * (z - z0)) * scale;
      EXPECT_NEAR(e.E[at(3, 11, z)], expect, 1e-6 * std::max(1.0, expect)) << "z " << z;
      EXPECT_NEAR(e.E[at(15, 0, z)], expect, 1e-6 * std::max(1.0, expect)) << "z " << z;
    }
    EXPECT_EQ(e.E[at(7, 7, z0)], 0.0f); // 0 on the boundary: self-distance 0
    // A point: the ratios of E are those of f at the squared distances (scale-free).
    const cw::SsdGrid s = cw::ComputeSsdGrid(point, 1.0, transform);
    const double unit = s.E[at(px + 1, py, pz)];
    ASSERT_GT(unit, 0.0);
    const int offsets[][3] = { { 2, 0, 0 }, { 1, 1, 1 }, { 3, 4, 0 }, { -7, 2, 5 }, { 0, -8, 3 } };
    for (const auto& o : offsets)
    {
      const double d2 = o[0] * o[0] + o[1] * o[1] + o[2] * o[2];
      EXPECT_NEAR(s.E[at(px + o[0], py + o[1], pz + o[2])] / unit, f(d2) / f(1.0), 1e-5 * d2)
        << o[0] << " " << o[1] << " " << o[2];
    }
  }
  // Bounded: beyond the width, truncated is flat and the Gaussian within 1% of its ceiling.
  const cw::SsdGrid tp = cw::ComputeSsdGrid(point, 1.0, t);
  EXPECT_EQ(tp.E[at(px + 4, py, pz)], tp.E[at(px - 8, py + 7, pz + 7)]);
  const cw::SsdGrid gp = cw::ComputeSsdGrid(point, 1.0, g);
  EXPECT_GT(gp.E[at(px - 8, py + 7, pz)] / gp.E[at(px - 8, py - 8, pz - 8)], 0.99);
  EXPECT_LT(gp.E[at(px + 3, py, pz)] / gp.E[at(px - 8, py - 8, pz - 8)], 0.7);
  // "/mean": E in voxel units (no scaling), R summing to 1.
  const cw::SsdDistanceTransform gm = cw::ParseSsdDistanceTransform("gaussian:3/mean");
  EXPECT_EQ(gm.Scale, cw::SsdDistanceTransform::Mean);
  EXPECT_EQ(gm.Name(), "gaussian:3/mean");
  const cw::SsdGrid mp = cw::ComputeSsdGrid(plane, 1.0, gm);
  for (int z = 0; z < n; ++z)
  {
    EXPECT_NEAR(mp.E[at(9, 2, z)], gaussian((z - z0) * (z - z0)), 1e-6) << "z " << z;
  }
  double sum = 0.0;
  for (float v : mp.Values)
  {
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
  EXPECT_NEAR(mp.Values[0], 1.0 / (n * n), 1e-9);
  // Bad widths and names are errors that say what is expected.
  for (const char* bad :
    { "gaussian", "gaussian:0", "truncated:-1", "cubic:2", "gaussian:2x", "/mean", "squared/max" })
  {
    EXPECT_THROW(cw::ParseSsdDistanceTransform(bad), std::invalid_argument) << bad;
  }
  cw::SsdDistanceTransform zero;
  zero.Type = cw::SsdDistanceTransform::Gaussian;
  EXPECT_THROW(cw::ComputeSsdGrid(point, 1.0, zero), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The descriptor

TEST(SsdDescriptor, NormalizationMatchesAnalyticMoments)
{
  // A box's surface: centre at its middle, axes sorted by extent, RMS radius scaled to 16.
  const auto m = Boxes({ { 1, 2, 3, 5, 3, 4 } }); // 4 x 1 x 1
  const auto n = cw::ComputeSsdNormalization(m);
  EXPECT_NEAR(n.Center[0], 3.0, 1e-12);
  EXPECT_NEAR(n.Center[1], 2.5, 1e-12);
  EXPECT_NEAR(n.Center[2], 3.5, 1e-12);
  EXPECT_NEAR(std::abs(n.Axes[0]), 1.0, 1e-9); // largest variance along model x
  EXPECT_GT(n.Variances[0], n.Variances[1]);
  EXPECT_NEAR(
    2.0 * n.Scale * std::sqrt(n.Variances[0] + n.Variances[1] + n.Variances[2]), 32.0, 1e-9);
  const auto g = n.Apply({ { 3.0, 2.5, 3.5 } });
  EXPECT_NEAR(g[0], 32.0, 1e-9);
  EXPECT_NEAR(g[2], 32.0, 1e-9);
}

TEST(SsdDescriptor, UnitNormsAndComponentsAreOrthonormal)
{
  const auto g = Grid(Asymmetric());
  const auto d = cw::ToComponents(g);
  double r2 = 0, e2 = 0;
  for (float v : d.R)
    r2 += static_cast<double>(v) * v;
  for (float v : d.E)
    e2 += static_cast<double>(v) * v;
  EXPECT_NEAR(r2, 1.0, 1e-5);
  EXPECT_NEAR(e2, 1.0, 1e-5);
}

TEST(SsdDescriptor, SelfDistanceIsZeroWhateverTheSelection)
{
  auto m = Asymmetric();
  const auto a = Grid(m);
  EXPECT_EQ(cw::SsdDistance(a, a).Distance, 0.0);
  EXPECT_EQ(cw::SsdDistance(a, a).Flip, 0);
  // A weighted query against the unweighted database entry of the same model.
  m.Selected.assign(m.Triangles.size(), 0);
  std::fill(m.Selected.begin(), m.Selected.begin() + 12, 1);
  const auto weighted = Grid(m);
  EXPECT_EQ(cw::SsdDistance(weighted, a).Distance, 0.0);
  // The floating-point component form agrees to rounding.
  const auto ca = cw::ToComponents(a);
  EXPECT_NEAR(cw::SsdDistance(ca, ca).Distance, 0.0, 1e-6);
  EXPECT_GT(cw::SsdDistance(a, Grid(Different())).Distance, 1e-3);
}

TEST(SsdDescriptor, ComponentFormEqualsGridFormAtEveryFlip)
{
  const auto a = Grid(Asymmetric());
  auto bm = Different();
  bm.Selected.assign(bm.Triangles.size(), 0);
  bm.Selected[3] = 1;
  const auto b = Grid(bm);
  const auto p = cw::ComponentDots(cw::ToComponents(a), cw::ToComponents(b));
  // Grid form at each flip, by brute force over the dense grids.
  const int n = a.GridSize;
  auto dense = [&](const cw::SsdGrid& g)
  {
    std::vector<float> r(static_cast<std::size_t>(n) * n * n, 0.0f);
    for (std::size_t i = 0; i < g.Voxels.size(); ++i)
      r[g.Voxels[i]] = g.Values[i];
    return r;
  };
  const auto ra = dense(a), rb = dense(b);
  for (int s = 0; s < 8; ++s)
  {
    double direct = 0;
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
        {
          const int fx = s & 1 ? n - 1 - x : x, fy = s & 2 ? n - 1 - y : y,
                    fz = s & 4 ? n - 1 - z : z;
          const std::size_t i = x + n * (y + n * static_cast<std::size_t>(z));
          const std::size_t j = fx + n * (fy + n * static_cast<std::size_t>(fz));
          direct += static_cast<double>(ra[i]) * b.E[j] + static_cast<double>(a.E[i]) * rb[j];
        }
    double viaComponents = 0;
    for (int c = 0; c < 8; ++c)
      viaComponents += cw::FlipSign(c, s) * p[c];
    EXPECT_NEAR(viaComponents, direct, 1e-6 * std::max(1.0, std::abs(direct))) << "flip " << s;
  }
  const auto best = cw::SsdDistance(a, b);
  EXPECT_NEAR(cw::MinimumOverFlips(p).Distance, best.Distance, 1e-6);
}

// The prepared query of the re-rank (SsdFlippedQuery) against the definition written out: at
// each flip s, sum_v R_A(v) E_B(s v) + sum_u R_B(u) E_A(s u) with the reflected coordinates,
// in that order, so the distances are equal to the last bit; on a grid side (10) that is not a
// power of two.
TEST(SsdDescriptor, PreparedQueryGivesTheDefinitionsDistanceAndBound)
{
  const int n = 10;
  std::mt19937 rng(5);
  auto grid = [&](double density)
  {
    cw::SsdRasterization r;
    r.GridSize = n;
    std::bernoulli_distribution on(density);
    for (std::uint32_t v = 0; v < static_cast<std::uint32_t>(n * n * n); ++v)
      if (on(rng))
        r.Boundary.push_back(v);
    cw::SsdDistanceTransform t;
    t.Type = cw::SsdDistanceTransform::Gaussian;
    t.Width = 2.0;
    return cw::ComputeSsdGrid(r, 1.0, t);
  };
  const auto a = grid(0.03);
  const cw::SsdFlippedQuery prepared(a);
  auto flip = [&](std::uint32_t v, int s)
  {
    int x = v % n, y = (v / n) % n, z = v / (n * n);
    x = s & 1 ? n - 1 - x : x;
    y = s & 2 ? n - 1 - y : y;
    z = s & 4 ? n - 1 - z : z;
    return x + n * (y + n * z);
  };
  for (double density : { 0.01, 0.05, 0.2 })
  {
    const auto b = grid(density);
    double best = std::numeric_limits<double>::infinity(), bound = best;
    int bestFlip = -1;
    for (int s = 0; s < 8; ++s)
    {
      double d = 0.0, second = 0.0;
      for (std::size_t i = 0; i < a.Voxels.size(); ++i)
        d += static_cast<double>(a.Values[i]) * b.E[flip(a.Voxels[i], s)];
      for (std::size_t i = 0; i < b.Voxels.size(); ++i)
      {
        d += static_cast<double>(b.Values[i]) * a.E[flip(b.Voxels[i], s)];
        second += static_cast<double>(b.Values[i]) * a.E[flip(b.Voxels[i], s)];
      }
      if (d < best)
      {
        best = d;
        bestFlip = s;
      }
      bound = std::min(bound, second);
    }
    const auto got = prepared.Distance(b);
    EXPECT_EQ(got.Distance, best) << density;
    EXPECT_EQ(got.Flip, bestFlip) << density;
    EXPECT_EQ(cw::SsdDistance(a, b).Distance, best) << density;
    EXPECT_EQ(prepared.LowerBound(b), bound) << density;
    EXPECT_EQ(cw::SsdDistanceLowerBound(a, b), bound) << density;
    EXPECT_LE(bound, best);
  }
}

// The tolerance: the normalization is exact (moments are integrals, not samples), so a moved,
// turned and scaled query lands on the same grid positions up to rounding (~1e-12 voxel);
// only a sample that falls that close to a voxel face can change voxel. Measured: 0 here.
// 5% of the distance to a different shape allows for a few such voxels, while a broken
// normalization (no rotation or scale alignment) gives distances of that order.
TEST(SsdDescriptor, InvariantToRotationTranslationAndScaleOfTheQuery)
{
  const auto a = Grid(Asymmetric());
  const double different = cw::SsdDistance(a, Grid(Different())).Distance;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 6; ++trial)
  {
    const Eigen::Matrix3d rot =
      Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
        .toRotationMatrix();
    const double scale = std::pow(10.0, 2.0 * u(rng));
    const Eigen::Vector3d t(100 * u(rng), 100 * u(rng), 100 * u(rng));
    const auto b = Grid(Transformed(Asymmetric(), rot, scale, t));
    const double d = cw::SsdDistance(a, b).Distance;
    RecordProperty("ratio" + std::to_string(trial), std::to_string(d / different));
    EXPECT_LT(d, 0.05 * different) << "trial " << trial << " scale " << scale;
  }
  // A mirror image is one of the 8 flips: found at (almost) zero.
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(1, 1) = -1;
  EXPECT_LT(
    cw::SsdDistance(a, Grid(Transformed(Asymmetric(), mirror, 1.0, Eigen::Vector3d::Zero())))
      .Distance,
    0.05 * different);
}

// ---------------------------------------------------------------------------------------------
// Part-in-whole (section 5, Fig. 6): chairs that differ in their legs and arms.

namespace
{
enum ChairParts
{
  ThinLegs = 1,
  InsetLegs = 2,
  Arms = 4
};

/// Seat 1.6 x 1 at height 1, a back, and legs / arms as asked; legs and arms selectable.
cw::SurfaceMesh Chair(int parts, int select = 0)
{
  cw::SurfaceMesh m;
  m.Selected.clear();
  AddBox(m, { 0, 0, 1.0, 1.6, 1.0, 1.12 });   // seat
  AddBox(m, { 0, 0.9, 1.12, 1.6, 1.0, 2.3 }); // back
  if (parts & ThinLegs)
  {
    for (double x : { 0.0, 1.48 })
      for (double y : { 0.0, 0.88 })
        AddBox(m, { x, y, 0, x + 0.12, y + 0.12, 1.0 }, (select & ThinLegs) != 0);
  }
  if (parts & InsetLegs)
  {
    // Four thicker legs set in from the corners: about the same mass in about the same
    // place, so the normalization hardly changes, but not where the thin legs are.
    for (double x : { 0.35, 1.05 })
      for (double y : { 0.2, 0.6 })
        AddBox(m, { x, y, 0, x + 0.2, y + 0.2, 1.0 }, (select & InsetLegs) != 0);
  }
  if (parts & Arms)
  {
    for (double x : { 0.0, 1.5 })
    {
      AddBox(m, { x, 0.05, 1.12, x + 0.1, 0.9, 1.8 }, (select & Arms) != 0); // side panel
    }
  }
  if (std::find(m.Selected.begin(), m.Selected.end(), 1) == m.Selected.end())
  {
    m.Selected.clear();
  }
  return m;
}
} // namespace

TEST(SsdDescriptor, WeightingTheLegsOrTheArmsChangesTheRanking)
{
  // The query has thin legs and arms. Candidate A shares its legs but has no arms;
  // candidate B shares its arms but stands on inset legs.
  const auto A = Grid(Chair(ThinLegs));
  const auto B = Grid(Chair(InsetLegs | Arms));
  const auto legs = Grid(Chair(ThinLegs | Arms, ThinLegs));
  const auto arms = Grid(Chair(ThinLegs | Arms, Arms));
  const auto whole = Grid(Chair(ThinLegs | Arms));
  const double legsA = cw::SsdDistance(legs, A).Distance, legsB = cw::SsdDistance(legs, B).Distance;
  const double armsA = cw::SsdDistance(arms, A).Distance, armsB = cw::SsdDistance(arms, B).Distance;
  const double wholeA = cw::SsdDistance(whole, A).Distance,
               wholeB = cw::SsdDistance(whole, B).Distance;
  RecordProperty("whole", std::to_string(wholeA) + " vs " + std::to_string(wholeB));
  RecordProperty("legs", std::to_string(legsA) + " vs " + std::to_string(legsB));
  RecordProperty("arms", std::to_string(armsA) + " vs " + std::to_string(armsB));
  // Unweighted, A (a subset of the query) is closer; selecting the legs keeps it first,
  // selecting the arms puts the chair with arms first: the weight reverses the ranking.
  // (Measured margins: legs 0.86, arms 0.96 of the runner-up; normalization differences
  // between the chairs account for most of every distance.)
  EXPECT_LT(wholeA, wholeB);
  EXPECT_LT(legsA, legsB) << "legs selected: the chair with the same legs comes first";
  EXPECT_LT(armsB, armsA) << "arms selected: the chair with arms comes first";
  // With w = 1 a selection changes nothing.
  EXPECT_EQ(cw::SsdDistance(Grid(Chair(ThinLegs | Arms, Arms), 1.0), B).Distance, wholeB);
}

// ---------------------------------------------------------------------------------------------
// Compression (section 7.2)

namespace
{
/// A family of random "furniture" made of 2-5 boxes.
std::vector<cw::SurfaceMesh> RandomModels(int count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<cw::SurfaceMesh> models;
  for (int i = 0; i < count; ++i)
  {
    std::vector<Box> boxes;
    const int n = 2 + static_cast<int>(u(rng) * 4);
    for (int k = 0; k < n; ++k)
    {
      const double x = 3 * u(rng), y = 2 * u(rng), z = u(rng);
      boxes.push_back({ x, y, z, x + 0.1 + 2 * u(rng), y + 0.1 + u(rng), z + 0.1 + 0.5 * u(rng) });
    }
    models.push_back(Boxes(boxes));
  }
  return models;
}

std::vector<std::size_t> TopK(const std::vector<double>& d, std::size_t k)
{
  std::vector<std::size_t> order(d.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
  order.resize(std::min(k, order.size()));
  return order;
}
} // namespace

namespace
{
struct Database
{
  std::vector<cw::SsdDescriptor> Full;
  cw::SsdBasis Basis;
  std::vector<float> Compressed;
};

Database Compress(const std::vector<cw::SurfaceMesh>& models, int dimensions)
{
  Database db;
  for (const auto& m : models)
    db.Full.push_back(cw::ToComponents(Grid(m)));
  std::vector<const cw::SsdDescriptor*> ptrs;
  for (const auto& d : db.Full)
    ptrs.push_back(&d);
  db.Basis = cw::TrainSsdBasis(ptrs, dimensions, 2);
  const int n = db.Basis.CompressedSize();
  db.Compressed.resize(models.size() * n);
  for (std::size_t i = 0; i < models.size(); ++i)
    cw::CompressSsd(db.Basis, db.Full[i], db.Compressed.data() + i * n);
  return db;
}

/// Full and compressed N x N distance matrices.
std::pair<std::vector<double>, std::vector<double>> Distances(const Database& db)
{
  const std::size_t N = db.Full.size();
  std::vector<double> exact(N * N), approx(N * N);
  for (std::size_t q = 0; q < N; ++q)
  {
    for (std::size_t i = 0; i < N; ++i)
      exact[q * N + i] = cw::SsdDistance(db.Full[q], db.Full[i]).Distance;
    cw::CompressedSsdDistances(db.Compressed.data() + q * db.Basis.CompressedSize(),
      db.Compressed.data(), N, db.Basis.Dimensions, approx.data() + q * N);
  }
  return { exact, approx };
}
} // namespace

// A small database (fewer models than the 100 dimensions): the basis spans every model's E
// components, so compressed distances between database models equal the full ones and the
// top-10 lists are the same, order included.
TEST(SsdCompression, CompressedAndFullDescriptorsGiveTheSameTopTenOnASmallDatabase)
{
  const int N = 40;
  const auto db = Compress(RandomModels(N, 11), 100);
  ASSERT_EQ(db.Basis.Dimensions, N);
  const auto [exact, approx] = Distances(db);
  for (int q = 0; q < N; ++q)
  {
    const std::vector<double> e(exact.begin() + q * N, exact.begin() + (q + 1) * N);
    const std::vector<double> a(approx.begin() + q * N, approx.begin() + (q + 1) * N);
    EXPECT_EQ(TopK(e, 10), TopK(a, 10)) << "query " << q;
    for (int i = 0; i < N; ++i)
      EXPECT_NEAR(a[i], e[i], 1e-4 * std::abs(e[i]) + 1e-7);
  }
}

// Lossy compression (dimensions < models), the paper's claim: "the same retrieval precision
// as the full ones". 8 classes of 6 jittered, rotated, scaled variants, 12 dimensions of 48.
TEST(SsdCompression, LossyCompressionKeepsRetrievalPrecision)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> jitter(0.0, 0.04);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<cw::SurfaceMesh> models;
  std::vector<int> classes;
  const auto bases = RandomModels(8, 17);
  for (int c = 0; c < 8; ++c)
  {
    for (int v = 0; v < 6; ++v)
    {
      auto m = bases[c];
      for (auto& p : m.Points)
        for (auto& x : p)
          x += jitter(rng);
      const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
          .toRotationMatrix();
      models.push_back(
        Transformed(m, rot, 1.0 + 0.5 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng))));
      classes.push_back(c);
    }
  }
  const auto db = Compress(models, 12);
  const auto [exact, approx] = Distances(db);
  const auto full = cw::EvaluateRetrieval(exact, classes);
  const auto small = cw::EvaluateRetrieval(approx, classes);
  RecordProperty("first_tier_full", std::to_string(full.FirstTier));
  RecordProperty("first_tier_compressed", std::to_string(small.FirstTier));
  EXPECT_GT(full.FirstTier, 0.5); // the task is not trivial either way...
  EXPECT_NEAR(small.NearestNeighbor, full.NearestNeighbor, 0.05);
  EXPECT_NEAR(small.FirstTier, full.FirstTier, 0.05);
  EXPECT_NEAR(small.Dcg, full.Dcg, 0.03);
}

TEST(SsdCompression, BasisFileRoundTrips)
{
  const auto models = RandomModels(6, 5);
  std::vector<cw::SsdDescriptor> full;
  for (const auto& m : models)
    full.push_back(cw::ToComponents(Grid(m)));
  std::vector<const cw::SsdDescriptor*> ptrs;
  for (const auto& d : full)
    ptrs.push_back(&d);
  const auto basis = cw::TrainSsdBasis(ptrs, 100);
  EXPECT_LE(basis.Dimensions, 6); // at most the rank of the sample
  cwtest::TempDir tmp;
  cw::SaveSsdBasis(basis, tmp.File("b.bin"));
  const auto back = cw::LoadSsdBasis(tmp.File("b.bin"));
  EXPECT_EQ(back.Dimensions, basis.Dimensions);
  EXPECT_EQ(back.Axes[3], basis.Axes[3]);
  cwtest::WriteText(tmp.File("bad.bin"), "CWSSDBAS garbage");
  EXPECT_THROW(cw::LoadSsdBasis(tmp.File("bad.bin")), std::runtime_error);
}

// ---------------------------------------------------------------------------------------------
// D2

TEST(ShapeDistribution, InvariantToRigidMotionAndScaleAndDiscriminating)
{
  const auto a = cw::ComputeShapeDistribution(Asymmetric());
  double sum = 0;
  for (float v : a)
    sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-5);
  const Eigen::Matrix3d rot =
    Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const auto b =
    cw::ComputeShapeDistribution(Transformed(Asymmetric(), rot, 7.0, Eigen::Vector3d(5, -3, 2)));
  const auto c = cw::ComputeShapeDistribution(Different());
  // Sampling noise of 2^17 pairs over 64 bins: L1 about 0.02; shapes differ by far more.
  EXPECT_LT(cw::ShapeDistributionDistance(a, b), 0.05);
  EXPECT_GT(cw::ShapeDistributionDistance(a, c), 0.15);
}

// ---------------------------------------------------------------------------------------------
// Retrieval scores

TEST(RetrievalEvaluation, PrincetonDefinitionsOnAHandMadeRanking)
{
  // Classes {0,1,2} = 0, {3,4} = 1. Query 0 ranks 3, 1, 4, 2: NN miss, FT 1/2, ST 2/2.
  const std::vector<int> classes = { 0, 0, 0, 1, 1 };
  std::vector<double> d(25, 10.0);
  auto set = [&](int q, std::vector<int> order)
  {
    for (std::size_t k = 0; k < order.size(); ++k)
      d[q * 5 + order[k]] = static_cast<double>(k);
  };
  set(0, { 3, 1, 4, 2 });
  set(1, { 0, 2, 3, 4 });
  set(2, { 0, 1, 3, 4 });
  set(3, { 4, 0, 1, 2 });
  set(4, { 3, 0, 1, 2 });
  const auto s = cw::EvaluateRetrieval(d, classes);
  EXPECT_EQ(s.Queries, 5u);
  EXPECT_DOUBLE_EQ(s.NearestNeighbor, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(s.FirstTier, (0.5 + 1 + 1 + 1 + 1) / 5.0);
  EXPECT_DOUBLE_EQ(s.SecondTier, 1.0);
  // DCG of query 0: hits at ranks 2 and 4: (1/log2 2 + 1/log2 4) / (1 + 1/log2 2) = 0.75.
  EXPECT_NEAR(s.Dcg, (0.75 + 4.0) / 5.0, 1e-12);
  EXPECT_NEAR(s.Precision.back(), (0.5 + 4.0) / 5.0, 1e-12); // query 0: 2 hits in 4
}

// ---------------------------------------------------------------------------------------------
// The VTK adaptor

TEST(vtkCwSsdDescriptor, MatchesTheKernelAndHandlesEmptyInput)
{
  auto m = Chair(ThinLegs | Arms, ThinLegs);
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble(); // the kernel's mesh is double: the same rasterization
  for (const auto& p : m.Points)
    pts->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> sel;
  sel->SetName("Selected");
  for (std::size_t t = 0; t < m.Triangles.size(); ++t)
  {
    const vtkIdType ids[3] = { m.Triangles[t][0], m.Triangles[t][1], m.Triangles[t][2] };
    cells->InsertNextCell(3, ids);
    sel->InsertNextValue(m.Selected[t]);
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  pd->GetCellData()->AddArray(sel);
  vtkNew<vtkCwSsdDescriptor> f;
  f->SetInputData(pd);
  f->Update();
  const auto expect = cw::ToComponents(Grid(m));
  ASSERT_EQ(f->GetDescriptor().R.size(), expect.R.size());
  EXPECT_EQ(f->GetDescriptor().R, expect.R);
  EXPECT_EQ(f->GetDescriptor().E, expect.E);
  vtkTable* table = f->GetOutput();
  ASSERT_NE(table->GetColumnByName("R"), nullptr);
  EXPECT_EQ(
    table->GetColumnByName("E")->GetNumberOfTuples(), static_cast<vtkIdType>(expect.E.size()));
  EXPECT_NE(table->GetFieldData()->GetArray("SsdNormalization"), nullptr);
  // Without the selection array the weight has no effect.
  f->SetSelectionArrayName("nothing");
  f->Update();
  EXPECT_EQ(f->GetDescriptor().R, cw::ToComponents(Grid(m, 1.0)).R);
  vtkNew<vtkPolyData> empty;
  f->SetInputData(empty);
  f->Update();
  EXPECT_EQ(f->GetDescriptor().GridSize, 0);
  EXPECT_EQ(f->GetOutput()->GetNumberOfColumns(), 0);
}

// ---------------------------------------------------------------------------------------------
// The index

namespace
{
/// A folder of 8 OBJ models in two sub-folders, as a user would have.
void MakeModelFolder(const std::filesystem::path& dir)
{
  std::filesystem::create_directories(dir / "chairs");
  std::filesystem::create_directories(dir / "things");
  WriteObj((dir / "chairs" / "ThinLegChair.obj").string(), Chair(ThinLegs));
  WriteObj((dir / "chairs" / "ArmChair.obj").string(), Chair(ThinLegs | Arms));
  WriteObj((dir / "chairs" / "InsetChair.obj").string(), Chair(InsetLegs));
  WriteObj((dir / "chairs" / "InsetArmChair.obj").string(), Chair(InsetLegs | Arms));
  const auto others = RandomModels(4, 21);
  for (int i = 0; i < 4; ++i)
    WriteObj((dir / "things" / ("thing" + std::to_string(i) + ".obj")).string(), others[i]);
  cwtest::WriteText((dir / "README.txt").string(), "not a model");
}

cw::ShapeIndexOptions Options(const std::filesystem::path& dir, const std::filesystem::path& db)
{
  cw::ShapeIndexOptions o;
  o.Root = dir.string();
  o.Database = db.string();
  o.Jobs = 2;
  o.Dimensions = 100;
  // A fake thumbnailer: the index calls it on its own thread and records the file.
  o.Thumbnail = [](vtkPartitionedDataSetCollection*, const std::string& path)
  { cwtest::WriteText(path, "png"); };
  return o;
}
} // namespace

TEST(ShapeIndex, InterruptedRunResumesAndEqualsAFreshIndex)
{
  cwtest::TempDir tmp;
  MakeModelFolder(tmp.Path / "models");
  auto o = Options(tmp.Path / "models", tmp.Path / "db");
  int seen = 0;
  o.Progress = [&](const cw::ShapeIndexProgress& p) { return p.Stage != "models" || ++seen < 3; };
  const auto first = cw::BuildShapeIndex(o);
  EXPECT_TRUE(first.Cancelled);
  EXPECT_EQ(first.Files, 8u);
  EXPECT_EQ(first.Computed, 3u);
  // Nothing was committed: the database does not open yet.
  EXPECT_FALSE(std::filesystem::exists(tmp.Path / "db" / "catalog.json"));
  EXPECT_THROW(cw::ShapeIndex((tmp.Path / "db").string()), std::runtime_error);
  // A crash in the middle of a write leaves a temporary file and maybe a torn record.
  cwtest::WriteText((tmp.Path / "db" / "records" / ".x.tmp-1-2.rec").string(), "half");
  const auto recs = std::vector<std::filesystem::path>(
    std::filesystem::directory_iterator(tmp.Path / "db" / "records"), {});
  std::filesystem::path torn;
  for (const auto& r : recs)
    if (r.filename().string()[0] != '.')
      torn = r;
  ASSERT_FALSE(torn.empty());
  std::filesystem::resize_file(torn, std::filesystem::file_size(torn) / 2);

  o.Progress = nullptr;
  const auto second = cw::BuildShapeIndex(o);
  EXPECT_FALSE(second.Cancelled);
  EXPECT_EQ(second.Reused, 2u); // the torn record is recomputed
  EXPECT_EQ(second.Computed, 6u);
  EXPECT_TRUE(second.Retrained);
  EXPECT_FALSE(std::filesystem::exists(tmp.Path / "db" / "records" / ".x.tmp-1-2.rec"));

  auto fresh = Options(tmp.Path / "models", tmp.Path / "fresh");
  fresh.Jobs = 1;
  cw::BuildShapeIndex(fresh);
  const cw::ShapeIndex resumed((tmp.Path / "db").string()), clean((tmp.Path / "fresh").string());
  ASSERT_EQ(resumed.Size(), 8u);
  ASSERT_EQ(clean.Size(), 8u);
  for (std::size_t i = 0; i < 8; ++i)
  {
    EXPECT_EQ(resumed.Entries()[i].Model, clean.Entries()[i].Model);
    EXPECT_EQ(resumed.Entries()[i].Keywords, clean.Entries()[i].Keywords);
  }
  EXPECT_EQ(resumed.CompressedMatrix(), clean.CompressedMatrix());
}

// Issue 22: the index's E is the Gaussian-bounded transform by default, stored in the catalog;
// a different transform retrains; a catalog without the key (made before it) is squared.
TEST(ShapeIndex, DistanceTransformIsStoredRetrainsAndOldCatalogsReadAsSquared)
{
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  MakeModelFolder(dir);
  auto o = Options(dir, tmp.Path / "db");
  o.Thumbnail = nullptr;
  cw::BuildShapeIndex(o);
  const auto catalogPath = tmp.Path / "db" / "catalog.json";
  auto readCatalog = [&]()
  {
    std::ifstream in(catalogPath);
    return nlohmann::json::parse(in);
  };
  EXPECT_EQ(readCatalog()["distance_transform"].get<std::string>(), "gaussian:4");
  {
    const cw::ShapeIndex index(o.Database);
    EXPECT_EQ(index.DistanceTransform().Name(), "gaussian:4");
    // A squared query grid is searched with the index's E: a model finds itself at exactly 0,
    // and the distances are those of the Gaussian grids.
    const long k = index.Find("chairs/ArmChair.obj");
    ASSERT_GE(k, 0);
    const cw::SsdGrid gaussian = index.Grid(static_cast<std::size_t>(k));
    cw::SsdRasterization raster;
    raster.GridSize = gaussian.GridSize;
    raster.Boundary = gaussian.Voxels;
    const cw::SsdGrid squared = cw::ComputeSsdGrid(raster, 1.0);
    ASSERT_EQ(squared.Values, gaussian.Values);
    ASSERT_NE(squared.E, gaussian.E);
    const auto res = index.SearchShape(squared, 8, 8);
    ASSERT_EQ(res.size(), 8u);
    EXPECT_EQ(res[0].Index, static_cast<std::size_t>(k));
    EXPECT_EQ(res[0].Distance, 0.0);
    for (const auto& r : res)
    {
      EXPECT_NEAR(r.Distance, cw::SsdDistance(gaussian, index.Grid(r.Index)).Distance, 1e-9);
    }
  }
  // Another transform: the basis is retrained, the catalog says so.
  o.DistanceTransform = cw::SsdDistanceTransform{};
  const auto squaredRun = cw::BuildShapeIndex(o);
  EXPECT_TRUE(squaredRun.Retrained);
  EXPECT_EQ(squaredRun.Reused, 8u); // the records (rasterizations) are reused
  EXPECT_EQ(readCatalog()["distance_transform"].get<std::string>(), "squared");
  EXPECT_FALSE(cw::BuildShapeIndex(o).Retrained); // same transform: kept
  // A catalog written before the key existed reads as squared; a bad value is an error.
  auto catalog = readCatalog();
  EXPECT_EQ(catalog["version"].get<int>(), 2);
  catalog.erase("distance_transform");
  catalog["version"] = 1;
  cwtest::WriteText(catalogPath.string(), catalog.dump());
  EXPECT_EQ(cw::ShapeIndex(o.Database).DistanceTransform().Name(), "squared");
  catalog["distance_transform"] = "gaussian:-1";
  cwtest::WriteText(catalogPath.string(), catalog.dump());
  try
  {
    cw::ShapeIndex bad(o.Database);
    ADD_FAILURE() << "a bad distance transform was accepted";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("gaussian:-1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(o.Database), std::string::npos) << e.what();
  }
}

TEST(ShapeIndex, IncrementalUpdateAndSearch)
{
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  MakeModelFolder(dir);
  auto o = Options(dir, tmp.Path / "db");
  const auto first = cw::BuildShapeIndex(o);
  EXPECT_EQ(first.Computed, 8u);
  {
    const cw::ShapeIndex index(o.Database);
    ASSERT_EQ(index.Size(), 8u);
    EXPECT_EQ(index.Entries()[0].Model, "chairs/ArmChair.obj");
    EXPECT_EQ(index.Entries()[0].Keywords, (std::vector<std::string>{ "arm", "chair", "chairs" }));
    EXPECT_FALSE(index.ThumbnailPath(0).empty());
    // Each model, queried with itself (any selection), comes first at distance 0.
    for (std::size_t i = 0; i < index.Size(); ++i)
    {
      const auto res = index.SearchShape(index.Grid(i), 3, 4);
      ASSERT_FALSE(res.empty());
      EXPECT_EQ(res[0].Index, i);
      EXPECT_EQ(res[0].Distance, 0.0);
    }
    // Part-in-whole through the index: legs of the arm chair find the thin-legged chairs.
    const auto legs = index.SearchShape(Grid(Chair(ThinLegs | Arms, ThinLegs)), 8, 8);
    const auto arms = index.SearchShape(Grid(Chair(ThinLegs | Arms, Arms)), 8, 8);
    auto rank = [&](const std::vector<cw::ShapeSearchResult>& r, const std::string& m)
    {
      for (std::size_t k = 0; k < r.size(); ++k)
        if (index.Entries()[r[k].Index].Model == m)
          return static_cast<int>(k);
      return -1;
    };
    EXPECT_LT(rank(legs, "chairs/ThinLegChair.obj"), rank(legs, "chairs/InsetArmChair.obj"));
    EXPECT_LT(rank(arms, "chairs/InsetArmChair.obj"), rank(arms, "chairs/ThinLegChair.obj"));
    const auto text = index.SearchText("arm chair", 10);
    ASSERT_GE(text.size(), 2u);
    EXPECT_EQ(index.Entries()[text[0].Index].Keywords.front(), "arm");
    EXPECT_EQ(text.size(), 4u); // every chair matches "chair"
    EXPECT_TRUE(index.SearchText("zebra", 10).empty());
  }
  // Nothing changed: nothing is recomputed, the basis is kept.
  const auto again = cw::BuildShapeIndex(o);
  EXPECT_EQ(again.Computed, 0u);
  EXPECT_EQ(again.Reused, 8u);
  EXPECT_FALSE(again.Retrained);
  // One file changes, one disappears, one unreadable file appears.
  WriteObj((dir / "things" / "thing0.obj").string(), Asymmetric());
  std::filesystem::last_write_time(dir / "things" / "thing0.obj",
    std::filesystem::last_write_time(dir / "things" / "thing0.obj") + std::chrono::seconds(5));
  std::filesystem::remove(dir / "things" / "thing1.obj");
  cwtest::WriteText((dir / "things" / "broken.obj").string(), "v 0 0 0\nf 1 2 3\n");
  const auto third = cw::BuildShapeIndex(o);
  EXPECT_EQ(third.Computed, 2u);
  EXPECT_EQ(third.Failed, 1u);
  EXPECT_EQ(third.Removed, 1u);
  const cw::ShapeIndex index(o.Database);
  EXPECT_EQ(index.Size(), 7u);
  const long changed = index.Find("things/thing0.obj");
  ASSERT_GE(changed, 0);
  const auto res = index.SearchShape(Grid(Asymmetric()), 1);
  EXPECT_EQ(res[0].Index, static_cast<std::size_t>(changed));
  EXPECT_EQ(res[0].Distance, 0.0);
}

// The scale-out path: shards write disjoint records, one finalization merges them into the
// same database a single process builds.
TEST(ShapeIndex, ShardsMergeIntoTheSameIndex)
{
  cwtest::TempDir tmp;
  MakeModelFolder(tmp.Path / "models");
  auto o = Options(tmp.Path / "models", tmp.Path / "sharded");
  o.Shards = 2;
  std::size_t computed = 0;
  for (int shard = 0; shard < 2; ++shard)
  {
    o.Shard = shard;
    const auto r = cw::BuildShapeIndex(o);
    computed += r.Computed;
    EXPECT_FALSE(std::filesystem::exists(tmp.Path / "sharded" / "catalog.json"));
  }
  EXPECT_EQ(computed, 8u);
  cw::FinalizeShapeIndex(o);
  cw::BuildShapeIndex(Options(tmp.Path / "models", tmp.Path / "single"));
  const cw::ShapeIndex sharded((tmp.Path / "sharded").string()),
    single((tmp.Path / "single").string());
  ASSERT_EQ(sharded.Size(), 8u);
  EXPECT_EQ(sharded.CompressedMatrix(), single.CompressedMatrix());
}

TEST(ShapeIndex, CorruptDatabasesAreReportedNotRead)
{
  cwtest::TempDir tmp;
  EXPECT_THROW(cw::ShapeIndex(tmp.Path.string()), std::runtime_error);
  cwtest::WriteText(tmp.File("catalog.json"),
    "{\"format\":\"cutaway-shape-index\",\"version\":1,"
    "\"models\":[],\"descriptors\":\"missing.bin\"}");
  EXPECT_THROW(cw::ShapeIndex(tmp.Path.string()), std::runtime_error);
  cw::ShapeIndexRecord r;
  cwtest::WriteText(tmp.File("x.rec"), "CWSSREC1\x05");
  EXPECT_FALSE(cw::ReadShapeIndexRecord(tmp.File("x.rec"), r));
}

// Regressions found by fuzz_shapedb: a catalog whose integers are floats or out of range
// (undefined behaviour in nlohmann's conversion), and a catalog whose grid disagrees with its
// records (std::invalid_argument escaped from SearchShape), are reported as std::runtime_error
// naming the database.
TEST(ShapeIndex, CatalogFieldsOfTheWrongTypeOrGridAreReported)
{
  cwtest::TempDir tmp;
  MakeModelFolder(tmp.Path / "models");
  cw::ShapeIndexOptions o = Options(tmp.Path / "models", tmp.Path / "db");
  o.Ssd.GridSize = 16;
  o.Ssd.TwiceRmsRadius = 8.0;
  o.Dimensions = 2;
  cw::BuildShapeIndex(o);
  const std::string catalogPath = (tmp.Path / "db" / "catalog.json").string();
  std::ifstream in(catalogPath);
  const nlohmann::json good = nlohmann::json::parse(in);
  in.close();
  ASSERT_EQ(cw::ShapeIndex((tmp.Path / "db").string()).GridSize(), 16);

  const auto expectReported = [&](nlohmann::json catalog, const std::string& what)
  {
    cwtest::WriteText(catalogPath, catalog.dump());
    try
    {
      cw::ShapeIndex index((tmp.Path / "db").string());
      for (std::size_t i = 0; i < index.Size(); ++i)
      {
        index.SearchShape(index.Grid(i), 2, 2);
      }
      ADD_FAILURE() << what << ": accepted";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find((tmp.Path / "db").string()), std::string::npos) << what;
    }
  };
  nlohmann::json bad = good;
  bad["models"][0]["mtime_ns"] = -4.6e19;
  expectReported(bad, "float mtime");
  bad = good;
  bad["dimensions"] = 1e30;
  expectReported(bad, "huge dimensions");
  bad = good;
  bad["grid"] = 32;
  expectReported(bad, "grid differing from the records'");
  bad = good;
  bad["grid"] = 7;
  expectReported(bad, "odd grid");
}

TEST(ShapeIndex, LabelsFile)
{
  cwtest::TempDir tmp;
  cwtest::WriteText(tmp.File("labels.csv"), "class,relpath\r\nChair,chairs/a.obj\r\nTable,b.obj\n");
  const auto rows = cw::ReadShapeLabels(tmp.File("labels.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].first, "Chair");
  EXPECT_EQ(rows[1].second, "b.obj");
  cwtest::WriteText(tmp.File("bad.csv"), "class,relpath\nnocomma\n");
  EXPECT_THROW(cw::ReadShapeLabels(tmp.File("bad.csv")), std::runtime_error);
}

TEST(ShapeSearchModel, KeywordTokens)
{
  EXPECT_EQ(cw::KeywordTokens("ChairLeg_02.obj"),
    (std::vector<std::string>{ "chair", "leg", "02", "obj" }));
  EXPECT_EQ(cw::KeywordTokens("  "), std::vector<std::string>());
}
