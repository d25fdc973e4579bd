// Rigging kernels (filters/rigging) against analytic answers: skeletal curves of closed tubes
// around known centrelines (a 120-degree arc, a helix, a straight line, two pieces), frames,
// cylinder and box fits of rotated shapes, typing of synthetic shapes, the rig file's round
// trip and validation, and vtkCwTubeAxisFilter.
#include "cwBoxMapping.h"
#include "cwCylinderFit.h"
#include "cwModel.h"
#include "cwPartRigging.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwSkeletalCurve.h"
#include "vtkCwRigFilter.h"
#include "vtkCwTubeAxisFilter.h"

#include "cwCuttingTestShapes.h"
#include "cwTestUtil.h"

#include <Eigen/Geometry>

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <random>

namespace
{

using Eigen::Vector3d;
using Curve = std::function<Vector3d(double)>; // centreline, s in [0, 1]

constexpr double Pi = 3.14159265358979323846;

double Degrees(const Vector3d& a, const Vector3d& b)
{
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180 / Pi;
}

/// A closed tube of radius r around centreline c: rings of `segments` points at `rings`
/// stations, frames transported along the curve, flat caps closed by a fan around the end
/// points (the harder case for the skeletal curve: the extremal point lies on a cap rim).
cw::TriangleMesh Tube(const Curve& c, double r, int rings, int segments)
{
  cw::TriangleMesh mesh;
  Vector3d normal;
  for (int i = 0; i < rings; ++i)
  {
    const double s = static_cast<double>(i) / (rings - 1);
    const double h = 1e-5;
    const Vector3d t = (c(std::min(1.0, s + h)) - c(std::max(0.0, s - h))).normalized();
    if (i == 0)
    {
      normal = (std::abs(t.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY());
    }
    normal = (normal - normal.dot(t) * t).normalized();
    const Vector3d binormal = t.cross(normal);
    for (int k = 0; k < segments; ++k)
    {
      const double a = 2 * Pi * k / segments;
      mesh.Points.push_back(c(s) + r * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  for (int i = 0; i + 1 < rings; ++i)
  {
    for (int k = 0; k < segments; ++k)
    {
      const int a = i * segments + k, b = i * segments + (k + 1) % segments;
      mesh.Triangles.push_back({ { a, b, b + segments } });
      mesh.Triangles.push_back({ { a, b + segments, a + segments } });
    }
  }
  const int first = static_cast<int>(mesh.Points.size());
  mesh.Points.push_back(c(0));
  mesh.Points.push_back(c(1));
  for (int k = 0; k < segments; ++k)
  {
    const int a = k, b = (k + 1) % segments;
    mesh.Triangles.push_back({ { first, b, a } });
    const int o = (rings - 1) * segments;
    mesh.Triangles.push_back({ { first + 1, o + a, o + b } });
  }
  return mesh;
}

/// Dense polyline of a centreline.
std::vector<Vector3d> Polyline(const Curve& c, int n = 2000)
{
  std::vector<Vector3d> p;
  for (int i = 0; i <= n; ++i)
  {
    p.push_back(c(static_cast<double>(i) / n));
  }
  return p;
}

double PolylineLength(const std::vector<Vector3d>& p)
{
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i)
  {
    l += (p[i] - p[i - 1]).norm();
  }
  return l;
}

double DistanceToPolyline(const Vector3d& q, const std::vector<Vector3d>& p)
{
  double best = std::numeric_limits<double>::max();
  for (size_t i = 1; i < p.size(); ++i)
  {
    const Vector3d d = p[i] - p[i - 1];
    const double t = std::clamp((q - p[i - 1]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (p[i - 1] + t * d - q).norm());
  }
  return best;
}

struct CurveError
{
  double Mean = 0, StartEnd = 0, FinishEnd = 0, Length = 0;
};

/// Mean distance of the curve's points to the true centreline, and of its end points to the
/// centreline's ends (either orientation), all relative to the centreline's length.
CurveError Compare(const cw::SkeletalCurve& curve, const Curve& truth)
{
  const auto line = Polyline(truth);
  CurveError e;
  e.Length = PolylineLength(line);
  for (const auto& p : curve.Points)
  {
    e.Mean += DistanceToPolyline(p, line);
  }
  e.Mean /= static_cast<double>(curve.Points.size()) * e.Length;
  const Vector3d a = line.front(), b = line.back();
  const Vector3d p = curve.Points.front(), q = curve.Points.back();
  const double forward = std::max((p - a).norm(), (q - b).norm());
  const double backward = std::max((p - b).norm(), (q - a).norm());
  if (forward <= backward)
  {
    e.StartEnd = (p - a).norm() / e.Length;
    e.FinishEnd = (q - b).norm() / e.Length;
  }
  else
  {
    e.StartEnd = (p - b).norm() / e.Length;
    e.FinishEnd = (q - a).norm() / e.Length;
  }
  return e;
}

Curve Arc(double radius, double degrees)
{
  return [=](double s)
  {
    const double a = s * degrees * Pi / 180;
    return Vector3d(radius * std::cos(a), radius * std::sin(a), 0);
  };
}

Curve Helix(double radius, double pitch, double turns)
{
  return [=](double s)
  {
    const double a = s * turns * 2 * Pi;
    return Vector3d(radius * std::cos(a), radius * std::sin(a), pitch * turns * s);
  };
}

Curve Line(const Vector3d& a, const Vector3d& b)
{
  return [=](double s) { return Vector3d((1 - s) * a + s * b); };
}

/// Moves a mesh rigidly. (Pass Vector3d::Zero(), never {}, for no translation: Eigen's default
/// constructor leaves the coefficients uninitialised, and the rigging then read stack garbage.)
cw::TriangleMesh Transformed(
  cw::TriangleMesh mesh, const Eigen::Matrix3d& rotation, const Vector3d& translation)
{
  for (auto& p : mesh.Points)
  {
    p = rotation * p + translation;
  }
  return mesh;
}

Eigen::Matrix3d SomeRotation()
{
  return (Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()) *
    Eigen::AngleAxisd(-0.4, Vector3d::UnitX()))
    .toRotationMatrix();
}

/// A box of the given size centred at the origin, each face a grid of n x n quads (a graph
/// the geodesic distance can travel on). Corner points are duplicated per face, as CAD
/// exports do; merging must join them.
cw::TriangleMesh Box(const Vector3d& size, int n)
{
  cw::TriangleMesh mesh;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = -1; side <= 1; side += 2)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(mesh.Points.size());
      for (int i = 0; i <= n; ++i)
      {
        for (int j = 0; j <= n; ++j)
        {
          Vector3d p;
          p(axis) = 0.5 * side * size(axis);
          p(u) = (static_cast<double>(i) / n - 0.5) * size(u);
          p(v) = (static_cast<double>(j) / n - 0.5) * size(v);
          mesh.Points.push_back(p);
        }
      }
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          const int a = base + i * (n + 1) + j, b = a + n + 1;
          if (side > 0)
          {
            mesh.Triangles.push_back({ { a, b, b + 1 } });
            mesh.Triangles.push_back({ { a, b + 1, a + 1 } });
          }
          else
          {
            mesh.Triangles.push_back({ { a, b + 1, b } });
            mesh.Triangles.push_back({ { a, a + 1, b + 1 } });
          }
        }
      }
    }
  }
  return mesh;
}

