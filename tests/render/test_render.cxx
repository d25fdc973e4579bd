// Image regression tests of plain renders: the bundled knee sample and the 115-part engine
// at fixed cameras, 400x300, no multisampling, compared with tests/baselines/*.png.
#include "cwDisplay.h"
#include "cwImageCompare.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwTestUtil.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <filesystem>

namespace
{

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/render";

void ExpectMatchesBaseline(vtkImageData* image, const std::string& name)
{
  cw::ImageComparison r = cw::CompareWithBaseline(image, CUTAWAY_BASELINES, name, OutputDir, 0.15);
  EXPECT_TRUE(r.Passed) << r.Message;
}

/// Fraction of pixels that differ from the white background: guards against a blank render
/// being accepted as a baseline.
double Coverage(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  auto* px = static_cast<unsigned char*>(image->GetScalarPointer());
  const int nc = image->GetNumberOfScalarComponents();
  long covered = 0;
  for (long i = 0; i < long(dims[0]) * dims[1]; ++i)
  {
    if (px[i * nc] < 250 || px[i * nc + 1] < 250 || px[i * nc + 2] < 250)
    {
      ++covered;
    }
  }
  return double(covered) / (double(dims[0]) * dims[1]);
}

cw::RenderOptions Options(const cw::CameraParameters& camera)
{
  cw::RenderOptions o;
  o.Width = 400;
  o.Height = 300;
  o.Camera = camera;
  return o;
}

} // namespace

TEST(Render, KneeSampleAnterior)
{
  auto model = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  cw::CameraParameters cam;
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -5, 380, 0 };
  cam.ViewUp = { 0, 0, 1 };
  cam.ViewAngle = 30;
  auto image = cw::RenderModel(model, Options(cam));
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 400);
  ASSERT_EQ(dims[1], 300);
  EXPECT_GT(Coverage(image), 0.10);
  ExpectMatchesBaseline(image, "knee-sample-anterior");
}

TEST(Render, KneeSamplePosteriorMedialElevated)
{
  auto model = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  cw::RenderOptions o = Options(cw::DefaultCamera(model));
  o.Azimuth = 150;
  o.Elevation = 20;
  auto image = cw::RenderModel(model, o);
  EXPECT_GT(Coverage(image), 0.05);
  ExpectMatchesBaseline(image, "knee-sample-posteromedial");
}

TEST(Render, Engine)
{
  const std::string engine =
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  ASSERT_TRUE(std::filesystem::exists(engine))
    << engine << " is missing: install assimp-testmodels (the set-up does)";
  auto model = cw::ReadModel(engine);
  cw::RenderOptions o = Options(cw::DefaultCamera(model));
  o.Azimuth = 35;
  o.Elevation = 25;
  auto image = cw::RenderModel(model, o);
  EXPECT_GT(Coverage(image), 0.05);
  ExpectMatchesBaseline(image, "engine-default-az35-el25");
}

TEST(Render, DifferentCameraDoesNotMatch)
{
  // The comparison can fail: the anterior baseline against a posterior render.
  auto model = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  cw::CameraParameters cam;
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -5, -390, 0 };
  cam.ViewUp = { 0, 0, 1 };
  auto image = cw::RenderModel(model, Options(cam));
  const std::string baseline = std::string(CUTAWAY_BASELINES) + "/knee-sample-anterior.png";
  ASSERT_TRUE(std::filesystem::exists(baseline));
  if (std::getenv("CUTAWAY_UPDATE_BASELINES"))
  {
    GTEST_SKIP() << "updating baselines";
  }
  cw::ImageComparison r = cw::CompareWithBaseline(
    image, CUTAWAY_BASELINES, "knee-sample-anterior", OutputDir + "/negative", 0.15);
  EXPECT_FALSE(r.Passed) << "a posterior view matched the anterior baseline (error " << r.Error
                         << ")";
}

// Issue 7: the part actors' normals brought up to date on a thread pool before the first
// render are the ones each actor computes alone, and only stale filters run.
TEST(Render, PartNormalsOnThreadPoolMatchSerial)
{
  auto model = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  vtkNew<vtkRenderer> pooled, serial;
  cw::AddModelActors(pooled, model);
  cw::AddModelActors(serial, model);
  EXPECT_EQ(cw::UpdatePartNormals(pooled, 4), 18);
  EXPECT_EQ(cw::UpdatePartNormals(pooled, 4), 0) << "all up to date";
  vtkActorCollection* a = pooled->GetActors();
  vtkActorCollection* b = serial->GetActors();
  ASSERT_EQ(a->GetNumberOfItems(), b->GetNumberOfItems());
  for (int i = 0; i < a->GetNumberOfItems(); ++i)
  {
    vtkAlgorithm* pa =
      vtkActor::SafeDownCast(a->GetItemAsObject(i))->GetMapper()->GetInputAlgorithm();
    vtkAlgorithm* sa =
      vtkActor::SafeDownCast(b->GetItemAsObject(i))->GetMapper()->GetInputAlgorithm();
    sa->Update();
    auto* po = vtkPolyData::SafeDownCast(pa->GetOutputDataObject(0));
    auto* so = vtkPolyData::SafeDownCast(sa->GetOutputDataObject(0));
    ASSERT_TRUE(po && so);
    ASSERT_EQ(po->GetNumberOfPoints(), so->GetNumberOfPoints()) << i;
    ASSERT_EQ(po->GetNumberOfPolys(), so->GetNumberOfPolys()) << i;
    vtkDataArray* pn = po->GetPointData()->GetNormals();
    vtkDataArray* sn = so->GetPointData()->GetNormals();
    ASSERT_TRUE(pn && sn);
    for (vtkIdType k = 0; k < pn->GetNumberOfValues(); ++k)
    {
      ASSERT_EQ(pn->GetComponent(k / 3, int(k % 3)), sn->GetComponent(k / 3, int(k % 3)))
        << "part " << i << " value " << k;
    }
  }
  // A changed mesh makes its filter stale again, and only it.
  cw::GetPartMesh(model, 3)->Modified();
  EXPECT_EQ(cw::UpdatePartNormals(pooled, 4), 1);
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
      std::fprintf(stderr, "test_render: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
