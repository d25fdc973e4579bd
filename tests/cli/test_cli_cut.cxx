// `cutaway cut` end to end on the bundled knee sample: --export writes a VTP per remaining part
// with caps marked, parts.json in the format ({"parts":{name:file},"removed":[...]})
// and camera.json; -o renders; --bevel and --interactive run; a part the model lacks exits 3
// naming it, malformed cuts and ranges exit 2, with one stderr line and no outputs; the export
// is the engine document's cut, reader -> vtkCwCutModelFilter's and cw::CutModel's.
#include "cwCliRun.h"
#include "cwCutModel.h"
#include "cwDocument.h"
#include "cwFilterRegistry.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"
#include "vtkCwCutModelFilter.h"
#include "vtkCwModelReader.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

namespace
{

const std::string KneeSample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
using cwtest::RunCutaway;

/// The knee sample's rig, made once.
const std::string& KneeRig()
{
  static cwtest::TempDir* dir = new cwtest::TempDir(); // outlives the tests; removed by ctest
  static const std::string rig = []
  {
    const std::string path = dir->File("knee-rig.json");
    const auto r = RunCutaway("rig " + KneeSample + " -o " + path);
    EXPECT_EQ(r.Code, 0) << r.Err;
    return path;
  }();
  return rig;
}

vtkIdType CapCells(const std::string& vtp)
{
  // VTK's reader: Cutaway's own VTP reader decodes point normals only, not cell arrays.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkDataArray* flags = mesh ? mesh->GetCellData()->GetArray("cut_surface") : nullptr;
  vtkIdType caps = 0;
  for (vtkIdType c = 0; flags && c < flags->GetNumberOfTuples(); ++c)
  {
    caps += flags->GetTuple1(c) == 1;
  }
  return caps;
}

/// Area of a VTP's polygons that are not cut surface (triangles; the caps excluded).
double UncutArea(const std::string& vtp)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkDataArray* flags = mesh->GetCellData()->GetArray("cut_surface");
  double area = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = mesh->GetCell(c);
    if (cell->GetNumberOfPoints() != 3 || (flags && flags->GetTuple1(c) == 1))
    {
      continue;
    }
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(cell->GetPointId(k), p[k]);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] };
    area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}

TEST(CliCut, ExportsPartsWithCapsAndTheRemovedList)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("export");
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut Model_96_tibia:0.5,1 --cut Model_97_fibula:0,1 --export " + out);
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
  ASSERT_TRUE(parts.at("parts").is_object());
  EXPECT_EQ(parts["parts"].size(), 17u);
  EXPECT_FALSE(parts["parts"].contains("Model_97_fibula"));
  EXPECT_EQ(parts.at("removed"), nlohmann::json::array({ "Model_97_fibula" }));
  const std::string tibia = out + "/" + parts["parts"].at("Model_96_tibia").get<std::string>();
  EXPECT_GT(CapCells(tibia), 0);
  const std::string patella = out + "/" + parts["parts"].at("Model_98_patella").get<std::string>();
  EXPECT_EQ(CapCells(patella), 0); // uncut
  EXPECT_TRUE(std::filesystem::exists(out + "/camera.json"));
  EXPECT_NE(r.Out.find("cut Model_96_tibia"), std::string::npos);
  EXPECT_NE(r.Out.find("removed Model_97_fibula"), std::string::npos);
}

TEST(CliCut, RendersBevelledInteractiveCuts)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("cut.png");
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut Model_96_tibia:0.5,1,0,1,0.4,1 --cut Model_71_popliteal_artery:0.3,0.6 --bevel 20 "
    "--interactive --size 200x150 -o " +
    png);
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
}

TEST(CliCut, UnknownPartExits3NamingIt)
{
  cwtest::TempDir dir;
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut no_such_part:0,0.5 --export " + dir.File("x"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("no_such_part"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("x")));
}

