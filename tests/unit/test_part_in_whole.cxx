// The part-in-whole experiment (issue 22, item 2; Funkhouser et al. 2004, section 8.2,
// Figure 13) on generated box models where weighting provably matters: every whole is a big
// slab, one of three big "handles" at one end and one of three small "tips" at the other.
// Unweighted, the handle (most of the surface) decides which wholes are near; with the tip
// selected at w = 10, the tip does. Relevant = the wholes with the query's kind of tip.
// Also: reweighting a grid equals rasterizing the selection, the precision-recall of a known
// ranking, the region wholes of eight cubes, and bad wholes.
#include "cwBoxMesh.h"
#include "cwPartInWhole.h"
#include "cwRetrievalEvaluation.h"
#include "cwSsdDescriptor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace
{

using Box = cwtest::BoxBounds;

using cwtest::Boxes;

// The slab; the handles stand on its x = 0 end over one side (so that no flip maps one whole
// onto another) and differ by 0.8 over a large area; the tips are thin poles (0.2 thick, 2
// tall) at three places of its x = 8 end, 1.5 apart. Unweighted, 0.8 over the handle weighs
// more than 1.5 over the pole; weighted by 10, less. (Handles differing by 0.5 or 1.0, or
// poles 1.5 or 2.5 tall, break one of the two; SSD's normalization moves a pole when the
// handle changes, so the window is narrow. Printed distances are in the failure messages.)
const Box Slab = { 0, 0, 0, 8, 4, 1 };
const std::vector<std::vector<Box>> Handles = {
  { { 0, 0, 1, 2, 2.5, 3 } },   // a block
  { { 0, 0, 1, 2, 2.5, 3.8 } }, // a taller block
  { { 0, 0, 1, 2.8, 2.5, 3 } }, // a longer block
};
const std::vector<std::vector<Box>> Tips = {
  { { 7.4, 0.4, 1, 7.6, 0.6, 3 } }, // a pole at a corner
  { { 7.4, 1.9, 1, 7.6, 2.1, 3 } }, // at the middle of the end
  { { 5.9, 0.4, 1, 6.1, 0.6, 3 } }, // nearer the handle
};

struct Database
{
  std::vector<cw::PartInWholeSource> Sources;
  std::vector<cw::PartInWholeModel> Wholes;
};

// Whole (tip t, handle h) for every pair: 9 wholes, each its own source with three parts:
// the slab and the handle unlabelled, the tip labelled with its kind.
Database MakeDatabase()
{
  Database db;
  for (std::size_t t = 0; t < Tips.size(); ++t)
  {
    for (std::size_t h = 0; h < Handles.size(); ++h)
    {
      cw::PartInWholeSource s;
      s.Name = "tip" + std::to_string(t) + "-handle" + std::to_string(h);
      s.PartNames = { "slab", "handle", "tip" };
      s.Parts = { Boxes({ Slab }), Boxes(Handles[h]), Boxes(Tips[t]) };
      s.PartClasses = { -1, -1, static_cast<int>(t) };
      cw::PartInWholeModel w;
      w.Name = s.Name;
      w.Source = db.Sources.size();
      w.Parts = { 0, 1, 2 };
      db.Sources.push_back(std::move(s));
      db.Wholes.push_back(std::move(w));
    }
  }
  return db;
}

cw::PartInWholeOptions SmallGrid()
{
  cw::PartInWholeOptions o;
  o.Ssd.GridSize = 32;
  o.Ssd.TwiceRmsRadius = 16;
  o.Threads = 2;
  return o;
}

// The wholes ranked for query row i (its own whole left out), nearest first.
std::vector<std::size_t> Ranking(
  const std::vector<double>& d, std::size_t i, std::size_t W, std::size_t self)
{
  std::vector<std::size_t> order;
  for (std::size_t b = 0; b < W; ++b)
  {
    if (b != self)
    {
      order.push_back(b);
    }
  }
  std::sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return d[i * W + a] < d[i * W + b]; });
  return order;
}

} // namespace

