// The evaluation plots (cwChartPlot.h, vtkChartXY): the curves land where their data say, in
// their colours; axis titles, tick labels and the legend are drawn; the same input gives the
// same picture; malformed curves are refused with the curve named.
#include "cwChartPlot.h"
#include "cwDisplay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace
{

struct Pixels
{
  int Count = 0;
  double MeanRow = 0.0, MeanColumn = 0.0;
  int MinRow = 1 << 30, MaxRow = -1;
};

// Pixels within 40 (per channel) of colour, in rows [row0, row1) and columns [col0, col1).
Pixels Find(vtkImageData* image, const std::array<unsigned char, 3>& colour, int row0 = 0,
  int row1 = 1 << 30, int col0 = 0, int col1 = 1 << 30)
{
  int dims[3];
  image->GetDimensions(dims);
  Pixels p;
  for (int y = std::max(0, row0); y < std::min(dims[1], row1); ++y)
  {
    for (int x = std::max(0, col0); x < std::min(dims[0], col1); ++x)
    {
      const auto* v = static_cast<const unsigned char*>(image->GetScalarPointer(x, y, 0));
      if (std::abs(v[0] - colour[0]) < 40 && std::abs(v[1] - colour[1]) < 40 &&
        std::abs(v[2] - colour[2]) < 40)
      {
        ++p.Count;
        p.MeanRow += y;
        p.MeanColumn += x;
        p.MinRow = std::min(p.MinRow, y);
        p.MaxRow = std::max(p.MaxRow, y);
      }
    }
  }
  if (p.Count > 0)
  {
    p.MeanRow /= p.Count;
    p.MeanColumn /= p.Count;
  }
  return p;
}

const std::array<unsigned char, 3> Red{ { 220, 30, 30 } }, Blue{ { 30, 60, 220 } },
  Black{ { 0, 0, 0 } };

cw::PlotCurve Flat(const std::string& name, const std::array<unsigned char, 3>& colour, double y)
{
  return { name, colour, { 0.0, 0.5, 1.0 }, { y, y, y } };
}

} // namespace

TEST(ChartPlot, CurvesLandWhereTheirDataSay)
{
  const int w = 640, h = 480;
  cw::PlotAxes axes;
  axes.LegendAtBottom = true; // keep the top of the plot free of legend
  const auto image =
    cw::RenderCurvePlot({ Flat("high", Red, 0.8), Flat("low", Blue, 0.2) }, axes, w, h);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], w);
  ASSERT_EQ(dims[1], h);
  ASSERT_EQ(image->GetNumberOfScalarComponents(), 3);
  // Each flat curve is a horizontal band: the red one well above the blue one (row 0 is the
  // bottom), 0.6 of the plot's height apart, and the plot takes most of the picture.
  const Pixels red = Find(image, Red, static_cast<int>(0.5 * h));
  const Pixels blue = Find(image, Blue, 0, static_cast<int>(0.5 * h), 0, static_cast<int>(0.6 * w));
  ASSERT_GT(red.Count, w / 2) << "the red curve spans the plot";
  ASSERT_GT(blue.Count, w / 4);
  EXPECT_LT(red.MaxRow - red.MinRow, 8) << "a flat curve is a thin band";
  const double apart = red.MeanRow - blue.MeanRow;
  EXPECT_GT(apart, 0.6 * 0.6 * h);
  EXPECT_LT(apart, 0.6 * h);
}

TEST(ChartPlot, TitlesTicksAndLegendAreDrawn)
{
  const int w = 640, h = 480;
  const auto withLegend = cw::RenderCurvePlot({ Flat("SSD", Red, 0.2) }, cw::PlotAxes{}, w, h);
  // Text below the plot (tick labels, the x title) and left of it (the y title): dark pixels.
  EXPECT_GT(Find(withLegend, Black, 0, h / 10).Count, 50) << "x title and tick labels";
  EXPECT_GT(Find(withLegend, Black, 0, h, 0, w / 12).Count, 30) << "y title";
  // The legend (top right by default) shows the curve's colour far above its band at 0.2.
  EXPECT_GT(Find(withLegend, Red, static_cast<int>(0.75 * h), h, w / 2).Count, 10)
    << "the legend's sample of the curve";
  cw::PlotAxes bottom;
  bottom.LegendAtBottom = true;
  const auto legendBelow = cw::RenderCurvePlot({ Flat("SSD", Red, 0.2) }, bottom, w, h);
  EXPECT_EQ(Find(legendBelow, Red, static_cast<int>(0.75 * h), h, w / 2).Count, 0)
    << "--legend at the bottom leaves the top free";
}

TEST(ChartPlot, SameInputSamePicture)
{
  const std::vector<cw::PlotCurve> curves = { { "rise", Red, { 0.0, 0.3, 1.0 },
    { 0.0, 0.7, 1.0 } } };
  const auto a = cw::RenderCurvePlot(curves, cw::PlotAxes{}, 320, 240);
  const auto b = cw::RenderCurvePlot(curves, cw::PlotAxes{}, 320, 240);
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  EXPECT_TRUE(std::equal(pa, pa + 320 * 240 * 3, pb));
}

TEST(ChartPlot, MalformedCurvesAreRefusedNamingThem)
{
  try
  {
    cw::RenderCurvePlot({ { "broken", Red, { 0.0, 1.0 }, { 0.5 } } }, cw::PlotAxes{}, 320, 240);
    FAIL() << "no error";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find("broken"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
    cw::RenderCurvePlot({ { "far", Red, { 0.0, 1.5 }, { 0.0, 1.0 } } }, cw::PlotAxes{}, 320, 240),
    std::runtime_error);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_chart_plot: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
