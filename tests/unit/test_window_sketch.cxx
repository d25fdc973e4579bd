// Sketched window boundaries (issue 7; Li et al. 2007, section 5.1, last paragraph, Figure 11):
// strokes projected onto generated shapes against analytic answers (a screen circle over a
// sphere is a spherical cap), the four-sided sketch's silhouette and geodesic connections, and
// the rig windows the sketches make cut about the region drawn.
#include "cwCuttingTestShapes.h"
#include "cwInteractiveCut.h"
#include "cwRigWindow.h"
#include "cwStrokeView.h"
#include "cwWindowSketch.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace
{
using Eigen::Vector3d;

constexpr int Size = 400;

cw::TriangleMesh Sphere(double r, int rings, int segments)
{
  return cwtest::UvSphere(r, rings, segments);
}

/// An open tube of radius r along z, z in [-h/2, h/2].
cw::TriangleMesh Tube(double r, double h, int rings, int segments)
{
  cw::TriangleMesh m;
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      m.Points.push_back(Vector3d(r * std::cos(a), r * std::sin(a), -0.5 * h + h * i / rings));
    }
  }
  auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  return m;
}

/// The half of a sphere of radius r (centre 0) facing -y: a dome seen from the front.
cw::TriangleMesh Dome(double r, int rings, int segments)
{
  cw::TriangleMesh m;
  m.Points.push_back(Vector3d(0, -r, 0));
  for (int i = 1; i <= rings; ++i)
  {
    const double p = 0.5 * M_PI * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      m.Points.push_back(
        r * Vector3d(std::sin(p) * std::cos(a), -std::cos(p), std::sin(p) * std::sin(a)));
    }
  }
  auto id = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { 0, id(1, j + 1), id(1, j) } });
    for (int i = 1; i < rings; ++i)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  return m;
}

cw::Stroke StrokeFrom(const cw::CameraParameters& camera, std::vector<std::array<double, 2>> points)
{
  cw::Stroke s;
  s.Camera = camera;
  s.Width = Size;
  s.Height = Size;
  s.Points = std::move(points);
  s.Radius = 6;
  return s;
}

cw::CameraParameters Camera(const Vector3d& eye, const Vector3d& up)
{
  cw::CameraParameters c;
  c.Position = { { eye.x(), eye.y(), eye.z() } };
  c.FocalPoint = { { 0, 0, 0 } };
  c.ViewUp = { { up.x(), up.y(), up.z() } };
  c.ViewAngle = 30;
  return c;
}

/// A closed screen circle (first point repeated last).
std::vector<std::array<double, 2>> Circle(double cx, double cy, double radius, int n = 180)
{
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k <= n; ++k)
  {
    const double a = 2 * M_PI * k / n;
    points.push_back({ { cx + radius * std::cos(a), cy + radius * std::sin(a) } });
  }
  return points;
}

/// Distance from p to the mesh's nearest triangle (exact point-triangle distance).
double DistanceToMesh(const cw::TriangleMesh& m, const Vector3d& p)
{
  double best = HUGE_VAL;
  for (const auto& t : m.Triangles)
  {
    const Vector3d a = m.Points[t[0]], b = m.Points[t[1]], c = m.Points[t[2]];
    const Vector3d n = (b - a).cross(c - a).normalized();
    const Vector3d q = p - n.dot(p - a) * n;
    const bool inside = n.dot((b - a).cross(q - a)) >= 0 && n.dot((c - b).cross(q - b)) >= 0 &&
      n.dot((a - c).cross(q - c)) >= 0;
    double d = inside ? std::abs(n.dot(p - a)) : HUGE_VAL;
    for (const auto& [u, v] : { std::pair(a, b), std::pair(b, c), std::pair(c, a) })
    {
      const double s = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - (u + s * (v - u))).norm());
    }
    best = std::min(best, d);
  }
  return best;
}

