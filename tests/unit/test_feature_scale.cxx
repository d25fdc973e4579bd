// cw::FeatureScale (issue 18, clean lines on scanned data): the voxel size of a marching-cubes
// surface, the coarsest axis of an anisotropic grid, robust to a few long edges, 0 for a CAD
// tessellation and for nothing, capped by the model's size.
#include "cwIllustrationMath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{

/// The edges marching cubes makes on a grid of spacing (sx, sy, sz): between midpoints of the
/// edges of one voxel, so each component is 0, s/2 or s.
std::vector<std::array<float, 3>> VoxelEdges(double sx, double sy, double sz, int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, 2);
  std::vector<std::array<float, 3>> edges;
  while (static_cast<int>(edges.size()) < n)
  {
    const int a = pick(rng), b = pick(rng), c = pick(rng);
    if (a + b + c == 0)
    {
      continue;
    }
    edges.push_back({ { float(0.5 * a * sx), float(-0.5 * b * sy), float(0.5 * c * sz) } });
  }
  return edges;
}

} // namespace

TEST(FeatureScale, MarchingCubesEdgesGiveTheVoxelSize)
{
  EXPECT_NEAR(cw::FeatureScale(VoxelEdges(1, 1, 1, 5000, 1)), 1.0, 1e-6);
  EXPECT_NEAR(cw::FeatureScale(VoxelEdges(0.3, 0.3, 0.3, 5000, 2)), 0.3, 1e-6);
  // Slice-wise: the slice spacing (the stair steps' height) decides.
  EXPECT_NEAR(cw::FeatureScale(VoxelEdges(0.3, 0.3, 0.9, 5000, 3)), 0.9, 1e-6);
  // Scale and rotation by 90 degrees change it as lengths do.
  std::vector<std::array<float, 3>> e = VoxelEdges(0.5, 0.5, 2.0, 5000, 4);
  for (auto& v : e)
  {
    v = { { v[2], v[0], v[1] } };
  }
  EXPECT_NEAR(cw::FeatureScale(e), 2.0, 1e-6);
}

TEST(FeatureScale, AFewLongEdgesDoNotDecide)
{
  std::vector<std::array<float, 3>> e = VoxelEdges(1, 1, 1, 5000, 5);
  for (int i = 0; i < 100; ++i) // 2 %: a cap, a seam
  {
    e.push_back({ { 30.0f, 0.0f, 0.0f } });
  }
  EXPECT_NEAR(cw::FeatureScale(e), 1.0, 1e-6);
  e.push_back({ { NAN, 0.0f, 0.0f } }); // skipped, not propagated
  EXPECT_NEAR(cw::FeatureScale(e), 1.0, 1e-6);
}

TEST(FeatureScale, ACadTessellationHasNone)
{
  // Long slivers across flat faces beside fine strips on fillets: lengths spread over two
  // orders of magnitude, no stair steps to hide.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> logLength(std::log(0.1), std::log(40.0));
  std::vector<std::array<float, 3>> e;
  for (int i = 0; i < 5000; ++i)
  {
    e.push_back({ { float(std::exp(logLength(rng))), 0.0f, 0.0f } });
  }
  EXPECT_EQ(cw::FeatureScale(e), 0.0);
  EXPECT_EQ(cw::FeatureScale({}), 0.0);
}

TEST(FeatureScale, AtMostOnePercentOfTheModel)
{
  const std::vector<std::array<float, 3>> e = VoxelEdges(1, 1, 1, 5000, 7);
  EXPECT_NEAR(cw::FeatureScale(e, 500.0), 1.0, 1e-6);
  EXPECT_NEAR(cw::FeatureScale(e, 50.0), 0.5, 1e-6);
}
