#include "cwIntelligentScissors.h"

#include "cwResourceLimits.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace cw
{
namespace
{

using V3 = std::array<double, 3>;
constexpr double Pi = 3.14159265358979323846;
constexpr double Inf = std::numeric_limits<double>::infinity();

double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// x^p, skipping pow for the default exponent 1 and for 0.
double Power(double x, double p)
{
  return p == 1.0 ? x : (p == 0.0 ? 1.0 : std::pow(x, p));
}

/// Dijkstra / A* state with lazy reset (an epoch stamp per vertex), reused across searches.
/// The heap is ordered by key = cost so far + a potential (0 for plain Dijkstra).
class Search
{
public:
  explicit Search(size_t n)
    : Dist(n)
    , Key(n)
    , Pred(n)
    , Stamp(n, 0)
  {
  }
  void Start()
  {
    if (++this->Epoch == 0)
    {
      std::fill(this->Stamp.begin(), this->Stamp.end(), 0u);
      this->Epoch = 1;
    }
    this->Heap.clear();
  }
  double D(int v) const { return this->Stamp[v] == this->Epoch ? this->Dist[v] : Inf; }
  int P(int v) const { return this->Stamp[v] == this->Epoch ? this->Pred[v] : -1; }
  void Relax(int v, double d, int pred, double potential = 0.0)
  {
    if (this->Stamp[v] != this->Epoch || d < this->Dist[v])
    {
      this->Stamp[v] = this->Epoch;
      this->Dist[v] = d;
      this->Key[v] = d + potential;
      this->Pred[v] = pred;
      this->Heap.emplace_back(this->Key[v], v);
      std::push_heap(this->Heap.begin(), this->Heap.end(), std::greater<>());
    }
  }
  /// Next settled vertex and its key, or false when the heap is exhausted.
  bool Pop(double& key, int& v)
  {
    while (!this->Heap.empty())
    {
      std::pop_heap(this->Heap.begin(), this->Heap.end(), std::greater<>());
      const auto top = this->Heap.back();
      this->Heap.pop_back();
      if (top.first <= this->Key[top.second])
      {
        key = top.first;
        v = top.second;
        return true;
      }
    }
    return false;
  }

private:
  std::vector<double> Dist, Key;
  std::vector<int> Pred;
  std::vector<uint32_t> Stamp;
  uint32_t Epoch = 0;
  std::vector<std::pair<double, int>> Heap;
};

/// Least-cost paths from s that stay inside the stroke; fills cost[i] for targets[i].
void SearchInsideStroke(const ScissorGraph& g, const StrokeCosts& c, int s,
  const std::vector<int>& targetIndex, size_t targetCount, Search& search,
  std::vector<double>& cost)
{
  cost.assign(targetCount, Inf);
  search.Start();
  search.Relax(s, 0.0, -1);
  size_t found = 0;
  double d;
  int v;
  while (found < targetCount && search.Pop(d, v))
  {
    if (targetIndex[v] >= 0 && v != s)
    {
      cost[targetIndex[v]] = d;
      ++found;
    }
    for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
    {
      const int w = g.AdjacentVertex[k];
      if (c.InStroke[w])
      {
        search.Relax(w, d + c.EdgeCost[g.AdjacentEdge[k]], v);
      }
    }
  }
}

/// Least costs from every vertex to the nearest target along return paths (the graph of
/// SearchOutsideStroke): one multi-source Dijkstra from the targets. It is the exact
/// distance to the target set, so a consistent A* potential for the per-source searches.
std::vector<double> DistanceToTargets(
  const ScissorGraph& g, const StrokeCosts& c, const std::vector<int>& targets, Search& search)
{
  search.Start();
  for (int t : targets)
  {
    search.Relax(t, 0.0, -1);
  }
  std::vector<double> h(g.NumberOfPoints(), Inf);
  double d;
  int v;
  while (search.Pop(d, v))
  {
    h[v] = d;
    for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
    {
      const int w = g.AdjacentVertex[k];
      if (!c.InStroke[w])
      {
        search.Relax(w, d + c.EdgeCost[g.AdjacentEdge[k]], v);
      }
    }
  }
  return h;
}

/// Least-cost return paths from s outside the stroke: s steps straight out of the stroke, a
/// target is entered from outside it. A* with the potential h (DistanceToTargets), so the
/// search runs along the cheap return paths instead of flooding the mesh. onTarget(t, d) is
/// called as targets settle (d exact); the search stops when stop(key) says so, key being a
/// lower bound of the cost of any target still to come.
template <class OnTarget, class Stop>
void SearchOutsideStroke(const ScissorGraph& g, const StrokeCosts& c, int s,
  const std::vector<int>& targetIndex, const std::vector<double>& h, Search& search,
  OnTarget onTarget, Stop stop)
{
  search.Start();
  search.Relax(s, 0.0, -1);
  double key;
  int v;
  while (search.Pop(key, v))
  {
    if (stop(key))
    {
      return;
    }
    const double d = search.D(v);
    if (v != s && targetIndex[v] >= 0)
    {
      if (!onTarget(v, d))
      {
        return;
      }
      continue; // a target ends a return path
    }
    for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
    {
      const int w = g.AdjacentVertex[k];
      if (w == s || (c.InStroke[w] && (v == s || targetIndex[w] < 0)) || !std::isfinite(h[w]))
      {
        continue;
      }
      search.Relax(w, d + c.EdgeCost[g.AdjacentEdge[k]], v, h[w]);
    }
  }
}

std::vector<int> PathTo(const Search& search, int v)
{
  std::vector<int> path;
  for (; v >= 0; v = search.P(v))
  {
    path.push_back(v);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Removes repeated consecutive vertices and back-and-forth spikes (a b a -> a) of a loop.
std::vector<int> CleanLoop(const std::vector<int>& loop)
{
  std::vector<int> out;
  for (int v : loop)
  {
    if (!out.empty() && out.back() == v)
    {
      continue;
    }
    if (out.size() >= 2 && out[out.size() - 2] == v)
    {
      out.pop_back();
      continue;
    }
    out.push_back(v);
  }
  while (out.size() >= 2 && out.front() == out.back())
  {
    out.pop_back();
  }
  while (out.size() >= 3 && out[1] == out.back())
  {
    out.erase(out.begin());
    out.pop_back();
  }
  return out;
}

struct Candidate
{
  double Total = Inf;
  int Source = -1, Target = -1;
  bool operator<(const Candidate& o) const
  {
    if (this->Total != o.Total)
    {
      return this->Total < o.Total;
    }
    return this->Source != o.Source ? this->Source < o.Source : this->Target < o.Target;
  }
};

} // namespace

StrokeCosts ComputeStrokeCosts(
  const ScissorGraph& g, const StrokeView& view, const ScissorParameters& p)
{
  const Stroke& stroke = view.GetStroke();
  const int nv = g.NumberOfPoints();
  StrokeCosts c;
  c.Projected.resize(nv);
  for (int v = 0; v < nv; ++v)
  {
    c.Projected[v] = view.Project(g.Points[v]);
  }
  DepthBuffer depth(stroke.Width, stroke.Height);
  depth.Rasterize(c.Projected, g.Triangles, g.Closed);
  const double tolerance = p.DepthTolerance * g.MeanEdgeLength;
  const auto& box = view.GetCorridorBounds();
  const double r = stroke.Radius;
  const auto& first = stroke.Points.front();
  const auto& last = stroke.Points.back();
  c.Visible.assign(nv, 0);
  c.Distance.assign(nv, Inf);
  c.InStroke.assign(nv, 0);
  for (int v = 0; v < nv; ++v)
  {
    const ProjectedPoint& q = c.Projected[v];
    if (!q.Valid)
    {
      continue;
    }
    c.Visible[v] = depth.Visible(q, tolerance, v, g.Triangles);
    if (q.X >= box[0] && q.X <= box[1] && q.Y >= box[2] && q.Y <= box[3])
    {
      c.Distance[v] = view.DistanceToCentreline(q.X, q.Y);
    }
    c.InStroke[v] = c.Visible[v] && c.Distance[v] < r;
    if (c.Visible[v] && std::hypot(q.X - first[0], q.Y - first[1]) <= r)
    {
      c.FirstCap.push_back(v);
    }
    if (c.Visible[v] && std::hypot(q.X - last[0], q.Y - last[1]) <= r)
    {
      c.LastCap.push_back(v);
    }
  }

  const int ne = g.NumberOfEdges();
  c.EdgeCost.resize(ne);
  const double floor = p.MinimumFactor;
  for (int e = 0; e < ne; ++e)
  {
    const int a = g.Edges[e][0], b = g.Edges[e][1];
    const double cAng = std::max(floor, g.Dihedral[e] / (2 * Pi));
    const double d = std::max(c.Distance[a], c.Distance[b]);
    const double cDist = d >= r ? 1.0 : p.CentreFactor + (1.0 - p.CentreFactor) * d / r;
    const double cVis = c.Visible[a] && c.Visible[b] ? 1.0 : p.InvisibleFactor;
    const V3 mid = { { 0.5 * (g.Points[a][0] + g.Points[b][0]),
      0.5 * (g.Points[a][1] + g.Points[b][1]), 0.5 * (g.Points[a][2] + g.Points[b][2]) } };
    const double cDot = std::max(floor, 0.5 * (1.0 + Dot(view.ToEye(mid), g.EdgeNormal[e])));
    c.EdgeCost[e] = g.EdgeLength[e] * Power(cAng, p.Alpha) * Power(cDist, p.Beta) *
      Power(cVis, p.Gamma) * Power(cDot, p.Delta);
  }
  return c;
}

IntelligentScissors::IntelligentScissors(const IndexedMesh& mesh, const ScissorParameters& p)
  : Parameters(p)
  , Graph(BuildScissorGraph(mesh, p.MergeTolerance))
{
  if (this->Graph.Triangles.empty())
  {
    throw std::invalid_argument("mesh: no triangle with three distinct corners");
  }
  this->LaserCut.assign(this->Graph.NumberOfEdges(), 0);
}

void IntelligentScissors::Cut(const Stroke& stroke)
{
  const ScissorGraph& g = this->Graph;
  const StrokeView view(stroke);
  const StrokeCosts c = ComputeStrokeCosts(g, view, this->Parameters);
  if (c.FirstCap.empty() || c.LastCap.empty())
  {
    throw std::invalid_argument(std::string("stroke: no visible vertex lies within the radius (") +
      std::to_string(stroke.Radius) + " px) of the stroke's " +
      (c.FirstCap.empty() ? "first" : "last") +
      " point; start and end the stroke on the mesh, or widen it");
  }
  // The return path leaves its source and enters its target from outside the stroke, so only
  // cap vertices with a neighbour outside it can end the two halves; dropping the others is
  // exact and leaves a fraction of the cap.
  auto onRim = [&](const std::vector<int>& cap)
  {
    std::vector<int> rim;
    for (int v : cap)
    {
      for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
      {
        if (!c.InStroke[g.AdjacentVertex[k]])
        {
          rim.push_back(v);
          break;
        }
      }
    }
    return rim;
  };
  const std::vector<int> firstRim = onRim(c.FirstCap), lastRim = onRim(c.LastCap);
  // One search per vertex of the smaller cap (paths are symmetric).
  const bool swap = lastRim.size() < firstRim.size();
  const std::vector<int>& sources = swap ? lastRim : firstRim;
  const std::vector<int>& targets = swap ? firstRim : lastRim;
  if (sources.empty() || targets.empty())
  {
    throw std::invalid_argument("stroke: no closed contour can pass through the stroke: a cap "
                                "lies wholly inside it (is the stroke wider than the part?)");
  }
  std::vector<int> targetIndex(g.NumberOfPoints(), -1);
  for (size_t i = 0; i < targets.size(); ++i)
  {
    targetIndex[targets[i]] = static_cast<int>(i);
  }

  Search scratch(g.NumberOfPoints());
  const std::vector<double> h = DistanceToTargets(g, c, targets, scratch);

  // Phase 1 (parallel): the constrained half from every source, and a lower bound of each
  // source's best total (cheapest inside + cheapest way back to any target).
  std::vector<std::vector<double>> insideCosts(sources.size());
  std::vector<double> lowerBound(sources.size(), Inf);
  std::atomic<size_t> next(0);
  auto inner = [&]()
  {
    Search inside(g.NumberOfPoints());
    for (size_t i = next++; i < sources.size(); i = next++)
    {
      if (GlobalCancel().IsCancelled()) // checked between runs; thrown after the join
      {
        break;
      }
      const int s = sources[i];
      SearchInsideStroke(g, c, s, targetIndex, targets.size(), inside, insideCosts[i]);
      double out = Inf;
      for (int k = g.AdjacencyStart[s]; k < g.AdjacencyStart[s + 1]; ++k)
      {
        const int w = g.AdjacentVertex[k];
        if (!c.InStroke[w])
        {
          out = std::min(out, c.EdgeCost[g.AdjacentEdge[k]] + h[w]);
        }
      }
      lowerBound[i] = *std::min_element(insideCosts[i].begin(), insideCosts[i].end()) + out;
    }
  };
  size_t threads = this->Parameters.NumberOfThreads > 0
    ? static_cast<size_t>(this->Parameters.NumberOfThreads)
    : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, sources.size());
  auto runParallel = [&](const std::function<void()>& work)
  {
    next = 0;
    std::vector<std::thread> pool;
    for (size_t i = 1; i < threads; ++i)
    {
      pool.emplace_back(work);
    }
    work();
    for (auto& t : pool)
    {
      t.join();
    }
  };
  runParallel(inner);
  CheckCancelled("scissors");

  // Phase 2 (parallel): the return halves, most promising source first, so that the bound
  // prunes the rest early; a source whose lower bound exceeds the best total is skipped.
  std::vector<size_t> order(sources.size());
  for (size_t i = 0; i < order.size(); ++i)
  {
    order[i] = i;
  }
  std::stable_sort(
    order.begin(), order.end(), [&](size_t x, size_t y) { return lowerBound[x] < lowerBound[y]; });
  std::atomic<double> bestTotal(Inf);
  std::mutex mutex;
  Candidate best;
  auto worker = [&]()
  {
    Search outside(g.NumberOfPoints());
    Candidate local;
    for (size_t j = next++; j < order.size(); j = next++)
    {
      if (GlobalCancel().IsCancelled())
      {
        break;
      }
      const size_t i = order[j];
      const int s = sources[i];
      const std::vector<double>& insideCost = insideCosts[i];
      const double cheapest = *std::min_element(insideCost.begin(), insideCost.end());
      if (!std::isfinite(lowerBound[i]) || lowerBound[i] > bestTotal.load())
      {
        continue;
      }
      size_t remaining = 0;
      for (double x : insideCost)
      {
        remaining += std::isfinite(x) ? 1 : 0;
      }
      SearchOutsideStroke(
        g, c, s, targetIndex, h, outside,
        [&](int t, double d)
        {
          const double in = insideCost[targetIndex[t]];
          if (std::isfinite(in))
          {
            const Candidate k{ in + d, s, t };
            if (k < local)
            {
              local = k;
            }
            double seen = bestTotal.load();
            while (k.Total < seen && !bestTotal.compare_exchange_weak(seen, k.Total))
            {
            }
            --remaining;
          }
          return remaining > 0;
        },
        // Exact pruning: strictly greater, so every pair tying the optimum is still seen.
        [&](double key) { return key + cheapest > bestTotal.load(); });
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (local < best)
    {
      best = local;
    }
  };
  runParallel(worker);
  CheckCancelled("scissors");
  if (best.Source < 0)
  {
    throw std::invalid_argument(
      "stroke: no closed contour passes through the stroke (the caps are not connected "
      "inside the stroke, or not outside it); draw the stroke across the part");
  }

  // Recover the two halves of the winning pair.
  Search inside(g.NumberOfPoints()), outside(g.NumberOfPoints());
  std::vector<double> insideCost;
  SearchInsideStroke(g, c, best.Source, targetIndex, targets.size(), inside, insideCost);
  std::vector<int> loop = PathTo(inside, best.Target);
  SearchOutsideStroke(
    g, c, best.Source, targetIndex, h, outside, [&](int t, double) { return t != best.Target; },
    [](double) { return false; });
  const std::vector<int> back = PathTo(outside, best.Target);
  // loop: s .. t inside; then back from t to s outside, without repeating t and s.
  for (size_t i = back.size() - 1; i-- > 1;)
  {
    loop.push_back(back[i]);
  }
  this->Contour = CleanLoop(loop);
  this->ContourEdgeCost = c.EdgeCost;
  this->SumContourCost();
}

void IntelligentScissors::SumContourCost()
{
  const int n = static_cast<int>(this->Contour.size());
  double total = 0;
  for (int i = 0; i < n; ++i)
  {
    const int e = this->Graph.FindEdge(this->Contour[i], this->Contour[(i + 1) % n]);
    total += e >= 0 ? this->ContourEdgeCost[e] : 0.0;
  }
  this->ContourCost = total;
}

void IntelligentScissors::OverDraw(const Stroke& stroke)
{
  if (this->Contour.empty())
  {
    throw std::invalid_argument("over-draw: there is no contour to refine; cut first");
  }
  const ScissorGraph& g = this->Graph;
  const StrokeView view(stroke);
  const StrokeCosts c = ComputeStrokeCosts(g, view, this->Parameters);
  if (c.FirstCap.empty() || c.LastCap.empty())
  {
    throw std::invalid_argument(std::string("over-draw stroke: no visible vertex lies within ") +
      "the radius of its " + (c.FirstCap.empty() ? "first" : "last") + " point");
  }
  // V1, V2: the contour's vertices nearest the stroke's ends, visible ones preferred.
  const auto& first = stroke.Points.front();
  const auto& last = stroke.Points.back();
  bool anyVisible = false;
  for (int v : this->Contour)
  {
    anyVisible = anyVisible || c.Visible[v];
  }
  int i1 = -1, i2 = -1;
  double d1 = Inf, d2 = Inf;
  for (size_t i = 0; i < this->Contour.size(); ++i)
  {
    const int v = this->Contour[i];
    const ProjectedPoint& q = c.Projected[v];
    if (!q.Valid || (anyVisible && !c.Visible[v]))
    {
      continue;
    }
    const double a = std::hypot(q.X - first[0], q.Y - first[1]);
    const double b = std::hypot(q.X - last[0], q.Y - last[1]);
    if (a < d1)
    {
      d1 = a;
      i1 = static_cast<int>(i);
    }
    if (b < d2)
    {
      d2 = b;
      i2 = static_cast<int>(i);
    }
  }
  if (i1 < 0 || i2 < 0 || i1 == i2)
  {
    throw std::invalid_argument("over-draw stroke: its two ends are nearest the same contour "
                                "vertex; start and end it near the contour, apart");
  }
  const int v1 = this->Contour[i1], v2 = this->Contour[i2];

  // One layered Dijkstra: layer 0 from V1 anywhere, into layer 1 at a vertex of C1, inside
  // the stroke, into layer 2 at a vertex of C2, anywhere to V2.
  const int nv = g.NumberOfPoints();
  std::vector<unsigned char> cap(nv, 0);
  for (int v : c.FirstCap)
  {
    cap[v] |= 1;
  }
  for (int v : c.LastCap)
  {
    cap[v] |= 2;
  }
  Search search(static_cast<size_t>(3) * nv);
  search.Start();
  search.Relax(v1, 0.0, -1);
  const int goal = 2 * nv + v2;
  double d;
  int state;
  bool reached = false;
  while (search.Pop(d, state))
  {
    if (state == goal)
    {
      reached = true;
      break;
    }
    const int layer = state / nv, v = state % nv;
    if (layer == 0 && (cap[v] & 1))
    {
      search.Relax(nv + v, d, state);
    }
    if (layer == 1 && (cap[v] & 2))
    {
      search.Relax(2 * nv + v, d, state);
    }
    for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
    {
      const int w = g.AdjacentVertex[k];
      if (layer == 1 && !c.InStroke[w])
      {
        continue;
      }
      search.Relax(layer * nv + w, d + c.EdgeCost[g.AdjacentEdge[k]], state);
    }
  }
  if (!reached)
  {
    throw std::invalid_argument(
      "over-draw stroke: no path runs from the contour through the stroke and back");
  }
  std::vector<int> path;
  for (int s = goal; s >= 0; s = search.P(s))
  {
    if (path.empty() || path.back() != s % nv)
    {
      path.push_back(s % nv);
    }
  }
  std::reverse(path.begin(), path.end()); // v1 .. v2

  // Replace the arc between V1 and V2 that lies under the stroke.
  const int n = static_cast<int>(this->Contour.size());
  auto arc = [&](int from, int to)
  {
    std::vector<int> out;
    for (int i = from;; i = (i + 1) % n)
    {
      out.push_back(this->Contour[i]);
      if (i == to)
      {
        break;
      }
    }
    return out;
  };
  const std::vector<int> a = arc(i1, i2), b = arc(i2, i1);
  auto underStroke = [&](const std::vector<int>& x)
  {
    if (x.size() <= 2)
    {
      return 0.0;
    }
    double under = 0;
    for (size_t i = 1; i + 1 < x.size(); ++i)
    {
      under += c.Visible[x[i]] && c.Distance[x[i]] < 2 * stroke.Radius ? 1 : 0;
    }
    return under / static_cast<double>(x.size() - 2);
  };
  auto length = [&](const std::vector<int>& x)
  {
    double l = 0;
    for (size_t i = 1; i < x.size(); ++i)
    {
      const V3& p = g.Points[x[i - 1]];
      const V3& q = g.Points[x[i]];
      l += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
        (p[2] - q[2]) * (p[2] - q[2]));
    }
    return l;
  };
  const double ua = underStroke(a), ub = underStroke(b);
  const bool removeA = ua != ub ? ua > ub : length(a) <= length(b);
  std::vector<int> loop;
  if (removeA)
  {
    loop = b; // v2 .. v1, then the new path's interior v1 -> v2
    loop.insert(loop.end(), path.begin() + 1, path.end() - 1);
  }
  else
  {
    loop = a; // v1 .. v2, then the new path's interior v2 -> v1
    loop.insert(loop.end(), path.rbegin() + 1, path.rend() - 1);
  }
  this->Contour = CleanLoop(loop);
  // The spliced path's edges cost what the over-draw stroke says; the kept arc keeps its own.
  for (size_t i = 0; i + 1 < path.size(); ++i)
  {
    const int e = g.FindEdge(path[i], path[i + 1]);
    if (e >= 0)
    {
      this->ContourEdgeCost[e] = c.EdgeCost[e];
    }
  }
  this->SumContourCost();
}

void IntelligentScissors::Laser(const Stroke& stroke)
{
  const ScissorGraph& g = this->Graph;
  const StrokeView view(stroke);
  const int nv = g.NumberOfPoints();
  std::vector<ProjectedPoint> q(nv);
  std::vector<unsigned char> near(nv, 0);
  const auto& box = view.GetCorridorBounds();
  for (int v = 0; v < nv; ++v)
  {
    q[v] = view.Project(g.Points[v]);
    near[v] = q[v].Valid && q[v].X >= box[0] && q[v].X <= box[1] && q[v].Y >= box[2] &&
      q[v].Y <= box[3] && view.DistanceToCentreline(q[v].X, q[v].Y) < stroke.Radius;
  }
  const int nt = static_cast<int>(g.Triangles.size());
  std::vector<signed char> side(nt, 0);
  for (int t = 0; t < nt; ++t)
  {
    const auto& tri = g.Triangles[t];
    if (near[tri[0]] && near[tri[1]] && near[tri[2]])
    {
      side[t] = static_cast<signed char>(
        view.SideOfCentreline((q[tri[0]].X + q[tri[1]].X + q[tri[2]].X) / 3.0,
          (q[tri[0]].Y + q[tri[1]].Y + q[tri[2]].Y) / 3.0));
    }
  }
  int added = 0;
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    if (g.EdgeFaceStart[e + 1] - g.EdgeFaceStart[e] != 2)
    {
      continue;
    }
    const int f0 = g.EdgeFaces[g.EdgeFaceStart[e]], f1 = g.EdgeFaces[g.EdgeFaceStart[e] + 1];
    if (side[f0] * side[f1] < 0 && !this->LaserCut[e])
    {
      this->LaserCut[e] = 1;
      ++added;
    }
  }
  if (added == 0)
  {
    throw std::invalid_argument("laser stroke: it crosses no edge of the mesh within its radius; "
                                "draw it across the mesh, or widen it");
  }
}

std::string SplitRefusal(const ScissorResult& r)
{
  if (!r.Separated)
  {
    return r.NumberOfParts < 2
      ? "the cut does not split the part (a cut around a hole?)"
      : "the cut does not separate anything (the part's " + std::to_string(r.NumberOfParts) +
        " pieces were apart before it); over-draw it so that it closes";
  }
  return {};
}

ScissorResult IntelligentScissors::Split() const
{
  const ScissorGraph& g = this->Graph;
  ScissorResult r;
  std::vector<unsigned char> cut = this->LaserCut;
  const int n = static_cast<int>(this->Contour.size());
  for (int i = 0; i < n; ++i)
  {
    const int e = g.FindEdge(this->Contour[i], this->Contour[(i + 1) % n]);
    if (e >= 0)
    {
      cut[e] = 1;
    }
  }
  std::vector<int> labels, uncut;
  r.NumberOfParts = LabelParts(g, cut, labels);
  r.Separated = LabelParts(g, {}, uncut) < r.NumberOfParts;
  if (!r.Separated)
  {
    r.Warnings.push_back("the cut does not separate the mesh (it is open or folds back on "
                         "itself): over-draw it, or raise Gamma or Delta");
  }
  r.TriangleParts.assign(g.InputTriangleMap.size(), -1);
  for (size_t t = 0; t < g.InputTriangleMap.size(); ++t)
  {
    if (g.InputTriangleMap[t] >= 0)
    {
      r.TriangleParts[t] = labels[g.InputTriangleMap[t]];
    }
  }
  r.PartTriangles.assign(r.NumberOfParts, 0);
  r.PartAreas.assign(r.NumberOfParts, 0.0);
  for (size_t t = 0; t < g.Triangles.size(); ++t)
  {
    const auto& tri = g.Triangles[t];
    const V3& a = g.Points[tri[0]];
    const V3& b = g.Points[tri[1]];
    const V3& c = g.Points[tri[2]];
    const V3 u = { { b[0] - a[0], b[1] - a[1], b[2] - a[2] } };
    const V3 v = { { c[0] - a[0], c[1] - a[1], c[2] - a[2] } };
    const V3 x = { { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
      u[0] * v[1] - u[1] * v[0] } };
    ++r.PartTriangles[labels[t]];
    r.PartAreas[labels[t]] += 0.5 * std::sqrt(Dot(x, x));
  }
  if (n > 0)
  {
    std::vector<V3> loop;
    for (int v : this->Contour)
    {
      loop.push_back(g.Points[v]);
    }
    r.Contours.push_back(loop);
    r.ContourClosed.push_back(true);
    r.Cost = this->ContourCost;
  }

  // Laser cuts as chains: from every end or junction first, then the remaining cycles.
  std::vector<int> degree(g.NumberOfPoints(), 0);
  for (int e = 0; e < g.NumberOfEdges(); ++e)
  {
    if (this->LaserCut[e])
    {
      ++degree[g.Edges[e][0]];
      ++degree[g.Edges[e][1]];
    }
  }
  std::vector<unsigned char> used(g.NumberOfEdges(), 0);
  auto walk = [&](int start, int e)
  {
    std::vector<V3> chain{ g.Points[start] };
    int v = start;
    bool closed = false;
    while (e >= 0)
    {
      used[e] = 1;
      v = g.Edges[e][0] == v ? g.Edges[e][1] : g.Edges[e][0];
      if (v == start)
      {
        closed = true;
        break;
      }
      chain.push_back(g.Points[v]);
      e = -1;
      if (degree[v] == 2)
      {
        for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
        {
          const int f = g.AdjacentEdge[k];
          if (this->LaserCut[f] && !used[f])
          {
            e = f;
            break;
          }
        }
      }
    }
    r.Contours.push_back(chain);
    r.ContourClosed.push_back(closed);
  };
  for (int pass = 0; pass < 2; ++pass)
  {
    for (int v = 0; v < g.NumberOfPoints(); ++v)
    {
      if (degree[v] == 0 || (pass == 0 && degree[v] == 2))
      {
        continue;
      }
      for (int k = g.AdjacencyStart[v]; k < g.AdjacencyStart[v + 1]; ++k)
      {
        const int e = g.AdjacentEdge[k];
        if (this->LaserCut[e] && !used[e])
        {
          walk(v, e);
        }
      }
    }
  }
  return r;
}

ScissorResult ScissorCut(const IndexedMesh& mesh, const std::vector<Stroke>& strokes,
  const ScissorParameters& parameters, bool laser)
{
  if (strokes.empty())
  {
    throw std::invalid_argument("scissors: no stroke given");
  }
  IntelligentScissors scissors(mesh, parameters);
  for (size_t i = 0; i < strokes.size(); ++i)
  {
    if (laser)
    {
      scissors.Laser(strokes[i]);
    }
    else if (i == 0)
    {
      scissors.Cut(strokes[i]);
    }
    else
    {
      scissors.OverDraw(strokes[i]);
    }
  }
  return scissors.Split();
}

} // namespace cw
