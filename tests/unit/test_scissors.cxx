// Intelligent scissors (Funkhouser et al. 2004, section 4): the projection matches vtkCamera,
// the depth buffer, the graph (merging, dihedral angles), the cut of two overlapping spheres
// along their crease from one sloppy stroke, over-draw locality, laser mode, the split of a
// finger into two connected parts, stroke JSON errors, and the vtkCwScissorCut adaptor.
#include "cwIntelligentScissors.h"
#include "cwResourceLimits.h"
#include "cwScissorShapes.h"
#include "cwStroke.h"
#include "cwStrokeFaces.h"
#include "cwTestUtil.h"
#include "vtkCwScissorCut.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkIntArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <set>

namespace
{

using cwtest::V3;

V3 Normalized(V3 a)
{
  const double n = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  return { { a[0] / n, a[1] / n, a[2] / n } };
}
V3 Cross(const V3& a, const V3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}

/// The two-sphere scene: crease circle of radius sqrt(1 - c^2) about `Axis` (tilted).
struct SphereScene
{
  double C = 0.7;
  cw::IndexedMesh Mesh;
  V3 Axis, U, W;
  double CreaseRadius;
  cw::Stroke View = cwtest::FrontView(640, 480, 5.0, 15.0);

  explicit SphereScene(int steps = 40, int segments = 96)
  {
    this->Mesh = cwtest::TwoSpheres(this->C, steps, segments);
    const auto R = cwtest::RotationZY(0.35, 0.25);
    cwtest::Rotate(this->Mesh, R);
    this->Axis = { { R[0][0], R[1][0], R[2][0] } };
    this->CreaseRadius = std::sqrt(1 - this->C * this->C);
    const double h = this->Axis[1];
    this->U = Normalized({ { -h * this->Axis[0], 1 - h * this->Axis[1], -h * this->Axis[2] } });
    this->W = Cross(this->Axis, this->U);
  }
  V3 Crease(double t) const
  {
    const double c = std::cos(t), s = std::sin(t);
    return { { this->CreaseRadius * (c * this->U[0] + s * this->W[0]),
      this->CreaseRadius * (c * this->U[1] + s * this->W[1]),
      this->CreaseRadius * (c * this->U[2] + s * this->W[2]) } };
  }
  /// Front crease points (normal . +z > minFacing), top to bottom, as a stroke.
  cw::Stroke CreaseStroke(double offset, double wobble, double minFacing = 0.35) const
  {
    std::vector<V3> front;
    for (int i = 0; i <= 400; ++i)
    {
      const double t = 2 * cwtest::Pi * i / 400;
      const V3 p = this->Crease(t);
      if (p[2] / this->CreaseRadius > minFacing)
      {
        front.push_back(p);
      }
    }
    // Order top to bottom on screen (world y descending).
    std::sort(front.begin(), front.end(), [](const V3& a, const V3& b) { return a[1] > b[1]; });
    cw::Stroke s = this->View;
    s.Points = cwtest::Project(s, front, offset, wobble);
    return s;
  }
};

/// An over-draw that leaves the crease near its top, bows 40 px onto one sphere and comes
/// back to the crease at the middle.
cw::Stroke BowedOverDraw(const SphereScene& scene)
{
  const cw::Stroke crease = scene.CreaseStroke(0, 0);
  const size_t n = crease.Points.size();
  const auto p1 = crease.Points[n / 5], p2 = crease.Points[n / 2];
  cw::Stroke over = scene.View;
  over.Radius = 15;
  for (int i = 0; i <= 20; ++i)
  {
    const double t = i / 20.0;
    const double bow = 40 * std::sin(cwtest::Pi * t);
    over.Points.push_back({ { p1[0] + t * (p2[0] - p1[0]) - bow, p1[1] + t * (p2[1] - p1[1]) } });
  }
  return over;
}

double MaxDistanceToCrease(const SphereScene& scene, const cw::IntelligentScissors& sc)
{
  double worst = 0;
  for (int v : sc.GetContour())
  {
    worst = std::max(
      worst, cwtest::DistanceToCircle(sc.GetGraph().Points[v], scene.Axis, scene.CreaseRadius));
  }
  return worst;
}

double SegmentDistance(double x, double y, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(x - ax - t * dx, y - ay - t * dy);
}

/// Turns of the loop around the axis (signed).
double Winding(const cw::IntelligentScissors& sc, const V3& u, const V3& w)
{
  const auto& loop = sc.GetContour();
  double total = 0;
  auto angle = [&](int v)
  {
    const V3& p = sc.GetGraph().Points[v];
    return std::atan2(
      p[0] * w[0] + p[1] * w[1] + p[2] * w[2], p[0] * u[0] + p[1] * u[1] + p[2] * u[2]);
  };
  for (size_t i = 0; i < loop.size(); ++i)
  {
    double d = angle(loop[(i + 1) % loop.size()]) - angle(loop[i]);
    d = std::remainder(d, 2 * cwtest::Pi);
    total += d;
  }
  return total / (2 * cwtest::Pi);
}

} // namespace