double RemovedArea(const cw::TriangleMesh& part, const cw::RigWindow& window)
{
  cw::RigPart rigPart;
  rigPart.Name = "shell";
  rigPart.Type = cw::PartType::Shell;
  rigPart.HasWindow = true;
  rigPart.Window = window;
  const cw::RigWindowCut cut(rigPart, part);
  EXPECT_TRUE(cut.IsValid()) << cut.Error();
  const cw::CuttingVolume volume = cut.Volume(cw::ParameterRange{});
  EXPECT_TRUE(volume.IsValid());
  const cw::CutResult result = cw::CutPartInteractive(part, volume);
  EXPECT_TRUE(result.Ok) << result.Error;
  double kept = 0;
  for (size_t i = 0; i < result.Mesh.Triangles.size(); ++i)
  {
    if (!result.CutSurface[i])
    {
      const auto& t = result.Mesh.Triangles[i];
      kept += 0.5 *
        (result.Mesh.Points[t[1]] - result.Mesh.Points[t[0]])
          .cross(result.Mesh.Points[t[2]] - result.Mesh.Points[t[0]])
          .norm();
    }
  }
  return cw::SurfaceArea(part) - kept;
}

// A circle drawn over a sphere seen head-on: the rays through it form a cone about the view
// axis, which meets the sphere in a circle of polar angle theta; the window is that cap.
TEST(WindowSketch, CircleOverSphereIsTheSphericalCap)
{
  const double R = 1.0, D = 5.0, rho = 60.0;
  const cw::TriangleMesh sphere = Sphere(R, 40, 80);
  const cw::Stroke stroke = StrokeFrom(Camera({ 0, 0, D }, { 0, 1, 0 }), Circle(200, 200, rho));

  const double alpha = std::atan(rho / (0.5 * Size) * std::tan(15.0 * M_PI / 180.0));
  const double t =
    D * std::cos(alpha) - std::sqrt(D * D * std::cos(alpha) * std::cos(alpha) - D * D + R * R);
  const double capZ = D - t * std::cos(alpha); // cos(theta) * R
  const double capArea = 2 * M_PI * R * (R - capZ);

  const cw::ProjectedStroke projected = cw::ProjectStrokeOntoPart(sphere, stroke);
  ASSERT_EQ(projected.Pieces.size(), 1u);
  EXPECT_EQ(projected.Hits, projected.Samples);

  const cw::WindowSketchResult r = cw::SketchFreeformWindow(sphere, stroke);
  ASSERT_TRUE(r.Ok) << r.Error;
  EXPECT_FALSE(r.Window.Curve.FourSided);
  ASSERT_GE(r.Window.Curve.Points.size(), 100u);
  const cw::StrokeView view(stroke);
  double perimeter = 0;
  for (size_t i = 0; i < r.Window.Curve.Points.size(); ++i)
  {
    const auto& a = r.Window.Curve.Points[i];
    const auto& b = r.Window.Curve.Points[(i + 1) % r.Window.Curve.Points.size()];
    perimeter += (Vector3d(b[0], b[1], b[2]) - Vector3d(a[0], a[1], a[2])).norm();
  }
  for (size_t i = 0; i < r.Window.Curve.Points.size(); ++i)
  {
    const auto& a = r.Window.Curve.Points[i];
    if (i % 4)
    {
      continue;
    }
    const auto& b = r.Window.Curve.Points[(i + 1) % r.Window.Curve.Points.size()];
    const Vector3d p(a[0], a[1], a[2]);
    // On the triangulated sphere (and so within its chord error of radius R), on the near side,
    // and seen on the drawn circle.
    EXPECT_LT(DistanceToMesh(sphere, p), 1e-6 * R) << i;
    EXPECT_NEAR(p.norm(), R, 1e-3 * R) << i;
    EXPECT_NEAR(p.z(), capZ, 2e-3 * R) << i;
    const cw::ProjectedPoint s = view.Project(a);
    EXPECT_NEAR(std::hypot(s.X - 200, s.Y - 200), rho, 0.5) << i;
  }
  // Closed: the last point joins the first, and no step is longer than a triangle.
  const double circle = 2 * M_PI * std::sqrt(R * R - capZ * capZ);
  EXPECT_NEAR(perimeter, circle, 0.01 * circle);
  // Lifted toward the camera.
  EXPECT_GT(r.Window.Direction[2], 0.0);

  // The window cut through the rig window removes the cap.
  EXPECT_NEAR(RemovedArea(sphere, r.Window), capArea, 0.05 * capArea);
}

