// `cutaway scissor` end to end: parts written and reported as documented, over-draw and laser
// runs, bad stroke files and strokes off the mesh exit 3 naming the file, usage errors exit 2.
#include "cwCliRun.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwScissorShapes.h"
#include "cwStroke.h"
#include "cwTestUtil.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>

namespace
{

using Result = cwtest::CliResult;
using cwtest::RunCutaway;

/// Two spheres meeting in a crease at x = 0 (written as .vtp) and strokes on it.
struct Scene
{
  cwtest::TempDir Dir;
  std::string Mesh = Dir.File("spheres.vtp");
  size_t Triangles = 0;
  cw::Stroke View = cwtest::FrontView(640, 480, 5.0, 15.0);

  Scene()
  {
    const cw::IndexedMesh m = cwtest::TwoSpheres(0.7, 30, 64);
    this->Triangles = m.Triangles.size();
    vtkNew<vtkPoints> pts;
    for (const auto& p : m.Points)
    {
      pts->InsertNextPoint(p.data());
    }
    vtkNew<vtkCellArray> polys;
    for (const auto& t : m.Triangles)
    {
      const vtkIdType ids[3] = { t[0], t[1], t[2] };
      polys->InsertNextCell(3, ids);
    }
    vtkNew<vtkPolyData> pd;
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    cw::WritePartMesh(pd, this->Mesh);
  }
  /// A stroke down the crease (x = 0 is the screen's middle column), offset by dx pixels.
  std::string Stroke(const std::string& name, double dx, double y0, double y1)
  {
    cw::Stroke s = this->View;
    s.Points = cwtest::Project(
      s, { { { 0, 0.6, 0.35 } }, { { 0, 0, 0.714 } }, { { 0, -0.6, 0.35 } } }, 0, 0);
    for (auto& p : s.Points)
    {
      p[0] += dx;
    }
    s.Points.front()[1] += y0;
    s.Points.back()[1] += y1;
    const std::string path = this->Dir.File(name);
    cw::WriteStroke(s, path);
    return path;
  }
};

} // namespace

TEST(CliScissor, CutsAlongTheCreaseAndWritesTheParts)
{
  Scene scene;
  const std::string stroke = scene.Stroke("stroke.json", 6, 0, 0);
  const std::string out = scene.Dir.File("parts");
  Result r = RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke + " -o " + out + " --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  ASSERT_TRUE(j["loop"].is_array());
  EXPECT_GT(j["loop"].size(), 30u);
  for (const auto& p : j["loop"])
  {
    ASSERT_EQ(p.size(), 3u);
    EXPECT_NEAR(p[0].get<double>(), 0.0, 0.1); // on the crease
  }
  ASSERT_EQ(j["parts"].size(), 2u);
  EXPECT_EQ(j["parts"][0]["triangles"].get<size_t>() + j["parts"][1]["triangles"].get<size_t>(),
    scene.Triangles);
  EXPECT_NEAR(j["parts"][0]["area"].get<double>(), j["parts"][1]["area"].get<double>(), 1e-6);
  EXPECT_GE(j["seconds"].get<double>(), 0.0);
  for (int i = 0; i < 2; ++i)
  {
    const std::string file = out + "/part-" + std::to_string(i) + ".vtp";
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    auto model = cw::ReadModel(file);
    EXPECT_EQ(cw::GetNumberOfTriangles(model), j["parts"][i]["triangles"].get<vtkIdType>());
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/part-2.vtp"));

  // Plain output: one summary line.
  Result plain = RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke + " -o " + out);
  EXPECT_EQ(plain.Code, 0) << plain.Err;
  EXPECT_NE(plain.Out.find("2 parts"), std::string::npos) << plain.Out;
}

TEST(CliScissor, OverDrawAndLaser)
{
  Scene scene;
  const std::string stroke = scene.Stroke("stroke.json", 0, 0, 0);
  const std::string over = scene.Stroke("over.json", -25, 5, -60);
  const std::string out = scene.Dir.File("parts");
  Result r = RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke + " --stroke " + over +
    " -o " + out + " --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_EQ(nlohmann::json::parse(r.Out)["parts"].size(), 2u);

  Result laser =
    RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke + " --laser -o " + out + " --json");
  ASSERT_EQ(laser.Code, 0) << laser.Err;
  EXPECT_GE(nlohmann::json::parse(laser.Out)["parts"].size(), 1u);
}

TEST(CliScissor, BadInputsExit3NamingTheFile)
{
  Scene scene;
  const std::string out = scene.Dir.File("parts");
  const std::string bad = cwtest::WriteText(scene.Dir.File("bad.json"),
    R"({"camera":{"position":[0,0,5],"focal_point":[0,0,0],"view_up":[0,1,0]},"size":[640,480],"points":[[1,2]]})");
  Result r = RunCutaway("scissor " + scene.Mesh + " --stroke " + bad + " -o " + out);
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("bad.json"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("\"radius\""), std::string::npos) << r.Err;
  EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1);

  cw::Stroke off = scene.View;
  off.Points = { { { 3, 3 } }, { { 20, 3 } } };
  const std::string offFile = scene.Dir.File("off.json");
  cw::WriteStroke(off, offFile);
  r = RunCutaway("scissor " + scene.Mesh + " --stroke " + offFile + " -o " + out);
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("off.json"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(out + "/part-0.vtp"));

  r =
    RunCutaway("scissor " + scene.Mesh + " --stroke " + scene.Dir.File("none.json") + " -o " + out);
  EXPECT_EQ(r.Code, 3);
}

TEST(CliScissor, UsageErrorsExit2)
{
  Scene scene;
  const std::string stroke = scene.Stroke("stroke.json", 0, 0, 0);
  EXPECT_EQ(RunCutaway("scissor " + scene.Mesh + " -o x").Code, 2);               // no --stroke
  EXPECT_EQ(RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke).Code, 2); // no -o
  Result r = RunCutaway("scissor " + scene.Mesh + " --stroke " + stroke + " --part nope -o x");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("nope"), std::string::npos);
  Result help = RunCutaway("scissor --help");
  EXPECT_EQ(help.Code, 0);
  EXPECT_NE(help.Out.find("--stroke"), std::string::npos);
}
