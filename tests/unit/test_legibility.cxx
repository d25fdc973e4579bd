// The arithmetic of legible cutaways (issue 18, widgets/render/cwLegibility.h): CIE L*a*b*
// against published values, the emphasis colour choice (a grey target among greys gets a
// colour far from them; a saturated one apart from the context keeps its own), the contrast
// and extent measure on pictures with known answers, the framing rule and the callout.
#include "cwLegibility.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

/// A w x h RGB picture of one colour and its ID image of -1.
struct Picture
{
  int W, H;
  std::vector<unsigned char> Rgb;
  cw::PartIdImage Ids;
  Picture(int w, int h, const cw::Rgb& c)
    : W(w)
    , H(h)
    , Rgb(size_t(w) * h * 3)
  {
    Ids.Width = w;
    Ids.Height = h;
    Ids.Ids.assign(size_t(w) * h, -1);
    Fill(0, 0, w, h, c, -1);
  }
  void Fill(int x0, int y0, int x1, int y1, const cw::Rgb& c, int id)
  {
    for (int y = y0; y < y1; ++y)
    {
      for (int x = x0; x < x1; ++x)
      {
        const size_t k = size_t(y) * W + x;
        for (int ch = 0; ch < 3; ++ch)
        {
          Rgb[k * 3 + ch] = static_cast<unsigned char>(std::lround(255 * c[ch]));
        }
        Ids.Ids[k] = id;
      }
    }
  }
};

cw::Rgb Quantized(const cw::Rgb& c)
{
  return { std::lround(255 * c[0]) / 255.0, std::lround(255 * c[1]) / 255.0,
    std::lround(255 * c[2]) / 255.0 };
}

} // namespace

TEST(Legibility, LabMatchesPublishedValues)
{
  // sRGB primaries and white in CIE L*a*b* (D65), e.g. Lindbloom's calculator.
  cw::Lab white = cw::RgbToLab({ 1, 1, 1 });
  EXPECT_NEAR(white.L, 100.0, 0.01);
  EXPECT_NEAR(white.A, 0.0, 0.01);
  EXPECT_NEAR(white.B, 0.0, 0.01);
  cw::Lab red = cw::RgbToLab({ 1, 0, 0 });
  EXPECT_NEAR(red.L, 53.24, 0.05);
  EXPECT_NEAR(red.A, 80.09, 0.1);
  EXPECT_NEAR(red.B, 67.20, 0.1);
  cw::Lab blue = cw::RgbToLab({ 0, 0, 1 });
  EXPECT_NEAR(blue.L, 32.30, 0.05);
  EXPECT_NEAR(blue.A, 79.19, 0.1);
  EXPECT_NEAR(blue.B, -107.86, 0.1);
  EXPECT_NEAR(cw::RgbToLab({ 0.5, 0.5, 0.5 }).L, 53.39, 0.05);
  EXPECT_NEAR(cw::Chroma(cw::RgbToLab({ 0.5, 0.5, 0.5 })), 0.0, 0.01);
  EXPECT_NEAR(cw::DeltaE76(cw::Rgb{ 0, 0, 0 }, cw::Rgb{ 1, 1, 1 }), 100.0, 0.01);
  EXPECT_DOUBLE_EQ(cw::DeltaE76(cw::Rgb{ 0.2, 0.5, 0.1 }, cw::Rgb{ 0.9, 0.1, 0.3 }),
    cw::DeltaE76(cw::Rgb{ 0.9, 0.1, 0.3 }, cw::Rgb{ 0.2, 0.5, 0.1 }));
}

