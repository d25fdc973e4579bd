// One cutting-volume path and no uncapped holes (issue 19, items 2 and 3). A tube whose rig
// axis is shorter than the part (a poorly fitted tube, as 18 of the engine's are): the volume
// Expose's mapping makes (cw::PartMapping, fitted to the part's points), the one a pipeline
// cut step makes (cw::CutStepVolume, what the studio's preview and commit call) and
// vtkCwCuttingVolumeSource's are the same triangles; `cut` (cw::CutModel), a pipeline cut step
// (cw::RunPipeline, the studio's commit) and the source chained into vtkCwCutFilter give the
// same cut, and a full-range cut removes the whole part. On the knee sample, an Expose saved as
// cut steps (cw::WriteCutStep, as the studio's Expose writes them) and re-run gives the
// expose's cut meshes. A self-intersecting closed part (two overlapping spheres as one part),
// which corefinement refuses, is cut capped: every cut part keeps exactly its input's boundary
// edges (a closed part stays closed).
#include "cwCappedCut.h"
#include "cwCutModel.h"
#include "cwCutawayModel.h"
#include "cwCuttingVolumeData.h"
#include "cwExpose.h"
#include "cwFilterRegistry.h"
#include "cwInteractiveCut.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwPartCuttingVolume.h"
#include "cwPartMapping.h"
#include "cwRigModel.h"
#include "vtkCwCutFilter.h"
#include "vtkCwCuttingVolumeSource.h"

#include "cwMeshCompare.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkTrivialProducer.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace
{
using cwtest::ExpectSameMesh;

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
const std::string Camera =
  std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";

/// A capped cylinder of radius 1 along y over [-5, 5], triangles.
vtkSmartPointer<vtkPolyData> Cylinder()
{
  vtkNew<vtkCylinderSource> c;
  c->SetRadius(1.0);
  c->SetHeight(10.0);
  c->SetResolution(24);
  c->SetCapping(true);
  vtkNew<vtkTriangleFilter> t;
  t->SetInputConnection(c->GetOutputPort());
  t->Update();
  return t->GetOutput();
}

/// The cylinder rigged as a long tube over y in [-3, 3] only (its ends past the axis').
cw::RigPart ShortAxisTube()
{
  cw::RigPart p;
  p.Name = "tube";
  p.Type = cw::PartType::LongTube;
  for (double y : { -3.0, 0.0, 3.0 })
  {
    p.Tube.Points.push_back({ { 0, y, 0 } });
    p.Tube.Tangents.push_back({ { 0, 1, 0 } });
    p.Tube.Normals.push_back({ { 1, 0, 0 } });
    p.Tube.Binormals.push_back({ { 0, 0, -1 } });
    p.Tube.Radii.push_back(1.0);
  }
  return p;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> OnePartModel(
  const std::string& name, vtkPolyData* mesh)
{
  cw::RawPart p;
  p.Name = name;
  p.Mesh = mesh;
  return cw::BuildModel({ p });
}

/// Exact equality of two volumes' triangles.
void ExpectSameVolume(const cw::CuttingVolume& a, const cw::CuttingVolume& b, const char* what)
{
  ASSERT_TRUE(a.IsValid()) << what;
  ASSERT_TRUE(b.IsValid()) << what;
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size()) << what;
  ASSERT_EQ(a.Mesh.Triangles.size(), b.Mesh.Triangles.size()) << what;
  for (size_t k = 0; k < a.Mesh.Points.size(); ++k)
  {
    ASSERT_EQ(a.Mesh.Points[k], b.Mesh.Points[k]) << what << ", point " << k;
  }
  for (size_t k = 0; k < a.Mesh.Triangles.size(); ++k)
  {
    ASSERT_EQ(a.Mesh.Triangles[k], b.Mesh.Triangles[k]) << what << ", triangle " << k;
  }
}

cw::ParameterValues StepValues(const cw::ParameterRange& range, double phase, bool mapping)
{
  cw::PipelineStep step;
  cw::WriteCutStep(step, range, phase, true, mapping);
  return cw::ParameterValues(step.Parameters.begin(), step.Parameters.end());
}

/// Edges used by one triangle only (in either direction), as coordinate pairs.
std::set<std::array<double, 6>> BoundaryEdges(vtkPolyData* mesh)
{
  const cw::TriangleMesh m = cw::ToTriangleMesh(mesh);
  std::map<std::array<double, 6>, int> uses;
  for (const auto& t : m.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      Eigen::Vector3d a = m.Points[t[k]], b = m.Points[t[(k + 1) % 3]];
      if (std::lexicographical_compare(b.data(), b.data() + 3, a.data(), a.data() + 3))
      {
        std::swap(a, b);
      }
      ++uses[{ { a.x(), a.y(), a.z(), b.x(), b.y(), b.z() } }];
    }
  }
  std::set<std::array<double, 6>> boundary;
  for (const auto& e : uses)
  {
    if (e.second == 1)
    {
      boundary.insert(e.first);
    }
  }
  return boundary;
}