TEST(WindowSketch, StrokePartlyOffTheSurfaceKeepsTheOnSurfacePart)
{
  const double R = 1.0;
  const cw::TriangleMesh sphere = Sphere(R, 32, 64);
  // The sphere's outline is a circle of ~152 pixels about the centre; this circle straddles it.
  const cw::Stroke stroke =
    StrokeFrom(Camera({ 0, 0, 5 }, { 0, 1, 0 }), Circle(200 + 150, 200, 60));
  const cw::ProjectedStroke projected = cw::ProjectStrokeOntoPart(sphere, stroke);
  ASSERT_EQ(projected.Pieces.size(), 1u); // the loop starts off the sphere's edge... and returns
  EXPECT_GT(projected.Hits, projected.Samples / 4);
  EXPECT_LT(projected.Hits, 3 * projected.Samples / 4);
  const cw::StrokeView view(stroke);
  for (size_t i = 0; i < projected.Pieces[0].size(); i += 3)
  {
    const Vector3d& p = projected.Pieces[0][i];
    EXPECT_LT(DistanceToMesh(sphere, p), 1e-6);
    const cw::ProjectedPoint s = view.Project({ { p.x(), p.y(), p.z() } });
    EXPECT_NEAR(std::hypot(s.X - 350, s.Y - 200), 60, 0.5);
  }
  // The window: the on-surface arc closed along the sphere near its silhouette.
  const cw::WindowSketchResult r = cw::SketchFreeformWindow(sphere, stroke);
  ASSERT_TRUE(r.Ok) << r.Error;
  for (size_t i = 0; i < r.Window.Curve.Points.size(); i += 3)
  {
    const auto& a = r.Window.Curve.Points[i];
    EXPECT_LT(DistanceToMesh(sphere, Vector3d(a[0], a[1], a[2])), 1e-6);
  }
}

TEST(WindowSketch, MissesAndEmptyLoopsAreErrors)
{
  const cw::TriangleMesh sphere = Sphere(1.0, 24, 48);
  const cw::CameraParameters camera = Camera({ 0, 0, 5 }, { 0, 1, 0 });
  const cw::WindowSketchResult off =
    cw::SketchFreeformWindow(sphere, StrokeFrom(camera, Circle(30, 30, 20)));
  EXPECT_FALSE(off.Ok);
  EXPECT_NE(off.Error.find("misses the part"), std::string::npos) << off.Error;
  const cw::WindowSketchResult line = cw::SketchFreeformWindow(
    sphere, StrokeFrom(camera, { { { 150, 200 } }, { { 250, 200 } }, { { 150, 200 } } }));
  EXPECT_FALSE(line.Ok);
  EXPECT_NE(line.Error.find("encloses nothing"), std::string::npos) << line.Error;
  const cw::WindowSketchResult four =
    cw::SketchFourSidedWindow(sphere, StrokeFrom(camera, { { { 150, 180 } }, { { 250, 180 } } }),
      StrokeFrom(camera, { { { 10, 10 } }, { { 50, 10 } } }));
  EXPECT_FALSE(four.Ok);
  EXPECT_NE(four.Error.find("second stroke misses"), std::string::npos) << four.Error;
}

/// Two horizontal strokes across the view (Figure 11).
std::pair<cw::Stroke, cw::Stroke> TwoStrokes(const cw::CameraParameters& camera)
{
  std::vector<std::array<double, 2>> top, bottom;
  for (int x = 40; x <= 360; x += 4)
  {
    top.push_back({ { double(x), 140.0 } });
    bottom.push_back({ { double(400 - x), 260.0 } }); // drawn the other way
  }
  return { StrokeFrom(camera, top), StrokeFrom(camera, bottom) };
}