TEST(StrokeView, MatchesVtkCameraProjection)
{
  cw::Stroke s = cwtest::FrontView(800, 500, 1, 10);
  s.Camera.Position = { { 3.0, -2.0, 7.0 } };
  s.Camera.FocalPoint = { { 0.5, 0.25, -0.5 } };
  s.Camera.ViewUp = { { 0.2, 1.0, 0.1 } };
  s.Camera.ViewAngle = 40;
  s.Points = { { { 0, 0 } } };
  const cw::StrokeView view(s);
  vtkNew<vtkCamera> cam;
  cam->SetPosition(s.Camera.Position.data());
  cam->SetFocalPoint(s.Camera.FocalPoint.data());
  cam->SetViewUp(s.Camera.ViewUp.data());
  cam->SetViewAngle(s.Camera.ViewAngle);
  cam->SetClippingRange(0.1, 100);
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(800.0 / 500.0, -1, 1);
  for (const V3& p : { V3{ { 0.5, 0.25, -0.5 } }, V3{ { 1, 2, 0 } }, V3{ { -2, 0.5, 1 } } })
  {
    const double in[4] = { p[0], p[1], p[2], 1 };
    double out[4];
    m->MultiplyPoint(in, out);
    const double x = (out[0] / out[3] + 1) * 0.5 * 800, y = (1 - out[1] / out[3]) * 0.5 * 500;
    const cw::ProjectedPoint q = view.Project(p);
    ASSERT_TRUE(q.Valid);
    EXPECT_NEAR(q.X, x, 1e-9);
    EXPECT_NEAR(q.Y, y, 1e-9);
  }
  // The focal point is the viewport centre; a point behind the eye is not projected.
  EXPECT_NEAR(view.Project(s.Camera.FocalPoint).X, 400, 1e-9);
  EXPECT_FALSE(view.Project({ { 6.0, -4.0, 14.0 } }).Valid);
}

TEST(StrokeView, CentrelineDistanceAndSide)
{
  cw::Stroke s = cwtest::FrontView(100, 100, 1, 5);
  s.Points = { { { 10, 10 } }, { { 50, 10 } }, { { 50, 60 } } };
  const cw::StrokeView v(s);
  EXPECT_DOUBLE_EQ(v.DistanceToCentreline(30, 14), 4);
  EXPECT_DOUBLE_EQ(v.DistanceToCentreline(53, 40), 3);
  EXPECT_DOUBLE_EQ(v.DistanceToCentreline(50, 65), 5);
  EXPECT_NE(v.SideOfCentreline(30, 5), v.SideOfCentreline(30, 15));
}

TEST(DepthBuffer, NearSurfaceHidesFarPoints)
{
  cw::Stroke s = cwtest::FrontView(64, 64, 5, 5);
  s.Points = { { { 0, 0 } } };
  const cw::StrokeView v(s);
  // A square at z = 0 in front of a point at z = -1.
  std::vector<cw::ProjectedPoint> pts;
  for (const V3& p :
    { V3{ { -1, -1, 0 } }, V3{ { 1, -1, 0 } }, V3{ { 1, 1, 0 } }, V3{ { -1, 1, 0 } } })
  {
    pts.push_back(v.Project(p));
  }
  cw::DepthBuffer z(64, 64);
  z.Rasterize(pts, { { { 0, 1, 2 } }, { { 0, 2, 3 } } });
  EXPECT_NEAR(z.At(32, 32), 5.0, 1e-3);
  EXPECT_TRUE(std::isinf(z.At(0, 0)));
  EXPECT_TRUE(z.Visible(v.Project({ { 0.2, 0.1, 0.0 } }), 0.01));
  EXPECT_FALSE(z.Visible(v.Project({ { 0.2, 0.1, -1.0 } }), 0.01));
  EXPECT_TRUE(z.Visible(v.Project({ { 0.2, 0.1, 1.0 } }), 0.01));
  // Culling keeps the square, which faces the eye, and drops it turned away.
  cw::DepthBuffer front(64, 64), back(64, 64);
  front.Rasterize(pts, { { { 0, 1, 2 } }, { { 0, 2, 3 } } }, true);
  back.Rasterize(pts, { { { 0, 2, 1 } }, { { 0, 3, 2 } } }, true);
  EXPECT_NEAR(front.At(32, 32), 5.0, 1e-3);
  EXPECT_TRUE(std::isinf(back.At(32, 32)));
}

