#include "cwStrokeFaces.h"

#include "cwStrokeView.h"

#include <algorithm>
#include <cmath>

namespace cw
{

namespace
{

double Cross2(const ProjectedPoint& a, const ProjectedPoint& b, double x, double y)
{
  return (b.X - a.X) * (y - a.Y) - (b.Y - a.Y) * (x - a.X);
}

bool Inside(
  const ProjectedPoint& a, const ProjectedPoint& b, const ProjectedPoint& c, double x, double y)
{
  const double d0 = Cross2(a, b, x, y), d1 = Cross2(b, c, x, y), d2 = Cross2(c, a, x, y);
  return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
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
      bool under = view.DistanceToCentreline(g.X, g.Y) < r ||
        view.DistanceToCentreline(a.X, a.Y) < r || view.DistanceToCentreline(b.X, b.Y) < r ||
        view.DistanceToCentreline(c.X, c.Y) < r;
      for (std::size_t k = 0; !under && k < stroke.Points.size(); ++k)
      {
        under = Inside(a, b, c, stroke.Points[k][0], stroke.Points[k][1]);
      }
      out[i][t] = under ? 1 : 0;
    }
  }
  return out;
}

} // namespace cw
