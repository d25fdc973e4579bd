// Comparing meshes in tests: the same triangles on the same points, whatever the order they
// were written in (the exact cut's output order is not the same from run to run).
#ifndef cwMeshCompare_h
#define cwMeshCompare_h

#include "cwRigModel.h" // cw::ToTriangleMesh

#include <gtest/gtest.h>

#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace cwtest
{

/// The triangles of a mesh as coordinate triples, each turned to start at its smallest corner
/// (orientation kept), sorted: what a mesh is, whatever the order its points and triangles were
/// written in (the exact cut's output order is not the same from run to run).
inline std::vector<std::array<Eigen::Vector3d, 3>> Canonical(const cw::TriangleMesh& m)
{
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (const auto& t : m.Triangles)
  {
    std::array<Eigen::Vector3d, 3> c = { m.Points[size_t(t[0])], m.Points[size_t(t[1])],
      m.Points[size_t(t[2])] };
    while (less(c[1], c[0]) || less(c[2], c[0]))
    {
      std::rotate(c.begin(), c.begin() + 1, c.end());
    }
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(),
    [&less](const auto& a, const auto& b)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (less(a[k], b[k]))
        {
          return true;
        }
        if (less(b[k], a[k]))
        {
          return false;
        }
      }
      return false;
    });
  return out;
}

/// Exact equality of two meshes: the same triangles on the same points (coordinates exactly
/// equal), in any order.
inline void ExpectSameMesh(vtkPolyData* a, vtkPolyData* b, const std::string& what)
{
  ASSERT_NE(a, nullptr) << what;
  ASSERT_NE(b, nullptr) << what;
  const cw::TriangleMesh ma = cw::ToTriangleMesh(a), mb = cw::ToTriangleMesh(b);
  ASSERT_EQ(ma.Points.size(), mb.Points.size()) << what;
  ASSERT_EQ(ma.Triangles.size(), mb.Triangles.size()) << what;
  const auto ca = Canonical(ma), cb = Canonical(mb);
  for (size_t k = 0; k < ca.size(); ++k)
  {
    for (int j = 0; j < 3; ++j)
    {
      ASSERT_EQ(ca[k][j], cb[k][j]) << what << ", triangle " << k << " corner " << j;
    }
  }
}

} // namespace cwtest

#endif
