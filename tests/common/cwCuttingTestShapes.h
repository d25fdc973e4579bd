// Generated surfaces shared by the cutting and window-sketch tests.
#ifndef cwCuttingTestShapes_h
#define cwCuttingTestShapes_h

#include "cwRiggingMesh.h"

#include <Eigen/Core>

#include <cmath>

namespace cwtest
{

/// A UV sphere of radius r around the origin, outward: rings bands from pole to pole,
/// segments around.
inline cw::TriangleMesh UvSphere(double r, int rings, int segments)
{
  using Eigen::Vector3d;
  cw::TriangleMesh m;
  m.Points.push_back(Vector3d(0, 0, r));
  for (int i = 1; i < rings; ++i)
  {
    const double p = M_PI * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      m.Points.push_back(
        r * Vector3d(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p)));
    }
  }
  m.Points.push_back(Vector3d(0, 0, -r));
  const int bottom = static_cast<int>(m.Points.size()) - 1;
  auto id = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { 0, id(1, j), id(1, j + 1) } });
    m.Triangles.push_back({ { bottom, id(rings - 1, j + 1), id(rings - 1, j) } });
    for (int i = 1; i + 1 < rings; ++i)
    {
      m.Triangles.push_back({ { id(i, j), id(i + 1, j), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i, j + 1) } });
    }
  }
  return m;
}

} // namespace cwtest

#endif
