// Legible cutaways in the final picture (issue 18), measured as a viewer would see them: a grey
// target among grey context reaches a colour difference (CIE76, against the model around it)
// of at least 30 with the default emphasis and stays below it without; a small target is
// framed to a fifth of the picture; a tiny one gets a magnified callout when the whole model is
// framed; labels never cover the target; the targets keep their colour under depth cueing.
#include "cwDisplay.h"
#include "cwIllustrationRenderer.h"
#include "cwLegibility.h"
#include "cwModel.h"
#include "cwModelRenderer.h"

#include <vtkCubeSource.h>
#include <vtkImageData.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace
{

vtkSmartPointer<vtkPolyData> Triangles(vtkAlgorithm* source)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(source->GetOutputPort());
  tri->Update();
  vtkSmartPointer<vtkPolyData> out = tri->GetOutput();
  return out;
}

cw::RawPart Box(const std::string& name, double x0, double x1, double y0, double y1, double z0,
  double z1, const cw::Rgb& color)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  cw::RawPart p;
  p.Name = name;
  p.Mesh = Triangles(cube);
  p.HasColor = true;
  p.Color = color;
  return p;
}

cw::RawPart Ball(
  const std::string& name, double x, double y, double z, double r, const cw::Rgb& color)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, y, z);
  s->SetRadius(r);
  s->SetThetaResolution(48);
  s->SetPhiResolution(24);
  cw::RawPart p;
  p.Name = name;
  p.Mesh = Triangles(s);
  p.HasColor = true;
  p.Color = color;
  return p;
}

/// Grey context: a back wall and two slabs beside a grey ball (the target) in front of it.
vtkSmartPointer<vtkPartitionedDataSetCollection> GreyScene(double ballRadius)
{
  const cw::Rgb grey = { 0.72, 0.72, 0.72 };
  std::vector<cw::RawPart> parts = { Box("wall", -10, 10, 2, 3, -8, 8, { 0.78, 0.78, 0.78 }),
    Box("left slab", -9, -3, -1, 1.5, -7, 7, { 0.66, 0.66, 0.66 }),
    Box("right slab", 3, 9, -1, 1.5, -7, 7, { 0.7, 0.7, 0.7 }),
    Ball("target ball", 0.5, 0, 1.0, ballRadius, grey) };
  return cw::BuildModel(parts);
}

cw::RenderOptions Front(int w = 400, int h = 400)
{
  cw::RenderOptions o;
  o.Width = w;
  o.Height = h;
  cw::CameraParameters c;
  c.Position = { 0, -60, 0 };
  c.FocalPoint = { 0, 0, 0 };
  c.ViewUp = { 0, 0, 1 };
  c.ViewAngle = 30;
  o.Camera = c;
  return o;
}

cw::IllustrationStyle Emphasize(const std::string& target)
{
  cw::IllustrationStyle s = cw::IllustrativeStyle();
  s.Emphasis.Targets = { target };
  return s;
}

/// The target emphasized and labelled, labels on a paper box.
cw::IllustrationStyle Labelled(const std::string& target)
{
  cw::IllustrationStyle s = Emphasize(target);
  s.Labels.Enabled = true;
  s.Labels.Emphasized = { target };
  s.Labels.BackgroundOpacity = 0.8;
  return s;
}

/// The part ids of the picture as drawn from the camera the illustration used.
cw::PartIdImage PartIdsSeenFrom(
  vtkPartitionedDataSetCollection* model, const cw::CameraParameters& used)
{
  cw::RenderOptions again = Front();
  again.Camera = used;
  return cw::RenderPartIds(model, again);
}

} // namespace

TEST(Legibility, GreyTargetAmongGreyContextReadsWithEmphasis)
{
  auto model = GreyScene(2.5);
  // No emphasis: grey on grey, as today's plain picture.
  cw::IllustrationStyle none = Emphasize("target ball");
  none.Emphasis.Enabled = false;
  cw::IllustrationReport without;
  cw::RenderIllustration(model, Front(), none, without);
  ASSERT_EQ(without.Targets.size(), 1u);
  ASSERT_GT(without.Targets[0].Pixels, 1000);
  EXPECT_LT(without.Targets[0].Contrast, 25.0); // shading alone: 19 here
  // The default emphasis: a highlight colour far from the desaturated, paper-toned context.
  cw::IllustrationReport with;
  cw::RenderIllustration(model, Front(), Emphasize("target ball"), with);
  EXPECT_GE(with.Targets[0].Contrast, 30.0);
  std::printf("grey target: contrast %.1f without emphasis, %.1f with\n",
    without.Targets[0].Contrast, with.Targets[0].Contrast);
  // The outline is drawn only when asked, around the target.
  cw::IllustrationStyle outlined = Emphasize("target ball");
  outlined.Emphasis.Outline = true;
  cw::IllustrationReport o;
  cw::RenderIllustration(model, Front(), outlined, o);
  EXPECT_EQ(with.OutlinePixels, 0);
  EXPECT_GT(o.OutlinePixels, 100);
}

