// The wrappable twins of the setters and getters that take cw:: types (issue 20): what the
// Python module calls instead of SetStroke(cw::Stroke), SetRig(cw::Rig), SetMapping(
// cw::RigPart), GetResult(), GetDescriptor(). Each must give the C++ call's result, and bad
// text must be an error naming the problem that leaves the filter as it was. (The Python side
// is examples/python; these also run under the sanitizers, which Python cannot.)
#include "cwRig.h"
#include "cwSsdDescriptor.h"
#include "cwStroke.h"
#include "vtkCwCuttingVolumeSource.h"
#include "vtkCwInsetSolver.h"
#include "vtkCwOptimalAligner.h"
#include "vtkCwScissorCut.h"
#include "vtkCwSsdDescriptor.h"

#include <gtest/gtest.h>

#include <vtkCallbackCommand.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTable.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>

#include <sstream>
#include <string>
#include <vector>

namespace
{

/// The ErrorEvent messages of one object.
struct ErrorLog
{
  std::vector<std::string> Messages;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorLog(vtkObject* o)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* text)
      { static_cast<ErrorLog*>(self)->Messages.emplace_back(static_cast<const char*>(text)); });
    o->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
  bool Said(const std::string& words) const
  {
    return !this->Messages.empty() && this->Messages.back().find(words) != std::string::npos;
  }
};

std::string Printed(vtkObject* o)
{
  std::ostringstream s;
  o->Print(s);
  return s.str();
}

cw::Rig TwoBoxRig()
{
  cw::Rig rig;
  rig.Model = "two boxes";
  for (const char* name : { "femur", "patella" })
  {
    cw::RigPart p;
    p.Name = name;
    p.Type = cw::PartType::Box;
    p.HasFrame = true;
    p.Frame.ExtentMin = { { -1, -1, -1 } };
    p.Frame.ExtentMax = { { 1, 1, 1 } };
    rig.Parts.push_back(p);
  }
  return rig;
}

} // namespace

TEST(WrappedApi, StrokeJsonIsTheStrokeAndBadJsonNamesTheField)
{
  cw::Stroke stroke;
  stroke.Camera.Position = { { 1, 2, 9 } };
  stroke.Width = 320;
  stroke.Height = 200;
  stroke.Points = { { { 10, 20 } }, { { 30, 40 } } };
  stroke.Radius = 7;
  vtkNew<vtkCwScissorCut> cut;
  ErrorLog errors(cut);
  EXPECT_FALSE(cut->SetStrokeJson("{\"size\": [1, 2]"));
  EXPECT_FALSE(cut->HasStroke());
  EXPECT_EQ(errors.Messages.size(), 1u);

  const std::string json = cw::StrokeToJson(stroke);
  const vtkMTimeType before = cut->GetMTime();
  ASSERT_TRUE(cut->SetStrokeJson(json.c_str()));
  EXPECT_GT(cut->GetMTime(), before);
  EXPECT_EQ(cw::StrokeToJson(cut->GetStroke()), json);

  std::string negative = json;
  const std::size_t at = negative.find("\"radius\": 7");
  ASSERT_NE(at, std::string::npos) << json;
  negative.replace(at, 11, "\"radius\": -7");
  EXPECT_FALSE(cut->SetStrokeJson(negative.c_str()));
  EXPECT_TRUE(errors.Said("radius")) << errors.Messages.back();
  EXPECT_EQ(cw::StrokeToJson(cut->GetStroke()), json); // unchanged
  EXPECT_FALSE(cut->AddOverDrawStrokeJson(nullptr));
  EXPECT_EQ(cut->GetNumberOfOverDrawStrokes(), 0);
  EXPECT_TRUE(cut->AddOverDrawStrokeJson(json.c_str()));
  EXPECT_EQ(cut->GetNumberOfOverDrawStrokes(), 1);
}