vtkSmartPointer<vtkPolyData> Sphere(double x, double y, double z)
{
  vtkNew<vtkSphereSource> s;
  s->SetCenter(x, y, z);
  s->SetRadius(1.0);
  s->SetThetaResolution(24);
  s->SetPhiResolution(16);
  s->Update();
  return s->GetOutput();
}

cw::RigPart BoundsBox(const std::string& name, vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  cw::RigPart p;
  p.Name = name;
  p.Type = cw::PartType::Box;
  p.HasFrame = true;
  p.Frame.ExtentMin = { { b[0], b[2], b[4] } };
  p.Frame.ExtentMax = { { b[1], b[3], b[5] } };
  return p;
}

} // namespace

TEST(OneCuttingVolume, EveryFrontEndBuildsTheSameFittedVolume)
{
  vtkSmartPointer<vtkPolyData> mesh = Cylinder();
  const cw::RigPart part = ShortAxisTube();
  // What Expose cuts with: the mapping fitted to the part's points.
  cw::PartMapping expose(part);
  expose.FitVolumeToPoints(cw::SurfacePoints(mesh));
  // Points 2 past each end of a 6-long axis: the end margin reaches them, with 5% to spare.
  EXPECT_NEAR(expose.GetEndMargin(), 1.05 * 2.0 / 6.0, 1e-12);
  const cw::TubeCutFit fit = cw::FitTubeCut(part.Tube, 1.0, cw::SurfacePoints(mesh));
  EXPECT_NEAR(fit.EndMargin, 1.05 * 2.0 / 6.0, 1e-12);
  // The farthest point from the axis polyline: a cap's rim, sqrt(2^2 + 1^2) from an end.
  EXPECT_NEAR(fit.OuterRadiusScale, 1.05 * std::sqrt(5.0), 1e-9);
  EXPECT_EQ(expose.GetOuterRadiusScale(), fit.OuterRadiusScale);

  for (const auto& [range, phase] : std::vector<std::pair<cw::ParameterRange, double>>{
         { { 0.0, 0.6, 0.0, 0.5, 0.0, 1.0 }, 0.1 }, { { 0.2, 1.0, 0.0, 1.0, 0.0, 1.0 }, 0.0 } })
  {
    cw::PartCut cut;
    cut.Open = true;
    cut.Range = range;
    cut.Phase = phase;
    const cw::CuttingVolume solver = expose.Volume(cut);
    bool closed = true;
    const cw::CuttingVolume step =
      cw::CutStepVolume(StepValues(range, phase, true), part, &closed, mesh);
    EXPECT_FALSE(closed);
    ExpectSameVolume(solver, step, "Expose's mapping vs the pipeline step (studio) volume");

    vtkNew<vtkCwCuttingVolumeSource> source;
    source->SetMapping(part);
    source->SetVolumeKindToMapping();
    source->SetRange(range.U0, range.U1, range.V0, range.V1, range.W0, range.W1);
    source->SetPhase(phase);
    source->SetInputData(mesh);
    source->Update();
    ExpectSameVolume(solver, cw::CuttingVolumeFromPolyData(source->GetOutput()),
      "Expose's mapping vs vtkCwCuttingVolumeSource");
  }
}

