#include "cwInsetSolver.h"

#include "cwCancelPoll.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <set>

namespace cw
{
namespace
{
using Eigen::Vector3d;
constexpr double Inf = std::numeric_limits<double>::infinity();
constexpr double Edge = 1e-9;

double Wrap(double v)
{
  v -= std::floor(v);
  return v >= 1.0 ? 0.0 : v;
}

bool FullTurn(const PartCut& c)
{
  return c.Range.V1 - c.Range.V0 >= 1.0 - 1e-12;
}

/// Points of part on ray in front of tLimit: its crossings, samples of its interior between
/// consecutive crossings, and, when an odd number of crossings leaves the ray inside the part
/// at tLimit, samples up to tLimit. maxSpacing receives the ray spacing at the deepest point.
void FrontPoints(const ViewRay& ray, int part, double tLimit, int samples,
  std::vector<Vector3d>& out, double& maxSpacing)
{
  std::vector<const RayHit*> hits;
  for (const RayHit& h : ray.Hits)
  {
    if (h.T >= tLimit)
    {
      break;
    }
    if (h.Part == part)
    {
      hits.push_back(&h);
    }
  }
  if (hits.empty())
  {
    return;
  }
  auto at = [&](double t) { return Vector3d(ray.Origin + t * ray.Direction); };
  for (const RayHit* h : hits)
  {
    out.push_back(h->Point);
  }
  for (size_t i = 0; i + 1 < hits.size(); i += 2)
  {
    for (int s = 1; s <= samples; ++s)
    {
      out.push_back(at(hits[i]->T + (hits[i + 1]->T - hits[i]->T) * s / (samples + 1.0)));
    }
  }
  double deepest = hits.back()->T;
  if (hits.size() % 2 == 1 && std::isfinite(tLimit))
  {
    const double t0 = hits.back()->T;
    for (int s = 1; s <= samples + 1; ++s)
    {
      out.push_back(at(t0 + (tLimit - t0) * s / (samples + 1.0) * 0.999));
    }
    deepest = tLimit;
  }
  maxSpacing = std::max(maxSpacing, ray.SpacingAt(deepest));
}

/// First crossing of part on the ray, or nullptr.
const RayHit* FirstHit(const ViewRay& ray, int part)
{
  for (const RayHit& h : ray.Hits)
  {
    if (h.Part == part)
    {
      return &h;
    }
  }
  return nullptr;
}

/// The tightest cut enclosing parameter points given with phase 0, margins added.
PartCut EncloseParameters(
  const PartMapping& m, const std::vector<Vector3d>& t, const Vector3d& margin)
{
  PartCut cut;
  if (t.empty())
  {
    return cut;
  }
  Vector3d lo = Vector3d::Constant(Inf), hi = Vector3d::Constant(-Inf);
  for (const Vector3d& p : t)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  cut.Open = true;
  auto clamp01 = [](double x) { return std::clamp(x, 0.0, 1.0); };
  cut.Range.U0 = clamp01(lo[0] - margin[0]);
  cut.Range.U1 = clamp01(hi[0] + margin[0]);
  if (m.IsWindow())
  {
    // A window opens from its centre: [0, U1] is the window eroded by 1 - U1 (cwPartMapping.h).
    cut.Range.U0 = 0.0;
    cut.Range.U1 = std::max(cut.Range.U1, 1e-6);
    return cut;
  }
  if (!m.IsTube())
  {
    cut.Range.V0 = clamp01(lo[1] - margin[1]);
    cut.Range.V1 = clamp01(hi[1] + margin[1]);
    cut.Range.W0 = clamp01(lo[2] - margin[2]);
    cut.Range.W1 = clamp01(hi[2] + margin[2]);
    if (m.IsFourSidedWindow())
    {
      // The window's rectangle in (u, v) runs through the shell's thickness.
      cut.Range.W0 = 0.0;
      cut.Range.W1 = 1.0;
    }
  }
  else
  {
    // v is periodic: the shortest arc holding every angle is the complement of the widest gap.
    std::vector<double> v;
    for (const Vector3d& p : t)
    {
      v.push_back(Wrap(p[1]));
    }
    std::sort(v.begin(), v.end());
    double gap = v.front() + 1.0 - v.back();
    double start = v.front();
    for (size_t i = 1; i < v.size(); ++i)
    {
      if (v[i] - v[i - 1] > gap)
      {
        gap = v[i] - v[i - 1];
        start = v[i];
      }
    }
    const double arc = 1.0 - gap + 2.0 * margin[1];
    // A wedge wider than half a turn is not convex: a view ray between two of its points can
    // leave it and meet a cap. Such a cut becomes the round transverse cut (the full turn).
    if (arc >= 0.5)
    {
      cut.Phase = 0.0;
      cut.Range.V0 = 0.0;
      cut.Range.V1 = 1.0;
      cut.Range.W0 = 0.0;
    }
    else
    {
      cut.Phase = Wrap(start - margin[1]);
      cut.Range.V0 = 0.0;
      cut.Range.V1 = arc;
      cut.Range.W0 = clamp01(lo[2] - margin[2]);
    }
    cut.Range.W1 = 1.0;
  }
  const ParameterRange& r = cut.Range;
  if (!(r.U1 > r.U0 && r.V1 > r.V0 && r.W1 > r.W0))
  {
    // A flat set of points (one crossing): open by the margin at least.
    cut.Range.U1 = std::max(r.U1, std::min(1.0, r.U0 + 1e-6));
    cut.Range.V1 = std::max(r.V1, std::min(1.0, r.V0 + 1e-6));
    cut.Range.W1 = std::max(r.W1, std::min(1.0, r.W0 + 1e-6));
  }
  return cut;
}

/// Parameter samples (phase 0) spanning an open cut, for unions.
void SampleCut(const PartMapping& m, const PartCut& c, std::vector<Vector3d>& out)
{
  if (!c.Open)
  {
    return;
  }
  const ParameterRange& r = c.Range;
  const int nv =
    m.IsTube() ? std::max(2, static_cast<int>(std::ceil((r.V1 - r.V0) / 0.01)) + 1) : 2;
  for (int a = 0; a < 2; ++a)
  {
    for (int b = 0; b < 2; ++b)
    {
      for (int j = 0; j < nv; ++j)
      {
        const double v = r.V0 + (r.V1 - r.V0) * j / (nv - 1.0);
        out.push_back({ a ? r.U1 : r.U0, m.IsTube() ? Wrap(v + c.Phase) : v, b ? r.W1 : r.W0 });
      }
    }
  }
}

PartCut Union(const PartMapping& m, const PartCut& a, const PartCut& b)
{
  if (a.Removed || b.Removed)
  {
    return a.Removed ? a : b;
  }
  std::vector<Vector3d> t;
  SampleCut(m, a, t);
  SampleCut(m, b, t);
  return EncloseParameters(m, t, Vector3d::Zero());
}

/// Grows (sign +1) or shrinks (-1) the cut's sides by amount (parameter units per axis);
/// sides at a maximum extent stay, as the cut runs through the part there.
PartCut Offset(const PartMapping& m, PartCut c, const Vector3d& amount, double sign)
{
  if (!c.Open || c.Removed)
  {
    return c;
  }
  ParameterRange& r = c.Range;
  auto move = [&](double& lo, double& hi, double d)
  {
    if (lo > Edge)
    {
      lo = std::clamp(lo - sign * d, 0.0, 1.0);
    }
    if (hi < 1.0 - Edge)
    {
      hi = std::clamp(hi + sign * d, 0.0, 1.0);
    }
  };
  move(r.U0, r.U1, amount[0]);
  if (!m.IsTube())
  {
    move(r.V0, r.V1, amount[1]);
    move(r.W0, r.W1, amount[2]);
  }
  else
  {
    if (!FullTurn(c))
    {
      const double arc = r.V1 + 2.0 * sign * amount[1];
      if (arc >= 1.0)
      {
        c.Phase = 0.0;
        r.V0 = 0.0;
        r.V1 = 1.0;
        r.W0 = 0.0;
      }
      else
      {
        c.Phase = Wrap(c.Phase - sign * amount[1]);
        r.V1 = std::max(0.0, arc);
      }
    }
    if (!FullTurn(c) && r.W0 > Edge)
    {
      r.W0 = std::clamp(r.W0 - sign * amount[2], 0.0, 1.0);
    }
  }
  c.Open = r.U1 > r.U0 && r.V1 > r.V0 && r.W1 > r.W0;
  return c;
}

/// How far inside the cut a point lies, in model units along the parameter axes (negative
/// outside), ignoring sides at a maximum extent; +inf when every side is at an extent.
double Clearance(const PartMapping& m, const PartCut& c, const Vector3d& p)
{
  if (c.Removed)
  {
    return Inf;
  }
  if (!c.Open)
  {
    return -Inf;
  }
  const Vector3d t = m.ToParameters(p, c.Phase);
  const Vector3d& len = m.AxisLengths();
  const ParameterRange& r = c.Range;
  if (m.IsWindow())
  {
    return (r.U1 - t[0]) * len[0]; // the bounding curve (u = 1) is a side too
  }
  double clear = Inf;
  auto side = [&](int k, double lo, double hi, bool upperFree)
  {
    if (lo > Edge)
    {
      clear = std::min(clear, (t[k] - lo) * len[k]);
    }
    if (hi < 1.0 - Edge && !upperFree)
    {
      clear = std::min(clear, (hi - t[k]) * len[k]);
    }
  };
  side(0, r.U0, r.U1, false);
  if (!m.IsTube())
  {
    side(1, r.V0, r.V1, false);
    side(2, r.W0, r.W1, false);
  }
  if (m.IsFourSidedWindow())
  {
    // Past the window's edge (u or v outside [0, 1]) nothing is cut: its sides at an extent
    // are sides too for points beyond them.
    for (int k = 0; k < 2; ++k)
    {
      clear = std::min(
        clear, std::min(t[k], 1.0 - t[k]) < 0.0 ? std::min(t[k], 1.0 - t[k]) * len[k] : Inf);
    }
  }
  else if (!FullTurn(c))
  {
    // v from the phase, in [0, 1): inside [0, V1], or outside by the nearer end.
    const double v = t[1];
    clear =
      std::min(clear, (v <= r.V1 ? std::min(v, r.V1 - v) : -std::min(v - r.V1, 1.0 - v)) * len[1]);
    side(2, r.W0, r.W1, true);
  }
  return clear;
}

struct Context
{
  const InsetProblem& P;
  /// per part: (ray index, first crossing) of every ray the part crosses
  std::vector<std::vector<std::pair<int, const RayHit*>>> PartRays;
  std::vector<Vector3d> Inset;

