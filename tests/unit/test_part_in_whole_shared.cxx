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