TEST(DepthBuffer, PointBehindASilhouetteIsHiddenAndTheSilhouettesOwnVerticesAreNot)
{
  cw::Stroke s = cwtest::FrontView(64, 64, 5, 5);
  s.Points = { { { 0, 0 } } };
  const cw::StrokeView v(s);
  std::vector<cw::ProjectedPoint> pts;
  for (const V3& p :
    { V3{ { -1, -1, 0 } }, V3{ { 1, -1, 0 } }, V3{ { 1, 1, 0 } }, V3{ { -1, 1, 0 } } })
  {
    pts.push_back(v.Project(p));
  }
  const std::vector<std::array<int, 3>> square = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };
  cw::DepthBuffer z(64, 64);
  z.Rasterize(pts, square);
  // A point 1 behind the square whose projection lies less than a pixel inside the square's
  // right edge, on a drawn pixel: the square hides it, though a pixel beside it is empty.
  const double edge = pts[1].X;
  bool tried = false;
  for (double x = 1.0; x < 1.3; x += 1e-3)
  {
    const cw::ProjectedPoint q = v.Project({ { x, 0.1, -1.0 } });
    const int i = static_cast<int>(q.X), j = static_cast<int>(q.Y);
    if (q.X > edge - 1 && q.X < edge - 0.3 && std::isfinite(z.At(i, j)) &&
      std::isinf(z.At(i + 1, j)))
    {
      tried = true;
      EXPECT_FALSE(z.Visible(q, 0.01)) << "x " << x << " pixel " << q.X << " edge " << edge;
    }
  }
  EXPECT_TRUE(tried);
  // A sphere's own vertices on its front side next to the silhouette stay visible, though
  // the pixels inside the silhouette show its surface well in front of them (grazing): one of
  // the pixels around each shows one of its triangles.
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= 40; ++i)
  {
    profile.emplace_back(std::cos(cwtest::Pi * i / 40), std::sin(cwtest::Pi * i / 40));
  }
  const cw::IndexedMesh sphere = cwtest::Revolve(profile, 96);
  cw::Stroke big = cwtest::FrontView(256, 256, 5, 5);
  big.Points = { { { 0, 0 } } };
  const cw::StrokeView bv(big);
  std::vector<cw::ProjectedPoint> q;
  for (const V3& p : sphere.Points)
  {
    q.push_back(bv.Project(p));
  }
  cw::DepthBuffer zs(256, 256);
  zs.Rasterize(q, sphere.Triangles, true);
  int rim = 0;
  for (size_t k = 0; k < sphere.Points.size(); ++k)
  {
    const V3& p = sphere.Points[k];
    // In front of the silhouette (seen from z = 5 it lies at z = 1/5), within about 2 px.
    if (p[2] > 0.2 && p[2] < 0.3)
    {
      ++rim;
      EXPECT_TRUE(zs.Visible(q[k], 0.03, static_cast<int>(k), sphere.Triangles)) << "vertex " << k;
    }
  }
  EXPECT_GT(rim, 20);
}

TEST(ScissorGraph, MergesSoupAndMeasuresCrease)
{
  const cw::IndexedMesh indexed = cwtest::TwoSpheres(0.7, 10, 24);
  const cw::ScissorGraph a = cw::BuildScissorGraph(indexed, 1e-7);
  const cw::ScissorGraph b = cw::BuildScissorGraph(cwtest::Soup(indexed), 1e-7);
  EXPECT_EQ(a.NumberOfPoints(), static_cast<int>(indexed.Points.size()));
  EXPECT_EQ(b.NumberOfPoints(), a.NumberOfPoints());
  EXPECT_EQ(b.NumberOfEdges(), a.NumberOfEdges());
  // Closed: every edge has two faces; Euler characteristic 2.
  for (int e = 0; e < a.NumberOfEdges(); ++e)
  {
    ASSERT_EQ(a.EdgeFaceStart[e + 1] - a.EdgeFaceStart[e], 2);
  }
  EXPECT_TRUE(a.Closed);
  EXPECT_EQ(a.NumberOfPoints() - a.NumberOfEdges() + static_cast<int>(a.Triangles.size()), 2);
  // Crease edges (on x = 0) are concave: theta = pi - the angle between the normals of the
  // faces beside the crease, which lie half a ring step (acos(-c) / steps) from it.
  const double expected = 2 * std::acos(0.7) + std::acos(-0.7) / 10;
  int creaseEdges = 0;
  for (int e = 0; e < a.NumberOfEdges(); ++e)
  {
    const auto& p = a.Points[a.Edges[e][0]];
    const auto& q = a.Points[a.Edges[e][1]];
    if (std::abs(p[0]) < 1e-12 && std::abs(q[0]) < 1e-12)
    {
      ++creaseEdges;
      EXPECT_NEAR(a.Dihedral[e], expected, 0.02);
    }
    else
    {
      EXPECT_GT(a.Dihedral[e], cwtest::Pi - 1e-9); // spheres are convex elsewhere
    }
  }
  EXPECT_EQ(creaseEdges, 24);
  // An inside-out copy gets the same angles (its volume is negative, so it is flipped).
  cw::IndexedMesh inverted = indexed;
  for (auto& t : inverted.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  const cw::ScissorGraph c = cw::BuildScissorGraph(inverted, 1e-7);
  for (int e = 0; e < a.NumberOfEdges(); ++e)
  {
    const int f = c.FindEdge(a.Edges[e][0], a.Edges[e][1]);
    ASSERT_GE(f, 0);
    ASSERT_NEAR(c.Dihedral[f], a.Dihedral[e], 1e-9);
  }
}

TEST(ScissorGraph, OrientsEachComponentConsistentlyAndOutward)
{
  // A web model's winding: every third face of the two-sphere mesh turned over, and a second
  // component, a small sphere, inside out (the total volume stays positive). Valleys and
  // ridges must come out as for the consistently outward mesh.
  const cw::IndexedMesh indexed = cwtest::TwoSpheres(0.7, 10, 24);
  const cw::ScissorGraph a = cw::BuildScissorGraph(indexed, 1e-7);
  cw::IndexedMesh mixed = indexed;
  for (size_t t = 0; t < mixed.Triangles.size(); t += 3)
  {
    std::swap(mixed.Triangles[t][1], mixed.Triangles[t][2]);
  }
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= 10; ++i)
  {
    profile.emplace_back(
      10 + 0.5 * std::cos(cwtest::Pi * i / 10), 0.5 * std::sin(cwtest::Pi * i / 10));
  }
  const cw::IndexedMesh small = cwtest::Revolve(profile, 24);
  const int offset = static_cast<int>(mixed.Points.size());
  mixed.Points.insert(mixed.Points.end(), small.Points.begin(), small.Points.end());
  for (const auto& t : small.Triangles)
  {
    mixed.Triangles.push_back({ { t[0] + offset, t[2] + offset, t[1] + offset } });
  }
  const cw::ScissorGraph b = cw::BuildScissorGraph(mixed, 1e-7);
  EXPECT_TRUE(b.Closed);
  for (int e = 0; e < a.NumberOfEdges(); ++e)
  {
    const int f = b.FindEdge(a.Edges[e][0], a.Edges[e][1]);
    ASSERT_GE(f, 0);
    ASSERT_NEAR(b.Dihedral[f], a.Dihedral[e], 1e-9) << "edge " << e;
  }
  int convex = 0;
  for (int e = 0; e < b.NumberOfEdges(); ++e)
  {
    if (b.Edges[e][0] >= offset)
    {
      EXPECT_GT(b.Dihedral[e], cwtest::Pi - 1e-9);
      ++convex;
    }
  }
  EXPECT_GT(convex, 0);
}

