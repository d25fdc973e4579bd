// Image regression tests of the illustrative style (Li et al. 2007, 4.4, 5.4, end of 7.2): each
// effect alone and all combined on the 115-part engine and the bundled knee sample, edge shading
// on a synthetic part with cut faces, labels; fixed cameras, 400x300, no multisampling. Each
// effect must measurably change the plain picture; with every effect off the pass must leave
// it alone; the edge shadow on a synthetic step must follow the falloff formula; the ID render
// must agree with the plain render.
#include "cwDisplay.h"
#include "cwIllustrationMath.h"
#include "cwIllustrationRenderer.h"
#include "cwImageCompare.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwTestUtil.h"

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace
{

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/illustration";

void ExpectMatchesBaseline(vtkImageData* image, const std::string& name)
{
  cw::ImageComparison r = cw::CompareWithBaseline(image, CUTAWAY_BASELINES, name, OutputDir, 0.15);
  EXPECT_TRUE(r.Passed) << r.Message;
}

const unsigned char* Pixels(vtkImageData* image)
{
  return static_cast<const unsigned char*>(image->GetScalarPointer());
}

long NumberOfPixels(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  return long(d[0]) * d[1];
}

/// Fraction of pixels that differ from the white background.
double Coverage(vtkImageData* image)
{
  const unsigned char* px = Pixels(image);
  const int nc = image->GetNumberOfScalarComponents();
  long covered = 0;
  for (long i = 0; i < NumberOfPixels(image); ++i)
  {
    if (px[i * nc] < 250 || px[i * nc + 1] < 250 || px[i * nc + 2] < 250)
    {
      ++covered;
    }
  }
  return double(covered) / NumberOfPixels(image);
}

/// Fraction of pixels whose colour differs by more than tolerance (0..255) in some channel.
double ChangedFraction(vtkImageData* a, vtkImageData* b, int tolerance = 12)
{
  const unsigned char* pa = Pixels(a);
  const unsigned char* pb = Pixels(b);
  const int na = a->GetNumberOfScalarComponents(), nb = b->GetNumberOfScalarComponents();
  long changed = 0;
  for (long i = 0; i < NumberOfPixels(a); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(pa[i * na + c]) - int(pb[i * nb + c])) > tolerance)
      {
        ++changed;
        break;
      }
    }
  }
  return double(changed) / NumberOfPixels(a);
}

/// Mean of (r + g + b) / 3 over the image.
double MeanLevel(vtkImageData* image)
{
  const unsigned char* px = Pixels(image);
  const int nc = image->GetNumberOfScalarComponents();
  double sum = 0;
  for (long i = 0; i < NumberOfPixels(image); ++i)
  {
    sum += (px[i * nc] + px[i * nc + 1] + px[i * nc + 2]) / 3.0;
  }
  return sum / NumberOfPixels(image);
}

/// Mean saturation (max - min channel) over covered pixels.
double MeanSaturation(vtkImageData* image)
{
  const unsigned char* px = Pixels(image);
  const int nc = image->GetNumberOfScalarComponents();
  double sum = 0;
  long n = 0;
  for (long i = 0; i < NumberOfPixels(image); ++i)
  {
    const unsigned char* p = px + i * nc;
    if (p[0] < 250 || p[1] < 250 || p[2] < 250)
    {
      sum += std::max({ p[0], p[1], p[2] }) - std::min({ p[0], p[1], p[2] });
      ++n;
    }
  }
  return n ? sum / n : 0;
}

cw::RenderOptions Options(const cw::CameraParameters& camera)
{
  cw::RenderOptions o;
  o.Width = 400;
  o.Height = 300;
  o.Camera = camera;
  return o;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> Knee()
{
  return cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
}

cw::RenderOptions KneeOptions()
{
  cw::CameraParameters cam; // test_render's anterior view
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -5, 380, 0 };
  cam.ViewUp = { 0, 0, 1 };
  cam.ViewAngle = 30;
  return Options(cam);
}

