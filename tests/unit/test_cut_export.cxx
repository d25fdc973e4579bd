// The cut export folder (io/cwCutExport.h): parts.json maps every part to a readable VTP,
// duplicate and unsafe names get distinct files, the camera round-trips.
#include "cwCutExport.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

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

// An exported cut reads back with its cut-surface flags on the right triangles, through the
// degenerate-triangle removal and polygon triangulation of cw::ReadModel.
TEST(CutExport, CutSurfaceFlagsSurviveTheRoundTrip)
{
  cwtest::TempDir tmp;
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  const double p[6][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 }, { 2, 0, 0 },
    { 2, 1, 0 } };
  for (const auto& q : p)
  {
    points->InsertNextPoint(q);
  }
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType t0[3] = { 0, 1, 2 }, degenerate[3] = { 1, 1, 3 }, quad[4] = { 1, 4, 5, 3 };
  polys->InsertNextCell(3, t0);
  polys->InsertNextCell(3, degenerate);
  polys->InsertNextCell(4, quad);
  mesh->SetPolys(polys);
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("cut_surface");
  flags->InsertNextValue(0);
  flags->InsertNextValue(1);
  flags->InsertNextValue(1);
  mesh->GetCellData()->AddArray(flags);

  cw::CutExport cut;
  cut.Parts = { { "piece", mesh } };
  cw::WriteCutExport(cut, tmp.File("export"));
  auto model = cw::ReadModel(tmp.File("export/piece.vtp"));
  vtkPolyData* back = cw::GetPartMesh(model, 0);
  ASSERT_EQ(back->GetNumberOfPolys(), 3); // t0 + the quad's two triangles
  vtkDataArray* read = back->GetCellData()->GetArray("cut_surface");
  ASSERT_NE(read, nullptr);
  ASSERT_EQ(read->GetNumberOfTuples(), 3);
  EXPECT_EQ(read->GetTuple1(0), 0);
  EXPECT_EQ(read->GetTuple1(1), 1);
  EXPECT_EQ(read->GetTuple1(2), 1);
}
