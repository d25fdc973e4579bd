// Test surfaces for part attachment: cylinders closed at one end, open at the other.
#ifndef cwJoinTestShapes_h
#define cwJoinTestShapes_h

#include "cwScissorGraph.h"

#include <cmath>

namespace cwtest
{

// A cylinder about z from z0 to z1, closed by a cap at z0 (capAtStart) or z1, open at the
// other end, outward-facing; phase turns its vertices about the axis.
inline cw::IndexedMesh Cylinder(
  double radius, double z0, double z1, int segments, int rings, bool capAtStart, double phase = 0.0)
{
  cw::IndexedMesh m;
  for (int r = 0; r <= rings; ++r)
  {
    const double z = z0 + (z1 - z0) * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double a = phase + 2 * 3.14159265358979323846 * s / segments;
      m.Points.push_back({ { radius * std::cos(a), radius * std::sin(a), z } });
    }
  }
  auto id = [&](int r, int s) { return r * segments + (s % segments); };
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      // Counter-clockwise seen from outside.
      m.Triangles.push_back({ { id(r, s), id(r, s + 1), id(r + 1, s + 1) } });
      m.Triangles.push_back({ { id(r, s), id(r + 1, s + 1), id(r + 1, s) } });
    }
  }
  const int centre = static_cast<int>(m.Points.size());
  m.Points.push_back({ { 0, 0, capAtStart ? z0 : z1 } });
  for (int s = 0; s < segments; ++s)
  {
    if (capAtStart)
    {
      m.Triangles.push_back({ { centre, id(0, s + 1), id(0, s) } });
    }
    else
    {
      m.Triangles.push_back({ { centre, id(rings, s), id(rings, s + 1) } });
    }
  }
  return m;
}

} // namespace cwtest

#endif