std::string EnginePath()
{
  return std::string(CUTAWAY_ASSIMP_MODELS) +
    "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
}

vtkSmartPointer<vtkPartitionedDataSetCollection> Engine()
{
  return cw::ReadModel(EnginePath());
}

cw::RenderOptions EngineOptions(vtkPartitionedDataSetCollection* engine)
{
  cw::RenderOptions o = Options(cw::DefaultCamera(engine)); // test_render's view
  o.Azimuth = 35;
  o.Elevation = 25;
  return o;
}

/// Appends an axis-aligned unit face (cube cell (i, j, k), face normal +/- axis) as two
/// triangles with their own points (flat faces), flagged as cut surface or not.
void AddFace(vtkPoints* points, vtkCellArray* polys, vtkIntArray* cut, const double o[3], int axis,
  bool cutFace, double size)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  vtkIdType ids[4];
  for (int c = 0; c < 4; ++c)
  {
    double p[3] = { o[0], o[1], o[2] };
    p[u] += ((c == 1 || c == 2) ? size : 0);
    p[v] += (c >= 2 ? size : 0);
    ids[c] = points->InsertNextPoint(p);
  }
  const vtkIdType t1[3] = { ids[0], ids[1], ids[2] }, t2[3] = { ids[0], ids[2], ids[3] };
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
  cut->InsertNextValue(cutFace ? 1 : 0);
  cut->InsertNextValue(cutFace ? 1 : 0);
}

/// A box cut (Li et al. 2007, 4.1): the cube [-1, 1]^3 with the octant [0, 1]^3 removed; the
/// three faces of the removed octant are cut surfaces ("cut_surface" = 1) meeting each other
/// and the exterior at creases. A sphere (the target) sits in the exposed octant.
vtkSmartPointer<vtkPartitionedDataSetCollection> CutBlock()
{
  const int n = 4; // sub-faces per unit edge, for a few more triangles than strictly needed
  const double h = 1.0 / n;
  auto inside = [&](int i, int j, int k)
  {
    if (i < 0 || j < 0 || k < 0 || i >= 2 * n || j >= 2 * n || k >= 2 * n)
    {
      return false;
    }
    return !(i >= n && j >= n && k >= n);
  };
  auto removed = [&](int i, int j, int k)
  { return i >= n && j >= n && k >= n && i < 2 * n && j < 2 * n && k < 2 * n; };
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> cut;
  cut->SetName(cw::CutSurfaceArrayName());
  for (int i = 0; i < 2 * n; ++i)
  {
    for (int j = 0; j < 2 * n; ++j)
    {
      for (int k = 0; k < 2 * n; ++k)
      {
        if (!inside(i, j, k))
        {
          continue;
        }
        const int c[3] = { i, j, k };
        for (int axis = 0; axis < 3; ++axis)
        {
          for (int dir = -1; dir <= 1; dir += 2)
          {
            int nb[3] = { i, j, k };
            nb[axis] += dir;
            if (inside(nb[0], nb[1], nb[2]))
            {
              continue;
            }
            double o[3] = { -1 + c[0] * h, -1 + c[1] * h, -1 + c[2] * h };
            if (dir > 0)
            {
              o[axis] += h;
            }
            AddFace(points, polys, cut, o, axis, removed(nb[0], nb[1], nb[2]), h);
          }
        }
      }
    }
  }
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "block";
  parts[0].Mesh = vtkSmartPointer<vtkPolyData>::New();
  parts[0].Mesh->SetPoints(points);
  parts[0].Mesh->SetPolys(polys);
  parts[0].Mesh->GetCellData()->AddArray(cut);
  parts[0].HasColor = true;
  parts[0].Color = { 0.55, 0.65, 0.85 };
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.45, 0.45, 0.45);
  sphere->SetRadius(0.4);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  parts[1].Name = "core";
  parts[1].Mesh = sphere->GetOutput();
  parts[1].HasColor = true;
  parts[1].Color = { 0.9, 0.45, 0.3 };
  return cw::BuildModel(parts);
}