  explicit Context(const InsetProblem& p)
    : P(p)
  {
    const int n = static_cast<int>(p.Mappings.size());
    this->PartRays.resize(n);
    for (size_t r = 0; r < p.Rays.size(); ++r)
    {
      std::set<int> seen;
      for (const RayHit& h : p.Rays[r].Hits)
      {
        if (h.Part >= 0 && h.Part < n && seen.insert(h.Part).second)
        {
          this->PartRays[h.Part].push_back({ static_cast<int>(r), &h });
        }
      }
    }
    for (const PartMapping& m : p.Mappings)
    {
      this->Inset.push_back(m.InsetAmount(p.Parameters.InsetFraction));
    }
  }

  /// Q's points in front of C's cut grown by C's inset amount (the up constraint's points).
  void PointsBeforeOpening(
    const CutawayState& s, int q, int c, std::vector<Vector3d>& out, double& spacing) const
  {
    const PartCut grown = Offset(this->P.Mappings[c], s.Cuts[c], this->Inset[c], +1.0);
    for (const auto& rh : this->PartRays[c])
    {
      if (this->P.Mappings[c].Contains(grown, rh.second->Point))
      {
        FrontPoints(this->P.Rays[rh.first], q, rh.second->T, this->P.Parameters.InteriorSamples,
          out, spacing);
      }
    }
  }

