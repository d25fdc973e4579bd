// Window mappings in the rig (issue 4): a shell's window stored in the rig JSON (version 2,
// version 1 still read, bad input named), and cut like any mapping by cw::CutModel and by
// pipeline cut steps: freeform eroded by u0 + 1 - u1, four-sided the (u, v) rectangle.
#include "cwCutModel.h"
#include "cwFilterRegistry.h"
#include "cwFourSidedWindow.h"
#include "cwModel.h"
#include "cwPartMapping.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwRigWindow.h"
#include "cwViewRays.h"
#include "vtkCwInsetSolver.h"
#include "vtkCwWindowCutVolume.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>

namespace
{
using Eigen::Vector3d;

/// A closed hemispherical shell, outer radius 1, inner radius inner, z >= 0 (pole at +z).
vtkSmartPointer<vtkPolyData> HemisphericalShell(double inner, int rings, int segments)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  auto id = [&](int sheet, int i, int j) -> vtkIdType
  { return sheet * (rings * segments + 1) + (i == 0 ? 0 : 1 + (i - 1) * segments + j % segments); };
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    const double r = sheet == 0 ? 1.0 : inner;
    points->InsertNextPoint(0, 0, r);
    for (int i = 1; i <= rings; ++i)
    {
      const double p = 0.5 * M_PI * i / rings;
      for (int j = 0; j < segments; ++j)
      {
        const double a = 2 * M_PI * j / segments;
        points->InsertNextPoint(
          r * std::sin(p) * std::cos(a), r * std::sin(p) * std::sin(a), r * std::cos(p));
      }
    }
  }
  auto tri = [&](vtkIdType a, vtkIdType b, vtkIdType c, bool flip)
  {
    const vtkIdType t[3] = { a, flip ? c : b, flip ? b : c };
    polys->InsertNextCell(3, t);
  };
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    for (int j = 0; j < segments; ++j)
    {
      tri(id(sheet, 0, 0), id(sheet, 1, j), id(sheet, 1, j + 1), sheet == 1);
      for (int i = 1; i < rings; ++i)
      {
        tri(id(sheet, i, j), id(sheet, i + 1, j), id(sheet, i + 1, j + 1), sheet == 1);
        tri(id(sheet, i, j), id(sheet, i + 1, j + 1), id(sheet, i, j + 1), sheet == 1);
      }
    }
  }
  for (int j = 0; j < segments; ++j) // the rim
  {
    tri(id(0, rings, j), id(1, rings, j + 1), id(1, rings, j), false);
    tri(id(0, rings, j), id(0, rings, j + 1), id(1, rings, j + 1), false);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Area of the outer sheet (radius 1) left, cap faces excluded.
double OuterArea(vtkPolyData* mesh)
{
  vtkDataArray* cut = mesh->GetCellData()->GetArray("cut_surface");
  double area = 0.0;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    mesh->GetCellPoints(c, n, ids);
    if (n != 3 || (cut && cut->GetTuple1(c) != 0))
    {
      continue;
    }
    Vector3d p[3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k].data());
    }
    if (((p[0] + p[1] + p[2]) / 3).norm() > 0.96)
    {
      area += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    }
  }
  return area;
}

/// The circle at polar angle 40 degrees on the unit sphere.
std::vector<cw::Vec3> Circle(int points)
{
  const double polar = 40.0 * M_PI / 180.0;
  std::vector<cw::Vec3> curve;
  for (int j = 0; j < points; ++j)
  {
    const double a = 2 * M_PI * (j + 0.3) / points;
    curve.push_back(
      { { std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar) } });
  }
  return curve;
}

