#include "cwCappedCut.h"

#include "cwInteractiveCut.h"
#include "cwResourceLimits.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace cw
{
namespace
{

/// The exact cut; a failure (not a cancel) as a result that is not Ok.
CutResult Exact(const TriangleMesh& part, const CuttingVolume& volume, const CutParameters& p)
{
  try
  {
    return CutPart(part, volume.Mesh, p);
  }
  catch (const Cancelled&)
  {
    throw; // Ctrl-C mid-cut: no stand-in, no output
  }
  catch (const std::exception& e)
  {
    CutResult r;
    r.Error = e.what();
    return r;
  }
}

/// The part's connected components (triangles sharing vertices), each with its own points.
std::vector<TriangleMesh> Components(const TriangleMesh& part)
{
  std::vector<int> parent(part.Points.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };
  for (const auto& t : part.Triangles)
  {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::vector<int> component(part.Points.size(), -1), local(part.Points.size(), -1);
  std::vector<TriangleMesh> out;
  for (const auto& t : part.Triangles)
  {
    const int root = find(t[0]);
    if (component[root] < 0)
    {
      component[root] = static_cast<int>(out.size());
      out.emplace_back();
    }
    TriangleMesh& m = out[component[root]];
    std::array<int, 3> n;
    for (int c = 0; c < 3; ++c)
    {
      if (local[t[c]] < 0)
      {
        local[t[c]] = static_cast<int>(m.Points.size());
        m.Points.push_back(part.Points[t[c]]);
      }
      n[c] = local[t[c]];
    }
    m.Triangles.push_back(n);
  }
  return out;
}

struct Box
{
  Eigen::Vector3d Lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d Hi = -Lo;
  bool Overlaps(const Box& o) const
  {
    return (this->Lo.array() <= o.Hi.array()).all() && (o.Lo.array() <= this->Hi.array()).all();
  }
};

Box BoxOf(const TriangleMesh& mesh)
{
  Box b;
  for (const Eigen::Vector3d& p : mesh.Points)
  {
    b.Lo = b.Lo.cwiseMin(p);
    b.Hi = b.Hi.cwiseMax(p);
  }
  return b;
}

/// The cuts of the components as one result: every remaining surface, then every cap.
CutResult Join(const std::vector<CutResult>& cuts)
{
  CutResult joined;
  joined.Ok = true;
  for (const unsigned char cap : { 0, 1 })
  {
    size_t offset = 0;
    for (const CutResult& r : cuts)
    {
      for (size_t k = 0; k < r.Mesh.Triangles.size(); ++k)
      {
        if (r.CutSurface[k] != cap)
        {
          continue;
        }
        const auto& t = r.Mesh.Triangles[k];
        joined.Mesh.Triangles.push_back({ { static_cast<int>(offset + t[0]),
          static_cast<int>(offset + t[1]), static_cast<int>(offset + t[2]) } });
        joined.CutSurface.push_back(cap);
      }
      offset += r.Mesh.Points.size();
    }
  }
  for (const CutResult& r : cuts)
  {
    joined.Mesh.Points.insert(joined.Mesh.Points.end(), r.Mesh.Points.begin(), r.Mesh.Points.end());
    joined.NumberOfCapTriangles += r.NumberOfCapTriangles;
  }
  return joined;
}

} // namespace

CutResult CutPartCapped(const TriangleMesh& part, const CuttingVolume& volume,
  const CutParameters& parameters, std::string* fallback, const InteractiveCutter* cutter)
{
  if (fallback)
  {
    fallback->clear();
  }
  CutResult exact = Exact(part, volume, parameters);
  if (exact.Ok || (parameters.Abort && parameters.Abort()))
  {
    return exact;
  }
  // Closed shells that overlap one another, appended as one part (CAD exports, atlases), are
  // each cut exactly, so each stays closed; a component that itself self-intersects (or past
  // the time limit) is cut on the interactive path. Components the volume's box misses are
  // kept as they are, and the others cut together in groups whose boxes do not overlap (one
  // corefinement per group, not per component: the atlas's tibia has 129). Where an open
  // component meets the volume the whole part is cut on the interactive path, as before: an
  // open surface has no closedness to keep, and its exact cut classifies caps by winding
  // numbers over all its triangles (11 s instead of 1 for the atlas's 137k-triangle
  // gastrocnemius).
  const std::vector<TriangleMesh> components = Components(part);
  bool closedWhereCut = components.size() > 1;
  const Box volumeBox = BoxOf(volume.Mesh);
  std::vector<Box> boxes;
  for (size_t k = 0; k < components.size() && closedWhereCut; ++k)
  {
    boxes.push_back(BoxOf(components[k]));
    closedWhereCut = !boxes.back().Overlaps(volumeBox) || IsClosedAndOriented(components[k]);
  }
  if (closedWhereCut)
  {
    std::vector<CutResult> cuts;
    std::vector<std::vector<size_t>> groups;
    std::vector<std::vector<Box>> groupBoxes;
    for (size_t k = 0; k < components.size(); ++k)
    {
      const Box& box = boxes[k];
      if (!box.Overlaps(volumeBox))
      {
        CutResult whole;
        whole.Ok = true;
        whole.Mesh = components[k];
        whole.CutSurface.assign(whole.Mesh.Triangles.size(), 0);
        cuts.push_back(std::move(whole));
        continue;
      }
      size_t g = 0;
      while (g < groups.size() &&
        std::any_of(groupBoxes[g].begin(), groupBoxes[g].end(),
          [&box](const Box& other) { return box.Overlaps(other); }))
      {
        ++g;
      }
      if (g == groups.size())
      {
        groups.emplace_back();
        groupBoxes.emplace_back();
      }
      groups[g].push_back(k);
      groupBoxes[g].push_back(box);
    }
    std::string why;
    auto cutOne = [&](size_t k) -> bool
    {
      CutResult r = Exact(components[k], volume, parameters);
      if (!r.Ok && !(parameters.Abort && parameters.Abort()))
      {
        const std::string error = r.Error;
        r = CutPartInteractive(components[k], volume, parameters);
        r.Error = r.Ok ? "" : error + "; the interactive cut failed too: " + r.Error;
        why += (why.empty() ? "" : "; ") + std::string("component ") + std::to_string(k + 1) +
          " of " + std::to_string(components.size()) + ": " + error;
      }
      const bool ok = r.Ok;
      cuts.push_back(std::move(r));
      return ok;
    };
    for (const std::vector<size_t>& group : groups)
    {
      // One group of every component: the whole part's cut again, refused; else try it whole.
      if (group.size() > 1 && groups.size() > 1)
      {
        TriangleMesh joined;
        for (size_t k : group)
        {
          const int offset = static_cast<int>(joined.Points.size());
          joined.Points.insert(
            joined.Points.end(), components[k].Points.begin(), components[k].Points.end());
          for (const auto& t : components[k].Triangles)
          {
            joined.Triangles.push_back({ { t[0] + offset, t[1] + offset, t[2] + offset } });
          }
        }
        CutResult r = Exact(joined, volume, parameters);
        if (r.Ok)
        {
          cuts.push_back(std::move(r));
          continue;
        }
        if (parameters.Abort && parameters.Abort())
        {
          return r;
        }
      }
      for (size_t k : group) // one at a time: the one refused goes the interactive way
      {
        if (!cutOne(k))
        {
          return cuts.back();
        }
      }
    }
    if (fallback)
    {
      *fallback = why;
    }
    return Join(cuts);
  }
  CutResult interactive =
    cutter ? cutter->Cut(volume, parameters) : CutPartInteractive(part, volume, parameters);
  if (!interactive.Ok)
  {
    interactive.Error = exact.Error + "; the interactive cut failed too: " + interactive.Error;
    return interactive;
  }
  if (fallback)
  {
    *fallback = exact.Error;
  }
  return interactive;
}

} // namespace cw
