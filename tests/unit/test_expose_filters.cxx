// The expose session as VTK filters (issue 19, item 5): vtkCwViewSelectionFilter ranks views as
// cwcli::ExposeSession::SelectViews does, and vtkCwExposeFilter gives the cut model the session
// gives (the same points and triangles). The model is analytic: a unit cube (the target) inside
// an open box of side 4 (the shell: five walls, the +y side open). Seen from +y nothing covers
// the target; from -y or +x the shell's wall does. Bad inputs are errors, never crashes;
// progress is reported monotonically; AbortExecute cancels and a re-run completes; a given
// camera is kept bit for bit; each run's progress starts with the filter's own text; the
// filters' rule for a run that threw (cw::FailRun, io/cwAlgorithmRun.h).
#include "cwAlgorithmRun.h"
#include "cwExpose.h"
#include "cwModel.h"
#include "cwRigModel.h"
#include "vtkCwExposeFilter.h"
#include "vtkCwRigFilter.h"
#include "vtkCwViewSelectionFilter.h"

#include "cwMeshCompare.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <vtkAbstractArray.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTriangleFilter.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

namespace
{
using cwtest::ExpectSameMesh;

constexpr int Pixels = 128; // small: the filters' plumbing and the kernels' answers

/// Counts the events it observes (errors, warnings); on the filter and on its executive, so a
/// failed run prints nothing.
struct EventCount : vtkCommand
{
  static EventCount* New() { return new EventCount; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

struct Observed
{
  vtkNew<EventCount> Errors, Warnings;
  explicit Observed(vtkAlgorithm* a)
  {
    for (vtkObject* o : { static_cast<vtkObject*>(a), static_cast<vtkObject*>(a->GetExecutive()) })
    {
      o->AddObserver(vtkCommand::ErrorEvent, this->Errors);
      o->AddObserver(vtkCommand::WarningEvent, this->Warnings);
    }
  }
};

/// Every ProgressEvent's GetProgress(), and an abort at event AbortAt (0: never).
struct ProgressLog : vtkCommand
{
  static ProgressLog* New() { return new ProgressLog; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    auto* a = static_cast<vtkAlgorithm*>(caller);
    this->Values.push_back(a->GetProgress());
    if (static_cast<int>(this->Values.size()) == this->AbortAt)
    {
      a->AbortExecuteOn();
    }
  }
  std::vector<double> Values;
  int AbortAt = 0;
};

/// Triangles of a grid on the face of the box [-h, h]^3 where coordinate axis is at side
/// (+1 or -1), n x n quads, wound outwards.
void AddWall(vtkPoints* points, vtkCellArray* polys, int axis, double side, double h, int n)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const vtkIdType base = points->GetNumberOfPoints();
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      double p[3];
      p[axis] = side * h;
      p[u] = -h + 2.0 * h * i / n;
      p[v] = -h + 2.0 * h * j / n;
      points->InsertNextPoint(p);
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType a = base + j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const vtkIdType t0[3] = { a, b, c }, t1[3] = { a, c, d };
      const vtkIdType s0[3] = { a, c, b }, s1[3] = { a, d, c };
      polys->InsertNextCell(3, side > 0 ? t0 : s0);
      polys->InsertNextCell(3, side > 0 ? t1 : s1);
    }
  }
}

/// The open box of side 4 around the origin: every wall but the +y one.
vtkSmartPointer<vtkPolyData> OpenBox()
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double side : { -1.0, 1.0 })
    {
      if (!(axis == 1 && side > 0))
      {
        AddWall(points, polys, axis, side, 2.0, 6);
      }
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

vtkSmartPointer<vtkPolyData> UnitCube()
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5);
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(cube->GetOutputPort());
  tri->Update();
  return tri->GetOutput();
}

vtkSmartPointer<vtkPartitionedDataSetCollection> BoxInShell()
{
  std::vector<cw::RawPart> raw(2);
  raw[0].Name = "shell";
  raw[0].Mesh = OpenBox();
  raw[1].Name = "target";
  raw[1].Mesh = UnitCube();
  return cw::BuildModel(raw);
}