cw::Rig WindowRig(bool fourSided)
{
  cw::Rig rig;
  rig.Model = "shell.vtp";
  cw::RigPart part;
  part.Name = "shell";
  part.Type = cw::PartType::Shell;
  part.HasWindow = true;
  part.Window.Curve.Points = Circle(48);
  part.Window.Offset = 0.1; // more than half the shell's thickness (0.08)
  if (fourSided)
  {
    part.Window.Curve.FourSided = true;
    part.Window.Curve.Corners = { { 0, 12, 24, 36 } };
  }
  rig.Parts.push_back(part);
  return rig;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> ShellModel()
{
  cw::RawPart part;
  part.Name = "shell";
  part.Mesh = HemisphericalShell(0.92, 24, 64);
  return cw::BuildModel({ part });
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

} // namespace

TEST(RigWindow, RoundTripsThroughTheRigFile)
{
  for (const bool fourSided : { false, true })
  {
    cw::Rig rig = WindowRig(fourSided);
    rig.Parts[0].Window.Direction = { { 0.0, 0.5, 1.0 } };
    const std::string json = cw::RigToJson(rig);
    EXPECT_NE(json.find("\"version\": 2"), std::string::npos);
    const cw::Rig back = cw::ParseRig(json, "rig.json");
    ASSERT_EQ(back.Parts.size(), 1u);
    const cw::RigPart& p = back.Parts[0];
    ASSERT_TRUE(p.HasWindow);
    EXPECT_EQ(p.Window.Curve.FourSided, fourSided);
    EXPECT_EQ(p.Window.Curve.Points, rig.Parts[0].Window.Curve.Points);
    EXPECT_EQ(p.Window.Curve.Corners, rig.Parts[0].Window.Curve.Corners);
    EXPECT_EQ(p.Window.Direction, rig.Parts[0].Window.Direction);
    EXPECT_EQ(p.Window.Offset, 0.1);
    EXPECT_EQ(cw::RigToJson(back), json);
  }
  // The erosion: auto for new windows, each mode written and read back; a rig file written
  // without it (before "auto") reads as planar; a bad value is named (issue 24).
  {
    cw::Rig rig = WindowRig(false);
    EXPECT_EQ(rig.Parts[0].Window.Erosion, cw::RigWindow::Auto);
    std::string json;
    for (const auto& [mode, name] : std::vector<std::pair<cw::RigWindow::ErosionMode, std::string>>{
           { cw::RigWindow::Auto, "auto" }, { cw::RigWindow::Planar, "planar" },
           { cw::RigWindow::Surface, "surface" } })
    {
      rig.Parts[0].Window.Erosion = mode;
      json = cw::RigToJson(rig);
      EXPECT_NE(json.find("\"erosion\": \"" + name + "\""), std::string::npos) << json;
      EXPECT_EQ(cw::ParseRig(json, "rig.json").Parts[0].Window.Erosion, mode) << name;
    }
    nlohmann::json old = nlohmann::json::parse(json);
    ASSERT_EQ(old["parts"][0]["window"].erase("erosion"), 1u);
    EXPECT_EQ(cw::ParseRig(old.dump(), "old.json").Parts[0].Window.Erosion, cw::RigWindow::Planar);
    try
    {
      cw::ParseRig(Replace(json, "\"surface\"", "\"curved\""), "bad.json");
      ADD_FAILURE() << "erosion \"curved\" read";
    }
    catch (const cw::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("parts[0].window.erosion"), std::string::npos);
    }
  }
  // Automatic corners.
  cw::Rig rig = WindowRig(true);
  rig.Parts[0].Window.Curve.Corners = { { -1, -1, -1, -1 } };
  const cw::Rig back = cw::ParseRig(cw::RigToJson(rig), "rig.json");
  EXPECT_TRUE(back.Parts[0].Window.Curve.FourSided);
  EXPECT_EQ(back.Parts[0].Window.Curve.Corners[0], -1);
}

