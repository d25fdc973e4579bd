#include "cwScissorGraph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace cw
{
namespace
{

using V3 = std::array<double, 3>;
constexpr double Pi = 3.14159265358979323846;

V3 Sub(const V3& a, const V3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 Cross(const V3& a, const V3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
V3 Normalized(const V3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return n > 0 ? V3{ { a[0] / n, a[1] / n, a[2] / n } } : V3{ { 0, 0, 0 } };
}

/// Merges points closer than tol (grid hashing, 27 neighbouring cells); exact when tol == 0.
std::vector<int> MergePoints(const std::vector<V3>& pts, double tol, std::vector<V3>& merged)
{
  std::vector<int> map(pts.size());
  merged.clear();
  if (tol <= 0)
  {
    struct Hash
    {
      size_t operator()(const V3& p) const
      {
        size_t h = 1469598103934665603ull;
        for (double c : p)
        {
          const double z = c == 0 ? 0.0 : c; // -0 == +0
          uint64_t bits;
          std::memcpy(&bits, &z, sizeof bits);
          h = (h ^ bits) * 1099511628211ull;
        }
        return h;
      }
    };
    std::unordered_map<V3, int, Hash> index;
    index.reserve(pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
    {
      auto it = index.emplace(pts[i], static_cast<int>(merged.size()));
      if (it.second)
      {
        merged.push_back(pts[i]);
      }
      map[i] = it.first->second;
    }
    return map;
  }
  // Cells of width 2 tol: the points within tol of p lie in at most 2 cells per axis, so 8
  // probes of a flat open-addressing table (cell -> first point, points chained by `next`).
  const double cell = 2 * tol;
  auto key = [&](const V3& p)
  {
    return std::array<int64_t, 3>{ { static_cast<int64_t>(std::floor(p[0] / cell)),
      static_cast<int64_t>(std::floor(p[1] / cell)),
      static_cast<int64_t>(std::floor(p[2] / cell)) } };
  };
  auto hash = [](const std::array<int64_t, 3>& k)
  {
    uint64_t h = static_cast<uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<uint64_t>(k[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h ^ (h >> 29);
  };
  size_t capacity = 16;
  while (capacity < 2 * pts.size())
  {
    capacity *= 2;
  }
  std::vector<std::array<int64_t, 3>> slotKey(capacity);
  std::vector<int> slotHead(capacity, -1);
  std::vector<int> next;
  next.reserve(pts.size());
  auto find = [&](const std::array<int64_t, 3>& k)
  {
    size_t i = hash(k) & (capacity - 1);
    while (slotHead[i] >= 0 && slotKey[i] != k)
    {
      i = (i + 1) & (capacity - 1);
    }
    return i;
  };
  const double tol2 = tol * tol;
  for (size_t i = 0; i < pts.size(); ++i)
  {
    const V3& p = pts[i];
    const std::array<int64_t, 3> lo = key({ { p[0] - tol, p[1] - tol, p[2] - tol } });
    const std::array<int64_t, 3> hi = key({ { p[0] + tol, p[1] + tol, p[2] + tol } });
    int found = -1;
    for (int64_t x = lo[0]; x <= hi[0] && found < 0; ++x)
    {
      for (int64_t y = lo[1]; y <= hi[1] && found < 0; ++y)
      {
        for (int64_t z = lo[2]; z <= hi[2] && found < 0; ++z)
        {
          for (int m = slotHead[find({ { x, y, z } })]; m >= 0; m = next[m])
          {
            const V3 d = Sub(merged[m], p);
            if (Dot(d, d) <= tol2)
            {
              found = m;
              break;
            }
          }
        }
      }
    }
    if (found < 0)
    {
      found = static_cast<int>(merged.size());
      merged.push_back(p);
      const std::array<int64_t, 3> k = key(p);
      const size_t slot = find(k);
      slotKey[slot] = k;
      next.push_back(slotHead[slot]);
      slotHead[slot] = found;
    }
    map[i] = found;
  }
  return map;
}

} // namespace

int ScissorGraph::FindEdge(int a, int b) const
{
  for (int k = this->AdjacencyStart[a]; k < this->AdjacencyStart[a + 1]; ++k)
  {
    if (this->AdjacentVertex[k] == b)
    {
      return this->AdjacentEdge[k];
    }
  }
  return -1;
}

ScissorGraph BuildScissorGraph(const IndexedMesh& mesh, double mergeTolerance)
{
  ScissorGraph g;
  const int np = static_cast<int>(mesh.Points.size());
  V3 lo{ { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() } };
  V3 hi{ { std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest() } };
  for (const V3& p : mesh.Points)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(p[c]))
      {
        throw std::invalid_argument("mesh: a point has a non-finite coordinate");
      }
      lo[c] = std::min(lo[c], p[c]);
      hi[c] = std::max(hi[c], p[c]);
    }
  }
  const double diagonal = np > 0 ? std::sqrt(Dot(Sub(hi, lo), Sub(hi, lo))) : 0.0;
  g.PointMap = MergePoints(mesh.Points, mergeTolerance * diagonal, g.Points);

  // Triangles on merged points, degenerate ones (repeated corners) dropped.
  g.InputTriangleMap.assign(mesh.Triangles.size(), -1);
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    std::array<int, 3> tri{};
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.Triangles[t][c];
      if (v < 0 || v >= np)
      {
        throw std::invalid_argument(
          "mesh: triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
      tri[c] = g.PointMap[v];
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
    {
      continue;
    }
    g.InputTriangleMap[t] = static_cast<int>(g.Triangles.size());
    g.Triangles.push_back(tri);
    g.TriangleOrigin.push_back(static_cast<int>(t));
  }

  const int nt = static_cast<int>(g.Triangles.size());
  const int nv = g.NumberOfPoints();

  // Edges: bucket the half-edges by their lower vertex (counting sort), then find each upper
  // vertex in its small bucket. Linear time, no hashing.
  std::vector<int> start(nv + 1, 0);
  for (const auto& t : g.Triangles)
  {
    for (int c = 0; c < 3; ++c)
    {
      ++start[std::min(t[c], t[(c + 1) % 3]) + 1];
    }
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<int> halfFace(start[nv]);
  for (int t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int a = g.Triangles[t][c], b = g.Triangles[t][(c + 1) % 3];
      halfFace[fill[std::min(a, b)]++] = t * 3 + c;
    }
  }
  g.TriangleEdges.assign(nt, { { -1, -1, -1 } });
  std::vector<int> faceCount;
  std::vector<int> bucketUpper, bucketEdge;
  for (int a = 0; a < nv; ++a)
  {
    bucketUpper.clear();
    bucketEdge.clear();
    for (int k = start[a]; k < start[a + 1]; ++k)
    {
      const int t = halfFace[k] / 3, c = halfFace[k] % 3;
      const int b = std::max(g.Triangles[t][c], g.Triangles[t][(c + 1) % 3]);
      int e = -1;
      for (size_t m = 0; m < bucketUpper.size(); ++m)
      {
        if (bucketUpper[m] == b)
        {
          e = bucketEdge[m];
          break;
        }
      }
      if (e < 0)
      {
        e = static_cast<int>(g.Edges.size());
        g.Edges.push_back({ { a, b } });
        faceCount.push_back(0);
        bucketUpper.push_back(b);
        bucketEdge.push_back(e);
      }
      g.TriangleEdges[t][c] = e;
      ++faceCount[e];
    }
  }
  const int ne = g.NumberOfEdges();
  g.EdgeFaceStart.assign(ne + 1, 0);
  for (int e = 0; e < ne; ++e)
  {
    g.EdgeFaceStart[e + 1] = g.EdgeFaceStart[e] + faceCount[e];
  }
  g.EdgeFaces.resize(g.EdgeFaceStart[ne]);
  std::vector<int> efill(g.EdgeFaceStart.begin(), g.EdgeFaceStart.end() - 1);
  for (int t = 0; t < nt; ++t)
  {
    for (int c = 0; c < 3; ++c)
    {
      const int e = g.TriangleEdges[t][c];
      g.EdgeFaces[efill[e]++] = t;
    }
  }

  // Orientation, per connected component (across manifold edges): faces turned to agree with
  // their neighbours (web models mix windings), then the component flipped when it encloses a
  // negative volume, so that "concave" means a valley of that solid. One orientation for the
  // whole mesh from its total volume left inside-out components and stray faces with valleys
  // and ridges swapped.
  {
    auto forward = [&](int f, int a, int b)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (g.Triangles[f][c] == a && g.Triangles[f][(c + 1) % 3] == b)
        {
          return true;
        }
      }
      return false;
    };
    std::vector<signed char> flip(nt, -1); // -1: not reached yet
    std::vector<int> queue, component;
    for (int seed = 0; seed < nt; ++seed)
    {
      if (flip[seed] >= 0)
      {
        continue;
      }
      flip[seed] = 0;
      queue.assign(1, seed);
      component.clear();
      while (!queue.empty())
      {
        const int t = queue.back();
        queue.pop_back();
        component.push_back(t);
        for (int c = 0; c < 3; ++c)
        {
          const int e = g.TriangleEdges[t][c];
          if (g.EdgeFaceStart[e + 1] - g.EdgeFaceStart[e] != 2)
          {
            continue;
          }
          const int f = g.EdgeFaces[g.EdgeFaceStart[e]] == t ? g.EdgeFaces[g.EdgeFaceStart[e] + 1]
                                                             : g.EdgeFaces[g.EdgeFaceStart[e]];
          if (f == t || flip[f] >= 0)
          {
            continue; // reached; a conflict (a non-orientable surface) stays as it is
          }
          const int a = g.Edges[e][0], b = g.Edges[e][1];
          const bool same = forward(t, a, b) == forward(f, a, b);
          flip[f] = static_cast<signed char>(flip[t] ^ (same ? 1 : 0));
          queue.push_back(f);
        }
      }
      // Signed volume about the component's first vertex (translation-invariant when closed).
      const V3 o = g.Points[g.Triangles[component.front()][0]];
      double volume = 0;
      for (int t : component)
      {
        const auto& tri = g.Triangles[t];
        const double v =
          Dot(Sub(g.Points[tri[0]], o), Cross(Sub(g.Points[tri[1]], o), Sub(g.Points[tri[2]], o)));
        volume += flip[t] ? -v : v;
      }
      for (int t : component)
      {
        if ((flip[t] != 0) != (volume < 0))
        {
          std::swap(g.Triangles[t][1], g.Triangles[t][2]);
          // (v0 v1), (v1 v2), (v2 v0) become (v0 v2), (v2 v1), (v1 v0).
          std::swap(g.TriangleEdges[t][0], g.TriangleEdges[t][2]);
        }
      }
    }
  }
  g.FaceNormal.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    const auto& tri = g.Triangles[t];
    g.FaceNormal[t] = Normalized(
      Cross(Sub(g.Points[tri[1]], g.Points[tri[0]]), Sub(g.Points[tri[2]], g.Points[tri[0]])));
  }

  // Per-edge geometry.
  g.EdgeLength.resize(ne);
  g.Dihedral.assign(ne, Pi);
  g.EdgeNormal.resize(ne);
  double total = 0;
  g.Closed = ne > 0;
  for (int e = 0; e < ne; ++e)
  {
    const int a = g.Edges[e][0], b = g.Edges[e][1];
    const V3 d = Sub(g.Points[b], g.Points[a]);
    g.EdgeLength[e] = std::sqrt(Dot(d, d));
    total += g.EdgeLength[e];
    const int f0 = g.EdgeFaces[g.EdgeFaceStart[e]];
    V3 n1 = g.FaceNormal[f0];
    if (g.EdgeFaceStart[e + 1] - g.EdgeFaceStart[e] != 2)
    {
      g.EdgeNormal[e] = n1;
      g.Closed = false;
      continue;
    }
    const int f1 = g.EdgeFaces[g.EdgeFaceStart[e] + 1];
    V3 n2 = g.FaceNormal[f1];
    // Where the two faces run the edge the same way the orientation is inconsistent there:
    // compare against the flipped normal.
    auto forward = [&](int f)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (g.Triangles[f][c] == a && g.Triangles[f][(c + 1) % 3] == b)
        {
          return true;
        }
      }
      return false;
    };
    if (forward(f0) == forward(f1))
    {
      n2 = { { -n2[0], -n2[1], -n2[2] } };
      g.Closed = false;
    }
    const double phi = std::atan2(std::sqrt(Dot(Cross(n1, n2), Cross(n1, n2))), Dot(n1, n2));
    int opposite = g.Triangles[f1][0];
    for (int c = 0; c < 3; ++c)
    {
      if (g.Triangles[f1][c] != a && g.Triangles[f1][c] != b)
      {
        opposite = g.Triangles[f1][c];
      }
    }
    // The second face rising above the first one's plane makes a valley.
    const bool concave = Dot(Sub(g.Points[opposite], g.Points[a]), n1) > 0;
    g.Dihedral[e] = concave ? Pi - phi : Pi + phi;
    g.EdgeNormal[e] = Normalized({ { n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2] } });
  }
  g.MeanEdgeLength = ne > 0 ? total / ne : 0.0;

  // Vertex adjacency.
  g.AdjacencyStart.assign(nv + 1, 0);
  for (const auto& e : g.Edges)
  {
    ++g.AdjacencyStart[e[0] + 1];
    ++g.AdjacencyStart[e[1] + 1];
  }
  std::partial_sum(g.AdjacencyStart.begin(), g.AdjacencyStart.end(), g.AdjacencyStart.begin());
  g.AdjacentVertex.resize(2 * ne);
  g.AdjacentEdge.resize(2 * ne);
  std::vector<int> afill(g.AdjacencyStart.begin(), g.AdjacencyStart.end() - 1);
  for (int e = 0; e < ne; ++e)
  {
    const int a = g.Edges[e][0], b = g.Edges[e][1];
    g.AdjacentVertex[afill[a]] = b;
    g.AdjacentEdge[afill[a]++] = e;
    g.AdjacentVertex[afill[b]] = a;
    g.AdjacentEdge[afill[b]++] = e;
  }
  return g;
}

