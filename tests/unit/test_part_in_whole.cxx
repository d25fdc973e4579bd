// The part-in-whole experiment (issue 22, item 2; Funkhouser et al. 2004, section 8.2,
// Figure 13) on generated box models where weighting provably matters: every whole is a big
// slab, one of three big "handles" at one end and one of three small "tips" at the other.
// Unweighted, the handle (most of the surface) decides which wholes are near; with the tip
// selected at w = 10, the tip does. Relevant = the wholes with the query's kind of tip.
// Also: reweighting a grid equals rasterizing the selection, the precision-recall of a known
// ranking, the region wholes of eight cubes, and bad wholes; the paper's wholes (each model
// one whole) read from OBJ files without groups, their parts named as connected components,
// and the data file's errors for them.
#include "cwBoxMesh.h"
#include "cwPartInWhole.h"
#include "cwRetrievalEvaluation.h"
#include "cwSsdDescriptor.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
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

namespace
{

// Writes the meshes as one OBJ with no groups (one mesh, as the retrieval-dev OBJs are).
void WriteObj(const std::string& path, const std::vector<cw::SurfaceMesh>& meshes)
{
  std::ofstream out(path);
  std::size_t base = 1;
  for (const auto& m : meshes)
  {
    for (const auto& p : m.Points)
    {
      out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    for (const auto& t : m.Triangles)
    {
      out << "f " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
    }
    base += m.Points.size();
  }
}

// The same mesh with every triangle given its own three points (as exporters that split
// vertices by normal write them).
cw::SurfaceMesh Soup(const cw::SurfaceMesh& m)
{
  cw::SurfaceMesh out;
  for (const auto& t : m.Triangles)
  {
    const auto base = static_cast<std::uint32_t>(out.Points.size());
    for (auto v : t)
    {
      out.Points.push_back(m.Points[v]);
    }
    out.Triangles.push_back({ { base, base + 1, base + 2 } });
  }
  return out;
}

} // namespace

TEST(PartInWhole, ConnectedComponentsMergeIdenticalPointsInFirstTriangleOrder)
{
  // Triangles in the order: box B, box A (as a triangle soup), box C touching A at one corner
  // point, box B again. A and C are one component (the shared corner, once merged); B is
  // another; B comes first because triangle 0 is B's.
  const auto a = Soup(Boxes({ { 0, 0, 0, 1, 1, 1 } }));
  const auto b = Boxes({ { 5, 0, 0, 6, 1, 1 } });
  const auto c = Boxes({ { 1, 1, 1, 2, 2, 2 } });
  const auto b2 = Boxes({ { 5, 0, 2, 6, 1, 3 } }); // separate from everything
  cw::SurfaceMesh mesh;
  for (const auto* part : { &b, &a, &c, &b2 })
  {
    const auto base = static_cast<std::uint32_t>(mesh.Points.size());
    mesh.Points.insert(mesh.Points.end(), part->Points.begin(), part->Points.end());
    for (const auto& t : part->Triangles)
    {
      mesh.Triangles.push_back({ { t[0] + base, t[1] + base, t[2] + base } });
    }
  }
  mesh.Selected.assign(mesh.Triangles.size(), 0);
  mesh.Selected[12] = 1; // A's first triangle
  const auto parts = cw::ConnectedComponents(mesh);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0].Triangles.size(), 12u); // B
  EXPECT_EQ(parts[0].Points.size(), 8u);
  EXPECT_EQ(parts[1].Triangles.size(), 24u); // A (soup: 36 points) and C (8)
  EXPECT_EQ(parts[1].Points.size(), 36u + 8u);
  EXPECT_EQ(parts[2].Triangles.size(), 12u); // B2
  EXPECT_EQ(parts[2].Points[0][2], 2.0);
  ASSERT_EQ(parts[1].Selected.size(), 24u);
  EXPECT_EQ(parts[1].Selected[0], 1);
  EXPECT_EQ(std::count(parts[1].Selected.begin(), parts[1].Selected.end(), 1), 1);
  // Every triangle keeps its corners.
  for (std::size_t k = 0; k < 12; ++k)
  {
    for (int v = 0; v < 3; ++v)
    {
      EXPECT_EQ(parts[0].Points[parts[0].Triangles[k][v]], b.Points[b.Triangles[k][v]]);
    }
  }
  EXPECT_TRUE(cw::ConnectedComponents(cw::SurfaceMesh()).empty());
  mesh.Triangles.push_back({ { 0, 1, 999 } });
  EXPECT_THROW(cw::ConnectedComponents(mesh), std::invalid_argument);
}