TEST(RigWindow, VersionOneRigsStillReadAndBadWindowsAreNamed)
{
  const std::string v1 = "{\"version\":1,\"model\":\"m\",\"parts\":[{\"name\":\"s\",\"type\":"
                         "\"shell\",\"confidence\":1,\"auto\":false}],\"views\":[]}";
  const cw::Rig old = cw::ParseRig(v1, "old.json");
  ASSERT_EQ(old.Parts.size(), 1u);
  EXPECT_FALSE(old.Parts[0].HasWindow);
  auto problem = [](const std::string& json, const std::string& part = "s")
  {
    try
    {
      cw::ParseRig(json, "bad.json");
    }
    catch (const cw::InputError& e)
    {
      EXPECT_EQ(e.Part(), part);
      return std::string(e.what());
    }
    ADD_FAILURE() << "no error for " << json;
    return std::string();
  };
  const std::string window = ",\"window\":{\"points\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]]}";
  const std::string v2 = Replace(v1, "\"version\":1", "\"version\":2");
  EXPECT_TRUE(cw::ParseRig(Replace(v2, "\"auto\":false", "\"auto\":false" + window), "ok.json")
                .Parts[0]
                .HasWindow);
  EXPECT_NE(problem(Replace(v1, "\"auto\":false", "\"auto\":false" + window)).find("version 2"),
    std::string::npos);
  EXPECT_NE(problem(Replace(v2, "\"version\":2", "\"version\":3"), "").find("versions 1 to 2"),
    std::string::npos);
  const std::string e1 = problem(Replace(v2, "\"auto\":false",
    "\"auto\":false,\"window\":{\"points\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]],"
    "\"corners\":[0,1,2,9]}"));
  EXPECT_NE(e1.find("parts[0].window.corners[3]"), std::string::npos) << e1;
  EXPECT_NE(e1.find("bad.json"), std::string::npos) << e1;
  const std::string e2 = problem(Replace(
    v2, "\"auto\":false", "\"auto\":false,\"window\":{\"points\":[[0,0,0],[1,0,\"x\"],[1,1,0]]}"));
  EXPECT_NE(e2.find("parts[0].window.points[1][2]"), std::string::npos) << e2;
  const std::string e3 = problem(
    Replace(v2, "\"auto\":false", "\"auto\":false,\"window\":{\"points\":[[0,0,0],[1,0,0]]}"));
  EXPECT_NE(e3.find("at least 3"), std::string::npos) << e3;
  const std::string e4 = problem(
    Replace(v2, "\"auto\":false", "\"auto\":false" + Replace(window, "]]}", "]],\"offset\":-1}")));
  EXPECT_NE(e4.find("parts[0].window.offset"), std::string::npos) << e4;
  const std::string box = Replace(Replace(v2, "\"shell\"", "\"box\""), "\"auto\":false",
    "\"auto\":false,\"frame\":{\"origin\":[0,0,0],\"axes\":[[1,0,0],[0,1,0],[0,0,1]],"
    "\"extent_min\":[0,0,0],\"extent_max\":[1,1,1]}" +
      window);
  EXPECT_NE(problem(box).find("shell's mapping"), std::string::npos);
}

TEST(RigWindow, CutModelOpensAFreeformWindowByItsErosion)
{
  auto model = ShellModel();
  const cw::Rig rig = WindowRig(false);
  const double whole = OuterArea(cw::GetPartMesh(model, 0));
  cw::CutModelOptions options;
  options.Interactive = true;
  auto removed = [&](double u0, double u1)
  {
    cw::CutRequest cut;
    cut.Part = "shell";
    cut.Range.U0 = u0;
    cut.Range.U1 = u1;
    const cw::CutModelResult r = cw::CutModel(model, rig, { cut }, options);
    EXPECT_EQ(r.CutParts, std::vector<std::string>{ "shell" });
    return whole - OuterArea(cw::GetPartMesh(r.Model, 0));
  };
  // The whole window: the cap of the unit sphere above 40 degrees, 2 pi (1 - cos 40).
  const double cap = 2 * M_PI * (1 - std::cos(40.0 * M_PI / 180.0));
  const double full = removed(0.0, 1.0);
  EXPECT_NEAR(full, cap, 0.06 * cap);
  // Eroded by 0.5, from either end of the range; then by 0.75: smaller each time.
  const double half = removed(0.5, 1.0);
  EXPECT_NEAR(removed(0.0, 0.5), half, 1e-9);
  EXPECT_NEAR(removed(0.25, 0.75), half, 1e-9);
  EXPECT_LT(half, 0.8 * full);
  EXPECT_GT(half, 0.0);
  const double more = removed(0.75, 1.0);
  EXPECT_LT(more, 0.8 * half);
  EXPECT_GT(more, 0.0);
  // A closed window is no volume: an error naming the part.
  cw::CutRequest closed;
  closed.Part = "shell";
  closed.Range.U1 = 0.0;
  try
  {
    cw::CutModel(model, rig, { closed }, options);
    ADD_FAILURE() << "a closed window cut";
  }
  catch (const cw::CutModelError& e)
  {
    EXPECT_EQ(e.Part, "shell");
  }
  // A shell without window or frame names what attaches one.
  cw::Rig bare = rig;
  bare.Parts[0].HasWindow = false;
  cw::CutRequest open;
  open.Part = "shell";
  try
  {
    cw::CutModel(model, bare, { open }, options);
    ADD_FAILURE() << "a shell without a mapping cut";
  }
  catch (const cw::CutModelError& e)
  {
    EXPECT_NE(std::string(e.what()).find("--window"), std::string::npos) << e.what();
  }
}

