// The issue 21 check on the real knee atlas (shared suite, skipped without ../shared/data):
// `cutaway expose ../shared/data/knee-atlas --target-group Ligaments` shows every ligament.
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <fstream>

using cwtest::RunCutaway;

// The check: every ligament of the knee atlas in one picture. Interactive cuts (the
// exact ones take minutes on atlas parts); a small image keeps it to seconds.
TEST(AtlasCliShared, KneeAtlasLigamentsAsOneTargetGroup)
{
  CW_REQUIRE_SHARED(atlas, "knee-atlas");
  cwtest::TempDir dir;
  const auto r = RunCutaway("expose '" + atlas +
    "' --target-group Ligaments --interactive-cuts --size 400x400 --json '" + dir.File("r.json") +
    "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(std::ifstream(dir.File("r.json")));
  ASSERT_EQ(j["target_visibility"].size(), 5u);
  for (const auto& t : j["target_visibility"])
  {
    EXPECT_GE(t["visibility"].get<double>(), 0.9) << t;
  }
}