TEST(IntelligentScissors, SloppyStrokeCutsAlongTheCreaseAroundTheBack)
{
  // 4-pixel edges, so that the stroke's centreline lies two to three edges off the crease:
  // off-centre by 0.5 r with a wobble of 0.3 r.
  SphereScene scene(96, 240);
  const cw::Stroke stroke = scene.CreaseStroke(0.5 * 15, 0.3 * 15);
  cw::IntelligentScissors sc(scene.Mesh, {});
  sc.Cut(stroke);
  const double mean = sc.GetGraph().MeanEdgeLength;
  const double worst = MaxDistanceToCrease(scene, sc);
  RecordProperty("crease_distance_in_mean_edges", std::to_string(worst / mean));
  std::printf("crease: worst distance %.4f = %.3f mean edge lengths, %zu contour vertices\n", worst,
    worst / mean, sc.GetContour().size());
  EXPECT_LE(worst, mean);
  // Closes around the mesh: one full turn about the axis, from a single view.
  EXPECT_NEAR(std::abs(Winding(sc, scene.U, scene.W)), 1.0, 1e-6);
  const cw::ScissorResult r = sc.Split();
  ASSERT_EQ(r.NumberOfParts, 2);
  EXPECT_TRUE(r.Warnings.empty());
  // The crease halves the symmetric mesh (up to the few triangles where the cut steps one
  // ring aside to meet the stroke's cap).
  EXPECT_NEAR(r.PartTriangles[0], r.PartTriangles[1], 1e-3 * r.PartTriangles[0]);
  EXPECT_NEAR(r.PartAreas[0], r.PartAreas[1], 1e-3 * r.PartAreas[0]);
  // The back of the loop was found through the visibility and facing terms: over a third of
  // its vertices were hidden when the stroke was drawn.
  const cw::StrokeCosts costs =
    cw::ComputeStrokeCosts(sc.GetGraph(), cw::StrokeView(stroke), cw::ScissorParameters{});
  size_t hidden = 0;
  for (int v : sc.GetContour())
  {
    hidden += costs.Visible[v] ? 0 : 1;
  }
  EXPECT_GT(hidden, sc.GetContour().size() / 3);
}

TEST(IntelligentScissors, WithoutTheAngleTermTheSloppyStrokeMissesTheCrease)
{
  // The crease test above can fail: without c_ang (alpha = 0) the same stroke's cut drifts
  // towards the off-centre centreline.
  SphereScene scene(96, 240);
  cw::ScissorParameters p;
  p.Alpha = 0;
  cw::IntelligentScissors sc(scene.Mesh, p);
  sc.Cut(scene.CreaseStroke(0.5 * 15, 0.3 * 15));
  const double worst = MaxDistanceToCrease(scene, sc);
  std::printf(
    "without c_ang: worst distance %.3f mean edge lengths\n", worst / sc.GetGraph().MeanEdgeLength);
  EXPECT_GT(worst, sc.GetGraph().MeanEdgeLength);
}

TEST(IntelligentScissors, ResultDoesNotDependOnThreadsOrDuplicatedVertices)
{
  SphereScene scene;
  const cw::Stroke stroke = scene.CreaseStroke(5, 4);
  cw::ScissorParameters one;
  one.NumberOfThreads = 1;
  cw::ScissorParameters four;
  four.NumberOfThreads = 4;
  cw::IntelligentScissors a(scene.Mesh, one), b(scene.Mesh, four),
    c(cwtest::Soup(scene.Mesh), four);
  a.Cut(stroke);
  b.Cut(stroke);
  c.Cut(stroke);
  EXPECT_EQ(a.GetContour(), b.GetContour());
  EXPECT_EQ(a.GetContourCost(), b.GetContourCost());
  ASSERT_EQ(a.GetContour().size(), c.GetContour().size());
  for (size_t i = 0; i < a.GetContour().size(); ++i)
  {
    EXPECT_EQ(a.GetGraph().Points[a.GetContour()[i]], c.GetGraph().Points[c.GetContour()[i]]);
  }
  const cw::ScissorResult ra = a.Split(), rc = c.Split();
  EXPECT_EQ(ra.TriangleParts, rc.TriangleParts);
}

