// Clean lines on scanned data (issue 18) on the real knee atlas (../shared/data, 47 parts from
// 3D Slicer's model maker, 2.1M triangles): uncut, illustrative, 512x512, default camera, the
// share of thin dark strokes farther than 2 px from any part boundary (cwDarkLines.h), with the
// feature scale off (the lines before issue 18) and on; the plain picture for reference.
#include "cwDarkLines.h"
#include "cwDisplay.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwTestUtil.h"

#include <chrono>
#include <filesystem>

TEST(CleanLinesShared, KneeAtlasDrawsNoDashes)
{
  CW_REQUIRE_SHARED(path, "knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml");
  auto model = cw::ReadModel(path);
  const std::string out = std::string(CUTAWAY_BINARY_DIR) + "/test-output/clean-lines";
  std::filesystem::create_directories(out);
  cw::RenderOptions o;
  o.Width = 512;
  o.Height = 512;
  const cw::PartIdImage ids = cw::RenderPartIds(model, o);
  const auto t0 = std::chrono::steady_clock::now();
  const double scale = cw::ModelFeatureScale(model);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("knee atlas: feature scale %.3f model units (%.0f ms)\n", scale, ms);
  EXPECT_GT(scale, 0.5) << "the atlas's slices are about 0.8 apart";
  EXPECT_LT(scale, 1.2);
  auto plain = cw::RenderModel(model, o);
  const cwtest::DarkLineMeasure p = cwtest::MeasureDarkLines(plain, ids);
  cw::IllustrationStyle before = cw::IllustrativeStyle();
  before.FeatureScale.Enabled = false;
  auto old = cw::RenderIllustration(model, o, before);
  const cwtest::DarkLineMeasure b = cwtest::MeasureDarkLines(old, ids);
  auto now = cw::RenderIllustration(model, o, cw::IllustrativeStyle());
  const cwtest::DarkLineMeasure a = cwtest::MeasureDarkLines(now, ids);
  cw::WritePng(plain, out + "/knee-atlas-plain.png");
  cw::WritePng(old, out + "/knee-atlas-unscaled.png");
  cw::WritePng(now, out + "/knee-atlas.png");
  cw::WritePng(cwtest::MarkDarkLines(old, ids, b), out + "/knee-atlas-unscaled-strokes.png");
  cw::WritePng(cwtest::MarkDarkLines(now, ids, a), out + "/knee-atlas-strokes.png");
  std::printf("knee atlas, strokes > 2 px from part boundaries: plain %.3f %%, illustrative "
              "without feature scale %.3f %%, with %.3f %%\n",
    100 * p.InteriorShare(), 100 * b.InteriorShare(), 100 * a.InteriorShare());
  EXPECT_LT(a.InteriorShare(), 0.5 * b.InteriorShare());
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_clean_lines_shared: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