cw::RenderOptions CutBlockOptions()
{
  cw::CameraParameters cam;
  cam.FocalPoint = { 0, 0, 0 };
  cam.Position = { 5.2, 3.6, 4.4 };
  cam.ViewUp = { 0, 0, 1 };
  cam.ViewAngle = 30;
  return Options(cam);
}

enum Effect
{
  Shadows,
  Shading,
  DepthCue,
  Emphasis,
  Combined
};

cw::IllustrationStyle StyleFor(Effect effect, const std::vector<std::string>& targets)
{
  cw::IllustrationStyle s = cw::NoEffectsStyle();
  switch (effect)
  {
    case Shadows:
      s.EdgeShadows.Enabled = true;
      break;
    case Shading:
      s.EdgeShading.Enabled = true;
      break;
    case DepthCue:
      s.DepthCue.Lines = true;
      s.DepthCue.Fade = true;
      break;
    case Emphasis:
      s.Emphasis.Enabled = true;
      s.Emphasis.Targets = targets;
      break;
    case Combined:
      s = cw::IllustrativeStyle();
      s.Emphasis.Targets = targets;
      break;
  }
  return s;
}

/// Renders one effect, checks that the picture is not trivial, that it differs from plain by
/// more than minChange of the pixels, and that it matches its baseline.
void CheckEffect(vtkPartitionedDataSetCollection* model, const cw::RenderOptions& options,
  vtkImageData* plain, Effect effect, const std::vector<std::string>& targets,
  const std::string& name, double minChange)
{
  auto image = cw::RenderIllustration(model, options, StyleFor(effect, targets));
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 400);
  ASSERT_EQ(dims[1], 300);
  EXPECT_GT(Coverage(image), 0.05) << name;
  const double changed = ChangedFraction(image, plain);
  EXPECT_GT(changed, minChange) << name << ": the effect barely changes the plain picture";
  ExpectMatchesBaseline(image, name);
}

} // namespace

TEST(Illustration, StyleNames)
{
  cw::IllustrationStyle s;
  ASSERT_TRUE(cw::StyleFromName("plain", s));
  EXPECT_FALSE(s.Illustrative);
  ASSERT_TRUE(cw::StyleFromName("illustrative", s));
  EXPECT_TRUE(s.Illustrative && s.EdgeShadows.Enabled && s.DepthCue.Lines);
  EXPECT_FALSE(cw::StyleFromName("fancy", s));
}

TEST(Illustration, PassWithEveryEffectOffLeavesThePlainPicture)
{
  for (int m = 0; m < 2; ++m)
  {
    auto model = m == 0 ? Knee() : Engine();
    const cw::RenderOptions o = m == 0 ? KneeOptions() : EngineOptions(model);
    auto plain = cw::RenderModel(model, o);
    auto passed = cw::RenderIllustration(model, o, cw::NoEffectsStyle());
    EXPECT_LT(ChangedFraction(passed, plain, 2), 0.0005) << (m == 0 ? "knee" : "engine");
  }
}

TEST(Illustration, PlainStyleIsRenderModel)
{
  auto model = Knee();
  auto plain = cw::RenderModel(model, KneeOptions());
  auto styled = cw::RenderIllustration(model, KneeOptions(), cw::PlainStyle());
  EXPECT_EQ(ChangedFraction(styled, plain, 0), 0.0);
  // And still matches test_render's baseline (read only: never rewritten from here).
  auto baseline = cw::ReadPng(std::string(CUTAWAY_BASELINES) + "/knee-sample-anterior.png");
  ASSERT_TRUE(baseline);
  EXPECT_LT(ChangedFraction(styled, baseline, 2), 0.001);
}

