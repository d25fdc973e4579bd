// `cutaway expose` end to end on the bundled knee sample (issue 5): the report's fields (the
// chosen view and E_v of every view, each part's cut, the target's visibility ratio, the
// occlusion graph, timings), the export folder, an image regression test of the exposed
// cutaway, and the exit codes on bad input (unknown target: exit 3 naming it, nothing written).
#include "cwCliRun.h"
#include "cwImageCompare.h"
#include "cwModelRenderer.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

namespace
{

const std::string KneeSample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
const std::string Camera =
  std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";
const std::string Target = "Model_83_femoral_cartilage";

using cwtest::RunCutaway;

nlohmann::json ReadJson(const std::string& path)
{
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// One rig with two saved views and one exposure, shared by the tests below.
class ExposeKnee : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Dir = new cwtest::TempDir();
#if defined(__SANITIZE_ADDRESS__)
    // Under the sanitizers only ReportHasViewsCutsVisibilityGraphAndTimings uses the expose
    // (the others skip, CW_SKIP_UNDER_SANITIZERS): ctest runs each test in its own process, so
    // do not make the expose for those.
    const std::string filter = ::testing::GTEST_FLAG(filter);
    if (filter.find("ExposeKnee.") != std::string::npos &&
      filter.find("ReportHasViews") == std::string::npos)
    {
      First = new cwtest::CliResult();
      return;
    }
#endif
    const std::string rig = Dir->File("rig.json");
    First = new cwtest::CliResult(RunCutaway("rig '" + KneeSample + "' -o '" + rig + "'"));
    if (First->Code != 0)
    {
      return;
    }
    nlohmann::json j = ReadJson(rig);
    nlohmann::json cam = ReadJson(Camera);
    j["views"] = nlohmann::json::array();
    j["views"].push_back({ { "name", "anterolateral" }, { "camera", cam } });
    nlohmann::json back = cam;
    back["position"] = { 180.0, -232.0, 68.0 };
    j["views"].push_back({ { "name", "posteromedial" }, { "camera", back } });
    std::ofstream(rig) << j.dump(2);
    *First = RunCutaway("expose '" + KneeSample + "' --rig '" + rig + "' --target " + Target +
      " -o '" + Dir->File("out.png") + "' --export '" + Dir->File("export") + "' --json '" +
      Dir->File("report.json") + "' --size 320x320");
  }
  static void TearDownTestSuite()
  {
    delete First;
    delete Dir;
  }
  static cwtest::TempDir* Dir;
  static cwtest::CliResult* First;
};
cwtest::TempDir* ExposeKnee::Dir = nullptr;
cwtest::CliResult* ExposeKnee::First = nullptr;