cw::RigPart BoxRig(const std::string& name, double h)
{
  cw::RigPart p;
  p.Name = name;
  p.Type = cw::PartType::Box;
  p.HasFrame = true;
  p.Frame.ExtentMin = { { -h, -h, -h } };
  p.Frame.ExtentMax = { { h, h, h } };
  return p;
}

cw::RigView View(const std::string& name, double x, double y, double z)
{
  cw::RigView v;
  v.Name = name;
  v.Camera.Position = { { x, y, z } };
  v.Camera.FocalPoint = { { 0, 0, 0 } };
  v.Camera.ViewUp = { { 0, 0, 1 } };
  return v;
}

/// Box mappings on both parts; three saved views: through the open side, the back wall, a side.
cw::Rig BoxInShellRig()
{
  cw::Rig rig;
  rig.Model = "box in shell";
  rig.Parts = { BoxRig("shell", 2.0), BoxRig("target", 0.5) };
  rig.Views = { View("back", 0, -30, 0), View("open", 0, 30, 0), View("side", 30, 0, 0) };
  return rig;
}

int Column(vtkTable* t, const char* name)
{
  for (vtkIdType c = 0; c < t->GetNumberOfColumns(); ++c)
  {
    if (std::string(t->GetColumnName(c)) == name)
    {
      return static_cast<int>(c);
    }
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

double Value(vtkTable* t, vtkIdType row, const char* column)
{
  return t->GetValue(row, Column(t, column)).ToDouble();
}

std::string Text(vtkTable* t, vtkIdType row, const char* column)
{
  return t->GetValue(row, Column(t, column)).ToString();
}

/// The table's views (by name) in rank order, the ranked ones only.
void ExpectSameRanking(
  vtkTable* table, const cwcli::ViewSelection& kernel, const std::vector<cwcli::ExposeView>& views)
{
  ASSERT_EQ(table->GetNumberOfRows(), static_cast<vtkIdType>(views.size()));
  for (size_t k = 0; k < kernel.Order.size(); ++k)
  {
    const int v = kernel.Order[k];
    EXPECT_EQ(Value(table, k, "rank"), k + 1.0);
    EXPECT_EQ(Text(table, k, "name"), views[v].Name);
    EXPECT_EQ(Value(table, k, "view"), v);
    EXPECT_EQ(Value(table, k, "energy"), kernel.Energies[v].Energy);
    EXPECT_EQ(Value(table, k, "target_pixels"), kernel.Energies[v].TargetPixels);
  }
  for (vtkIdType k = kernel.Order.size(); k < table->GetNumberOfRows(); ++k)
  {
    EXPECT_EQ(Value(table, k, "rank"), 0.0) << "never chosen";
  }
}

} // namespace

TEST(ViewSelectionFilter, RanksTheOpenSideFirstAsTheSession)
{
  auto model = BoxInShell();
  const cw::Rig rig = BoxInShellRig();
  vtkNew<vtkCwViewSelectionFilter> filter;
  Observed events(filter);
  filter->SetInputDataObject(model);
  filter->SetRigJson(cw::RigToJson(rig).c_str()); // the wrappable way: the rig file's text
  filter->AddTarget("target");
  filter->SetWidth(Pixels);
  filter->SetHeight(Pixels);
  vtkNew<ProgressLog> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  EXPECT_EQ(events.Errors->Count, 0) << filter->GetLastError();
  vtkTable* table = filter->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 3);

  // Analytic: through the open side nothing covers the target (o_v = 0); through the back
  // wall or a side wall, the shell does (o_v = 1).
  EXPECT_EQ(Text(table, 0, "name"), "open");
  EXPECT_EQ(Value(table, 0, "rank"), 1.0);
  EXPECT_EQ(Value(table, 0, "mean_occluders"), 0.0);
  EXPECT_GT(Value(table, 0, "visible:target"), 0.0);
  EXPECT_EQ(Value(table, 0, "targets_visible"), 1.0);
  EXPECT_DOUBLE_EQ(
    vtkDataArray::SafeDownCast(table->GetColumnByName("position"))->GetComponent(0, 1), 30.0);
  for (vtkIdType row = 1; row < 3; ++row)
  {
    EXPECT_EQ(Value(table, row, "mean_occluders"), 1.0) << Text(table, row, "name");
    EXPECT_EQ(Value(table, row, "visible:target"), 0.0) << Text(table, row, "name");
    EXPECT_GT(Value(table, row, "energy"), Value(table, 0, "energy"));
  }

  // The kernel (`cutaway expose`'s session) ranks them so, number for number.
  cwcli::ExposeOptions options;
  options.Width = options.Height = Pixels;
  cwcli::ExposeSession session(model, rig, options);
  const cwcli::ViewSelection kernel = session.SelectViews({ cw::FindPart(model, "target") });
  ExpectSameRanking(table, kernel, session.Views());

  // Progress: several events, never going back, ending at 1.
  ASSERT_GT(progress->Values.size(), 1u);
  for (size_t k = 1; k < progress->Values.size(); ++k)
  {
    EXPECT_GE(progress->Values[k], progress->Values[k - 1]) << "event " << k;
  }
  EXPECT_EQ(progress->Values.back(), 1.0);
}

