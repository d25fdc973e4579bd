// A cw::SurfaceMesh made of axis-aligned boxes (12 triangles each), for the shape-search unit
// tests (test_held_out_retrieval, test_part_in_whole); cwSearchTestShapes.h writes the same
// boxes as OBJ files for the CLI's tests.
#ifndef cwBoxMesh_h
#define cwBoxMesh_h

#include "cwSsdDescriptor.h"

#include <array>
#include <cstdint>
#include <vector>

namespace cwtest
{

using BoxBounds = std::array<double, 6>; // x0 y0 z0 x1 y1 z1

inline cw::SurfaceMesh Boxes(const std::vector<BoxBounds>& boxes)
{
  cw::SurfaceMesh m;
  for (const auto& b : boxes)
  {
    const auto base = static_cast<std::uint32_t>(m.Points.size());
    for (int i = 0; i < 8; ++i)
    {
      m.Points.push_back({ { i & 1 ? b[3] : b[0], i & 2 ? b[4] : b[1], i & 4 ? b[5] : b[2] } });
    }
    const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
      { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (const auto& q : quads)
    {
      m.Triangles.push_back({ { base + q[0], base + q[1], base + q[2] } });
      m.Triangles.push_back({ { base + q[0], base + q[2], base + q[3] } });
    }
  }
  return m;
}

} // namespace cwtest

#endif
