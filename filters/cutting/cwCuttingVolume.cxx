#include "cwCuttingVolume.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cw
{
namespace
{
using Eigen::Vector2d;
using Eigen::Vector3d;

Vector3d V(const Vec3& a)
{
  return Vector3d(a[0], a[1], a[2]);
}

void FlipIfInside(TriangleMesh& mesh)
{
  if (SignedVolume(mesh) < 0.0)
  {
    for (auto& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
}

bool ValidRange(double a, double b)
{
  return std::isfinite(a) && std::isfinite(b) && a >= 0.0 && b <= 1.0 && a < b;
}

/// A point and frame of the axis; Tangent = Normal x Binormal.
struct Section
{
  Vector3d Point, Tangent, Normal, Binormal;
};

/// Sections at uniformly spaced arc length over [u0, u1] of the axis, the ends pushed out by
/// margin (model units) where the range reaches the axis' ends.
bool SampleAxis(const RigTubeAxis& axis, double u0, double u1, int count, double marginFraction,
  std::vector<Section>& sections)
{
  const size_t n = axis.Points.size();
  if (n < 2 || axis.Tangents.size() != n || axis.Normals.size() != n)
  {
    return false;
  }
  std::vector<double> s(n, 0.0);
  for (size_t i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + (V(axis.Points[i]) - V(axis.Points[i - 1])).norm();
  }
  const double length = s.back();
  if (!(length > 0.0))
  {
    return false;
  }
  sections.clear();
  count = std::max(count, 2);
  size_t segment = 0;
  for (int k = 0; k < count; ++k)
  {
    const double target = length * (u0 + (u1 - u0) * k / (count - 1));
    while (segment + 2 < n && s[segment + 1] < target)
    {
      ++segment;
    }
    const double span = s[segment + 1] - s[segment];
    const double f = span > 0.0 ? std::clamp((target - s[segment]) / span, 0.0, 1.0) : 0.0;
    const ExtrusionProfile::Frame frame = InterpolateAxisFrame(axis, segment, f);
    if (!frame.Tangent.allFinite() || !frame.Normal.allFinite())
    {
      return false;
    }
    Section c{ frame.Point, frame.Tangent, frame.Normal, frame.Binormal };
    sections.push_back(c);
  }
  const double margin = marginFraction * length;
  if (u0 <= 0.0)
  {
    sections.front().Point -= margin * sections.front().Tangent;
  }
  if (u1 >= 1.0)
  {
    sections.back().Point += margin * sections.back().Tangent;
  }
  return true;
}

/// Extrudes a polygon given counter-clockwise in each section's (normal, binormal) plane;
/// capTriangles triangulate the polygon (counter-clockwise). pieces split the polygon into
/// convex polygons (counter-clockwise vertex indices); each piece between two consecutive
/// sections becomes a convex cell of the volume. edges gives each polygon edge's kind
/// (ExtrusionProfile::EdgeKind; a wedge's radial sides get Boundary 2, cwBevel.h).
CuttingVolume Extrude(const std::vector<Section>& sections, const std::vector<Vector2d>& polygon,
  const std::vector<std::array<int, 3>>& capTriangles, const std::vector<std::vector<int>>& pieces,
  std::vector<unsigned char> edges = {})
{
  ExtrusionProfile profile;
  for (const Section& c : sections)
  {
    profile.Sections.push_back({ c.Point, c.Tangent, c.Normal, c.Binormal });
  }
  profile.Polygon = polygon;
  profile.CapTriangles = capTriangles;
  profile.Pieces = pieces;
  edges.resize(polygon.size(), ExtrusionProfile::Side);
  profile.Edges = std::move(edges);
  return ExtrudeProfile(profile, ProfilePoints(profile));
}

double LargestRadius(const RigTubeAxis& axis, const TubeCutParameters& parameters)
{
  if (parameters.Radius > 0.0)
  {
    return parameters.Radius;
  }
  double r = 0.0;
  for (double x : axis.Radii)
  {
    r = std::max(r, x);
  }
  return r;
}

} // namespace

double SignedVolume(const TriangleMesh& mesh)
{
  double v = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    v += mesh.Points[t[0]].dot(mesh.Points[t[1]].cross(mesh.Points[t[2]]));
  }
  return v / 6.0;
}

std::vector<Vector3d> ProfilePoints(const ExtrusionProfile& profile)
{
  std::vector<Vector3d> points;
  for (const ExtrusionProfile::Frame& c : profile.Sections)
  {
    for (const Vector2d& p : profile.Polygon)
    {
      points.push_back(c.Point + p.x() * c.Normal + p.y() * c.Binormal);
    }
  }
  return points;
}

CuttingVolume ExtrudeProfile(const ExtrusionProfile& profile, const std::vector<Vector3d>& points,
  const Eigen::Vector4d* firstEnd, const Eigen::Vector4d* lastEnd)
{
  CuttingVolume volume;
  const int m = static_cast<int>(profile.Polygon.size());
  const int count = static_cast<int>(profile.Sections.size());
  if (profile.Empty() || points.size() != size_t(m) * size_t(count))
  {
    return volume;
  }
  volume.Profile = profile;
  TriangleMesh& mesh = volume.Mesh;
  mesh.Points = points;
  const int last = count - 1;
  for (int i = 0; i < last; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      const int a = i * m + j, b = i * m + (j + 1) % m;
      const int c = a + m, d = b + m;
      mesh.Triangles.push_back({ { a, b, d } });
      mesh.Triangles.push_back({ { a, d, c } });
    }
  }
  for (const auto& t : profile.CapTriangles)
  {
    mesh.Triangles.push_back({ { t[0], t[2], t[1] } });
    mesh.Triangles.push_back({ { last * m + t[0], last * m + t[1], last * m + t[2] } });
  }
  FlipIfInside(mesh);

  // Cells. A side plane is computed from its edge's endpoints in a canonical order, so two
  // pieces sharing it get exactly opposite planes (no slit between them).
  auto at = [&](int section, int j) -> const Vector3d& { return mesh.Points[section * m + j]; };
  for (int i = 0; i < last; ++i)
  {
    const ExtrusionProfile::Frame& s0 = profile.Sections[i];
    const ExtrusionProfile::Frame& s1 = profile.Sections[i + 1];
    for (const std::vector<int>& piece : profile.Pieces)
    {
      ConvexCell cell;
      Vector3d center = Vector3d::Zero();
      for (int j : piece)
      {
        center += at(i, j) + at(i + 1, j);
      }
      center /= 2.0 * piece.size();
      if (i == 0 && firstEnd)
      {
        cell.Planes.push_back(*firstEnd);
      }
      else
      {
        cell.Planes.emplace_back(
          -s0.Tangent.x(), -s0.Tangent.y(), -s0.Tangent.z(), -s0.Tangent.dot(s0.Point));
      }
      cell.Boundary.push_back(i == 0);
      if (i + 1 == last && lastEnd)
      {
        cell.Planes.push_back(*lastEnd);
      }
      else
      {
        cell.Planes.emplace_back(
          s1.Tangent.x(), s1.Tangent.y(), s1.Tangent.z(), s1.Tangent.dot(s1.Point));
      }
      cell.Boundary.push_back(i + 1 == last);
      const int n = static_cast<int>(piece.size());
      for (int e = 0; e < n; ++e)
      {
        const int a = piece[e], b = piece[(e + 1) % n];
        const int lo = std::min(a, b), hi = std::max(a, b);
        const Vector3d q[4] = { at(i, lo), at(i, hi), at(i + 1, hi), at(i + 1, lo) };
        Vector3d normal = Vector3d::Zero(), centroid = Vector3d::Zero();
        for (int k = 0; k < 4; ++k)
        {
          normal += q[k].cross(q[(k + 1) % 4]);
          centroid += 0.25 * q[k];
        }
        if (normal.norm() < 1e-300)
        {
          continue;
        }
        normal.normalize();
        Eigen::Vector4d plane(normal.x(), normal.y(), normal.z(), normal.dot(centroid));
        if (normal.dot(center) - plane.w() > 0.0)
        {
          plane = -plane;
        }
        cell.Planes.push_back(plane);
        const bool outline = b == (a + 1) % m; // an edge of the polygon itself
        const bool side = outline && profile.Edges[a] == ExtrusionProfile::Radial;
        cell.Boundary.push_back(side ? 2 : outline ? 1 : 0);
      }
      volume.Cells.push_back(std::move(cell));
    }
  }
  return volume;
}

CuttingVolume BoxCuttingVolume(
  const RigBoxFrame& frame, const ParameterRange& range, const BoxCutParameters& parameters)
{
  CuttingVolume volume;
  const double lo[3] = { range.U0, range.V0, range.W0 };
  const double hi[3] = { range.U1, range.V1, range.W1 };
  double tMin[3], tMax[3];
  for (int k = 0; k < 3; ++k)
  {
    const double length = frame.ExtentMax[k] - frame.ExtentMin[k];
    if (!ValidRange(lo[k], hi[k]) || !(length > 0.0) || V(frame.Axes[k]).norm() < 1e-12)
    {
      return volume;
    }
    const double margin = parameters.EndMargin * length;
    tMin[k] = frame.ExtentMin[k] + lo[k] * length - (lo[k] <= 0.0 ? margin : 0.0);
    tMax[k] = frame.ExtentMin[k] + hi[k] * length + (hi[k] >= 1.0 ? margin : 0.0);
  }
  for (int c = 0; c < 8; ++c)
  {
    Vector3d p = V(frame.Origin);
    for (int k = 0; k < 3; ++k)
    {
      p += ((c >> k) & 1 ? tMax[k] : tMin[k]) * V(frame.Axes[k]).normalized();
    }
    volume.Mesh.Points.push_back(p);
  }
  const int quads[6][4] = { { 0, 4, 6, 2 }, { 1, 3, 7, 5 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 2, 3, 1 }, { 4, 5, 7, 6 } };
  for (const auto& q : quads)
  {
    volume.Mesh.Triangles.push_back({ { q[0], q[1], q[2] } });
    volume.Mesh.Triangles.push_back({ { q[0], q[2], q[3] } });
  }
  FlipIfInside(volume.Mesh);
  ConvexCell cell;
  for (int k = 0; k < 3; ++k)
  {
    const Vector3d a = V(frame.Axes[k]).normalized();
    const double o = a.dot(V(frame.Origin));
    cell.Planes.emplace_back(a.x(), a.y(), a.z(), o + tMax[k]);
    cell.Planes.emplace_back(-a.x(), -a.y(), -a.z(), -(o + tMin[k]));
    cell.Boundary.insert(cell.Boundary.end(), 2, 1);
  }
  volume.Cells.push_back(std::move(cell));
  return volume;
}

CuttingVolume TransverseTubeCuttingVolume(
  const RigTubeAxis& axis, const ParameterRange& range, const TubeCutParameters& parameters)
{
  CuttingVolume volume;
  const double radius = LargestRadius(axis, parameters);
  std::vector<Section> sections;
  if (!ValidRange(range.U0, range.U1) || !(radius > 0.0) ||
    !SampleAxis(axis, range.U0, range.U1, parameters.Sections, parameters.EndMargin, sections))
  {
    return volume;
  }
  const double h = parameters.RectangleScale * radius;
  const std::vector<Vector2d> rectangle = { { -h, -h }, { h, -h }, { h, h }, { -h, h } };
  volume = Extrude(sections, rectangle, { { { 0, 1, 2 } }, { { 0, 2, 3 } } }, { { 0, 1, 2, 3 } });
  return volume;
}

ExtrusionProfile::Frame InterpolateAxisFrame(const RigTubeAxis& axis, size_t segment, double f)
{
  const Vector3d p0 = V(axis.Points[segment]), p1 = V(axis.Points[segment + 1]);
  const Vector3d t0 = V(axis.Tangents[segment]).normalized(),
                 t1 = V(axis.Tangents[segment + 1]).normalized();
  ExtrusionProfile::Frame out;
  out.Point = (1 - f) * p0 + f * p1;
  out.Tangent = (1 - f) * t0 + f * t1;
  if (out.Tangent.norm() < 1e-9) // opposite tangents: the chord instead
  {
    out.Tangent = p1 - p0;
  }
  out.Tangent.normalize();
  const Vector3d& t = out.Tangent;
  // Each end's normal carried onto t by the smallest rotation taking its tangent to t.
  auto carried = [&t](const Vector3d& from, const Vec3& normal)
  {
    Vector3d n = Eigen::Quaterniond::FromTwoVectors(from, t) * V(normal);
    n -= n.dot(t) * t;
    return n.normalized();
  };
  const Vector3d n0 = carried(t0, axis.Normals[segment]);
  const Vector3d n1 = carried(t1, axis.Normals[segment + 1]);
  const double angle = std::atan2(t.dot(n0.cross(n1)), n0.dot(n1));
  out.Normal = std::cos(f * angle) * n0 + std::sin(f * angle) * t.cross(n0);
  out.Binormal = t.cross(out.Normal);
  return out;
}

CuttingVolume WedgeCuttingVolume(
  const RigTubeAxis& axis, const ParameterRange& range, const TubeCutParameters& parameters)
{
  CuttingVolume volume;
  const double radius = LargestRadius(axis, parameters);
  const double turn = range.V1 - range.V0;
  const bool full = turn >= 1.0 - 1e-12;
  std::vector<Section> sections;
  if (!ValidRange(range.U0, range.U1) || !ValidRange(range.V0, range.V1) ||
    !ValidRange(range.W0, range.W1) || !(radius > 0.0) || (full && range.W0 > 0.0) ||
    !SampleAxis(axis, range.U0, range.U1, parameters.Sections, parameters.EndMargin, sections))
  {
    return volume;
  }
  const double outer = range.W1 * radius * (range.W1 >= 1.0 ? parameters.OuterRadiusScale : 1.0);
  const double inner = range.W0 * radius;
  const double a0 = 2.0 * M_PI * range.V0, a1 = 2.0 * M_PI * range.V1;
  const int k = std::max(1, static_cast<int>(std::ceil(parameters.SegmentsPerTurn * turn)));
  auto at = [&](double r, int j)
  {
    const double a = a0 + (a1 - a0) * j / k;
    return Vector2d(r * std::cos(a), r * std::sin(a));
  };
  std::vector<Vector2d> polygon;
  std::vector<std::array<int, 3>> caps;
  std::vector<std::vector<int>> pieces;
  std::vector<unsigned char> edges; // EdgeKind per polygon edge, Side by default
  if (full)
  {
    pieces.emplace_back();
    for (int j = 0; j < k; ++j)
    {
      polygon.push_back(at(outer, j));
      pieces.back().push_back(j);
    }
    for (int j = 1; j + 1 < k; ++j)
    {
      caps.push_back({ { 0, j, j + 1 } });
    }
    edges.assign(
      polygon.size(), range.W1 < 1.0 ? ExtrusionProfile::OuterArc : ExtrusionProfile::Side);
  }
  else if (inner <= 0.0)
  {
    polygon.push_back(Vector2d::Zero());
    for (int j = 0; j <= k; ++j)
    {
      polygon.push_back(at(outer, j));
    }
    for (int j = 1; j <= k; ++j)
    {
      caps.push_back({ { 0, j, j + 1 } });
    }
    // Convex pieces: the sector split into sub-sectors of at most a quarter turn.
    const int chunks = std::max(1, static_cast<int>(std::ceil(4.0 * turn - 1e-9)));
    for (int q = 0; q < chunks; ++q)
    {
      const int j0 = static_cast<int>(std::lround(double(k) * q / chunks));
      const int j1 = static_cast<int>(std::lround(double(k) * (q + 1) / chunks));
      std::vector<int> piece = { 0 };
      for (int j = j0; j <= j1; ++j)
      {
        piece.push_back(1 + j);
      }
      pieces.push_back(piece);
    }
    edges.assign(polygon.size(), ExtrusionProfile::Side);
    edges[0] = edges[k + 1] = ExtrusionProfile::Radial; // centre to the arc and back
    for (int j = 1; j <= k && range.W1 < 1.0; ++j)
    {
      edges[j] = ExtrusionProfile::OuterArc;
    }
  }
  else
  {
    for (int j = 0; j <= k; ++j)
    {
      polygon.push_back(at(outer, j));
    }
    for (int j = k; j >= 0; --j)
    {
      polygon.push_back(at(inner, j));
    }
    const int m = 2 * (k + 1);
    for (int j = 0; j < k; ++j)
    {
      caps.push_back({ { j, j + 1, m - 2 - j } });
      caps.push_back({ { j, m - 2 - j, m - 1 - j } });
      pieces.push_back({ j, j + 1, m - 2 - j, m - 1 - j });
    }
    edges.assign(polygon.size(), ExtrusionProfile::Side);
    edges[k] = edges[m - 1] = ExtrusionProfile::Radial; // outer to inner at a1, back at a0
    for (int j = 0; j < k; ++j)
    {
      edges[k + 1 + j] = ExtrusionProfile::InnerArc;
      edges[j] = range.W1 < 1.0 ? ExtrusionProfile::OuterArc : ExtrusionProfile::Side;
    }
  }
  volume = Extrude(sections, polygon, caps, pieces, edges);
  return volume;
}

ConvexCell ConvexCellOfMesh(const TriangleMesh& mesh, double tolerance)
{
  ConvexCell cell;
  const double eps = tolerance * BoundingDiagonal(mesh.Points);
  std::vector<Eigen::Vector4d> planes;
  for (const auto& t : mesh.Triangles)
  {
    const Vector3d& a = mesh.Points[t[0]];
    Vector3d n = (mesh.Points[t[1]] - a).cross(mesh.Points[t[2]] - a);
    if (n.norm() == 0.0)
    {
      continue;
    }
    n.normalize();
    const Eigen::Vector4d plane(n.x(), n.y(), n.z(), n.dot(a));
    bool known = false;
    for (const auto& p : planes)
    {
      known = known || ((p.head<3>() - n).norm() < 1e-9 && std::abs(p.w() - plane.w()) <= eps);
    }
    if (known)
    {
      continue;
    }
    for (const Vector3d& p : mesh.Points)
    {
      if (n.dot(p) - plane.w() > eps)
      {
        return ConvexCell(); // a point outside a face's plane: not convex
      }
    }
    planes.push_back(plane);
  }
  if (planes.size() >= 4)
  {
    cell.Planes = planes;
    cell.Boundary.assign(planes.size(), 1);
  }
  return cell;
}

RigTubeAxis TubeAxisOfCylinder(const RigCylinderAxis& cylinder)
{
  RigTubeAxis axis;
  const Vector3d o = V(cylinder.Origin);
  const Vector3d d = V(cylinder.Direction).normalized();
  Vector3d helper = std::abs(d.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d n = (helper - helper.dot(d) * d).normalized();
  const Vector3d b = d.cross(n);
  for (int i = 0; i < 2; ++i)
  {
    const Vector3d p = o + (i * cylinder.Length) * d;
    axis.Points.push_back({ { p.x(), p.y(), p.z() } });
    axis.Tangents.push_back({ { d.x(), d.y(), d.z() } });
    axis.Normals.push_back({ { n.x(), n.y(), n.z() } });
    axis.Binormals.push_back({ { b.x(), b.y(), b.z() } });
    axis.Radii.push_back(cylinder.Radius);
  }
  return axis;
}

} // namespace cw