TEST(IntelligentScissors, OverDrawChangesTheContourOnlyNearTheOverDrawStroke)
{
  SphereScene scene;
  cw::IntelligentScissors sc(scene.Mesh, {});
  sc.Cut(scene.CreaseStroke(0, 0));
  const std::vector<int> before = sc.GetContour();
  ASSERT_LE(MaxDistanceToCrease(scene, sc), sc.GetGraph().MeanEdgeLength);

  const cw::Stroke over = BowedOverDraw(scene);
  sc.OverDraw(over);
  const std::vector<int> after = sc.GetContour();
  EXPECT_NE(after, before);

  const cw::StrokeCosts costs =
    cw::ComputeStrokeCosts(sc.GetGraph(), cw::StrokeView(over), cw::ScissorParameters{});
  // The new contour passes within r of every over-draw point...
  for (const auto& q : over.Points)
  {
    double nearest = 1e9;
    for (size_t i = 0; i < after.size(); ++i)
    {
      const auto& a = costs.Projected[after[i]];
      const auto& b = costs.Projected[after[(i + 1) % after.size()]];
      if (costs.Visible[after[i]] && costs.Visible[after[(i + 1) % after.size()]])
      {
        nearest = std::min(nearest, SegmentDistance(q[0], q[1], a.X, a.Y, b.X, b.Y));
      }
    }
    EXPECT_LE(nearest, over.Radius + 1.0);
  }
  // ...and keeps every old vertex away from it: hidden ones, and visible ones outside the
  // over-draw's box grown by 2r.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const auto& q : over.Points)
  {
    x0 = std::min(x0, q[0] - 2 * over.Radius);
    x1 = std::max(x1, q[0] + 2 * over.Radius);
    y0 = std::min(y0, q[1] - 2 * over.Radius);
    y1 = std::max(y1, q[1] + 2 * over.Radius);
  }
  const std::set<int> kept(after.begin(), after.end());
  size_t far = 0;
  for (int v : before)
  {
    const auto& q = costs.Projected[v];
    const bool near = costs.Visible[v] && q.X > x0 && q.X < x1 && q.Y > y0 && q.Y < y1;
    if (!near)
    {
      ++far;
      EXPECT_TRUE(kept.count(v)) << "vertex " << v << " far from the over-draw was dropped";
    }
  }
  EXPECT_GT(far, before.size() / 2);
  EXPECT_EQ(sc.Split().NumberOfParts, 2);
}

TEST(IntelligentScissors, CostAfterOverDrawIsTheWholeContours)
{
  // ScissorResult::Cost is the whole loop's edge cost: after an over-draw, the spliced path's
  // edges at their cost under the over-draw stroke, the kept arc's under the first stroke.
  SphereScene scene;
  cw::IntelligentScissors sc(scene.Mesh, {});
  const cw::Stroke first = scene.CreaseStroke(0, 0);
  sc.Cut(first);
  const cw::ScissorGraph& g = sc.GetGraph();
  const cw::StrokeCosts c1 = cw::ComputeStrokeCosts(g, cw::StrokeView(first), {});
  auto edges = [&](const std::vector<int>& loop)
  {
    std::set<int> out;
    for (size_t i = 0; i < loop.size(); ++i)
    {
      out.insert(g.FindEdge(loop[i], loop[(i + 1) % loop.size()]));
    }
    return out;
  };
  const std::set<int> before = edges(sc.GetContour());
  double cut = 0;
  for (int e : before)
  {
    ASSERT_GE(e, 0);
    cut += c1.EdgeCost[e];
  }
  EXPECT_NEAR(sc.GetContourCost(), cut, 1e-9 * cut);

  const cw::Stroke over = BowedOverDraw(scene);
  sc.OverDraw(over);
  const cw::StrokeCosts c2 = cw::ComputeStrokeCosts(g, cw::StrokeView(over), {});
  double lo = 0, hi = 0; // edges on both contours may cost either stroke's
  for (int e : edges(sc.GetContour()))
  {
    ASSERT_GE(e, 0);
    const bool old = before.count(e) > 0;
    lo += old ? std::min(c1.EdgeCost[e], c2.EdgeCost[e]) : c2.EdgeCost[e];
    hi += old ? std::max(c1.EdgeCost[e], c2.EdgeCost[e]) : c2.EdgeCost[e];
  }
  std::printf("over-drawn contour cost %.4f, bounds [%.4f, %.4f], first cut %.4f\n",
    sc.GetContourCost(), lo, hi, cut);
  EXPECT_GE(sc.GetContourCost(), lo * (1 - 1e-9));
  EXPECT_LE(sc.GetContourCost(), hi * (1 + 1e-9));
  EXPECT_EQ(sc.Split().Cost, sc.GetContourCost());
}