TEST(RigWindow, SurfaceErosionOpensTheCapAlongTheSphere)
{
  // The same window eroded along the surface (the rig's "erosion": "surface"): the whole
  // window is the cap above 40 degrees, and eroded by e along the sphere the cap above
  // 40 - e radians (geodesic offset of a circle of latitude).
  auto model = ShellModel();
  cw::Rig rig = WindowRig(false);
  rig.Parts[0].Window.Erosion = cw::RigWindow::Surface;
  const double whole = OuterArea(cw::GetPartMesh(model, 0));
  cw::CutModelOptions options;
  options.Interactive = true;
  auto removed = [&](double u1)
  {
    cw::CutRequest cut;
    cut.Part = "shell";
    cut.Range.U1 = u1;
    const cw::CutModelResult r = cw::CutModel(model, rig, { cut }, options);
    EXPECT_EQ(r.CutParts, std::vector<std::string>{ "shell" });
    return whole - OuterArea(cw::GetPartMesh(r.Model, 0));
  };
  auto cap = [](double polar) { return 2 * M_PI * (1 - std::cos(polar)); };
  const double polar = 40.0 * M_PI / 180.0;
  EXPECT_NEAR(removed(1.0), cap(polar), 0.06 * cap(polar));
  // u1 = 0.5: eroded by half the inradius, the curve's geodesic distance to the pole.
  const double half = removed(0.5);
  std::cout << "[ figures  ] surface erosion on the hemisphere: whole " << removed(1.0) << " (cap "
            << cap(polar) << "), half " << half << " (cap " << cap(polar / 2) << ")\n";
  EXPECT_NEAR(half, cap(polar / 2), 0.08 * cap(polar / 2));
}

TEST(RigWindow, PipelineCutStepsOpenTheFourSidedRectangle)
{
  auto model = ShellModel();
  vtkPolyData* mesh = cw::GetPartMesh(model, 0);
  const cw::Rig rig = WindowRig(true);
  const double whole = OuterArea(mesh);
  const cw::FilterDescription* cut = cw::FindFilter("cut");
  ASSERT_NE(cut, nullptr);
  auto removed = [&](double u0, double u1, double v0, double v1)
  {
    cw::ParameterValues v;
    v["u0"].Number = u0;
    v["u1"].Number = u1;
    v["v0"].Number = v0;
    v["v1"].Number = v1;
    v["volume"].String = "auto";
    return whole - OuterArea(cut->Run(mesh, v, &rig.Parts[0]));
  };
  const double full = removed(0, 1, 0, 1);
  const double cap = 2 * M_PI * (1 - std::cos(40.0 * M_PI / 180.0));
  EXPECT_NEAR(full, cap, 0.06 * cap);
  const double halfU = removed(0, 0.5, 0, 1), halfV = removed(0, 1, 0.5, 1);
  // Halves of a cap symmetric about its centre: each about half the window.
  EXPECT_NEAR(halfU, 0.5 * full, 0.1 * full);
  EXPECT_NEAR(halfV, 0.5 * full, 0.1 * full);
  const double centre = removed(0.25, 0.75, 0.25, 0.75);
  EXPECT_GT(centre, 0.0);
  EXPECT_LT(centre, 0.6 * halfU);
  // A closed rectangle leaves the part whole; the window is built once (cached).
  bool closed = false;
  cw::ParameterValues empty;
  empty["u1"].Number = 0.0;
  EXPECT_FALSE(cw::CutStepVolume(empty, rig.Parts[0], &closed, mesh).IsValid());
  EXPECT_TRUE(closed);
  EXPECT_EQ(
    cw::CachedRigWindow(rig.Parts[0], mesh).get(), cw::CachedRigWindow(rig.Parts[0], mesh).get());
  // Without the surface, a window step says what it needs.
  cw::ParameterValues open;
  open["u1"].Number = 1.0;
  EXPECT_THROW(cw::CutStepVolume(open, rig.Parts[0]), std::runtime_error);
}

