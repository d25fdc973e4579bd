// `cutaway render` styles end to end (issue 6): --style illustrative changes the picture,
// --labels adds labels, --targets desaturates every other part, bad values exit 2 naming them.
#include "cwCliRun.h"
#include "cwModelRenderer.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

namespace
{

using cwtest::RunCutaway;

std::string Sample()
{
  return std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
}

struct Stats
{
  int Width = 0, Height = 0;
  long Different = 0;    ///< pixels differing from the other image by more than 8 levels
  double Saturation = 0; ///< mean HSV saturation of non-background pixels
};

vtkSmartPointer<vtkImageData> Render(
  const cwtest::TempDir& dir, const std::string& name, const std::string& flags)
{
  const std::string png = dir.File(name + ".png");
  const auto r = RunCutaway("render " + Sample() + " --size 200x150 -o " + png + " " + flags);
  EXPECT_EQ(r.Code, 0) << flags << "\n" << r.Err;
  return r.Code == 0 ? cw::ReadPng(png) : nullptr;
}

Stats Compare(vtkImageData* a, vtkImageData* b)
{
  Stats s;
  int dims[3];
  a->GetDimensions(dims);
  s.Width = dims[0];
  s.Height = dims[1];
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  const int nc = pa->GetNumberOfComponents();
  long counted = 0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    int maxDiff = 0;
    double lo = 255, hi = 0;
    for (int c = 0; c < 3; ++c)
    {
      const double va = pa->GetValue(i * nc + c);
      maxDiff = std::max(maxDiff, static_cast<int>(std::abs(va - pb->GetValue(i * nc + c))));
      lo = std::min(lo, va);
      hi = std::max(hi, va);
    }
    s.Different += maxDiff > 8;
    if (hi > 0 && !(lo > 245))
    {
      s.Saturation += (hi - lo) / hi;
      ++counted;
    }
  }
  s.Saturation /= std::max(1L, counted);
  return s;
}

} // namespace

TEST(CliRender, IllustrativeLabelsAndTargetsChangeThePicture)
{
  cwtest::TempDir dir;
  auto plain = Render(dir, "plain", "");
  auto illustrative = Render(dir, "ill", "--style illustrative");
  auto labelled = Render(dir, "lab", "--style illustrative --labels Model_96_tibia");
  // --emphasis outline: the target keeps its own (white) colour, so the mean saturation
  // measures the context alone (the default would highlight the white tibia in a colour).
  auto targeted =
    Render(dir, "tgt", "--style illustrative --targets Model_96_tibia --emphasis outline");
  ASSERT_TRUE(plain && illustrative && labelled && targeted);

  const Stats ip = Compare(illustrative, plain);
  EXPECT_EQ(ip.Width, 200);
  EXPECT_EQ(ip.Height, 150);
  // Edge shadows, lines and depth cueing touch a good share of the model's pixels.
  EXPECT_GT(ip.Different, 200 * 150 / 50);
  // A label and its leader line: text pixels somewhere, the model itself may move (fit).
  EXPECT_GT(Compare(labelled, illustrative).Different, 50);
  // Emphasis desaturates every part but the femur: the mean saturation drops.
  const Stats ti = Compare(targeted, illustrative);
  EXPECT_GT(ti.Different, 200 * 150 / 50);
  EXPECT_LT(ti.Saturation, 0.85 * ip.Saturation);
}

TEST(CliRender, BadStyleLabelOrTargetExit2NamingIt)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("x.png");
  auto r = RunCutaway("render " + Sample() + " -o " + png + " --style cartoon");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("cartoon"), std::string::npos) << r.Err;
  r = RunCutaway("render " + Sample() + " -o " + png + " --style illustrative --labels no_such");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("no_such"), std::string::npos) << r.Err;
  r = RunCutaway("render " + Sample() + " -o " + png + " --style illustrative --targets no_such");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("no_such"), std::string::npos) << r.Err;
  r = RunCutaway("render " + Sample() + " -o " + png + " --targets Model_96_tibia");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("illustrative"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(png));
}
