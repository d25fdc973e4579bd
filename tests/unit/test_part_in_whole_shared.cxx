// The part-in-whole data file of the real models (resources/part-in-whole/part-in-whole.json,
// issue 22 item 2): every mesh of the engine (Debian's assimp-testmodels) and of the knee
// atlas (../shared/data) is labelled, the classes have the members the file's "why" lines
// list, grouped parts hold all their pieces, and the engine's region wholes run through the
// experiment with weighting changing rankings. The full run (both models) takes minutes: it
// is `cutaway eval-retrieval --part-in-whole` (filters/shape_search/README.md).
#include "cwPartInWhole.h"

#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

namespace
{
const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
}

TEST(PartInWholeShared, EveryPartLabelledAndTheEngineRegionsRun)
{
  if (cwtest::SharedData("knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml").empty() ||
    !std::filesystem::exists(Engine))
  {
    GTEST_SKIP() << "SKIPPED: needs ../shared/data/knee-atlas and " << Engine
                 << " (assimp-testmodels)";
  }
  const auto spec = cw::ReadPartInWholeSpec(CUTAWAY_RESOURCES "/part-in-whole/part-in-whole.json");
  ASSERT_EQ(spec.Sources.size(), 2u);
  EXPECT_EQ(spec.Sources[0].Name, "engine");
  EXPECT_EQ(spec.Sources[0].Parts.size(), 49u); // 115 meshes, pieces grouped
  EXPECT_EQ(spec.Sources[1].Parts.size(), 47u);
  EXPECT_TRUE(spec.Unlabelled[0].empty());
  EXPECT_TRUE(spec.Unlabelled[1].empty());
  std::map<std::string, int> members;
  for (const auto& s : spec.Sources)
  {
    for (int c : s.PartClasses)
    {
      ASSERT_GE(c, 0);
      ++members[spec.Classes[static_cast<std::size_t>(c)]];
    }
  }
  const std::map<std::string, int> expected = { { "rod", 7 }, { "pin", 8 }, { "bolt", 4 },
    { "valve", 2 }, { "spring", 2 }, { "disc", 2 }, { "gear", 2 }, { "shaft", 3 },
    { "connecting rod", 2 }, { "piston", 2 }, { "rocker", 2 }, { "plate", 4 }, { "barrel", 2 },
    { "head", 2 }, { "cover", 2 }, { "block", 3 }, { "bone", 3 }, { "muscle", 14 },
    { "ligament", 5 }, { "tendon", 7 }, { "nerve", 4 }, { "vessel", 7 }, { "meniscus", 2 },
    { "cartilage", 4 }, { "fat pad", 1 } };
  EXPECT_EQ(members, expected);
  // A valve spring is its 10 coil arcs (1614 triangles each) and 20 end plugs (41 each).
  const auto& engine = spec.Sources[0];
  for (std::size_t i = 0; i < engine.Parts.size(); ++i)
  {
    if (engine.PartNames[i].rfind("valve spring", 0) == 0)
    {
      EXPECT_EQ(engine.Parts[i].Triangles.size(), 10u * 1614 + 20u * 41) << engine.PartNames[i];
    }
  }

  const auto wholes = cw::RegionWholes(engine, 0);
  ASSERT_GT(wholes.size(), 10u);
  cw::PartInWholeOptions o; // a 32^3 grid keeps the test to seconds
  o.Ssd.GridSize = 32;
  o.Ssd.TwiceRmsRadius = 16;
  o.Threads = 2;
  const auto r = cw::EvaluatePartInWhole({ engine }, wholes, o);
  ASSERT_FALSE(r.Queries.empty());
  EXPECT_EQ(r.WeightedCurve.Queries, r.UnweightedCurve.Queries);
  for (const auto* c : { &r.WeightedCurve, &r.UnweightedCurve })
  {
    EXPECT_GT(c->Area(), 0.3);
    EXPECT_LE(c->Area(), 1.0);
  }
  // Weighting the selected part changes distances (the unweighted rows repeat per whole).
  std::size_t changed = 0;
  for (std::size_t i = 0; i < r.Weighted.size(); ++i)
  {
    changed += std::abs(r.Weighted[i] - r.Unweighted[i]) > 1e-6 ? 1 : 0;
  }
  EXPECT_GT(changed, r.Weighted.size() / 2);
}

