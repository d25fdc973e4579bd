#include "cwWindowCut.h"

#include "cwSurfaceWindow.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>

namespace cw
{
namespace
{
using Eigen::Vector2d;
using Eigen::Vector3d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangle3 = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle3>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

struct VertexIndex
{
  int Id = -1;
};
struct FaceInside
{
  int Inside = -1; ///< -1 unknown, 0 outside the polygon, 1 inside
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexIndex, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel,
  CGAL::Triangulation_face_base_with_info_2<FaceInside, Kernel>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel,
  CGAL::Triangulation_data_structure_2<Vb, Fb>, CGAL::Exact_predicates_tag>;

using Polygon2 = std::vector<Vector2d>;

bool InsidePolygon(const Polygon2& p, const Vector2d& q)
{
  bool inside = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
  {
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) &&
      q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
    {
      inside = !inside;
    }
  }
  return inside;
}

double DistanceToPolygon(const Polygon2& p, const Vector2d& q)
{
  double best = HUGE_VAL;
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Vector2d a = p[i], d = p[(i + 1) % p.size()] - a;
    const double t =
      d.squaredNorm() > 0 ? std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0;
    best = std::min(best, (a + t * d - q).norm());
  }
  return best;
}

/// n points uniformly by arc length along the closed polyline.
Polygon2 Resample(const Polygon2& p, int n)
{
  std::vector<double> s(p.size() + 1, 0.0);
  for (size_t i = 0; i < p.size(); ++i)
  {
    s[i + 1] = s[i] + (p[(i + 1) % p.size()] - p[i]).norm();
  }
  Polygon2 out;
  size_t seg = 0;
  for (int k = 0; k < n; ++k)
  {
    const double target = s.back() * k / n;
    while (seg + 1 < p.size() && s[seg + 1] < target)
    {
      ++seg;
    }
    const double span = s[seg + 1] - s[seg];
    const double f = span > 0 ? (target - s[seg]) / span : 0.0;
    out.push_back((1 - f) * p[seg] + f * p[(seg + 1) % p.size()]);
  }
  return out;
}

} // namespace