TEST(CliCut, BadCutsAndRangesExit2)
{
  cwtest::TempDir dir;
  const std::string base =
    "cut " + KneeSample + " --rig " + KneeRig() + " --export " + dir.File("x") + " ";
  for (const std::string& bad : { "--cut Model_96_tibia:0.7,0.2", "--cut Model_96_tibia:0.2,1.5",
         "--cut Model_96_tibia", "--cut Model_96_tibia:0.1,0.2,0.3", "--cut Model_96_tibia:a,b",
         "--cut Model_96_tibia:0.1,0.5 --bevel 80" })
  {
    SCOPED_TRACE(bad);
    const auto r = RunCutaway(base + bad);
    EXPECT_EQ(r.Code, 2) << r.Err;
    EXPECT_FALSE(r.Err.empty());
  }
  const auto none =
    RunCutaway("cut " + KneeSample + " --rig " + KneeRig() + " --cut Model_96_tibia:0,0.5");
  EXPECT_EQ(none.Code, 2); // nothing to write
  EXPECT_FALSE(std::filesystem::exists(dir.File("x")));
}

/// A window curve file on the infrapatellar fat body: a circle of radius 12 mm, 20 mm off the
/// part's centre in the plane of its two largest principal axes (as the knee window render
/// test), from the rig's frame; corners as given (none: freeform).
std::string FatBodyCurve(
  const cwtest::TempDir& dir, const std::string& name, const std::string& corners)
{
  const nlohmann::json rig = nlohmann::json::parse(cwtest::ReadText(KneeRig()));
  nlohmann::json frame;
  for (const auto& part : rig.at("parts"))
  {
    if (part.at("name") == "Model_9_infrapatellar_fat_body")
    {
      frame = part.at("frame");
    }
  }
  EXPECT_TRUE(frame.is_object());
  double center[3], a0[3], a1[3];
  for (int i = 0; i < 3; ++i)
  {
    center[i] = frame["origin"][i].get<double>();
    a0[i] = frame["axes"][0][i].get<double>();
    a1[i] = frame["axes"][1][i].get<double>();
  }
  for (int k = 0; k < 3; ++k)
  {
    const double mid =
      0.5 * (frame["extent_min"][k].get<double>() + frame["extent_max"][k].get<double>());
    for (int i = 0; i < 3; ++i)
    {
      center[i] += mid * frame["axes"][k][i].get<double>();
    }
  }
  nlohmann::json curve;
  curve["points"] = nlohmann::json::array();
  for (int j = 0; j < 48; ++j)
  {
    const double t = 2 * M_PI * j / 48;
    nlohmann::json p = nlohmann::json::array();
    for (int i = 0; i < 3; ++i)
    {
      p.push_back(center[i] + 20.0 * a0[i] + 12.0 * (std::cos(t) * a0[i] + std::sin(t) * a1[i]));
    }
    curve["points"].push_back(p);
  }
  if (!corners.empty())
  {
    curve["corners"] = nlohmann::json::parse(corners);
  }
  const std::string path = dir.File(name);
  std::ofstream(path) << curve.dump();
  return path;
}

TEST(CliCut, WindowCutsFromTheViewAndFromCurveFiles)
{
  cwtest::TempDir dir;
  const std::string base = "cut " + KneeSample + " --rig " + KneeRig() +
    " --interactive --window-offset 30 --camera " + std::string(CUTAWAY_RESOURCES) +
    "/knee-sample/anterolateral.camera.json --size 320x240 ";
  const double whole = UncutArea(
    std::string(CUTAWAY_RESOURCES) + "/knee-sample/Data/Model_9_infrapatellar_fat_body.vtp");
  ASSERT_GT(whole, 0.0);
  std::vector<double> left;
  const std::string freeform = FatBodyCurve(dir, "freeform.json", "");
  const std::string fourSided = FatBodyCurve(dir, "four.json", "\"auto\"");
  for (const std::string& window : { std::string("Model_9_infrapatellar_fat_body:auto"),
         std::string("Model_9_infrapatellar_fat_body:auto:0.3"),
         "Model_9_infrapatellar_fat_body:" + freeform + ":0.2",
         "Model_9_infrapatellar_fat_body:" + fourSided,
         "Model_9_infrapatellar_fat_body:" + fourSided + ":0.1,0.9,0.2,0.8" })
  {
    SCOPED_TRACE(window);
    const std::string out = dir.File("export");
    std::filesystem::remove_all(out);
    const auto r = RunCutaway(base + "--window " + window + " --export " + out);
    ASSERT_EQ(r.Code, 0) << r.Err;
    EXPECT_NE(r.Out.find("cut Model_9_infrapatellar_fat_body"), std::string::npos);
    const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
    const std::string fat =
      out + "/" + parts["parts"].at("Model_9_infrapatellar_fat_body").get<std::string>();
    left.push_back(UncutArea(fat) / whole);
    EXPECT_LT(left.back(), 0.95); // a window's worth of surface gone
    if (window.find(":auto") == std::string::npos || window.find(":0.3") != std::string::npos)
    {
      EXPECT_GT(CapCells(fat), 0); // the window's walls through the part
    }
  }
  EXPECT_LT(left[0], left[1]); // the automatic window, eroded by 0.3, removes less
  EXPECT_LT(left[3], left[4]); // and the four-sided window, shrunk
}