TEST(Legibility, TargetKeepsItsColourUnderDepthCueing)
{
  // The target far back (the fade is strongest there); its own, saturated colour is kept.
  const cw::Rgb red = { 0.85, 0.2, 0.1 };
  std::vector<cw::RawPart> parts = { Box("near", -6, -2, -12, -8, -3, 3, { 0.7, 0.7, 0.7 }),
    Ball("far target", 3, 10, 0, 2.0, red) };
  auto model = cw::BuildModel(parts);
  cw::IllustrationStyle s = Emphasize("far target");
  cw::IllustrationStyle faded = s;
  faded.Emphasis.TargetsFade = true;
  // Chroma of the target's mean colour: kept without the fade, lost with it.
  const cw::PartIdImage ids = cw::RenderPartIds(model, Front());
  auto targetChroma = [&](vtkImageData* image)
  {
    const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
    const int nc = image->GetNumberOfScalarComponents();
    double sum[3] = { 0, 0, 0 };
    long n = 0;
    for (size_t k = 0; k < ids.Ids.size(); ++k)
    {
      if (ids.Ids[k] == 1)
      {
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += px[k * nc + c] / 255.0;
        }
        ++n;
      }
    }
    EXPECT_GT(n, 200);
    return cw::Chroma(cw::RgbToLab({ sum[0] / n, sum[1] / n, sum[2] / n }));
  };
  const double kept = targetChroma(cw::RenderIllustration(model, Front(), s));
  const double lost = targetChroma(cw::RenderIllustration(model, Front(), faded));
  EXPECT_GT(kept, 0.5 * cw::Chroma(cw::RgbToLab(red)));
  EXPECT_LT(lost, 0.8 * kept);
  std::printf("far target chroma: %.1f exempt from the fade, %.1f faded\n", kept, lost);
}

TEST(Legibility, FramingMakesASmallTargetAFifthOfThePicture)
{
  auto model = GreyScene(0.35); // 0.7 of a 20-wide scene: about 3 % of the picture
  cw::IllustrationStyle s = Emphasize("target ball");
  cw::IllustrationReport whole;
  cw::RenderIllustration(model, Front(), s, whole);
  ASSERT_GT(whole.Targets[0].Pixels, 0);
  EXPECT_LT(whole.Targets[0].Extent, 0.1);
  s.Framing.Mode = cw::FramingStyle::FramingMode::Targets;
  cw::IllustrationReport framed;
  cw::CameraParameters used;
  cw::RenderIllustration(model, Front(), s, framed, &used);
  EXPECT_GT(framed.FramingZoom, 1.0);
  EXPECT_GE(framed.Targets[0].Extent, 0.2);
  EXPECT_LE(framed.Targets[0].Extent, 0.7);
  // The camera given back is the framed one: an ID render from it shows the same extent.
  const cw::PartIdImage ids = PartIdsSeenFrom(model, used);
  const cw::ScreenRect r = cw::PartsScreenRect(ids, { 3 });
  EXPECT_NEAR(std::max(r.Width() / 400, r.Height() / 400), framed.Targets[0].Extent, 0.01);
}

