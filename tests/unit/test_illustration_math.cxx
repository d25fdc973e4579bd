// The VTK-free arithmetic of illustrative rendering: the edge-shadow falloff of Li et al. 2007
// (section 5.4), readable part names, label anchors, and the two-column label layout (leaders
// never cross, labels never overlap).
#include "cwIllustrationMath.h"

#include <gtest/gtest.h>

#include <array>

#include <cmath>
#include <random>

namespace
{

cw::EdgeShadowStyle Paper()
{
  return cw::EdgeShadowStyle(); // D_img 10, D_depth 0.5 %, s in [0.6, 0.9], t in [1, 3]
}

} // namespace

TEST(EdgeShadow, AtTheEdgeGammaIsSForTheDiscrepancy)
{
  // Small discrepancy: s = s_max; at d_depth >= D_depth: s = s_min.
  EXPECT_DOUBLE_EQ(cw::EdgeShadowGamma(0, 0, 10, 1, 0.6, 0.9, 1, 3), 0.9);
  EXPECT_DOUBLE_EQ(cw::EdgeShadowGamma(0, 1, 10, 1, 0.6, 0.9, 1, 3), 0.6);
  EXPECT_DOUBLE_EQ(cw::EdgeShadowGamma(0, 5, 10, 1, 0.6, 0.9, 1, 3), 0.6); // clamped
  EXPECT_DOUBLE_EQ(cw::EdgeShadowGamma(0, 0.5, 10, 1, 0.6, 0.9, 1, 3), 0.75);
}

TEST(EdgeShadow, MatchesTheFormulaInside)
{
  // alpha = 0.25: s = 0.75 * 0.9 + 0.25 * 0.6 = 0.825, t = 0.75 * 3 + 0.25 * 1 = 2.5.
  const double g = cw::EdgeShadowGamma(4, 0.25, 10, 1, 0.6, 0.9, 1, 3);
  EXPECT_NEAR(g, 0.825 * std::pow(0.6, 2.5), 1e-12);
  // Large discrepancy: linear falloff, t = 1.
  EXPECT_NEAR(cw::EdgeShadowGamma(5, 2, 10, 1, 0.6, 0.9, 1, 3), 0.6 * 0.5, 1e-12);
}

TEST(EdgeShadow, VanishesAtAndBeyondTheRadius)
{
  EXPECT_EQ(cw::EdgeShadowGamma(10, 0.1, 10, 1, 0.6, 0.9, 1, 3), 0.0);
  EXPECT_EQ(cw::EdgeShadowGamma(25, 0.1, 10, 1, 0.6, 0.9, 1, 3), 0.0);
  EXPECT_EQ(cw::EdgeShadowGamma(1, 0.1, 0, 1, 0.6, 0.9, 1, 3), 0.0); // no radius, no shadow
}

TEST(EdgeShadow, TighterAndDarkerWhereTheDiscrepancyIsSmall)
{
  for (double d = 0; d < 10; d += 0.5)
  {
    const double small = cw::EdgeShadowGamma(d, 0.0, 10, 1, 0.6, 0.9, 1, 3);
    const double large = cw::EdgeShadowGamma(d, 1.0, 10, 1, 0.6, 0.9, 1, 3);
    // Darker at the edge...
    if (d == 0)
    {
      EXPECT_GT(small, large);
    }
    // ...and tighter: by mid-radius the small-discrepancy shadow has fallen below.
    if (d >= 5)
    {
      EXPECT_LT(small, large) << "d_img " << d;
    }
    // Monotone in d_img.
    EXPECT_GE(small, cw::EdgeShadowGamma(d + 0.5, 0.0, 10, 1, 0.6, 0.9, 1, 3));
    EXPECT_GE(large, cw::EdgeShadowGamma(d + 0.5, 1.0, 10, 1, 0.6, 0.9, 1, 3));
  }
}

TEST(EdgeShadow, StyleOverloadUsesTheModelSize)
{
  // D_depth = 0.5 % of 200 = 1 model unit.
  EXPECT_DOUBLE_EQ(cw::EdgeShadowGamma(0, 0.5, Paper(), 200.0),
    cw::EdgeShadowGamma(0, 0.5, 10, 1, 0.6, 0.9, 1, 3));
}