TEST(OneCuttingVolume, CutPipelineAndSourceGiveTheSameCutOfAPoorlyFittedTube)
{
  vtkSmartPointer<vtkPolyData> mesh = Cylinder();
  auto model = OnePartModel("tube", mesh);
  cw::Rig rig;
  rig.Parts.push_back(ShortAxisTube());

  for (const cw::ParameterRange& range :
    { cw::ParameterRange{ 0.2, 0.7, 0, 1, 0, 1 }, cw::ParameterRange{ 0.0, 1.0, 0, 1, 0, 1 } })
  {
    // `cutaway cut --cut tube:U0,U1`: transverse.
    cw::CutRequest request;
    request.Part = "tube";
    request.Range = range;
    const cw::CutModelResult cut = cw::CutModel(model, rig, { request });
    // The equivalent pipeline cut step (volume auto), as the studio commits it.
    cw::Pipeline pipeline;
    pipeline.Rig = "(given)";
    cw::PipelineStep step;
    step.Type = "cut";
    cw::WriteCutStep(step, range, 0.0, true, false);
    pipeline.Steps.push_back(step);
    auto run = cw::RunPipeline(model, pipeline, &rig, "(test)");
    // The source chained into the cut filter.
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(mesh);
    vtkNew<vtkCwCuttingVolumeSource> source;
    source->SetMapping(rig.Parts[0]);
    source->SetRange(range.U0, range.U1, range.V0, range.V1, range.W0, range.W1);
    source->SetInputConnection(producer->GetOutputPort());
    vtkNew<vtkCwCutFilter> filter;
    filter->SetMethodToExactElseInteractive();
    filter->SetInputConnection(producer->GetOutputPort());
    filter->SetCuttingVolumeConnection(source->GetOutputPort());
    filter->Update();

    const std::string what =
      "u [" + std::to_string(range.U0) + ", " + std::to_string(range.U1) + "]";
    ExpectSameMesh(
      cw::GetPartMesh(cut.Model, 0), cw::GetPartMesh(run, 0), what + ": cut vs pipeline");
    ExpectSameMesh(cw::GetPartMesh(cut.Model, 0), filter->GetOutput(), what + ": cut vs source");
    if (range.U0 == 0.0 && range.U1 == 1.0)
    {
      // The fitted volume reaches the part's ends: nothing is left (unfitted, both 2-long
      // ends stayed).
      EXPECT_EQ(cw::GetPartMesh(cut.Model, 0)->GetNumberOfCells(), 0);
      EXPECT_EQ(cut.Removed, std::vector<std::string>{ "tube" });
    }
    else
    {
      EXPECT_GT(cw::GetPartMesh(cut.Model, 0)->GetNumberOfCells(), 0);
    }
  }
}

TEST(OneCuttingVolume, SourceErrorsNameTheProblemAndClosedRangesAreEmpty)
{
  vtkSmartPointer<vtkPolyData> mesh = Cylinder();
  vtkNew<vtkCwCuttingVolumeSource> source;
  source->SetMapping(ShortAxisTube());
  source->SetInputData(mesh);
  source->SetRange(0.5, 0.5, 0, 1, 0, 1);
  source->Update();
  EXPECT_TRUE(source->GetClosed());
  EXPECT_EQ(source->GetOutput()->GetNumberOfPolys(), 0);
  try
  {
    cw::PartVolumeRequest request;
    request.Kind = cw::CuttingVolumeKind::Box;
    cw::PartCuttingVolume(ShortAxisTube(), request, mesh);
    FAIL() << "a box cut of a tube must throw";
  }
  catch (const cw::CutModelError& e)
  {
    EXPECT_EQ(e.Part, "tube");
    EXPECT_NE(std::string(e.what()).find("needs a box frame"), std::string::npos) << e.what();
  }
}