int LabelParts(
  const ScissorGraph& g, const std::vector<unsigned char>& cutEdge, std::vector<int>& labels)
{
  const int nt = static_cast<int>(g.Triangles.size());
  std::vector<int> component(nt, -1);
  std::vector<int> sizes;
  std::vector<int> stack;
  for (int seed = 0; seed < nt; ++seed)
  {
    if (component[seed] >= 0)
    {
      continue;
    }
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    component[seed] = id;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const int t = stack.back();
      stack.pop_back();
      ++sizes[id];
      for (int c = 0; c < 3; ++c)
      {
        const int e = g.TriangleEdges[t][c];
        if (!cutEdge.empty() && cutEdge[e])
        {
          continue;
        }
        for (int k = g.EdgeFaceStart[e]; k < g.EdgeFaceStart[e + 1]; ++k)
        {
          const int n = g.EdgeFaces[k];
          if (component[n] < 0)
          {
            component[n] = id;
            stack.push_back(n);
          }
        }
      }
    }
  }
  // Components are numbered in order of their lowest triangle; reorder by size.
  std::vector<int> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return sizes[x] > sizes[y]; });
  std::vector<int> rank(sizes.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    rank[order[i]] = static_cast<int>(i);
  }
  labels.resize(nt);
  for (int t = 0; t < nt; ++t)
  {
    labels[t] = rank[component[t]];
  }
  return static_cast<int>(sizes.size());
}

} // namespace cw
