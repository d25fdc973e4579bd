// vtkCwInsetSolver (Li et al. 2007, 7.2) on a two-box model: a small target box behind a large
// plate, seen from +z. The plate is cut (caps marked "cut_surface"), exactly over the target's
// footprint; the target is untouched; bad parameters are errors, not crashes.
#include "cwModel.h"
#include "vtkCwInsetSolver.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

namespace
{
struct ErrorCount : vtkCommand
{
  static ErrorCount* New() { return new ErrorCount; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

vtkSmartPointer<vtkPolyData> Cube(double x0, double x1, double y0, double y1, double z0, double z1)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(x0, x1, y0, y1, z0, z1);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(cube->GetOutputPort());
  tri->Update();
  return tri->GetOutput();
}

cw::RigPart BoxRig(const std::string& name, const std::array<double, 6>& b)
{
  cw::RigPart p;
  p.Name = name;
  p.Type = cw::PartType::Box;
  p.HasFrame = true;
  p.Frame.ExtentMin = { { b[0], b[2], b[4] } };
  p.Frame.ExtentMax = { { b[1], b[3], b[5] } };
  return p;
}

TEST(InsetSolverFilter, CutsThePlateInFrontOfTheTarget)
{
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "plate";
  parts[0].Mesh = Cube(-4, 4, -4, 4, 2, 3);
  parts[1].Name = "target";
  parts[1].Mesh = Cube(-1, 1, -1, 1, -1, 1);
  auto model = cw::BuildModel(parts);
  cw::Rig rig;
  rig.Parts = { BoxRig("plate", { { -4, 4, -4, 4, 2, 3 } }),
    BoxRig("target", { { -1, 1, -1, 1, -1, 1 } }) };
  cw::CameraParameters camera;
  camera.Position = { { 0, 0, 40 } };
  camera.FocalPoint = { { 0, 0, 0 } };
  camera.ViewUp = { { 0, 1, 0 } };

  vtkNew<vtkCwInsetSolver> solver;
  solver->SetInputDataObject(model);
  solver->SetRig(rig);
  solver->SetCamera(camera);
  solver->SetTargets({ "target" });
  solver->SetWidth(200);
  solver->SetHeight(200);
  solver->SetRayStride(2);
  vtkNew<ErrorCount> errors;
  solver->AddObserver(vtkCommand::ErrorEvent, errors);
  solver->Update();
  EXPECT_EQ(errors->Count, 0);
  auto* out = solver->GetOutput();
  ASSERT_EQ(cw::GetNumberOfParts(out), 2u);
  const cw::PartCut& plate = solver->GetSolution().Final.Cuts[0];
  ASSERT_TRUE(plate.Open);
  EXPECT_FALSE(solver->GetSolution().Final.Cuts[1].Open);
  // The opening covers the target's footprint (x, y in [-1, 1] of [-4, 4]) with a margin of
  // a few rays, no more, and goes through the plate (w over all of [0, 1]).
  EXPECT_LE(plate.Range.U0, 3.0 / 8.0);
  EXPECT_GE(plate.Range.U0, 2.5 / 8.0);
  EXPECT_GE(plate.Range.U1, 5.0 / 8.0);
  EXPECT_LE(plate.Range.U1, 5.5 / 8.0);
  EXPECT_DOUBLE_EQ(plate.Range.W0, 0.0);
  EXPECT_DOUBLE_EQ(plate.Range.W1, 1.0);
  vtkPolyData* cutPlate = cw::GetPartMesh(out, 0);
  vtkDataArray* caps = cutPlate->GetCellData()->GetArray("cut_surface");
  ASSERT_NE(caps, nullptr);
  EXPECT_GT(caps->GetRange()[1], 0.5);
  EXPECT_EQ(cw::GetPartMesh(out, 1)->GetNumberOfCells(), parts[1].Mesh->GetNumberOfCells());
  EXPECT_FALSE(solver->GetCutModel().Removed[0]);
  EXPECT_FALSE(solver->GetCutModel().CutLoose[1]); // already apart in the uncut model

  // An unknown target is an error, not a crash.
  solver->SetTargets({ "nosuch" });
  solver->Update();
  EXPECT_EQ(errors->Count, 1);
}
} // namespace