TEST_F(ExposeKnee, ReportHasViewsCutsVisibilityGraphAndTimings)
{
  ASSERT_EQ(First->Code, 0) << First->Err;
  const nlohmann::json r = ReadJson(Dir->File("report.json"));
  ASSERT_EQ(r["views"].size(), 2u);
  int chosen = 0;
  double best = 1e300;
  for (const auto& v : r["views"])
  {
    ASSERT_TRUE(v["energy"].is_number()) << v.dump();
    best = std::min(best, v["energy"].get<double>());
    // E_v = 2 o_v + (A_max - a_v) / A_max.
    EXPECT_NEAR(v["energy"].get<double>(),
      2.0 * v["mean_occluders"].get<double>() +
        (v["window_pixels"].get<double>() - v["target_pixels"].get<double>()) /
          v["window_pixels"].get<double>(),
      1e-9);
    chosen += v["chosen"].get<bool>();
  }
  EXPECT_EQ(chosen, 1);
  for (const auto& v : r["views"])
  {
    if (v["chosen"].get<bool>() && r["views_tried"].get<int>() == 1)
    {
      EXPECT_EQ(v["energy"].get<double>(), best);
      EXPECT_EQ(v["name"], r["view"]["name"]);
    }
  }
  EXPECT_EQ(r["parts"].size(), 18u);
  int open = 0;
  std::map<std::string, int> layer;
  for (const auto& p : r["parts"])
  {
    ASSERT_TRUE(p["cut"]["open"].is_boolean());
    if (p["cut"]["open"].get<bool>())
    {
      ++open;
      for (const char* axis : { "u", "v", "w" })
      {
        ASSERT_EQ(p["cut"][axis].size(), 2u);
        EXPECT_LE(0.0, p["cut"][axis][0].get<double>());
        EXPECT_LT(p["cut"][axis][0].get<double>(), p["cut"][axis][1].get<double>());
        EXPECT_LE(p["cut"][axis][1].get<double>(), 1.0);
      }
    }
    layer[p["name"]] = p["layer"];
  }
  EXPECT_GT(open, 0); // the femoral cartilage lies under other parts from both views
  ASSERT_EQ(r["target_visibility"].size(), 1u);
  EXPECT_EQ(r["target_visibility"][0]["name"], Target);
  EXPECT_GE(r["target_visibility"][0]["visibility"].get<double>(), 0.9);
  EXPECT_FALSE(r["target_visibility"][0]["cut_loose"].get<bool>());
  // Layers partition the visible parts; edges go from shallower to deeper layers.
  std::set<std::string> seen;
  for (const auto& l : r["occlusion_graph"]["layers"])
  {
    for (const auto& name : l)
    {
      EXPECT_TRUE(seen.insert(name.get<std::string>()).second);
    }
  }
  EXPECT_FALSE(r["occlusion_graph"]["edges"].empty());
  for (const auto& e : r["occlusion_graph"]["edges"])
  {
    EXPECT_LT(layer[e["occluder"]], layer[e["occluded"]]) << e.dump();
  }
  for (const char* t : { "occlusion_graphs_s", "solve_s", "cut_s", "verify_s", "total_s" })
  {
    EXPECT_GE(r["timings"][t].get<double>(), 0.0) << t;
  }
  EXPECT_GE(r["context_kept"].get<double>(), 0.0);
  EXPECT_LE(r["context_kept"].get<double>(), 1.0);
}

TEST_F(ExposeKnee, ExportHoldsEveryRemainingPartAndTheCamera)
{
  CW_SKIP_UNDER_SANITIZERS(
    "ExposeKnee.ReportHasViewsCutsVisibilityGraphAndTimings runs the same expose");
  ASSERT_EQ(First->Code, 0) << First->Err;
  const nlohmann::json parts = ReadJson(Dir->File("export/parts.json"));
  const nlohmann::json r = ReadJson(Dir->File("report.json"));
  size_t removed = 0;
  for (const auto& p : r["parts"])
  {
    removed += p["removed"].get<bool>();
  }
  EXPECT_EQ(parts["parts"].size() + parts["removed"].size(), 18u);
  EXPECT_EQ(parts["removed"].size(), removed);
  for (const auto& item : parts["parts"].items())
  {
    EXPECT_TRUE(std::filesystem::exists(Dir->File("export/" + item.value().get<std::string>())))
      << item.key();
  }
  // The camera of the picture: the chosen view's, framed on the target (issue 18).
  const nlohmann::json cam = ReadJson(Dir->File("export/camera.json"));
  EXPECT_EQ(cam["position"], r["picture"]["camera"]["position"]);
  EXPECT_EQ(cam["focal_point"], r["picture"]["camera"]["focal_point"]);
  EXPECT_EQ(cam["view_angle"], r["picture"]["camera"]["view_angle"]);
  EXPECT_EQ(cam["position"], r["view"]["camera"]["position"]); // framing turns and zooms
}

TEST_F(ExposeKnee, PictureIsLabelledFramedAndTheTargetReads)
{
  CW_SKIP_UNDER_SANITIZERS(
    "ExposeKnee.ReportHasViewsCutsVisibilityGraphAndTimings runs the same expose");
  // Issue 18: labels by default, the target's first; the target framed to at least a fifth of
  // the picture (or given a callout); its colour apart from the model around it (CIE76 >= 30).
  ASSERT_EQ(First->Code, 0) << First->Err;
  const nlohmann::json r = ReadJson(Dir->File("report.json"));
  ASSERT_TRUE(r.contains("picture"));
  EXPECT_GE(r["picture"]["labels"].get<int>(), 2);
  // The target's own label is among them, drawn.
  const nlohmann::json& t = r["target_visibility"][0];
  EXPECT_TRUE(t["labelled"].get<bool>());
  EXPECT_GE(t["contrast"].get<double>(), 30.0);
  EXPECT_TRUE(t["extent"].get<double>() >= 0.2 || t["callout"].get<bool>()) << t.dump();
  EXPECT_GE(r["picture"]["framing_zoom"].get<double>(), 1.0); // large already: not zoomed
}

