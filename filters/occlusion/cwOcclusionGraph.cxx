#include "cwOcclusionGraph.h"

#include "cwCancelPoll.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>

namespace cw
{

std::vector<long> PartIndexImage::CountPixels(int numberOfParts) const
{
  std::vector<long> counts(static_cast<size_t>(std::max(0, numberOfParts)), 0);
  for (int id : this->Ids)
  {
    if (id >= 0 && id < numberOfParts)
    {
      ++counts[id];
    }
  }
  return counts;
}

std::vector<long> VisibilityMeasurement::AlonePixelCounts()
{
  const int n = this->NumberOfParts();
  std::vector<long> counts(n, 0);
  for (int i = 0; i < n; ++i)
  {
    counts[i] = this->Render({ i }).CountPixels(n)[i];
  }
  return counts;
}

std::vector<int> OcclusionGraph::Parents(int part) const
{
  std::vector<int> out;
  for (const auto& e : this->Edges)
  {
    if (e.Occluded == part)
    {
      out.push_back(e.Occluder);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<int> OcclusionGraph::Children(int part) const
{
  std::vector<int> out;
  for (const auto& e : this->Edges)
  {
    if (e.Occluder == part)
    {
      out.push_back(e.Occluded);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace
{
std::vector<int> Traverse(const OcclusionGraph& g, int part, bool up)
{
  std::set<int> seen;
  std::vector<int> stack = { part };
  while (!stack.empty())
  {
    const int p = stack.back();
    stack.pop_back();
    for (int q : up ? g.Parents(p) : g.Children(p))
    {
      if (q != part && seen.insert(q).second)
      {
        stack.push_back(q);
      }
    }
  }
  return { seen.begin(), seen.end() };
}
} // namespace

std::vector<int> OcclusionGraph::Ancestors(int part) const
{
  return Traverse(*this, part, true);
}

std::vector<int> OcclusionGraph::Descendants(int part) const
{
  return Traverse(*this, part, false);
}

std::vector<int> OcclusionGraph::DeepestFirst() const
{
  // Edges go from shallower to deeper layers, so deepest layer first is a reverse
  // topological order.
  std::vector<int> out;
  for (auto l = this->Layers.rbegin(); l != this->Layers.rend(); ++l)
  {
    out.insert(out.end(), l->begin(), l->end());
  }
  for (int i = 0; i < this->NumberOfParts(); ++i)
  {
    if (this->Layer[i] < 0)
    {
      out.push_back(i);
    }
  }
  return out;
}

OcclusionGraph ComputeOcclusionGraph(
  VisibilityMeasurement& measurement, const OcclusionGraphParameters& parameters)
{
  const int n = measurement.NumberOfParts();
  OcclusionGraph g;
  g.Layer.assign(n, -1);
  g.VisiblePixels.assign(n, 0);
  g.VisibilityRatio.assign(n, 0.0);
  g.AlonePixels = measurement.AlonePixelCounts();
  g.AlonePixels.resize(n, 0);
  g.Renders = n; // nominal: the measurement may batch

  std::vector<int> remaining;
  for (int i = 0; i < n; ++i)
  {
    if (g.AlonePixels[i] > 0)
    {
      remaining.push_back(i);
    }
  }
  // The render of each layer's remaining set S_k: what the edges are read from.
  std::vector<PartIndexImage> renders;
  while (!remaining.empty())
  {
    PollCancel(parameters.Cancel, "occlusion graph"); // per layer: one render or A-buffer pass
    PartIndexImage image = measurement.Render(remaining);
    ++g.Renders;
    const std::vector<long> visible = image.CountPixels(n);
    std::vector<int> layer;
    int best = -1;
    double bestRatio = -1.0;
    for (int p : remaining)
    {
      const double ratio = static_cast<double>(visible[p]) / g.AlonePixels[p];
      g.VisiblePixels[p] = visible[p];
      g.VisibilityRatio[p] = ratio;
      if (ratio > parameters.VisibilityThreshold)
      {
        layer.push_back(p);
      }
      if (ratio > bestRatio)
      {
        bestRatio = ratio;
        best = p;
      }
    }
    if (layer.empty())
    {
      layer.push_back(best);
    }
    const int index = static_cast<int>(g.Layers.size());
    for (int p : layer)
    {
      g.Layer[p] = index;
    }
    g.Layers.push_back(layer);
    renders.push_back(std::move(image));
    remaining.erase(
      std::remove_if(remaining.begin(), remaining.end(), [&](int p) { return g.Layer[p] >= 0; }),
      remaining.end());
  }

  // Edges: for each pixel where P shows in its own layer's render, step towards the viewer
  // through the renders of the shallower layers; the first that shows another part there gives
  // P's direct occluder at that pixel (the parts of the layers between cover nothing there).
  for (int p = 0; p < n; ++p)
  {
    if (p % 8 == 0)
    {
      PollCancel(parameters.Cancel, "occlusion graph"); // a pass over the image per part
    }
    const int l = g.Layer[p];
    if (l <= 0 || g.VisiblePixels[p] == 0)
    {
      continue;
    }
    std::map<int, long> covered;
    const std::vector<int>& own = renders[l].Ids;
    for (size_t k = 0; k < own.size(); ++k)
    {
      if (own[k] != p)
      {
        continue;
      }
      for (int j = l - 1; j >= 0; --j)
      {
        const int q = renders[j].Ids[k];
        if (q != p)
        {
          ++covered[q];
          break;
        }
      }
    }
    for (const auto& c : covered)
    {
      if (c.first >= 0 && c.second > parameters.OccluderFraction * g.VisiblePixels[p])
      {
        g.Edges.push_back({ c.first, p, c.second });
      }
    }
  }
  std::sort(g.Edges.begin(), g.Edges.end(),
    [](const OcclusionEdge& a, const OcclusionEdge& b)
    { return a.Occluder != b.Occluder ? a.Occluder < b.Occluder : a.Occluded < b.Occluded; });
  return g;
}

long TargetPixels(VisibilityMeasurement& measurement, const std::vector<int>& targets)
{
  std::vector<int> valid;
  for (int t : targets)
  {
    if (t >= 0 && t < measurement.NumberOfParts() &&
      std::find(valid.begin(), valid.end(), t) == valid.end())
    {
      valid.push_back(t);
    }
  }
  if (valid.empty())
  {
    return 0;
  }
  const PartIndexImage image = measurement.Render(valid);
  return static_cast<long>(
    std::count_if(image.Ids.begin(), image.Ids.end(), [](int id) { return id >= 0; }));
}

ViewEnergy ComputeViewEnergy(const OcclusionGraph& graph, const std::vector<int>& targets,
  long targetPixels, long windowPixels)
{
  ViewEnergy e;
  e.TargetPixels = targetPixels;
  e.WindowPixels = std::max(1L, windowPixels);
  double occluders = 0.0;
  for (int t : targets)
  {
    occluders += static_cast<double>(graph.Ancestors(t).size());
  }
  e.MeanOccluders = targets.empty() ? 0.0 : occluders / targets.size();
  const double area = std::min<double>(e.TargetPixels, e.WindowPixels);
  e.Energy = 2.0 * e.MeanOccluders + (e.WindowPixels - area) / e.WindowPixels;
  // A view from which no target is seen at all cannot expose them.
  bool anySeen = false;
  for (int t : targets)
  {
    anySeen = anySeen || (t >= 0 && t < graph.NumberOfParts() && graph.AlonePixels[t] > 0);
  }
  if (!anySeen)
  {
    e.Energy = std::numeric_limits<double>::infinity();
  }
  return e;
}

int SelectView(const std::vector<ViewEnergy>& energies)
{
  int best = -1;
  for (size_t i = 0; i < energies.size(); ++i)
  {
    if (best < 0 || energies[i].Energy < energies[best].Energy)
    {
      best = static_cast<int>(i);
    }
  }
  return best;
}

std::vector<CandidateView> CandidateViews(
  const std::array<double, 6>& bounds, int sphereSamples, double viewAngle)
{
  const double c[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double radius = std::max(1e-9, 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz));
  const double distance = radius / std::sin(0.5 * viewAngle * M_PI / 180.0);
  std::vector<CandidateView> views;
  auto add = [&](const std::string& name, double x, double y, double z)
  {
    const double len = std::sqrt(x * x + y * y + z * z);
    x /= len;
    y /= len;
    z /= len;
    CandidateView v;
    v.Name = name;
    v.Camera.FocalPoint = { { c[0], c[1], c[2] } };
    v.Camera.Position = { { c[0] + distance * x, c[1] + distance * y, c[2] + distance * z } };
    // +Z up, unless looking along Z: then +Y (posterior to anterior reads upwards).
    v.Camera.ViewUp = std::abs(z) > 0.99 ? std::array<double, 3>{ { 0, 1, 0 } }
                                         : std::array<double, 3>{ { 0, 0, 1 } };
    v.Camera.ViewAngle = viewAngle;
    views.push_back(v);
  };
  // RAS: +Y anterior, +X right (the patient's), +Z superior.
  add("anterior", 0, 1, 0);
  add("posterior", 0, -1, 0);
  add("right", 1, 0, 0);
  add("left", -1, 0, 0);
  add("superior", 0, 0, 1);
  add("inferior", 0, 0, -1);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < sphereSamples; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / sphereSamples;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden * i + 0.4; // offset so no sample lands on a canonical axis
    char name[32];
    std::snprintf(name, sizeof name, "sphere-%02d", i + 1);
    add(name, r * std::cos(phi), r * std::sin(phi), z);
  }
  return views;
}

double GenericViewScore(const OcclusionGraph& graph, long modelPixels, long windowPixels)
{
  std::vector<int> all;
  for (int i = 0; i < graph.NumberOfParts(); ++i)
  {
    all.push_back(i);
  }
  return ComputeViewEnergy(graph, all, modelPixels, windowPixels).Energy;
}

} // namespace cw
