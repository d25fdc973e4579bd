// The shared-data suite: real models from ../shared/data (skipped, loudly, when it is absent;
// CI has it). The knee atlas as a folder and as its Slicer scene.
#include "cwMeshInfo.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

namespace
{

std::string Joined(const cw::Diagnostics& diag)
{
  std::string all;
  for (const auto& w : diag.Warnings)
  {
    all += w + "\n";
  }
  return all;
}

} // namespace

TEST(SharedData, KneeAtlasFolderHas47Parts)
{
  CW_REQUIRE_SHARED(dir, "knee-atlas/Data");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(dir, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 47u);
  EXPECT_EQ(cw::GetPartName(model, 0), "Model_12_vastus_lateralis_muscle"); // sorted by file
  EXPECT_GE(cw::FindPart(model, "Model_96_tibia"), 0);
  const std::string all = Joined(diag);
  EXPECT_NE(all.find("knee.ctbl: not a mesh file, skipped"), std::string::npos) << all;
  EXPECT_NE(all.find("seg.nrrd: not a mesh file, skipped"), std::string::npos) << all;
  // The files hold 399,114 triangle strips, which make 2,129,746 triangles (after 122
  // degenerate ones are dropped).
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 2129746);
}

TEST(SharedData, KneeAtlasSceneNamesColoursHierarchy)
{
  CW_REQUIRE_SHARED(scene, "knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(scene, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 47u);
  EXPECT_EQ(cw::GetPartName(model, 0), "Model_9_infrapatellar_fat_body"); // scene order
  const int artery = cw::FindPart(model, "Model_71_popliteal_artery");
  ASSERT_GE(artery, 0);
  EXPECT_EQ(
    cw::GetPartGroups(model, artery), (std::vector<std::string>{ "Vascular System", "Arteries" }));
  double rgb[3];
  ASSERT_TRUE(
    cw::GetPartColor(model, cw::FindPart(model, "Model_12_vastus_lateralis_muscle"), rgb));
  EXPECT_NEAR(rgb[0], 0.901961, 1e-6);
  EXPECT_NEAR(rgb[1], 0.490196, 1e-6);
  const std::string all = Joined(diag);
  // The femur's file is not shipped; nor are the MRI volume and scene-view snapshots.
  EXPECT_NE(all.find("part 'Model_95_femur': model file 'Data/Model_95_femur.vtk' is not there"),
    std::string::npos)
    << all;
  EXPECT_NE(all.find("'Data/I.nrrd', which is not there"), std::string::npos) << all;
  EXPECT_NE(all.find(".png', which is not there"), std::string::npos) << all;
  EXPECT_NE(all.find("non-model data 'Data/seg.nrrd'"), std::string::npos) << all;
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 2129746);
  int closed = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    closed += cw::IsClosedSurface(cw::GetPartMesh(model, i)) ? 1 : 0;
  }
  EXPECT_EQ(closed, 12);
}
