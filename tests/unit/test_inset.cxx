// Inset constraints, the automatic cutaway and two-way propagation (Li et al. 2007, 5.3, 7.1,
// 7.2) on constructed view rays: parallel rays along -z through a grid, crossing analytic
// parts (axis-aligned boxes, a cylinder along x), so every crossing is exact.
#include "cwInsetSolver.h"
#include "cwPartMapping.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
using Eigen::Vector3d;

struct Box
{
  Vector3d Lo, Hi;
};

cw::RigPart BoxPart(const Box& b)
{
  cw::RigPart p;
  p.Type = cw::PartType::Box;
  p.HasFrame = true;
  p.Frame.Origin = { { 0, 0, 0 } };
  p.Frame.ExtentMin = { { b.Lo.x(), b.Lo.y(), b.Lo.z() } };
  p.Frame.ExtentMax = { { b.Hi.x(), b.Hi.y(), b.Hi.z() } };
  return p;
}

/// A cylinder of radius r around the x axis from x0 to x1, rigged as a long tube whose v = 0
/// points at the viewer (+z), so the part in front of a target straddles v = 0.
cw::RigPart TubePart(double x0, double x1, double r)
{
  cw::RigPart p;
  p.Type = cw::PartType::LongTube;
  for (double x : { x0, x1 })
  {
    p.Tube.Points.push_back({ { x, 0, 0 } });
    p.Tube.Tangents.push_back({ { 1, 0, 0 } });
    p.Tube.Normals.push_back({ { 0, 0, 1 } });
    p.Tube.Binormals.push_back({ { 0, -1, 0 } });
    p.Tube.Radii.push_back(r);
  }
  return p;
}

struct Scene
{
  std::vector<Box> Boxes;
  struct Tube
  {
    int Part;
    double X0, X1, R;
  };
  std::vector<Tube> Tubes;
  cw::InsetProblem Problem;

  /// Rays through a grid of spacing h over [-extent, extent]^2, from z = 10 down.
  void CastRays(double extent, double h)
  {
    const int n = static_cast<int>(std::round(2 * extent / h));
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        cw::ViewRay ray;
        ray.X = i;
        ray.Y = j;
        ray.Origin = Vector3d(-extent + i * h, -extent + j * h, 10.0);
        ray.Direction = Vector3d(0, 0, -1);
        ray.Spacing = h;
        const double x = ray.Origin.x(), y = ray.Origin.y();
        for (size_t b = 0; b < this->Boxes.size(); ++b)
        {
          const Box& bx = this->Boxes[b];
          if (x >= bx.Lo.x() && x <= bx.Hi.x() && y >= bx.Lo.y() && y <= bx.Hi.y())
          {
            for (double z : { bx.Hi.z(), bx.Lo.z() })
            {
              ray.Hits.push_back({ static_cast<int>(b), 10.0 - z, Vector3d(x, y, z) });
            }
          }
        }
        for (const Tube& t : this->Tubes)
        {
          if (x >= t.X0 && x <= t.X1 && std::abs(y) < t.R)
          {
            const double z = std::sqrt(t.R * t.R - y * y);
            for (double s : { z, -z })
            {
              ray.Hits.push_back({ t.Part, 10.0 - s, Vector3d(x, y, s) });
            }
          }
        }
        std::sort(ray.Hits.begin(), ray.Hits.end(),
          [](const cw::RayHit& a, const cw::RayHit& b) { return a.T < b.T; });
        if (!ray.Hits.empty())
        {
          this->Problem.Rays.push_back(ray);
        }
      }
    }
  }
};

/// Nested boxes, innermost last; the graph a chain outer -> ... -> inner.
Scene NestedBoxes(const std::vector<double>& halfSizes)
{
  Scene s;
  const int n = static_cast<int>(halfSizes.size());
  for (double a : halfSizes)
  {
    s.Boxes.push_back({ Vector3d::Constant(-a), Vector3d::Constant(a) });
    s.Problem.Mappings.emplace_back(BoxPart(s.Boxes.back()));
  }
  cw::OcclusionGraph& g = s.Problem.Graph;
  g.Layer.resize(n);
  g.AlonePixels.assign(n, 100);
  g.VisiblePixels.assign(n, 100);
  g.VisibilityRatio.assign(n, 1.0);
  for (int i = 0; i < n; ++i)
  {
    g.Layers.push_back({ i });
    g.Layer[i] = i;
    if (i > 0)
    {
      g.Edges.push_back({ i - 1, i, 100 });
    }
  }
  s.CastRays(halfSizes.front() + 0.5, 0.05);
  return s;
}