TEST(PartInWhole, WeightingRetrievesTheWholesWithTheSamePart)
{
  const Database db = MakeDatabase();
  const auto r = cw::EvaluatePartInWhole(db.Sources, db.Wholes, SmallGrid());
  const std::size_t W = db.Wholes.size();
  ASSERT_EQ(r.Queries.size(), W); // one labelled part (the tip) per whole
  for (std::size_t i = 0; i < r.Queries.size(); ++i)
  {
    const auto& q = r.Queries[i];
    EXPECT_EQ(q.Whole, i);
    EXPECT_EQ(q.Part, 2u);
    EXPECT_EQ(q.Relevant, Handles.size() - 1); // the same tip on the two other handles
    const std::size_t tip = i / Handles.size();
    // Weighted: the two wholes with the same tip come first, whatever their handle.
    const auto weighted = Ranking(r.Weighted, i, W, q.Whole);
    for (std::size_t k = 0; k < Handles.size() - 1; ++k)
    {
      EXPECT_EQ(weighted[k] / Handles.size(), tip)
        << db.Wholes[i].Name << ": weighted rank " << k << " is " << db.Wholes[weighted[k]].Name;
    }
    // Unweighted: the nearest whole has another tip.
    const auto unweighted = Ranking(r.Unweighted, i, W, q.Whole);
    EXPECT_NE(unweighted[0] / Handles.size(), tip)
      << db.Wholes[i].Name << ": unweighted nearest is " << db.Wholes[unweighted[0]].Name << " at "
      << r.Unweighted[i * W + unweighted[0]] << ", weighted nearest " << db.Wholes[weighted[0]].Name
      << " at " << r.Weighted[i * W + weighted[0]];
  }
  EXPECT_DOUBLE_EQ(r.WeightedCurve.Area(), 1.0);
  EXPECT_DOUBLE_EQ(r.WeightedCurve.At(0.5), 1.0);
  EXPECT_LT(r.UnweightedCurve.Area(), 0.6);
  EXPECT_EQ(r.WeightedCurve.Queries, W);
  ASSERT_EQ(r.DescriptorSeconds.size(), W);
  for (std::size_t w = 0; w < W; ++w)
  {
    EXPECT_GT(r.BoundaryVoxels[w], 100u);
    EXPECT_GE(r.DescriptorSeconds[w], 0.0);
  }
}

TEST(PartInWhole, AtWeightOneBothRankingsAreTheSame)
{
  const Database db = MakeDatabase();
  auto o = SmallGrid();
  o.Ssd.Weight = 1.0;
  const auto r = cw::EvaluatePartInWhole(db.Sources, db.Wholes, o);
  ASSERT_EQ(r.Weighted.size(), r.Unweighted.size());
  for (std::size_t i = 0; i < r.Weighted.size(); ++i)
  {
    EXPECT_NEAR(r.Weighted[i], r.Unweighted[i], 1e-6);
  }
  EXPECT_NEAR(r.WeightedCurve.Area(), r.UnweightedCurve.Area(), 1e-12);
}

TEST(PartInWhole, ReweightingEqualsRasterizingTheSelection)
{
  // WeightSsdGrid on the unweighted grid is what ComputeSsdGrid makes of a selection.
  cw::SurfaceMesh mesh = Boxes({ Slab, Handles[0][0], Tips[0][0] });
  mesh.Selected.assign(mesh.Triangles.size(), 0);
  std::fill(mesh.Selected.end() - 12, mesh.Selected.end(), 1); // the tip
  cw::SsdParameters p;
  p.GridSize = 32;
  p.TwiceRmsRadius = 16;
  const auto n = cw::ComputeSsdNormalization(mesh, p);
  const auto raster = cw::RasterizeSurface(mesh, n, p);
  ASSERT_FALSE(raster.Selected.empty());
  ASSERT_LT(raster.Selected.size(), raster.Boundary.size());
  const auto direct = cw::ComputeSsdGrid(raster, 10.0);
  cw::SsdRasterization plain = raster;
  plain.Selected.clear();
  auto reweighted = cw::ComputeSsdGrid(plain, 1.0);
  cw::WeightSsdGrid(reweighted, raster.Selected, 10.0);
  EXPECT_EQ(direct.Voxels, reweighted.Voxels);
  EXPECT_EQ(direct.Values, reweighted.Values);
  EXPECT_EQ(direct.E, reweighted.E);
  double norm = 0.0;
  for (float v : reweighted.Values)
  {
    norm += static_cast<double>(v) * v;
  }
  EXPECT_NEAR(norm, 1.0, 1e-5);
}

TEST(PartInWhole, RankingsPrecisionRecallOnAKnownRanking)
{
  // One query, 5 candidates ranked by distance: relevant at ranks 1, 3 and 5; candidate 2 is
  // the query itself (not ranked). Precision at the hits: 1, 2/3, 3/5.
  const std::vector<double> d = { 0.1, 0.2, 0.0, 0.3, 0.4, 0.5 };
  const std::vector<signed char> rel = { 1, 0, -1, 1, 0, 1 };
  const auto c = cw::EvaluateRankings(d, rel, 6);
  ASSERT_EQ(c.Queries, 1u);
  ASSERT_EQ(c.Recall.size(), 20u);
  // Recall <= 1/3: 1; <= 2/3: 2/3; above: 3/5.
  EXPECT_DOUBLE_EQ(c.At(0.25), 1.0);
  EXPECT_DOUBLE_EQ(c.At(0.5), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.At(1.0), 0.6);
  EXPECT_NEAR(c.Area(), (6 * 1.0 + 7 * (2.0 / 3.0) + 7 * 0.6) / 20.0, 1e-12);
  // A query with nothing relevant is left out.
  const auto none = cw::EvaluateRankings({ 0.1, 0.2 }, { 0, -1 }, 2);
  EXPECT_EQ(none.Queries, 0u);
  EXPECT_THROW(cw::EvaluateRankings({ 0.1, 0.2, 0.3 }, { 0, 1 }, 2), std::invalid_argument);
}