TEST(Legibility, GreyTargetAmongGreysGetsAFarColour)
{
  const cw::Rgb paper = { 0.97, 0.95, 0.91 };
  std::vector<cw::Rgb> context;
  for (double g : { 0.55, 0.65, 0.75, 0.85 })
  {
    context.push_back(cw::DeemphasiseColor({ g, g, g }, 0.85, 0.45, paper));
  }
  const cw::Rgb grey = { 0.7, 0.7, 0.7 };
  const std::vector<cw::Rgb> chosen = cw::ChooseTargetColors({ grey }, context);
  ASSERT_EQ(chosen.size(), 1u);
  EXPECT_NE(chosen[0], grey);
  for (const cw::Rgb& c : context)
  {
    EXPECT_GE(cw::DeltaE76(chosen[0], c), 45.0);
  }
  // Two grey targets get two different colours, apart from each other too.
  const std::vector<cw::Rgb> two = cw::ChooseTargetColors({ grey, grey }, context);
  EXPECT_GE(cw::DeltaE76(two[0], two[1]), 30.0);
}

TEST(Legibility, SaturatedTargetApartFromTheContextKeepsItsColour)
{
  const cw::Rgb paper = { 0.97, 0.95, 0.91 };
  const std::vector<cw::Rgb> context = { cw::DeemphasiseColor(
    { 0.8, 0.8, 0.7 }, 0.85, 0.45, paper) };
  const cw::Rgb red = { 0.8, 0.1, 0.1 };
  EXPECT_EQ(cw::ChooseTargetColors({ red }, context)[0], red);
  // The same red among red context (not de-emphasised enough to differ) is replaced.
  const std::vector<cw::Rgb> reds = { { 0.82, 0.12, 0.1 } };
  const cw::Rgb replaced = cw::ChooseTargetColors({ red }, reds)[0];
  EXPECT_NE(replaced, red);
  EXPECT_GE(cw::DeltaE76(replaced, reds[0]), 45.0);
}

TEST(Legibility, ContrastAndExtentOfAKnownPicture)
{
  const cw::Rgb background = { 1, 1, 1 }, context = { 0.9, 0.9, 0.85 }, target = { 0.85, 0.2, 0.1 };
  Picture p(200, 100, background);
  p.Fill(20, 10, 180, 90, context, 0); // a context part
  p.Fill(90, 40, 110, 60, target, 1);  // a 20 x 20 target inside it
  const auto m = cw::MeasureTargetLegibility(p.Rgb.data(), 3, p.Ids, { 1 }, 12.0);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].Pixels, 400);
  EXPECT_NEAR(m[0].Contrast, cw::DeltaE76(Quantized(target), Quantized(context)), 1e-9);
  // The larger side over the picture's side: 20 / 100 (height) beats 20 / 200 (width).
  EXPECT_NEAR(m[0].Extent, 0.2, 1e-12);
  // The ring: pixels within 12 of the square, outside it: (20 + 24)^2 minus the corners'
  // outside the Euclidean radius, minus the square itself.
  long expected = 0;
  for (int y = 0; y < 100; ++y)
  {
    for (int x = 0; x < 200; ++x)
    {
      const double dx = std::max({ 90 - x, x - 109, 0 }), dy = std::max({ 40 - y, y - 59, 0 });
      const double d2 = dx * dx + dy * dy;
      expected += d2 > 0 && d2 <= 144;
    }
  }
  EXPECT_EQ(m[0].RingPixels, expected);
  // Background pixels are not in the ring: a target at the context's edge sees only context.
  Picture q(100, 100, background);
  q.Fill(0, 0, 50, 100, context, 0);
  q.Fill(45, 45, 50, 55, target, 1);
  const auto edge = cw::MeasureTargetLegibility(q.Rgb.data(), 3, q.Ids, { 1 }, 12.0);
  EXPECT_NEAR(edge[0].Contrast, cw::DeltaE76(Quantized(target), Quantized(context)), 1e-9);
  // A hidden target: nothing measured.
  const auto hidden = cw::MeasureTargetLegibility(q.Rgb.data(), 3, q.Ids, { 7 }, 12.0);
  EXPECT_EQ(hidden[0].Pixels, 0);
  EXPECT_EQ(hidden[0].Extent, 0.0);
  cw::PartIdImage wrong = q.Ids;
  wrong.Ids.pop_back();
  EXPECT_THROW(cw::MeasureTargetLegibility(q.Rgb.data(), 3, wrong, { 1 }), std::invalid_argument);
}