TEST(ViewSelectionFilter, RigFilterPipelineRanksTheCandidateViewsAsTheSession)
{
  // model -> vtkCwRigFilter -> vtkCwViewSelectionFilter: the rig comes as field data, it has
  // no views, so the 14 candidate views are ranked.
  auto model = BoxInShell();
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(model);
  vtkNew<vtkCwRigFilter> rigging;
  rigging->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkCwViewSelectionFilter> filter;
  Observed events(filter);
  filter->SetInputConnection(rigging->GetOutputPort(0));
  vtkNew<vtkStringArray> targets;
  targets->InsertNextValue("target");
  filter->SetTargets(targets);
  filter->SetWidth(Pixels);
  filter->SetHeight(Pixels);
  filter->Update();
  EXPECT_EQ(events.Errors->Count, 0) << filter->GetLastError();
  vtkTable* table = filter->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 14);
  // The best view looks in through the open side, with nothing over the target.
  vtkDataArray* position = vtkDataArray::SafeDownCast(table->GetColumnByName("position"));
  ASSERT_NE(position, nullptr);
  double p[3];
  position->GetTuple(0, p);
  EXPECT_GT(p[1] / std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), std::cos(M_PI / 6))
    << Text(table, 0, "name");
  EXPECT_EQ(Value(table, 0, "mean_occluders"), 0.0);

  cwcli::ExposeOptions options;
  options.Width = options.Height = Pixels;
  cwcli::ExposeSession session(model, rigging->GetRig(), options);
  ExpectSameRanking(table, session.SelectViews({ cw::FindPart(model, "target") }), session.Views());
}

TEST(ViewSelectionFilter, BadInputsAreNamedErrorsAndEmptyOutputs)
{
  auto model = BoxInShell();
  const std::string rig = cw::RigToJson(BoxInShellRig());
  struct Case
  {
    const char* What;
    vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
    std::string Rig, Target, Expected;
  };
  const std::vector<Case> cases = {
    { "unknown target", model, rig, "femur", "no part named 'femur'" },
    { "empty model", vtkSmartPointer<vtkPartitionedDataSetCollection>::New(), rig, "target",
      "the model is empty" },
    { "no rig", model, "", "target", "no rig" },
    { "no target", model, rig, "", "no targets" },
    { "bad rig JSON", model, "{", "target", "not valid JSON" },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkCwViewSelectionFilter> filter;
    Observed events(filter);
    filter->SetInputDataObject(c.Model);
    filter->SetRigJson(c.Rig.c_str());
    if (!c.Target.empty())
    {
      filter->AddTarget(c.Target.c_str());
    }
    filter->SetWidth(Pixels);
    filter->SetHeight(Pixels);
    filter->Update();
    EXPECT_GE(events.Errors->Count, 1) << c.What;
    EXPECT_NE(std::string(filter->GetLastError()).find(c.Expected), std::string::npos)
      << c.What << ": " << filter->GetLastError();
    EXPECT_EQ(filter->GetOutput()->GetNumberOfRows(), 0) << c.What;
    EXPECT_FALSE(filter->GetCancelled()) << c.What;
  }
}