TEST(CliCut, BevelledWindowsRemoveMore)
{
  // --bevel with --window: the windows' walls turn toward the camera (cwBevel.h), so the
  // opening on the side facing it is wider and more of the surface goes.
  cwtest::TempDir dir;
  const std::string base = "cut " + KneeSample + " --rig " + KneeRig() +
    " --interactive --window-offset 30 --camera " + std::string(CUTAWAY_RESOURCES) +
    "/knee-sample/anterolateral.camera.json --size 320x240 ";
  for (const std::string& corners : { std::string(), std::string("\"auto\"") })
  {
    SCOPED_TRACE(corners.empty() ? "freeform" : "four-sided");
    const std::string curve = FatBodyCurve(dir, corners.empty() ? "f.json" : "s.json", corners);
    double left[2];
    for (int bevel = 0; bevel < 2; ++bevel)
    {
      const std::string out = dir.File("export");
      std::filesystem::remove_all(out);
      const auto r = RunCutaway(base + "--window Model_9_infrapatellar_fat_body:" + curve +
        (bevel ? " --bevel 30" : "") + " --export " + out);
      ASSERT_EQ(r.Code, 0) << r.Err;
      EXPECT_EQ(r.Err.find("bevel"), std::string::npos) << r.Err; // bevelled in full
      const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
      left[bevel] = UncutArea(
        out + "/" + parts["parts"].at("Model_9_infrapatellar_fat_body").get<std::string>());
    }
    std::printf("uncut area %.1f -> %.1f with --bevel 30\n", left[0], left[1]);
    EXPECT_LT(left[1], left[0]);
  }
}

TEST(CliCut, BadWindowsExit2Or3NamingTheProblem)
{
  cwtest::TempDir dir;
  const std::string base = "cut " + KneeSample + " --rig " + KneeRig() +
    " --interactive --export " + dir.File("x") + " --window ";
  for (const std::string& bad :
    { "Model_9_infrapatellar_fat_body", "auto", "Model_9_infrapatellar_fat_body:auto:1.5",
      "Model_9_infrapatellar_fat_body:auto:1", "Model_9_infrapatellar_fat_body:auto:0.1,0.2",
      "Model_9_infrapatellar_fat_body:auto:0.1,0.9,0.2,0.8" })
  {
    SCOPED_TRACE(bad);
    const auto r = RunCutaway(base + bad);
    EXPECT_EQ(r.Code, 2) << r.Err;
    EXPECT_FALSE(r.Err.empty());
  }
  const std::string badJson = dir.File("bad.json");
  std::ofstream(badJson) << "{\"points\":[[0,0,0],[1,0,0]]}";
  const std::string badCorners = FatBodyCurve(dir, "corners.json", "[0, 0, 20, 30]");
  const std::pair<std::string, std::string> cases[] = {
    { "no_such_part:auto", "no_such_part" },
    { "Model_9_infrapatellar_fat_body:" + dir.File("missing.json"), "missing.json" },
    { "Model_9_infrapatellar_fat_body:" + badJson, "at least 3 points" },
    { "Model_9_infrapatellar_fat_body:" + badCorners, "different points" },
  };
  for (const auto& [window, message] : cases)
  {
    SCOPED_TRACE(window);
    const auto r = RunCutaway(base + window);
    EXPECT_EQ(r.Code, 3) << r.Err;
    EXPECT_NE(r.Err.find(message), std::string::npos) << r.Err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.File("x")));
}