/// The x interval a box cut opens, in model units.
std::pair<double, double> OpeningX(const Box& b, const cw::PartCut& c)
{
  const double len = b.Hi.x() - b.Lo.x();
  return { b.Lo.x() + c.Range.U0 * len, b.Lo.x() + c.Range.U1 * len };
}
std::pair<double, double> OpeningY(const Box& b, const cw::PartCut& c)
{
  const double len = b.Hi.y() - b.Lo.y();
  return { b.Lo.y() + c.Range.V0 * len, b.Lo.y() + c.Range.V1 * len };
}

TEST(InsetSolver, NestedBoxesFormTerraces)
{
  Scene s = NestedBoxes({ 4.0, 3.0, 2.0, 1.0 });
  const cw::AutomaticCutaway sol = cw::SolveAutomaticCutaway(s.Problem, { 3 });
  // Start of the animation: everything above the target fully open, the target closed.
  for (int p = 0; p < 3; ++p)
  {
    EXPECT_TRUE(sol.Initial.Cuts[p].Open);
    EXPECT_DOUBLE_EQ(sol.Initial.Cuts[p].Range.U0, 0.0);
    EXPECT_DOUBLE_EQ(sol.Initial.Cuts[p].Range.U1, 1.0);
  }
  EXPECT_FALSE(sol.Initial.Cuts[3].Open);
  EXPECT_FALSE(sol.Final.Cuts[3].Open);
  for (int p = 0; p < 3; ++p)
  {
    ASSERT_TRUE(sol.Final.Cuts[p].Open) << p;
  }
  // The innermost occluder opens over the target's footprint; each cut above is wider on
  // every side by at least the inset amount of the part below (5% of its largest extent).
  const auto x2 = OpeningX(s.Boxes[2], sol.Final.Cuts[2]);
  EXPECT_LE(x2.first, -1.0);
  EXPECT_GE(x2.second, 1.0);
  for (int p = 1; p >= 0; --p)
  {
    const double inset = 0.05 * (s.Boxes[p + 1].Hi.x() - s.Boxes[p + 1].Lo.x());
    const auto inner = OpeningX(s.Boxes[p + 1], sol.Final.Cuts[p + 1]);
    const auto outer = OpeningX(s.Boxes[p], sol.Final.Cuts[p]);
    EXPECT_LE(outer.first, inner.first - inset) << p;
    EXPECT_GE(outer.second, inner.second + inset) << p;
    const auto innerY = OpeningY(s.Boxes[p + 1], sol.Final.Cuts[p + 1]);
    const auto outerY = OpeningY(s.Boxes[p], sol.Final.Cuts[p]);
    EXPECT_LE(outerY.first, innerY.first - inset) << p;
    EXPECT_GE(outerY.second, innerY.second + inset) << p;
    // Closed as far as possible: no wider than the inset and two ray spacings of margin more.
    EXPECT_GE(outer.first, inner.first - inset - 0.25) << p;
  }
  // The depth axis runs from the front face to the target, not through the back.
  for (int p = 0; p < 3; ++p)
  {
    EXPECT_DOUBLE_EQ(sol.Final.Cuts[p].Range.W1, 1.0);
    EXPECT_GT(sol.Final.Cuts[p].Range.W0, 0.5);
  }
  EXPECT_TRUE(cw::OccludedTargetRays(s.Problem, sol.Final, { 3 }).empty());
  EXPECT_TRUE(cw::CheckInsetConstraints(s.Problem, sol.Final).empty());
}