TEST(IntelligentScissors, FingerSplitsIntoTwoConnectedPartsAtTheKnuckle)
{
  // A finger along x (length 8, knuckle groove at 3), as a triangle soup, tilted.
  cw::IndexedMesh finger = cwtest::Soup(cwtest::Finger(8, 3, 0.25, 8, 60, 40));
  cwtest::Rotate(finger, cwtest::RotationZY(0.2, -0.3));
  for (auto& p : finger.Points)
  {
    p[0] -= 4 * std::cos(0.2) * std::cos(0.3);
  }
  cw::Stroke s = cwtest::FrontView(800, 600, 16, 12);
  // A stroke across the finger near (not on) the groove, slanted.
  const auto R = cwtest::RotationZY(0.2, -0.3);
  auto world = [&](double x, double y, double z)
  {
    return V3{ { R[0][0] * x + R[0][1] * y + R[0][2] * z - 4 * std::cos(0.2) * std::cos(0.3),
      R[1][0] * x + R[1][1] * y + R[1][2] * z, R[2][0] * x + R[2][1] * y + R[2][2] * z } };
  };
  s.Points = cwtest::Project(s, { world(3.15, 0.75, 0.6), world(2.9, -0.8, 0.55) }, 0, 0);
  const cw::ScissorResult r = cw::ScissorCut(finger, { s }, {});
  ASSERT_EQ(r.NumberOfParts, 2);
  EXPECT_TRUE(r.Warnings.empty());
  // Each part is one connected piece and the cut lies in the groove: the parts' areas are
  // those of the finger left and right of x = 3 within a few percent.
  const double total = r.PartAreas[0] + r.PartAreas[1];
  const double smaller = std::min(r.PartAreas[0], r.PartAreas[1]) / total;
  EXPECT_GT(smaller, 0.3);
  EXPECT_LT(smaller, 0.45);
  for (const auto& p : r.Contours[0])
  {
    // Undo the rotation: x along the finger.
    const double px = p[0] + 4 * std::cos(0.2) * std::cos(0.3);
    const double x = R[0][0] * px + R[1][0] * p[1] + R[2][0] * p[2];
    EXPECT_NEAR(x, 3.0, 0.4);
  }
}

TEST(IntelligentScissors, LaserCutsThroughEverythingUnderTheStroke)
{
  const cw::IndexedMesh finger = cwtest::Finger(8, 3, 0.0, 8, 60, 40); // straight, no groove
  cw::Stroke s = cwtest::FrontView(800, 600, 16, 12);
  s.Camera.Position = { { 4, 0, 16 } };
  s.Camera.FocalPoint = { { 4, 0, 0 } };
  // Straight down across the finger at x = 5.5, from above to below its silhouette.
  s.Points = cwtest::Project(s, { { { 5.5, 1.5, 0 } }, { { 5.5, -1.5, 0 } } }, 0, 0);
  const cw::ScissorResult r = cw::ScissorCut(finger, { s }, {}, true);
  ASSERT_EQ(r.NumberOfParts, 2);
  // Front and back are both cut: the cut runs all the way round, close to x = 5.5.
  double cutLength = 0;
  for (size_t c = 0; c < r.Contours.size(); ++c)
  {
    const auto& chain = r.Contours[c];
    for (size_t i = 0; i + 1 < chain.size(); ++i)
    {
      EXPECT_NEAR(chain[i][0], 5.5, 0.25);
      cutLength += std::hypot(chain[i + 1][1] - chain[i][1], chain[i + 1][2] - chain[i][2]);
    }
  }
  EXPECT_GT(cutLength, 0.9 * 2 * cwtest::Pi);
  // A stroke that misses the mesh is an error.
  cw::Stroke miss = s;
  miss.Points = { { { 10, 10 } }, { { 30, 10 } } };
  EXPECT_THROW(cw::ScissorCut(finger, { miss }, {}, true), std::invalid_argument);
}

TEST(IntelligentScissors, CutThatDoesNotSeparateIsRefusedOnAPartOfSeveralComponents)
{
  // One part of two fingers (two components). A laser stroke across the top half of the first
  // finger only cuts an open slit: it separates nothing, yet Split() reports two parts (the
  // fingers). Accepting it must be refused; a stroke across the whole finger is accepted.
  cw::IndexedMesh two = cwtest::Finger(8, 3, 0.0, 8, 60, 40);
  const size_t np = two.Points.size();
  const size_t nt = two.Triangles.size();
  for (size_t i = 0; i < np; ++i)
  {
    two.Points.push_back({ { two.Points[i][0], two.Points[i][1] - 10, two.Points[i][2] } });
  }
  for (size_t t = 0; t < nt; ++t)
  {
    const auto& tri = two.Triangles[t];
    two.Triangles.push_back({ { tri[0] + int(np), tri[1] + int(np), tri[2] + int(np) } });
  }
  cw::Stroke s = cwtest::FrontView(800, 600, 16, 12);
  s.Camera.Position = { { 4, 0, 16 } };
  s.Camera.FocalPoint = { { 4, 0, 0 } };
  s.Points = cwtest::Project(s, { { { 5.5, 1.5, 0 } }, { { 5.5, 0.0, 0 } } }, 0, 0);
  const cw::ScissorResult slit = cw::ScissorCut(two, { s }, {}, true);
  ASSERT_EQ(slit.NumberOfParts, 2); // the two components, uncut
  EXPECT_FALSE(slit.Warnings.empty());
  EXPECT_FALSE(cw::SplitRefusal(slit).empty());

  s.Points = cwtest::Project(s, { { { 5.5, 1.5, 0 } }, { { 5.5, -1.5, 0 } } }, 0, 0);
  const cw::ScissorResult through = cw::ScissorCut(two, { s }, {}, true);
  EXPECT_EQ(through.NumberOfParts, 3);
  EXPECT_TRUE(cw::SplitRefusal(through).empty()) << cw::SplitRefusal(through);
}

