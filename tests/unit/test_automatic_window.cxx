// The automatic freeform bounding curve from a view (Li et al. 2007, end of section 5.1): on a
// dome-shaped shell over a box, seen from above, the curve encloses the box's image and the
// window cut from it exposes the box.
#include "cwAutomaticWindow.h"
#include "cwCut.h"
#include "cwInteractiveCut.h"
#include "cwModel.h"
#include "cwViewRays.h"
#include "cwWindowCurve.h"
#include "cwWindowCut.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
using Eigen::Vector3d;

/// A closed dome: outer radius 1.5, inner 1.4, z >= 0, rim at z = 0, outward.
cw::TriangleMesh Dome(int rings, int segments)
{
  cw::TriangleMesh m;
  auto id = [&](int sheet, int i, int j)
  { return sheet * (rings * segments + 1) + (i == 0 ? 0 : 1 + (i - 1) * segments + j % segments); };
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    const double r = sheet == 0 ? 1.5 : 1.4;
    m.Points.emplace_back(0, 0, r);
    for (int i = 1; i <= rings; ++i)
    {
      const double p = 0.5 * M_PI * i / rings;
      for (int j = 0; j < segments; ++j)
      {
        const double a = 2 * M_PI * j / segments;
        m.Points.push_back(
          r * Vector3d(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p)));
      }
    }
  }
  auto add = [&](int sheet, std::array<int, 3> t)
  {
    if (sheet == 1)
    {
      std::swap(t[1], t[2]);
    }
    m.Triangles.push_back(t);
  };
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    for (int j = 0; j < segments; ++j)
    {
      add(sheet, { { id(sheet, 0, 0), id(sheet, 1, j), id(sheet, 1, j + 1) } });
      for (int i = 1; i < rings; ++i)
      {
        add(sheet, { { id(sheet, i, j), id(sheet, i + 1, j), id(sheet, i + 1, j + 1) } });
        add(sheet, { { id(sheet, i, j), id(sheet, i + 1, j + 1), id(sheet, i, j + 1) } });
      }
    }
  }
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { id(0, rings, j), id(1, rings, j), id(1, rings, j + 1) } });
    m.Triangles.push_back({ { id(0, rings, j), id(1, rings, j + 1), id(0, rings, j + 1) } });
  }
  if (cw::SignedVolume(m) < 0)
  {
    for (auto& t : m.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  return m;
}

/// The box [-0.4, 0.4]^2 x [0.2, 0.8].
cw::TriangleMesh Box()
{
  cw::TriangleMesh m;
  for (int k = 0; k < 8; ++k)
  {
    m.Points.emplace_back(k & 1 ? 0.4 : -0.4, k & 2 ? 0.4 : -0.4, k & 4 ? 0.8 : 0.2);
  }
  m.Triangles = { { { 0, 2, 1 } }, { { 1, 2, 3 } }, { { 4, 5, 6 } }, { { 5, 7, 6 } },
    { { 0, 1, 4 } }, { { 1, 5, 4 } }, { { 2, 6, 3 } }, { { 3, 6, 7 } }, { { 0, 4, 2 } },
    { { 2, 4, 6 } }, { { 1, 3, 5 } }, { { 3, 7, 5 } } };
  return m;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const cw::TriangleMesh& m)
{
  vtkNew<vtkPoints> points;
  for (const auto& p : m.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> Model(
  const cw::TriangleMesh& shell, const cw::TriangleMesh& box)
{
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "dome";
  parts[0].Mesh = ToPolyData(shell);
  parts[1].Name = "box";
  parts[1].Mesh = ToPolyData(box);
  return cw::BuildModel(parts);
}

/// Whether the ray from eye through p crosses the test box scaled by s / 0.4 about its centre
/// ([-s, s]^2 x [0.5 - 0.75 s, 0.5 + 0.75 s]), by the slab test.
bool RayCrossesBox(const Vector3d& eye, const Vector3d& p, double s)
{
  const Vector3d d = p - eye, lo(-s, -s, 0.5 - 0.75 * s), hi(s, s, 0.5 + 0.75 * s);
  double t0 = 0.0, t1 = HUGE_VAL;
  for (int k = 0; k < 3; ++k)
  {
    const double a = (lo[k] - eye[k]) / d[k], b = (hi[k] - eye[k]) / d[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  }
  return t0 <= t1;
}

/// Of the rays that cross the box, the fraction whose first crossing is the box.
double BoxExposed(vtkPartitionedDataSetCollection* model, const cw::CameraParameters& camera)
{
  const cw::ModelRayCaster caster(model);
  int crossing = 0, first = 0;
  for (const cw::ViewRay& ray : caster.CastGrid(camera, 200, 150, 2))
  {
    const bool box = std::any_of(
      ray.Hits.begin(), ray.Hits.end(), [](const cw::RayHit& h) { return h.Part == 1; });
    crossing += box;
    first += box && ray.Hits.front().Part == 1;
  }
  return crossing > 0 ? double(first) / crossing : 0.0;
}

TEST(AutomaticWindow, CurveFromAViewExposesTheBoxUnderADome)
{
  const cw::TriangleMesh dome = Dome(24, 64), box = Box();
  auto model = Model(dome, box);
  cw::CameraParameters camera;
  camera.Position = { { 0.3, 0.2, 6.0 } };
  camera.FocalPoint = { { 0.0, 0.0, 0.5 } };
  camera.ViewUp = { { 0, 1, 0 } };
  EXPECT_LT(BoxExposed(model, camera), 0.01); // hidden by the dome

  cw::AutomaticWindowParameters parameters;
  parameters.Width = 200;
  parameters.Height = 150;
  const cw::AutomaticWindowResult found = cw::AutomaticWindowCurve(model, 0, camera, parameters);
  ASSERT_TRUE(found.Ok) << found.Error;
  EXPECT_EQ(found.Regions, 1);
  EXPECT_GT(found.OccludingRays, 0);
  EXPECT_LT(found.OccludingRays, found.ShellRays); // the dome reaches beyond the box
  ASSERT_GE(found.Curve.size(), 8u);
  for (const Vector3d& p : found.Curve)
  {
    const Vector3d eye(camera.Position[0], camera.Position[1], camera.Position[2]);
    EXPECT_NEAR(p.norm(), 1.5, 0.01);               // on the outer surface
    EXPECT_FALSE(RayCrossesBox(eye, p, 0.4));       // outside the box's image
    EXPECT_TRUE(RayCrossesBox(eye, p, 0.4 * 1.25)); // but close to it
  }

  cw::FreeformWindowParameters window;
  // Deeper than the shell's thickness (0.1): the volume reaches the offset from the outer
  // surface, where the curve is (at 0.1 its far side lay on the inner surface, which the cut
  // need not get through). Seen along the view, as `cutaway cut --window PART:auto` makes it:
  // the dome is thin under the window, so the automatic erosion takes the prism along the view,
  // whose walls are along the view rays and hide none of the box (the surface window's walls,
  // along the dome's normals, hid 9% of it from this oblique view).
  window.Offset = 0.15;
  window.Direction = Vector3d(camera.Position[0] - camera.FocalPoint[0],
    camera.Position[1] - camera.FocalPoint[1], camera.Position[2] - camera.FocalPoint[2]);
  const cw::FreeformWindow freeform(dome, found.Curve, window);
  std::cout << "[ figures  ] dome window: fold " << freeform.SurfaceFold() << ", through "
            << freeform.Through() << "\n";
  EXPECT_EQ(freeform.Mode(), cw::FreeformWindowParameters::Planar);
  EXPECT_GT(freeform.Through(), 0.9);
  EXPECT_EQ(freeform.SurfaceFold(), 0.0);
  ASSERT_TRUE(freeform.IsValid());
  const cw::CutResult cut = cw::InteractiveCutter(dome).Cut(freeform.Volume(0.0));
  ASSERT_TRUE(cut.Ok) << cut.Error;
  auto opened = Model(cut.Mesh, box);
  EXPECT_GT(BoxExposed(opened, camera), 0.98);

  // Looking away from the model: nothing in view, no window.
  cw::CameraParameters away = camera;
  away.FocalPoint = { { 0.3, 0.2, 12.0 } };
  const cw::AutomaticWindowResult unseen = cw::AutomaticWindowCurve(model, 0, away, parameters);
  EXPECT_FALSE(unseen.Ok);
  EXPECT_NE(unseen.Error.find("not in view"), std::string::npos) << unseen.Error;
  // No such part.
  const cw::AutomaticWindowResult none = cw::AutomaticWindowCurve(model, 2, camera, parameters);
  EXPECT_FALSE(none.Ok);
  EXPECT_NE(none.Error.find("no such part"), std::string::npos) << none.Error;
}

TEST(WindowCurveFile, RoundTripsAndNamesBadFields)
{
  cw::WindowCurve curve;
  curve.Points = { { { 0, 0, 1 } }, { { 1, 0, 1 } }, { { 1, 1, 1 } }, { { 0, 1, 1 } } };
  curve.FourSided = true;
  curve.Corners = { { 0, 1, 2, 3 } };
  const cw::WindowCurve back = cw::ParseWindowCurve(cw::WindowCurveToJson(curve), "c.json");
  EXPECT_EQ(back.Points, curve.Points);
  EXPECT_TRUE(back.FourSided);
  EXPECT_EQ(back.Corners, curve.Corners);
  const cw::WindowCurve automatic = cw::ParseWindowCurve(
    "{\"points\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]],\"corners\":\"auto\"}", "c.json");
  EXPECT_TRUE(automatic.FourSided);
  EXPECT_EQ(automatic.Corners[0], -1);
  const cw::WindowCurve freeform =
    cw::ParseWindowCurve("{\"points\":[[0,0,0],[1,0,0],[1,1,0]]}", "c.json");
  EXPECT_FALSE(freeform.FourSided);
  const std::pair<const char*, const char*> bad[] = {
    { "[1,2]", "JSON object" },
    { "{}", "\"points\"" },
    { "{\"points\":[[0,0],[1,0,0],[1,1,0]]}", "points[0]" },
    { "{\"points\":[[0,0,0],[1,0,0]]}", "at least 3" },
    { "{\"points\":[[0,0,0],[1,0,0],[1,1,0],[0,1,0]],\"corners\":[0,1,2,9]}", "corners[3]" },
    { "{\"points\":[[0,0,0],[1,0,0],[1,1,0]],\"corners\":\"auto\"}", "at least 4" },
    { "not json", "not valid JSON" },
  };
  for (const auto& [text, field] : bad)
  {
    SCOPED_TRACE(text);
    try
    {
      cw::ParseWindowCurve(text, "c.json");
      ADD_FAILURE() << "accepted";
    }
    catch (const cw::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find("c.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

} // namespace
