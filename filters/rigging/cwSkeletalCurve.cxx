#include "cwSkeletalCurve.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>

namespace cw
{
namespace
{

constexpr double Infinity = std::numeric_limits<double>::infinity();

/// Undirected weighted graph in compressed rows.
struct Graph
{
  std::vector<int> Offsets;
  std::vector<int> Targets;
  std::vector<double> Weights;
};

Graph BuildGraph(const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& extra)
{
  const size_t n = mesh.Points.size();
  Graph g;
  g.Offsets.assign(n + 1, 0);
  for (const auto& t : mesh.Triangles)
  {
    for (int v : t)
    {
      g.Offsets[v + 1] += 2;
    }
  }
  for (const auto& e : extra)
  {
    ++g.Offsets[e.first + 1];
    ++g.Offsets[e.second + 1];
  }
  std::partial_sum(g.Offsets.begin(), g.Offsets.end(), g.Offsets.begin());
  std::vector<int> fill(g.Offsets.begin(), g.Offsets.end() - 1);
  std::vector<int> targets(g.Offsets[n]);
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      targets[fill[a]++] = b;
      targets[fill[b]++] = a;
    }
  }
  for (const auto& e : extra)
  {
    targets[fill[e.first]++] = e.second;
    targets[fill[e.second]++] = e.first;
  }
  // Each interior edge was listed by both its triangles: keep one copy per row.
  g.Offsets[0] = 0;
  int write = 0;
  int start = 0;
  for (size_t v = 0; v < n; ++v)
  {
    const int end = fill[v];
    std::sort(targets.begin() + start, targets.begin() + end);
    int prev = -1;
    for (int e = start; e < end; ++e)
    {
      if (targets[e] != prev)
      {
        prev = targets[e];
        g.Targets.push_back(prev);
        g.Weights.push_back((mesh.Points[v] - mesh.Points[prev]).norm());
        ++write;
      }
    }
    start = g.Offsets[v + 1];
    g.Offsets[v + 1] = write;
  }
  return g;
}

std::vector<double> Dijkstra(const Graph& g, int source)
{
  const size_t n = g.Offsets.size() - 1;
  std::vector<double> dist(n, Infinity);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  dist[source] = 0.0;
  queue.emplace(0.0, source);
  while (!queue.empty())
  {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v])
    {
      continue;
    }
    for (int e = g.Offsets[v]; e < g.Offsets[v + 1]; ++e)
    {
      const double nd = d + g.Weights[e];
      const int w = g.Targets[e];
      if (nd < dist[w])
      {
        dist[w] = nd;
        queue.emplace(nd, w);
      }
    }
  }
  return dist;
}