/// A closed cylinder (axis z, base at z = 0) with `segments` around and `rows` along.
cw::TriangleMesh Cylinder(double radius, double height, int segments, int rows)
{
  const Curve axis = Line(Vector3d(0, 0, 0), Vector3d(0, 0, height));
  return Tube(axis, radius, rows + 1, segments);
}

/// A thin closed sheet bent around a cylinder of radius bend (like cartilage over a condyle):
/// angle span `degrees`, width along z, thickness t.
cw::TriangleMesh BentSheet(double bend, double degrees, double width, double t, int n)
{
  cw::TriangleMesh mesh;
  auto point = [&](int i, int j, int layer)
  {
    const double a = degrees * Pi / 180 * i / n;
    const double r = bend + (layer ? 0.5 * t : -0.5 * t);
    return Vector3d(r * std::cos(a), r * std::sin(a), width * j / n);
  };
  // Grid of both layers; the four rims are stitched with quads.
  for (int layer = 0; layer < 2; ++layer)
  {
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; j <= n; ++j)
      {
        mesh.Points.push_back(point(i, j, layer));
      }
    }
  }
  auto id = [n](int i, int j, int layer) { return layer * (n + 1) * (n + 1) + i * (n + 1) + j; };
  auto quad = [&mesh](int a, int b, int c, int d)
  {
    mesh.Triangles.push_back({ { a, b, c } });
    mesh.Triangles.push_back({ { a, c, d } });
  };
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      quad(id(i, j, 1), id(i + 1, j, 1), id(i + 1, j + 1, 1), id(i, j + 1, 1));
      quad(id(i, j, 0), id(i, j + 1, 0), id(i + 1, j + 1, 0), id(i + 1, j, 0));
    }
  }
  for (int k = 0; k < n; ++k)
  {
    quad(id(k, 0, 0), id(k + 1, 0, 0), id(k + 1, 0, 1), id(k, 0, 1));
    quad(id(k, n, 0), id(k, n, 1), id(k + 1, n, 1), id(k + 1, n, 0));
    quad(id(0, k, 0), id(0, k, 1), id(0, k + 1, 1), id(0, k + 1, 0));
    quad(id(n, k, 0), id(n, k + 1, 0), id(n, k + 1, 1), id(n, k, 1));
  }
  return mesh;
}

cw::TriangleMesh Concatenate(const cw::TriangleMesh& a, const cw::TriangleMesh& b)
{
  cw::TriangleMesh m = a;
  const int off = static_cast<int>(a.Points.size());
  m.Points.insert(m.Points.end(), b.Points.begin(), b.Points.end());
  for (auto t : b.Triangles)
  {
    m.Triangles.push_back({ { t[0] + off, t[1] + off, t[2] + off } });
  }
  return m;
}

void ExpectCurveNear(const cw::SkeletalCurve& curve, const Curve& truth, const char* what)
{
  ASSERT_TRUE(curve.IsValid()) << what;
  const CurveError e = Compare(curve, truth);
  std::cout << "[ figures  ] " << what << ": mean distance " << 100 * e.Mean << "% of length, ends "
            << 100 * e.StartEnd << "% and " << 100 * e.FinishEnd << "%, " << curve.Points.size()
            << " points, " << curve.NumberOfIntervals << " intervals\n";
  EXPECT_LE(e.Mean, 0.02) << what;
  EXPECT_LE(e.StartEnd, 0.05) << what;
  EXPECT_LE(e.FinishEnd, 0.05) << what;
}

void ExpectFramesOrthonormal(const cw::SkeletalCurve& c)
{
  ASSERT_EQ(c.Tangents.size(), c.Points.size());
  ASSERT_EQ(c.Normals.size(), c.Points.size());
  ASSERT_EQ(c.Binormals.size(), c.Points.size());
  for (size_t i = 0; i < c.Points.size(); ++i)
  {
    EXPECT_NEAR(c.Tangents[i].norm(), 1.0, 1e-9);
    EXPECT_NEAR(c.Normals[i].norm(), 1.0, 1e-9);
    EXPECT_NEAR(c.Tangents[i].dot(c.Normals[i]), 0.0, 1e-9);
    EXPECT_NEAR(c.Tangents[i].cross(c.Normals[i]).dot(c.Binormals[i]), 1.0, 1e-9);
  }
}

double MaxNormalTurn(const cw::SkeletalCurve& c)
{
  double worst = 0;
  for (size_t i = 1; i < c.Normals.size(); ++i)
  {
    worst = std::max(
      worst, std::acos(std::clamp(c.Normals[i].dot(c.Normals[i - 1]), -1.0, 1.0)) * 180 / Pi);
  }
  return worst;
}

} // namespace

// --- skeletal curve ---------------------------------------------------------------------------

TEST(SkeletalCurve, ArcOf120Degrees)
{
  const Curve arc = Arc(50, 120); // length 104.7, tube radius 5
  const auto mesh = Tube(arc, 5, 160, 32);
  const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(mesh);
  ExpectCurveNear(curve, arc, "120-degree arc");
  ExpectFramesOrthonormal(curve);
  // A circular arc bends everywhere: Frenet normals point to the circle's centre.
  for (size_t i = curve.Points.size() / 4; i < 3 * curve.Points.size() / 4; ++i)
  {
    const Vector3d inward = -Vector3d(curve.Points[i].x(), curve.Points[i].y(), 0).normalized();
    EXPECT_GT(curve.Normals[i].dot(inward), std::cos(10 * Pi / 180)) << "point " << i;
  }
}

TEST(SkeletalCurve, Helix)
{
  const Curve helix = Helix(30, 40, 1.25); // length 241, tube radius 5
  const auto mesh = Tube(helix, 5, 400, 32);
  const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(mesh);
  ExpectCurveNear(curve, helix, "helix");
  ExpectFramesOrthonormal(curve);
  EXPECT_LT(MaxNormalTurn(curve), 20.0);
}

TEST(SkeletalCurve, ArcIsFoundWhereverItLies)
{
  const Curve arc = Arc(50, 120);
  const Eigen::Matrix3d rot = SomeRotation();
  const Vector3d shift(100, -20, 7);
  const auto mesh = Transformed(Tube(arc, 5, 160, 32), rot, shift);
  const Curve moved = [&](double s) { return Vector3d(rot * arc(s) + shift); };
  ExpectCurveNear(cw::ExtractSkeletalCurve(mesh), moved, "rotated arc");
}

TEST(SkeletalCurve, StraightTubeHasContinuousFrames)
{
  const Curve line = Line(Vector3d(0, 0, 0), Vector3d(30, 40, 120));
  const auto mesh = Tube(line, 4, 100, 24);
  for (cw::FrameMode mode : { cw::FrameMode::Frenet, cw::FrameMode::RotationMinimizing })
  {
    cw::SkeletalCurveParameters par;
    par.Frames = mode;
    const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(mesh, par);
    ExpectCurveNear(curve, line, "straight tube");
    ExpectFramesOrthonormal(curve);
    const Vector3d axis = Vector3d(30, 40, 120).normalized();
    for (const auto& t : curve.Tangents)
    {
      EXPECT_LT(Degrees(t, axis), 3.0);
    }
    // Continuous: neighbouring normals within a few degrees (a Frenet normal of centroid
    // noise would jump arbitrarily).
    const double turn = MaxNormalTurn(curve);
    std::cout << "[ figures  ] straight tube, largest normal turn between neighbours " << turn
              << " degrees\n";
    EXPECT_LT(turn, 5.0);
  }
}