double SignedArea(const std::vector<Vector2d>& p)
{
  double a = 0.0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    const Vector2d& u = p[i];
    const Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

struct ShellWindowProjection::Internal
{
  std::vector<Triangle3> Triangles;
  Tree Shell;
  double MeanEdge = 0.0;
  Vector3d Center, E1, E2, Normal;
  double Reach = 1.0;    ///< ray start distance along Normal
  bool Directed = false; ///< seen along a given direction: offsets along it too
  bool Valid = false;

  Vector3d Lift(const Vector2d& q) const
  {
    const Vector3d onPlane = this->Center + q.x() * this->E1 + q.y() * this->E2;
    const Vector3d start = onPlane + this->Reach * this->Normal;
    const Kernel::Ray_3 ray(Kernel::Point_3(start.x(), start.y(), start.z()),
      Kernel::Direction_3(-this->Normal.x(), -this->Normal.y(), -this->Normal.z()));
    const auto hit = this->Shell.first_intersection(ray);
    if (hit)
    {
      if (const Kernel::Point_3* p = boost::get<Kernel::Point_3>(&hit->first))
      {
        return Vector3d(p->x(), p->y(), p->z());
      }
    }
    if (this->Directed)
    {
      return onPlane; // off the shell's outline: at the curve's mean depth, inside the prism
    }
    const Kernel::Point_3 c =
      this->Shell.closest_point(Kernel::Point_3(onPlane.x(), onPlane.y(), onPlane.z()));
    return Vector3d(c.x(), c.y(), c.z());
  }
};

struct FreeformWindow::Internal
{
  FreeformWindowParameters Parameters;
  std::unique_ptr<SurfaceWindow> Surface; ///< Erosion::Surface, or Auto that chose it
  double Fold = -1.0;                     ///< SurfaceFold()
  double Through = -1.0;                  ///< Through()
  std::unique_ptr<ShellWindowProjection> Projection;
  std::vector<Polygon2> Levels;
  bool Valid = false;

  Polygon2 At(double u) const
  {
    if (!this->Valid || !(u < 1.0))
    {
      return {};
    }
    const double x = std::clamp(u, 0.0, 1.0) * (this->Levels.size() - 1);
    const size_t i = std::min(static_cast<size_t>(x), this->Levels.size() - 2);
    const double f = x - i;
    Polygon2 out(this->Levels[i].size());
    for (size_t k = 0; k < out.size(); ++k)
    {
      out[k] = (1 - f) * this->Levels[i][k] + f * this->Levels[i + 1][k];
    }
    return out;
  }
};

ShellWindowProjection::ShellWindowProjection(
  const TriangleMesh& shell, const std::vector<Vector3d>& curve, const Vector3d& direction)
  : Impl(std::make_unique<Internal>())
{
  Internal& d = *this->Impl;
  if (shell.Triangles.empty() || curve.size() < 3)
  {
    return;
  }
  double edges = 0.0;
  for (const auto& t : shell.Triangles)
  {
    const Vector3d &a = shell.Points[t[0]], &b = shell.Points[t[1]], &c = shell.Points[t[2]];
    d.Triangles.emplace_back(Kernel::Point_3(a.x(), a.y(), a.z()),
      Kernel::Point_3(b.x(), b.y(), b.z()), Kernel::Point_3(c.x(), c.y(), c.z()));
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  d.MeanEdge = edges / (3.0 * shell.Triangles.size());
  d.Shell.insert(d.Triangles.begin(), d.Triangles.end());
  d.Shell.build();
  d.Shell.accelerate_distance_queries();

  // The curve's best-fit plane, its normal toward the side the shell faces there.
  d.Center = Vector3d::Zero();
  for (const Vector3d& p : curve)
  {
    d.Center += p / static_cast<double>(curve.size());
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : curve)
  {
    covariance += (p - d.Center) * (p - d.Center).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  d.Normal = eigen.eigenvectors().col(0).normalized();
  Vector3d facing = Vector3d::Zero();
  for (const Vector3d& p : curve)
  {
    const auto hit = d.Shell.closest_point_and_primitive(Kernel::Point_3(p.x(), p.y(), p.z()));
    const Triangle3& t = *hit.second;
    const auto n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    facing += Vector3d(n.x(), n.y(), n.z());
  }
  if (facing.dot(d.Normal) < 0.0)
  {
    d.Normal = -d.Normal;
  }
  d.E1 = eigen.eigenvectors().col(2).normalized();
  if (direction.norm() > 0.0)
  {
    // Seen along a given direction (a view): the plane normal to it, E1 the curve's principal
    // axis in that plane.
    d.Normal = direction.normalized();
    d.Directed = true;
    d.E1 = d.E1 - d.E1.dot(d.Normal) * d.Normal;
    if (!(d.E1.norm() > 1e-9))
    {
      d.E1 = d.Normal.unitOrthogonal();
    }
    d.E1.normalize();
  }
  d.E2 = d.Normal.cross(d.E1);
  Vector3d lo = shell.Points[0], hi = lo;
  for (const Vector3d& p : shell.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  d.Reach = 2.0 * (hi - lo).norm() + 1.0;
  Polygon2 polygon;
  for (const Vector3d& p : curve)
  {
    polygon.push_back(this->Project(p));
  }
  d.Valid = std::abs(SignedArea(polygon)) > 0.0;
}

ShellWindowProjection::~ShellWindowProjection() = default;

bool ShellWindowProjection::IsValid() const
{
  return this->Impl->Valid;
}

const Vector3d& ShellWindowProjection::Normal() const
{
  return this->Impl->Normal;
}

const Vector3d& ShellWindowProjection::Center() const
{
  return this->Impl->Center;
}

double ShellWindowProjection::MeanEdgeLength() const
{
  return this->Impl->MeanEdge;
}

Vector2d ShellWindowProjection::Project(const Vector3d& p) const
{
  const Internal& d = *this->Impl;
  return Vector2d((p - d.Center).dot(d.E1), (p - d.Center).dot(d.E2));
}

Vector3d ShellWindowProjection::Lift(const Vector2d& q) const
{
  return this->Impl->Lift(q);
}

Vector3d ShellWindowProjection::ClosestPoint(const Vector3d& p) const
{
  const Kernel::Point_3 c = this->Impl->Shell.closest_point(Kernel::Point_3(p.x(), p.y(), p.z()));
  return Vector3d(c.x(), c.y(), c.z());
}

FreeformWindow::FreeformWindow(const TriangleMesh& shell, const std::vector<Vector3d>& curve,
  const FreeformWindowParameters& parameters)
  : Impl(std::make_unique<Internal>())
{
  Internal& d = *this->Impl;
  d.Parameters = parameters;
  if (parameters.Erosion != FreeformWindowParameters::Planar)
  {
    SurfaceWindowParameters surface;
    surface.Offset = parameters.Offset;
    surface.SmoothingIterations = parameters.SmoothingIterations;
    surface.Direction = parameters.Direction;
    auto window = std::make_unique<SurfaceWindow>(shell, curve, surface);
    bool thin = false;
    if (window->IsValid())
    {
      // The opening before the geodesic field: a window given to the planar erosion below
      // never makes it (issue 24: auto paid 650 ms for it on a 137k-triangle muscle).
      const SurfaceRegion region = window->Opening();
      d.Fold = SurfaceSheetFold(region, window->Offset());
      if (parameters.Erosion == FreeformWindowParameters::Auto && parameters.Direction.norm() > 0)
      {
        d.Through = ThroughFraction(shell, region, parameters.Direction, window->Offset());
        thin = d.Through >= parameters.ThroughLimit;
      }
    }
    const bool take = parameters.Erosion == FreeformWindowParameters::Surface ||
      (window->IsValid() && d.Fold <= std::clamp(parameters.FoldLimit, 0.0, 1.0) && !thin);
    if (take)
    {
      d.Surface = std::move(window);
      d.Surface->MakeField(); // here, not at the first drag
      d.Valid = d.Surface->IsValid();
      return;
    }
  }
  d.Projection = std::make_unique<ShellWindowProjection>(shell, curve, parameters.Direction);
  if (!d.Projection->IsValid())
  {
    return;
  }
  Polygon2 polygon;
  for (const Vector3d& p : curve)
  {
    polygon.push_back(d.Projection->Project(p));
  }
  polygon = Resample(polygon, std::clamp(parameters.CurvePoints, 8, 4096));
  if (SignedArea(polygon) < 0.0)
  {
    std::reverse(polygon.begin(), polygon.end());
  }

  // Erosion: inward along the curve normal, then Laplacian smoothing, until it collapses.
  const double area0 = SignedArea(polygon);
  const double step = 0.002 * std::sqrt(area0);
  std::vector<Polygon2> steps = { polygon };
  const int n = static_cast<int>(polygon.size());
  for (int iteration = 0; iteration < 20000; ++iteration)
  {
    const Polygon2& p = steps.back();
    Polygon2 next(n);
    for (int i = 0; i < n; ++i)
    {
      const Vector2d a = p[(i + n - 1) % n], b = p[i], c = p[(i + 1) % n];
      const Vector2d e0 = (b - a).normalized(), e1 = (c - b).normalized();
      Vector2d inward = Vector2d(-e0.y(), e0.x()) + Vector2d(-e1.y(), e1.x());
      inward = inward.norm() > 0 ? inward.normalized() : Vector2d::Zero();
      next[i] = b + step * inward;
    }
    for (int pass = 0; pass < std::clamp(parameters.SmoothingIterations, 0, 20); ++pass)
    {
      Polygon2 smooth(n);
      for (int i = 0; i < n; ++i)
      {
        smooth[i] = 0.5 * next[i] + 0.25 * (next[(i + n - 1) % n] + next[(i + 1) % n]);
      }
      next.swap(smooth);
    }
    const double area = SignedArea(next);
    if (!(area > 1e-4 * area0) || area >= SignedArea(p))
    {
      break;
    }
    steps.push_back(std::move(next));
  }
  if (steps.size() < 2)
  {
    return;
  }
  const int levels = std::clamp(parameters.Levels, 2, 256);
  for (int l = 0; l < levels; ++l)
  {
    const size_t i =
      static_cast<size_t>(std::lround(double(l) / (levels - 1) * (steps.size() - 1)));
    d.Levels.push_back(steps[i]);
  }
  d.Valid = true;
}

FreeformWindow::~FreeformWindow() = default;

bool FreeformWindow::IsValid() const
{
  return this->Impl->Valid;
}

std::vector<Vector3d> FreeformWindow::Boundary(double u) const
{
  if (this->Impl->Surface)
  {
    return this->Impl->Surface->Boundary(u);
  }
  std::vector<Vector3d> out;
  for (const Vector2d& q : this->Impl->At(u))
  {
    out.push_back(this->Impl->Projection->Lift(q));
  }
  return out;
}

double FreeformWindow::Area(double u) const
{
  return this->Impl->Surface ? this->Impl->Surface->Area(u) : this->PlanarArea(u);
}

const SurfaceWindow* FreeformWindow::Surface() const
{
  return this->Impl->Surface.get();
}

FreeformWindowParameters::ErosionMode FreeformWindow::Mode() const
{
  return this->Impl->Surface ? FreeformWindowParameters::Surface : FreeformWindowParameters::Planar;
}

double FreeformWindow::SurfaceFold() const
{
  return this->Impl->Fold;
}

double FreeformWindow::Through() const
{
  return this->Impl->Through;
}

double FreeformWindow::PlanarArea(double u) const
{
  if (this->Impl->Surface)
  {
    // The region's area seen along its own mean normal (what the plane saw, near enough).
    const SurfaceRegion r = this->Impl->Surface->Region(u);
    Vector3d n = Vector3d::Zero();
    for (const auto& t : r.Triangles)
    {
      n += (r.Points[t[1]] - r.Points[t[0]]).cross(r.Points[t[2]] - r.Points[t[0]]);
    }
    return 0.5 * n.norm();
  }
  const Polygon2 p = this->Impl->At(u);
  return p.size() < 3 ? 0.0 : std::max(0.0, SignedArea(p));
}

CuttingVolume FreeformWindow::Volume(double u) const
{
  const Internal& d = *this->Impl;
  if (!d.Valid)
  {
    return {};
  }
  if (d.Surface)
  {
    return d.Surface->Volume(u);
  }
  return d.Projection->Volume(d.At(u), d.Parameters.Offset);
}

CuttingVolume ShellWindowProjection::Volume(Polygon2 polygon, double offsetParameter) const
{
  const Internal& d = *this->Impl;
  CuttingVolume volume;
  if (!d.Valid || polygon.size() < 3)
  {
    return volume;
  }
  if (SignedArea(polygon) < 0.0)
  {
    std::reverse(polygon.begin(), polygon.end());
  }
  const double area = SignedArea(polygon);
  if (!(area > 0.0))
  {
    return volume;
  }
  // R: the polygon and interior points about one shell edge apart (so that the lifted patch
  // follows the shell), triangulated.
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> rim;
  for (const Vector2d& q : polygon)
  {
    rim.push_back(cdt.insert(Kernel::Point_2(q.x(), q.y())));
  }
  for (size_t i = 0; i < rim.size(); ++i)
  {
    if (rim[i] != rim[(i + 1) % rim.size()])
    {
      cdt.insert_constraint(rim[i], rim[(i + 1) % rim.size()]);
    }
  }
  Vector2d lo = polygon[0], hi = lo;
  for (const Vector2d& q : polygon)
  {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  const double h = std::max(d.MeanEdge, std::sqrt(area) / 40.0);
  for (double x = lo.x() + 0.5 * h; x < hi.x(); x += h)
  {
    for (double y = lo.y() + 0.5 * h; y < hi.y(); y += h)
    {
      const Vector2d q(x, y);
      if (InsidePolygon(polygon, q) && DistanceToPolygon(polygon, q) > 0.5 * h)
      {
        cdt.insert(Kernel::Point_2(x, y));
      }
    }
  }
  // Inside faces: those reached from the infinite face by crossing the rim an odd number of
  // times.
  std::list<std::pair<Cdt::Face_handle, int>> queue = { { cdt.infinite_face(), 0 } };
  while (!queue.empty())
  {
    auto [f, inside] = queue.front();
    queue.pop_front();
    if (f->info().Inside >= 0)
    {
      continue;
    }
    f->info().Inside = inside;
    for (int i = 0; i < 3; ++i)
    {
      Cdt::Face_handle g = f->neighbor(i);
      if (g->info().Inside < 0)
      {
        const bool crosses = cdt.is_constrained(std::make_pair(f, i));
        if (crosses)
        {
          queue.emplace_back(g, 1 - inside);
        }
        else
        {
          queue.emplace_front(g, inside);
        }
      }
    }
  }
  // Lift, offset along the patch's normals, sew.
  std::vector<Vector3d> points;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
  {
    v->info().Id = static_cast<int>(points.size());
    points.push_back(d.Lift(Vector2d(v->point().x(), v->point().y())));
  }
  std::vector<std::array<int, 3>> patch;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (f->info().Inside == 1)
    {
      patch.push_back(
        { { f->vertex(0)->info().Id, f->vertex(1)->info().Id, f->vertex(2)->info().Id } });
    }
  }
  if (patch.empty())
  {
    return volume;
  }
  std::vector<Vector3d> normals(points.size(), Vector3d::Zero());
  for (const auto& t : patch)
  {
    const Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    for (int k = 0; k < 3; ++k)
    {
      normals[t[k]] += n;
    }
  }
  for (Vector3d& n : normals)
  {
    n = n.norm() > 0 && !d.Directed ? Vector3d(n.normalized()) : d.Normal;
    if (n.dot(d.Normal) < 0)
    {
      n = -n;
    }
  }
  const double offset = offsetParameter > 0.0 ? offsetParameter : d.MeanEdge;
  std::vector<int> rimIds;
  for (const auto& v : rim)
  {
    rimIds.push_back(v->info().Id);
  }
  return SewWindowVolume(points, normals, patch, { rimIds }, offset);
}

} // namespace cw