TEST(RigWindow, WindowCutVolumeLiftsAlongItsDirection)
{
  auto shell = HemisphericalShell(0.92, 24, 64);
  vtkNew<vtkPoints> points;
  for (const cw::Vec3& p : Circle(48))
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkPolyData> curve;
  curve->SetPoints(points);
  vtkNew<vtkCwWindowCutVolume> window;
  window->SetInputData(shell);
  window->SetBoundingCurveData(curve);
  window->SetOffset(0.1);
  window->SetRegionToPlanar(); // the planar lift is what is tested (issue 24)
  // The share of the volume's points with a partner 2 * offset away along d: the two sheets
  // offset along d (a prism along the view) pair every point; offset along the surface
  // normals (no direction) only those on the normal through the pole.
  auto paired = [&](const Vector3d& d)
  {
    vtkPolyData* v = window->GetOutput();
    const vtkIdType n = v->GetNumberOfPoints();
    EXPECT_GT(n, 0);
    std::vector<Vector3d> p(static_cast<size_t>(n));
    for (vtkIdType i = 0; i < n; ++i)
    {
      v->GetPoint(i, p[size_t(i)].data());
    }
    const Vector3d step = 0.2 * d.normalized();
    int count = 0;
    for (const Vector3d& a : p)
    {
      for (const Vector3d& b : p)
      {
        if ((a - b - step).norm() < 1e-6 || (b - a - step).norm() < 1e-6)
        {
          ++count;
          break;
        }
      }
    }
    return n > 0 ? double(count) / double(n) : 0.0;
  };
  const Vector3d d(0.3, 0.0, 1.0);
  window->Update();
  EXPECT_LT(paired(d), 0.2);
  window->SetDirection(d.data());
  double got[3];
  window->GetDirection(got);
  EXPECT_EQ(Vector3d(got[0], got[1], got[2]), d);
  window->Update();
  EXPECT_GT(paired(d), 0.99);
  // The default (auto) takes the surface window on this thin shell: sheets along the sphere's
  // normals whatever the direction.
  window->SetRegionToAuto();
  window->Update();
  EXPECT_LT(paired(d), 0.2);
}