namespace
{

/// The camera of the back view: the target behind the shell's back wall.
vtkSmartPointer<vtkCamera> BackCamera()
{
  auto camera = vtkSmartPointer<vtkCamera>::New();
  camera->SetPosition(0, -30, 0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  return camera;
}

vtkSmartPointer<vtkCwExposeFilter> BackExpose(vtkPartitionedDataSetCollection* model)
{
  auto filter = vtkSmartPointer<vtkCwExposeFilter>::New();
  filter->SetInputDataObject(model);
  filter->SetRigJson(cw::RigToJson(BoxInShellRig()).c_str());
  filter->SetCamera(BackCamera());
  filter->AddTarget("target");
  filter->SetWidth(Pixels);
  filter->SetHeight(Pixels);
  return filter;
}

} // namespace

TEST(ExposeFilter, CutsTheShellFromAGivenCameraAsTheSession)
{
  auto model = BoxInShell();
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(model);
  vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
  filter->SetInputConnection(source->GetOutputPort());
  Observed events(filter);
  vtkNew<ProgressLog> progress;
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  ASSERT_EQ(events.Errors->Count, 0) << filter->GetLastError();
  vtkPartitionedDataSetCollection* out = filter->GetOutput();

  // The same parts, the target whole and visible, the back wall cut open.
  ASSERT_EQ(cw::GetNumberOfParts(out), 2u);
  EXPECT_EQ(cw::GetPartName(out, 0), "shell");
  EXPECT_EQ(cw::GetPartName(out, 1), "target");
  ExpectSameMesh(cw::GetPartMesh(out, 1), cw::GetPartMesh(model, 1), "the target");
  const cwcli::ExposeResult& r = filter->GetResult();
  ASSERT_EQ(r.Visibility.size(), 1u);
  EXPECT_GE(r.Visibility[0], 0.9);
  EXPECT_TRUE(r.Cut.Cut[0]) << "the shell is cut";
  EXPECT_FALSE(r.Cut.Removed[0]);
  vtkPolyData* shell = cw::GetPartMesh(out, 0);
  ASSERT_NE(shell, nullptr);
  EXPECT_NE(shell->GetNumberOfCells(), cw::GetPartMesh(model, 0)->GetNumberOfCells());
  double b[6];
  shell->GetBounds(b);
  EXPECT_NEAR(b[2], -2.0, 1e-9) << "the back wall's rim stays";

  // The report in the output's field data: the view given, the target seen.
  auto* json = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("CutawayExpose"));
  ASSERT_NE(json, nullptr);
  const nlohmann::json report = nlohmann::json::parse(json->GetValue(0));
  EXPECT_EQ(report["view"]["name"], "camera");
  EXPECT_EQ(report["view"]["camera"]["position"][1], -30.0);
  EXPECT_EQ(report["target_visibility"][0]["name"], "target");
  EXPECT_GE(report["target_visibility"][0]["visibility"].get<double>(), 0.9);
  EXPECT_TRUE(report["parts"][0]["cut"]["open"].get<bool>());
  EXPECT_EQ(std::string(filter->GetExposeJson()), json->GetValue(0));

  // The kernel called directly gives the same cut model.
  cwcli::ExposeOptions options;
  options.Width = options.Height = Pixels;
  options.FromView = cw::RigView{ "camera", View("back", 0, -30, 0).Camera };
  cwcli::ExposeSession session(model, BoxInShellRig(), options);
  const cwcli::ExposeResult kernel = session.Expose({ 1 });
  ASSERT_EQ(kernel.View, 0);
  for (unsigned int i = 0; i < 2; ++i)
  {
    ExpectSameMesh(
      cw::GetPartMesh(out, i), cw::GetPartMesh(kernel.Cut.Model, i), cw::GetPartName(out, i));
  }
  EXPECT_EQ(kernel.Visibility, r.Visibility);