/// Bridge edges joining all components along a minimum spanning tree of closest-point
/// distances. Distances between components are measured on a deterministic subsample of
/// each (at most ~2048 points in all, at least 4 per component), then each tree edge is
/// refined to the exact closest pair of vertices when the two components are small enough.
std::vector<std::pair<int, int>> BridgeComponents(
  const TriangleMesh& mesh, const std::vector<int>& label, int count)
{
  std::vector<std::pair<int, int>> bridges;
  if (count < 2)
  {
    return bridges;
  }
  std::vector<std::vector<int>> members(count);
  for (size_t v = 0; v < label.size(); ++v)
  {
    if (label[v] >= 0)
    {
      members[label[v]].push_back(static_cast<int>(v));
    }
  }
  const size_t perComponent = std::max<size_t>(4, 2048 / static_cast<size_t>(count));
  std::vector<std::vector<int>> sample(count);
  for (int c = 0; c < count; ++c)
  {
    const auto& m = members[c];
    const size_t stride = std::max<size_t>(1, m.size() / perComponent);
    for (size_t i = 0; i < m.size(); i += stride)
    {
      sample[c].push_back(m[i]);
    }
  }
  // Closest sampled pair between every two components.
  std::vector<double> dist(static_cast<size_t>(count) * count, Infinity);
  std::vector<std::pair<int, int>> pair(static_cast<size_t>(count) * count, { -1, -1 });
  for (int a = 0; a < count; ++a)
  {
    for (int b = a + 1; b < count; ++b)
    {
      double best = Infinity;
      std::pair<int, int> bp{ -1, -1 };
      for (int u : sample[a])
      {
        for (int w : sample[b])
        {
          const double d = (mesh.Points[u] - mesh.Points[w]).squaredNorm();
          if (d < best)
          {
            best = d;
            bp = { u, w };
          }
        }
      }
      dist[a * count + b] = dist[b * count + a] = best;
      pair[a * count + b] = bp;
      pair[b * count + a] = { bp.second, bp.first };
    }
  }
  // Prim's tree from the largest component.
  int root = 0;
  for (int c = 1; c < count; ++c)
  {
    if (members[c].size() > members[root].size())
    {
      root = c;
    }
  }
  std::vector<char> inTree(count, 0);
  std::vector<double> key(count, Infinity);
  std::vector<int> from(count, -1);
  key[root] = 0;
  for (int round = 0; round < count; ++round)
  {
    int next = -1;
    for (int c = 0; c < count; ++c)
    {
      if (!inTree[c] && (next < 0 || key[c] < key[next]))
      {
        next = c;
      }
    }
    inTree[next] = 1;
    if (from[next] >= 0)
    {
      std::pair<int, int> e = pair[from[next] * count + next];
      const auto& ma = members[from[next]];
      const auto& mb = members[next];
      if (ma.size() + mb.size() <= 200000)
      {
        // Two alternating nearest-point passes: a local refinement of the sampled pair.
        for (int pass = 0; pass < 2; ++pass)
        {
          double best = Infinity;
          for (int u : ma)
          {
            const double d = (mesh.Points[u] - mesh.Points[e.second]).squaredNorm();
            if (d < best)
            {
              best = d;
              e.first = u;
            }
          }
          best = Infinity;
          for (int w : mb)
          {
            const double d = (mesh.Points[e.first] - mesh.Points[w]).squaredNorm();
            if (d < best)
            {
              best = d;
              e.second = w;
            }
          }
        }
      }
      bridges.push_back(e);
    }
    for (int c = 0; c < count; ++c)
    {
      if (!inTree[c] && dist[next * count + c] < key[c])
      {
        key[c] = dist[next * count + c];
        from[c] = next;
      }
    }
  }
  return bridges;
}

int FindRoot(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Resamples a polyline to count points uniformly spaced by arc length (values too).
void Resample(std::vector<Eigen::Vector3d>& points, std::vector<double>& values, size_t count)
{
  const size_t n = points.size();
  if (n < 2 || count < 2)
  {
    return;
  }
  std::vector<double> s(n, 0.0);
  for (size_t i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + (points[i] - points[i - 1]).norm();
  }
  if (!(s.back() > 0))
  {
    return;
  }
  std::vector<Eigen::Vector3d> outPoints(count);
  std::vector<double> outValues(count);
  size_t seg = 0;
  for (size_t k = 0; k < count; ++k)
  {
    const double target = s.back() * static_cast<double>(k) / static_cast<double>(count - 1);
    while (seg + 2 < n && s[seg + 1] < target)
    {
      ++seg;
    }
    const double len = s[seg + 1] - s[seg];
    const double f = len > 0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
    outPoints[k] = (1 - f) * points[seg] + f * points[seg + 1];
    outValues[k] = (1 - f) * values[seg] + f * values[seg + 1];
  }
  points.swap(outPoints);
  values.swap(outValues);
}

/// Any unit vector perpendicular to t, chosen from the model axis least aligned with it.
Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& t)
{
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  if (std::abs(t.y()) < std::abs(t(0)) && std::abs(t.y()) <= std::abs(t.z()))
  {
    axis = Eigen::Vector3d::UnitY();
  }
  else if (std::abs(t.z()) < std::abs(t(0)) && std::abs(t.z()) < std::abs(t.y()))
  {
    axis = Eigen::Vector3d::UnitZ();
  }
  return (axis - axis.dot(t) * t).normalized();
}

