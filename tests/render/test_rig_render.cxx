// Rig overlays (issue 3, "check the result visually too"): the knee sample rigged and drawn with
// its mappings over the semi-transparent parts at a fixed camera, 400x300, compared with
// tests/baselines/rig-knee-sample.png; the overlay must change the image, and change it where a
// long tube's skeletal curve projects (an independent pinhole projection, not VTK's).
#include "cwDisplay.h"
#include "cwImageCompare.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwRigModel.h"
#include "cwRigRenderer.h"
#include "cwTestUtil.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>
#include <cstdlib>

namespace
{

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/render";
const std::string KneeSample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";

cw::RenderOptions Options()
{
  // resources/knee-sample/anterolateral.camera.json, the demo's view, pulled back to frame
  // the whole knee.
  cw::CameraParameters cam;
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -225, 265, 80 };
  cam.ViewUp = { 0, 0, 1 };
  cam.ViewAngle = 30;
  cw::RenderOptions o;
  o.Width = 400;
  o.Height = 300;
  o.Camera = cam;
  return o;
}

/// Pixel (column, row from the bottom, as vtkImageData stores it) where a pinhole camera with
/// a vertical view angle puts p.
std::array<double, 2> Project(
  const cw::CameraParameters& c, int width, int height, const cw::Vec3& p)
{
  auto sub = [](const cw::Vec3& a, const cw::Vec3& b) {
    return cw::Vec3{ { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
  };
  auto dot = [](const cw::Vec3& a, const cw::Vec3& b)
  { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto cross = [](const cw::Vec3& a, const cw::Vec3& b)
  {
    return cw::Vec3{ { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
      a[0] * b[1] - a[1] * b[0] } };
  };
  auto unit = [&](const cw::Vec3& a)
  {
    const double n = std::sqrt(dot(a, a));
    return cw::Vec3{ { a[0] / n, a[1] / n, a[2] / n } };
  };
  const cw::Vec3 forward = unit(sub(c.FocalPoint, c.Position));
  const cw::Vec3 right = unit(cross(forward, c.ViewUp));
  const cw::Vec3 up = cross(right, forward);
  const cw::Vec3 d = sub(p, c.Position);
  const double f = 0.5 * height / std::tan(0.5 * c.ViewAngle * M_PI / 180.0);
  const double depth = dot(d, forward);
  return { { 0.5 * width + f * dot(d, right) / depth, 0.5 * height + f * dot(d, up) / depth } };
}

int PixelDifference(vtkImageData* a, vtkImageData* b, int x, int y)
{
  auto* pa = static_cast<unsigned char*>(a->GetScalarPointer(x, y, 0));
  auto* pb = static_cast<unsigned char*>(b->GetScalarPointer(x, y, 0));
  return std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2]);
}

class RigRender : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Model = cw::ReadModel(KneeSample);
    KneeRig = new cw::Rig(cw::RigModel(Model, KneeSample));
  }
  static void TearDownTestSuite()
  {
    delete KneeRig;
    KneeRig = nullptr;
    Model = nullptr;
  }
  static vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  static cw::Rig* KneeRig;
};

vtkSmartPointer<vtkPartitionedDataSetCollection> RigRender::Model;
cw::Rig* RigRender::KneeRig = nullptr;

} // namespace

TEST(RigOverlay, SizeIsTheDiagonalOfTheMappings)
{
  cw::Rig rig;
  cw::RigPart box;
  box.Type = cw::PartType::Box;
  box.HasFrame = true;
  box.Frame.Origin = { 1, 2, 3 };
  box.Frame.ExtentMin = { -1, -2, -3 };
  box.Frame.ExtentMax = { 1, 2, 3 };
  rig.Parts.push_back(box);
  EXPECT_NEAR(cw::RigOverlaySize(rig), std::sqrt(4.0 + 16.0 + 36.0), 1e-9);
  EXPECT_EQ(cw::RigOverlaySize(cw::Rig{}), 1.0);
}