TEST(CliCut, RigWindowsCutLikeWindowFlags)
{
  CW_SKIP_UNDER_SANITIZERS("CliCut.RigAutomaticWindowsFromTheView cuts the rig windows");
  // `cutaway rig --window` stores the window in the rig; `--cut PART:RANGE` then cuts exactly
  // what `--window PART:CURVE:RANGE` cuts (freeform: eroded by u0 + 1 - u1; four-sided: the
  // (u, v) rectangle).
  cwtest::TempDir dir;
  const std::string part = "Model_9_infrapatellar_fat_body";
  const std::string freeform = FatBodyCurve(dir, "freeform.json", "");
  const std::string fourSided = FatBodyCurve(dir, "four.json", "\"auto\"");
  const std::string camera =
    " --camera " + std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";
  const std::string base = "cut " + KneeSample + camera + " --interactive --size 320x240 ";
  auto area = [&](const std::string& args)
  {
    const std::string out = dir.File("export");
    std::filesystem::remove_all(out);
    const auto r = RunCutaway(base + args + " --export " + out);
    EXPECT_EQ(r.Code, 0) << args << "\n" << r.Err;
    if (r.Code != 0)
    {
      return -1.0;
    }
    const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
    return UncutArea(out + "/" + parts["parts"].at(part).get<std::string>());
  };
  const std::pair<std::string, std::string> cases[] = { { freeform, "0,0.8" },
    { fourSided, "0.1,0.9,0.2,0.8" } };
  for (const auto& [curve, range] : cases)
  {
    SCOPED_TRACE(curve);
    const std::string rig = dir.File("window-rig.json");
    const auto r = RunCutaway("rig " + KneeSample + " -o " + rig + " --window " + part + ":" +
      curve + " --window-offset 30");
    ASSERT_EQ(r.Code, 0) << r.Err;
    EXPECT_NE(r.Out.find("window"), std::string::npos) << r.Out;
    const nlohmann::json written = nlohmann::json::parse(cwtest::ReadText(rig));
    EXPECT_EQ(written.at("version"), 2);
    for (const auto& p : written.at("parts"))
    {
      if (p.at("name") == part)
      {
        EXPECT_EQ(p.at("type"), "shell");
        EXPECT_EQ(p.at("window").at("points").size(), 48u);
        EXPECT_EQ(p.at("window").at("offset"), 30.0);
      }
    }
    const std::string flagRange = curve == freeform ? "0.2" : range;
    const double byRig = area("--rig " + rig + " --cut " + part + ":" + range);
    const double byFlag = area("--rig " + KneeRig() + " --window-offset 30 --window " + part + ":" +
      curve + ":" + flagRange);
    EXPECT_GT(byRig, 0.0);
    EXPECT_NEAR(byRig, byFlag, 1e-6 * byFlag);
  }
}

