#include "cwCappedCut.h"

#include "cwInteractiveCut.h"
#include "cwResourceLimits.h"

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
  // the time limit) is cut on the interactive path.
  const std::vector<TriangleMesh> components = Components(part);
  if (components.size() > 1)
  {
    std::vector<CutResult> cuts;
    std::string why;
    for (size_t k = 0; k < components.size(); ++k)
    {
      CutResult r = Exact(components[k], volume, parameters);
      if (!r.Ok && parameters.Abort && parameters.Abort())
      {
        return r;
      }
      if (!r.Ok)
      {
        const std::string error = r.Error;
        r = CutPartInteractive(components[k], volume, parameters);
        if (!r.Ok)
        {
          r.Error = error + "; the interactive cut failed too: " + r.Error;
          return r;
        }
        why += (why.empty() ? "" : "; ") + std::string("component ") + std::to_string(k + 1) +
          " of " + std::to_string(components.size()) + ": " + error;
      }
      cuts.push_back(std::move(r));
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