// Over a cylinder seen from the side the strokes run off both sides: their ends lie on the
// silhouette, and the connections hug it (points where the surface is seen edge-on).
TEST(WindowSketch, FourSidedOverCylinderFollowsTheSilhouette)
{
  const cw::TriangleMesh tube = Tube(1.0, 4.0, 8, 64);
  const Vector3d eye(0, -8, 0);
  const auto [first, second] = TwoStrokes(Camera(eye, { 0, 0, 1 }));
  const cw::WindowSketchResult r = cw::SketchFourSidedWindow(tube, first, second);
  ASSERT_TRUE(r.Ok) << r.Error;
  ASSERT_TRUE(r.Window.Curve.FourSided);
  const auto& c = r.Window.Curve.Corners;
  EXPECT_TRUE(c[0] < c[1] && c[1] < c[2] && c[2] < c[3]);
  EXPECT_LT(c[3], static_cast<int>(r.Window.Curve.Points.size()));
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(r.Connections[k], cw::SketchConnection::Silhouette) << k;
    ASSERT_GE(r.ConnectionPaths[k].size(), 2u);
    const auto& path = r.ConnectionPaths[k];
    for (size_t i = 0; i < path.size(); ++i)
    {
      const Vector3d& p = path[i];
      const Vector3d n = Vector3d(p.x(), p.y(), 0).normalized();
      EXPECT_NEAR(p.head<2>().norm(), 1.0, 1e-3);
      // Seen edge-on: the normal is perpendicular to the ray, to the mesh's facet angle along
      // the silhouette; the ends are the strokes' last hits, within a pixel of the outline
      // (which at grazing incidence is up to ~0.15 rad of normal).
      const double tolerance = i == 0 || i + 1 == path.size() ? 0.2 : 2 * M_PI / 64;
      EXPECT_LT(std::abs(n.dot((eye - p).normalized())), tolerance) << k << " " << i;
    }
  }
  // The window cut removes the front of the tube between the strokes: the visible arc (the
  // tangent points from the eye at angle acos(1/8) either side of the front) times the height.
  const double z0 = r.Window.Curve.Points[c[0]][2], z1 = r.Window.Curve.Points[c[3]][2];
  const double expected = 2 * std::acos(1.0 / 8.0) * std::abs(z0 - z1);
  EXPECT_NEAR(RemovedArea(tube, r.Window), expected, 0.1 * expected);
}

// The same strokes over a larger dome end inside its outline, far from the silhouette: the
// connections are geodesics (great-circle arcs).
TEST(WindowSketch, FourSidedOverDomeConnectsByGeodesics)
{
  const double R = 3.0;
  const cw::TriangleMesh dome = Dome(R, 24, 64);
  const auto [first, second] = TwoStrokes(Camera({ 0, -8, 0 }, { 0, 0, 1 }));
  const cw::WindowSketchResult r = cw::SketchFourSidedWindow(dome, first, second);
  ASSERT_TRUE(r.Ok) << r.Error;
  for (int k = 0; k < 2; ++k)
  {
    EXPECT_EQ(r.Connections[k], cw::SketchConnection::Geodesic) << k;
    const auto& path = r.ConnectionPaths[k];
    ASSERT_GE(path.size(), 2u);
    double length = 0;
    for (size_t i = 1; i < path.size(); ++i)
    {
      length += (path[i] - path[i - 1]).norm();
    }
    const double arc = R * std::acos(path.front().normalized().dot(path.back().normalized()));
    EXPECT_NEAR(length, arc, 0.01 * arc) << k;
  }
  cw::RigPart part;
  part.Type = cw::PartType::Shell;
  part.HasWindow = true;
  part.Window = r.Window;
  EXPECT_TRUE(cw::RigWindowCut(part, dome).IsValid());
}

