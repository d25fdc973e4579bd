#include "cwRiggingMesh.h"

#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <unordered_map>

namespace cw
{
namespace
{

struct GridKey
{
  std::int64_t X, Y, Z;
  bool operator==(const GridKey& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
};

struct GridKeyHash
{
  size_t operator()(const GridKey& k) const
  {
    // 64-bit mix of the three cells (splitmix-style); collisions only cost time.
    std::uint64_t h = static_cast<std::uint64_t>(k.X) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.Y) + 0xBF58476D1CE4E5B9ull + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.Z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h ^ (h >> 31));
  }
};

GridKey KeyOf(const Eigen::Vector3d& p, double tolerance)
{
  GridKey k;
  if (tolerance > 0)
  {
    k.X = static_cast<std::int64_t>(std::floor(p.x() / tolerance));
    k.Y = static_cast<std::int64_t>(std::floor(p.y() / tolerance));
    k.Z = static_cast<std::int64_t>(std::floor(p.z() / tolerance));
  }
  else
  {
    // Identical coordinates: compare bit patterns (+0 and -0 are made equal first).
    double c[3] = { p.x() + 0.0, p.y() + 0.0, p.z() + 0.0 };
    std::memcpy(&k.X, &c[0], 8);
    std::memcpy(&k.Y, &c[1], 8);
    std::memcpy(&k.Z, &c[2], 8);
  }
  return k;
}

int Find(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

void Unite(std::vector<int>& parent, int a, int b)
{
  a = Find(parent, a);
  b = Find(parent, b);
  if (a != b)
  {
    // The smaller index becomes the root, so roots are deterministic.
    if (a < b)
    {
      parent[b] = a;
    }
    else
    {
      parent[a] = b;
    }
  }
}

double TriangleArea(const TriangleMesh& mesh, const std::array<int, 3>& t)
{
  const Eigen::Vector3d& a = mesh.Points[t[0]];
  return 0.5 * (mesh.Points[t[1]] - a).cross(mesh.Points[t[2]] - a).norm();
}

using HullKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using HullPoint = HullKernel::Point_3;

/// The hull in a form that depends on the hull alone. CGAL's quickhull orders its work by
/// vertex address (a std::map keyed by handles in ch_quickhull_3_scan), so the order of its
/// vertices and faces, the triangulation of facets with four or more exactly coplanar points
/// (common in CAD parts: cylinder caps, flat sides) and whether a point on a facet or an edge
/// becomes a vertex all followed the heap; the samples drawn from the hull, and the fits and
/// types built on them, did too. Here coplanar neighbours (exact predicates) are merged into
/// facets, each facet's boundary loses the vertices that lie on a segment of it, and is
/// fanned from its lexicographically smallest vertex; vertices are sorted lexicographically
/// and triangles sorted. A facet whose boundary is not one loop (not expected from a convex
/// hull) keeps its triangles.
TriangleMesh CanonicalHull(
  const std::vector<HullPoint>& points, const std::vector<std::array<int, 3>>& triangles)
{
  const int count = static_cast<int>(triangles.size());
  std::map<std::pair<int, int>, int> edgeTriangle; // directed edge -> its triangle
  for (int t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      edgeTriangle[{ triangles[t][k], triangles[t][(k + 1) % 3] }] = t;
    }
  }
  auto twin = [&](int a, int b)
  {
    const auto it = edgeTriangle.find({ b, a });
    return it == edgeTriangle.end() ? -1 : it->second;
  };
  std::vector<int> facet(count);
  std::iota(facet.begin(), facet.end(), 0);
  for (int t = 0; t < count; ++t)
  {
    const auto& tri = triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const int u = twin(tri[k], tri[(k + 1) % 3]);
      if (u < 0)
      {
        continue;
      }
      const auto& other = triangles[u];
      const int apex = other[0] + other[1] + other[2] - tri[k] - tri[(k + 1) % 3];
      if (CGAL::coplanar(points[tri[0]], points[tri[1]], points[tri[2]], points[apex]))
      {
        Unite(facet, t, u);
      }
    }
  }
  std::map<int, std::vector<int>> members; // facet root -> its triangles
  for (int t = 0; t < count; ++t)
  {
    members[Find(facet, t)].push_back(t);
  }
  auto less = [&points](int a, int b) { return points[a] < points[b]; };

