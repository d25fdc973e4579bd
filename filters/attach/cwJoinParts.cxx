#include "cwJoinParts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace cw
{

namespace
{
double Distance2(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  const double x = p[0] - q[0], y = p[1] - q[1], z = p[2] - q[2];
  return x * x + y * y + z * z;
}

double Dot(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  return p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
}

// Half the sum of p_i x p_i+1 around the loop: the normal of a planar loop times its area,
// pointing the way the loop turns (right-hand rule).
std::array<double, 3> VectorArea(const IndexedMesh& m, const std::vector<int>& loop)
{
  std::array<double, 3> s{ { 0, 0, 0 } };
  const std::size_t n = loop.size();
  const auto& o = m.Points[loop[0]];
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& p = m.Points[loop[i]];
    const auto& q = m.Points[loop[(i + 1) % n]];
    const double px = p[0] - o[0], py = p[1] - o[1], pz = p[2] - o[2];
    const double qx = q[0] - o[0], qy = q[1] - o[1], qz = q[2] - o[2];
    s[0] += 0.5 * (py * qz - pz * qy);
    s[1] += 0.5 * (pz * qx - px * qz);
    s[2] += 0.5 * (px * qy - py * qx);
  }
  return s;
}

// The vertex 10% of the contour's length around it from position start.
int TenPercentAround(const IndexedMesh& m, const std::vector<int>& loop, std::size_t start)
{
  double length = 0.0;
  const std::size_t n = loop.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    length += std::sqrt(Distance2(m.Points[loop[i]], m.Points[loop[(i + 1) % n]]));
  }
  double walked = 0.0;
  std::size_t i = start;
  do
  {
    walked += std::sqrt(Distance2(m.Points[loop[i]], m.Points[loop[(i + 1) % n]]));
    i = (i + 1) % n;
  } while (walked < 0.1 * length && i != start);
  return loop[i];
}
} // namespace

std::vector<BoundaryLoop> BoundaryLoops(const IndexedMesh& mesh)
{
  // Directed edge counts: a boundary edge a->b has no b->a.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ t[k], t[(k + 1) % 3] }];
    }
  }
  std::map<int, int> next;
  for (const auto& [edge, count] : directed)
  {
    if (directed.find({ edge.second, edge.first }) == directed.end())
    {
      if (!next.emplace(edge.first, edge.second).second)
      {
        throw std::invalid_argument("boundary vertex " + std::to_string(edge.first) +
          " starts two boundary edges (the boundary is not a set of simple loops)");
      }
    }
  }
  std::vector<BoundaryLoop> loops;
  std::set<int> used;
  for (const auto& [start, unused] : next)
  {
    if (used.count(start))
    {
      continue;
    }
    BoundaryLoop loop;
    int v = start;
    while (!used.count(v))
    {
      used.insert(v);
      loop.push_back(v);
      const auto it = next.find(v);
      if (it == next.end())
      {
        throw std::invalid_argument("boundary edges do not close into a loop");
      }
      v = it->second;
    }
    if (v != start)
    {
      throw std::invalid_argument("boundary edges do not close into a simple loop");
    }
    if (loop.size() >= 3)
    {
      loops.push_back(std::move(loop));
    }
  }
  return loops;
}