TEST(Legibility, TinyTargetGetsACallout)
{
  auto model = GreyScene(0.12); // about 1 % of the picture's side
  cw::IllustrationStyle s = Emphasize("target ball");
  cw::IllustrationReport plain;
  auto before = cw::RenderIllustration(model, Front(), s, plain);
  EXPECT_TRUE(plain.Callouts.empty());
  s.Callouts.Enabled = true;
  cw::IllustrationReport r;
  auto image = cw::RenderIllustration(model, Front(), s, r);
  ASSERT_EQ(r.Callouts.size(), 1u);
  ASSERT_LT(r.Targets[0].Extent, 0.05);
  const cw::CalloutPlacement& c = r.Callouts[0];
  // The inset shows the magnified target: many pixels of the highlight colour inside the disc,
  // where the plain picture had a few.
  const cw::Rgb highlight = cw::EmphasisColors(model, s.Emphasis)[3];
  auto countNear = [&](vtkImageData* im)
  {
    const auto* px = static_cast<const unsigned char*>(im->GetScalarPointer());
    const int nc = im->GetNumberOfScalarComponents();
    long n = 0;
    for (int y = 0; y < 400; ++y)
    {
      for (int x = 0; x < 400; ++x)
      {
        if (std::hypot(x + 0.5 - c.CenterX, y + 0.5 - c.CenterY) > c.Radius - 3)
        {
          continue;
        }
        const unsigned char* p = px + (size_t(y) * 400 + x) * nc;
        const cw::Rgb v = { p[0] / 255.0, p[1] / 255.0, p[2] / 255.0 };
        n += cw::DeltaE76(v, highlight) < 25.0;
      }
    }
    return n;
  };
  EXPECT_EQ(countNear(before), 0);
  EXPECT_GT(countNear(image), 0.1 * M_PI * c.Radius * c.Radius);
  // The spot's ring is around the target.
  EXPECT_NEAR(c.SpotX, 0.5 * (r.Targets[0].X0 + r.Targets[0].X1), 1e-9);
}

TEST(Legibility, LabelsNeverCoverTheTarget)
{
  auto model = GreyScene(1.2);
  cw::IllustrationStyle s = Labelled("target ball");
  s.Framing.Mode = cw::FramingStyle::FramingMode::Targets;
  cw::IllustrationReport r;
  cw::CameraParameters used;
  cw::RenderIllustration(model, Front(), s, r, &used);
  ASSERT_FALSE(r.Labels.Parts.empty());
  EXPECT_EQ(r.Labels.Parts[0], 3); // the target's label first
  EXPECT_TRUE(r.Labels.Placements[0].Placed);
  EXPECT_EQ(r.Labels.Texts[0], "target ball");
  const cw::PartIdImage ids = PartIdsSeenFrom(model, used);
  for (const cw::LabelPlacement& p : r.Labels.Placements)
  {
    if (!p.Placed)
    {
      continue;
    }
    for (int y = std::max(0, int(p.Y)); y < std::min(400, int(p.Y + p.Height)); ++y)
    {
      for (int x = std::max(0, int(p.X)); x < std::min(400, int(p.X + p.Width)); ++x)
      {
        ASSERT_NE(ids.At(x, y), 3) << "a label covers the target at " << x << "," << y;
      }
    }
  }
}

TEST(Legibility, NoOtherLeaderCrossesTheTarget)
{
  // A wall filling the picture, the target ball on the left and a plate just left of the
  // middle at the ball's height: the plate's leader to the left column (its anchor's side)
  // would run over the ball. It goes to the right column instead, and still gets its label.
  const cw::Rgb grey = { 0.72, 0.72, 0.72 };
  std::vector<cw::RawPart> parts = { Box("wall", -30, 30, 2, 3, -30, 30, { 0.78, 0.78, 0.78 }),
    Box("plate", -4, 1.5, -1, 1.5, -1, 1, { 0.66, 0.66, 0.66 }),
    Ball("target ball", -9, 0, 0, 1.5, grey) };
  auto model = cw::BuildModel(parts);
  cw::IllustrationStyle s = Labelled("target ball");
  cw::IllustrationReport r;
  cw::CameraParameters used;
  cw::RenderIllustration(model, Front(), s, r, &used);
  const cw::PartIdImage ids = PartIdsSeenFrom(model, used);
  ASSERT_EQ(r.Labels.Parts.size(), 3u);
  int plate = -1;
  for (size_t k = 0; k < r.Labels.Parts.size(); ++k)
  {
    const cw::LabelPlacement& p = r.Labels.Placements[k];
    if (r.Labels.Texts[k] == "plate")
    {
      plate = static_cast<int>(k);
      // The premise: its anchor is left of the middle (so its own side is the left column).
      EXPECT_LT(r.Labels.Anchors[k].X, 200);
      EXPECT_TRUE(p.Placed);
      EXPECT_FALSE(p.Left);
    }
    if (!p.Placed || r.Labels.Parts[k] == 2)
    {
      continue;
    }
    EXPECT_EQ(cw::SegmentPixelsOnParts(
                ids, { 2 }, r.Labels.Anchors[k].X, r.Labels.Anchors[k].Y, p.LeaderX, p.LeaderY),
      0)
      << "the leader of " << r.Labels.Texts[k] << " crosses the target";
  }
  EXPECT_GE(plate, 0);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_legibility_render: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