TEST(CliCut, RigAutomaticWindowsFromTheView)
{
  cwtest::TempDir dir;
  const std::string part = "Model_9_infrapatellar_fat_body";
  const std::string camera =
    " --camera " + std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";
  auto area = [&](const std::string& args)
  {
    const std::string out = dir.File("export");
    std::filesystem::remove_all(out);
    const auto r = RunCutaway(
      "cut " + KneeSample + camera + " --interactive --size 320x240 " + args + " --export " + out);
    EXPECT_EQ(r.Code, 0) << args << "\n" << r.Err;
    if (r.Code != 0)
    {
      return -1.0;
    }
    const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
    return UncutArea(out + "/" + parts["parts"].at(part).get<std::string>());
  };
  // The automatic curve from the view, stored lifted along it.
  const std::string rig = dir.File("auto-rig.json");
  const auto r = RunCutaway(
    "rig " + KneeSample + " -o " + rig + camera + " --window " + part + ":auto --window-offset 30");
  ASSERT_EQ(r.Code, 0) << r.Err;
  // Both automatic windows store the view they were found in as their direction: the camera's
  // position minus its focal point (anterolateral.camera.json).
  auto direction = [&]()
  {
    const nlohmann::json written = nlohmann::json::parse(cwtest::ReadText(rig));
    for (const auto& p : written.at("parts"))
    {
      if (p.at("name") == part)
      {
        return p.at("window").value("direction", std::vector<double>{});
      }
    }
    return std::vector<double>{};
  };
  const std::vector<double> view{ -190.0 + 5.0, 222.0 + 5.0, 68.0 };
  EXPECT_EQ(direction(), view);
  const double whole = UncutArea(
    std::string(CUTAWAY_RESOURCES) + "/knee-sample/Data/Model_9_infrapatellar_fat_body.vtp");
  const double left = area("--rig " + rig + " --cut " + part + ":0,1");
  EXPECT_GT(left, 0.0);
  EXPECT_LT(left, 0.95 * whole);
  // The automatic curve split at four corners: a four-sided window, its corners kept.
  const auto four = RunCutaway("rig " + KneeSample + " -o " + rig + camera + " --window " + part +
    ":auto-four-sided --window-offset 30");
  ASSERT_EQ(four.Code, 0) << four.Err;
  EXPECT_NE(four.Out.find("four-sided window"), std::string::npos) << four.Out;
  EXPECT_EQ(direction(), view);
  const nlohmann::json fourRig = nlohmann::json::parse(cwtest::ReadText(rig));
  for (const auto& p : fourRig.at("parts"))
  {
    if (p.at("name") == part)
    {
      ASSERT_EQ(p.at("window").at("corners").size(), 4u);
      EXPECT_GE(p.at("window").at("corners")[0].get<int>(), 0);
    }
  }
  const double fourInner = area("--rig " + rig + " --cut " + part + ":0.2,0.8,0.2,0.8");
  EXPECT_GT(fourInner, left); // its inner rectangle removes less than the whole window
  EXPECT_LT(fourInner, 0.99 * whole);
  // Bad windows: an unknown part exits 2, a missing curve file 3 naming it.
  EXPECT_EQ(RunCutaway("rig " + KneeSample + " -o " + rig + " --window nope:auto").Code, 2);
  const auto missing = RunCutaway(
    "rig " + KneeSample + " -o " + rig + " --window " + part + ":" + dir.File("no.json"));
  EXPECT_EQ(missing.Code, 3);
  EXPECT_NE(missing.Err.find("no.json"), std::string::npos) << missing.Err;
}

} // namespace

namespace
{

/// The points and polygons of a VTP, exactly.
struct Surface
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::vector<vtkIdType>> Polys;
  bool operator==(const Surface& o) const { return Points == o.Points && Polys == o.Polys; }
};

Surface ReadSurface(vtkPolyData* mesh)
{
  Surface s;
  for (vtkIdType k = 0; mesh && k < mesh->GetNumberOfPoints(); ++k)
  {
    std::array<double, 3> p;
    mesh->GetPoint(k, p.data());
    s.Points.push_back(p);
  }
  for (vtkIdType c = 0; mesh && c < mesh->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = mesh->GetCell(c);
    std::vector<vtkIdType> ids;
    for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
    {
      ids.push_back(cell->GetPointId(k));
    }
    s.Polys.push_back(ids);
  }
  return s;
}

Surface ReadSurface(const std::string& vtp)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  return ReadSurface(reader->GetOutput());
}

} // namespace

