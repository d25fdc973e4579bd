// Test surfaces for alignment: an asymmetric bumpy closed surface r(u) u (no rotational or
// mirror symmetry), tessellated two different ways (icosphere, latitude-longitude), plus
// cropping (random similarities and noise: cwAlignmentEvaluation.h).
#ifndef cwAlignmentTestShapes_h
#define cwAlignmentTestShapes_h

#include "cwAlignmentEvaluation.h"
#include "cwOptimalAlignment.h"
#include "cwSsdDescriptor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace cwtest
{

inline std::array<double, 3> BumpyPoint(double x, double y, double z)
{
  const double len = std::sqrt(x * x + y * y + z * z);
  x /= len;
  y /= len;
  z /= len;
  const double nx = 0.80, ny = 0.45, nz = 0.40; // direction of the "nose"
  const double d2 = (x - nx) * (x - nx) + (y - ny) * (y - ny) + (z - nz) * (z - nz);
  const double r = 1.0 + 0.25 * std::sin(3 * x + 1) * std::cos(2 * y - 0.5) + 0.2 * x * y * z +
    0.45 * std::exp(-d2 / 0.08);
  return { { 1.4 * r * x, 1.0 * r * y, 0.75 * r * z } };
}

/// The bumpy surface on a subdivided icosahedron (20 * 4^level triangles, outward).
inline cw::SurfaceMesh BumpyIcosphere(int level)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<std::uint32_t, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 },
    { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 },
    { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 },
    { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (int k = 0; k < level; ++k)
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b)
    {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      v.push_back(
        { { 0.5 * (v[a][0] + v[b][0]), 0.5 * (v[a][1] + v[b][1]), 0.5 * (v[a][2] + v[b][2]) } });
      const auto id = static_cast<std::uint32_t>(v.size() - 1);
      mid[key] = id;
      return id;
    };
    std::vector<std::array<std::uint32_t, 3>> g;
    for (const auto& tri : f)
    {
      const auto a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                 c = midpoint(tri[2], tri[0]);
      g.push_back({ { tri[0], a, c } });
      g.push_back({ { tri[1], b, a } });
      g.push_back({ { tri[2], c, b } });
      g.push_back({ { a, b, c } });
    }
    f = std::move(g);
  }
  cw::SurfaceMesh m;
  for (const auto& p : v)
  {
    m.Points.push_back(BumpyPoint(p[0], p[1], p[2]));
  }
  m.Triangles = f;
  return m;
}

/// The same surface on a latitude-longitude grid (rings x segments, poles closed).
inline cw::SurfaceMesh BumpyUvSphere(int rings, int segments)
{
  const double pi = 3.14159265358979323846;
  cw::SurfaceMesh m;
  m.Points.push_back(BumpyPoint(0, 0, 1));
  for (int i = 1; i < rings; ++i)
  {
    const double th = pi * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double ph = 2 * pi * (j + 0.5 * (i % 2)) / segments;
      m.Points.push_back(
        BumpyPoint(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  m.Points.push_back(BumpyPoint(0, 0, -1));
  const auto south = static_cast<std::uint32_t>(m.Points.size() - 1);
  auto ring = [&](int i, int j)
  {
    return static_cast<std::uint32_t>(
      1 + (i - 1) * segments + ((j % segments) + segments) % segments);
  };
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { 0, ring(1, j), ring(1, j + 1) } });
    m.Triangles.push_back({ { south, ring(rings - 1, j + 1), ring(rings - 1, j) } });
  }
  for (int i = 1; i + 1 < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      m.Triangles.push_back({ { ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) } });
      m.Triangles.push_back({ { ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) } });
    }
  }
  return m;
}

inline cw::SurfaceMesh Transformed(const cw::SurfaceMesh& m, const cw::Similarity& s)
{
  return cw::TransformSurface(m, s.Matrix());
}

/// Without the triangles whose centroid lies beyond value along the axis.
inline cw::SurfaceMesh CroppedAbove(const cw::SurfaceMesh& m, int axis, double value)
{
  cw::SurfaceMesh out;
  out.Points = m.Points;
  for (const auto& t : m.Triangles)
  {
    const double c = (m.Points[t[0]][axis] + m.Points[t[1]][axis] + m.Points[t[2]][axis]) / 3.0;
    if (c <= value)
    {
      out.Triangles.push_back(t);
    }
  }
  return out;
}

inline double SignedVolume(const cw::SurfaceMesh& m)
{
  double v = 0.0;
  for (const auto& t : m.Triangles)
  {
    const auto& a = m.Points[t[0]];
    const auto& b = m.Points[t[1]];
    const auto& c = m.Points[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

} // namespace cwtest

#endif