/// Double-reflection transport (Wang et al. 2008) of normal r at (x0, t0) to (x1, t1).
Eigen::Vector3d Transport(const Eigen::Vector3d& x0, const Eigen::Vector3d& t0,
  const Eigen::Vector3d& r, const Eigen::Vector3d& x1, const Eigen::Vector3d& t1)
{
  Eigen::Vector3d rL = r, tL = t0;
  const Eigen::Vector3d v1 = x1 - x0;
  const double c1 = v1.squaredNorm();
  if (c1 > 0)
  {
    rL = r - (2.0 / c1) * v1.dot(r) * v1;
    tL = t0 - (2.0 / c1) * v1.dot(t0) * v1;
  }
  const Eigen::Vector3d v2 = t1 - tL;
  const double c2 = v2.squaredNorm();
  Eigen::Vector3d out = c2 > 1e-30 ? Eigen::Vector3d(rL - (2.0 / c2) * v2.dot(rL) * v2) : rL;
  out -= out.dot(t1) * t1;
  const double len = out.norm();
  return len > 1e-12 ? Eigen::Vector3d(out / len) : AnyPerpendicular(t1);
}

} // namespace

std::vector<double> GraphDistances(
  const TriangleMesh& mesh, const std::vector<std::pair<int, int>>& extraEdges, int source)
{
  if (source < 0 || static_cast<size_t>(source) >= mesh.Points.size())
  {
    return std::vector<double>(mesh.Points.size(), Infinity);
  }
  return Dijkstra(BuildGraph(mesh, extraEdges), source);
}