TEST(Illustration, KneeEffects)
{
  auto model = Knee();
  const cw::RenderOptions o = KneeOptions();
  auto plain = cw::RenderModel(model, o);
  const std::vector<std::string> targets = { "Model_98_patella", "Model_35_patellar_ligament" };
  CheckEffect(model, o, plain, Shadows, targets, "illustration-knee-shadows", 0.01);
  CheckEffect(model, o, plain, DepthCue, targets, "illustration-knee-depthcue", 0.05);
  CheckEffect(model, o, plain, Emphasis, targets, "illustration-knee-emphasis", 0.05);
  CheckEffect(model, o, plain, Combined, targets, "illustration-knee-combined", 0.05);
}

TEST(Illustration, EngineEffects)
{
  ASSERT_TRUE(std::filesystem::exists(EnginePath()))
    << EnginePath() << " is missing: install assimp-testmodels (the set-up does)";
  auto model = Engine();
  const cw::RenderOptions o = EngineOptions(model);
  auto plain = cw::RenderModel(model, o);
  // Target: the largest visible part (the crankcase); the blue covers lose their colour.
  const auto counts = cw::RenderPartIds(model, o).CountPixels(int(cw::GetNumberOfParts(model)));
  const std::vector<std::string> targets = { cw::GetPartName(model,
    static_cast<unsigned int>(std::max_element(counts.begin(), counts.end()) - counts.begin())) };
  CheckEffect(model, o, plain, Shadows, targets, "illustration-engine-shadows", 0.01);
  CheckEffect(model, o, plain, DepthCue, targets, "illustration-engine-depthcue", 0.05);
  CheckEffect(model, o, plain, Emphasis, targets, "illustration-engine-emphasis", 0.02);
  CheckEffect(model, o, plain, Combined, targets, "illustration-engine-combined", 0.05);
}

TEST(Illustration, EdgeShadingOfCutSurfaces)
{
  auto model = CutBlock();
  const cw::RenderOptions o = CutBlockOptions();
  auto plain = cw::RenderModel(model, o);
  EXPECT_GT(Coverage(plain), 0.15);
  ExpectMatchesBaseline(plain, "illustration-cutblock-plain");
  // The shading alone: against the same style with zero strength (cut faces drawn flat).
  cw::IllustrationStyle shaded = StyleFor(Shading, {});
  cw::IllustrationStyle flat = shaded;
  flat.EdgeShading.Strength = 0.0;
  auto withShading = cw::RenderIllustration(model, o, shaded);
  auto withoutShading = cw::RenderIllustration(model, o, flat);
  EXPECT_GT(ChangedFraction(withShading, withoutShading, 6), 0.01);
  EXPECT_LT(MeanLevel(withShading), MeanLevel(withoutShading)) << "edge shading only darkens";
  EXPECT_GT(ChangedFraction(withShading, plain), 0.01);
  ExpectMatchesBaseline(withShading, "illustration-cutblock-shading");
  // Cut faces in their colour, the sphere as target, everything on.
  CheckEffect(model, o, plain, Combined, { "core" }, "illustration-cutblock-combined", 0.05);
  // Edge shading does nothing on a model without cut faces.
  auto knee = Knee();
  auto kneeFlat = cw::RenderIllustration(knee, KneeOptions(), cw::NoEffectsStyle());
  auto kneeShaded = cw::RenderIllustration(knee, KneeOptions(), StyleFor(Shading, {}));
  EXPECT_LT(ChangedFraction(kneeShaded, kneeFlat, 2), 0.0005);
}

