// Atlases in the CLI (issue 21): `info --json` shows display names and groups; parts named by
// identifier or display name (any case) in expose, render and cut, an ambiguous name exits 2
// listing the matches; `expose --target-group` exposes a whole group; `convert -o DIR/` writes
// the atlas back. The bundled tests/data/atlas-nested (generated boxes); the real knee atlas
// is in test_cli_atlas_shared.cxx.
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{

const std::string Nested = std::string(CUTAWAY_TEST_DATA) + "/atlas-nested";

using cwtest::RunCutaway;

nlohmann::json ReadJson(const std::string& path)
{
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// An atlas whose two tibias share the display name "Tibia" (sources: the bundled boxes).
std::string TwinTibias(const cwtest::TempDir& dir)
{
  const std::string a = fs::absolute(Nested + "/Model_2_left_tibia.off").string();
  const std::string b = fs::absolute(Nested + "/meshes/Model_4_right_tibia.off").string();
  const std::string c = fs::absolute(Nested + "/Model_5_skin.off").string();
  return cwtest::WriteText(dir.File("atlasStructure.json"),
    R"([{"@id":"da","@type":"datasource","source":")" + a + R"("},
        {"@id":"db","@type":"datasource","source":")" +
      b + R"("},
        {"@id":"dc","@type":"datasource","source":")" +
      c + R"("},
        {"@id":"a","@type":"structure","annotation":{"name":"Tibia"},"sourceSelector":{"dataSource":"da"}},
        {"@id":"b","@type":"structure","annotation":{"name":"tibia"},"sourceSelector":{"dataSource":"db"}},
        {"@id":"c","@type":"structure","annotation":{"name":"Skin"},"sourceSelector":{"dataSource":"dc"}}])");
}

} // namespace