  std::vector<std::array<int, 3>> fanned;
  for (const auto& entry : members)
  {
    const std::vector<int>& group = entry.second;
    const int root = entry.first;
    std::map<int, int> next; // boundary loop, in the triangles' (outward) orientation
    bool loop = true;
    size_t boundaryEdges = 0;
    for (int t : group)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        const int u = twin(a, b);
        if (u < 0 || Find(facet, u) != root)
        {
          ++boundaryEdges;
          loop = next.emplace(a, b).second && loop;
        }
      }
    }
    std::vector<int> ring;
    if (loop && !next.empty())
    {
      int v = next.begin()->first;
      do
      {
        ring.push_back(v);
        const auto it = next.find(v);
        v = it == next.end() ? -1 : it->second;
      } while (v >= 0 && v != ring.front() && ring.size() <= boundaryEdges);
      loop = v == ring.front() && ring.size() == boundaryEdges;
    }
    for (bool removed = loop; removed && ring.size() > 3;)
    {
      removed = false;
      for (size_t i = 0; i < ring.size() && ring.size() > 3; ++i)
      {
        const size_t n = ring.size();
        if (CGAL::collinear(
              points[ring[(i + n - 1) % n]], points[ring[i]], points[ring[(i + 1) % n]]))
        {
          ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
          removed = true;
        }
      }
    }
    if (!loop || ring.size() < 3)
    {
      for (int t : group)
      {
        fanned.push_back(triangles[t]);
      }
      continue;
    }
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end(), less), ring.end());
    for (size_t k = 1; k + 1 < ring.size(); ++k)
    {
      fanned.push_back({ { ring[0], ring[k], ring[k + 1] } });
    }
  }

  std::vector<int> used;
  for (const auto& t : fanned)
  {
    used.insert(used.end(), t.begin(), t.end());
  }
  std::sort(used.begin(), used.end(), less);
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::vector<int> renumber(points.size(), -1);
  TriangleMesh out;
  for (int v : used)
  {
    renumber[v] = static_cast<int>(out.Points.size());
    out.Points.emplace_back(points[v].x(), points[v].y(), points[v].z());
  }
  for (const auto& t : fanned)
  {
    std::array<int, 3> r{ { renumber[t[0]], renumber[t[1]], renumber[t[2]] } };
    std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    out.Triangles.push_back(r);
  }
  std::sort(out.Triangles.begin(), out.Triangles.end());
  return out;
}

} // namespace