TEST(IntelligentScissors, StrokeOffTheMeshIsAnErrorNamingTheCap)
{
  SphereScene scene;
  cw::Stroke s = scene.View;
  s.Points = { { { 5, 5 } }, { { 320, 240 } } };
  try
  {
    cw::ScissorCut(scene.Mesh, { s }, {});
    FAIL() << "expected an error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("first point"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cw::ScissorCut(scene.Mesh, {}, {}), std::invalid_argument);
  EXPECT_THROW(cw::ScissorCut(cw::IndexedMesh{}, { s }, {}), std::invalid_argument);
}

TEST(Stroke, ParsesAndRoundTrips)
{
  const std::string text = R"({"camera":{"position":[0,0,5],"focal_point":[0,0,0],
    "view_up":[0,1,0],"view_angle":30},"size":[640,480],"points":[[1,2],[3.5,4]],"radius":12})";
  const cw::Stroke s = cw::ParseStroke(text, "s.json");
  EXPECT_EQ(s.Width, 640);
  EXPECT_EQ(s.Height, 480);
  ASSERT_EQ(s.Points.size(), 2u);
  EXPECT_DOUBLE_EQ(s.Points[1][0], 3.5);
  EXPECT_DOUBLE_EQ(s.Radius, 12);
  const cw::Stroke t = cw::ParseStroke(cw::StrokeToJson(s), "t.json");
  EXPECT_EQ(t.Points, s.Points);
  EXPECT_EQ(t.Camera.Position, s.Camera.Position);
}

TEST(Stroke, ErrorsNameTheField)
{
  const std::string cam =
    R"("camera":{"position":[0,0,5],"focal_point":[0,0,0],"view_up":[0,1,0]})";
  const std::vector<std::pair<std::string, std::string>> cases = {
    { "{", "not valid JSON" },
    { "[1,2]", "JSON object" },
    { R"({"size":[1,1],"points":[[0,0]],"radius":1})", "\"camera\"" },
    { R"({"camera":{"focal_point":[0,0,0],"view_up":[0,1,0]},"size":[1,1],"points":[[0,0]],"radius":1})",
      "\"position\"" },
    { "{" + cam + R"(,"points":[[0,0]],"radius":1})", "\"size\"" },
    { "{" + cam + R"(,"size":[640.5,480],"points":[[0,0]],"radius":1})", "\"size\"" },
    { "{" + cam + R"(,"size":[0,480],"points":[[0,0]],"radius":1})", "\"size\"" },
    { "{" + cam + R"(,"size":[640,480],"radius":1})", "\"points\"" },
    { "{" + cam + R"(,"size":[640,480],"points":[],"radius":1})", "\"points\"" },
    { "{" + cam + R"(,"size":[640,480],"points":[[0,0],[1]],"radius":1})", "\"points\"[1]" },
    { "{" + cam + R"(,"size":[640,480],"points":[[0,0],[1,"a"]],"radius":1})", "\"points\"[1]" },
    { "{" + cam + R"(,"size":[640,480],"points":[[0,0]]})", "\"radius\"" },
    { "{" + cam + R"(,"size":[640,480],"points":[[0,0]],"radius":-3})", "\"radius\"" },
  };
  for (const auto& c : cases)
  {
    try
    {
      cw::ParseStroke(c.first, "bad.json");
      ADD_FAILURE() << "accepted: " << c.first;
    }
    catch (const cw::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(c.second), std::string::npos)
        << c.first << " -> " << e.what();
      EXPECT_EQ(e.File(), "bad.json");
    }
  }
  cwtest::TempDir dir;
  EXPECT_THROW(cw::ReadStroke(dir.File("missing.json")), cw::InputError);
}

namespace
{

struct ErrorCounter
{
  int Errors = 0;
  vtkNew<vtkCallbackCommand> Command;
  explicit ErrorCounter(vtkObject* o)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void*)
      { ++static_cast<ErrorCounter*>(self)->Errors; });
    o->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

vtkNew<vtkPolyData> ToPolyData(const cw::IndexedMesh& m)
{
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> pts;
  for (const auto& p : m.Points)
  {
    pts->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  return pd;
}

} // namespace