// The paper's protocol on real models (resources/part-in-whole/furniture.json): 46 chairs,
// sofas, tables, beds and lamps of ../shared/data/retrieval-dev, each one whole, parts named
// as connected components. The component counts and triangle counts below were read off the
// renderings the labels were made from (a changed component order would move them); the curve areas
// are the figures filters/shape_search/README.md reports.
TEST(PartInWholeShared, FurnitureComponentLabelsParseAndRun)
{
  if (cwtest::SharedData("retrieval-dev/labels.csv").empty())
  {
    GTEST_SKIP() << "SKIPPED: needs ../shared/data/retrieval-dev";
  }
  const auto spec = cw::ReadPartInWholeSpec(CUTAWAY_RESOURCES "/part-in-whole/furniture.json");
  ASSERT_EQ(spec.Sources.size(), 46u);
  std::map<std::string, int> members;
  std::map<std::string, const cw::PartInWholeSource*> byName;
  for (std::size_t s = 0; s < spec.Sources.size(); ++s)
  {
    byName[spec.Sources[s].Name] = &spec.Sources[s];
    std::set<int> classes;
    for (int c : spec.Sources[s].PartClasses)
    {
      if (c >= 0)
      {
        EXPECT_TRUE(classes.insert(c).second) << spec.Sources[s].Name << ": a class twice";
        ++members[spec.Classes[static_cast<std::size_t>(c)]];
      }
    }
  }
  const std::map<std::string, int> expected = { { "four legs", 13 }, { "solid back", 11 },
    { "seat", 8 }, { "round base", 8 }, { "round top", 6 }, { "mattress", 6 }, { "cone shade", 6 },
    { "swivel base", 5 }, { "rectangular top", 5 }, { "bed base", 5 }, { "dome shade", 5 },
    { "straight stem", 5 }, { "short feet", 4 }, { "apron", 4 }, { "end boards", 4 },
    { "pillows", 4 }, { "slatted back", 3 }, { "stretchers", 3 }, { "seat shell", 3 },
    { "arms", 3 }, { "seat cushions", 5 }, { "upholstered base", 5 }, { "sofa arms", 5 },
    { "pedestal base", 3 }, { "curved arm", 3 }, { "vase body", 3 }, { "tubular frame", 2 } };
  EXPECT_EQ(members, expected);
  const auto triangles = [&](const std::string& model, const std::string& part)
  {
    const auto* s = byName.at(model);
    for (std::size_t i = 0; i < s->Parts.size(); ++i)
    {
      if (s->PartNames[i] == part)
      {
        return s->Parts[i].Triangles.size();
      }
    }
    ADD_FAILURE() << model << " has no part " << part;
    return std::size_t(0);
  };
  EXPECT_EQ(triangles("NonWheelChair/D00185", "seat"), 84u);               // component 7
  EXPECT_EQ(triangles("NonWheelChair/D00480", "four legs"), 4u * 276);     // components 7-10
  EXPECT_EQ(triangles("RoundTable/D00083", "round top"), 124u);            // component 1
  EXPECT_EQ(triangles("RoundTable/D00083", "pedestal base"), 444u + 1472); // 0 and 2
  EXPECT_EQ(triangles("WheelChair/D00274", "solid back"), 732u);           // component 20
  EXPECT_EQ(byName.at("WheelChair/D00274")->Parts.size(), 4u + 9);         // 38 components
  EXPECT_EQ(byName.at("NonWheelChair/D00037")->Parts.size(), 3u + 11);     // 17 components
  EXPECT_EQ(byName.at("MultiSeat/D00586")->Parts.size(), 4u + 3);          // 12; 3-5 unlabelled
  EXPECT_EQ(triangles("MultiSeat/D00586", "seat cushions"), 900u + 1360 + 1360); // 1, 2, 9

  const auto wholes = cw::ModelWholes(spec.Sources);
  ASSERT_EQ(wholes.size(), 46u);
  cw::PartInWholeOptions o; // the default 64^3 grid and w = 10, as the README's figures
  o.Threads = 2;
  const auto r = cw::EvaluatePartInWhole(spec.Sources, wholes, o);
  EXPECT_EQ(r.Queries.size(), 137u);
  EXPECT_EQ(r.WeightedCurve.Queries, 137u);
  EXPECT_NEAR(r.WeightedCurve.Area(), 0.610, 0.005);
  EXPECT_NEAR(r.UnweightedCurve.Area(), 0.607, 0.005);

  // The chairs alone (the paper's database was chairs): 17 models, one part has no other.
  std::vector<cw::PartInWholeSource> chairs;
  for (const auto& s : spec.Sources)
  {
    const std::string kind = s.Name.substr(0, s.Name.find('/'));
    if (kind == "NonWheelChair" || kind == "WheelChair" || kind == "MultiSeat")
    {
      chairs.push_back(s);
    }
  }
  ASSERT_EQ(chairs.size(), 17u);
  const auto c = cw::EvaluatePartInWhole(chairs, cw::ModelWholes(chairs), o);
  EXPECT_EQ(c.Queries.size(), 59u);
  EXPECT_EQ(c.WeightedCurve.Queries, 58u);
  EXPECT_NEAR(c.WeightedCurve.Area(), 0.789, 0.005);
  EXPECT_NEAR(c.UnweightedCurve.Area(), 0.775, 0.005);
}