  // Progress: several events (mapping, the graph, rays, solving, cutting, checking), never
  // going back, ending at 1.
  ASSERT_GT(progress->Values.size(), 3u);
  for (size_t k = 1; k < progress->Values.size(); ++k)
  {
    EXPECT_GE(progress->Values[k], progress->Values[k - 1]) << "event " << k;
  }
  EXPECT_EQ(progress->Values.back(), 1.0);
}

TEST(ExposeFilter, AbortExecuteCancelsAndARerunCompletes)
{
  auto model = BoxInShell();
  vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
  Observed events(filter);
  vtkNew<ProgressLog> progress;
  progress->AbortAt = 3; // mid-session
  filter->AddObserver(vtkCommand::ProgressEvent, progress);
  filter->Update();
  EXPECT_TRUE(filter->GetCancelled()) << filter->GetLastError();
  EXPECT_EQ(events.Errors->Count, 0) << "a cancel is not an error";
  EXPECT_EQ(events.Warnings->Count, 1) << "but it is said";
  EXPECT_NE(std::string(filter->GetLastError()).find("expose cancelled"), std::string::npos)
    << filter->GetLastError();
  EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 0u) << "no partial output";
  EXPECT_EQ(progress->Values.size(), 3u) << "stopped at the abort";
  EXPECT_EQ(filter->GetResult().View, -1);

  progress->AbortAt = 0;
  filter->AbortExecuteOff();
  filter->Modified(); // after an abort the caller re-executes explicitly (VTK 9.1)
  filter->Update();
  EXPECT_FALSE(filter->GetCancelled()) << filter->GetLastError();
  ASSERT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 2u);
  EXPECT_GE(filter->GetResult().Visibility.at(0), 0.9);
}

TEST(ExposeFilter, BadInputsAreNamedErrorsAndEmptyOutputs)
{
  auto model = BoxInShell();
  {
    vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
    filter->RemoveAllTargets();
    filter->AddTarget("femur");
    Observed events(filter);
    filter->Update();
    EXPECT_GE(events.Errors->Count, 1);
    EXPECT_NE(std::string(filter->GetLastError()).find("no part named 'femur'"), std::string::npos)
      << filter->GetLastError();
    EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 0u);
    EXPECT_TRUE(filter->GetLastException() != nullptr);
  }
  {
    vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
    filter->SetInputDataObject(vtkSmartPointer<vtkPartitionedDataSetCollection>::New());
    Observed events(filter);
    filter->Update();
    EXPECT_GE(events.Errors->Count, 1);
    EXPECT_NE(std::string(filter->GetLastError()).find("the model is empty"), std::string::npos)
      << filter->GetLastError();
    EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 0u);
  }
  {
    // A rig of another model.
    vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
    cw::Rig other = BoxInShellRig();
    other.Parts[0].Name = "tibia";
    filter->SetRigJson(cw::RigToJson(other).c_str());
    Observed events(filter);
    filter->Update();
    EXPECT_GE(events.Errors->Count, 1);
    EXPECT_NE(std::string(filter->GetLastError()).find("'tibia'"), std::string::npos)
      << filter->GetLastError();
  }
}

