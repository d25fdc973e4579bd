// Synthetic meshes and strokes for the intelligent-scissors tests and benchmark: surfaces of
// revolution with a known seam (two overlapping spheres meeting in a concave crease; a finger
// with a knuckle groove), and strokes made by projecting world curves into a view.
#ifndef cwScissorShapes_h
#define cwScissorShapes_h

#include "cwScissorGraph.h"
#include "cwStroke.h"
#include "cwStrokeView.h"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace cwtest
{

using V3 = std::array<double, 3>;
constexpr double Pi = 3.14159265358979323846;

/// A surface of revolution about the x axis: profile (x, rho) from pole to pole (rho 0 at
/// both ends), segments around. Outward triangles.
inline cw::IndexedMesh Revolve(const std::vector<std::pair<double, double>>& profile, int segments)
{
  cw::IndexedMesh m;
  const int rings = static_cast<int>(profile.size()) - 2;
  m.Points.push_back({ { profile.front().first, 0, 0 } });
  for (int i = 1; i <= rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * Pi * j / segments;
      m.Points.push_back(
        { { profile[i].first, profile[i].second * std::cos(a), profile[i].second * std::sin(a) } });
    }
  }
  const int south = static_cast<int>(m.Points.size());
  m.Points.push_back({ { profile.back().first, 0, 0 } });
  auto id = [&](int ring, int j) { return 1 + (ring - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { 0, id(1, j + 1), id(1, j) } });
    m.Triangles.push_back({ { south, id(rings, j), id(rings, j + 1) } });
  }
  for (int i = 1; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  return m;
}

/// Unit spheres centred at x = -c and x = +c (c < 1), the crease a circle of radius
/// sqrt(1 - c^2) in the plane x = 0; `steps` rings per sphere, the crease exactly a ring.
inline cw::IndexedMesh TwoSpheres(double c, int steps, int segments)
{
  const double crease = std::acos(-c); // polar angle of the crease from each sphere's pole
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= steps; ++i)
  {
    const double phi = crease * i / steps; // from the -x pole
    profile.emplace_back(-c - std::cos(phi), std::sin(phi));
  }
  for (int i = steps - 1; i >= 0; --i)
  {
    const double phi = crease * i / steps;
    profile.emplace_back(c + std::cos(phi), std::sin(phi));
  }
  return Revolve(profile, segments);
}

/// A finger along x from 0 to length: radius 1 with hemispherical tips and a knuckle groove
/// (depth as a fraction of the radius) at x = grooveAt.
inline cw::IndexedMesh Finger(
  double length, double grooveAt, double depth, int capSteps, int bodySteps, int segments)
{
  std::vector<std::pair<double, double>> profile;
  for (int i = 0; i <= capSteps; ++i)
  {
    const double phi = 0.5 * Pi * i / capSteps;
    profile.emplace_back(1 - std::cos(phi), std::sin(phi));
  }
  for (int i = 1; i < bodySteps; ++i)
  {
    const double x = 1 + (length - 2) * i / bodySteps;
    const double g = (x - grooveAt) / 0.35;
    profile.emplace_back(x, 1 - depth * std::exp(-g * g));
  }
  for (int i = capSteps; i >= 0; --i)
  {
    const double phi = 0.5 * Pi * i / capSteps;
    profile.emplace_back(length - 1 + std::cos(phi), std::sin(phi));
  }
  return Revolve(profile, segments);
}

/// Rotates every point by the matrix R (rows).
inline void Rotate(cw::IndexedMesh& m, const std::array<V3, 3>& R)
{
  for (auto& p : m.Points)
  {
    p = { { R[0][0] * p[0] + R[0][1] * p[1] + R[0][2] * p[2],
      R[1][0] * p[0] + R[1][1] * p[1] + R[1][2] * p[2],
      R[2][0] * p[0] + R[2][1] * p[1] + R[2][2] * p[2] } };
  }
}

/// Rotation by angle a (radians) about z, then by b about y.
inline std::array<V3, 3> RotationZY(double a, double b)
{
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  // Ry(b) * Rz(a)
  return { { { { cb * ca, -cb * sa, sb } }, { { sa, ca, 0 } }, { { -sb * ca, sb * sa, cb } } } };
}

/// Every triangle with its own three points (a triangle soup, as STL files hold).
inline cw::IndexedMesh Soup(const cw::IndexedMesh& m)
{
  cw::IndexedMesh s;
  for (const auto& t : m.Triangles)
  {
    const int base = static_cast<int>(s.Points.size());
    for (int c = 0; c < 3; ++c)
    {
      s.Points.push_back(m.Points[t[c]]);
    }
    s.Triangles.push_back({ { base, base + 1, base + 2 } });
  }
  return s;
}

/// A stroke template: a camera on +z looking at the origin.
inline cw::Stroke FrontView(int width, int height, double distance, double radius)
{
  cw::Stroke s;
  s.Camera.Position = { { 0, 0, distance } };
  s.Camera.FocalPoint = { { 0, 0, 0 } };
  s.Camera.ViewUp = { { 0, 1, 0 } };
  s.Camera.ViewAngle = 30;
  s.Width = width;
  s.Height = height;
  s.Radius = radius;
  return s;
}

/// The projection of world points into the stroke's view, offset sideways by `offset` pixels
/// and wobbling by `wobble` pixels (a sloppy hand).
inline std::vector<std::array<double, 2>> Project(
  const cw::Stroke& view, const std::vector<V3>& world, double offset, double wobble)
{
  cw::Stroke probe = view;
  probe.Points = { { { 0, 0 } } };
  const cw::StrokeView v(probe);
  std::vector<std::array<double, 2>> px;
  for (const V3& p : world)
  {
    const cw::ProjectedPoint q = v.Project(p);
    px.push_back({ { q.X, q.Y } });
  }
  std::vector<std::array<double, 2>> out;
  for (size_t i = 0; i < px.size(); ++i)
  {
    const auto& a = px[i > 0 ? i - 1 : i];
    const auto& b = px[i + 1 < px.size() ? i + 1 : i];
    double tx = b[0] - a[0], ty = b[1] - a[1];
    const double n = std::hypot(tx, ty);
    tx /= n;
    ty /= n;
    const double side = offset + wobble * std::sin(7.0 * i / px.size() * Pi);
    out.push_back({ { px[i][0] - ty * side, px[i][1] + tx * side } });
  }
  return out;
}

/// Distance of p from the circle of the given radius about the axis through the origin.
inline double DistanceToCircle(const V3& p, const V3& axis, double radius)
{
  const double h = p[0] * axis[0] + p[1] * axis[1] + p[2] * axis[2];
  const V3 q = { { p[0] - h * axis[0], p[1] - h * axis[1], p[2] - h * axis[2] } };
  return std::hypot(h, std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]) - radius);
}

} // namespace cwtest

#endif