JoinResult JoinParts(const IndexedMesh& a, const IndexedMesh& b, const JoinParameters& p)
{
  const std::vector<BoundaryLoop> la = BoundaryLoops(a);
  const std::vector<BoundaryLoop> lb = BoundaryLoops(b);
  if (la.empty() || lb.empty())
  {
    throw std::invalid_argument(std::string("part ") + (la.empty() ? "A" : "B") +
      " has no open boundary contour to join (cut a hole with the scissors first)");
  }
  if (p.LoopA >= static_cast<int>(la.size()) || p.LoopB >= static_cast<int>(lb.size()))
  {
    throw std::invalid_argument("boundary loop index out of range");
  }
  // The closest vertex pair over the chosen (or all) loop pairs.
  double best = std::numeric_limits<double>::infinity();
  int bestLoopA = 0, bestLoopB = 0;
  std::size_t i1 = 0, i2 = 0;
  for (int x = 0; x < static_cast<int>(la.size()); ++x)
  {
    if (p.LoopA >= 0 && x != p.LoopA)
    {
      continue;
    }
    for (int y = 0; y < static_cast<int>(lb.size()); ++y)
    {
      if (p.LoopB >= 0 && y != p.LoopB)
      {
        continue;
      }
      for (std::size_t i = 0; i < la[x].size(); ++i)
      {
        for (std::size_t j = 0; j < lb[y].size(); ++j)
        {
          const double d = Distance2(a.Points[la[x][i]], b.Points[lb[y][j]]);
          if (d < best)
          {
            best = d;
            bestLoopA = x;
            bestLoopB = y;
            i1 = i;
            i2 = j;
          }
        }
      }
    }
  }
  const BoundaryLoop& c1 = la[bestLoopA];
  const BoundaryLoop& c2 = lb[bestLoopB];

  // Sequences starting at V1, V2; C2 walked against its faces' order, which for consistently
  // oriented parts facing each other runs the same way round as C1.
  std::vector<int> s1, s2;
  for (std::size_t k = 0; k < c1.size(); ++k)
  {
    s1.push_back(c1[(i1 + k) % c1.size()]);
  }
  std::vector<int> c2Reversed(c2.rbegin(), c2.rend());
  const std::size_t i2r = c2.size() - 1 - i2;
  for (std::size_t k = 0; k < c2.size(); ++k)
  {
    s2.push_back(c2Reversed[(i2r + k) % c2.size()]);
  }
  // Which way C2 runs against C1. The loops' vector areas (in their faces' order) decide:
  // parts facing each other consistently have loops that run opposite ways round. The paper's
  // local test (the chords from V1 and V2 to the vertices 10% around) decides only where the
  // loops are nearly perpendicular or degenerate: a contour that doubles back near V2 (a
  // wiggly scissors cut) fooled it into turning a consistent B inside out.
  const std::array<double, 3> area1 = VectorArea(a, c1), area2 = VectorArea(b, c2);
  const double norm1 = std::sqrt(Dot(area1, area1)), norm2 = std::sqrt(Dot(area2, area2));
  const double cosine = norm1 > 0 && norm2 > 0 ? Dot(area1, area2) / (norm1 * norm2) : 0.0;
  bool opposite; // C2 in its faces' order runs C1's way: B faces the other way
  if (std::abs(cosine) >= 0.3)
  {
    opposite = cosine > 0;
  }
  else
  {
    const auto& v1 = a.Points[s1[0]];
    const auto& v1p = a.Points[TenPercentAround(a, s1, 0)];
    const auto& v2 = b.Points[s2[0]];
    const auto& v2p = b.Points[TenPercentAround(b, s2, 0)];
    const double dot = (v1p[0] - v1[0]) * (v2p[0] - v2[0]) + (v1p[1] - v1[1]) * (v2p[1] - v2[1]) +
      (v1p[2] - v1[2]) * (v2p[2] - v2[2]);
    opposite = dot < 0;
  }
  JoinResult r;
  r.FlippedB = opposite;
  if (r.FlippedB)
  {
    // Walk C2 in its faces' order; for a consistent result B's faces are reversed with it.
    s2.clear();
    for (std::size_t k = 0; k < c2.size(); ++k)
    {
      s2.push_back(c2[(i2 + k) % c2.size()]);
    }
  }

  const int offset = static_cast<int>(a.Points.size());
  r.Mesh.Points = a.Points;
  r.Mesh.Points.insert(r.Mesh.Points.end(), b.Points.begin(), b.Points.end());
  r.Mesh.Triangles = a.Triangles;
  r.Origin.assign(a.Triangles.size(), 0);
  for (const auto& t : b.Triangles)
  {
    r.Mesh.Triangles.push_back(r.FlippedB
        ? std::array<int, 3>{ { t[0] + offset, t[2] + offset, t[1] + offset } }
        : std::array<int, 3>{ { t[0] + offset, t[1] + offset, t[2] + offset } });
    r.Origin.push_back(1);
  }
  for (int& v : s2)
  {
    v += offset;
  }
  r.V1 = s1[0];
  r.V2 = s2[0];

  // Greedy correspondence around both loops (indices past the end wrap to the start), kept
  // within a band of the fraction of each loop's length walked: the nearest-vertex rule alone
  // stalls on one vertex while it walks the whole other loop when the loops are offset or one
  // has a long edge, and the fillet then folds onto itself (every seam edge twice).
  const std::size_t n1 = s1.size(), n2 = s2.size();
  const auto& P = r.Mesh.Points;
  auto fractions = [&](const std::vector<int>& loop)
  {
    std::vector<double> f(loop.size() + 1, 0.0);
    for (std::size_t k = 0; k < loop.size(); ++k)
    {
      f[k + 1] = f[k] + std::sqrt(Distance2(P[loop[k]], P[loop[(k + 1) % loop.size()]]));
    }
    for (double& x : f)
    {
      x = f.back() > 0 ? x / f.back() : 0.0;
    }
    return f;
  };
  const std::vector<double> f1 = fractions(s1), f2 = fractions(s2);
  constexpr double Band = 0.2;
  std::size_t i = 0, j = 0;
  while (i < n1 || j < n2)
  {
    const int a0 = s1[i % n1], a1 = s1[(i + 1) % n1];
    const int b0 = s2[j % n2], b1 = s2[(j + 1) % n2];
    bool advanceA = j >= n2 || (i < n1 && Distance2(P[a1], P[b0]) <= Distance2(P[a0], P[b1]));
    if (i < n1 && j < n2)
    {
      const bool aTooFar = f1[i + 1] > f2[j] + Band, bTooFar = f2[j + 1] > f1[i] + Band;
      if (aTooFar != bTooFar)
      {
        advanceA = bTooFar;
      }
    }
    if (advanceA)
    {
      // A's boundary edge a0 -> a1 is used reversed by the fillet.
      r.Mesh.Triangles.push_back({ { a1, a0, b0 } });
      ++i;
    }
    else
    {
      // s2 runs against B's boundary edges (after any flip): b0 -> b1 here.
      r.Mesh.Triangles.push_back({ { b0, b1, a0 } });
      ++j;
    }
    r.Origin.push_back(2);
    ++r.FilletTriangles;
  }

  // Blending near the seam.
  if (p.SmoothingDistance > 0 && p.SmoothingIterations > 0 && p.SmoothingWeight > 0)
  {
    std::vector<int> seam(s1.begin(), s1.end());
    seam.insert(seam.end(), s2.begin(), s2.end());
    const double d2 = p.SmoothingDistance * p.SmoothingDistance;
    std::vector<char> moving(P.size(), 0);
    for (std::size_t v = 0; v < P.size(); ++v)
    {
      for (const int s : seam)
      {
        if (Distance2(P[v], P[s]) <= d2)
        {
          moving[v] = 1;
          ++r.SmoothedVertices;
          break;
        }
      }
    }
    std::vector<std::set<int>> neighbours(P.size());
    for (const auto& t : r.Mesh.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (moving[t[k]])
        {
          neighbours[t[k]].insert(t[(k + 1) % 3]);
          neighbours[t[k]].insert(t[(k + 2) % 3]);
        }
      }
    }
    const double w = std::clamp(p.SmoothingWeight, 0.0, 1.0);
    for (int it = 0; it < p.SmoothingIterations; ++it)
    {
      std::vector<std::array<double, 3>> next = r.Mesh.Points;
      for (std::size_t v = 0; v < P.size(); ++v)
      {
        if (!moving[v] || neighbours[v].empty())
        {
          continue;
        }
        std::array<double, 3> mean{ { 0, 0, 0 } };
        for (const int u : neighbours[v])
        {
          for (int k = 0; k < 3; ++k)
          {
            mean[k] += r.Mesh.Points[u][k];
          }
        }
        for (int k = 0; k < 3; ++k)
        {
          next[v][k] = (1 - w) * r.Mesh.Points[v][k] + w * mean[k] / neighbours[v].size();
        }
      }
      r.Mesh.Points = std::move(next);
    }
  }
  return r;
}

} // namespace cw