TEST(PartInWhole, RegionWholesOfEightCubes)
{
  // Eight unit cubes at the corners of a 4 x 4 x 4 box: 1 whole, 6 halves of 4, 12 quarters
  // of 2; the 8 eighths hold one cube each and are dropped (fewer than 2 parts).
  cw::PartInWholeSource s;
  s.Name = "cubes";
  s.AxisNames[2] = { { "bottom", "top" } };
  for (int i = 0; i < 8; ++i)
  {
    const double x = i & 1 ? 3 : 0, y = i & 2 ? 3 : 0, z = i & 4 ? 3 : 0;
    s.Parts.push_back(Boxes({ { x, y, z, x + 1, y + 1, z + 1 } }));
    s.PartNames.push_back("cube" + std::to_string(i));
    s.PartClasses.push_back(i % 2);
  }
  const auto wholes = cw::RegionWholes(s, 0);
  ASSERT_EQ(wholes.size(), 19u);
  EXPECT_EQ(wholes[0].Name, "cubes");
  EXPECT_EQ(wholes[0].Parts.size(), 8u);
  std::set<std::string> names;
  for (std::size_t i = 1; i < wholes.size(); ++i)
  {
    EXPECT_EQ(wholes[i].Parts.size(), i <= 6 ? 4u : 2u) << wholes[i].Name;
    names.insert(wholes[i].Name);
  }
  EXPECT_EQ(names.size(), 18u);
  EXPECT_TRUE(names.count("cubes x-"));
  EXPECT_TRUE(names.count("cubes top"));
  EXPECT_TRUE(names.count("cubes x+ bottom"));
  // The top half holds cubes 4..7.
  for (const auto& w : wholes)
  {
    if (w.Name == "cubes top")
    {
      EXPECT_EQ(w.Parts, (std::vector<std::size_t>{ 4, 5, 6, 7 }));
    }
  }
  // Queries: every labelled part of every whole.
  const auto r = cw::EvaluatePartInWhole({ s }, wholes, SmallGrid());
  EXPECT_EQ(r.Queries.size(), 8u + 6 * 4 + 12 * 2);
}

TEST(PartInWhole, BadWholesAreReported)
{
  const Database db = MakeDatabase();
  auto wholes = db.Wholes;
  wholes[3].Parts.push_back(7);
  try
  {
    cw::EvaluatePartInWhole(db.Sources, wholes, SmallGrid());
    FAIL() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("tip1-handle0"), std::string::npos) << e.what();
  }
  wholes = db.Wholes;
  wholes[0].Parts.clear();
  EXPECT_THROW(cw::EvaluatePartInWhole(db.Sources, wholes, SmallGrid()), std::invalid_argument);
}

TEST(PartInWhole, ClassSubsetWholesDropWholeClasses)
{
  // Eight cubes, four classes (two cubes each) and one unlabelled cube.
  cw::PartInWholeSource s;
  s.Name = "cubes";
  for (int i = 0; i < 9; ++i)
  {
    s.Parts.push_back(Boxes({ { 2.0 * i, 0, 0, 2.0 * i + 1, 1, 1 } }));
    s.PartNames.push_back("cube" + std::to_string(i));
    s.PartClasses.push_back(i < 8 ? i / 2 : -1);
  }
  const std::vector<std::string> names = { "a", "b", "c", "d" };
  const auto wholes = cw::ClassSubsetWholes(s, 0, names, 24, 7);
  // 14 subsets can come out (not "drop none", and "drop all" leaves one part); 24 draws
  // with repeats removed give several of them.
  ASSERT_GE(wholes.size(), 6u);
  EXPECT_EQ(cw::ClassSubsetWholes(s, 0, names, 24, 7).size(), wholes.size()); // fixed hash
  std::set<std::vector<std::size_t>> seen;
  for (const auto& w : wholes)
  {
    EXPECT_TRUE(seen.insert(w.Parts).second) << w.Name;
    EXPECT_EQ(w.Parts.back(), 8u) << w.Name; // the unlabelled cube is always kept
    std::set<int> kept;
    for (auto p : w.Parts)
    {
      kept.insert(s.PartClasses[p]);
    }
    EXPECT_LT(kept.size(), 5u) << w.Name; // some class is dropped
    for (int c = 0; c < 4; ++c)
    {
      // A class is kept whole or dropped whole, and the name lists the dropped ones.
      const bool has0 = std::count(w.Parts.begin(), w.Parts.end(), 2 * c) > 0;
      const bool has1 = std::count(w.Parts.begin(), w.Parts.end(), 2 * c + 1) > 0;
      EXPECT_EQ(has0, has1) << w.Name;
      EXPECT_EQ(w.Name.find(" -" + names[c]) != std::string::npos, !has0) << w.Name;
    }
  }
}