TEST(RigWindow, AutomaticCutawayOpensTheShellsWindowOverTheTarget)
{
  // Section 7.2 with a window as the shell's cut: a dome (the hemispherical shell) over a small
  // sphere, seen from above; the solver's parameter for the window is its erosion, 1 - U1.
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "shell";
  parts[0].Mesh = HemisphericalShell(0.92, 24, 64);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, 0.4);
  sphere->SetRadius(0.2);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  parts[1].Name = "target";
  parts[1].Mesh = sphere->GetOutput();
  auto model = cw::BuildModel(parts);
  cw::Rig rig = WindowRig(false);
  cw::RigPart target;
  target.Name = "target";
  target.Type = cw::PartType::Box;
  target.HasFrame = true;
  target.Frame.Origin = { { 0, 0, 0.4 } };
  target.Frame.ExtentMin = { { -0.2, -0.2, -0.2 } };
  target.Frame.ExtentMax = { { 0.2, 0.2, 0.2 } };
  rig.Parts.push_back(target);
  cw::CameraParameters camera;
  camera.Position = { { 0, 0, 10 } };
  camera.FocalPoint = { { 0, 0, 0 } };
  camera.ViewUp = { { 0, 1, 0 } };
  camera.ViewAngle = 15.0;

  vtkNew<vtkCwInsetSolver> solver;
  solver->SetInputDataObject(model);
  solver->SetRig(rig);
  solver->SetCamera(camera);
  solver->SetTargets({ "target" });
  solver->SetWidth(200);
  solver->SetHeight(200);
  solver->SetRayStride(2);
  solver->Update();
  const cw::PartCut& cut = solver->GetSolution().Final.Cuts[0];
  ASSERT_TRUE(cut.Open);
  EXPECT_FALSE(cut.Removed);
  EXPECT_EQ(cut.Range.U0, 0.0);
  // Not the whole window (its radius 0.64 against the target's 0.2), but more than the
  // target's footprint.
  EXPECT_LT(cut.Range.U1, 0.75);
  EXPECT_GT(cut.Range.U1, 0.2);
  // The hole encloses the target's footprint: its boundary, seen from the camera, keeps out of
  // the disc the target covers (radius 0.2 at the target's distance, 0.19 at the dome's).
  const auto window = cw::CachedRigWindow(rig.Parts[0], cw::GetPartMesh(model, 0));
  const std::vector<Vector3d> boundary = window->Boundary(cut.Range);
  ASSERT_FALSE(boundary.empty());
  for (const Vector3d& p : boundary)
  {
    EXPECT_GT(std::hypot(p.x(), p.y()) * 10.0 / (10.0 - p.z()), 0.2 * 10.0 / 9.6 - 1e-9);
  }
  // Target visibility: of the rays that meet the target, the share that meet it first.
  cw::ModelRayCaster caster(solver->GetOutput());
  int meets = 0, first = 0;
  for (const cw::ViewRay& ray : caster.CastGrid(camera, 200, 200, 1))
  {
    const auto hit = std::find_if(
      ray.Hits.begin(), ray.Hits.end(), [](const cw::RayHit& h) { return h.Part == 1; });
    if (hit != ray.Hits.end())
    {
      ++meets;
      first += hit == ray.Hits.begin();
    }
  }
  ASSERT_GT(meets, 100);
  EXPECT_GE(double(first) / meets, 0.9);
  std::printf("window [0, %.3f] (erosion %.3f), target visibility %.3f of %d rays\n", cut.Range.U1,
    1.0 - cut.Range.U1, double(first) / meets, meets);
  // The shell was cut by its window (caps through its thickness), not removed.
  vtkPolyData* shell = cw::GetPartMesh(solver->GetOutput(), 0);
  vtkDataArray* caps = shell->GetCellData()->GetArray("cut_surface");
  ASSERT_NE(caps, nullptr);
  EXPECT_GT(caps->GetRange()[1], 0.5);
  EXPECT_GT(
    OuterArea(shell), OuterArea(cw::GetPartMesh(model, 0)) - 2 * M_PI * (1 - std::cos(0.7)));
}

