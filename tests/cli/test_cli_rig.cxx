// `cutaway rig` end to end on the bundled knee sample: the rig file has the fields issue 3
// requires for every part (so that other tools can read it), --type overrides, usage errors
// exit 2 and bad models exit 3 with one stderr line, leaving no rig file; --render writes a PNG.
#include "cwCliRun.h"
#include "cwRig.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sys/wait.h>

namespace
{

const std::string KneeSample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";

using Result = cwtest::CliResult;
using cwtest::RunCutaway;

size_t Lines(const std::string& text)
{
  size_t n = 0;
  for (char c : text)
  {
    n += c == '\n';
  }
  return n + (!text.empty() && text.back() != '\n');
}

::testing::AssertionResult IsVec3(const nlohmann::json& j)
{
  if (!j.is_array() || j.size() != 3)
  {
    return ::testing::AssertionFailure() << j.dump() << " is not an array of 3";
  }
  for (const auto& v : j)
  {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
    {
      return ::testing::AssertionFailure() << j.dump() << " holds a non-number";
    }
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult IsVec3List(const nlohmann::json& j, size_t minSize)
{
  if (!j.is_array() || j.size() < minSize)
  {
    return ::testing::AssertionFailure() << "not an array of >= " << minSize << " points";
  }
  for (const auto& v : j)
  {
    auto r = IsVec3(v);
    if (!r)
    {
      return r;
    }
  }
  return ::testing::AssertionSuccess();
}

/// Every field issue 3 lists as required, for every part.
void ExpectRequiredFields(const nlohmann::json& rig, size_t parts)
{
  EXPECT_EQ(rig.at("version"), 2);
  EXPECT_TRUE(rig.at("model").is_string());
  EXPECT_TRUE(rig.at("views").is_array());
  ASSERT_TRUE(rig.at("parts").is_array());
  ASSERT_EQ(rig["parts"].size(), parts);
  std::set<std::string> names;
  for (const auto& p : rig["parts"])
  {
    SCOPED_TRACE(p.dump().substr(0, 200));
    ASSERT_TRUE(p.at("name").is_string());
    names.insert(p["name"].get<std::string>());
    const std::string type = p.at("type").get<std::string>();
    ASSERT_TRUE(p.at("confidence").is_number());
    EXPECT_GE(p["confidence"].get<double>(), 0.0);
    EXPECT_LE(p["confidence"].get<double>(), 1.0);
    EXPECT_TRUE(p.at("auto").is_boolean());
    if (type == "box")
    {
      const auto& f = p.at("frame");
      EXPECT_TRUE(IsVec3(f.at("origin")));
      EXPECT_TRUE(IsVec3List(f.at("axes"), 3));
      EXPECT_EQ(f["axes"].size(), 3u);
      EXPECT_TRUE(IsVec3(f.at("extent_min")));
      EXPECT_TRUE(IsVec3(f.at("extent_max")));
    }
    else if (type == "long_tube")
    {
      const auto& a = p.at("axis");
      ASSERT_TRUE(IsVec3List(a.at("points"), 2));
      const size_t n = a["points"].size();
      for (const char* frame : { "tangents", "normals", "binormals" })
      {
        EXPECT_TRUE(IsVec3List(a.at(frame), n)) << frame;
        EXPECT_EQ(a[frame].size(), n) << frame;
      }
    }
    else if (type == "short_tube")
    {
      const auto& a = p.at("axis");
      EXPECT_TRUE(IsVec3(a.at("origin")));
      EXPECT_TRUE(IsVec3(a.at("direction")));
      EXPECT_GT(a.at("radius").get<double>(), 0.0);
      EXPECT_GT(a.at("length").get<double>(), 0.0);
    }
    else
    {
      EXPECT_EQ(type, "shell");
    }
  }
  EXPECT_EQ(names.size(), parts) << "part names repeat";
}

nlohmann::json ReadJson(const std::string& path)
{
  return nlohmann::json::parse(cwtest::ReadText(path));
}

} // namespace

TEST(CliRig, KneeSampleHasEveryRequiredField)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("knee.rig.json");
  const Result r = RunCutaway("rig " + KneeSample + " -o " + out + " --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json rig = ReadJson(out);
  ExpectRequiredFields(rig, 18);
  EXPECT_EQ(rig["model"], KneeSample);
  std::set<std::string> types;
  for (const auto& p : rig["parts"])
  {
    EXPECT_TRUE(p["auto"].get<bool>()) << p["name"];
    types.insert(p["type"].get<std::string>());
  }
  // Bones, tendons, menisci and cartilages: more than one kind of part.
  EXPECT_GE(types.size(), 3u);
  EXPECT_NO_THROW(cw::ReadRig(out)); // and it validates on load
  const nlohmann::json summary = nlohmann::json::parse(r.Out);
  EXPECT_EQ(summary.at("parts").size(), 18u);
  EXPECT_EQ(summary.at("rig"), out);
}

TEST(CliRig, TypeOverrideIsNotAuto)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("knee.rig.json");
  const Result r =
    RunCutaway("rig " + KneeSample + " -o " + out + " --type Model_35_patellar_ligament=box");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json rig = ReadJson(out);
  ExpectRequiredFields(rig, 18);
  int found = 0;
  for (const auto& p : rig["parts"])
  {
    if (p["name"] == "Model_35_patellar_ligament")
    {
      ++found;
      EXPECT_EQ(p["type"], "box");
      EXPECT_FALSE(p["auto"].get<bool>());
      EXPECT_EQ(p["confidence"].get<double>(), 1.0);
      EXPECT_TRUE(p.contains("frame"));
    }
    else
    {
      EXPECT_TRUE(p["auto"].get<bool>()) << p["name"];
    }
  }
  EXPECT_EQ(found, 1);
}

TEST(CliRig, UsageErrorsExit2AndWriteNothing)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("knee.rig.json");
  Result r = RunCutaway("rig " + KneeSample + " -o " + out + " --type no_such_part=box");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("no_such_part"), std::string::npos) << r.Err;
  EXPECT_EQ(Lines(r.Err), 1u) << r.Err;

  r = RunCutaway("rig " + KneeSample + " -o " + out + " --type Model_98_patella=cube");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("Model_98_patella=cube"), std::string::npos) << r.Err;

  r = RunCutaway("rig " + KneeSample + " -o " + out + " --type Model_98_patella");
  EXPECT_EQ(r.Code, 2) << "no =TYPE";

  r = RunCutaway("rig " + KneeSample + " -o " + out + " --render axes.jpg");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("axes.jpg"), std::string::npos) << r.Err;

  r = RunCutaway(
    "rig " + KneeSample + " -o " + out + " --render " + dir.File("a.png") + " --size 0x10");
  EXPECT_EQ(r.Code, 2);

  r = RunCutaway("rig " + KneeSample + " -o " + out + " --camera " + dir.File("cam.json"));
  EXPECT_EQ(r.Code, 2) << "--camera without --render";

  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(dir.File("a.png")));
}

