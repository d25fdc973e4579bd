// Clean lines on scanned data (issue 18, item 4): the marching-cubes surface of a voxelized
// ball is a real staircase, as a segmentation-derived atlas part is. In the illustrative style
// its stair-step ridges must draw no strokes (thin dark strokes farther than 2 px from the
// silhouette cover at most 0.1 % of its pixels) while its silhouette is still drawn; the
// feature scale the pass uses is the one cw::ComputeFeatureScale derives from the mesh.
// Also: FXAA (Antialias) softens stair-step edge pixels and is deterministic.
#include "cwDarkLines.h"
#include "cwDisplay.h"
#include "cwIllustrationMath.h"
#include "cwIllustrationRenderer.h"
#include "cwModelRenderer.h"
#include "cwSmoothModel.h"

#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace
{

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/clean-lines";

/// A ball of radius r voxels (centre off the grid, so the staircase is not symmetric),
/// voxelized (1 inside, 0 outside) and contoured at 0.5 by marching cubes: every vertex sits
/// half-way along a voxel edge, the surface is the voxels' stair steps cut at 45 degrees.
vtkSmartPointer<vtkPolyData> VoxelBall(double r)
{
  const int n = static_cast<int>(2 * r) + 6;
  const double c[3] = { 0.5 * n - 0.3, 0.5 * n + 0.2, 0.5 * n - 0.1 };
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  image->SetSpacing(1, 1, 1);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetName("inside");
  v->SetNumberOfTuples(vtkIdType(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double d2 =
          (i - c[0]) * (i - c[0]) + (j - c[1]) * (j - c[1]) + (k - c[2]) * (k - c[2]);
        v->SetValue((vtkIdType(k) * n + j) * n + i, d2 <= r * r ? 1 : 0);
      }
    }
  }
  image->GetPointData()->SetScalars(v);
  vtkNew<vtkMarchingCubes> mc;
  mc->SetInputData(image);
  mc->SetValue(0, 0.5);
  mc->ComputeNormalsOff();
  mc->ComputeScalarsOff();
  mc->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(mc->GetOutput());
  return out;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> BallModel(double r)
{
  std::vector<cw::RawPart> parts(1);
  parts[0].Name = "ball";
  parts[0].Mesh = VoxelBall(r);
  parts[0].HasColor = true;
  parts[0].Color = { 0.85, 0.75, 0.6 }; // a light tissue tone, as atlases have
  return cw::BuildModel(parts);
}

cw::RenderOptions BallOptions(vtkPartitionedDataSetCollection* model)
{
  cw::RenderOptions o;
  o.Width = 320;
  o.Height = 320;
  o.Camera = cw::DefaultCamera(model);
  o.Azimuth = 20;
  o.Elevation = 15;
  return o;
}

} // namespace

TEST(CleanLines, MarchingCubesBallDrawsNoStairStepStrokes)
{
  std::filesystem::create_directories(OutputDir);
  // A ball 100 voxels across (its feature scale is 1 voxel: below 1 % of its size), a voxel
  // ~ 2 px (320 x 320) and ~ 4 px (zoomed in, 480 x 480, the silhouette still in the picture).
  for (double zoom : { 1.0, 1.6 })
  {
    const double r = 50;
    auto model = BallModel(r);
    cw::RenderOptions o = BallOptions(model);
    o.Camera->ViewAngle /= zoom;
    o.Width = o.Height = zoom > 1 ? 480 : 320;
    auto image = cw::RenderIllustration(model, o, cw::IllustrativeStyle());
    const cw::PartIdImage ids = cw::RenderPartIds(model, o);
    // The reference: the same picture without lines and shadows (shading and fading kept).
    cw::IllustrationStyle unlined = cw::IllustrativeStyle();
    unlined.DepthCue.Lines = false;
    unlined.EdgeShadows.Enabled = false;
    auto shading = cw::RenderIllustration(model, o, unlined);
    const cwtest::DarkLineMeasure m = cwtest::MeasureDarkLines(image, ids, shading);
    // The lines before issue 18 (no feature scale): the measure must see the stair steps.
    cw::IllustrationStyle unscaled = cw::IllustrativeStyle();
    unscaled.FeatureScale.Enabled = false;
    auto old = cw::RenderIllustration(model, o, unscaled);
    const cwtest::DarkLineMeasure b = cwtest::MeasureDarkLines(old, ids, shading);
    const std::string tag = zoom > 1 ? "ball-zoomed" : "ball";
    cw::WritePng(image, OutputDir + "/" + tag + ".png");
    cw::WritePng(cwtest::MarkDarkLines(image, ids, m), OutputDir + "/" + tag + "-strokes.png");
    cw::WritePng(
      cwtest::MarkDarkLines(old, ids, b), OutputDir + "/" + tag + "-unscaled-strokes.png");
    const double scale = cw::ModelFeatureScale(model);
    std::printf("%s: feature scale %.3f voxels; %ld model pixels; interior strokes %.3f %% "
                "(without the feature scale %.3f %%); silhouette drawn %.1f %%\n",
      tag.c_str(), scale, m.ModelPixels, 100 * m.InteriorShare(), 100 * b.InteriorShare(),
      100 * m.SilhouetteDrawn());
    EXPECT_NEAR(scale, 1.0, 0.05) << "marching cubes on a unit grid: the voxel";
    ASSERT_GT(m.ModelPixels, 20000) << tag;
    ASSERT_GT(m.Silhouette, 500) << tag << ": the silhouette must be in the picture";
    EXPECT_GT(b.InteriorShare(), 0.05) << tag << ": the measure does not see the stair steps";
    EXPECT_LE(m.InteriorShare(), 0.001) << tag << ": stair-step ridges draw strokes";
    EXPECT_GE(m.SilhouetteDrawn(), 0.9) << tag << ": the silhouette is not drawn";
  }
}

