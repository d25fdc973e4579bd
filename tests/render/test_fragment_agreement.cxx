// The fragment measurement (one software rasterization, cwFragmentBuffer.h) against the GPU
// measurement (ID renders on llvmpipe, cwVisibilityRenderer.h): the same visibility layers and
// the same occluder edges, visible and alone pixel counts within a few boundary pixels, and
// the ID image of the whole model the same almost everywhere; on the knee sample from two
// views, the engine, and generated shapes (nested shells, a staggered stack of boxes).
#include "cwDisplay.h"
#include "cwFragmentAgreement.h"
#include "cwModelReader.h"

#include <vtkCubeSource.h>
#include <vtkSphereSource.h>

#include <filesystem>

namespace
{
using cwtest::ExpectAgreement;
using cwtest::Orbit;

cw::RawPart Part(const std::string& name, vtkPolyData* mesh)
{
  cw::RawPart p;
  p.Name = name;
  p.Mesh = mesh;
  return p;
}

vtkSmartPointer<vtkPolyData> SphereMesh(double r, double cx = 0)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(r);
  s->SetCenter(cx, 0, 0);
  s->SetThetaResolution(40);
  s->SetPhiResolution(24);
  s->Update();
  return s->GetOutput();
}

vtkSmartPointer<vtkPolyData> BoxMesh(double x, double y, double z, double size)
{
  vtkNew<vtkCubeSource> c;
  c->SetCenter(x, y, z);
  c->SetXLength(size);
  c->SetYLength(size);
  c->SetZLength(size);
  c->Update();
  return c->GetOutput();
}

} // namespace

TEST(FragmentAgreement, KneeSample)
{
  auto model = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  ExpectAgreement(model, Orbit(model, 35, 25), 384, 384, "knee sample, azimuth 35 elevation 25");
  ExpectAgreement(model,
    cw::ReadCamera(std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json"), 400,
    300, "knee sample, anterolateral");
}

TEST(FragmentAgreement, Engine)
{
  const std::string path =
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << path << " is absent (Debian package assimp-testmodels)";
  }
  auto model = cw::ReadModel(path);
  ExpectAgreement(model, Orbit(model, 35, 25), 320, 320, "engine");
}

TEST(FragmentAgreement, NestedShells)
{
  auto model = cw::BuildModel({ Part("inner", SphereMesh(0.4)), Part("outer", SphereMesh(1.5)),
    Part("middle", SphereMesh(0.9)) });
  const cw::CameraParameters c = Orbit(model, 20, 30);
  ExpectAgreement(model, c, 256, 256, "nested shells");
  const cw::OcclusionGraph g = cw::ComputeFragmentGraph(model, c, 256, 256);
  ASSERT_EQ(g.Layers.size(), 3u);
  EXPECT_EQ(g.Layers[0], std::vector<int>{ 1 });
  EXPECT_EQ(g.Layers[2], std::vector<int>{ 0 });
}

TEST(FragmentAgreement, StaggeredBoxes)
{
  // Boxes stepping away from the viewer and sideways: each partly hides the next.
  std::vector<cw::RawPart> parts;
  for (int i = 0; i < 6; ++i)
  {
    parts.push_back(
      Part("box" + std::to_string(i), BoxMesh(0.45 * i, 0.2 * i, -1.2 * i, 1.0 + 0.1 * i)));
  }
  parts.push_back(Part("ball", SphereMesh(0.5, 1.2)));
  auto model = cw::BuildModel(parts);
  cw::CameraParameters c;
  c.Position = { { 0.5, 0.6, 6.0 } };
  c.FocalPoint = { { 1.2, 0.5, -3.0 } };
  c.ViewUp = { { 0, 1, 0 } };
  c.ViewAngle = 35;
  ExpectAgreement(model, c, 300, 200, "staggered boxes");
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_fragment_agreement: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