double BoundingDiagonal(const std::vector<Eigen::Vector3d>& points)
{
  if (points.empty())
  {
    return 0.0;
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const auto& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

TriangleMesh MergeCoincidentPoints(const TriangleMesh& mesh, double tolerance)
{
  std::unordered_map<GridKey, int, GridKeyHash> cells;
  cells.reserve(mesh.Points.size());
  std::vector<int> merged(mesh.Points.size(), -1);
  std::vector<int> used(mesh.Points.size(), 0);
  for (const auto& t : mesh.Triangles)
  {
    for (int v : t)
    {
      used[v] = 1;
    }
  }
  TriangleMesh out;
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    auto it = cells.emplace(KeyOf(mesh.Points[i], tolerance), static_cast<int>(out.Points.size()));
    if (it.second)
    {
      out.Points.push_back(mesh.Points[i]);
    }
    merged[i] = it.first->second;
  }
  out.Triangles.reserve(mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    const std::array<int, 3> m{ { merged[t[0]], merged[t[1]], merged[t[2]] } };
    if (m[0] != m[1] && m[1] != m[2] && m[0] != m[2])
    {
      out.Triangles.push_back(m);
    }
  }
  return out;
}

std::vector<int> LabelComponents(const TriangleMesh& mesh, int& count)
{
  std::vector<int> parent(mesh.Points.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(mesh.Points.size(), 0);
  for (const auto& t : mesh.Triangles)
  {
    Unite(parent, t[0], t[1]);
    Unite(parent, t[1], t[2]);
    used[t[0]] = used[t[1]] = used[t[2]] = 1;
  }
  std::vector<int> label(mesh.Points.size(), -1);
  std::vector<int> rootLabel(mesh.Points.size(), -1);
  count = 0;
  for (size_t i = 0; i < mesh.Points.size(); ++i)
  {
    if (!used[i])
    {
      continue;
    }
    const int r = Find(parent, static_cast<int>(i));
    if (rootLabel[r] < 0)
    {
      rootLabel[r] = count++;
    }
    label[i] = rootLabel[r];
  }
  return label;
}

std::vector<double> PointAreas(const TriangleMesh& mesh)
{
  std::vector<double> area(mesh.Points.size(), 0.0);
  for (const auto& t : mesh.Triangles)
  {
    const double a = TriangleArea(mesh, t) / 3.0;
    area[t[0]] += a;
    area[t[1]] += a;
    area[t[2]] += a;
  }
  return area;
}

double SurfaceArea(const TriangleMesh& mesh)
{
  double area = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    area += TriangleArea(mesh, t);
  }
  return area;
}

double ClosedVolume(const TriangleMesh& mesh, double* capArea)
{
  if (capArea)
  {
    *capArea = 0.0;
  }
  const size_t n = mesh.Points.size();
  if (mesh.Triangles.empty())
  {
    return 0.0;
  }
  // Half-edges a->b grouped by a (CSR), to find edges used once: the boundary.
  std::vector<int> offset(n + 1, 0);
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++offset[t[k] + 1];
    }
  }
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  std::vector<int> target(offset[n]);
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      target[fill[t[k]]++] = t[(k + 1) % 3];
    }
  }
  auto countIn = [&](int from, int to)
  {
    int c = 0;
    for (int e = offset[from]; e < offset[from + 1]; ++e)
    {
      c += target[e] == to ? 1 : 0;
    }
    return c;
  };
  std::vector<std::pair<int, int>> boundary;
  for (size_t a = 0; a < n; ++a)
  {
    for (int e = offset[a]; e < offset[a + 1]; ++e)
    {
      const int b = target[e];
      if (countIn(static_cast<int>(a), b) + countIn(b, static_cast<int>(a)) == 1)
      {
        boundary.emplace_back(static_cast<int>(a), b);
      }
    }
  }

  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.Points)
  {
    ref += p;
  }
  ref /= static_cast<double>(std::max<size_t>(n, 1));
  auto tet = [&ref](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
  { return (a - ref).dot((b - ref).cross(c - ref)) / 6.0; };

  double volume = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    volume += tet(mesh.Points[t[0]], mesh.Points[t[1]], mesh.Points[t[2]]);
  }
  if (!boundary.empty())
  {
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (const auto& e : boundary)
    {
      Unite(parent, e.first, e.second);
    }
    std::unordered_map<int, std::pair<Eigen::Vector3d, int>> centroid;
    for (const auto& e : boundary)
    {
      auto& c =
        centroid.try_emplace(Find(parent, e.first), Eigen::Vector3d::Zero(), 0).first->second;
      c.first += mesh.Points[e.first];
      ++c.second;
    }
    for (const auto& e : boundary)
    {
      const auto& c = centroid[Find(parent, e.first)];
      const Eigen::Vector3d center = c.first / c.second;
      const Eigen::Vector3d& a = mesh.Points[e.first];
      const Eigen::Vector3d& b = mesh.Points[e.second];
      volume += tet(b, a, center);
      if (capArea)
      {
        *capArea += 0.5 * (a - center).cross(b - center).norm();
      }
    }
  }
  return std::abs(volume);
}