TEST(WrappedApi, InsetSolverTakesRigCameraAndTargetsAsTextAndNumbers)
{
  vtkNew<vtkCwInsetSolver> solver;
  ErrorLog errors(solver);
  EXPECT_FALSE(solver->SetRigJson("{\"version\": 2, \"parts\": [{\"name\": 3}]}"));
  EXPECT_EQ(errors.Messages.size(), 1u);
  EXPECT_NE(Printed(solver).find("Rig: 0 parts"), std::string::npos);
  ASSERT_TRUE(solver->SetRigJson(cw::RigToJson(TwoBoxRig()).c_str()));
  EXPECT_NE(Printed(solver).find("Rig: 2 parts"), std::string::npos);

  const double position[3] = { 1, 2, 3 }, focal[3] = { 0, 0, 0 }, up[3] = { 0, 0, 1 };
  solver->SetCamera(position, focal, up, 25);
  EXPECT_NE(Printed(solver).find("Camera position: 1 2 3"), std::string::npos);
  EXPECT_TRUE(solver->SetCameraJson(
    "{\"position\":[4,5,6],\"focal_point\":[0,0,0],\"view_up\":[0,1,0],\"view_angle\":30}"));
  EXPECT_NE(Printed(solver).find("Camera position: 4 5 6"), std::string::npos);
  EXPECT_FALSE(solver->SetCameraJson("{\"position\":[4,5]}"));
  EXPECT_TRUE(errors.Said("position")) << errors.Messages.back();
  EXPECT_NE(Printed(solver).find("Camera position: 4 5 6"), std::string::npos);

  solver->AddTarget("femur");
  solver->AddTarget("patella");
  EXPECT_EQ(solver->GetNumberOfTargets(), 2);
  EXPECT_NE(Printed(solver).find("Targets: femur patella"), std::string::npos);
  const vtkMTimeType before = solver->GetMTime();
  solver->RemoveAllTargets();
  EXPECT_EQ(solver->GetNumberOfTargets(), 0);
  EXPECT_GT(solver->GetMTime(), before);
}

TEST(WrappedApi, CuttingVolumeMappingByPartNameFromRigJson)
{
  const std::string json = cw::RigToJson(TwoBoxRig());
  vtkNew<vtkCwCuttingVolumeSource> volume;
  ErrorLog errors(volume);
  ASSERT_TRUE(volume->SetMappingFromRigJson(json.c_str(), "patella"));
  EXPECT_EQ(volume->GetMapping().Name, "patella");
  EXPECT_FALSE(volume->SetMappingFromRigJson(json.c_str(), "tibia"));
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_TRUE(errors.Said("'tibia'") && errors.Said("femur, patella")) << errors.Messages[0];
  EXPECT_EQ(volume->GetMapping().Name, "patella");
  EXPECT_FALSE(volume->SetMappingFromRigJson("[", "femur"));
  EXPECT_EQ(errors.Messages.size(), 2u);
  volume->SetRange(0.5, 1, 0, 1, 0, 1);
  volume->Update();
  EXPECT_GT(volume->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(errors.Messages.size(), 2u);
}

TEST(WrappedApi, AlignerMatrixAsVtkMatrix4x4)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.3, 0, 0);
  vtkNew<vtkTransform> shift;
  shift->Translate(1, 2, 3);
  shift->Scale(3, 1, 0.5); // an ellipsoid: PCA finds its axes
  vtkNew<vtkTransformPolyDataFilter> source;
  source->SetInputConnection(sphere->GetOutputPort());
  source->SetTransform(shift);
  vtkNew<vtkCwOptimalAligner> aligner;
  aligner->SetInputConnection(source->GetOutputPort());
  aligner->SetTargetConnection(source->GetOutputPort());
  aligner->SetMethodToPCA();
  aligner->Update();
  vtkNew<vtkMatrix4x4> m;
  m->Zero();
  aligner->GetMatrix(m);
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_EQ(m->GetElement(i / 4, i % 4), aligner->GetMatrix()[i]) << i;
  }
  aligner->GetMatrix(nullptr); // no crash
}