TEST(AtlasCli, InfoJsonHasDisplayNamesGroupsColours)
{
  const auto r = RunCutaway("info --json '" + Nested + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  ASSERT_EQ(j["parts"].size(), 5u);
  EXPECT_EQ(j["parts"][3]["name"], "Model_4_right_tibia");
  EXPECT_EQ(j["parts"][3]["display_name"], "Right tibia");
  EXPECT_EQ(j["parts"][3]["groups"], (nlohmann::json{ "Body", "Legs", "Right" }));
  EXPECT_NEAR(j["parts"][3]["color"][0].get<double>(), 230 / 255.0, 1e-9);
  EXPECT_EQ(j["parts"][4]["display_name"], "Skin");
  EXPECT_FALSE(j["parts"][4].contains("groups"));
  // The missing patella is a warning naming it; the rest opened.
  EXPECT_NE(j["warnings"].dump().find("Left patella"), std::string::npos) << j["warnings"];
}

TEST(AtlasCli, ExposeByDisplayNameAndGroup)
{
  cwtest::TempDir dir;
  const auto r = RunCutaway("expose '" + Nested +
    "' --target 'LEFT femur' --target-group right --size 160x160 --json '" + dir.File("r.json") +
    "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = ReadJson(dir.File("r.json"));
  // Display name -> identifier; the group's parts (nested under Body/Legs) appended.
  EXPECT_EQ(j["targets"],
    (nlohmann::json{ "Model_1_left_femur", "Model_3_right_femur", "Model_4_right_tibia" }));
  ASSERT_EQ(j["target_visibility"].size(), 3u);
  for (const auto& t : j["target_visibility"])
  {
    EXPECT_GE(t["visibility"].get<double>(), 0.9) << t; // all inside the skin box
  }
  // "Legs" holds all four bones through Left and Right.
  const auto legs = RunCutaway("expose '" + Nested +
    "' --target-group Legs --size 160x160 --json '" + dir.File("legs.json") + "'");
  ASSERT_EQ(legs.Code, 0) << legs.Err;
  EXPECT_EQ(ReadJson(dir.File("legs.json"))["targets"].size(), 4u);
}

TEST(AtlasCli, UnknownGroupExits3ListingTheGroups)
{
  const auto r = RunCutaway("expose '" + Nested + "' --target-group Arms");
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(
    r.Err.find("no group named 'Arms' (groups: Body, Legs, Left, Right)"), std::string::npos)
    << r.Err;
  EXPECT_EQ(RunCutaway("expose '" + Nested + "'").Code, 2) << "no target at all";
}

TEST(AtlasCli, AmbiguousNameExits2ListingTheMatches)
{
  cwtest::TempDir dir;
  const std::string atlas = TwinTibias(dir);
  const std::string both = "Model_2_left_tibia ('Tibia'), Model_4_right_tibia ('tibia')";
  const auto e = RunCutaway("expose '" + atlas + "' --target TIBIA");
  EXPECT_EQ(e.Code, 2) << e.Err;
  EXPECT_NE(
    e.Err.find("--target 'TIBIA' is ambiguous: 2 parts have that name: " + both), std::string::npos)
    << e.Err;
  const auto r = RunCutaway(
    "render '" + atlas + "' --style illustrative --targets tibia -o '" + dir.File("o.png") + "'");
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_NE(r.Err.find("--targets 'tibia' is ambiguous"), std::string::npos) << r.Err;
  const auto l = RunCutaway("render '" + atlas + "' --labels Tibia -o '" + dir.File("o.png") + "'");
  EXPECT_EQ(l.Code, 2) << l.Err;
  EXPECT_NE(l.Err.find("--labels 'Tibia' is ambiguous"), std::string::npos) << l.Err;
  EXPECT_FALSE(fs::exists(dir.File("o.png")));
  // The identifier is never ambiguous; a unique display name works in cut as in expose.
  ASSERT_EQ(RunCutaway("rig '" + atlas + "' -o '" + dir.File("rig.json") + "'").Code, 0);
  const auto c = RunCutaway("cut '" + atlas + "' --rig '" + dir.File("rig.json") +
    "' --cut tibia:0,0.5 --export '" + dir.File("x") + "'");
  EXPECT_EQ(c.Code, 2) << c.Err;
  EXPECT_NE(c.Err.find("--cut 'tibia' is ambiguous"), std::string::npos) << c.Err;
  const auto ok = RunCutaway("cut '" + atlas + "' --rig '" + dir.File("rig.json") +
    "' --cut skin:0,0.5 --cut Model_2_left_tibia:0,0.5 --export '" + dir.File("x") + "'");
  ASSERT_EQ(ok.Code, 0) << ok.Err;
  const auto parts = ReadJson(dir.File("x/parts.json"));
  EXPECT_TRUE(parts["parts"].contains("Model_5_skin")) << parts;
}

TEST(AtlasCli, ConvertToAFolderWritesTheAtlasBack)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("saved") + "/";
  ASSERT_EQ(RunCutaway("convert '" + Nested + "' -o '" + out + "'").Code, 0);
  const auto atlas = ReadJson(dir.File("saved/atlasStructure.json"));
  int structures = 0, groups = 0;
  for (const auto& e : atlas)
  {
    structures += e["@type"] == "structure";
    groups += e["@type"] == "group";
  }
  EXPECT_EQ(structures, 5);
  EXPECT_EQ(groups, 4);
  const auto r = RunCutaway("info --json '" + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_EQ(j["parts"][0]["display_name"], "Left femur");
  EXPECT_EQ(j["parts"][0]["groups"], (nlohmann::json{ "Body", "Legs", "Left" }));
  EXPECT_TRUE(j["warnings"].empty()) << j["warnings"];
}

// `cutaway guide` (issue 21 item 4): one labelled cutaway and one page per entry, an index of
// them, a re-run that redoes only what changed, the same bytes from the same inputs.
TEST(AtlasCli, GuideWritesPagesIndexAndRedoesOnlyWhatChanged)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("guide");
  const std::string args = "guide '" + Nested + "' --all --group legs --size 200x150 -o '";
  const auto r = RunCutaway(args + out + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Out.find("6 entries (6 made, 0 unchanged)"), std::string::npos) << r.Out;
  const std::vector<std::string> slugs = { "Model_1_left_femur", "Model_2_left_tibia",
    "Model_3_right_femur", "Model_4_right_tibia", "Model_5_skin", "group-Legs" };
  const std::string index = cwtest::ReadText(out + "/index.html");
  for (const std::string& s : slugs)
  {
    EXPECT_TRUE(fs::exists(out + "/" + s + ".png")) << s;
    EXPECT_TRUE(fs::exists(out + "/" + s + ".html")) << s;
    EXPECT_TRUE(fs::exists(out + "/thumbs/" + s + ".png")) << s;
    EXPECT_NE(index.find("<img src=\"thumbs/" + s + ".png\""), std::string::npos) << s;
    EXPECT_NE(index.find("<a href=\"" + s + ".html\">"), std::string::npos) << s;
  }
  // The page says what it shows: name, groups, visibility, the view, what was cut.
  const std::string page = cwtest::ReadText(out + "/Model_3_right_femur.html");
  EXPECT_NE(page.find("<h1>Right femur</h1>"), std::string::npos) << page;
  EXPECT_NE(page.find("Group: Body/Legs/Right"), std::string::npos) << page;
  EXPECT_NE(page.find("<h2>View</h2>"), std::string::npos) << page;
  EXPECT_NE(page.find("<td>Skin</td>"), std::string::npos) << page; // the skin box is cut
  const auto guide = ReadJson(out + "/guide.json");
  ASSERT_EQ(guide["entries"].size(), 6u);
  EXPECT_EQ(guide["entries"][0]["title"], "Legs"); // --target, --group, then --all
  EXPECT_EQ(guide["entries"][0]["targets"].size(), 4u);
  for (const auto& e : guide["entries"])
  {
    for (const auto& t : e["targets"])
    {
      EXPECT_GE(t["visibility"].get<double>(), 0.9) << e["slug"];
    }
  }
  // A re-run changes nothing (a --target that --all has is not a second entry); a new entry
  // is the only one made.
  const auto png = fs::last_write_time(out + "/Model_1_left_femur.png");
  const auto same = RunCutaway(args + out + "' --target 'right tibia'");
  ASSERT_EQ(same.Code, 0) << same.Err;
  EXPECT_NE(same.Out.find("6 entries (0 made, 6 unchanged)"), std::string::npos) << same.Out;
  const auto again = RunCutaway(args + out + "' --group Right");
  ASSERT_EQ(again.Code, 0) << again.Err;
  EXPECT_NE(again.Out.find("7 entries (1 made, 6 unchanged)"), std::string::npos) << again.Out;
  EXPECT_EQ(fs::last_write_time(out + "/Model_1_left_femur.png"), png);
  EXPECT_TRUE(fs::exists(out + "/group-Right.png"));
  // The same inputs give the same files.
  const std::string other = dir.File("other");
  ASSERT_EQ(RunCutaway(args + other + "'").Code, 0);
  for (const std::string& s : slugs)
  {
    EXPECT_EQ(cwtest::ReadText(other + "/" + s + ".png"), cwtest::ReadText(out + "/" + s + ".png"))
      << s;
    EXPECT_EQ(
      cwtest::ReadText(other + "/" + s + ".html"), cwtest::ReadText(out + "/" + s + ".html"))
      << s;
    EXPECT_EQ(cwtest::ReadText(other + "/thumbs/" + s + ".png"),
      cwtest::ReadText(out + "/thumbs/" + s + ".png"))
      << s;
  }
  EXPECT_EQ(RunCutaway("guide '" + Nested + "' -o '" + other + "'").Code, 2); // nothing asked
  EXPECT_EQ(RunCutaway("guide '" + Nested + "' --group Arms -o '" + other + "'").Code, 3);
}