TEST(CliCut, CutPipelineRunAndTheStudiosCommitGiveTheSameMeshes)
{
  // Issue 19, item 2: one rig, one set of ranges, three front ends, one cutting-volume path. A
  // box or shell range, a tube's transverse range, and a (u, v, w) range (a tube's wedge).
  const nlohmann::json rig = nlohmann::json::parse(cwtest::ReadText(KneeRig()));
  std::map<std::string, std::string> types;
  for (const auto& p : rig.at("parts"))
  {
    types[p.at("name").get<std::string>()] = p.at("type").get<std::string>();
  }
  const std::vector<std::pair<std::string, std::vector<double>>> cuts = {
    { "Model_96_tibia", { 0.5, 1 } }, { "Model_71_popliteal_artery", { 0.3, 0.6 } },
    { "Model_98_patella", { 0.2, 0.8, 0, 0.6, 0.3, 1 } },
    { "Model_97_fibula", { 0.1, 0.9, 0.2, 0.7, 0, 1 } }
  };
  std::string cutFlags;
  nlohmann::json steps = nlohmann::json::array();
  const char* names[] = { "u0", "u1", "v0", "v1", "w0", "w1" };
  for (const auto& [part, range] : cuts)
  {
    std::string flag = " --cut " + part + ":";
    nlohmann::json parameters;
    for (size_t k = 0; k < range.size(); ++k)
    {
      flag += (k ? "," : "") + std::to_string(range[k]);
      parameters[names[k]] = range[k];
    }
    const bool tube = types.at(part) == "long_tube" || types.at(part) == "short_tube";
    parameters["volume"] = range.size() == 6 && tube ? "wedge" : "auto";
    cutFlags += flag;
    steps.push_back({ { "type", "cut" }, { "parts", { part } }, { "parameters", parameters } });
  }
  int tubes = 0;
  for (const auto& c : cuts)
  {
    tubes += types.at(c.first) == "long_tube" || types.at(c.first) == "short_tube";
  }
  EXPECT_GE(tubes, 1) << "the ranges should cut a tube (fitted volumes)";

  cwtest::TempDir dir;
  const auto cut = RunCutaway(
    "cut " + KneeSample + " --rig " + KneeRig() + cutFlags + " --export " + dir.File("cut"));
  ASSERT_EQ(cut.Code, 0) << cut.Err;
  const nlohmann::json file = { { "version", 1 }, { "source", { { "model", KneeSample } } },
    { "rig", KneeRig() }, { "steps", steps }, { "view", nlohmann::json::object() } };
  const std::string pipelineFile = cwtest::WriteText(dir.File("cut.pipeline.json"), file.dump());
  const auto run = RunCutaway("pipeline run " + pipelineFile + " --export " + dir.File("run"));
  ASSERT_EQ(run.Code, 0) << run.Err;
  // The studio's commit: the document's pipeline run on the model with the rig.
  cw::Rig studioRig = cw::ReadRig(KneeRig());
  auto committed = cw::RunPipeline(
    cw::ReadModel(KneeSample), cw::ReadPipeline(pipelineFile), &studioRig, pipelineFile);

  const nlohmann::json a = nlohmann::json::parse(cwtest::ReadText(dir.File("cut") + "/parts.json"));
  const nlohmann::json b = nlohmann::json::parse(cwtest::ReadText(dir.File("run") + "/parts.json"));
  EXPECT_EQ(a.at("removed"), b.at("removed"));
  ASSERT_EQ(a.at("parts").size(), b.at("parts").size());
  int compared = 0;
  for (const auto& [part, range] : cuts)
  {
    if (!a["parts"].contains(part))
    {
      continue; // removed by its cut (the same in both: checked above)
    }
    const Surface fromCut =
      ReadSurface(dir.File("cut") + "/" + a["parts"].at(part).get<std::string>());
    const Surface fromRun =
      ReadSurface(dir.File("run") + "/" + b["parts"].at(part).get<std::string>());
    const Surface fromCommit =
      ReadSurface(cw::GetPartMesh(committed, cw::FindPart(committed, part)));
    EXPECT_GT(fromCut.Polys.size(), 0u) << part;
    EXPECT_TRUE(fromCut == fromRun) << part << ": cut --export vs pipeline run --export";
    EXPECT_TRUE(fromCut == fromCommit) << part << ": cut --export vs the studio's commit";
    ++compared;
  }
  EXPECT_GE(compared, 3);
}