TEST(PartInWhole, ModelWholesFromComponentsWeightingFindsTheSharedPart)
{
  // The nine tip/handle wholes above, each an OBJ without groups: the handle shares its corner
  // (0, 0, 1) with the slab, so slab + handle are component 0 and the tip component 1. The
  // data file labels only the tip, by component index; each model is one whole.
  cwtest::TempDir dir;
  std::string sources;
  for (std::size_t t = 0; t < Tips.size(); ++t)
  {
    for (std::size_t h = 0; h < Handles.size(); ++h)
    {
      const std::string name = "tip" + std::to_string(t) + "-handle" + std::to_string(h);
      WriteObj(dir.File(name + ".obj"), { Boxes({ Slab }), Boxes(Handles[h]), Boxes(Tips[t]) });
      sources += std::string(sources.empty() ? "" : ",") + R"({"name": ")" + name +
        R"(", "model": ")" + name + R"(.obj", "split": "components", "parts": [{"class": "tip)" +
        std::to_string(t) + R"(", "components": [1], "part": "tip"}]})";
    }
  }
  const std::string spec = cwtest::WriteText(dir.File("spec.json"),
    R"({"format": "cutaway-part-in-whole", "version": 1, "classes": [{"name": "tip0"},
      {"name": "tip1"}, {"name": "tip2"}], "sources": [)" +
      sources + "]}");
  const auto read = cw::ReadPartInWholeSpec(spec);
  ASSERT_EQ(read.Sources.size(), 9u);
  for (std::size_t s = 0; s < 9; ++s)
  {
    const auto& src = read.Sources[s];
    ASSERT_EQ(src.Parts.size(), 2u) << src.Name; // the tip, then component 0 unlabelled
    EXPECT_EQ(src.PartNames, (std::vector<std::string>{ "tip", "component 0" }));
    EXPECT_EQ(src.PartClasses, (std::vector<int>{ static_cast<int>(s / 3), -1 }));
    EXPECT_EQ(src.Parts[0].Triangles.size(), 12u);
    EXPECT_EQ(src.Parts[1].Triangles.size(), 24u);
    EXPECT_EQ(read.Unlabelled[s], (std::vector<std::string>{ "component 0" }));
  }
  const auto wholes = cw::ModelWholes(read.Sources);
  ASSERT_EQ(wholes.size(), 9u);
  for (std::size_t w = 0; w < 9; ++w)
  {
    EXPECT_EQ(wholes[w].Source, w);
    EXPECT_EQ(wholes[w].Name, read.Sources[w].Name);
    EXPECT_EQ(wholes[w].Parts, (std::vector<std::size_t>{ 0, 1 }));
  }
  const auto r = cw::EvaluatePartInWhole(read.Sources, wholes, SmallGrid());
  ASSERT_EQ(r.Queries.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i)
  {
    EXPECT_EQ(r.Queries[i].Relevant, 2u);
    const auto weighted = Ranking(r.Weighted, i, 9, i);
    EXPECT_EQ(weighted[0] / 3, i / 3)
      << wholes[i].Name << " weighted nearest " << wholes[weighted[0]].Name;
    EXPECT_EQ(weighted[1] / 3, i / 3) << wholes[i].Name;
  }
  EXPECT_DOUBLE_EQ(r.WeightedCurve.Area(), 1.0);
  EXPECT_LT(r.UnweightedCurve.Area(), 0.6);
}

TEST(PartInWhole, ComponentDataFileErrorsNameTheProblem)
{
  cwtest::TempDir dir;
  WriteObj(dir.File("two.obj"), { Boxes({ Slab }), Boxes(Tips[0]) }); // components 0 and 1
  WriteObj(dir.File("cubes.obj"), { Boxes({ Slab }) });
  const auto expectError =
    [&](const std::string& sourceFields, const std::string& parts, const std::string& message)
  {
    const std::string spec = cwtest::WriteText(dir.File("bad.json"),
      R"({"format": "cutaway-part-in-whole", "version": 1, "classes": [{"name": "a"}],
        "sources": [{"name": "two", "model": "two.obj")" +
        sourceFields + R"(, "parts": [)" + parts + "]}]}");
    try
    {
      cw::ReadPartInWholeSpec(spec);
      ADD_FAILURE() << "no error for " << parts;
    }
    catch (const std::runtime_error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
      EXPECT_NE(what.find(message), std::string::npos) << what;
    }
  };
  const std::string split = R"(, "split": "components")";
  expectError(split, R"({"class": "a", "components": [2]})",
    "source 'two': component 2 does not exist (the model has 2 connected components, 0-1)");
  expectError(split, R"({"class": "a", "components": ["0-5"]})", "component 5 does not exist");
  expectError(split, R"({"class": "a", "components": [0]}, {"class": "a", "components": ["0-1"]})",
    "component 0 is labelled twice");
  expectError(split, R"({"class": "a", "components": ["1-0"]})", "runs backwards");
  expectError(split, R"({"class": "a", "components": ["legs"]})", "is not an index or a range");
  expectError(split, R"({"class": "a", "components": [-1]})", "is not an index");
  expectError(split, R"({"class": "a", "components": []})", "names no component");
  expectError(split, R"({"class": "b", "components": [0]})", "unknown class 'b'");
  expectError(split, R"({"class": "a", "meshes": ["x"]})", "its entries name \"components\"");
  expectError("", R"({"class": "a", "components": [0]})",
    "\"components\" needs the source's \"split\": \"components\"");
  expectError(
    R"(, "split": "groups")", R"({"class": "a", "components": [0]})", "\"split\" is 'groups'");
  // A source named twice (its model's whole would be ambiguous).
  const std::string twice = cwtest::WriteText(dir.File("twice.json"),
    R"({"format": "cutaway-part-in-whole", "version": 1, "classes": [{"name": "a"}],
      "sources": [{"name": "s", "model": "two.obj", "split": "components", "parts": []},
                  {"name": "s", "model": "cubes.obj", "split": "components", "parts": []}]})");
  EXPECT_THROW(
    {
      try
      {
        cw::ReadPartInWholeSpec(twice);
      }
      catch (const std::runtime_error& e)
      {
        EXPECT_NE(std::string(e.what()).find("source 's' is listed twice"), std::string::npos)
          << e.what();
        throw;
      }
    },
    std::runtime_error);
}
