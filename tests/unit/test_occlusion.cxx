// Occlusion graph and view selection (Li et al. 2007, 5.2) on an exact fake measurement: each
// part a per-pixel depth map; a render shows, per pixel, the nearest listed part.
#include "cwOcclusionGraph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
constexpr float Far = std::numeric_limits<float>::infinity();

class DepthFake : public cw::VisibilityMeasurement
{
public:
  DepthFake(int w, int h, int parts)
    : W(w)
    , H(h)
    , Depth(parts, std::vector<float>(static_cast<size_t>(w) * h, Far))
  {
  }
  int NumberOfParts() const override { return static_cast<int>(this->Depth.size()); }
  cw::PartIndexImage Render(const std::vector<int>& parts) override
  {
    ++this->Calls;
    cw::PartIndexImage image;
    image.Width = this->W;
    image.Height = this->H;
    image.Ids.assign(static_cast<size_t>(this->W) * this->H, -1);
    for (size_t k = 0; k < image.Ids.size(); ++k)
    {
      float best = Far;
      for (int p : parts)
      {
        if (this->Depth[p][k] < best)
        {
          best = this->Depth[p][k];
          image.Ids[k] = p;
        }
      }
    }
    return image;
  }
  void Disc(int part, double cx, double cy, double r, float depth)
  {
    for (int y = 0; y < this->H; ++y)
    {
      for (int x = 0; x < this->W; ++x)
      {
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r)
        {
          this->Depth[part][static_cast<size_t>(y) * this->W + x] = depth;
        }
      }
    }
  }
  int W, H, Calls = 0;
  std::vector<std::vector<float>> Depth;
};

TEST(OcclusionGraph, NestedConcentricShellsGiveThreeLayersAndAChain)
{
  // Three nested spheres seen from outside: the outer one is nearest wherever it covers.
  DepthFake fake(64, 64, 3);
  fake.Disc(0, 32, 32, 10, 3.0f); // inner, deepest
  fake.Disc(1, 32, 32, 20, 2.0f); // middle
  fake.Disc(2, 32, 32, 30, 1.0f); // outer
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(fake);
  ASSERT_EQ(g.Layers.size(), 3u);
  EXPECT_EQ(g.Layers[0], std::vector<int>({ 2 }));
  EXPECT_EQ(g.Layers[1], std::vector<int>({ 1 }));
  EXPECT_EQ(g.Layers[2], std::vector<int>({ 0 }));
  // Outer -> middle -> inner, and no outer -> inner edge: the middle shell intervenes.
  ASSERT_EQ(g.Edges.size(), 2u);
  EXPECT_EQ(g.Edges[0].Occluder, 1);
  EXPECT_EQ(g.Edges[0].Occluded, 0);
  EXPECT_EQ(g.Edges[1].Occluder, 2);
  EXPECT_EQ(g.Edges[1].Occluded, 1);
  EXPECT_EQ(g.Edges[0].Pixels, g.VisiblePixels[0]); // the middle covers all of the inner
  EXPECT_EQ(g.Ancestors(0), std::vector<int>({ 1, 2 }));
  EXPECT_EQ(g.Descendants(2), std::vector<int>({ 0, 1 }));
  EXPECT_EQ(g.DeepestFirst(), std::vector<int>({ 0, 1, 2 }));
  for (int p = 0; p < 3; ++p)
  {
    EXPECT_DOUBLE_EQ(g.VisibilityRatio[p], 1.0);
  }
}

TEST(OcclusionGraph, NoSufficientlyVisiblePartTakesTheHighestRatio)
{
  // Two parts that occlude each other (interlocked): neither is 90% visible.
  DepthFake fake(20, 10, 2);
  for (int y = 0; y < 10; ++y)
  {
    for (int x = 0; x < 20; ++x)
    {
      const size_t k = static_cast<size_t>(y) * 20 + x;
      if (x < 12)
      {
        fake.Depth[0][k] = y < 5 ? 1.0f : 2.0f;
      }
      if (x >= 6)
      {
        fake.Depth[1][k] = y < 5 ? 2.0f : 1.0f;
      }
    }
  }
  // Part 0: 120 px, 90 visible (0.75); part 1: 140 px, 110 visible (0.786): part 1 first.
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(fake);
  ASSERT_EQ(g.Layers.size(), 2u);
  EXPECT_EQ(g.Layers[0], std::vector<int>({ 1 }));
  EXPECT_EQ(g.Layers[1], std::vector<int>({ 0 }));
  EXPECT_NEAR(g.VisibilityRatio[1], 110.0 / 140.0, 1e-12);
  ASSERT_EQ(g.Edges.size(), 1u);
  EXPECT_EQ(g.Edges[0].Occluder, 1);
}