TEST(Anchors, DeepestVisiblePixelOfEachPart)
{
  // A 20x10 image: part 0 fills columns 0..9, part 1 a 3x3 square at (14..16, 4..6).
  cw::PartIdImage ids;
  ids.Width = 20;
  ids.Height = 10;
  ids.Ids.assign(200, -1);
  for (int y = 0; y < 10; ++y)
  {
    for (int x = 0; x < 10; ++x)
    {
      ids.Ids[y * 20 + x] = 0;
    }
  }
  for (int y = 4; y <= 6; ++y)
  {
    for (int x = 14; x <= 16; ++x)
    {
      ids.Ids[y * 20 + x] = 1;
    }
  }
  auto a = cw::ChooseLabelAnchors(ids, { 1, 0, 2 });
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].Part, 1);
  EXPECT_DOUBLE_EQ(a[0].X, 15.5);
  EXPECT_DOUBLE_EQ(a[0].Y, 5.5);
  EXPECT_EQ(a[0].VisiblePixels, 9);
  EXPECT_EQ(a[1].VisiblePixels, 100);
  EXPECT_EQ(ids.At(int(a[1].X), int(a[1].Y)), 0);
  // The centre of the 10x10 block is 4-5 pixels from every edge.
  EXPECT_GE(a[1].X, 4.0);
  EXPECT_LE(a[1].X, 6.0);
  EXPECT_GE(a[1].Depth, 4.0);
  EXPECT_EQ(a[2].VisiblePixels, 0); // hidden part: no anchor
  auto profile = cw::ComputeSilhouetteProfile(ids);
  EXPECT_EQ(profile.MinX[5], 0);
  EXPECT_EQ(profile.MaxX[5], 16);
  EXPECT_EQ(profile.MaxX[0], 9);
}

namespace
{

void ExpectValidLayout(const std::vector<cw::LabelRequest>& req,
  const std::vector<cw::LabelPlacement>& out, const cw::LabelLayoutParameters& par,
  size_t expectPlaced)
{
  ASSERT_EQ(out.size(), req.size());
  size_t placed = 0;
  for (size_t i = 0; i < out.size(); ++i)
  {
    if (!out[i].Placed)
    {
      continue;
    }
    ++placed;
    EXPECT_GE(out[i].Y, par.Margin - 1e-9);
    EXPECT_LE(out[i].Y + out[i].Height, par.ImageHeight - par.Margin + 1e-9);
    // The leader meets the label at its inner edge, at mid-height.
    EXPECT_DOUBLE_EQ(out[i].LeaderX, out[i].Left ? out[i].X + out[i].Width : out[i].X);
    EXPECT_DOUBLE_EQ(out[i].LeaderY, out[i].Y + 0.5 * out[i].Height);
    for (size_t j = i + 1; j < out.size(); ++j)
    {
      if (!out[j].Placed)
      {
        continue;
      }
      EXPECT_FALSE(cw::LabelsOverlap(out[i], out[j])) << "labels " << i << " and " << j;
      EXPECT_FALSE(cw::SegmentsCross(req[i].AnchorX, req[i].AnchorY, out[i].LeaderX, out[i].LeaderY,
        req[j].AnchorX, req[j].AnchorY, out[j].LeaderX, out[j].LeaderY))
        << "leaders " << i << " and " << j << " cross";
    }
  }
  EXPECT_EQ(placed, expectPlaced);
}

} // namespace

TEST(Segments, CrossingIsProper)
{
  EXPECT_TRUE(cw::SegmentsCross(0, 0, 2, 2, 0, 2, 2, 0));
  EXPECT_FALSE(cw::SegmentsCross(0, 0, 2, 2, 2, 2, 3, 0)); // shared end
  EXPECT_FALSE(cw::SegmentsCross(0, 0, 1, 1, 2, 2, 3, 3)); // collinear, apart
  EXPECT_FALSE(cw::SegmentsCross(0, 0, 1, 0, 0, 1, 1, 1)); // parallel
}