TEST(SkeletalCurve, FramesOfAnSCurveStayContinuousWithRotationMinimizingFrames)
{
  // Two arcs bending opposite ways: the Frenet normal flips side at the inflection, the
  // rotation-minimizing one does not.
  cw::SkeletalCurve c;
  for (int i = 0; i <= 80; ++i)
  {
    const double a = (i <= 40 ? i : 80 - i) * (Pi / 2) / 40;
    c.Points.push_back(i <= 40 ? Vector3d(50 * std::sin(a), 50 - 50 * std::cos(a), 0)
                               : Vector3d(100 - 50 * std::sin(a), 50 + 50 * std::cos(a), 0));
  }
  cw::ComputeCurveFrames(c, cw::FrameMode::RotationMinimizing, 0.5);
  ExpectFramesOrthonormal(c);
  EXPECT_LT(MaxNormalTurn(c), 5.0);
  cw::ComputeCurveFrames(c, cw::FrameMode::Frenet, 0.5);
  ExpectFramesOrthonormal(c);
  EXPECT_GT(c.Normals.front().dot(c.Normals.back()), -1.01);
  EXPECT_LT(c.Normals.front().dot(c.Normals.back()), -0.9); // flipped: Frenet, as documented
}

TEST(SkeletalCurve, SShapedTubeMeshGetsFramesWithoutAFlipByDefault)
{
  // Issue 24: the rigged axis of an S-shaped tube (two quarter circles of radius 50, opposite
  // bends, tube radius 5) keeps its normal turning slowly through the inflection with the
  // default frames; Frenet frames (on request) flip there.
  const Curve s = [](double t)
  {
    const double a = (t <= 0.5 ? t : 1 - t) * Pi;
    return t <= 0.5 ? Vector3d(50 * std::sin(a), 50 - 50 * std::cos(a), 0)
                    : Vector3d(100 - 50 * std::sin(a), 50 + 50 * std::cos(a), 0);
  };
  const auto mesh = Tube(s, 5, 240, 24);
  const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(mesh);
  ExpectCurveNear(curve, s, "S-shaped tube");
  ExpectFramesOrthonormal(curve);
  const double turn = MaxNormalTurn(curve);
  std::cout << "[ figures  ] S-shaped tube, largest normal turn between neighbours " << turn
            << " degrees (" << curve.Points.size() << " points)\n";
  EXPECT_LT(turn, 10.0);
  cw::SkeletalCurveParameters frenet;
  frenet.Frames = cw::FrameMode::Frenet;
  EXPECT_GT(MaxNormalTurn(cw::ExtractSkeletalCurve(mesh, frenet)), 45.0);
}

TEST(SkeletalCurve, PartOfTwoDisconnectedPiecesGetsOneCurve)
{
  // A tube broken in two (as atlas vessels are): one curve through both pieces.
  const Curve whole = Line(Vector3d(0, 0, 0), Vector3d(0, 0, 100));
  const auto a = Tube(Line(Vector3d(0, 0, 0), Vector3d(0, 0, 45)), 3, 50, 20);
  const auto b = Tube(Line(Vector3d(0, 0, 50), Vector3d(0, 0, 100)), 3, 50, 20);
  const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(Concatenate(a, b));
  EXPECT_EQ(curve.NumberOfComponents, 2);
  EXPECT_EQ(curve.NumberOfBridges, 1);
  ExpectCurveNear(curve, whole, "two pieces");
}

TEST(SkeletalCurve, DuplicatedVerticesAreMerged)
{
  // The same tube with every triangle's corners duplicated (a triangle soup): without merging
  // it would be thousands of components.
  const Curve arc = Arc(50, 120);
  const auto mesh = Tube(arc, 5, 160, 32);
  cw::TriangleMesh soup;
  for (const auto& t : mesh.Triangles)
  {
    const int base = static_cast<int>(soup.Points.size());
    for (int k = 0; k < 3; ++k)
    {
      soup.Points.push_back(mesh.Points[t[k]]);
    }
    soup.Triangles.push_back({ { base, base + 1, base + 2 } });
  }
  const cw::SkeletalCurve curve = cw::ExtractSkeletalCurve(soup);
  EXPECT_EQ(curve.NumberOfComponents, 1);
  ExpectCurveNear(curve, arc, "triangle soup arc");
}

TEST(SkeletalCurve, EmptyMeshGivesNoCurve)
{
  EXPECT_FALSE(cw::ExtractSkeletalCurve(cw::TriangleMesh{}).IsValid());
}

TEST(GraphDistances, MatchEdgeLengthsOnAStrip)
{
  cw::TriangleMesh strip;
  for (int i = 0; i <= 10; ++i)
  {
    strip.Points.emplace_back(i, 0, 0);
    strip.Points.emplace_back(i, 1, 0);
  }
  for (int i = 0; i < 10; ++i)
  {
    strip.Triangles.push_back({ { 2 * i, 2 * i + 2, 2 * i + 3 } });
    strip.Triangles.push_back({ { 2 * i, 2 * i + 3, 2 * i + 1 } });
  }
  const auto d = cw::GraphDistances(strip, {}, 0);
  EXPECT_DOUBLE_EQ(d[20], 10.0);
  EXPECT_NEAR(d[21], 9.0 + std::sqrt(2.0), 1e-12);
}

// --- cylinder and box -------------------------------------------------------------------------

TEST(CylinderFit, TiltedShortCylinder)
{
  const Eigen::Matrix3d rot =
    Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), Vector3d(1, 2, 3)).toRotationMatrix();
  const Vector3d shift(12, -3, 40);
  const auto mesh = Transformed(Cylinder(10, 12, 96, 6), rot, shift);
  const cw::PartRigging r = cw::ComputePartRigging(mesh);
  ASSERT_TRUE(r.Cylinder.Valid);
  const double axisError = Degrees(r.Cylinder.Direction, rot * Vector3d::UnitZ());
  const double radiusError = std::abs(r.Cylinder.Radius - 10) / 10;
  std::cout << "[ figures  ] tilted short cylinder: axis error " << axisError
            << " degrees, radius error " << 100 * radiusError << "%, length " << r.Cylinder.Length
            << " (12), residual " << r.Cylinder.RelativeResidual << "\n";
  EXPECT_LT(axisError, 1.0);
  EXPECT_LT(radiusError, 0.01);
  EXPECT_NEAR(r.Cylinder.Length, 12, 0.12);
  // Origin is the base centre: on the axis through shift, at one end.
  const Vector3d top = shift + rot * Vector3d(0, 0, 12);
  EXPECT_LT(std::min((r.Cylinder.Origin - shift).norm(), (r.Cylinder.Origin - top).norm()), 0.2);
  EXPECT_EQ(r.Type, cw::PartType::ShortTube) << cw::DescribeMeasures(r.Measures);
}