// RenderedMeasurement draws ID renders; with no X server answering and no Xvfb to start, VTK's
// render window would abort the process (a Python interpreter with it): both filters must
// fail with an error saying so instead, and run again once the option is off.
TEST(ExposeFilters, RenderedMeasurementWithNoDisplayIsANamedError)
{
  struct SavedEnv
  {
    std::string Name;
    std::optional<std::string> Value;
    explicit SavedEnv(const char* name)
      : Name(name)
    {
      if (const char* v = std::getenv(name))
      {
        this->Value = v;
      }
    }
    ~SavedEnv()
    {
      if (this->Value)
      {
        ::setenv(this->Name.c_str(), this->Value->c_str(), 1);
      }
      else
      {
        ::unsetenv(this->Name.c_str());
      }
    }
  } display("DISPLAY"), path("PATH");
  ::setenv("DISPLAY", ":4711", 1); // answers nobody; EnsureDisplay then looks for Xvfb
  ::setenv("PATH", "/nonexistent", 1);

  auto model = BoxInShell();
  const std::string rig = cw::RigToJson(BoxInShellRig());
  vtkNew<vtkCwViewSelectionFilter> selection;
  vtkNew<vtkCwExposeFilter> expose;
  for (vtkAlgorithm* a :
    { static_cast<vtkAlgorithm*>(selection), static_cast<vtkAlgorithm*>(expose) })
  {
    a->SetInputDataObject(model);
  }
  selection->SetRigJson(rig.c_str());
  selection->AddTarget("target");
  selection->SetWidth(Pixels);
  selection->SetHeight(Pixels);
  selection->RenderedMeasurementOn();
  expose->SetRigJson(rig.c_str());
  expose->AddTarget("target");
  expose->SetWidth(Pixels);
  expose->SetHeight(Pixels);
  expose->RenderedMeasurementOn();
  {
    Observed events(selection);
    selection->Update();
    EXPECT_GE(events.Errors->Count, 1);
    EXPECT_NE(std::string(selection->GetLastError()).find("needs an X display"), std::string::npos)
      << selection->GetLastError();
    EXPECT_EQ(selection->GetOutput()->GetNumberOfRows(), 0);
  }
  {
    Observed events(expose);
    expose->Update();
    EXPECT_GE(events.Errors->Count, 1);
    EXPECT_NE(std::string(expose->GetLastError()).find("Xvfb is not installed"), std::string::npos)
      << expose->GetLastError();
    EXPECT_EQ(cw::GetNumberOfParts(expose->GetOutput()), 0u);
  }
  // The software measurement needs no display.
  selection->RenderedMeasurementOff();
  selection->Update();
  EXPECT_STREQ(selection->GetLastError(), "");
  EXPECT_GT(selection->GetOutput()->GetNumberOfRows(), 0);
}

TEST(ExposeFilter, CameraParametersAreKeptBitForBit)
{
  // A view-up that is neither unit nor orthogonal to the view direction: vtkCamera normalizes
  // it, SetCameraParameters keeps the caller's numbers (the studio's "from this view").
  auto model = BoxInShell();
  cw::CameraParameters given = View("back", 0, -30, 0).Camera;
  given.ViewUp = { { 0.0, 0.3, 2.0 } };
  given.ViewAngle = 30.0;
  vtkSmartPointer<vtkCwExposeFilter> filter = BackExpose(model);
  filter->SetCameraParameters(given);
  EXPECT_EQ(filter->GetCamera(), nullptr) << "the numbers replace the vtkCamera";
  filter->Update();
  ASSERT_STREQ(filter->GetLastError(), "");
  const cwcli::ExposeResult& r = filter->GetResult();
  ASSERT_EQ(r.View, 0);
  const cw::CameraParameters& used = filter->GetViews()[0].Camera;
  EXPECT_EQ(used.Position, given.Position);
  EXPECT_EQ(used.FocalPoint, given.FocalPoint);
  EXPECT_EQ(used.ViewUp, given.ViewUp) << "bit for bit";
  EXPECT_EQ(used.ViewAngle, given.ViewAngle);
  EXPECT_GE(r.Visibility.at(0), 0.9);

  // Through a vtkCamera the same numbers come back normalized (why the overload exists), and
  // SetCamera replaces the numbers.
  vtkNew<vtkCamera> camera;
  camera->SetPosition(given.Position.data());
  camera->SetFocalPoint(given.FocalPoint.data());
  camera->SetViewUp(given.ViewUp.data());
  camera->SetViewAngle(given.ViewAngle);
  filter->SetCamera(camera);
  filter->Update();
  ASSERT_STREQ(filter->GetLastError(), "");
  EXPECT_NE(filter->GetViews().at(0).Camera.ViewUp, given.ViewUp);
  EXPECT_NEAR(filter->GetViews().at(0).Camera.ViewUp[2], 2.0 / std::hypot(0.3, 2.0), 1e-12);
}