TEST(Legibility, FramingMakesASmallTargetAFifthOfThePicture)
{
  const int w = 512, h = 512;
  // A 12-pixel target near the upper right, a cut region around it, the model much larger.
  const cw::ScreenRect target{ 350, 380, 362, 392 };
  const cw::ScreenRect cut{ 300, 330, 420, 450 };
  const cw::Framing f = cw::FrameTargets(target, cut, w, h);
  ASSERT_TRUE(f.Changed());
  // Where the target lands: q -> w/2 + zoom (q - centre).
  auto mapX = [&](double x) { return 0.5 * w + f.Zoom * (x - f.CenterX); };
  auto mapY = [&](double y) { return 0.5 * h + f.Zoom * (y - f.CenterY); };
  const double extent =
    std::max((mapX(target.X1) - mapX(target.X0)) / w, (mapY(target.Y1) - mapY(target.Y0)) / h);
  EXPECT_GE(extent, 0.2);
  EXPECT_LE(extent, 0.4 + 1e-9);
  // The target stays inside the picture, with the margin.
  EXPECT_GE(mapX(target.X0), 0.06 * w - 1e-6);
  EXPECT_LE(mapX(target.X1), 0.94 * w + 1e-6);
  EXPECT_GE(mapY(target.Y0), 0.06 * h - 1e-6);
  EXPECT_LE(mapY(target.Y1), 0.94 * h + 1e-6);
  // The target first: a fifth of the picture puts most of this cut region out of frame, so
  // the minimum is what it gets.
  EXPECT_NEAR(extent, 0.25, 1e-9);
  // A cut region that fits with the target at a fifth or more: both in frame, the cut region
  // as large as the margin allows.
  const cw::ScreenRect t2{ 200, 200, 260, 260 }, c2{ 120, 120, 330, 330 };
  const cw::Framing both = cw::FrameTargets(t2, c2, w, h);
  EXPECT_NEAR(both.Zoom, 0.88 * 512 / 210, 1e-9);
  EXPECT_NEAR(0.5 * w + both.Zoom * (c2.X0 - both.CenterX), 0.06 * w, 1e-6);
  EXPECT_NEAR(0.5 * w + both.Zoom * (c2.X1 - both.CenterX), 0.94 * w, 1e-6);
  EXPECT_GE(both.Zoom * 60 / w, 0.25);
  // A target already past MaximumTargetExtent is left as it is (never zoomed out).
  const cw::Framing big = cw::FrameTargets({ 100, 100, 320, 320 }, {}, w, h);
  EXPECT_FALSE(big.Changed());
  // A cut region too large to keep with a fifth-sized target: the target is still a fifth,
  // the picture centred towards the cut region as far as the target stays in frame.
  const cw::ScreenRect wide{ 0, 0, 512, 512 };
  const cw::Framing g = cw::FrameTargets(target, wide, w, h);
  const double e2 = g.Zoom * 12.0 / w;
  EXPECT_NEAR(e2, 0.25, 1e-9);
  EXPECT_GE(0.5 * w + g.Zoom * (target.X0 - g.CenterX), 0.06 * w - 1e-6);
  EXPECT_LE(0.5 * w + g.Zoom * (target.X1 - g.CenterX), 0.94 * w + 1e-6);
}