namespace
{

/// Exposes target, saves the cutaway as the studio's Expose does (a "mapping" cut step per cut
/// part, cw::WriteCutStep; the parts the expose removed hidden), re-runs it and expects the
/// expose's cut meshes. Returns the parts cut and, of those, the tubes fitted to their points.
std::pair<int, int> ExpectSavedExposeReproduces(
  vtkPartitionedDataSetCollection* model, const cw::Rig& rig, const std::string& targetName)
{
  cwcli::ExposeOptions options;
  options.Width = options.Height = 160;
  cwcli::ExposeSession session(model, rig, options);
  const int target = cw::FindPart(model, targetName);
  EXPECT_GE(target, 0);
  const cwcli::ExposeResult r = session.Expose({ target });
  EXPECT_GE(r.View, 0);
  cw::Pipeline pipeline;
  pipeline.Rig = "(given)";
  int cut = 0, fitted = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model) && r.View >= 0; ++i)
  {
    const std::string name = cw::GetPartName(model, i);
    const cw::PartCut& c = r.Solution.Final.Cuts[i];
    if (r.Cut.Removed[i] || c.Removed)
    {
      pipeline.View.Hidden.push_back(name);
      continue;
    }
    if (!c.Open || !r.Cut.Cut[i])
    {
      continue;
    }
    cw::PipelineStep step;
    step.Type = "cut";
    step.Parts = { name };
    cw::WriteCutStep(step, c.Range, c.Phase, true, true);
    pipeline.Steps.push_back(step);
    ++cut;
    const cw::PartMapping& m = session.Mappings()[i];
    fitted += m.IsTube() && (m.GetEndMargin() > 0.05 || m.GetOuterRadiusScale() > 1.5);
  }
  auto rerun = cw::RunPipeline(model, pipeline, &rig, "(saved expose)");
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model) && r.View >= 0; ++i)
  {
    const std::string name = cw::GetPartName(model, i);
    if (std::find(pipeline.View.Hidden.begin(), pipeline.View.Hidden.end(), name) ==
      pipeline.View.Hidden.end())
    {
      ExpectSameMesh(cw::GetPartMesh(r.Cut.Model, i), cw::GetPartMesh(rerun, i), name);
    }
  }
  std::cout << "[ figures  ] " << targetName << " exposed: " << cut << " parts cut, " << fitted
            << " of them tubes fitted to their points, " << pipeline.View.Hidden.size()
            << " removed\n";
  return { cut, fitted };
}

} // namespace

TEST(OneCuttingVolume, SavedExposePipelineReproducesTheExposeCutsOfAPoorlyFittedTube)
{
  // A ball inside the tube (its axis rigged 6 of the tube's 10 long), seen from +z.
  std::vector<cw::RawPart> raw(2);
  raw[0].Name = "tube";
  raw[0].Mesh = Cylinder();
  raw[1].Name = "ball";
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(0.5);
  ball->Update();
  raw[1].Mesh = ball->GetOutput();
  auto model = cw::BuildModel(raw);
  cw::Rig rig;
  rig.Parts = { ShortAxisTube(), BoundsBox("ball", raw[1].Mesh) };
  cw::CameraParameters camera;
  camera.Position = { { 0, 0, 30 } };
  rig.Views.push_back({ "front", camera });
  const auto [cut, fitted] = ExpectSavedExposeReproduces(model, rig, "ball");
  EXPECT_EQ(cut, 1);
  EXPECT_EQ(fitted, 1); // the step's volume is the fitted one (unfitted, it cut less)
}

TEST(OneCuttingVolume, SavedExposePipelineReproducesTheExposeCutsOfTheKnee)
{
  // An expose of the knee sample and nine exact re-cuts (98 s at -O0 under the sanitizers, which
  // skipped it; the sanitizer build is -O1 since session 9).
  vtkSmartPointer<vtkPartitionedDataSetCollection> model = cw::ReadModel(Knee);
  cw::Rig rig = cw::RigModel(model, "knee-sample");
  rig.Views.push_back({ "anterolateral", cw::ReadCamera(Camera) });
  EXPECT_GT(ExpectSavedExposeReproduces(model, rig, "Model_83_femoral_cartilage").first, 0);
}