namespace
{

/// Every ProgressEvent's text.
struct ProgressTexts : vtkCommand
{
  static ProgressTexts* New() { return new ProgressTexts; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    this->Texts.emplace_back(text ? text : "");
  }
  std::vector<std::string> Texts;
};

} // namespace

TEST(ExposeFilters, EachRunsProgressStartsWithItsOwnTextNotTheLastRunsEnd)
{
  // The executive's first ProgressEvent of a run comes before RequestData sets a text; it
  // showed the last run's "rigged" / "exposed".
  auto model = BoxInShell();
  vtkNew<vtkCwRigFilter> rigging;
  rigging->SetInputDataObject(model);
  vtkSmartPointer<vtkCwExposeFilter> expose = BackExpose(model);
  for (auto [algorithm, first, last] :
    { std::make_tuple(static_cast<vtkAlgorithm*>(rigging.Get()), "rigging", "rigged"),
      std::make_tuple(static_cast<vtkAlgorithm*>(expose.Get()), "exposing", "exposed") })
  {
    for (int run = 0; run < 2; ++run)
    {
      vtkNew<ProgressTexts> texts;
      const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, texts);
      algorithm->Modified();
      algorithm->Update();
      algorithm->RemoveObserver(tag);
      ASSERT_GE(texts->Texts.size(), 2u) << first;
      EXPECT_EQ(texts->Texts.front(), first) << "run " << run;
      EXPECT_EQ(texts->Texts.back(), last) << "run " << run;
    }
  }
  EXPECT_TRUE(expose->IsA("vtkCwExposeInputsAlgorithm"));
  vtkNew<vtkCwViewSelectionFilter> selection;
  EXPECT_TRUE(selection->IsA("vtkCwExposeInputsAlgorithm"));
}

TEST(AlgorithmRun, FailRunIsTheFiltersRuleForAThrownRun)
{
  vtkNew<vtkTrivialProducer> algorithm;
  Observed events(algorithm);
  auto output = UnitCube();
  bool cancelled = false;
  std::string error;
  std::exception_ptr kept;
  int rc = -1;
  try
  {
    throw cw::Cancelled("rigging cancelled");
  }
  catch (...)
  {
    rc = cw::FailRun(algorithm, { output, nullptr }, cancelled, error, kept);
  }
  EXPECT_EQ(rc, 1) << "an abort, not an executive error";
  EXPECT_TRUE(cancelled);
  EXPECT_EQ(error, "rigging cancelled");
  EXPECT_EQ(events.Warnings->Count, 1);
  EXPECT_EQ(events.Errors->Count, 0);
  EXPECT_EQ(output->GetNumberOfPoints(), 0) << "the output emptied";
  EXPECT_THROW(std::rethrow_exception(kept), cw::Cancelled);

  cancelled = false;
  output = UnitCube();
  try
  {
    throw std::runtime_error("bad mapping");
  }
  catch (...)
  {
    rc = cw::FailRun(algorithm, { output }, cancelled, error, kept,
      [](const std::exception& e) { return std::string("part 'tibia': ") + e.what(); });
  }
  EXPECT_EQ(rc, 0);
  EXPECT_FALSE(cancelled);
  EXPECT_EQ(error, "part 'tibia': bad mapping");
  EXPECT_EQ(events.Errors->Count, 1);
  EXPECT_EQ(output->GetNumberOfPoints(), 0);
  EXPECT_THROW(std::rethrow_exception(kept), std::runtime_error);

  try
  {
    throw 42;
  }
  catch (...)
  {
    rc = cw::FailRun(algorithm, {}, cancelled, error, kept);
  }
  EXPECT_EQ(rc, 0);
  EXPECT_EQ(error, "unknown error");
}