  Vector3d Margin(int part, double spacing) const
  {
    return this->P.Mappings[part].ToParameterDistance(this->P.Parameters.MarginRays * spacing);
  }

  /// Worst shortfall of the constraint on edge q -> c: q's points in front of c's opening
  /// grown by c's inset amount lie inside q's cut (model units; 0 when it holds).
  double Shortfall(const CutawayState& s, int q, int c) const
  {
    if (!s.Cuts[c].Open || s.Cuts[c].Removed)
    {
      return 0.0;
    }
    std::vector<Vector3d> pts;
    double spacing = 0.0;
    this->PointsBeforeOpening(s, q, c, pts, spacing);
    const PartMapping& m = this->P.Mappings[q];
    double worst = 0.0;
    for (const Vector3d& p : pts)
    {
      const double clear = Clearance(m, s.Cuts[q], p);
      worst = std::max(worst, std::isinf(clear) && clear < 0 ? Inf : -clear);
    }
    return worst;
  }
};

} // namespace

PartCut EnclosingCut(
  const PartMapping& mapping, const std::vector<Vector3d>& points, const Vector3d& margin)
{
  std::vector<Vector3d> t;
  t.reserve(points.size());
  for (const Vector3d& p : points)
  {
    t.push_back(mapping.ToParameters(p, 0.0));
  }
  return EncloseParameters(mapping, t, margin);
}

AutomaticCutaway SolveAutomaticCutaway(const InsetProblem& problem, const std::vector<int>& targets,
  const std::vector<std::vector<Vector3d>>* extraRequired)
{
  const int n = static_cast<int>(problem.Mappings.size());
  Context ctx(problem);
  std::vector<char> isTarget(n, 0);
  for (int t : targets)
  {
    if (t >= 0 && t < n)
    {
      isTarget[t] = 1;
    }
  }
  AutomaticCutaway out;
  out.Initial.Cuts.assign(n, PartCut{});
  out.Final.Cuts.assign(n, PartCut{});

  // Start of the animation: everything above a target fully open.
  std::set<int> above;
  for (int t : targets)
  {
    if (t >= 0 && t < problem.Graph.NumberOfParts())
    {
      for (int a : problem.Graph.Ancestors(t))
      {
        above.insert(a);
      }
    }
  }
  for (int a : above)
  {
    if (!isTarget[a] && problem.Mappings[a].IsCuttable())
    {
      PartCut& c = out.Initial.Cuts[a];
      c.Open = true;
      c.Range = ParameterRange{};
    }
    else if (!isTarget[a])
    {
      out.Initial.Cuts[a].Removed = true;
    }
  }

  // What must be cut so that no target is occluded: every crossing in front of a target.
  std::vector<std::vector<Vector3d>> required(n);
  std::vector<double> spacing(n, 0.0);
  const CancelFlag* cancel = problem.Parameters.Cancel;
  for (size_t r = 0; r < problem.Rays.size(); ++r)
  {
    if (r % 256 == 0)
    {
      PollCancel(cancel, "inset solve");
    }
    const ViewRay& ray = problem.Rays[r];
    double tTarget = Inf;
    for (const RayHit& h : ray.Hits)
    {
      if (h.Part >= 0 && h.Part < n && isTarget[h.Part])
      {
        tTarget = h.T;
        break;
      }
    }
    if (!std::isfinite(tTarget))
    {
      continue;
    }
    std::set<int> inFront;
    for (const RayHit& h : ray.Hits)
    {
      if (h.T >= tTarget)
      {
        break;
      }
      if (h.Part >= 0 && h.Part < n && !isTarget[h.Part])
      {
        inFront.insert(h.Part);
      }
    }
    for (int p : inFront)
    {
      FrontPoints(ray, p, tTarget, problem.Parameters.InteriorSamples, required[p], spacing[p]);
    }
  }
  if (extraRequired)
  {
    for (int p = 0; p < n && p < static_cast<int>(extraRequired->size()); ++p)
    {
      required[p].insert(required[p].end(), (*extraRequired)[p].begin(), (*extraRequired)[p].end());
    }
  }

  // Deepest first, each non-target part closed as far as the targets and insets allow.
  std::vector<int> order =
    problem.Graph.NumberOfParts() == n ? problem.Graph.DeepestFirst() : std::vector<int>{};
  if (order.empty())
  {
    for (int i = 0; i < n; ++i)
    {
      order.push_back(i);
    }
  }
  for (int p : order)
  {
    PollCancel(cancel, "inset solve");
    if (isTarget[p])
    {
      continue;
    }
    std::vector<Vector3d> pts = required[p];
    double sp = spacing[p];
    std::vector<Vector3d> insetPts;
    if (problem.Graph.NumberOfParts() == n)
    {
      for (int c : problem.Graph.Children(p))
      {
        if (out.Final.Cuts[c].Open && !out.Final.Cuts[c].Removed)
        {
          ctx.PointsBeforeOpening(out.Final, p, c, insetPts, sp);
        }
      }
    }
    if (pts.empty() && insetPts.empty())
    {
      continue;
    }
    if (!problem.Mappings[p].IsCuttable())
    {
      out.Final.Cuts[p].Removed = true;
      continue;
    }
    const PartMapping& m = problem.Mappings[p];
    PartCut cut = EnclosingCut(m, pts, ctx.Margin(p, sp));
    if (!insetPts.empty())
    {
      // Clear of every cut child's opening grown by the child's inset amount: the terrace of
      // section 5.3 (the child shows a rim of that width around its cut).
      const PartCut forChildren = EnclosingCut(m, insetPts, ctx.Margin(p, sp));
      cut = cut.Open ? Union(m, cut, forChildren) : forChildren;
    }
    out.Final.Cuts[p] = cut;
  }
  return out;
}

int PropagateInsets(const InsetProblem& problem, CutawayState& state, int part, const PartCut& cut)
{
  Context ctx(problem);
  const OcclusionGraph& g = problem.Graph;
  const double tol = 1e-9;
  state.Cuts[part] = cut;
  std::set<int> changed;
  // Up: occluders grow until they clear every opening below them by their inset amount.
  std::deque<int> queue = { part };
  while (!queue.empty())
  {
    const int c = queue.front();
    queue.pop_front();
    if (!state.Cuts[c].Open || state.Cuts[c].Removed)
    {
      continue;
    }
    for (int q : g.Parents(c))
    {
      if (q == part || state.Cuts[q].Removed || ctx.Shortfall(state, q, c) <= tol)
      {
        continue;
      }
      std::vector<Vector3d> pts;
      double spacing = 0.0;
      ctx.PointsBeforeOpening(state, q, c, pts, spacing);
      const PartMapping& m = problem.Mappings[q];
      if (!m.IsCuttable())
      {
        state.Cuts[q].Removed = true;
      }
      else
      {
        const PartCut need = EnclosingCut(m, pts, ctx.Margin(q, spacing));
        state.Cuts[q] = state.Cuts[q].Open ? Union(m, state.Cuts[q], need) : need;
      }
      changed.insert(q);
      queue.push_back(q);
    }
  }
  // Down: occluded parts shrink into the openings above them, by their inset amount.
  queue = { part };
  while (!queue.empty())
  {
    const int q = queue.front();
    queue.pop_front();
    for (int c : g.Children(q))
    {
      if (c == part)
      {
        continue;
      }
      bool shrunk = false;
      for (int iteration = 0; iteration < 20 && state.Cuts[c].Open && !state.Cuts[c].Removed &&
           ctx.Shortfall(state, q, c) > tol;
           ++iteration)
      {
        const PartMapping& m = problem.Mappings[c];
        // C's first crossings on the rays where Q (if it is there) is cut away in front.
        std::vector<Vector3d> allowed;
        for (const auto& rh : ctx.PartRays[c])
        {
          if (!m.Contains(state.Cuts[c], rh.second->Point))
          {
            continue;
          }
          std::vector<Vector3d> front;
          double sp = 0.0;
          FrontPoints(
            problem.Rays[rh.first], q, rh.second->T, problem.Parameters.InteriorSamples, front, sp);
          bool clear = true;
          for (const Vector3d& f : front)
          {
            clear = clear && problem.Mappings[q].Contains(state.Cuts[q], f);
          }
          if (clear)
          {
            allowed.push_back(rh.second->Point);
          }
        }
        PartCut next = Offset(m, EnclosingCut(m, allowed, Eigen::Vector3d::Zero()),
          ctx.Inset[c] * (1.0 + iteration), -1.0);
        // Never larger than it was.
        if (next.Open)
        {
          ParameterRange& r = next.Range;
          const ParameterRange& o = state.Cuts[c].Range;
          if (!m.IsTube())
          {
            r.U0 = std::max(r.U0, o.U0);
            r.U1 = std::min(r.U1, o.U1);
            r.V0 = std::max(r.V0, o.V0);
            r.V1 = std::min(r.V1, o.V1);
            r.W0 = std::max(r.W0, o.W0);
            r.W1 = std::min(r.W1, o.W1);
            next.Open = r.U1 > r.U0 && r.V1 > r.V0 && r.W1 > r.W0;
          }
        }
        state.Cuts[c] = next.Open ? next : PartCut{};
        shrunk = true;
      }
      if (shrunk)
      {
        changed.insert(c);
        queue.push_back(c);
      }
    }
  }
  changed.erase(part);
  return static_cast<int>(changed.size());
}

PartCut WidestCut(const InsetProblem& problem, const CutawayState& state, int part)
{
  const int n = static_cast<int>(problem.Mappings.size());
  if (part < 0 || part >= n || !problem.Mappings[part].IsCuttable() ||
    static_cast<int>(state.Cuts.size()) != n)
  {
    return PartCut{};
  }
  Context ctx(problem);
  const PartMapping& m = problem.Mappings[part];
  // Part's first crossings: seen through every opening in front (or with nothing in front),
  // or blocked (a part in front has points outside its cut there).
  std::vector<int> seen;
  std::vector<Vector3d> blocked;
  Vector3d direction = Vector3d::Zero();
  for (const auto& rh : ctx.PartRays[part])
  {
    const ViewRay& ray = problem.Rays[rh.first];
    bool clear = true;
    for (int q = 0; q < n && clear; ++q)
    {
      if (q == part || state.Cuts[q].Removed)
      {
        continue;
      }
      std::vector<Vector3d> front;
      double sp = 0.0;
      FrontPoints(ray, q, rh.second->T, problem.Parameters.InteriorSamples, front, sp);
      for (const Vector3d& f : front)
      {
        clear = clear && problem.Mappings[q].Contains(state.Cuts[q], f);
      }
    }
    if (clear)
    {
      seen.push_back(rh.first);
      direction += ray.Direction;
    }
    else
    {
      blocked.push_back(rh.second->Point);
    }
  }
  if (seen.empty())
  {
    return PartCut{};
  }
  PartCut full;
  full.Open = true;
  if (blocked.empty())
  {
    return full; // nothing in front covers it: it may open all the way
  }
  std::vector<Vector3d> region;
  double spacing = 0.0;
  std::vector<Vector3d> seenFirst;
  for (int r : seen)
  {
    FrontPoints(problem.Rays[r], part, Inf, problem.Parameters.InteriorSamples, region, spacing);
    seenFirst.push_back(FirstHit(problem.Rays[r], part)->Point);
  }
  const PartCut enclosing = EnclosingCut(m, region, Vector3d::Zero());
  const Vector3d inset = ctx.Inset[part];
  auto holds = [&](const PartCut& c)
  {
    const PartCut grown = Offset(m, c, inset, +1.0);
    for (const Vector3d& b : blocked)
    {
      if (m.Contains(grown, b))
      {
        return false;
      }
    }
    return true;
  };
  if (m.IsTube())
  {
    // The wedge shrinks evenly (more at each try) until it clears what covers the part.
    for (int iteration = 0; iteration < 20; ++iteration)
    {
      const PartCut cut = Offset(m, enclosing, inset * (1.0 + iteration), -1.0);
      if (!cut.Open)
      {
        break;
      }
      if (holds(cut))
      {
        return cut;
      }
    }
    return PartCut{};
  }
  // A box: the depth parameter (the frame axis most aligned with the rays) runs through the
  // whole part. Across the screen (the other two parameters a, b) the cut is the rectangle
  // holding the most seen crossings among those clear of every covered crossing's box of
  // half-width the inset (so its grown copy holds none): on a G x G grid over the seen range,
  // cells touching such a box are forbidden, and every row band's runs of allowed columns are
  // tried (O(G^3), exact on the grid, conservative off it).
  Vector3d centre = Vector3d::Zero();
  for (const Vector3d& x : region)
  {
    centre += x;
  }
  centre /= static_cast<double>(region.size());
  int depth = 2; // a four-sided window's depth is w, through the shell
  if (direction.norm() > 0 && !m.IsFourSidedWindow())
  {
    const Vector3d d = direction.normalized();
    const double eps = 1e-3 * m.AxisLengths().maxCoeff();
    const Vector3d along = (m.ToParameters(centre + eps * d) - m.ToParameters(centre - eps * d))
                             .cwiseAbs()
                             .cwiseProduct(m.AxisLengths());
    along.maxCoeff(&depth);
  }
  const int a = depth == 0 ? 1 : 0, b = depth == 2 ? 1 : 2;
  auto bound = [](const PartCut& c, int k, int side)
  {
    const ParameterRange& r = c.Range;
    return k == 0 ? (side ? r.U1 : r.U0) : k == 1 ? (side ? r.V1 : r.V0) : (side ? r.W1 : r.W0);
  };
  const double a0 = bound(enclosing, a, 0), a1 = bound(enclosing, a, 1);
  const double b0 = bound(enclosing, b, 0), b1 = bound(enclosing, b, 1);
  if (!(a1 > a0 && b1 > b0))
  {
    return PartCut{};
  }
  constexpr int G = 64;
  const double da = (a1 - a0) / G, db = (b1 - b0) / G;
  std::vector<int> forbidden(G * G, 0), weight(G * G, 0);
  auto cellOf = [](double x, double x0, double dx)
  { return static_cast<int>(std::floor((x - x0) / dx)); };
  for (const Vector3d& x : seenFirst)
  {
    const Vector3d t = m.ToParameters(x);
    const int i = std::clamp(cellOf(t[a], a0, da), 0, G - 1);
    const int j = std::clamp(cellOf(t[b], b0, db), 0, G - 1);
    ++weight[j * G + i];
  }
  for (const Vector3d& x : blocked)
  {
    const Vector3d t = m.ToParameters(x);
    const int i0 = std::max(0, cellOf(t[a] - inset[a], a0, da));
    const int i1 = std::min(G - 1, cellOf(t[a] + inset[a], a0, da));
    const int j0 = std::max(0, cellOf(t[b] - inset[b], b0, db));
    const int j1 = std::min(G - 1, cellOf(t[b] + inset[b], b0, db));
    for (int j = j0; j <= j1; ++j)
    {
      for (int i = i0; i <= i1; ++i)
      {
        forbidden[j * G + i] = 1;
      }
    }
  }
  long bestWeight = 0;
  int best[4] = { 0, 0, 0, 0 }; // i0, i1, j0, j1 (inclusive)
  std::vector<int> colForbidden(G), colWeight(G);
  for (int j0 = 0; j0 < G; ++j0)
  {
    std::fill(colForbidden.begin(), colForbidden.end(), 0);
    std::fill(colWeight.begin(), colWeight.end(), 0);
    for (int j1 = j0; j1 < G; ++j1)
    {
      for (int i = 0; i < G; ++i)
      {
        colForbidden[i] += forbidden[j1 * G + i];
        colWeight[i] += weight[j1 * G + i];
      }
      long run = 0;
      int start = 0;
      for (int i = 0; i <= G; ++i)
      {
        if (i == G || colForbidden[i])
        {
          if (run > bestWeight)
          {
            bestWeight = run;
            best[0] = start;
            best[1] = i - 1;
            best[2] = j0;
            best[3] = j1;
          }
          run = 0;
          start = i + 1;
        }
        else
        {
          run += colWeight[i];
        }
      }
    }
  }
  if (bestWeight == 0)
  {
    return PartCut{};
  }
  PartCut cut = enclosing;
  double* bounds[3] = { &cut.Range.U0, &cut.Range.V0, &cut.Range.W0 };
  bounds[depth][0] = 0.0;
  bounds[depth][1] = 1.0;
  // Cell edges; a side on the seen range's edge keeps it (a box edge is not a cover).
  const double tiny = 1e-9;
  bounds[a][0] = best[0] == 0 ? a0 : a0 + best[0] * da + tiny;
  bounds[a][1] = best[1] == G - 1 ? a1 : a0 + (best[1] + 1) * da - tiny;
  bounds[b][0] = best[2] == 0 ? b0 : b0 + best[2] * db + tiny;
  bounds[b][1] = best[3] == G - 1 ? b1 : b0 + (best[3] + 1) * db - tiny;
  cut.Open =
    cut.Range.U0 < cut.Range.U1 && cut.Range.V0 < cut.Range.V1 && cut.Range.W0 < cut.Range.W1;
  return cut.Open && holds(cut) ? cut : PartCut{};
}

PartCut NarrowestCut(const InsetProblem& problem, const CutawayState& state, int part)
{
  const int n = static_cast<int>(problem.Mappings.size());
  if (part < 0 || part >= n || static_cast<int>(state.Cuts.size()) != n ||
    problem.Graph.NumberOfParts() != n || !problem.Mappings[part].IsCuttable())
  {
    return PartCut{};
  }
  Context ctx(problem);
  std::vector<Vector3d> pts;
  double spacing = 0.0;
  for (int c : problem.Graph.Children(part))
  {
    if (state.Cuts[c].Open && !state.Cuts[c].Removed)
    {
      ctx.PointsBeforeOpening(state, part, c, pts, spacing);
    }
  }
  if (pts.empty())
  {
    return PartCut{};
  }
  return EnclosingCut(problem.Mappings[part], pts, ctx.Margin(part, spacing));
}

std::vector<InsetViolation> CheckInsetConstraints(
  const InsetProblem& problem, const CutawayState& state, double tolerance)
{
  Context ctx(problem);
  std::vector<InsetViolation> out;
  for (const OcclusionEdge& e : problem.Graph.Edges)
  {
    const double s = ctx.Shortfall(state, e.Occluder, e.Occluded);
    if (s > tolerance)
    {
      out.push_back({ e.Occluder, e.Occluded, s });
    }
  }
  return out;
}

std::vector<int> OccludedTargetRays(
  const InsetProblem& problem, const CutawayState& state, const std::vector<int>& targets)
{
  const int n = static_cast<int>(problem.Mappings.size());
  std::vector<char> isTarget(n, 0);
  for (int t : targets)
  {
    if (t >= 0 && t < n)
    {
      isTarget[t] = 1;
    }
  }
  std::vector<int> out;
  for (size_t r = 0; r < problem.Rays.size(); ++r)
  {
    const ViewRay& ray = problem.Rays[r];
    double tTarget = Inf;
    for (const RayHit& h : ray.Hits)
    {
      if (h.Part >= 0 && h.Part < n && isTarget[h.Part])
      {
        tTarget = h.T;
        break;
      }
    }
    if (!std::isfinite(tTarget))
    {
      continue;
    }
    bool blocked = false;
    for (int p = 0; p < n && !blocked; ++p)
    {
      if (isTarget[p] || state.Cuts[p].Removed)
      {
        continue;
      }
      std::vector<Vector3d> pts;
      double sp = 0.0;
      FrontPoints(ray, p, tTarget, problem.Parameters.InteriorSamples, pts, sp);
      for (const Vector3d& x : pts)
      {
        if (!problem.Mappings[p].Contains(state.Cuts[p], x))
        {
          blocked = true;
          break;
        }
      }
    }
    if (blocked)
    {
      out.push_back(static_cast<int>(r));
    }
  }
  return out;
}

} // namespace cw