TEST(LabelLayout, RandomAnchorSetsNeverCrossOrOverlap)
{
  std::mt19937 rng(20070805); // fixed seed
  std::uniform_real_distribution<double> ux(200, 600), uy(60, 540), uw(40, 160);
  cw::LabelLayoutParameters par; // 800 x 600
  // A blob-shaped silhouette in the middle of the image.
  cw::SilhouetteProfile profile;
  profile.MinX.assign(600, -1);
  profile.MaxX.assign(600, -1);
  for (int y = 50; y < 550; ++y)
  {
    const double half = 220 * std::sqrt(1 - std::pow((y - 300) / 250.0, 2));
    profile.MinX[y] = static_cast<int>(400 - half);
    profile.MaxX[y] = static_cast<int>(400 + half);
  }
  for (int trial = 0; trial < 200; ++trial)
  {
    const size_t n = 20 + trial % 21; // 20..40 labels
    std::vector<cw::LabelRequest> req(n);
    for (auto& r : req)
    {
      r.AnchorX = ux(rng);
      r.AnchorY = uy(rng);
      r.Width = uw(rng);
      r.Height = 14;
    }
    auto out = cw::LayoutLabels(req, trial % 2 ? &profile : nullptr, par);
    ExpectValidLayout(req, out, par, n);
    if (HasFailure())
    {
      FAIL() << "trial " << trial << " with " << n << " labels";
    }
  }
}

TEST(LabelLayout, ClusteredAnchorsAndFullColumns)
{
  // All anchors in a small cluster on the left: the columns balance and still stack.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(300, 320), uy(280, 300);
  cw::LabelLayoutParameters par;
  std::vector<cw::LabelRequest> req(30);
  for (auto& r : req)
  {
    r.AnchorX = ux(rng);
    r.AnchorY = uy(rng);
    r.Width = 90;
    r.Height = 14;
  }
  auto out = cw::LayoutLabels(req, nullptr, par);
  ExpectValidLayout(req, out, par, 30);

  // More labels than two columns hold: the first ones (priority order) are placed.
  par.ImageHeight = 100; // (100 - 12 - 14) / 16 + 1 = 5 per column
  out = cw::LayoutLabels(req, nullptr, par);
  ExpectValidLayout(req, out, par, 10);
  for (size_t i = 0; i < out.size(); ++i)
  {
    EXPECT_EQ(out[i].Placed, i < 10);
  }
}

TEST(LabelLayout, LabelsSitOutsideTheSilhouetteAndNearTheirAnchors)
{
  // Two anchors, one on each side of a centred object: each label goes to its own side, at its
  // anchor's height, Gap pixels outside the silhouette.
  cw::SilhouetteProfile profile;
  profile.MinX.assign(600, 300);
  profile.MaxX.assign(600, 499);
  cw::LabelLayoutParameters par;
  std::vector<cw::LabelRequest> req(2);
  req[0] = { 320, 200, 80, 14 };
  req[1] = { 480, 400, 80, 14 };
  auto out = cw::LayoutLabels(req, &profile, par);
  ASSERT_TRUE(out[0].Placed && out[1].Placed);
  EXPECT_TRUE(out[0].Left);
  EXPECT_FALSE(out[1].Left);
  EXPECT_DOUBLE_EQ(out[0].LeaderX, 300 - par.Gap);
  EXPECT_DOUBLE_EQ(out[1].LeaderX, 500 + par.Gap);
  EXPECT_DOUBLE_EQ(out[0].LeaderY, 200);
  EXPECT_DOUBLE_EQ(out[1].LeaderY, 400);
}