TEST(WrappedApi, SsdDistanceOfOutputTablesIsTheKernelsAndBadTablesAreErrors)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSphereSource> bumpy;
  bumpy->SetThetaResolution(5);
  bumpy->SetPhiResolution(4);
  vtkNew<vtkCwSsdDescriptor> a, b, c;
  for (auto* d : { a.Get(), b.Get(), c.Get() })
  {
    d->SetGridSize(16);
    d->SetTwiceRmsRadius(8);
  }
  c->SetGridSize(32);
  a->SetInputConnection(sphere->GetOutputPort());
  b->SetInputConnection(bumpy->GetOutputPort());
  c->SetInputConnection(bumpy->GetOutputPort());
  a->Update();
  b->Update();
  c->Update();
  ErrorLog errors(a);
  const double d = a->ComputeDistance(a->GetOutput(), b->GetOutput());
  EXPECT_GT(d, 0.0);
  EXPECT_DOUBLE_EQ(d, cw::SsdDistance(a->GetDescriptor(), b->GetDescriptor()).Distance);
  EXPECT_NEAR(a->ComputeDistance(b->GetOutput(), b->GetOutput()), 0.0, 0.1 * d);
  EXPECT_TRUE(errors.Messages.empty());

  EXPECT_EQ(a->ComputeDistance(a->GetOutput(), c->GetOutput()), -1.0);
  EXPECT_TRUE(errors.Said("grid 16 and 32")) << errors.Messages.back();
  vtkNew<vtkTable> empty;
  EXPECT_EQ(a->ComputeDistance(empty, b->GetOutput()), -1.0);
  EXPECT_TRUE(errors.Said("first table")) << errors.Messages.back();
  EXPECT_EQ(a->ComputeDistance(b->GetOutput(), nullptr), -1.0);
  EXPECT_TRUE(errors.Said("second table")) << errors.Messages.back();
}

// ParaView sets every text property's default when it makes a proxy, an empty string for the
// stroke and the rig (paraview/plugin/cwFilters.xml): empty text means "none yet", as a new
// filter has, with no error; running without one is then the error it always was.
TEST(WrappedApi, EmptyJsonForgetsTheStrokeAndTheMapping)
{
  cw::Stroke stroke;
  stroke.Width = 320;
  stroke.Height = 200;
  stroke.Points = { { { 10, 20 } }, { { 30, 40 } } };
  stroke.Radius = 7;
  vtkNew<vtkCwScissorCut> cut;
  ErrorLog cutErrors(cut);
  EXPECT_TRUE(cut->SetStrokeJson(""));
  EXPECT_FALSE(cut->HasStroke());
  ASSERT_TRUE(cut->SetStrokeJson(cw::StrokeToJson(stroke).c_str()));
  const vtkMTimeType withStroke = cut->GetMTime();
  EXPECT_TRUE(cut->SetStrokeJson(nullptr));
  EXPECT_FALSE(cut->HasStroke());
  EXPECT_GT(cut->GetMTime(), withStroke);
  EXPECT_TRUE(cutErrors.Messages.empty());

  const std::string json = cw::RigToJson(TwoBoxRig());
  vtkNew<vtkCwCuttingVolumeSource> volume;
  ErrorLog errors(volume);
  EXPECT_TRUE(volume->SetMappingFromRigJson("", ""));
  EXPECT_FALSE(volume->HasMapping());
  EXPECT_TRUE(errors.Messages.empty());
  ASSERT_TRUE(volume->SetMappingFromRigJson(json.c_str(), "femur"));
  EXPECT_TRUE(volume->HasMapping());
  volume->Update();
  EXPECT_GT(volume->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_TRUE(volume->SetMappingFromRigJson(nullptr, "femur"));
  EXPECT_FALSE(volume->HasMapping());
  EXPECT_NE(Printed(volume).find("Mapping: (none)"), std::string::npos);
  volume->Update(); // no mapping: an error, an empty output
  ASSERT_EQ(errors.Messages.size(), 1u);
  EXPECT_TRUE(errors.Said("no mapping")) << errors.Messages[0];
  EXPECT_EQ(volume->GetOutput()->GetNumberOfCells(), 0);
}