TEST(RigWindow, FourSidedMappingInvertsTheWindowsGrid)
{
  // The solver's (u, v) of a four-sided window are the window's own: a grid point maps back to
  // its (u, v) (within 2e-3: between its 32 x 32 cells the grid is bilinear, the window a Coons
  // patch); a point past the window's edge lies outside [0, 1]^2 and in no cut.
  auto model = ShellModel();
  const cw::Rig rig = WindowRig(true);
  const auto window = cw::CachedRigWindow(rig.Parts[0], cw::GetPartMesh(model, 0));
  ASSERT_TRUE(window->IsValid());
  const cw::PartMapping m(rig.Parts[0], window);
  ASSERT_TRUE(m.IsCuttable());
  ASSERT_TRUE(m.IsFourSidedWindow());
  EXPECT_FALSE(m.IsWindow());
  for (double u : { 0.05, 0.3, 0.5, 0.77, 0.95 })
  {
    for (double v : { 0.1, 0.42, 0.5, 0.9 })
    {
      const Vector3d t = m.ToParameters(window->FourSided()->Point(u, v));
      EXPECT_NEAR(t[0], u, 2e-3) << u << ", " << v;
      EXPECT_NEAR(t[1], v, 2e-3) << u << ", " << v;
      EXPECT_NEAR(t[2], 0.5, 0.05); // on the shell: the middle of its thickness
    }
  }
  cw::PartCut whole;
  whole.Open = true;
  const Vector3d pole(0, 0, 1), rim(std::sin(1.2), 0, std::cos(1.2)); // 69 degrees: outside
  EXPECT_TRUE(m.Contains(whole, pole));
  EXPECT_FALSE(m.Contains(whole, rim));
  const Vector3d t = m.ToParameters(rim);
  EXPECT_TRUE(t[0] < 0 || t[0] > 1 || t[1] < 0 || t[1] > 1) << t.transpose();
  // The axis lengths are the window's sides (a 40-degree cap: sides of about 0.9 and more).
  EXPECT_GT(m.AxisLengths()[0], 0.6);
  EXPECT_LT(m.AxisLengths()[0], 1.6);
  EXPECT_NEAR(m.AxisLengths()[2], 0.2, 1e-12); // twice the window's offset
}

TEST(RigWindow, AutomaticCutawayOpensTheFourSidedRectangleOverTheTarget)
{
  // Section 7.2 with a four-sided window as the shell's cut: the dome over a small sphere,
  // seen from above; the solver's cut is a rectangle of the window's (u, v), centred over the
  // target, smaller than the window, through the shell's thickness.
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "shell";
  parts[0].Mesh = HemisphericalShell(0.92, 24, 64);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0, 0, 0.4);
  sphere->SetRadius(0.2);
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  sphere->Update();
  parts[1].Name = "target";
  parts[1].Mesh = sphere->GetOutput();
  auto model = cw::BuildModel(parts);
  cw::Rig rig = WindowRig(true);
  cw::RigPart target;
  target.Name = "target";
  target.Type = cw::PartType::Box;
  target.HasFrame = true;
  target.Frame.Origin = { { 0, 0, 0.4 } };
  target.Frame.ExtentMin = { { -0.2, -0.2, -0.2 } };
  target.Frame.ExtentMax = { { 0.2, 0.2, 0.2 } };
  rig.Parts.push_back(target);
  cw::CameraParameters camera;
  camera.Position = { { 0, 0, 10 } };
  camera.FocalPoint = { { 0, 0, 0 } };
  camera.ViewUp = { { 0, 1, 0 } };
  camera.ViewAngle = 15.0;

  vtkNew<vtkCwInsetSolver> solver;
  solver->SetInputDataObject(model);
  solver->SetRig(rig);
  solver->SetCamera(camera);
  solver->SetTargets({ "target" });
  solver->SetWidth(200);
  solver->SetHeight(200);
  solver->SetRayStride(2);
  solver->Update();
  const cw::PartCut& cut = solver->GetSolution().Final.Cuts[0];
  ASSERT_TRUE(cut.Open);
  EXPECT_FALSE(cut.Removed);
  const cw::ParameterRange& r = cut.Range;
  std::printf(
    "rectangle [%.3f, %.3f] x [%.3f, %.3f], w [%.3f, %.3f]\n", r.U0, r.U1, r.V0, r.V1, r.W0, r.W1);
  EXPECT_EQ(r.W0, 0.0);
  EXPECT_EQ(r.W1, 1.0);
  // Smaller than the whole window on every side, about its centre (the target is under it).
  EXPECT_GT(r.U0, 0.05);
  EXPECT_LT(r.U1, 0.95);
  EXPECT_GT(r.V0, 0.05);
  EXPECT_LT(r.V1, 0.95);
  EXPECT_LT((r.U1 - r.U0) * (r.V1 - r.V0), 0.6);
  EXPECT_NEAR(0.5 * (r.U0 + r.U1), 0.5, 0.1);
  EXPECT_NEAR(0.5 * (r.V0 + r.V1), 0.5, 0.1);
  // The whole target is seen: every ray that meets it meets it first.
  cw::ModelRayCaster caster(solver->GetOutput());
  int meets = 0, first = 0;
  for (const cw::ViewRay& ray : caster.CastGrid(camera, 200, 200, 1))
  {
    const auto hit = std::find_if(
      ray.Hits.begin(), ray.Hits.end(), [](const cw::RayHit& h) { return h.Part == 1; });
    if (hit != ray.Hits.end())
    {
      ++meets;
      first += hit == ray.Hits.begin();
    }
  }
  ASSERT_GT(meets, 100);
  std::printf("target visibility %.3f of %d rays\n", double(first) / meets, meets);
  EXPECT_GE(double(first) / meets, 0.99);
  // The shell was cut by the rectangle (caps through its thickness), less than the window.
  vtkPolyData* shell = cw::GetPartMesh(solver->GetOutput(), 0);
  vtkDataArray* caps = shell->GetCellData()->GetArray("cut_surface");
  ASSERT_NE(caps, nullptr);
  EXPECT_GT(caps->GetRange()[1], 0.5);
  const double removed = OuterArea(cw::GetPartMesh(model, 0)) - OuterArea(shell);
  EXPECT_GT(removed, 0.0);
  EXPECT_LT(removed, 0.8 * 2 * M_PI * (1 - std::cos(40.0 * M_PI / 180.0)));
  // Saved as a pipeline cut step with the solver's volume ("mapping"), the range cuts the same.
  const cw::FilterDescription* step = cw::FindFilter("cut");
  ASSERT_NE(step, nullptr);
  cw::ParameterValues v;
  v["u0"].Number = r.U0;
  v["u1"].Number = r.U1;
  v["v0"].Number = r.V0;
  v["v1"].Number = r.V1;
  v["volume"].String = "mapping";
  vtkPolyData* before = cw::GetPartMesh(model, 0);
  const double viaStep = OuterArea(before) - OuterArea(step->Run(before, v, &rig.Parts[0]));
  EXPECT_NEAR(viaStep, removed, 0.02 * removed);
}

