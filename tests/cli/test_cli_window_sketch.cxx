// `cutaway rig --window PART:sketch=STROKE.json | PART:sketch4=A.json,B.json` end to end (issue
// 7, Li et al. 2007, section 5.1, Figure 11): a circle stroke drawn over a generated ball gives a
// freeform window on the ball's surface around the cap seen inside the circle, two strokes a
// four-sided window; a missing stroke file or a stroke that misses the part exits 3 naming the
// file and the part, and writes no rig.
#include "cwCliRun.h"
#include "cwRig.h"
#include "cwStroke.h"
#include "cwTestUtil.h"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{

using cwtest::RunCutaway;

/// A UV ball of radius 1 at the origin as an OBJ part named "ball".
void WriteBall(const std::string& path, int rings, int segments)
{
  std::ofstream f(path);
  f << "o ball\n";
  f << "v 0 0 1\n";
  for (int i = 1; i < rings; ++i)
  {
    const double p = M_PI * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      f << "v " << std::sin(p) * std::cos(a) << " " << std::sin(p) * std::sin(a) << " "
        << std::cos(p) << "\n";
    }
  }
  f << "v 0 0 -1\n";
  const int bottom = 2 + (rings - 1) * segments; // 1-based
  auto id = [&](int i, int j) { return 2 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    f << "f 1 " << id(1, j) << " " << id(1, j + 1) << "\n";
    f << "f " << bottom << " " << id(rings - 1, j + 1) << " " << id(rings - 1, j) << "\n";
    for (int i = 1; i + 1 < rings; ++i)
    {
      f << "f " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << "\n";
      f << "f " << id(i, j) << " " << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
    }
  }
}

cw::Stroke Drawn(std::vector<std::array<double, 2>> points)
{
  cw::Stroke s;
  s.Camera.Position = { { 0, 0, 5 } };
  s.Camera.FocalPoint = { { 0, 0, 0 } };
  s.Camera.ViewUp = { { 0, 1, 0 } };
  s.Camera.ViewAngle = 30;
  s.Width = s.Height = 400;
  s.Points = std::move(points);
  s.Radius = 6;
  return s;
}

std::vector<std::array<double, 2>> Circle(double cx, double cy, double r)
{
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k <= 120; ++k)
  {
    points.push_back(
      { { cx + r * std::cos(2 * M_PI * k / 120), cy + r * std::sin(2 * M_PI * k / 120) } });
  }
  return points;
}

TEST(CliWindowSketch, SketchedWindowsLandOnThePart)
{
  cwtest::TempDir dir;
  const std::string ball = dir.File("ball.obj"), rigFile = dir.File("rig.json");
  WriteBall(ball, 24, 48);
  const std::string circle = dir.File("circle.json");
  cw::WriteStroke(Drawn(Circle(200, 200, 60)), circle);

  auto r = RunCutaway("rig " + ball + " -o " + rigFile + " --window ball:sketch=" + circle);
  ASSERT_EQ(r.Code, 0) << r.Err;
  cw::Rig rig = cw::ReadRig(rigFile);
  ASSERT_EQ(rig.Parts.size(), 1u);
  ASSERT_TRUE(rig.Parts[0].HasWindow);
  EXPECT_EQ(rig.Parts[0].Type, cw::PartType::Shell);
  EXPECT_FALSE(rig.Parts[0].Window.Curve.FourSided);
  ASSERT_GE(rig.Parts[0].Window.Curve.Points.size(), 50u);
  // The cap seen inside the circle: cos(theta) = 0.9454 for a 60-pixel circle from distance 5
  // (test_window_sketch.cxx derives it); on the ball to its chord error.
  for (const auto& p : rig.Parts[0].Window.Curve.Points)
  {
    EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 5e-3);
    EXPECT_NEAR(p[2], 0.9454, 5e-3);
  }
  EXPECT_GT(rig.Parts[0].Window.Direction[2], 0);

  // Four-sided: two strokes across the ball.
  std::vector<std::array<double, 2>> top, bottom;
  for (int x = 140; x <= 260; x += 5)
  {
    top.push_back({ { double(x), 170.0 } });
    bottom.push_back({ { double(x), 230.0 } });
  }
  const std::string a = dir.File("a.json"), b = dir.File("b.json");
  cw::WriteStroke(Drawn(top), a);
  cw::WriteStroke(Drawn(bottom), b);
  r = RunCutaway("rig " + ball + " -o " + rigFile + " --window ball:sketch4=" + a + "," + b);
  ASSERT_EQ(r.Code, 0) << r.Err;
  rig = cw::ReadRig(rigFile);
  ASSERT_TRUE(rig.Parts[0].HasWindow);
  ASSERT_TRUE(rig.Parts[0].Window.Curve.FourSided);
  const auto& c = rig.Parts[0].Window.Curve.Corners;
  EXPECT_TRUE(c[0] >= 0 && c[0] < c[1] && c[1] < c[2] && c[2] < c[3]);
  EXPECT_EQ(rig.Parts[0].Window.Curve.Points[c[0]][1] > 0,
    true); // the first stroke is the upper one (y up in the view)
}

TEST(CliWindowSketch, BadStrokesExit3NamingFileAndPart)
{
  cwtest::TempDir dir;
  const std::string ball = dir.File("ball.obj"), rigFile = dir.File("rig.json");
  WriteBall(ball, 12, 24);
  const std::string missing = dir.File("missing.json");
  auto r = RunCutaway("rig " + ball + " -o " + rigFile + " --window ball:sketch=" + missing);
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(r.Err.find("missing.json"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("'ball'"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(rigFile));

  const std::string off = dir.File("off.json");
  cw::WriteStroke(Drawn(Circle(40, 40, 20)), off);
  r = RunCutaway("rig " + ball + " -o " + rigFile + " --window ball:sketch=" + off);
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(r.Err.find("off.json"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("'ball'"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("misses the part"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(rigFile));

  r = RunCutaway("rig " + ball + " -o " + rigFile + " --window ball:sketch4=" + off);
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_NE(r.Err.find("sketch4= two"), std::string::npos) << r.Err;
}

} // namespace