TEST(InsetSolver, NeverLeavesATargetOccluded)
{
  // A target box inside a cylinder (v = 0 facing the viewer: the opening wraps around v = 0),
  // behind a box that covers part of it and beside a box that does not.
  Scene s;
  s.Boxes = { { Vector3d(-1, -0.5, -0.5), Vector3d(1, 0.5, 0.5) },
    { Vector3d(-3, -0.2, 2.0), Vector3d(0.3, 2.0, 2.5) },
    { Vector3d(2.5, -2, -2), Vector3d(3, 2, 2) } };
  for (const Box& b : s.Boxes)
  {
    s.Problem.Mappings.emplace_back(BoxPart(b));
  }
  s.Tubes.push_back({ 3, -2.0, 2.0, 1.5 });
  s.Problem.Mappings.emplace_back(TubePart(-2.0, 2.0, 1.5));
  // No graph: the solver must still clear every ray.
  s.CastRays(3.5, 0.05);
  const cw::AutomaticCutaway sol = cw::SolveAutomaticCutaway(s.Problem, { 0 });
  EXPECT_TRUE(cw::OccludedTargetRays(s.Problem, sol.Final, { 0 }).empty());
  EXPECT_FALSE(sol.Final.Cuts[0].Open);
  EXPECT_TRUE(sol.Final.Cuts[1].Open);
  EXPECT_FALSE(sol.Final.Cuts[2].Open); // never in front of the target
  const cw::PartCut& tube = sol.Final.Cuts[3];
  ASSERT_TRUE(tube.Open);
  // A wedge over the front only, across v = 0, not the full turn; along u about the target's
  // length (x in [-1, 1] of [-2, 2]).
  EXPECT_LT(tube.Range.V1 - tube.Range.V0, 0.5);
  EXPECT_GT(tube.Phase, 0.5); // starts just below a full turn: the range wraps
  EXPECT_NEAR(tube.Range.U0, 0.25, 0.03);
  EXPECT_NEAR(tube.Range.U1, 0.75, 0.03);
  // Without the tube's cut, the target is occluded: the check can fail.
  cw::CutawayState broken = sol.Final;
  broken.Cuts[3] = cw::PartCut{};
  EXPECT_FALSE(cw::OccludedTargetRays(s.Problem, broken, { 0 }).empty());
}

TEST(InsetSolver, TwoWayPropagationKeepsEveryConstraint)
{
  Scene s = NestedBoxes({ 5.0, 4.0, 3.0, 2.0, 1.0 });
  const cw::AutomaticCutaway sol = cw::SolveAutomaticCutaway(s.Problem, { 4 });
  ASSERT_TRUE(cw::CheckInsetConstraints(s.Problem, sol.Final).empty());

  // Widen the middle cut: its occluders must widen too, to keep clearing it.
  cw::CutawayState state = sol.Final;
  cw::PartCut wide = state.Cuts[2];
  wide.Range.U0 = std::max(0.0, wide.Range.U0 - 0.2);
  wide.Range.U1 = std::min(1.0, wide.Range.U1 + 0.2);
  EXPECT_FALSE(cw::CheckInsetConstraints(s.Problem,
    [&]
    {
      cw::CutawayState t = state;
      t.Cuts[2] = wide;
      return t;
    }())
                 .empty());
  EXPECT_GT(cw::PropagateInsets(s.Problem, state, 2, wide), 0);
  EXPECT_TRUE(cw::CheckInsetConstraints(s.Problem, state).empty());
  EXPECT_LT(state.Cuts[1].Range.U0, sol.Final.Cuts[1].Range.U0);
  EXPECT_LT(state.Cuts[0].Range.U0, sol.Final.Cuts[0].Range.U0);

  // Narrow it well below the target's footprint: the cut below must shrink into it.
  cw::PartCut narrow = state.Cuts[2];
  narrow.Range.U0 = 0.45;
  narrow.Range.U1 = 0.55;
  narrow.Range.V0 = 0.45;
  narrow.Range.V1 = 0.55;
  EXPECT_GT(cw::PropagateInsets(s.Problem, state, 2, narrow), 0);
  for (const auto& v : cw::CheckInsetConstraints(s.Problem, state))
  {
    ADD_FAILURE() << v.Occluder << " -> " << v.Occluded << " short by " << v.Amount;
  }
  const auto x3 = OpeningX(s.Boxes[3], state.Cuts[3]);
  const auto x2 = OpeningX(s.Boxes[2], state.Cuts[2]);
  EXPECT_TRUE(!state.Cuts[3].Open || (x3.first >= x2.first && x3.second <= x2.second));
  EXPECT_EQ(state.Cuts[2].Range.U0, 0.45); // the manipulated cut stays as set
}

