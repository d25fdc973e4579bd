// The cut export folder (io/cwCutExport.h): parts.json maps every part to a readable VTP,
// duplicate and unsafe names get distinct files, the camera round-trips.
#include "cwCutExport.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(CutExport, WritesPartsJsonCameraAndReadableParts)
{
  cwtest::TempDir tmp;
  auto sphere = vtkSmartPointer<vtkSphereSource>::New();
  sphere->Update();
  vtkSmartPointer<vtkPolyData> mesh = sphere->GetOutput();

  cw::CutExport cut;
  cut.Parts = { { "femur", mesh }, { "a/b", mesh }, { "femur", mesh } };
  cut.Removed = { "patella" };
  cut.HasCamera = true;
  cut.Camera.Position = { 1, 2, 3 };
  const std::string dir = (tmp.Path / "export").string();
  cw::WriteCutExport(cut, dir);

  std::ifstream in(fs::path(dir) / "parts.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["parts"].is_object());
  // Duplicate part names collapse to one key (the last); both files exist on disk.
  EXPECT_EQ(j["parts"]["a/b"], "a_b.vtp");
  EXPECT_EQ(j["parts"]["femur"], "femur_2.vtp");
  EXPECT_EQ(j["removed"], nlohmann::json::array({ "patella" }));
  for (const char* f : { "femur.vtp", "femur_2.vtp", "a_b.vtp" })
  {
    auto model = cw::ReadModel((fs::path(dir) / f).string());
    ASSERT_EQ(cw::GetNumberOfParts(model), 1u) << f;
    EXPECT_EQ(cw::GetPartMesh(model, 0)->GetNumberOfCells(), mesh->GetNumberOfCells()) << f;
  }
  const cw::CameraParameters cam = cw::ReadCamera((fs::path(dir) / "camera.json").string());
  EXPECT_DOUBLE_EQ(cam.Position[2], 3.0);
}

TEST(CutExport, UnwritableFolderThrowsWriteError)
{
  cwtest::TempDir tmp;
  const fs::path file = tmp.Path / "plain-file";
  std::ofstream(file) << "x";
  cw::CutExport cut;
  EXPECT_THROW(cw::WriteCutExport(cut, (file / "sub").string()), cw::WriteError);
}
