// vtkCwInsetSolver (Li et al. 2007, 7.2) on a two-box model: a small target box behind a large
// plate, seen from +z. The plate is cut (caps marked "cut_surface"), exactly over the target's
// footprint; the target is untouched; bad parameters are errors, not crashes.
#include "cwCutawayModel.h"
#include "cwModel.h"
#include "vtkCwInsetSolver.h"

#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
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
vtkSmartPointer<vtkPolyData> Triangulated(vtkAlgorithm* source)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(source->GetOutputPort());
  tri->Update();
  return tri->GetOutput();
}

TEST(TouchingParts, FindsAContactAtOnePointOfThousands)
{
  // Issue 24: a sphere of 2,434 points resting on a plate of 4 x 4 cells at one point: only its
  // pole (the second point of vtkSphereSource) lies within the tolerance of the plate, and no
  // point of the plate within it of the sphere. A sample of ~400 points a part missed it.
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-40, -40, 0);
  plane->SetPoint1(40, -40, 0);
  plane->SetPoint2(-40, 40, 0);
  plane->SetResolution(20, 20);
  const auto plate = Triangulated(plane);
  const double tol = 0.02;
  auto sphereAt = [&](double z)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(10);
    sphere->SetThetaResolution(64);
    sphere->SetPhiResolution(40);
    sphere->SetCenter(1.3, 2.6, z); // over the middle of a cell, away from its corners
    return Triangulated(sphere);
  };
  const auto resting = sphereAt(10 + tol / 2); // the pole tol / 2 above the plate
  ASSERT_EQ(resting->GetNumberOfPoints(), 2434);
  ASSERT_NEAR(resting->GetPoint(1)[2], tol / 2, 1e-9); // the south pole
  using Pairs = std::vector<std::pair<int, int>>;
  EXPECT_EQ(cw::TouchingParts({ plate, resting }, tol), (Pairs{ { 0, 1 } }));
  EXPECT_EQ(cw::TouchingParts({ resting, plate }, tol), (Pairs{ { 0, 1 } }));
  // Lifted to 2 tol: apart.
  EXPECT_TRUE(cw::TouchingParts({ plate, sphereAt(10 + 2 * tol) }, tol).empty());
  // Sunk 0.3 into the plate: the surfaces cross with no point of either within the tolerance
  // of the other (the nearest sphere ring 0.024 below, plate corners 0.12 away).
  EXPECT_EQ(cw::TouchingParts({ plate, sphereAt(10 - 0.3) }, tol), (Pairs{ { 0, 1 } }));
  // An empty or missing part touches nothing.
  EXPECT_TRUE(cw::TouchingParts({ plate, nullptr, vtkNew<vtkPolyData>().Get() }, tol).empty());
}

TEST(ApplyCutaway, RemovesASmallComponentTheCutsSeparated)
{
  // Issue 24, positive test of the small-component removal: a slab (the target), a post on
  // it and a cap on the post; the post is cut away whole, so the cap (4 / 2000 of the model's
  // box) is loose and removed; below the volume fraction it stays; protected it stays, marked.
  std::vector<cw::RawPart> parts(3);
  parts[0].Name = "slab";
  parts[0].Mesh = Cube(-10, 10, -10, 10, 0, 2);
  parts[1].Name = "post";
  parts[1].Mesh = Cube(-1, 1, -1, 1, 2, 4);
  parts[2].Name = "cap";
  parts[2].Mesh = Cube(-1, 1, -1, 1, 4, 5);
  auto model = cw::BuildModel(parts);
  std::vector<cw::PartMapping> mappings;
  mappings.emplace_back(BoxRig("slab", { { -10, 10, -10, 10, 0, 2 } }));
  mappings.emplace_back(BoxRig("post", { { -1, 1, -1, 1, 2, 4 } }));
  mappings.emplace_back(BoxRig("cap", { { -1, 1, -1, 1, 4, 5 } }));
  cw::CutawayState state;
  state.Cuts.resize(3);
  state.Cuts[1].Removed = true;

  const cw::CutawayModel cut = cw::ApplyCutaway(model, mappings, state, { 0 });
  EXPECT_EQ(cut.Removed, (std::vector<char>{ 0, 1, 1 }));
  EXPECT_EQ(cut.CutLoose, (std::vector<char>{ 0, 0, 1 })); // the slab is large: not loose
  EXPECT_EQ(cw::GetPartMesh(cut.Model, 2)->GetNumberOfCells(), 0);
  EXPECT_GT(cw::GetPartMesh(cut.Model, 0)->GetNumberOfCells(), 0);

  cw::CutawayModelParameters small;
  small.LooseVolumeFraction = 0.001; // the cap is 0.002 of the model's box
  const cw::CutawayModel kept = cw::ApplyCutaway(model, mappings, state, { 0 }, small);
  EXPECT_EQ(kept.Removed, (std::vector<char>{ 0, 1, 0 }));
  EXPECT_EQ(kept.CutLoose, (std::vector<char>{ 0, 0, 0 }));

  const cw::CutawayModel guarded = cw::ApplyCutaway(model, mappings, state, { 0, 2 });
  EXPECT_EQ(guarded.Removed, (std::vector<char>{ 0, 1, 0 }));
  EXPECT_EQ(guarded.CutLoose, (std::vector<char>{ 0, 0, 1 }));

  // Without the cut nothing is loose: the parts were one component and still are.
  const cw::CutawayModel whole =
    cw::ApplyCutaway(model, mappings, cw::CutawayState{ std::vector<cw::PartCut>(3) }, { 0 });
  EXPECT_EQ(whole.Removed, (std::vector<char>{ 0, 0, 0 }));
}
} // namespace