TEST(Illustration, PassInAnOffsetViewportDrawsThePictureOfItsOwnWindow)
{
  // The pass clips its image-space work to the props' screen rectangle: in a renderer that
  // fills the right half of a window (origin 400, 0) the picture must be the one of a window
  // of that half's size, and the left half must stay the window's background.
  auto model = Knee();
  const cw::RenderOptions o = KneeOptions();
  const cw::IllustrationStyle style = StyleFor(Combined, { "Model_98_patella" });
  auto alone = cw::RenderIllustration(model, o, style);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(o.Background.data());
  renderer->SetViewport(0.5, 0.0, 1.0, 1.0);
  vtkNew<vtkRenderer> left;
  left->SetBackground(0.0, 0.0, 1.0);
  left->SetViewport(0.0, 0.0, 0.5, 1.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(2 * o.Width, o.Height);
  window->AddRenderer(left);
  window->AddRenderer(renderer);
  cw::AddIllustrationActors(renderer, model, style);
  cw::InstallIllustrationPass(renderer, style, model);
  cw::ApplyRenderCamera(renderer, model, o);
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* both = grab->GetOutput();
  const unsigned char* pw = Pixels(both);
  const unsigned char* pa = Pixels(alone);
  long differing = 0, notBlue = 0;
  for (int y = 0; y < o.Height; ++y)
  {
    for (int x = 0; x < o.Width; ++x)
    {
      const long i = 3 * (long(y) * 2 * o.Width + o.Width + x);
      const long j = 3 * (long(y) * o.Width + x);
      differing += (std::abs(pw[i] - pa[j]) > 2 || std::abs(pw[i + 1] - pa[j + 1]) > 2 ||
                     std::abs(pw[i + 2] - pa[j + 2]) > 2)
        ? 1
        : 0;
      const long k = 3 * (long(y) * 2 * o.Width + x);
      notBlue += (pw[k] != 0 || pw[k + 1] != 0 || pw[k + 2] != 255) ? 1 : 0;
    }
  }
  EXPECT_LT(double(differing) / (o.Width * o.Height), 0.0005);
  EXPECT_EQ(notBlue, 0);
  cw::WritePng(both, OutputDir + "/offset-viewport.png");
  cw::WritePng(alone, OutputDir + "/offset-viewport-alone.png");
  window->Finalize();
}

TEST(Illustration, EmphasisDesaturatesNonTargets)
{
  auto model = Knee();
  auto plain = cw::RenderModel(model, KneeOptions());
  auto emph =
    cw::RenderIllustration(model, KneeOptions(), StyleFor(Emphasis, { "Model_96_tibia" }));
  // The context (every pixel but the target's) loses its colour; the target, white in the
  // file, gets a highlight colour (issue 18).
  const cw::PartIdImage ids = cw::RenderPartIds(model, KneeOptions());
  const int tibia = cw::FindPart(model, "Model_96_tibia");
  auto saturation = [&](vtkImageData* image, bool target)
  {
    const unsigned char* px = Pixels(image);
    const int nc = image->GetNumberOfScalarComponents();
    double sum = 0;
    long n = 0;
    for (size_t i = 0; i < ids.Ids.size(); ++i)
    {
      if (ids.Ids[i] >= 0 && (ids.Ids[i] == tibia) == target)
      {
        const unsigned char* p = px + i * nc;
        sum += std::max({ p[0], p[1], p[2] }) - std::min({ p[0], p[1], p[2] });
        ++n;
      }
    }
    return n ? sum / n : 0.0;
  };
  EXPECT_LT(saturation(emph, false), 0.5 * saturation(plain, false));
  EXPECT_GT(saturation(emph, true), saturation(plain, true) + 60);
  cw::IllustrationStyle bad = StyleFor(Emphasis, { "no_such_part" });
  EXPECT_THROW(cw::RenderIllustration(model, KneeOptions(), bad), std::invalid_argument);
}

TEST(Illustration, EdgeShadowFollowsTheFalloff)
{
  // Two squares facing the camera, the near one covering the left half of the far one: on the
  // far square, k pixels right of the near square's last column, the colour must be scaled by
  // 1 - gamma(k, depth discrepancy) (cw::EdgeShadowGamma).
  for (double factor : { 0.5, 3.0 })
  {
    auto square = [](double x0, double x1, double z)
    {
      vtkNew<vtkPoints> pts;
      pts->InsertNextPoint(x0, -1, z);
      pts->InsertNextPoint(x1, -1, z);
      pts->InsertNextPoint(x1, 1, z);
      pts->InsertNextPoint(x0, 1, z);
      vtkNew<vtkCellArray> polys;
      const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
      polys->InsertNextCell(3, a);
      polys->InsertNextCell(3, b);
      auto pd = vtkSmartPointer<vtkPolyData>::New();
      pd->SetPoints(pts);
      pd->SetPolys(polys);
      return pd;
    };
    // Mean bounding-box dimension (2 + 2 + dz) / 3; D_depth = 0.5 % of it.
    const cw::EdgeShadowStyle shadow;
    double dz = 0.01;
    for (int it = 0; it < 20; ++it)
    {
      dz = factor * shadow.DepthFraction * (4 + dz) / 3.0;
    }
    std::vector<cw::RawPart> parts(2);
    parts[0].Name = "far";
    parts[0].Mesh = square(-1, 1, 0);
    parts[1].Name = "near";
    parts[1].Mesh = square(-1, 0, dz);
    parts[0].HasColor = parts[1].HasColor = true;
    parts[0].Color = parts[1].Color = { 0.9, 0.9, 0.9 };
    auto model = cw::BuildModel(parts);
    cw::CameraParameters cam;
    cam.FocalPoint = { 0, 0, 0 };
    cam.Position = { 0, 0, 4 };
    cam.ViewUp = { 0, 1, 0 };
    cw::RenderOptions o = Options(cam);
    cw::IllustrationStyle style = StyleFor(Shadows, {});
    auto lit = cw::RenderIllustration(model, o, cw::NoEffectsStyle());
    auto shadowed = cw::RenderIllustration(model, o, style);
    const cw::PartIdImage ids = cw::RenderPartIds(model, o);
    const int y = 150;
    int edge = -1; // last column of the near square on row y
    for (int x = 0; x + 1 < ids.Width; ++x)
    {
      if (ids.At(x, y) == 1 && ids.At(x + 1, y) == 0)
      {
        edge = x;
      }
    }
    ASSERT_GT(edge, 100) << "no step found";
    const int nc = lit->GetNumberOfScalarComponents();
    for (int k = 1; k <= 12; ++k)
    {
      const long i = long(y) * 400 + edge + k;
      const double ratio = double(Pixels(shadowed)[i * nc + 1]) / Pixels(lit)[i * nc + 1];
      const double expected = 1.0 - cw::EdgeShadowGamma(k, dz, shadow, (4 + dz) / 3.0);
      EXPECT_NEAR(ratio, expected, 0.02) << "discrepancy " << factor << " D_depth, k = " << k;
    }
    // The near side stays lit.
    const long i = long(y) * 400 + edge - 3;
    EXPECT_EQ(Pixels(shadowed)[i * nc + 1], Pixels(lit)[i * nc + 1]);
  }
}

TEST(PartIds, AgreeWithThePlainRender)
{
  auto model = Knee();
  const cw::RenderOptions o = KneeOptions();
  cw::RenderOptions magenta = o; // a background no lit part reaches exactly
  magenta.Background = { 1, 0, 1 };
  auto plain = cw::RenderModel(model, magenta);
  const cw::PartIdImage ids = cw::RenderPartIds(model, o);
  ASSERT_EQ(ids.Width, 400);
  ASSERT_EQ(ids.Height, 300);
  const unsigned char* px = Pixels(plain);
  const int nc = plain->GetNumberOfScalarComponents();
  long mismatched = 0;
  for (long i = 0; i < 400L * 300; ++i)
  {
    const bool background = px[i * nc] == 255 && px[i * nc + 1] == 0 && px[i * nc + 2] == 255;
    if (background != (ids.Ids[i] < 0))
    {
      ++mismatched;
    }
  }
  EXPECT_LT(mismatched, 20) << "covered pixels of the ID render and the plain render differ";
  const auto counts = ids.CountPixels(int(cw::GetNumberOfParts(model)));
  const int tibia = cw::FindPart(model, "Model_96_tibia");
  const int patella = cw::FindPart(model, "Model_98_patella");
  EXPECT_GT(counts[tibia], 1000);
  EXPECT_GT(counts[patella], 500);
  // Alone, a part shows at least as many pixels as among the others, which occlude it.
  const cw::PartIdImage alone = cw::RenderPartIds(model, o, { tibia });
  const auto aloneCounts = alone.CountPixels(int(cw::GetNumberOfParts(model)));
  EXPECT_GT(aloneCounts[tibia], counts[tibia]);
  EXPECT_EQ(aloneCounts[patella], 0);
}

TEST(Labels, KneeSampleAllParts)
{
  auto model = Knee();
  cw::IllustrationStyle style = cw::IllustrativeStyle();
  style.Labels.Enabled = true;
  cw::LabelReport report;
  cw::CameraParameters used;
  auto image = cw::RenderIllustration(model, KneeOptions(), style, &used, &report);
  ASSERT_FALSE(report.Parts.empty());
  // The view was zoomed out to make room for the columns; the saved camera says by how much.
  EXPECT_GT(used.ViewAngle, KneeOptions().Camera->ViewAngle);
  const cw::PartIdImage ids = cw::RenderPartIds(model, Options(used));
  size_t placed = 0;
  for (size_t i = 0; i < report.Parts.size(); ++i)
  {
    const cw::LabelPlacement& a = report.Placements[i];
    if (!a.Placed)
    {
      continue;
    }
    ++placed;
    // Anchors lie on visible pixels of their own part.
    EXPECT_EQ(ids.At(int(report.Anchors[i].X), int(report.Anchors[i].Y)), report.Parts[i]);
    EXPECT_EQ(report.Texts[i].find('_'), std::string::npos) << report.Texts[i];
    for (size_t j = i + 1; j < report.Parts.size(); ++j)
    {
      const cw::LabelPlacement& b = report.Placements[j];
      if (!b.Placed)
      {
        continue;
      }
      EXPECT_FALSE(cw::LabelsOverlap(a, b));
      EXPECT_FALSE(cw::SegmentsCross(report.Anchors[i].X, report.Anchors[i].Y, a.LeaderX, a.LeaderY,
        report.Anchors[j].X, report.Anchors[j].Y, b.LeaderX, b.LeaderY));
    }
  }
  EXPECT_GE(placed, 12u);
  ExpectMatchesBaseline(image, "illustration-knee-labels");
}

TEST(Labels, EngineNamedParts)
{
  auto model = Engine();
  cw::IllustrationStyle style = cw::PlainStyle();
  style.Labels.Enabled = true;
  // Visible parts of the engine (and one hidden: it gets no label).
  style.Labels.Parts = { "body_1", "body_2", "body_3", "body_4", "body_5", "body_8", "body_12",
    "Piston_123-844_0_Parts_1" };
  cw::LabelReport report;
  auto image = cw::RenderIllustration(model, EngineOptions(model), style, nullptr, &report);
  ASSERT_EQ(report.Parts.size(), style.Labels.Parts.size());
  for (size_t i = 0; i < report.Parts.size(); ++i)
  {
    EXPECT_EQ(report.Placements[i].Placed, i + 1 < report.Parts.size()) << report.Texts[i];
  }
  auto plain = cw::RenderModel(model, EngineOptions(model));
  EXPECT_GT(ChangedFraction(image, plain), 0.001) << "labels drew nothing";
  ExpectMatchesBaseline(image, "illustration-engine-labels");
  style.Labels.Parts = { "no_such_part" };
  EXPECT_THROW(cw::RenderIllustration(model, EngineOptions(model), style), std::invalid_argument);
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_illustration: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