SurfaceSamples SampleSurface(const TriangleMesh& mesh, int count, std::uint32_t seed)
{
  SurfaceSamples out;
  std::vector<double> cumulative(mesh.Triangles.size());
  double total = 0.0;
  for (size_t i = 0; i < mesh.Triangles.size(); ++i)
  {
    total += TriangleArea(mesh, mesh.Triangles[i]);
    cumulative[i] = total;
  }
  if (!(total > 0) || count <= 0)
  {
    return out;
  }
  std::mt19937 rng(seed);
  auto uniform = [&rng]() { return static_cast<double>(rng()) * (1.0 / 4294967296.0); };
  out.Points.reserve(count);
  out.Normals.reserve(count);
  for (int s = 0; s < count; ++s)
  {
    const double pick = uniform() * total;
    size_t i = static_cast<size_t>(
      std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    i = std::min(i, cumulative.size() - 1);
    const auto& t = mesh.Triangles[i];
    const Eigen::Vector3d& a = mesh.Points[t[0]];
    const Eigen::Vector3d& b = mesh.Points[t[1]];
    const Eigen::Vector3d& c = mesh.Points[t[2]];
    const double r1 = std::sqrt(uniform());
    const double r2 = uniform();
    out.Points.push_back((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c);
    Eigen::Vector3d normal = (b - a).cross(c - a);
    const double len = normal.norm();
    out.Normals.push_back(len > 0 ? Eigen::Vector3d(normal / len) : Eigen::Vector3d::UnitZ());
  }
  return out;
}

bool SurfaceMoments(const TriangleMesh& mesh, Eigen::Vector3d& mean, Eigen::Matrix3d& covariance)
{
  // For x uniform on triangle (a, b, c): E[x] = s / 3 and E[x x^T] = (s s^T + a a^T + b b^T
  // + c c^T) / 12 with s = a + b + c. Taken about the vertex mean for precision.
  Eigen::Vector3d ref = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.Points)
  {
    ref += p;
  }
  ref /= static_cast<double>(std::max<size_t>(mesh.Points.size(), 1));
  double total = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.Triangles)
  {
    const double area = TriangleArea(mesh, t);
    const Eigen::Vector3d a = mesh.Points[t[0]] - ref, b = mesh.Points[t[1]] - ref,
                          c = mesh.Points[t[2]] - ref;
    const Eigen::Vector3d sum = a + b + c;
    total += area;
    first += area * sum / 3.0;
    second += area / 12.0 *
      (sum * sum.transpose() + a * a.transpose() + b * b.transpose() + c * c.transpose());
  }
  if (!(total > 0))
  {
    return false;
  }
  const Eigen::Vector3d m = first / total;
  covariance = second / total - m * m.transpose();
  mean = m + ref;
  return true;
}

TriangleMesh ConvexHull(const std::vector<Eigen::Vector3d>& points)
{
  TriangleMesh out;
  if (points.size() < 4)
  {
    return out;
  }
  // CGAL returns a lower-dimensional hull for flat input; a volume is what callers need.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
  {
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
  {
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(points.size()));
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0);
  if (!(ev(0) > 1e-16 * ev(2)) || !(ev(2) > 0))
  {
    return out;
  }

  using Point = HullPoint;
  using Mesh = CGAL::Surface_mesh<Point>;
  std::vector<Point> cgalPoints;
  cgalPoints.reserve(points.size());
  for (const auto& p : points)
  {
    cgalPoints.emplace_back(p.x(), p.y(), p.z());
  }
  Mesh hull;
  try
  {
    CGAL::convex_hull_3(cgalPoints.begin(), cgalPoints.end(), hull);
  }
  catch (const std::exception&)
  {
    return out;
  }
  if (hull.number_of_faces() < 4)
  {
    return out;
  }
  std::vector<int> index(hull.number_of_vertices() + hull.number_of_removed_vertices(), -1);
  std::vector<Point> vertices;
  for (auto v : hull.vertices())
  {
    index[v.idx()] = static_cast<int>(vertices.size());
    vertices.push_back(hull.point(v));
  }
  std::vector<std::array<int, 3>> triangles;
  for (auto f : hull.faces())
  {
    std::vector<int> poly;
    for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull))
    {
      poly.push_back(index[v.idx()]);
    }
    for (size_t k = 1; k + 1 < poly.size(); ++k)
    {
      triangles.push_back({ { poly[0], poly[k], poly[k + 1] } });
    }
  }
  return CanonicalHull(vertices, triangles);
}

} // namespace cw