TEST(CliCut, ExportIsTheDocumentsAndTheCutModelFiltersCut)
{
  // Issue 19, items 1 and 5: `cutaway cut` is the engine's document cutting through the pipeline
  // reader -> vtkCwCutModelFilter; its export is what that pipeline (rig from a file's JSON),
  // cw::Document and cw::CutModel (the kernel the command called before) give, mesh for mesh.
  const std::vector<std::pair<std::string, std::vector<double>>> cuts = {
    { "Model_96_tibia", { 0.5, 1 } }, { "Model_71_popliteal_artery", { 0.3, 0.6 } },
    { "Model_97_fibula", { 0.1, 0.9, 0.2, 0.7, 0, 1 } }
  };
  std::string flags;
  std::vector<cw::CutRequest> requests;
  vtkNew<vtkCwModelReader> reader;
  reader->SetFileName(KneeSample.c_str());
  vtkNew<vtkCwCutModelFilter> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetRigJson(cwtest::ReadText(KneeRig()).c_str());
  for (const auto& [part, range] : cuts)
  {
    flags += " --cut " + part + ":";
    for (size_t k = 0; k < range.size(); ++k)
    {
      flags += (k ? "," : "") + std::to_string(range[k]);
    }
    cw::CutRequest cut;
    cut.Part = part;
    cut.Range.U0 = std::stod(std::to_string(range[0])); // the numbers the flag gives
    cut.Range.U1 = std::stod(std::to_string(range[1]));
    if (range.size() == 6)
    {
      cut.HasVW = true;
      cut.Range.V0 = std::stod(std::to_string(range[2]));
      cut.Range.V1 = std::stod(std::to_string(range[3]));
      cut.Range.W0 = std::stod(std::to_string(range[4]));
      cut.Range.W1 = std::stod(std::to_string(range[5]));
      filter->AddCut(part.c_str(), cut.Range.U0, cut.Range.U1, cut.Range.V0, cut.Range.V1,
        cut.Range.W0, cut.Range.W1);
    }
    else
    {
      filter->AddCut(part.c_str(), cut.Range.U0, cut.Range.U1);
    }
    requests.push_back(cut);
  }
  cwtest::TempDir dir;
  const auto run = RunCutaway(
    "cut " + KneeSample + " --rig " + KneeRig() + flags + " --export " + dir.File("cut"));
  ASSERT_EQ(run.Code, 0) << run.Err;

  // The command's view direction (its default camera), for the bevel: none here.
  filter->Update();
  ASSERT_STREQ(filter->GetLastError(), "");
  cw::Document doc;
  doc.Load(KneeSample);
  doc.LoadRig(KneeRig());
  doc.SetCuts(requests);
  const cw::CutModelResult fromDocument = doc.Cut();
  const cw::CutModelResult kernel = cw::CutModel(doc.GetModel(), doc.GetRig(), requests);

  const nlohmann::json parts =
    nlohmann::json::parse(cwtest::ReadText(dir.File("cut") + "/parts.json"));
  EXPECT_EQ(parts.at("removed").get<std::vector<std::string>>(), kernel.Removed);
  vtkPartitionedDataSetCollection* piped = filter->GetOutput();
  ASSERT_EQ(cw::GetNumberOfParts(piped), cw::GetNumberOfParts(kernel.Model));
  int compared = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(kernel.Model); ++i)
  {
    const std::string name = cw::GetPartName(kernel.Model, i);
    if (!parts["parts"].contains(name))
    {
      continue; // removed: the same list, checked above
    }
    const Surface exported =
      ReadSurface(dir.File("cut") + "/" + parts["parts"].at(name).get<std::string>());
    EXPECT_TRUE(exported == ReadSurface(cw::GetPartMesh(kernel.Model, i))) << name << ": kernel";
    EXPECT_TRUE(exported == ReadSurface(cw::GetPartMesh(piped, i))) << name << ": the filter";
    EXPECT_TRUE(exported == ReadSurface(cw::GetPartMesh(fromDocument.Model, i)))
      << name << ": the document";
    ++compared;
  }
  EXPECT_EQ(compared, 18 - static_cast<int>(kernel.Removed.size())) << "every part, cut or not";
  EXPECT_EQ(kernel.CutParts.size(), 3u);
}