/// A flat plate in the plane y = 0, x in [-1, 1], z in [-1, 1], whose right edge is a zigzag:
/// every other row of vertices reaches out to x = 1 + tooth, the others end at x = 1.
cw::TriangleMesh ZigzagPlate(double tooth, int rows, int columns)
{
  cw::TriangleMesh m;
  for (int i = 0; i <= rows; ++i)
  {
    const double z = -1.0 + 2.0 * i / rows;
    for (int j = 0; j <= columns; ++j)
    {
      const double x = j < columns ? -1.0 + 2.0 * j / columns : 1.0 + (i % 2 ? tooth : 0.0);
      m.Points.push_back(Vector3d(x, 0, z));
    }
  }
  auto id = [&](int i, int j) { return i * (columns + 1) + j; };
  for (int i = 0; i < rows; ++i)
  {
    for (int j = 0; j < columns; ++j)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  return m;
}

// The strokes run off both sides of a plate seen face-on, so all four ends lie on its border (its
// silhouette). On the straight left edge the border path is the geodesic and is taken; on the
// zigzag right edge the border path in and out of the teeth is ~6 times the geodesic (past
// SilhouettePathLengthRatio), so the geodesic past the teeth's roots is taken instead.
TEST(WindowSketch, FourSidedLongSilhouetteDetourFallsBackToTheGeodesic)
{
  const cw::TriangleMesh plate = ZigzagPlate(0.3, 40, 20);
  const auto [first, second] = TwoStrokes(Camera({ 0, -8, 0 }, { 0, 0, 1 }));
  const cw::WindowSketchResult r = cw::SketchFourSidedWindow(plate, first, second);
  ASSERT_TRUE(r.Ok) << r.Error;
  auto length = [](const std::vector<Vector3d>& path)
  {
    double l = 0;
    for (size_t i = 1; i < path.size(); ++i)
    {
      l += (path[i] - path[i - 1]).norm();
    }
    return l;
  };
  // Connection 0 joins the right ends (the first stroke is drawn left to right), 1 the left.
  ASSERT_GE(r.ConnectionPaths[0].size(), 2u);
  ASSERT_GE(r.ConnectionPaths[1].size(), 2u);
  const auto& right = r.ConnectionPaths[0];
  const auto& left = r.ConnectionPaths[1];
  const double rightSpan = std::abs(right.front().z() - right.back().z());
  const double leftSpan = std::abs(left.front().z() - left.back().z());
  // The strokes at rows 140 and 260 of 400 pixels from distance 8 with a 30 degree view: z =
  // +-60 / 200 * 8 tan(15 degrees) = +-0.643.
  EXPECT_NEAR(rightSpan, 2 * 0.643, 0.02);
  EXPECT_NEAR(leftSpan, 2 * 0.643, 0.02);
  EXPECT_EQ(r.Connections[0], cw::SketchConnection::Geodesic);
  // The geodesic: nearly straight down past the roots of the teeth (x = 1), at most the ends'
  // offsets along the teeth longer than the span; the border would be ~26 teeth edges of 0.30.
  EXPECT_LT(length(right), rightSpan + 2 * 0.3 + 1e-6);
  EXPECT_GT(length(right), rightSpan - 1e-6);
  for (size_t i = 1; i + 1 < right.size(); ++i)
  {
    EXPECT_NEAR(right[i].x(), 1.0, 1e-9) << i; // inner points at the teeth's roots
  }
  EXPECT_EQ(r.Connections[1], cw::SketchConnection::Silhouette);
  // Along the left edge; its ends are the strokes' last hits, within a pixel (0.0107) of it.
  for (size_t i = 0; i < left.size(); ++i)
  {
    EXPECT_NEAR(left[i].x(), -1.0, i == 0 || i + 1 == left.size() ? 0.0107 : 1e-9) << i;
  }
  EXPECT_NEAR(length(left), leftSpan, 2 * 0.0107);
}

} // namespace
