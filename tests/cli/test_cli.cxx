// Runs the real `cutaway` binary: documented exit codes (0 ok, 2 usage, 3 bad input), one
// line on stderr naming the file and the problem, JSON as documented, no partial outputs.
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

namespace
{

using Result = cwtest::CliResult;
using cwtest::RunCutaway;

std::string Sample()
{
  return std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
}

int Lines(const std::string& s)
{
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

} // namespace

TEST(Cli, HelpOnEverySubcommand)
{
  for (const std::string sub : { "", "info ", "render ", "convert " })
  {
    Result r = RunCutaway(sub + "--help");
    EXPECT_EQ(r.Code, 0) << sub << r.Err;
    EXPECT_NE(r.Out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, UsageErrorsExit2)
{
  EXPECT_EQ(RunCutaway("").Code, 2);
  EXPECT_EQ(RunCutaway("frobnicate").Code, 2);
  EXPECT_EQ(RunCutaway("info").Code, 2);
  EXPECT_EQ(RunCutaway("render " + Sample()).Code, 2); // -o missing
  Result r = RunCutaway("render " + Sample() + " -o x.png --size 12by3");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("--size"), std::string::npos);
  EXPECT_EQ(RunCutaway("convert " + Sample() + " -o out.xyz").Code, 2);
}

TEST(Cli, InfoJsonSchema)
{
  Result r = RunCutaway("info --json " + Sample());
  ASSERT_EQ(r.Code, 0) << r.Err;
  auto j = nlohmann::json::parse(r.Out);
  ASSERT_TRUE(j["parts"].is_array());
  ASSERT_EQ(j["parts"].size(), 18u);
  long sum = 0;
  for (const auto& p : j["parts"])
  {
    EXPECT_TRUE(p["name"].is_string());
    EXPECT_TRUE(p["points"].is_number_integer());
    EXPECT_TRUE(p["closed"].is_boolean());
    ASSERT_EQ(p["bounds"].size(), 6u);
    EXPECT_LE(p["bounds"][0].get<double>(), p["bounds"][1].get<double>());
    sum += p["triangles"].get<long>();
  }
  EXPECT_EQ(j["triangles"].get<long>(), sum);
  EXPECT_EQ(j["parts"][0]["name"], "Model_9_infrapatellar_fat_body");
}

TEST(Cli, BadInputExit3WithOneLineNamingTheFile)
{
  cwtest::TempDir dir;
  const std::string bad = cwtest::WriteText(dir.File("broken.stl"), "solid x\nfacet nonsense");
  for (const std::string& sub : std::vector<std::string>{
         "info ", "render -o " + dir.File("o.png") + " ", "convert -o " + dir.File("o.glb") + " " })
  {
    Result r = RunCutaway(sub + bad);
    EXPECT_EQ(r.Code, 3) << sub << r.Err;
    EXPECT_EQ(Lines(r.Err), 1) << r.Err;
    EXPECT_NE(r.Err.find(bad), std::string::npos) << r.Err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.png")));
  EXPECT_FALSE(std::filesystem::exists(dir.File("o.glb")));
  Result missing = RunCutaway("info " + dir.File("absent.glb"));
  EXPECT_EQ(missing.Code, 3);
  EXPECT_NE(missing.Err.find("no such file"), std::string::npos);
  Result cam = RunCutaway("render " + Sample() + " -o " + dir.File("c.png") + " --camera " +
    cwtest::WriteText(dir.File("cam.json"), "{\"position\":[1,2]}"));
  EXPECT_EQ(cam.Code, 3);
  EXPECT_NE(cam.Err.find("cam.json"), std::string::npos);
}

TEST(Cli, ConvertRoundTripKeepsParts)
{
  cwtest::TempDir dir;
  const std::string folder = dir.File("parts") + "/";
  Result r = RunCutaway("convert " + Sample() + " -o " + folder + " --part-format ply");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Result info = RunCutaway("info --json " + folder);
  ASSERT_EQ(info.Code, 0) << info.Err;
  auto j = nlohmann::json::parse(info.Out);
  EXPECT_EQ(j["parts"].size(), 18u);
  Result one = RunCutaway("convert " + Sample() + " -o " + dir.File("one.stl"));
  EXPECT_EQ(one.Code, 2);
  EXPECT_NE(one.Err.find("holds one part"), std::string::npos);
}

TEST(Cli, RenderWritesPngAndCamera)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("k.png"), cam = dir.File("k.json");
  Result r = RunCutaway(
    "render " + Sample() + " --size 160x120 --azimuth 30 -o " + png + " --save-camera " + cam);
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_EQ(r.Out, png + "\n");
  const std::string bytes = cwtest::ReadText(png);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  auto j = nlohmann::json::parse(cwtest::ReadText(cam));
  EXPECT_EQ(j["position"].size(), 3u);
  // The saved camera reproduces the render.
  const std::string png2 = dir.File("k2.png");
  ASSERT_EQ(
    RunCutaway("render " + Sample() + " --size 160x120 -o " + png2 + " --camera " + cam).Code, 0);
  EXPECT_EQ(cwtest::ReadText(png2), bytes);
}

TEST(Cli, BrokenGltfFilesOfAssimpExit3)
{
  const std::string root = std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/";
  ASSERT_TRUE(std::filesystem::exists(root)) << "install assimp-testmodels (the set-up does)";
  for (const std::string rel :
    { "IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf",
      "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "MissingBin/BoxTextured.gltf",
      "RecursiveNodes/RecursiveNodes.gltf", "SchemaFailures/sceneWrongType.gltf",
      "IncorrectVertexArrays/Cube.gltf", "TestNoRootNode/NoScene.gltf",
      "TestNoRootNode/SceneWithoutNodes.gltf", "wrongTypes/badArray.gltf",
      "wrongTypes/badNumber.gltf", "wrongTypes/badObject.gltf", "wrongTypes/badString.gltf",
      "wrongTypes/badUint.gltf", "wrongTypes/badExtension.gltf" })
  {
    Result r = RunCutaway("info " + root + rel);
    EXPECT_EQ(r.Code, 3) << rel << ": " << r.Err;
    EXPECT_EQ(Lines(r.Err), 1) << rel << ": " << r.Err;
    EXPECT_NE(r.Err.find(root + rel), std::string::npos) << r.Err;
  }
  Result engine =
    RunCutaway("info --json " + root + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
  ASSERT_EQ(engine.Code, 0) << engine.Err;
  auto j = nlohmann::json::parse(engine.Out);
  EXPECT_EQ(j["parts"].size(), 115u);
  EXPECT_EQ(j["closed_parts"], 26);
}

TEST(Cli, ConvertToGlbAndObjKeepsNamesAndColours)
{
  cwtest::TempDir dir;
  for (const std::string ext : { ".glb", ".obj" })
  {
    const std::string out = dir.File("knee" + ext);
    ASSERT_EQ(RunCutaway("convert " + Sample() + " -o " + out).Code, 0) << ext;
    Result a = RunCutaway("info --json " + Sample());
    Result b = RunCutaway("info --json " + out);
    ASSERT_EQ(b.Code, 0) << b.Err;
    auto ja = nlohmann::json::parse(a.Out), jb = nlohmann::json::parse(b.Out);
    ASSERT_EQ(ja["parts"].size(), jb["parts"].size()) << ext;
    for (size_t i = 0; i < ja["parts"].size(); ++i)
    {
      EXPECT_EQ(ja["parts"][i]["name"], jb["parts"][i]["name"]) << ext;
      EXPECT_EQ(ja["parts"][i]["triangles"], jb["parts"][i]["triangles"]) << ext;
      EXPECT_EQ(ja["parts"][i]["closed"], jb["parts"][i]["closed"]) << ext;
      for (int c = 0; c < 3; ++c)
      {
        EXPECT_NEAR(
          ja["parts"][i]["color"][c].get<double>(), jb["parts"][i]["color"][c].get<double>(), 1e-6)
          << ext;
      }
    }
  }
}

TEST(Cli, StaleDisplayFallsBackToOwnXvfb)
{
  // DISPLAY naming a server that is gone (a closed ssh forward) must not abort the render.
  cwtest::TempDir dir;
  const std::string png = dir.File("stale.png");
  Result r = RunCutaway("render " + Sample() + " --size 120x90 -o " + png);
  ASSERT_EQ(r.Code, 0) << r.Err;
  const char* old = std::getenv("DISPLAY");
  const std::string saved = old ? old : "";
  ::setenv("DISPLAY", ":987", 1);
  Result stale = RunCutaway("render " + Sample() + " --size 120x90 -o " + png + ".2.png");
  old ? ::setenv("DISPLAY", saved.c_str(), 1) : ::unsetenv("DISPLAY");
  EXPECT_EQ(stale.Code, 0) << stale.Err;
  EXPECT_EQ(cwtest::ReadText(png + ".2.png"), cwtest::ReadText(png));
}