TEST_F(ExposeKnee, ImageMatchesBaseline)
{
  CW_SKIP_UNDER_SANITIZERS(
    "ExposeKnee.ReportHasViewsCutsVisibilityGraphAndTimings runs the same expose");
  ASSERT_EQ(First->Code, 0) << First->Err;
  auto image = cw::ReadPng(Dir->File("out.png"));
  ASSERT_TRUE(image);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 320);
  const std::string out = std::string(CUTAWAY_BINARY_DIR) + "/test-output";
  std::filesystem::create_directories(out);
  const cw::ImageComparison c =
    cw::CompareWithBaseline(image, CUTAWAY_BASELINES, "expose-knee-femoral-cartilage", out);
  EXPECT_TRUE(c.Passed) << c.Message;
}

TEST(ExposeCli, UnknownTargetExits3NamingItAndWritesNothing)
{
  cwtest::TempDir dir;
  const auto r =
    RunCutaway("expose '" + KneeSample + "' --target Model_96_tibia --target nosuch -o '" +
      dir.File("out.png") + "' --json '" + dir.File("r.json") + "'");
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(r.Err.find("nosuch"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("out.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("r.json")));
}

TEST(ExposeCli, UsageErrorsExit2)
{
  EXPECT_EQ(RunCutaway("expose '" + KneeSample + "'").Code, 2); // no --target
  EXPECT_EQ(RunCutaway("expose '" + KneeSample + "' --target Model_96_tibia --size 0x5").Code, 2);
  EXPECT_EQ(RunCutaway("expose '" + KneeSample + "' --target Model_96_tibia -o out.jpg").Code, 2);
  EXPECT_EQ(
    RunCutaway("expose '" + KneeSample + "' --target Model_96_tibia --style comic").Code, 2);
}

TEST(ExposeCli, TheAnteriorCruciateLigamentReads)
{
  CW_SKIP_UNDER_SANITIZERS(
    "ExposeKnee.ReportHasViewsCutsVisibilityGraphAndTimings runs the same expose");
  // The README's demo: the ACL is white among light greys in the file; the default emphasis
  // gives it a colour a student finds at a glance, and its label.
  cwtest::TempDir dir;
  const auto r = RunCutaway("expose '" + KneeSample +
    "' --target Model_31_anterior_cruciate_ligament --size 400x300 -o '" + dir.File("acl.png") +
    "' --json '" + dir.File("r.json") + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json j = ReadJson(dir.File("r.json"));
  const nlohmann::json& t = j["target_visibility"][0];
  EXPECT_GE(t["contrast"].get<double>(), 30.0) << t.dump();
  EXPECT_GE(t["extent"].get<double>(), 0.2) << t.dump();
  EXPECT_GE(j["picture"]["labels"].get<int>(), 1);
  EXPECT_TRUE(t["labelled"].get<bool>());
  // --no-labels drops them; the target still reads.
  const auto n = RunCutaway("expose '" + KneeSample +
    "' --target Model_31_anterior_cruciate_ligament --size 400x300 --no-labels -o '" +
    dir.File("acl2.png") + "' --json '" + dir.File("r2.json") + "'");
  ASSERT_EQ(n.Code, 0) << n.Err;
  EXPECT_EQ(ReadJson(dir.File("r2.json"))["picture"]["labels"].get<int>(), 0);
}

TEST(ExposeCli, PictureOptionUsageErrorsExit2)
{
  const std::string base = "expose '" + KneeSample + "' --target Model_96_tibia -o x.png ";
  for (const std::string& bad : { "--emphasis loud", "--highlight notacolour",
         "--cut-colour 300,0,0", "--framing whole", "--labels --no-labels" })
  {
    const auto r = RunCutaway(base + bad);
    EXPECT_EQ(r.Code, 2) << bad << ": " << r.Err;
    EXPECT_FALSE(r.Err.empty()) << bad;
  }
  EXPECT_FALSE(std::filesystem::exists("x.png"));
}

TEST(ExposeCli, BadRigExits3)
{
  cwtest::TempDir dir;
  std::ofstream(dir.File("rig.json")) << "{\"version\":1,\"parts\":[{\"name\":\"x\"}]}";
  const auto r = RunCutaway(
    "expose '" + KneeSample + "' --rig '" + dir.File("rig.json") + "' --target Model_96_tibia");
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(r.Err.find("rig.json"), std::string::npos) << r.Err;
}

} // namespace

namespace
{
TEST(RigViewsAuto, AddsUpToSixProposedViewsApart)
{
  cwtest::TempDir dir;
  const auto r =
    RunCutaway("rig '" + KneeSample + "' -o '" + dir.File("rig.json") + "' --views auto");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json j = ReadJson(dir.File("rig.json"));
  ASSERT_GE(j["views"].size(), 2u);
  ASSERT_LE(j["views"].size(), 6u);
  std::vector<std::array<double, 3>> dirs;
  for (const auto& v : j["views"])
  {
    EXPECT_EQ(v["name"].get<std::string>().rfind("auto-", 0), 0u);
    std::array<double, 3> d;
    double len = 0;
    for (int k = 0; k < 3; ++k)
    {
      d[k] = v["camera"]["position"][k].get<double>() - v["camera"]["focal_point"][k].get<double>();
      len += d[k] * d[k];
    }
    for (double& x : d)
    {
      x /= std::sqrt(len);
    }
    for (const auto& e : dirs)
    {
      EXPECT_LT(d[0] * e[0] + d[1] * e[1] + d[2] * e[2], std::cos(30.0 * M_PI / 180.0) + 1e-9);
    }
    dirs.push_back(d);
  }
  EXPECT_EQ(
    RunCutaway("rig '" + KneeSample + "' -o '" + dir.File("r2.json") + "' --views some").Code, 2);
}

TEST(EvalExposeCli, FragmentAndGpuMeasurementsGiveTheSameOutcomes)
{
  CW_SKIP_UNDER_SANITIZERS("the ID renders are sanitized by tests/render (FragmentAgreement)");
  // The success-rate command on the first three parts of the knee sample, interactive cuts, once
  // with the default fragment measurement and once with ID renders: same views, same
  // outcomes, every target exposed.
  cwtest::TempDir dir;
  const std::string common = "eval-expose '" + KneeSample + "' --first 3 --size 224x224 " +
    "--interactive-cuts --json '" + dir.File("");
  const auto a = RunCutaway(common + "fragments.json'");
  ASSERT_EQ(a.Code, 0) << a.Err;
  const auto b = RunCutaway(common + "gpu.json' --gpu-measurement");
  ASSERT_EQ(b.Code, 0) << b.Err;
  const nlohmann::json fa = ReadJson(dir.File("fragments.json"));
  const nlohmann::json fb = ReadJson(dir.File("gpu.json"));
  EXPECT_EQ(fa["measurement"], "fragments");
  EXPECT_EQ(fb["measurement"], "gpu");
  EXPECT_EQ(fa["cuts"], "interactive");
  EXPECT_EQ(fa["targets"], 3);
  EXPECT_EQ(fa["successes"], 3);
  ASSERT_EQ(fa["parts"].size(), 3u);
  ASSERT_EQ(fb["parts"].size(), 3u);
  for (size_t i = 0; i < 3; ++i)
  {
    const auto& pa = fa["parts"][i];
    const auto& pb = fb["parts"][i];
    EXPECT_EQ(pa["view"], pb["view"]) << pa["name"];
    EXPECT_EQ(pa["success"], pb["success"]) << pa["name"];
    EXPECT_NEAR(pa["visibility"].get<double>(), pb["visibility"].get<double>(), 0.01);
    EXPECT_NEAR(pa["context_kept"].get<double>(), pb["context_kept"].get<double>(), 0.02);
  }
}
} // namespace