TEST(PartMapping, ParametersOfBoxAndTube)
{
  const cw::PartMapping box(BoxPart({ Vector3d(0, 0, 0), Vector3d(2, 4, 8) }));
  EXPECT_TRUE(box.Contains({ true, { 0.2, 0.6, 0, 1, 0, 1 }, 0, false }, Vector3d(1, 2, 3)));
  EXPECT_FALSE(box.Contains({ true, { 0.6, 1.0, 0, 1, 0, 1 }, 0, false }, Vector3d(1, 2, 3)));
  EXPECT_TRUE(box.ToParameters(Vector3d(1, 1, 2)).isApprox(Vector3d(0.5, 0.25, 0.25)));
  EXPECT_NEAR(box.InsetDistance(0.05), 0.4, 1e-12);
  const cw::PartMapping tube(TubePart(0, 10, 2));
  const Vector3d t = tube.ToParameters(Vector3d(5, -1, 0)); // along the binormal (0,-1,0)
  EXPECT_NEAR(t[0], 0.5, 1e-12);
  EXPECT_NEAR(t[1], 0.25, 1e-12);
  EXPECT_NEAR(t[2], 0.5, 1e-12);
  EXPECT_NEAR(tube.ToParameters(Vector3d(5, -1, 0), 0.2)[1], 0.05, 1e-12);
  // Interpolation for the animation: closed to open grows from the middle.
  cw::PartCut open{ true, { 0.2, 0.6, 0, 1, 0.5, 1 }, 0, false };
  const cw::PartCut half = cw::InterpolateCut(cw::PartCut{}, open, 0.5);
  EXPECT_NEAR(half.Range.U0, 0.3, 1e-12);
  EXPECT_NEAR(half.Range.U1, 0.5, 1e-12);
  EXPECT_TRUE(cw::InterpolateCut(cw::PartCut{}, open, 1.0).Open);
}

TEST(PartMapping, TubeAngleFollowsAFrameTurningBetweenNearlyOppositeNormals)
{
  // Issue 24: the axis' end normals 170 degrees apart (a Frenet flip, nearly). v of a point at
  // a fixed direction from the axis then changes linearly along it, the frame turning at a
  // constant rate; interpolating the normals linearly swung it through ~90 degrees mid-way.
  cw::RigPart p = TubePart(0, 10, 1);
  const double end = 170 * M_PI / 180;
  p.Tube.Normals[1] = { { 0, std::sin(end), std::cos(end) } };
  p.Tube.Binormals[1] = { { 0, -std::cos(end), std::sin(end) } };
  const cw::PartMapping m(p);
  ASSERT_TRUE(m.IsCuttable());
  for (int i = 1; i < 10; ++i)
  {
    const double x = i;
    const double v = m.ToParameters(Vector3d(x, 0, 0.5))[1]; // along the first normal
    const double expected = (x / 10) * end / (2 * M_PI);
    EXPECT_NEAR(v, expected, 1e-9) << "x " << x;
  }
}

