// The fragment measurement (one software rasterization, cwFragmentBuffer.h) against the GPU
// measurement (ID renders on llvmpipe, cwVisibilityRenderer.h): the same visibility layers and
// the same occluder edges, visible and alone pixel counts within a few boundary pixels, and
// the ID image of the whole model the same almost everywhere; on the knee sample from two
// views, the engine, and generated shapes (nested shells, a staggered stack of boxes).
#include "cwDisplay.h"
#include "cwModel.h"
#include "cwModelFragments.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwVisibilityRenderer.h"

#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>

namespace
{

/// Both measurements of model from camera; expects the same graph.
void ExpectAgreement(vtkPartitionedDataSetCollection* model, const cw::CameraParameters& camera,
  int width, int height, const std::string& what)
{
  SCOPED_TRACE(what);
  cw::VisibilityRenderer gpu(model, camera, width, height);
  const cw::OcclusionGraph a = cw::ComputeOcclusionGraph(gpu);
  cw::FragmentBufferParameters raster;
  raster.Width = width;
  raster.Height = height;
  cw::FragmentVisibility fragments(cw::ModelRasterMeshes(model), camera, raster);
  const cw::OcclusionGraph b = cw::ComputeOcclusionGraph(fragments);

  EXPECT_EQ(a.Layers, b.Layers);
  std::set<std::pair<int, int>> ea, eb;
  for (const auto& e : a.Edges)
  {
    ea.insert({ e.Occluder, e.Occluded });
  }
  for (const auto& e : b.Edges)
  {
    eb.insert({ e.Occluder, e.Occluded });
  }
  EXPECT_EQ(ea, eb);
  // Pixel counts differ only along silhouettes (the two rasterizers snap vertices
  // to subpixel grids differently): at most 0.5% of a part's pixels, or 3 pixels.
  for (int p = 0; p < a.NumberOfParts(); ++p)
  {
    const double tolA = std::max(3.0, 0.005 * a.AlonePixels[p]);
    EXPECT_NEAR(a.AlonePixels[p], b.AlonePixels[p], tolA) << cw::GetPartName(model, p);
    const double tolV = std::max(3.0, 0.005 * a.VisiblePixels[p]);
    EXPECT_NEAR(a.VisiblePixels[p], b.VisiblePixels[p], tolV) << cw::GetPartName(model, p);
  }
  std::vector<int> all(a.NumberOfParts());
  for (size_t i = 0; i < all.size(); ++i)
  {
    all[i] = static_cast<int>(i);
  }
  const std::vector<int> ia = gpu.Render(all).Ids, ib = fragments.Render(all).Ids;
  ASSERT_EQ(ia.size(), ib.size());
  long same = 0, covered = 0;
  for (size_t k = 0; k < ia.size(); ++k)
  {
    same += ia[k] == ib[k];
    covered += ia[k] >= 0 || ib[k] >= 0;
  }
  ASSERT_GT(covered, 0);
  const long differ = static_cast<long>(ia.size()) - same;
  EXPECT_LE(differ, 0.001 * covered) << differ << " of " << covered << " pixels differ";
  std::printf("%s: %zu layers, %zu edges, %ld of %ld covered pixels differ\n", what.c_str(),
    b.Layers.size(), b.Edges.size(), differ, covered);
}

cw::CameraParameters Orbit(vtkPartitionedDataSetCollection* model, double az, double el)
{
  vtkNew<vtkRenderer> renderer;
  return cw::ApplyCamera(renderer, cw::DefaultCamera(model), az, el);
}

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