void ComputeCurveFrames(SkeletalCurve& curve, FrameMode mode, double curvatureThreshold)
{
  const auto& p = curve.Points;
  const int n = static_cast<int>(p.size());
  curve.Tangents.assign(n, Eigen::Vector3d::UnitZ());
  curve.Normals.assign(n, Eigen::Vector3d::UnitX());
  curve.Binormals.assign(n, Eigen::Vector3d::UnitY());
  if (n < 2)
  {
    return;
  }
  std::vector<double> s(n, 0.0);
  for (int i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + (p[i] - p[i - 1]).norm();
  }
  const double length = s.back();
  for (int i = 0; i < n; ++i)
  {
    const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
    Eigen::Vector3d t = p[b] - p[a];
    const double len = t.norm();
    curve.Tangents[i] = len > 0 ? Eigen::Vector3d(t / len)
                                : (i > 0 ? curve.Tangents[i - 1] : Eigen::Vector3d::UnitZ());
  }
  const auto& T = curve.Tangents;

  // Curvature vector dT/ds over a window, so centroid noise does not read as bending.
  const int w = std::max(1, n / 16);
  std::vector<Eigen::Vector3d> frenet(n, Eigen::Vector3d::Zero());
  std::vector<char> bent(n, 0);
  std::vector<double> curvature(n, 0.0);
  for (int i = 0; i < n; ++i)
  {
    const int a = std::max(0, i - w), b = std::min(n - 1, i + w);
    const double ds = s[b] - s[a];
    if (!(ds > 0))
    {
      continue;
    }
    Eigen::Vector3d k = (T[b] - T[a]) / ds;
    k -= k.dot(T[i]) * T[i];
    const double kappa = k.norm();
    if (kappa * length > curvatureThreshold && kappa > 0)
    {
      bent[i] = 1;
      frenet[i] = k / kappa;
      curvature[i] = kappa;
    }
  }
  int first = -1;
  for (int i = 0; i < n && first < 0; ++i)
  {
    if (bent[i])
    {
      first = i;
    }
  }
  auto& N = curve.Normals;
  if (first < 0)
  {
    // Straight everywhere: any perpendicular at the start, transported.
    N[0] = AnyPerpendicular(T[0]);
    first = 0;
  }
  else
  {
    N[first] = frenet[first];
  }
  for (int i = first - 1; i >= 0; --i)
  {
    N[i] = Transport(p[i + 1], T[i + 1], N[i + 1], p[i], T[i]);
  }
  if (mode == FrameMode::RotationMinimizing)
  {
    for (int i = 1; i < n; ++i)
    {
      N[i] = Transport(p[i - 1], T[i - 1], N[i - 1], p[i], T[i]);
    }
    // Turned about the tangent by the one angle that best aligns it with the Frenet normals
    // where the curve bends (their axial mean, weighted by curvature, then the side most of
    // them are on): transported from one vertex alone, centroid noise out of a planar curve's
    // plane turned an arc's frame by 13 degrees by its far end.
    std::complex<double> axial = 0.0;
    std::vector<double> angles(n, 0.0), weights(n, 0.0);
    for (int i = 0; i < n; ++i)
    {
      if (bent[i])
      {
        const Eigen::Vector3d b = T[i].cross(N[i]);
        angles[i] = std::atan2(frenet[i].dot(b), frenet[i].dot(N[i]));
        weights[i] = curvature[i];
        axial += weights[i] * std::polar(1.0, 2.0 * angles[i]);
      }
    }
    if (std::abs(axial) > 0.0)
    {
      double phi = 0.5 * std::arg(axial), side = 0.0;
      for (int i = 0; i < n; ++i)
      {
        side += weights[i] * std::cos(angles[i] - phi);
      }
      if (side < 0.0)
      {
        phi += M_PI;
      }
      for (int i = 0; i < n; ++i)
      {
        N[i] = std::cos(phi) * N[i] + std::sin(phi) * T[i].cross(N[i]);
      }
    }
  }
  else
  {
    for (int i = first + 1; i < n; ++i)
    {
      N[i] = bent[i] ? frenet[i] : Transport(p[i - 1], T[i - 1], N[i - 1], p[i], T[i]);
    }
  }
  for (int i = 0; i < n; ++i)
  {
    curve.Binormals[i] = T[i].cross(N[i]).normalized();
  }
}