TEST(PartMapping, InterpolationTurnsATubeWedgeTheShortWayRound)
{
  // From the wedge [0.90, 1.00] turns (phase 0.9) to [0.10, 0.25] (phase 0.1): the short way
  // crosses v = 0, not v = 0.5. Absolute angle of a cut's ends: phase + V.
  const cw::PartCut a{ true, { 0.2, 0.8, 0.0, 0.10, 0.3, 1 }, 0.9, false };
  const cw::PartCut b{ true, { 0.4, 0.6, 0.0, 0.15, 0.3, 1 }, 0.1, false };
  auto ends = [](const cw::PartCut& c)
  { return std::make_pair(c.Phase + c.Range.V0, c.Phase + c.Range.V1); };
  // Turns between two angles the short way, in (-0.5, 0.5].
  auto turn = [](double x, double y)
  {
    double d = y - x;
    d -= std::round(d);
    return d;
  };
  const cw::PartCut mid = cw::InterpolateCut(a, b, 0.5);
  EXPECT_TRUE(mid.Open);
  EXPECT_NEAR(mid.Range.U0, 0.3, 1e-12);
  EXPECT_NEAR(mid.Range.V1 - mid.Range.V0, 0.125, 1e-12); // width lerped
  EXPECT_NEAR(turn(0.0, ends(mid).first), 0.0, 1e-12);    // start: halfway 0.9 -> 1.1
  EXPECT_NEAR(turn(0.0, ends(mid).second), 0.125, 1e-12); // end: halfway 1.0 -> 1.25
  // Continuity: each end moves by at most its share of the way per step, never jumping.
  auto prev = ends(a);
  for (int k = 1; k <= 100; ++k)
  {
    const cw::PartCut c = cw::InterpolateCut(a, b, k / 100.0);
    const auto e = ends(c);
    EXPECT_LE(std::abs(turn(prev.first, e.first)), 0.2 / 100 + 1e-9) << k;
    EXPECT_LE(std::abs(turn(prev.second, e.second)), 0.25 / 100 + 1e-9) << k;
    EXPECT_GE(c.Phase, 0.0);
    EXPECT_LT(c.Phase, 1.0);
    prev = e;
  }
  // The ends are the cuts themselves.
  EXPECT_DOUBLE_EQ(cw::InterpolateCut(a, b, 0.0).Phase, 0.9);
  EXPECT_DOUBLE_EQ(cw::InterpolateCut(a, b, 1.0).Phase, 0.1);
  EXPECT_DOUBLE_EQ(cw::InterpolateCut(a, b, 1.0).Range.V1, 0.15);
}

TEST(PartMapping, FittedTubeVolumeReachesEveryPointTheParametersCount)
{
  // A tube of length 10, radius 1, whose part sticks out 2 past the end (20% of the length)
  // and 3 radii out: the parameters clamp both points onto a full cut (u = 1, w = 1), so the
  // solver counts them as cut; the default volume misses them, the fitted one contains them.
  cw::PartMapping tube(TubePart(0, 10, 1));
  const Vector3d past(12.0, 0.2, 0.1), out(5.0, 0.0, 3.0);
  const cw::PartCut all{ true, { 0, 1, 0, 1, 0, 1 }, 0, false };
  ASSERT_TRUE(tube.Contains(all, past));
  ASSERT_TRUE(tube.Contains(all, out));
  auto inVolume = [](const cw::CuttingVolume& v, const Vector3d& p)
  {
    for (const cw::ConvexCell& cell : v.Cells)
    {
      bool inside = true;
      for (const auto& plane : cell.Planes)
      {
        inside = inside && plane.head<3>().dot(p) <= plane[3] + 1e-9;
      }
      if (inside)
      {
        return true;
      }
    }
    return false;
  };
  const cw::CuttingVolume before = tube.Volume(all);
  ASSERT_TRUE(before.IsValid());
  EXPECT_FALSE(inVolume(before, past));
  EXPECT_FALSE(inVolume(before, out));
  EXPECT_TRUE(inVolume(before, Vector3d(5, 0, 0.5)));
  tube.FitVolumeToPoints({ Vector3d(0, 0, 1), past, out, Vector3d(7, 0.5, 0) });
  EXPECT_GE(tube.GetEndMargin(), 0.2);
  EXPECT_GE(tube.GetOuterRadiusScale(), 3.0);
  const cw::CuttingVolume after = tube.Volume(all);
  EXPECT_TRUE(inVolume(after, past));
  EXPECT_TRUE(inVolume(after, out));
  // A well fitted part keeps the defaults.
  cw::PartMapping snug(TubePart(0, 10, 1));
  snug.FitVolumeToPoints({ Vector3d(0, 0, 1), Vector3d(10, 1, 0), Vector3d(5, 0, -1) });
  EXPECT_DOUBLE_EQ(snug.GetEndMargin(), 0.05);
  EXPECT_DOUBLE_EQ(snug.GetOuterRadiusScale(), 1.5);
}
} // namespace