TEST(NoUncappedHoles, SelfIntersectingAndOpenPartsKeepTheirBoundary)
{
  // Two overlapping closed spheres appended as one part (self-intersecting: corefinement
  // refuses it), a closed sphere, and a sphere opened at its top (a boundary the cut misses).
  vtkNew<vtkAppendPolyData> overlap;
  overlap->AddInputData(Sphere(-0.4, 0, 0));
  overlap->AddInputData(Sphere(0.4, 0, 0));
  overlap->Update();
  vtkSmartPointer<vtkPolyData> open = Sphere(0, 0, 6);
  {
    vtkNew<vtkCellArray> polys;
    const cw::TriangleMesh m = cw::ToTriangleMesh(open);
    for (const auto& t : m.Triangles)
    {
      if ((m.Points[t[0]] + m.Points[t[1]] + m.Points[t[2]]).z() / 3.0 < 6.7)
      {
        const vtkIdType ids[3] = { t[0], t[1], t[2] };
        polys->InsertNextCell(3, ids);
      }
    }
    open = vtkSmartPointer<vtkPolyData>::New();
    open->SetPoints(Sphere(0, 0, 6)->GetPoints());
    open->SetPolys(polys);
  }
  // A closed sphere folded through itself (its north pole pushed out past the south pole): one
  // component that self-intersects, cut on the interactive path with a warning.
  vtkSmartPointer<vtkPolyData> folded = Sphere(0, -3, 0);
  {
    vtkNew<vtkPoints> points;
    points->DeepCopy(folded->GetPoints());
    points->SetPoint(0, 0.05, -3.05, -1.6); // vtkSphereSource's point 0 is the north pole
    folded->SetPoints(points);
  }
  std::vector<cw::RawPart> raw(4);
  raw[0].Name = "overlapping";
  raw[0].Mesh = overlap->GetOutput();
  raw[1].Name = "sphere";
  raw[1].Mesh = Sphere(0, 3, 0);
  raw[2].Name = "open";
  raw[2].Mesh = open;
  raw[3].Name = "folded";
  raw[3].Mesh = folded;
  auto model = cw::BuildModel(raw);
  std::vector<cw::PartMapping> mappings;
  cw::CutawayState state;
  for (const cw::RawPart& p : raw)
  {
    mappings.emplace_back(BoundsBox(p.Name, p.Mesh));
    cw::PartCut c;
    c.Open = true;
    c.Range = { 0.5, 1.0, 0.0, 0.5, 0.0, 0.5 }; // an octant: x, y, z past or before the middle
    state.Cuts.push_back(c);
  }
  cw::CutawayModelParameters parameters;
  parameters.LooseVolumeFraction = 0.0;
  const cw::CutawayModel out = cw::ApplyCutaway(model, mappings, state, {}, parameters);
  // The overlapping shells are each cut exactly (no warning); the folded sphere is not.
  ASSERT_EQ(out.Errors.size(), 1u);
  EXPECT_EQ(out.Errors[0].rfind("folded: ", 0), 0u) << out.Errors[0];
  EXPECT_NE(out.Errors[0].find("self-intersect"), std::string::npos) << out.Errors[0];
  EXPECT_NE(out.Errors[0].find("interactive path"), std::string::npos) << out.Errors[0];
  for (unsigned int i = 0; i < raw.size(); ++i)
  {
    vtkPolyData* cutMesh = cw::GetPartMesh(out.Model, i);
    ASSERT_TRUE(out.Cut[i]) << raw[i].Name;
    ASSERT_FALSE(out.Removed[i]) << raw[i].Name;
    vtkDataArray* caps = cutMesh->GetCellData()->GetArray("cut_surface");
    ASSERT_NE(caps, nullptr) << raw[i].Name;
    int capped = 0;
    for (vtkIdType c = 0; c < caps->GetNumberOfTuples(); ++c)
    {
      capped += caps->GetTuple1(c) == 1;
    }
    EXPECT_GT(capped, 0) << raw[i].Name << ": the opening is capped";
    EXPECT_LT(cutMesh->GetNumberOfCells() - capped, raw[i].Mesh->GetNumberOfCells())
      << raw[i].Name << ": the cut removed some of the part";
    if (raw[i].Name == "folded")
    {
      continue; // the interactive cut's caps need not meet its clipped surface edge to edge
    }
    const auto before = BoundaryEdges(raw[i].Mesh), after = BoundaryEdges(cutMesh);
    EXPECT_EQ(after, before) << raw[i].Name << ": " << after.size() << " boundary edges after, "
                             << before.size() << " before";
    EXPECT_EQ(before.empty(), i != 2) << raw[i].Name;
  }
}