TEST(vtkCwScissorCut, LabelsPartsAndOutputsTheContour)
{
  SphereScene scene;
  vtkNew<vtkPolyData> mesh = ToPolyData(scene.Mesh);
  vtkNew<vtkCwScissorCut> cut;
  ErrorCounter errors(cut);
  cut->SetInputData(mesh);
  cut->SetStroke(scene.CreaseStroke(5, 3));
  cut->Update();
  EXPECT_EQ(errors.Errors, 0);
  EXPECT_EQ(cut->GetNumberOfParts(), 2);
  vtkPolyData* out = cut->GetOutput();
  auto* part = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("part"));
  ASSERT_NE(part, nullptr);
  ASSERT_EQ(part->GetNumberOfTuples(), mesh->GetNumberOfCells());
  double range[2];
  part->GetRange(range);
  EXPECT_EQ(range[0], 0);
  EXPECT_EQ(range[1], 1);
  vtkPolyData* contour = cut->GetContourOutput();
  ASSERT_EQ(contour->GetNumberOfLines(), 1);
  EXPECT_GT(contour->GetNumberOfPoints(), 50);

  // Changing a parameter re-executes; laser mode cuts straight through.
  const vtkMTimeType before = out->GetMTime();
  cut->SetModeToLaser();
  cut->Update();
  EXPECT_GT(cut->GetOutput()->GetMTime(), before);
  EXPECT_EQ(errors.Errors, 0);
  EXPECT_GE(cut->GetContourOutput()->GetNumberOfLines(), 1);
  // This stroke ends inside the silhouette: the laser slits the mesh without separating it.
  EXPECT_EQ(cut->GetWarnings().size(), 1u);
}

TEST(vtkCwScissorCut, EmptyInputGivesEmptyOutputAndMissingStrokeIsAnError)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkCwScissorCut> cut;
  ErrorCounter errors(cut);
  cut->SetInputData(empty);
  cut->Update();
  EXPECT_EQ(errors.Errors, 0);
  EXPECT_EQ(cut->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(cut->GetContourOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkPolyData> mesh = ToPolyData(cwtest::TwoSpheres(0.7, 6, 12));
  cut->SetInputData(mesh);
  cut->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors.Command);
  cut->Update();
  EXPECT_GE(errors.Errors, 1);
}

TEST(IntelligentScissors, CancelFlagStopsTheSearchBetweenDijkstraRuns)
{
  // Issue 11: a set cw::GlobalCancel() stops Cut with cw::Cancelled (checked between the
  // per-cap-vertex searches, in every worker thread), and the scissors work again once reset.
  SphereScene scene(96, 240);
  const cw::Stroke stroke = scene.CreaseStroke(0.5 * 15, 0.3 * 15);
  cw::IntelligentScissors sc(scene.Mesh, {});
  cw::GlobalCancel().Cancel();
  EXPECT_THROW(sc.Cut(stroke), cw::Cancelled);
  cw::GlobalCancel().Reset();
  EXPECT_NO_THROW(sc.Cut(stroke));
  EXPECT_FALSE(sc.GetContour().empty());
}

// The studio's face brush (Funkhouser 2004 Fig. 2 (b)): a stroke across a grid of small
// squares (z = 0) half covered by a nearer square (z = 1) selects the grid's faces along the
// stroke where they show (the left half) and both triangles of the square, nothing hidden,
// nothing far from the stroke.
TEST(FacesUnderStroke, SelectsTheVisibleFacesAlongTheStroke)
{
  cw::IndexedMesh grid;
  const int n = 10;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      grid.Points.push_back({ { -1.0 + 2.0 * i / n, -1.0 + 2.0 * j / n, 0.0 } });
    }
  }
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      grid.Triangles.push_back({ { a, b, c } });
      grid.Triangles.push_back({ { a, c, d } });
    }
  }
  cw::IndexedMesh cover;
  cover.Points = { { { 0, -1, 1 } }, { { 1, -1, 1 } }, { { 1, 1, 1 } }, { { 0, 1, 1 } } };
  cover.Triangles = { { { 0, 1, 2 } }, { { 0, 2, 3 } } };

  cw::Stroke s = cwtest::FrontView(200, 200, 10.0, 4.0);
  s.Points = cwtest::Project(s, { { { -0.9, 0, 0 } }, { { 0.9, 0, 0 } } }, 0, 0);
  const auto flags = cw::FacesUnderStroke({ grid, cover }, s);
  ASSERT_EQ(flags.size(), 2u);
  ASSERT_EQ(flags[0].size(), grid.Triangles.size());
  int selected = 0;
  for (std::size_t t = 0; t < grid.Triangles.size(); ++t)
  {
    double x = 0, y = 0;
    for (int v : grid.Triangles[t])
    {
      x += grid.Points[std::size_t(v)][0] / 3;
      y += grid.Points[std::size_t(v)][1] / 3;
    }
    if (flags[0][t])
    {
      ++selected;
      EXPECT_LT(x, 0.0) << "hidden behind the cover";
      EXPECT_LT(std::abs(y), 0.2) << "far from the stroke";
    }
    else if (x < -0.1 && x > -0.8 && std::abs(y) < 0.1)
    {
      ADD_FAILURE() << "triangle " << t << " under the stroke, not selected";
    }
  }
  EXPECT_GE(selected, 16);
  EXPECT_EQ(flags[1], (std::vector<std::uint8_t>{ 1, 1 }));

  // Over empty space: nothing.
  s.Points = cwtest::Project(s, { { { -2.5, 2, 0 } }, { { 2.5, 2, 0 } } }, 0, 0);
  for (const auto& f : cw::FacesUnderStroke({ grid, cover }, s))
  {
    EXPECT_EQ(std::count(f.begin(), f.end(), 1), 0);
  }
  s.Radius = 0;
  EXPECT_THROW(cw::FacesUnderStroke({ grid }, s), std::invalid_argument);
}