TEST(Legibility, CalloutGoesToAFreeCornerAwayFromTheSpot)
{
  Picture p(400, 300, { 1, 1, 1 });
  p.Fill(0, 0, 200, 150, { 0.8, 0.8, 0.8 }, 0); // the model fills the lower left quarter
  p.Fill(60, 50, 64, 54, { 0.8, 0.2, 0.1 }, 1); // a 4-pixel target in it
  const cw::CalloutPlacement c = cw::PlaceCallout(p.Ids, { 60, 50, 64, 54 }, 0.2);
  ASSERT_TRUE(c.Placed);
  EXPECT_NEAR(c.Radius, 60.0, 1e-9);
  // The upper right corner: no model there, and the farthest from the spot.
  EXPECT_GT(c.CenterX, 200);
  EXPECT_GT(c.CenterY, 150);
  EXPECT_NEAR(c.SpotX, 62, 1e-9);
  // Drawn: the inset's colour inside the disc, ink on its ring and along the leader.
  std::vector<unsigned char> inset(size_t(120) * 120 * 3, 0);
  for (size_t k = 0; k < inset.size(); k += 3)
  {
    inset[k + 2] = 255; // blue
  }
  cw::DrawCallout(p.Rgb.data(), 400, 300, 3, inset.data(), 120, 3, c, { 0, 0, 0 });
  const size_t centre = (size_t(c.CenterY) * 400 + size_t(c.CenterX)) * 3;
  EXPECT_EQ(p.Rgb[centre + 2], 255);
  EXPECT_EQ(p.Rgb[centre + 0], 0);
  const double mx = 0.5 * (c.SpotX + c.CenterX), my = 0.5 * (c.SpotY + c.CenterY);
  const size_t mid = (size_t(my) * 400 + size_t(mx)) * 3;
  EXPECT_LT(p.Rgb[mid], 100); // on the leader
  // No corner free of the target's circle: a target filling the picture gets none.
  EXPECT_FALSE(cw::PlaceCallout(p.Ids, { 0, 0, 400, 300 }, 0.2).Placed);
}

TEST(Legibility, OutlineSurroundsTheTargetOnly)
{
  Picture p(60, 60, { 1, 1, 1 });
  p.Fill(20, 20, 40, 40, { 0.8, 0.2, 0.1 }, 3);
  const std::vector<unsigned char> before = p.Rgb;
  const long drawn = cw::DrawOutline(p.Rgb.data(), 3, p.Ids, { 3 }, { 0, 0, 0 }, 2.0);
  EXPECT_GT(drawn, 4 * 20 * 2);
  for (int y = 0; y < 60; ++y)
  {
    for (int x = 0; x < 60; ++x)
    {
      const size_t k = (size_t(y) * 60 + x) * 3;
      const double dx = std::max({ 20 - x, x - 39, 0 }), dy = std::max({ 20 - y, y - 39, 0 });
      const double d = std::hypot(dx, dy);
      if (d == 0 || d > 3.0)
      {
        EXPECT_EQ(p.Rgb[k], before[k]) << x << "," << y; // the target and the far pixels
      }
      else if (d <= 2.0)
      {
        EXPECT_EQ(p.Rgb[k], 0) << x << "," << y; // full ink within the width
      }
    }
  }
}

TEST(Legibility, ParseColor)
{
  cw::Rgb c;
  ASSERT_TRUE(cw::ParseColor("#ff8000", c));
  EXPECT_NEAR(c[1], 128 / 255.0, 1e-12);
  ASSERT_TRUE(cw::ParseColor("255,0,0", c));
  EXPECT_EQ(c[0], 1.0);
  ASSERT_TRUE(cw::ParseColor("0.1, 0.2, 0.3", c));
  EXPECT_DOUBLE_EQ(c[2], 0.3);
  ASSERT_TRUE(cw::ParseColor("Teal", c));
  EXPECT_FALSE(cw::ParseColor("#12345", c));
  EXPECT_FALSE(cw::ParseColor("1,2", c));
  EXPECT_FALSE(cw::ParseColor("300,0,0", c));
  EXPECT_FALSE(cw::ParseColor("chartreuse-ish", c));
}