TEST(LabelLayout, ARequestedSideIsKeptThroughBalancingAndExchanges)
{
  // Random anchors, a third of them bound to the column away from their anchor: every bound
  // label lands in its column, and the layout stays valid (no overlap, no crossing).
  std::mt19937 rng(2007);
  std::uniform_real_distribution<double> ux(200, 600), uy(60, 540), uw(40, 160);
  cw::LabelLayoutParameters par;
  for (int trial = 0; trial < 100; ++trial)
  {
    std::vector<cw::LabelRequest> req(12 + trial % 9);
    for (size_t i = 0; i < req.size(); ++i)
    {
      req[i].AnchorX = ux(rng);
      req[i].AnchorY = uy(rng);
      req[i].Width = uw(rng);
      req[i].Height = 14;
      if (i % 3 == 0)
      {
        req[i].Side = req[i].AnchorX < 400 ? 1 : 0;
      }
    }
    auto out = cw::LayoutLabels(req, nullptr, par);
    for (size_t i = 0; i < req.size(); ++i)
    {
      ASSERT_TRUE(out[i].Placed);
      EXPECT_TRUE(req[i].Side < 0 || out[i].Left == (req[i].Side == 0)) << "label " << i;
      for (size_t j = i + 1; j < req.size(); ++j)
      {
        EXPECT_FALSE(cw::LabelsOverlap(out[i], out[j])) << "labels " << i << " and " << j;
        // Exchanges that keep the sides undo every crossing but one of a bound label's leader
        // with a label of the other column (the only exchange that would undo it is barred).
        if (out[i].Left == out[j].Left || (req[i].Side < 0 && req[j].Side < 0))
        {
          EXPECT_FALSE(cw::SegmentsCross(req[i].AnchorX, req[i].AnchorY, out[i].LeaderX,
            out[i].LeaderY, req[j].AnchorX, req[j].AnchorY, out[j].LeaderX, out[j].LeaderY))
            << "leaders " << i << " and " << j << " cross";
        }
      }
    }
    if (HasFailure())
    {
      FAIL() << "trial " << trial;
    }
  }
  // A column asked for by more labels than it holds keeps the first ones (priority order).
  par.ImageHeight = 100; // 5 per column
  std::vector<cw::LabelRequest> req(8);
  for (size_t i = 0; i < req.size(); ++i)
  {
    req[i] = { 300.0 + i, 50.0, 60, 14, 1 };
  }
  auto out = cw::LayoutLabels(req, nullptr, par);
  ExpectValidLayout(req, out, par, 5);
  for (size_t i = 0; i < req.size(); ++i)
  {
    EXPECT_EQ(out[i].Placed, i < 5);
    EXPECT_TRUE(!out[i].Placed || !out[i].Left);
  }
}

TEST(LabelLayout, LeaderEndsAndThePixelsALeaderPassesOver)
{
  cw::LabelPlacement p;
  p.Placed = true;
  p.X = 100;
  p.Y = 50;
  p.Width = 40;
  p.Height = 10;
  p.LeaderX = 100;
  p.LeaderY = 55;
  EXPECT_EQ(cw::LeaderEnd(p, 20, 30), (std::array<double, 2>{ 100, 55 }));  // left of it
  EXPECT_EQ(cw::LeaderEnd(p, 200, 30), (std::array<double, 2>{ 140, 55 })); // right of it
  EXPECT_EQ(cw::LeaderEnd(p, 120, 10), (std::array<double, 2>{ 120, 50 })); // below it
  EXPECT_EQ(cw::LeaderEnd(p, 120, 90), (std::array<double, 2>{ 120, 60 })); // above it
  EXPECT_EQ(cw::LeaderEnd(p, 120, 55), (std::array<double, 2>{ 100, 55 })); // under it

  // A 20 x 8 image with part 1 in columns 5..9 and part 2 in columns 12..13: a horizontal
  // segment across row 3 passes over 5 and 2 of their pixels; a vertical one over none of 1.
  cw::PartIdImage ids;
  ids.Width = 20;
  ids.Height = 8;
  ids.Ids.assign(160, 0);
  for (int y = 0; y < 8; ++y)
  {
    for (int x = 5; x <= 9; ++x)
    {
      ids.Ids[y * 20 + x] = 1;
    }
    ids.Ids[y * 20 + 12] = ids.Ids[y * 20 + 13] = 2;
  }
  EXPECT_EQ(cw::SegmentPixelsOnParts(ids, { 1 }, 0.5, 3.5, 19.5, 3.5), 5);
  EXPECT_EQ(cw::SegmentPixelsOnParts(ids, { 2 }, 0.5, 3.5, 19.5, 3.5), 2);
  EXPECT_EQ(cw::SegmentPixelsOnParts(ids, { 1, 2 }, 19.5, 3.5, 0.5, 3.5), 7);
  EXPECT_EQ(cw::SegmentPixelsOnParts(ids, { 1 }, 2.5, 0.5, 2.5, 7.5), 0);
  EXPECT_EQ(cw::SegmentPixelsOnParts(ids, { 1 }, -50, 3.5, -10, 3.5), 0); // off the image
}

TEST(LabelLayout, EmptyInput)
{
  EXPECT_TRUE(cw::LayoutLabels({}, nullptr, cw::LabelLayoutParameters()).empty());
}