SkeletalCurve ExtractSkeletalCurve(const TriangleMesh& input, const SkeletalCurveParameters& par)
{
  SkeletalCurve curve;
  TriangleMesh merged;
  if (par.MergePoints)
  {
    merged = MergeCoincidentPoints(
      input, std::max(0.0, par.MergeTolerance) * BoundingDiagonal(input.Points));
  }
  const TriangleMesh& mesh = par.MergePoints ? merged : input;
  const size_t n = mesh.Points.size();
  if (mesh.Triangles.empty())
  {
    return curve;
  }

  int count = 0;
  const std::vector<int> label = LabelComponents(mesh, count);
  curve.NumberOfComponents = count;
  const auto bridges = BridgeComponents(mesh, label, count);
  curve.NumberOfBridges = static_cast<int>(bridges.size());
  const Graph graph = BuildGraph(mesh, bridges);

  // Extremal point: farthest from an arbitrary vertex (the first one any triangle uses).
  const int start = mesh.Triangles[0][0];
  std::vector<double> d = Dijkstra(graph, start);
  int extremal = start;
  for (size_t v = 0; v < n; ++v)
  {
    if (d[v] < Infinity && d[v] > d[extremal])
    {
      extremal = static_cast<int>(v);
    }
  }
  d = Dijkstra(graph, extremal);
  curve.ExtremalPoint = mesh.Points[extremal];
  double extent = 0.0;
  for (size_t v = 0; v < n; ++v)
  {
    if (d[v] < Infinity && label[v] >= 0)
    {
      extent = std::max(extent, d[v]);
    }
  }
  curve.GeodesicExtent = extent;
  const std::vector<double> area = PointAreas(mesh);
  curve.SurfaceArea = std::accumulate(area.begin(), area.end(), 0.0);
  if (!(extent > 0) || !(curve.SurfaceArea > 0))
  {
    return curve;
  }

  int intervals = par.NumberOfIntervals;
  if (intervals <= 0)
  {
    const double radius = curve.SurfaceArea / (2.0 * M_PI * extent);
    const int lo = std::clamp(par.MinimumIntervals, 2, 4096);
    const int hi = std::clamp(par.MaximumIntervals, lo, 4096);
    intervals = std::clamp(static_cast<int>(std::lround(extent / radius)), lo, hi);
  }
  intervals = std::clamp(intervals, 2, 4096);
  curve.NumberOfIntervals = intervals;
  const double width = extent / intervals;
  std::vector<int> bin(n, -1);
  for (size_t v = 0; v < n; ++v)
  {
    if (d[v] < Infinity && label[v] >= 0)
    {
      bin[v] = std::min(intervals - 1, static_cast<int>(d[v] / width));
    }
  }

  // Clusters: points of one interval joined by mesh edges within the interval.
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      if (bin[a] >= 0 && bin[a] == bin[b])
      {
        const int ra = FindRoot(parent, a), rb = FindRoot(parent, b);
        if (ra != rb)
        {
          parent[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    }
  }
  std::vector<double> clusterArea(n, 0.0);
  std::vector<Eigen::Vector3d> clusterSum(n, Eigen::Vector3d::Zero());
  for (size_t v = 0; v < n; ++v)
  {
    if (bin[v] >= 0)
    {
      const int r = FindRoot(parent, static_cast<int>(v));
      clusterArea[r] += area[v];
      clusterSum[r] += area[v] * mesh.Points[v];
    }
  }
  std::vector<int> best(intervals, -1);
  for (size_t v = 0; v < n; ++v)
  {
    if (bin[v] >= 0 && parent[v] == static_cast<int>(v))
    {
      int& b = best[bin[v]];
      if (b < 0 || clusterArea[v] > clusterArea[b])
      {
        b = static_cast<int>(v);
      }
    }
  }
  std::vector<Eigen::Vector3d> centroid(intervals, Eigen::Vector3d::Zero());
  std::vector<double> maxRadius(intervals, 0.0);
  for (int k = 0; k < intervals; ++k)
  {
    if (best[k] >= 0 && clusterArea[best[k]] > 0)
    {
      centroid[k] = clusterSum[best[k]] / clusterArea[best[k]];
    }
  }
  double weightedSq = 0.0, weight = 0.0;
  for (size_t v = 0; v < n; ++v)
  {
    if (bin[v] >= 0 && best[bin[v]] == FindRoot(parent, static_cast<int>(v)))
    {
      const double r = (mesh.Points[v] - centroid[bin[v]]).norm();
      maxRadius[bin[v]] = std::max(maxRadius[bin[v]], r);
      weightedSq += area[v] * r * r;
      weight += area[v];
    }
  }
  curve.MeanRadius = weight > 0 ? std::sqrt(weightedSq / weight) : 0.0;

  // Near the extremal points the level sets are caps, not rings, and their centroids hook
  // towards the extremal vertex (on a flat cap it lies on the rim). Those intervals are
  // dropped and the curve is extended along its end tangents to the part's extremes instead.
  const double trim =
    std::min(std::clamp(par.EndTrim, 0.0, 100.0) * curve.MeanRadius, 0.25 * extent);
  auto keep = [&](int k, bool trimmed)
  {
    const double dk = (k + 0.5) * width;
    return best[k] >= 0 && clusterArea[best[k]] > 0 &&
      (!trimmed || (dk >= trim && dk <= extent - trim));
  };
  int kept = 0;
  for (int k = 0; k < intervals; ++k)
  {
    kept += keep(k, true) ? 1 : 0;
  }
  const bool trimmed = kept >= 2;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
  for (int k = 0; k < intervals; ++k)
  {
    if (keep(k, trimmed))
    {
      points.push_back(centroid[k]);
      radii.push_back(maxRadius[k]);
    }
  }
  if (points.size() < 2)
  {
    return curve;
  }
  const double f = std::clamp(par.SmoothingFactor, 1e-6, 1.0);
  const int passes = std::clamp(par.SmoothingIterations, 0, 1000);
  auto smooth = [f, passes](std::vector<Eigen::Vector3d>& pts)
  {
    for (int it = 0; it < passes; ++it)
    {
      std::vector<Eigen::Vector3d> next = pts;
      for (size_t i = 1; i + 1 < pts.size(); ++i)
      {
        next[i] = pts[i] + f * (0.5 * (pts[i - 1] + pts[i + 1]) - pts[i]);
      }
      pts.swap(next);
    }
  };
  smooth(points);
  if (trimmed && trim > 0)
  {
    // End tangents: the last chord turned on by half a chord's turning (the tangent at the
    // end point of a curve of constant curvature), so the straight extension does not bend
    // back against the curve.
    auto endTangent =
      [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d* c)
    {
      const Eigen::Vector3d last = (a - b).normalized();
      if (!c)
      {
        return last;
      }
      const Eigen::Vector3d previous = (b - *c).normalized();
      const Eigen::Vector3d t = last + 0.5 * (last - previous);
      return t.norm() > 0 ? Eigen::Vector3d(t.normalized()) : last;
    };
    const size_t m = points.size();
    const Eigen::Vector3d outStart = endTangent(points[0], points[1], m > 2 ? &points[2] : nullptr);
    const Eigen::Vector3d outEnd =
      endTangent(points[m - 1], points[m - 2], m > 2 ? &points[m - 3] : nullptr);
    double reachStart = 0.0, reachEnd = 0.0;
    for (size_t v = 0; v < n; ++v)
    {
      if (bin[v] < 0)
      {
        continue;
      }
      if (d[v] < trim)
      {
        reachStart = std::max(reachStart, (mesh.Points[v] - points[0]).dot(outStart));
      }
      else if (d[v] > extent - trim)
      {
        reachEnd = std::max(reachEnd, (mesh.Points[v] - points[m - 1]).dot(outEnd));
      }
    }
    // The end region lies within `trim` (geodesically, so also in space) of the extremal
    // point, which is itself about `trim` beyond the last kept centroid: a longer reach means
    // a poor end tangent, so it is capped, and the end point kept inside the part's bounds.
    Eigen::Vector3d lo = mesh.Points[0], hi = mesh.Points[0];
    for (const auto& p : mesh.Points)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    reachStart = std::min(reachStart, 1.5 * trim);
    reachEnd = std::min(reachEnd, 1.5 * trim);
    auto clampToBounds = [&lo, &hi](const Eigen::Vector3d& p) -> Eigen::Vector3d
    { return p.cwiseMax(lo).cwiseMin(hi); };
    if (reachStart > 0 && std::isfinite(reachStart))
    {
      points.insert(points.begin(), clampToBounds(points[0] + reachStart * outStart));
      radii.insert(radii.begin(), radii.front());
    }
    if (reachEnd > 0 && std::isfinite(reachEnd))
    {
      points.push_back(clampToBounds(points.back() + reachEnd * outEnd));
      radii.push_back(radii.back());
    }
  }
  Resample(points, radii, static_cast<size_t>(intervals));
  smooth(points);
  curve.Points = points;
  curve.Radii = radii;
  for (size_t i = 1; i < points.size(); ++i)
  {
    curve.Length += (points[i] - points[i - 1]).norm();
  }
  ComputeCurveFrames(curve, par.Frames, par.CurvatureThreshold);
  return curve;
}

} // namespace cw