TEST(CleanLines, SmoothedBallShadesWithoutBands)
{
  // The raw staircase's narrow facets shade as dark bands in any style (the effects draw no
  // strokes, but the picture still has them); --smooth (cw::SmoothModel) removes them.
  auto model = BallModel(50);
  const cw::RenderOptions o = BallOptions(model);
  const cw::PartIdImage ids = cw::RenderPartIds(model, o);
  auto raw = cw::RenderIllustration(model, o, cw::IllustrativeStyle());
  const double before = cwtest::MeasureDarkLines(raw, ids).InteriorShare();
  const cw::SmoothReport report = cw::SmoothModel(model);
  ASSERT_EQ(report.Smoothed, 1);
  auto smooth = cw::RenderIllustration(model, o, cw::IllustrativeStyle());
  const cw::PartIdImage smoothIds = cw::RenderPartIds(model, o); // its outline moved a little
  const cwtest::DarkLineMeasure after = cwtest::MeasureDarkLines(smooth, smoothIds);
  cw::WritePng(smooth, OutputDir + "/ball-smoothed.png");
  std::printf("thin dark pixels (shading included) > 2 px from the silhouette: %.3f %% raw, "
              "%.3f %% smoothed\n",
    100 * before, 100 * after.InteriorShare());
  EXPECT_GT(before, 0.01);
  EXPECT_LE(after.InteriorShare(), 0.001);
  cw::IllustrationStyle unlined = cw::IllustrativeStyle();
  unlined.DepthCue.Lines = false;
  unlined.EdgeShadows.Enabled = false;
  const cwtest::DarkLineMeasure lines =
    cwtest::MeasureDarkLines(smooth, smoothIds, cw::RenderIllustration(model, o, unlined));
  EXPECT_GE(lines.SilhouetteDrawn(), 0.9) << "the silhouette is not drawn";
}

namespace
{
/// Neighbouring pixel pairs (right and up) whose luminance differs by more than 96 of 255: the
/// hard steps of an aliased edge, which anti-aliasing spreads over intermediate shades.
long HardEdgePairs(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  const int nc = image->GetNumberOfScalarComponents();
  const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
  auto lum = [&](int x, int y)
  {
    const unsigned char* p = px + (size_t(y) * d[0] + x) * nc;
    return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  };
  long n = 0;
  for (int y = 0; y + 1 < d[1]; ++y)
  {
    for (int x = 0; x + 1 < d[0]; ++x)
    {
      n += std::abs(lum(x, y) - lum(x + 1, y)) > 96 ? 1 : 0;
      n += std::abs(lum(x, y) - lum(x, y + 1)) > 96 ? 1 : 0;
    }
  }
  return n;
}

bool SamePixels(vtkImageData* a, vtkImageData* b)
{
  const long n = a->GetNumberOfPoints() * a->GetNumberOfScalarComponents();
  return n == b->GetNumberOfPoints() * b->GetNumberOfScalarComponents() &&
    std::equal(static_cast<const unsigned char*>(a->GetScalarPointer()),
      static_cast<const unsigned char*>(a->GetScalarPointer()) + n,
      static_cast<const unsigned char*>(b->GetScalarPointer()));
}
} // namespace

TEST(CleanLines, AntialiasingSoftensHardEdgesDeterministically)
{
  std::filesystem::create_directories(OutputDir);
  auto model = BallModel(30);
  cw::RenderOptions o = BallOptions(model);
  for (int illustrative = 0; illustrative < 2; ++illustrative)
  {
    cw::IllustrationStyle style = illustrative ? cw::IllustrativeStyle() : cw::PlainStyle();
    const std::string tag = illustrative ? "illustrative" : "plain";
    auto aliased = cw::RenderIllustration(model, o, style);
    style.Antialias = true;
    auto smooth = cw::RenderIllustration(model, o, style);
    auto again = cw::RenderIllustration(model, o, style);
    cw::RenderOptions viaOptions = o;
    viaOptions.Antialias = true;
    style.Antialias = false;
    auto optioned = cw::RenderIllustration(model, viaOptions, style);
    cw::WritePng(aliased, OutputDir + "/aa-" + tag + "-off.png");
    cw::WritePng(smooth, OutputDir + "/aa-" + tag + "-on.png");
    const long before = HardEdgePairs(aliased), after = HardEdgePairs(smooth);
    std::printf("%s: hard edge pairs %ld without FXAA, %ld with\n", tag.c_str(), before, after);
    EXPECT_GT(before, 300) << tag << ": no hard edges to soften";
    EXPECT_LT(after, 0.8 * before) << tag << ": FXAA left the edges hard";
    EXPECT_TRUE(SamePixels(smooth, again)) << tag << ": two renders differ";
    EXPECT_TRUE(SamePixels(smooth, optioned)) << tag << ": RenderOptions::Antialias differs";
    EXPECT_FALSE(SamePixels(smooth, aliased));
  }
  // Off by default: the image baselines are the aliased pictures.
  EXPECT_FALSE(cw::IllustrativeStyle().Antialias);
  EXPECT_FALSE(cw::RenderOptions().Antialias);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_clean_lines: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