TEST(OcclusionGraph, SmallOverlapsMakeNoEdgeAndHiddenPartsNoLayer)
{
  DepthFake fake(40, 40, 3);
  fake.Disc(0, 20, 20, 10, 2.0f);
  fake.Disc(1, 31, 20, 3, 1.0f);   // covers well under 20% of part 0
  fake.Disc(2, 100, 100, 3, 1.0f); // off screen
  cw::OcclusionGraphParameters p;
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(fake, p);
  EXPECT_TRUE(g.Edges.empty());
  EXPECT_EQ(g.Layer[2], -1);
  EXPECT_EQ(g.Layers.size(), 1u); // 0 stays above 0.9 visible with 1 in front
}

TEST(ViewSelection, EnergyCountsOccludersTwiceAndAreaOnce)
{
  DepthFake fake(64, 64, 3);
  fake.Disc(0, 32, 32, 10, 3.0f);
  fake.Disc(1, 32, 32, 20, 2.0f);
  fake.Disc(2, 32, 32, 30, 1.0f);
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(fake);
  const long area = g.AlonePixels[0];
  const cw::ViewEnergy e = cw::ComputeViewEnergy(g, { 0 }, area, 64 * 64);
  EXPECT_DOUBLE_EQ(e.MeanOccluders, 2.0);
  EXPECT_DOUBLE_EQ(e.Energy, 4.0 + (4096.0 - area) / 4096.0);
  // Two targets: mean of 2 and 0 occluders.
  EXPECT_DOUBLE_EQ(cw::ComputeViewEnergy(g, { 0, 2 }, 0, 4096).MeanOccluders, 1.0);
  // The view with fewer occluders wins even with a smaller area; ties go to the larger area.
  std::vector<cw::ViewEnergy> views(3);
  views[0].Energy = 2.0 + 0.1;
  views[1].Energy = 0.0 + 0.9;
  views[2].Energy = 0.0 + 0.5;
  EXPECT_EQ(cw::SelectView(views), 2);
  EXPECT_EQ(cw::SelectView({}), -1);
}

TEST(ViewSelection, TargetAreaIsTheUnionOfTheFootprints)
{
  // Issue 24: two overlapping targets (discs of radius 10 whose centres are 10 apart) and one
  // in front of both: a_v is the area of the union of the two drawn alone, whatever is in
  // front, so the lens where they overlap counts once.
  DepthFake fake(64, 64, 3);
  fake.Disc(0, 27, 32, 10, 2.0f);
  fake.Disc(1, 37, 32, 10, 3.0f);
  fake.Disc(2, 32, 32, 30, 1.0f); // occluder: not drawn for a_v
  const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(fake);
  long unionPixels = 0, lens = 0;
  for (size_t k = 0; k < fake.Depth[0].size(); ++k)
  {
    const bool a = fake.Depth[0][k] < Far, b = fake.Depth[1][k] < Far;
    unionPixels += a || b;
    lens += a && b;
  }
  ASSERT_GT(lens, 50); // the test needs an overlap
  EXPECT_EQ(cw::TargetPixels(fake, { 0, 1 }), unionPixels);
  EXPECT_EQ(cw::TargetPixels(fake, { 0, 1 }), g.AlonePixels[0] + g.AlonePixels[1] - lens);
  EXPECT_EQ(cw::TargetPixels(fake, { 1, 1, 7, -1 }), g.AlonePixels[1]); // repeats, bad ids
  EXPECT_EQ(cw::TargetPixels(fake, {}), 0);
}

TEST(CandidateViews, CanonicalAndSphereViewsFrameTheBounds)
{
  const std::array<double, 6> b = { { -1, 1, -2, 2, 0, 4 } };
  const auto views = cw::CandidateViews(b, 8, 30.0);
  ASSERT_EQ(views.size(), 14u);
  EXPECT_EQ(views[0].Name, "anterior");
  const double r = 0.5 * std::sqrt(4.0 + 16.0 + 16.0);
  for (const auto& v : views)
  {
    const auto& p = v.Camera.Position;
    const auto& f = v.Camera.FocalPoint;
    EXPECT_DOUBLE_EQ(f[2], 2.0);
    const double d =
      std::sqrt(std::pow(p[0] - f[0], 2) + std::pow(p[1] - f[1], 2) + std::pow(p[2] - f[2], 2));
    EXPECT_NEAR(d * std::sin(15.0 * M_PI / 180.0), r, 1e-9) << v.Name;
  }
  EXPECT_NEAR(views[0].Camera.Position[1],
    views[0].Camera.FocalPoint[1] + r / std::sin(15.0 * M_PI / 180.0), 1e-9);
}

} // namespace