TEST(CliRig, BadModelExits3WithOneLine)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("rig.json");
  Result r = RunCutaway("rig " + dir.File("missing.vtp") + " -o " + out);
  EXPECT_EQ(r.Code, 3);
  EXPECT_EQ(Lines(r.Err), 1u) << r.Err;
  EXPECT_NE(r.Err.find("missing.vtp"), std::string::npos) << r.Err;

  const std::string garbage = cwtest::WriteText(dir.File("garbage.obj"), "v 1 2\nf 1 2 9\n");
  r = RunCutaway("rig " + garbage + " -o " + out);
  EXPECT_EQ(r.Code, 3);
  EXPECT_EQ(Lines(r.Err), 1u) << r.Err;
  EXPECT_NE(r.Err.find("garbage.obj"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliRig, RenderWritesAPng)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("knee.rig.json");
  const std::string png = dir.File("axes.png");
  const std::string camera =
    std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";
  const Result r = RunCutaway(
    "rig " + KneeSample + " -o " + out + " --render " + png + " --size 320x240 --camera " + camera);
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Out.find(png), std::string::npos) << r.Out;
  ASSERT_TRUE(std::filesystem::exists(out));
  const std::string bytes = cwtest::ReadText(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // IHDR: width and height, big-endian, at bytes 16 and 20.
  auto be32 = [&](size_t at)
  {
    return (unsigned(static_cast<unsigned char>(bytes[at])) << 24) |
      (unsigned(static_cast<unsigned char>(bytes[at + 1])) << 16) |
      (unsigned(static_cast<unsigned char>(bytes[at + 2])) << 8) |
      unsigned(static_cast<unsigned char>(bytes[at + 3]));
  };
  EXPECT_EQ(be32(16), 320u);
  EXPECT_EQ(be32(20), 240u);
}

TEST(CliRig, NoDisplayExits5AndWritesNothing)
{
  // No DISPLAY and no Xvfb on the PATH: the render cannot happen, so neither file is written.
  cwtest::TempDir dir;
  const std::string out = dir.File("knee.rig.json");
  const std::string png = dir.File("axes.png");
  const std::string cmd = "env -u DISPLAY PATH=/nonexistent " + std::string(CUTAWAY_EXE) + " rig " +
    KneeSample + " -o " + out + " --render " + png + " 2>/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(png));
}
