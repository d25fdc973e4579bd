// The shared-data suite: real models from ../shared/data (skipped, loudly, when it is absent;
// CI has it). The knee atlas as a folder, as its Slicer scene and as its Open Anatomy
// atlasStructure.json.
#include "cwMeshInfo.h"
#include "cwModelReader.h"
#include "cwPartNames.h"
#include "cwTestUtil.h"

#include <algorithm>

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
  // knee.ctbl is read as the folder's colour table (issue 21); the label map is skipped.
  EXPECT_EQ(all.find("knee.ctbl"), std::string::npos) << all;
  EXPECT_NE(all.find("seg.nrrd: not a mesh file, skipped"), std::string::npos) << all;
  const int acl = cw::FindPart(model, "Model_31_anterior_cruciate_ligament");
  ASSERT_GE(acl, 0);
  EXPECT_EQ(cw::PartDisplayName(model, acl), "anterior cruciate ligament");
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, cw::FindPart(model, "Model_9_infrapatellar_fat_body"), rgb));
  EXPECT_NEAR(rgb[0], 225 / 255.0, 1e-9); // "9 infrapatellar_fat_body 225 230 150 255"
  EXPECT_NEAR(rgb[1], 230 / 255.0, 1e-9);
  EXPECT_NEAR(rgb[2], 150 / 255.0, 1e-9);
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

// Issue 21: the knee atlas's atlasStructure.json — 48 structures, the femur's file not shipped,
// so 47 parts; names, colours and the groups as the file has them (spelled "group",
// "members", "renderOptions", sources "../../Data/..." found by file name below).
TEST(SharedData, KneeAtlasStructureNamesColoursGroups)
{
  CW_REQUIRE_SHARED(atlas, "knee-atlas/atlasStructure.json");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(atlas, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 47u);
  // Structure order of the file; identifiers are the files' names.
  EXPECT_EQ(cw::GetPartName(model, 0), "Model_20_medial_head_gastrocnemius_muscle");
  EXPECT_EQ(cw::PartDisplayName(model, 0), "medial head gastrocnemius muscle");
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 2129746);
  const std::string all = Joined(diag);
  EXPECT_NE(all.find("part 'femur': source file '../../Data/Model_95_femur.vtk' is not there"),
    std::string::npos)
    << all;
  EXPECT_NE(all.find("47 sources are not where the atlas says"), std::string::npos) << all;
  // Every group of the file, with its parts (Bones lost the femur).
  struct G
  {
    const char* Name;
    const char* Path;
    size_t Parts;
  };
  for (const G& g : { G{ "Bones", "Bones", 3 }, G{ "Cartilages", "Cartilages", 4 },
         G{ "Meniscus", "Meniscus", 2 }, G{ "Vascular System", "Vascular System", 7 },
         G{ "Arteries", "Vascular System/Arteries", 4 }, G{ "Veins", "Vascular System/Veins", 3 },
         G{ "Nerves", "Nerves", 4 }, G{ "Tendons", "Tendons", 7 }, G{ "Muscles", "Muscles", 14 },
         G{ "Ligaments", "Ligaments", 5 }, G{ "Fat", "Fat", 1 } })
  {
    const std::vector<int> nodes = cw::FindGroups(model, g.Name);
    ASSERT_EQ(nodes.size(), 1u) << g.Name;
    EXPECT_EQ(cw::GroupPath(model, nodes[0]), g.Path);
    EXPECT_EQ(cw::GroupParts(model, nodes[0]).size(), g.Parts) << g.Name;
  }
  EXPECT_EQ(cw::GroupLabels(model).size(), 11u);
  const int artery = cw::FindPart(model, "Model_71_popliteal_artery");
  ASSERT_GE(artery, 0);
  EXPECT_EQ(
    cw::GetPartGroups(model, artery), (std::vector<std::string>{ "Vascular System", "Arteries" }));
  EXPECT_EQ(cw::PartDisplayName(model, artery), "popliteal artery");
  // "renderOptions": {"color": "rgb(253,98,70)"} (the scene says 0.992157 0.384314 0.27451).
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, artery, rgb));
  EXPECT_NEAR(rgb[0], 253 / 255.0, 1e-9);
  EXPECT_NEAR(rgb[1], 98 / 255.0, 1e-9);
  EXPECT_NEAR(rgb[2], 70 / 255.0, 1e-9);
  const std::vector<int> ligaments = cw::GroupParts(model, cw::FindGroups(model, "ligaments")[0]);
  std::vector<std::string> names;
  for (int i : ligaments)
  {
    names.push_back(cw::PartDisplayName(model, i));
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
    (std::vector<std::string>{ "anterior cruciate ligament", "fibular collateral ligament",
      "patellar ligament", "posterior cruciate ligament", "tibial collateral ligament" }));
  // The folder holding the JSON reads the same (the atlas preferred to the scene beside it).
  cw::Diagnostics folderDiag;
  auto folder = cw::ReadModel(cwtest::SharedData("knee-atlas"), &folderDiag);
  ASSERT_EQ(cw::GetNumberOfParts(folder), 47u);
  EXPECT_EQ(cw::GetPartName(folder, 0), cw::GetPartName(model, 0));
  EXPECT_EQ(Joined(folderDiag).find(".mrml"), std::string::npos) << Joined(folderDiag);
}