TEST(RigWindow, FourSidedGeodesicsOnTheirCorridorsAreThoseOnTheWholePatch)
{
  // Each grid geodesic computed on the faces its edge-path bound allows is the geodesic on the
  // whole patch (the corridor holds every path no longer than the bound).
  const cw::TriangleMesh shell = cw::ToTriangleMesh(HemisphericalShell(0.92, 24, 64));
  std::vector<Vector3d> curve;
  for (const cw::Vec3& p : Circle(48))
  {
    curve.emplace_back(p[0], p[1], p[2]);
  }
  cw::FourSidedWindowParameters parameters;
  parameters.Paths = 6;
  const cw::FourSidedWindow corridors(shell, curve, { { 0, 12, 24, 36 } }, parameters);
  parameters.Corridors = false;
  const cw::FourSidedWindow whole(shell, curve, { { 0, 12, 24, 36 } }, parameters);
  ASSERT_TRUE(corridors.IsValid()) << corridors.Error();
  ASSERT_TRUE(whole.IsValid()) << whole.Error();
  for (int i = 1; i + 1 < parameters.Paths; ++i)
  {
    for (const bool u : { true, false })
    {
      const auto& a = u ? corridors.UPath(i) : corridors.VPath(i);
      const auto& b = u ? whole.UPath(i) : whole.VPath(i);
      ASSERT_EQ(a.size(), b.size()) << i;
      for (size_t k = 0; k < a.size(); ++k)
      {
        EXPECT_LT((a[k] - b[k]).norm(), 1e-9) << i << " " << k;
      }
    }
  }
}