TEST(CylinderFit, RecoversAxisFromPointsAlone)
{
  // Samples on the side of an ideal cylinder, no normals: every sample is a side sample.
  cw::SurfaceSamples s;
  const Vector3d axis = Vector3d(-2, 1, 0.5).normalized();
  const Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  for (int i = 0; i < 400; ++i)
  {
    const double a = 0.61803 * i * 2 * Pi, h = 20.0 * i / 400;
    s.Points.push_back(Vector3d(1, 2, 3) + h * axis + 7 * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  const cw::CylinderFit fit = cw::FitCylinder(s, {});
  ASSERT_TRUE(fit.Valid);
  EXPECT_LT(Degrees(fit.Direction, axis), 0.01);
  EXPECT_NEAR(fit.Radius, 7, 1e-6);
  EXPECT_LT(fit.RelativeResidual, 1e-6);
}

TEST(BoxMapping, RotatedBox)
{
  const Eigen::Matrix3d rot = SomeRotation();
  const Vector3d shift(-5, 8, 30);
  const auto mesh = Transformed(Box(Vector3d(30, 20, 12), 10), rot, shift);
  const cw::PartRigging r = cw::ComputePartRigging(mesh);
  ASSERT_TRUE(r.Box.Valid);
  double worst = 0;
  for (int k = 0; k < 3; ++k)
  {
    worst = std::max(worst, Degrees(r.Box.Axes.col(k), rot.col(k)));
  }
  std::cout << "[ figures  ] rotated box: worst axis error " << worst << " degrees\n";
  EXPECT_LT(worst, 1.0);
  EXPECT_NEAR(r.Box.Axes.determinant(), 1.0, 1e-9);
  const Vector3d size = r.Box.ExtentMax - r.Box.ExtentMin;
  // Extents within 1% of the box's size (an axis error of e tilts the 30-long side into the
  // others by 30 sin e).
  EXPECT_NEAR(size(0), 30, 0.3);
  EXPECT_NEAR(size(1), 20, 0.3);
  EXPECT_NEAR(size(2), 12, 0.3);
  EXPECT_LT((r.Box.Origin - shift).norm(), 0.5);
}

TEST(BoxMapping, AxesModes)
{
  const auto mesh = Transformed(Box(Vector3d(30, 20, 12), 4), SomeRotation(), Vector3d::Zero());
  cw::SurfaceSamples s = cw::SampleSurface(mesh, 2000, 7);
  cw::BoxMappingParameters par;
  par.Mode = cw::BoxMappingParameters::AxesMode::Canonical;
  EXPECT_TRUE(cw::FitBoxMapping(s.Points, mesh.Points, par).Axes.isIdentity(0));
  par.Mode = cw::BoxMappingParameters::AxesMode::User;
  par.UserAxes = { { Vector3d(0, 0, 2), Vector3d(1, 0, 0.1), Vector3d::Zero() } };
  const cw::BoxMapping user = cw::FitBoxMapping(s.Points, mesh.Points, par);
  ASSERT_TRUE(user.Valid);
  EXPECT_TRUE(user.Axes.col(0).isApprox(Vector3d::UnitZ()));
  EXPECT_TRUE(user.Axes.col(1).isApprox(Vector3d::UnitX()));
  EXPECT_TRUE(user.Axes.col(2).isApprox(Vector3d::UnitY()));
  // Snapping: every axis one of +-x, +-y, +-z, right-handed.
  par.Mode = cw::BoxMappingParameters::AxesMode::Principal;
  par.SnapToCanonical = true;
  const cw::BoxMapping snapped = cw::FitBoxMapping(s.Points, mesh.Points, par);
  EXPECT_NEAR(snapped.Axes.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(snapped.Axes.cwiseAbs().sum(), 3.0, 1e-12);
}

TEST(Sampling, IsDeterministicAndAreaWeighted)
{
  const auto mesh = Box(Vector3d(30, 20, 12), 3);
  const auto a = cw::SampleSurface(mesh, 20000, 3), b = cw::SampleSurface(mesh, 20000, 3);
  ASSERT_EQ(a.Points.size(), 20000u);
  EXPECT_EQ(a.Points[1234], b.Points[1234]);
  // Faces normal to x have area 20 x 12 of 2 (30x20 + 30x12 + 20x12) = 1200 per side pair.
  int xFaces = 0;
  for (const auto& n : a.Normals)
  {
    xFaces += std::abs(n.x()) > 0.99 ? 1 : 0;
  }
  EXPECT_NEAR(xFaces / 20000.0, 240.0 / 1200.0, 0.01);
  // The exact moments are the limit of the samples' moments.
  Eigen::Vector3d mean, sampleMean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov, sampleCov = Eigen::Matrix3d::Zero();
  ASSERT_TRUE(cw::SurfaceMoments(mesh, mean, cov));
  for (const auto& p : a.Points)
  {
    sampleMean += p / 20000.0;
  }
  for (const auto& p : a.Points)
  {
    sampleCov += (p - sampleMean) * (p - sampleMean).transpose() / 20000.0;
  }
  EXPECT_LT((mean - sampleMean).norm(), 0.2);
  EXPECT_LT((cov - sampleCov).norm(), 0.02 * cov.norm());
}

// The hull depends on the points alone: CGAL's quickhull orders its work by vertex address,
// so its triangulation of exactly coplanar facets and its vertex and face order once followed
// the heap (and the input order), and so did the rigging built on the hull's samples.
TEST(ConvexHull, IsCanonicalWhateverTheInputOrderAndHeap)
{
  // A 24-sided prism with exactly planar caps and sides, the caps' centres and the sides'
  // midpoints among the points, and a 3 x 3 x 3 grid (corners, edge and face midpoints).
  std::vector<Vector3d> prism;
  for (int k = 0; k < 24; ++k)
  {
    const double a = 2 * Pi * k / 24;
    for (double z : { 0.0, 0.5, 1.0 })
    {
      prism.emplace_back(std::cos(a), std::sin(a), z);
    }
  }
  prism.emplace_back(0, 0, 0);
  prism.emplace_back(0, 0, 1);
  std::vector<Vector3d> grid;
  for (int i = 0; i < 27; ++i)
  {
    grid.emplace_back(i % 3, (i / 3) % 3, i / 9);
  }
  struct Case
  {
    std::vector<Vector3d> Points;
    size_t Vertices, Triangles;
    double Area, Volume;
  };
  const double side = 2 * std::sin(Pi / 24);
  const Case cases[] = {
    // Each cap a 24-gon fanned into 22 triangles, each side rectangle into 2.
    { prism, 48, 2 * 22 + 2 * 24, 2 * (12 * std::sin(2 * Pi / 24)) + 24 * side,
      12 * std::sin(2 * Pi / 24) },
    { grid, 8, 12, 24.0, 8.0 },
  };
  for (const Case& c : cases)
  {
    const cw::TriangleMesh hull = cw::ConvexHull(c.Points);
    ASSERT_EQ(hull.Points.size(), c.Vertices);
    ASSERT_EQ(hull.Triangles.size(), c.Triangles);
    EXPECT_NEAR(cw::SurfaceArea(hull), c.Area, 1e-12);
    EXPECT_NEAR(cw::ClosedVolume(hull), c.Volume, 1e-12);
    EXPECT_TRUE(std::is_sorted(hull.Points.begin(), hull.Points.end(),
      [](const Vector3d& a, const Vector3d& b)
      { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); }));
    std::mt19937 rng(7);
    for (int trial = 0; trial < 8; ++trial)
    {
      std::vector<Vector3d> shuffled = c.Points;
      std::shuffle(shuffled.begin(), shuffled.end(), rng);
      std::vector<std::unique_ptr<char[]>> junk; // moves CGAL's blocks elsewhere in the heap
      for (int i = 0; i < 64 * trial; ++i)
      {
        junk.emplace_back(new char[static_cast<size_t>(24 + 40 * i)]);
      }
      for (size_t i = 0; i < junk.size(); i += 2)
      {
        junk[i].reset();
      }
      const cw::TriangleMesh again = cw::ConvexHull(shuffled);
      EXPECT_EQ(again.Points, hull.Points) << "trial " << trial;
      EXPECT_EQ(again.Triangles, hull.Triangles) << "trial " << trial;
    }
  }
}

// --- typing -----------------------------------------------------------------------------------

TEST(PartTyping, SyntheticShapes)
{
  struct Case
  {
    const char* Name;
    cw::TriangleMesh Mesh;
    cw::PartType Expected;
  };
  const Eigen::Matrix3d rot = SomeRotation();
  std::vector<Case> cases;
  cases.push_back(
    { "120-degree arc tube", Tube(Arc(50, 120), 5, 160, 32), cw::PartType::LongTube });
  cases.push_back({ "helix tube", Tube(Helix(30, 40, 1.25), 5, 400, 32), cw::PartType::LongTube });
  cases.push_back({ "straight rod", Transformed(Cylinder(3, 60, 32, 40), rot, Vector3d(1, 2, 3)),
    cw::PartType::LongTube });
  cases.push_back({ "tilted short cylinder",
    Transformed(Cylinder(10, 12, 96, 6), rot, Vector3d::Zero()), cw::PartType::ShortTube });
  cases.push_back({ "flat disk", Cylinder(20, 4, 96, 2), cw::PartType::ShortTube });
  cases.push_back(
    { "C-shaped ring (meniscus-like)", Tube(Arc(20, 290), 4, 200, 24), cw::PartType::ShortTube });
  cases.push_back({ "rotated box",
    Transformed(Box(Vector3d(24, 18, 12), 10), rot, Vector3d::Zero()), cw::PartType::Box });
  cases.push_back({ "cube", Box(Vector3d(20, 20, 20), 10), cw::PartType::Box });
  // Issue 24: rectangular sections make a box whatever the aspect ratio (bars and plates).
  cases.push_back({ "10 x 20 x 40 cuboid", Box(Vector3d(10, 20, 40), 8), cw::PartType::Box });
  cases.push_back({ "rotated 6 x 6 x 60 square bar",
    Transformed(Box(Vector3d(6, 6, 60), 10), rot, Vector3d(5, 0, 0)), cw::PartType::Box });
  cases.push_back({ "4 x 60 x 60 plate", Box(Vector3d(4, 60, 60), 10), cw::PartType::Box });
  cases.push_back(
    { "bent sheet (cartilage-like)", BentSheet(30, 120, 40, 2, 40), cw::PartType::Shell });
  for (const Case& c : cases)
  {
    const cw::PartRigging r = cw::ComputePartRigging(c.Mesh);
    std::cout << "[ figures  ] " << c.Name << ": " << cw::PartTypeName(r.Type) << " ("
              << r.Confidence << "), " << cw::DescribeMeasures(r.Measures) << "\n";
    EXPECT_EQ(r.Type, c.Expected) << c.Name << ": " << cw::DescribeMeasures(r.Measures);
    EXPECT_TRUE(r.Auto);
    EXPECT_GE(r.Confidence, 0.5) << c.Name;
    EXPECT_LE(r.Confidence, 1.0) << c.Name;
    double sum = 0;
    for (double p : r.Typing.Probabilities)
    {
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(PartTyping, BoxFaceFractionOfACuboidACylinderAndASphere)
{
  // Analytic: a cuboid's faces all face the frame's axes (whatever the frame the candidates
  // start from); a cylinder of radius r, length L: its caps (r / (r + L) of the area) and the
  // side within 10 degrees of the two axes across it (4 x 20 / 360 of the side); a sphere the
  // six 10-degree caps round the axes (3 (1 - cos 10)).
  const Eigen::Matrix3d rot = SomeRotation();
  EXPECT_NEAR(cw::BoxFaceFraction(Transformed(Box(Vector3d(10, 20, 40), 8), rot, Vector3d::Zero())),
    1.0, 1e-9);
  const double r = 5, length = 40;
  const double cylinder = r / (r + length) + (length / (r + length)) * 80.0 / 360.0;
  const double c = cw::BoxFaceFraction(Cylinder(r, length, 360, 8));
  std::cout << "[ figures  ] box faces: cylinder " << c << " (analytic " << cylinder << ")\n";
  EXPECT_NEAR(c, cylinder, 0.02);
  const double s = cw::BoxFaceFraction(cwtest::UvSphere(20, 90, 180));
  std::cout << "[ figures  ] box faces: sphere " << s << "\n";
  EXPECT_NEAR(s, 3 * (1 - std::cos(10 * Pi / 180)), 0.01);
  EXPECT_EQ(cw::BoxFaceFraction(cw::TriangleMesh{}), 0.0);
}

TEST(PartTyping, UserTypeOverrides)
{
  const auto mesh = Box(Vector3d(30, 20, 12), 6);
  const cw::PartType user = cw::PartType::LongTube;
  const cw::PartRigging r = cw::ComputePartRigging(mesh, {}, &user);
  EXPECT_EQ(r.Type, cw::PartType::LongTube);
  EXPECT_FALSE(r.Auto);
  EXPECT_EQ(r.Confidence, 1.0);
  EXPECT_EQ(r.Typing.Type, cw::PartType::Box); // the automatic answer is still reported
  EXPECT_TRUE(r.Curve.IsValid());
}

TEST(PartTyping, TwoComponentPartIsRigged)
{
  const auto a = Tube(Line(Vector3d(0, 0, 0), Vector3d(0, 0, 45)), 3, 50, 20);
  const auto b = Tube(Line(Vector3d(0, 0, 50), Vector3d(0, 0, 100)), 3, 50, 20);
  const cw::PartRigging r = cw::ComputePartRigging(Concatenate(a, b));
  EXPECT_EQ(r.Type, cw::PartType::LongTube) << cw::DescribeMeasures(r.Measures);
  ASSERT_TRUE(r.Curve.IsValid());
  EXPECT_GT(r.Curve.Length, 90.0);
}

// --- rig file ---------------------------------------------------------------------------------

namespace
{

cw::Rig SampleRig()
{
  cw::Rig rig;
  rig.Model = "knee.mrml";
  cw::RigPart box;
  box.Name = "patella";
  box.Type = cw::PartType::Box;
  box.Confidence = 0.8;
  box.HasFrame = true;
  box.Frame.Origin = { { 1, 2, 3 } };
  box.Frame.Axes = { { { { 0, 1, 0 } }, { { -1, 0, 0 } }, { { 0, 0, 1 } } } };
  box.Frame.ExtentMin = { { -1, -2, -3 } };
  box.Frame.ExtentMax = { { 1, 2, 3 } };
  cw::RigPart tube;
  tube.Name = "artery";
  tube.Type = cw::PartType::LongTube;
  tube.Confidence = 0.6;
  tube.Auto = false;
  tube.Tube.Points = { { { 0, 0, 0 } }, { { 0, 0, 1 } }, { { 0, 1, 2 } } };
  tube.Tube.Tangents = { { { 0, 0, 1 } }, { { 0, 0, 1 } }, { { 0, 1, 0 } } };
  tube.Tube.Normals = { { { 1, 0, 0 } }, { { 1, 0, 0 } }, { { 1, 0, 0 } } };
  tube.Tube.Binormals = { { { 0, 1, 0 } }, { { 0, 1, 0 } }, { { 0, 0, -1 } } };
  tube.Tube.Radii = { 0.5, 0.5, 0.25 };
  cw::RigPart cyl;
  cyl.Name = "meniscus";
  cyl.Type = cw::PartType::ShortTube;
  cyl.Confidence = 0.9;
  cyl.Cylinder.Origin = { { 1, 1, 1 } };
  cyl.Cylinder.Direction = { { 0, 0.6, 0.8 } };
  cyl.Cylinder.Radius = 20;
  cyl.Cylinder.Length = 7;
  cw::RigPart shell;
  shell.Name = "cartilage";
  shell.Type = cw::PartType::Shell;
  shell.Confidence = 0.95;
  rig.Parts = { box, tube, cyl, shell };
  cw::RigView view;
  view.Name = "anterior";
  view.Camera.Position = { { 0, -500, 0 } };
  view.Camera.ViewUp = { { 0, 0, 1 } };
  rig.Views.push_back(view);
  return rig;
}

} // namespace

TEST(RigFile, RoundTrip)
{
  cwtest::TempDir dir;
  const cw::Rig rig = SampleRig();
  const std::string path = dir.File("rig.json");
  cw::WriteRig(rig, path);
  const cw::Rig back = cw::ReadRig(path);
  EXPECT_EQ(back.Model, "knee.mrml");
  ASSERT_EQ(back.Parts.size(), 4u);
  EXPECT_EQ(back.Parts[0].Name, "patella");
  EXPECT_EQ(back.Parts[0].Type, cw::PartType::Box);
  EXPECT_EQ(back.Parts[0].Frame.Axes[1], rig.Parts[0].Frame.Axes[1]);
  EXPECT_EQ(back.Parts[0].Frame.ExtentMax, rig.Parts[0].Frame.ExtentMax);
  EXPECT_EQ(back.Parts[1].Type, cw::PartType::LongTube);
  EXPECT_FALSE(back.Parts[1].Auto);
  EXPECT_EQ(back.Parts[1].Tube.Points, rig.Parts[1].Tube.Points);
  EXPECT_EQ(back.Parts[1].Tube.Binormals, rig.Parts[1].Tube.Binormals);
  EXPECT_EQ(back.Parts[1].Tube.Radii, rig.Parts[1].Tube.Radii);
  EXPECT_EQ(back.Parts[2].Cylinder.Direction, rig.Parts[2].Cylinder.Direction);
  EXPECT_EQ(back.Parts[2].Cylinder.Radius, 20);
  EXPECT_EQ(back.Parts[3].Type, cw::PartType::Shell);
  EXPECT_EQ(back.Parts[3].Confidence, 0.95);
  ASSERT_EQ(back.Views.size(), 1u);
  EXPECT_EQ(back.Views[0].Camera.Position, rig.Views[0].Camera.Position);
  // The text round-trips exactly, and holds the required fields.
  EXPECT_EQ(cw::RigToJson(back), cwtest::ReadText(path));
  const auto j = nlohmann::json::parse(cwtest::ReadText(path));
  EXPECT_EQ(j["version"], cw::Rig::CurrentVersion); // 2: shells may hold windows
  EXPECT_EQ(j["parts"][0]["frame"]["axes"].size(), 3u);
  EXPECT_EQ(j["parts"][1]["axis"]["points"].size(), 3u);
  EXPECT_EQ(j["parts"][2]["axis"]["length"], 7.0);
}

TEST(RigFile, EveryValidationErrorNamesTheField)
{
  const auto good = nlohmann::json::parse(cw::RigToJson(SampleRig()));
  using J = nlohmann::json;
  struct Case
  {
    std::function<void(J&)> Break;
    std::string Field;
    std::string Part;
  };
  const std::vector<Case> cases = {
    { [](J& j) { j.erase("version"); }, "\"version\" is missing", "" },
    { [](J& j) { j["version"] = 3; }, "\"version\" is 3", "" },
    { [](J& j) { j["version"] = "1"; }, "\"version\" must be an integer", "" },
    { [](J& j) { j["model"] = 3; }, "\"model\" must be a string", "" },
    { [](J& j) { j.erase("parts"); }, "\"parts\" is missing", "" },
    { [](J& j) { j["parts"] = J::object(); }, "\"parts\" must be an array", "" },
    { [](J& j) { j["parts"][0] = 5; }, "\"parts[0]\" must be an object", "" },
    { [](J& j) { j["parts"][0].erase("name"); }, "\"parts[0].name\" is missing", "" },
    { [](J& j) { j["parts"][1]["name"] = "patella"; }, "\"parts[1].name\" repeats", "patella" },
    { [](J& j) { j["parts"][0]["type"] = "cone"; }, "\"parts[0].type\" must be one of", "patella" },
    { [](J& j) { j["parts"][0]["confidence"] = 1.5; }, "\"parts[0].confidence\" must be in [0, 1]",
      "patella" },
    { [](J& j) { j["parts"][0].erase("confidence"); }, "\"parts[0].confidence\" is missing",
      "patella" },
    { [](J& j) { j["parts"][0]["auto"] = 1; }, "\"parts[0].auto\" must be true or false",
      "patella" },
    { [](J& j) { j["parts"][0].erase("frame"); }, "\"parts[0].frame\" is missing", "patella" },
    { [](J& j) {
       j["parts"][0]["frame"]["origin"] = { 1, 2 };
     },
      "\"parts[0].frame.origin\" must be an array of 3 numbers", "patella" },
    { [](J& j) { j["parts"][0]["frame"]["origin"][1] = "x"; },
      "\"parts[0].frame.origin[1]\" must be a finite number", "patella" },
    { [](J& j) {
       j["parts"][0]["frame"]["axes"][1] = { 0, 2, 0 };
     },
      "\"parts[0].frame.axes[1]\" must be a unit vector", "patella" },
    { [](J& j) {
       j["parts"][0]["frame"]["axes"][1] = { 0, 1, 0 };
     },
      "\"parts[0].frame.axes\" must be orthogonal", "patella" },
    { [](J& j) {
       j["parts"][0]["frame"]["axes"][2] = { 0, 0, -1 };
     },
      "\"parts[0].frame.axes\" must be right-handed", "patella" },
    { [](J& j) { j["parts"][0]["frame"]["extent_max"][2] = -4; },
      "\"parts[0].frame.extent_max[2]\" must not be less", "patella" },
    { [](J& j) { j["parts"][0]["frame"].erase("extent_min"); },
      "\"parts[0].frame.extent_min\" is missing", "patella" },
    { [](J& j) { j["parts"][1].erase("axis"); }, "\"parts[1].axis\" is missing", "artery" },
    { [](J& j) {
       j["parts"][1]["axis"]["points"] = J::array({ { 0, 0, 0 } });
     },
      "\"parts[1].axis.points\" must hold at least 2 points", "artery" },
    { [](J& j) { j["parts"][1]["axis"]["normals"].erase(0); },
      "\"parts[1].axis.normals\" must hold one vector per point", "artery" },
    { [](J& j) {
       j["parts"][1]["axis"]["tangents"][2] = { 0, 3, 0 };
     },
      "\"parts[1].axis.tangents[2]\" must be a unit vector", "artery" },
    { [](J& j) { j["parts"][1]["axis"].erase("binormals"); },
      "\"parts[1].axis.binormals\" is missing", "artery" },
    { [](J& j) { j["parts"][1]["axis"]["radii"][1] = -1; },
      "\"parts[1].axis.radii[1]\" must not be negative", "artery" },
    { [](J& j) { j["parts"][1]["axis"]["radii"] = { 1 }; },
      "\"parts[1].axis.radii\" must be an array of one number per point", "artery" },
    { [](J& j) { j["parts"][2]["axis"]["radius"] = 0; },
      "\"parts[2].axis.radius\" must be positive", "meniscus" },
    { [](J& j) { j["parts"][2]["axis"].erase("length"); }, "\"parts[2].axis.length\" is missing",
      "meniscus" },
    { [](J& j) {
       j["parts"][2]["axis"]["direction"] = { 0, 0, 0 };
     },
      "\"parts[2].axis.direction\" must be a unit vector", "meniscus" },
    { [](J& j) { j["parts"][2]["axis"]["origin"] = "here"; },
      "\"parts[2].axis.origin\" must be an array of 3 numbers", "meniscus" },
    { [](J& j) { j.erase("views"); }, "\"views\" is missing", "" },
    { [](J& j) { j["views"][0].erase("name"); }, "\"views[0].name\" is missing", "" },
    { [](J& j) { j["views"][0]["camera"].erase("position"); }, "\"views[0].camera\" is not a valid",
      "" },
  };
  for (const Case& c : cases)
  {
    J j = good;
    c.Break(j);
    try
    {
      cw::ParseRig(j.dump(), "rig.json");
      ADD_FAILURE() << "accepted a rig that should fail with " << c.Field;
    }
    catch (const cw::InputError& e)
    {
      EXPECT_NE(std::string(e.what()).find(c.Field), std::string::npos)
        << "expected " << c.Field << " in: " << e.what();
      EXPECT_EQ(e.File(), "rig.json");
      EXPECT_EQ(e.Part(), c.Part) << e.what();
    }
  }
  EXPECT_THROW(cw::ParseRig("{\"version\":1,", "x.json"), cw::InputError);
  EXPECT_THROW(cw::ParseRig("[1]", "x.json"), cw::InputError);
  EXPECT_NO_THROW(cw::ParseRig(good.dump(), "rig.json"));
}

TEST(RigFile, RiggedPartsWriteValidFiles)
{
  // What ToRigPart makes from real kernel output must pass the loader's validation.
  cwtest::TempDir dir;
  cw::Rig rig;
  rig.Model = "synthetic";
  rig.Parts.push_back(cw::ToRigPart("arc", cw::ComputePartRigging(Tube(Arc(50, 120), 5, 80, 16))));
  rig.Parts.push_back(cw::ToRigPart("box", cw::ComputePartRigging(Box(Vector3d(4, 2, 1), 4))));
  rig.Parts.push_back(cw::ToRigPart("disk",
    cw::ComputePartRigging(Transformed(Cylinder(10, 3, 64, 2), SomeRotation(), Vector3d::Zero()))));
  rig.Parts.push_back(
    cw::ToRigPart("sheet", cw::ComputePartRigging(BentSheet(30, 120, 40, 2, 20))));
  cw::WriteRig(rig, dir.File("r.json"));
  const cw::Rig back = cw::ReadRig(dir.File("r.json"));
  ASSERT_EQ(back.Parts.size(), 4u);
  EXPECT_EQ(back.Parts[0].Type, cw::PartType::LongTube);
  EXPECT_EQ(back.Parts[0].Tube.Points.size(), rig.Parts[0].Tube.Points.size());
  EXPECT_EQ(back.Parts[2].Type, cw::PartType::ShortTube);
}

// --- VTK adaptors -----------------------------------------------------------------------------

namespace
{

vtkSmartPointer<vtkPolyData> ToPolyData(const cw::TriangleMesh& mesh)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : mesh.Points)
  {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  poly->SetPoints(points);
  poly->SetPolys(polys);
  return poly;
}

struct ErrorCounter : vtkCommand
{
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

} // namespace

TEST(TubeAxisFilter, OutputsPolylineWithFrames)
{
  const Curve arc = Arc(50, 120);
  vtkNew<vtkCwTubeAxisFilter> filter;
  filter->SetInputData(ToPolyData(Tube(arc, 5, 160, 32)));
  filter->SetNumberOfIntervals(40);
  filter->SetFrameModeToRotationMinimizing();
  EXPECT_EQ(filter->GetFrameMode(), vtkCwTubeAxisFilter::ROTATION_MINIMIZING);
  filter->SetSmoothingIterations(5000); // clamped
  EXPECT_EQ(filter->GetSmoothingIterations(), 1000);
  filter->SetSmoothingIterations(3);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  ASSERT_EQ(out->GetNumberOfLines(), 1);
  EXPECT_EQ(out->GetNumberOfPoints(), 40);
  for (const char* name : { "Tangent", "Normal", "Binormal" })
  {
    vtkDataArray* a = out->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfComponents(), 3);
    EXPECT_EQ(a->GetNumberOfTuples(), 40);
  }
  ASSERT_NE(out->GetPointData()->GetArray("Radius"), nullptr);
  EXPECT_NEAR(out->GetPointData()->GetArray("Radius")->GetTuple1(20), 5.0, 1.0);
  const auto line = Polyline(arc);
  double p[3];
  out->GetPoint(20, p);
  EXPECT_LT(DistanceToPolyline(Vector3d(p[0], p[1], p[2]), line), 1.0);
}

TEST(TubeAxisFilter, EmptyInputGivesEmptyOutputAndBadInputAnError)
{
  vtkNew<vtkCwTubeAxisFilter> filter;
  vtkNew<ErrorCounter> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<vtkPolyData> empty;
  filter->SetInputData(empty);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(errors->Count, 0);

  // One triangle: every vertex in one interval or the next; still a curve of 2 points at
  // most, never a crash. A single-vertex-distance case (all points coincide) is an error.
  cw::TriangleMesh flat;
  flat.Points = { Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(0, 0, 0) };
  flat.Triangles = { { { 0, 1, 2 } } };
  auto degenerate = ToPolyData(flat);
  filter->SetInputData(degenerate);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->Update();
  EXPECT_GE(errors->Count, 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(RigModel, RigsEveryPartAndAppliesUserTypes)
{
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "arc";
  parts[0].Mesh = ToPolyData(Tube(Arc(50, 120), 5, 80, 16));
  parts[1].Name = "block";
  parts[1].Mesh = ToPolyData(Box(Vector3d(24, 18, 12), 6));
  auto model = cw::BuildModel(parts);
  cw::RigModelOptions options;
  options.Types["block"] = cw::PartType::Shell;
  int calls = 0;
  options.Progress = [&calls](unsigned int, unsigned int) { ++calls; };
  std::vector<cw::PartRigging> details;
  const cw::Rig rig = cw::RigModel(model, "m.glb", options, &details);
  EXPECT_EQ(calls, 2);
  ASSERT_EQ(rig.Parts.size(), 2u);
  EXPECT_EQ(rig.Model, "m.glb");
  EXPECT_EQ(rig.Parts[0].Type, cw::PartType::LongTube);
  EXPECT_TRUE(rig.Parts[0].Auto);
  EXPECT_EQ(rig.Parts[1].Type, cw::PartType::Shell);
  EXPECT_FALSE(rig.Parts[1].Auto);
  EXPECT_EQ(details[1].Typing.Type, cw::PartType::Box);
  options.Types["nope"] = cw::PartType::Box;
  EXPECT_THROW(cw::RigModel(model, "m.glb", options), std::invalid_argument);
}

namespace
{
vtkSmartPointer<vtkPartitionedDataSetCollection> ArcAndBlock()
{
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "arc";
  parts[0].Mesh = ToPolyData(Tube(Arc(50, 120), 5, 80, 16));
  parts[1].Name = "block";
  parts[1].Mesh = ToPolyData(Box(Vector3d(24, 18, 12), 6));
  return cw::BuildModel(parts);
}

struct ProgressLog : public vtkCommand
{
  static ProgressLog* New() { return new ProgressLog; }
  void Execute(vtkObject* caller, unsigned long, void*) override
  {
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    this->Fractions.push_back(algorithm->GetProgress());
    this->Texts.emplace_back(algorithm->GetProgressText() ? algorithm->GetProgressText() : "");
    if (this->AbortAt >= 0 && static_cast<int>(this->Fractions.size()) > this->AbortAt)
    {
      algorithm->SetAbortExecute(1);
    }
  }
  std::vector<double> Fractions;
  std::vector<std::string> Texts;
  int AbortAt = -1;
};
} // namespace

TEST(RigFilter, GivesTheKernelsRigAsFieldDataAndATableAndReportsProgress)
{
  auto model = ArcAndBlock();
  cw::RigModelOptions options;
  options.Types["block"] = cw::PartType::Shell;
  const cw::Rig expected = cw::RigModel(model, "m.glb", options);

  vtkNew<vtkCwRigFilter> filter;
  filter->SetInputDataObject(model);
  filter->SetModelName("m.glb");
  filter->SetPartType("block", "shell");
  vtkNew<ProgressLog> log;
  filter->AddObserver(vtkCommand::ProgressEvent, log);
  filter->Update();
  ASSERT_STREQ(filter->GetLastError(), "");
  EXPECT_EQ(cw::RigToJson(filter->GetRig()), cw::RigToJson(expected));
  // Output 0: the model with the rig's JSON, which parses back to the same rig.
  auto* out = vtkPartitionedDataSetCollection::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(cw::GetNumberOfParts(out), 2u);
  auto* json = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("CutawayRig"));
  ASSERT_NE(json, nullptr);
  EXPECT_EQ(cw::RigToJson(cw::ParseRig(json->GetValue(0), "field data")), cw::RigToJson(expected));
  // Output 1: one row per part.
  auto* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->GetNumberOfRows(), 2);
  EXPECT_EQ(table->GetValueByName(0, "name").ToString(), "arc");
  EXPECT_EQ(table->GetValueByName(0, "type").ToString(), "long_tube");
  EXPECT_EQ(table->GetValueByName(1, "type").ToString(), "shell");
  EXPECT_EQ(table->GetValueByName(1, "auto").ToInt(), 0);
  EXPECT_EQ(table->GetValueByName(1, "automatic_type").ToString(), "box");
  double sum = 0.0;
  for (const char* p : { "p_box", "p_long_tube", "p_short_tube", "p_shell" })
  {
    sum += table->GetValueByName(0, p).ToDouble();
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // Progress: rising to 1, naming the part being rigged.
  ASSERT_GE(log->Fractions.size(), 3u);
  EXPECT_TRUE(std::is_sorted(log->Fractions.begin(), log->Fractions.end()));
  EXPECT_DOUBLE_EQ(log->Fractions.back(), 1.0);
  EXPECT_NE(std::find(log->Texts.begin(), log->Texts.end(), "rigging arc"), log->Texts.end());
  EXPECT_NE(std::find(log->Texts.begin(), log->Texts.end(), "rigging block"), log->Texts.end());
}

TEST(RigFilter, AbortBetweenPartsEndsEmptyWithoutAnErrorAndBadTypesEndWithANamedError)
{
  auto model = ArcAndBlock();
  vtkNew<vtkCwRigFilter> filter;
  filter->SetInputDataObject(model);
  vtkNew<ErrorCounter> errors, warnings;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->AddObserver(vtkCommand::WarningEvent, warnings);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  vtkNew<ProgressLog> log;
  log->AbortAt = 1; // after the first part
  filter->AddObserver(vtkCommand::ProgressEvent, log);
  filter->Update();
  // The vtkCw filters' one cancel rule: an abort is no error (RequestData returned 1, so the
  // executive raised none); both outputs are empty, one warning says it was cancelled.
  EXPECT_TRUE(filter->GetCancelled());
  EXPECT_NE(std::string(filter->GetLastError()).find("cancelled"), std::string::npos);
  EXPECT_TRUE(filter->GetRig().Parts.empty());
  EXPECT_TRUE(filter->GetPartRigging().empty());
  EXPECT_EQ(errors->Count, 0);
  EXPECT_EQ(warnings->Count, 1);
  auto* out = vtkPartitionedDataSetCollection::SafeDownCast(filter->GetOutputDataObject(0));
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(out->GetNumberOfPartitionedDataSets(), 0u);
  EXPECT_EQ(out->GetFieldData()->GetAbstractArray("CutawayRig"), nullptr);
  auto* table = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->GetNumberOfRows(), 0);
  // The first ProgressEvent (the executive's, before any part) already has a text of the
  // filter's own, not its class name.
  ASSERT_FALSE(log->Texts.empty());
  EXPECT_EQ(log->Texts.front().rfind("rigging", 0), 0u) << log->Texts.front();

  // After AbortExecuteOff and Modified the run completes.
  filter->RemoveObserver(log);
  filter->SetAbortExecute(0);
  filter->Modified();
  filter->Update();
  EXPECT_FALSE(filter->GetCancelled());
  EXPECT_STREQ(filter->GetLastError(), "");
  EXPECT_EQ(filter->GetRig().Parts.size(), 2u);
  EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 2u);
  EXPECT_EQ(errors->Count, 0);

  filter->SetPartType("block", "cone");
  filter->Update();
  EXPECT_FALSE(filter->GetCancelled());
  EXPECT_NE(std::string(filter->GetLastError()).find("block"), std::string::npos);
  EXPECT_NE(std::string(filter->GetLastError()).find("cone"), std::string::npos);
  EXPECT_GE(errors->Count, 1);
  EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 0u); // an error: an empty output
  filter->RemoveAllPartTypes();
  filter->SetPartType("nope", "box");
  filter->Update();
  EXPECT_NE(std::string(filter->GetLastError()).find("nope"), std::string::npos);
  EXPECT_EQ(cw::GetNumberOfParts(filter->GetOutput()), 0u);
}