TEST(RigOverlay, OneActorPerKindOfLine)
{
  cw::Rig rig;
  cw::RigPart box;
  box.Type = cw::PartType::Box;
  box.HasFrame = true;
  box.Frame.ExtentMin = { -1, -1, -1 };
  box.Frame.ExtentMax = { 1, 1, 1 };
  rig.Parts.push_back(box);
  vtkNew<vtkRenderer> boxOnly;
  cw::AddRigActors(boxOnly, rig);
  EXPECT_EQ(boxOnly->GetActors()->GetNumberOfItems(), 4); // wireframe + three axes

  cw::RigPart tube;
  tube.Type = cw::PartType::LongTube;
  tube.Tube.Points = { { { 0, 0, 0 } }, { { 0, 0, 1 } }, { { 0, 0, 2 } } };
  tube.Tube.Tangents.assign(3, { { 0, 0, 1 } });
  tube.Tube.Normals.assign(3, { { 1, 0, 0 } });
  tube.Tube.Binormals.assign(3, { { 0, 1, 0 } });
  rig.Parts.push_back(tube);
  cw::RigPart cylinder;
  cylinder.Type = cw::PartType::ShortTube;
  rig.Parts.push_back(cylinder);
  cw::RigPart shell; // nothing drawn
  shell.Type = cw::PartType::Shell;
  shell.HasFrame = true;
  rig.Parts.push_back(shell);
  vtkNew<vtkRenderer> all;
  cw::AddRigActors(all, rig);
  // + curve, normals, binormals, cylinder axis, cylinder wireframe
  EXPECT_EQ(all->GetActors()->GetNumberOfItems(), 9);
}

TEST_F(RigRender, KneeSampleMatchesBaseline)
{
  ASSERT_EQ(KneeRig->Parts.size(), cw::GetNumberOfParts(Model));
  auto image = cw::RenderRig(Model, *KneeRig, Options());
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 400);
  ASSERT_EQ(dims[1], 300);
  cw::ImageComparison r =
    cw::CompareWithBaseline(image, CUTAWAY_BASELINES, "rig-knee-sample", OutputDir, 0.15);
  EXPECT_TRUE(r.Passed) << r.Message;
}

TEST_F(RigRender, OverlayDrawsOnTheLongTubeCurve)
{
  // The same translucent model without mappings: what differs is the overlay alone.
  const cw::RenderOptions o = Options();
  auto plain = cw::RenderRig(Model, cw::Rig{}, o);
  auto rigged = cw::RenderRig(Model, *KneeRig, o);
  long changed = 0;
  for (int y = 0; y < o.Height; ++y)
  {
    for (int x = 0; x < o.Width; ++x)
    {
      changed += PixelDifference(plain, rigged, x, y) > 30;
    }
  }
  const double fraction = double(changed) / (o.Width * o.Height);
  EXPECT_GT(fraction, 0.005) << "the overlay hardly shows";
  EXPECT_LT(fraction, 0.5) << "the overlay covers the model";
  EXPECT_EQ(PixelDifference(plain, rigged, 0, 0), 0) << "the background changed";

  // The patellar ligament, the most exposed tendon from the front; else any long tube.
  const cw::RigPart* tube = nullptr;
  for (const cw::RigPart& p : KneeRig->Parts)
  {
    if (p.Type == cw::PartType::LongTube && p.Tube.Points.size() >= 3 &&
      (!tube || p.Name.find("patellar_ligament") != std::string::npos))
    {
      tube = &p;
    }
  }
  ASSERT_NE(tube, nullptr) << "no part of the knee sample was rigged as a long tube";
  const cw::Vec3 mid = tube->Tube.Points[tube->Tube.Points.size() / 2];
  const auto px = Project(*o.Camera, o.Width, o.Height, mid);
  const int cx = static_cast<int>(std::lround(px[0])), cy = static_cast<int>(std::lround(px[1]));
  ASSERT_TRUE(cx >= 1 && cx < o.Width - 1 && cy >= 1 && cy < o.Height - 1)
    << tube->Name << "'s midpoint projects off the image, at " << cx << "," << cy;
  int strongest = 0;
  for (int dy = -1; dy <= 1; ++dy)
  {
    for (int dx = -1; dx <= 1; ++dx)
    {
      strongest = std::max(strongest, PixelDifference(plain, rigged, cx + dx, cy + dy));
    }
  }
  EXPECT_GT(strongest, 60) << "nothing drawn where " << tube->Name << "'s curve projects (" << cx
                           << "," << cy << ")";
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  // Listing tests (ctest's discovery) needs no display.
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      // Fail loudly: a render test must never pass silently without a display.
      std::fprintf(stderr, "test_rig_render: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
