#include "cwStrokeFaces.h"

#include "cwStrokeView.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cw
{

namespace
{

using P2 = std::array<double, 2>;

double Cross2(const P2& a, const P2& b, const P2& c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

double PointSegment(const P2& p, const P2& a, const P2& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  const double t =
    l2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(a[0] + t * dx - p[0], a[1] + t * dy - p[1]);
}

bool Inside(const P2& p, const std::array<P2, 3>& t)
{
  const double d0 = Cross2(t[0], t[1], p), d1 = Cross2(t[1], t[2], p), d2 = Cross2(t[2], t[0], p);
  return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
}

bool SegmentsCross(const P2& a, const P2& b, const P2& c, const P2& d)
{
  const double d1 = Cross2(c, d, a), d2 = Cross2(c, d, b), d3 = Cross2(a, b, c),
               d4 = Cross2(a, b, d);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

/// Distance in the plane between the segment a-b and the (filled) triangle t; 0 where they meet.
double SegmentTriangle(const P2& a, const P2& b, const std::array<P2, 3>& t)
{
  if (Inside(a, t) || Inside(b, t))
  {
    return 0.0;
  }
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
  {
    const P2& e0 = t[std::size_t(k)];
    const P2& e1 = t[std::size_t((k + 1) % 3)];
    if (SegmentsCross(a, b, e0, e1))
    {
      return 0.0;
    }
    d = std::min({ d, PointSegment(e0, a, b), PointSegment(a, e0, e1), PointSegment(b, e0, e1) });
  }
  return d;
}

} // namespace

std::vector<std::vector<std::uint8_t>> FacesUnderStroke(
  const std::vector<IndexedMesh>& meshes, const Stroke& stroke, double tolerance)
{
  const StrokeView view(stroke);
  // All meshes in one list of projected points and triangles: they hide each other.
  std::vector<ProjectedPoint> projected;
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::size_t> firstTriangle;
  double edges = 0;
  std::size_t edgeCount = 0;
  for (const IndexedMesh& m : meshes)
  {
    firstTriangle.push_back(triangles.size());
    const int base = static_cast<int>(projected.size());
    for (const auto& p : m.Points)
    {
      projected.push_back(view.Project(p));
    }
    for (const auto& t : m.Triangles)
    {
      triangles.push_back({ { base + t[0], base + t[1], base + t[2] } });
      for (int k = 0; k < 3; ++k)
      {
        const auto& a = m.Points[t[k]];
        const auto& b = m.Points[t[(k + 1) % 3]];
        edges += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
          (a[2] - b[2]) * (a[2] - b[2]));
        ++edgeCount;
      }
    }
  }
  if (tolerance < 0)
  {
    tolerance = edgeCount ? 0.5 * edges / double(edgeCount) : 0.0;
  }
  DepthBuffer depth(stroke.Width, stroke.Height);
  depth.Rasterize(projected, triangles);
  const double r = stroke.Radius;
  const auto& box = view.GetCorridorBounds();
  std::vector<std::vector<std::uint8_t>> out(meshes.size());
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    const IndexedMesh& m = meshes[i];
    out[i].assign(m.Triangles.size(), 0);
    for (std::size_t t = 0; t < m.Triangles.size(); ++t)
    {
      const auto& tri = triangles[firstTriangle[i] + t];
      const ProjectedPoint& a = projected[std::size_t(tri[0])];
      const ProjectedPoint& b = projected[std::size_t(tri[1])];
      const ProjectedPoint& c = projected[std::size_t(tri[2])];
      if (!a.Valid || !b.Valid || !c.Valid)
      {
        continue;
      }
      // The triangle's box misses the corridor's.
      if (std::max({ a.X, b.X, c.X }) < box[0] || std::min({ a.X, b.X, c.X }) > box[1] ||
        std::max({ a.Y, b.Y, c.Y }) < box[2] || std::min({ a.Y, b.Y, c.Y }) > box[3])
      {
        continue;
      }
      std::array<double, 3> centre{ { 0, 0, 0 } };
      for (int k = 0; k < 3; ++k)
      {
        for (int d = 0; d < 3; ++d)
        {
          centre[d] += m.Points[m.Triangles[t][k]][d] / 3.0;
        }
      }
      const ProjectedPoint g = view.Project(centre);
      if (!g.Valid || !depth.Visible(g, tolerance))
      {
        continue;
      }
      // The filled triangle within r of the centreline (exact, segment by segment).
      const std::array<P2, 3> tri2{ { { { a.X, a.Y } }, { { b.X, b.Y } }, { { c.X, c.Y } } } };
      bool under = false;
      const auto& line = stroke.Points;
      for (std::size_t k = 0; !under && k < line.size(); ++k)
      {
        under = SegmentTriangle(line[k], line[k + 1 < line.size() ? k + 1 : k], tri2) < r;
      }
      out[i][t] = under ? 1 : 0;
    }
  }
  return out;
}

} // namespace cw