// Section 7.1, a click "opens or closes the cutting volume of the clicked structure as much as
// possible with respect to the inset constraints".
TEST(InsetSolver, WidestCutOpensToTheOpeningAboveLessTheInset)
{
  Scene s = NestedBoxes({ 4.0, 3.0, 2.0, 1.0 });
  cw::CutawayState state;
  state.Cuts.assign(4, cw::PartCut{});
  // Nothing in front of the outer box: it may open all the way.
  const cw::PartCut outer = cw::WidestCut(s.Problem, state, 0);
  ASSERT_TRUE(outer.Open);
  EXPECT_EQ(outer.Range.U0, 0.0);
  EXPECT_EQ(outer.Range.U1, 1.0);
  EXPECT_EQ(outer.Range.W0, 0.0);
  // The outer box closed: the box inside it cannot open at all.
  EXPECT_FALSE(cw::WidestCut(s.Problem, state, 1).Open);
  // The outer box open over x, y in [-2, 2], through its depth.
  cw::PartCut& o = state.Cuts[0];
  o.Open = true;
  o.Range.U0 = o.Range.V0 = 0.25;
  o.Range.U1 = o.Range.V1 = 0.75;
  const cw::PartCut c = cw::WidestCut(s.Problem, state, 1);
  ASSERT_TRUE(c.Open);
  const double inset = 0.05 * 6.0; // 5% of the inner box's largest extent
  const auto x = OpeningX(s.Boxes[1], c);
  const auto y = OpeningY(s.Boxes[1], c);
  // Inside the opening above by the inset (up to the ray spacing, 0.05: the first covered ray
  // is one spacing outside it), and no more than a grid cell (8/64) short of that.
  const double h = 0.05, cell = 8.0 / 64.0;
  EXPECT_GE(x.first, -2.0 + inset - h - 1e-9);
  EXPECT_LE(x.second, 2.0 - inset + h + 1e-9);
  EXPECT_LE(x.first, -2.0 + inset + cell);
  EXPECT_GE(x.second, 2.0 - inset - cell);
  EXPECT_GE(y.first, -2.0 + inset - h - 1e-9);
  EXPECT_LE(y.first, -2.0 + inset + cell);
  // Through the whole part along the view (w is the depth).
  EXPECT_EQ(c.Range.W0, 0.0);
  EXPECT_EQ(c.Range.W1, 1.0);
  state.Cuts[1] = c;
  EXPECT_TRUE(cw::CheckInsetConstraints(s.Problem, state).empty());
}

TEST(InsetSolver, NarrowestCutClosesToWhatTheCutChildrenNeed)
{
  Scene s = NestedBoxes({ 4.0, 3.0, 2.0, 1.0 });
  cw::CutawayState state;
  state.Cuts.assign(4, cw::PartCut{});
  state.Cuts[0].Open = true; // the outer box fully open
  // No cut child: it closes completely.
  EXPECT_FALSE(cw::NarrowestCut(s.Problem, state, 0).Open);
  // The box below open over x, y in [-1, 1]: the outer one must clear it by its inset.
  cw::PartCut& b = state.Cuts[1];
  b.Open = true;
  b.Range.U0 = b.Range.V0 = 2.0 / 6.0;
  b.Range.U1 = b.Range.V1 = 4.0 / 6.0;
  const cw::PartCut c = cw::NarrowestCut(s.Problem, state, 0);
  ASSERT_TRUE(c.Open);
  const double inset = 0.05 * 6.0;
  const auto x = OpeningX(s.Boxes[0], c);
  EXPECT_LE(x.first, -1.0 - inset);
  EXPECT_GE(x.second, 1.0 + inset);
  EXPECT_GE(x.first, -1.0 - inset - 0.2); // margin 1.5 rays and a ray
  EXPECT_LE(x.second, 1.0 + inset + 0.2);
  state.Cuts[0] = c;
  EXPECT_TRUE(cw::CheckInsetConstraints(s.Problem, state).empty());
}
