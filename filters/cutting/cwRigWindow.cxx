#include "cwRigWindow.h"

#include "cwFourSidedWindow.h"
#include "cwRigModel.h"
#include "cwWindowCut.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <cstdint>
#include <list>
#include <mutex>

namespace cw
{

namespace
{

std::vector<Eigen::Vector3d> CurvePoints(const RigWindow& w)
{
  std::vector<Eigen::Vector3d> out;
  out.reserve(w.Curve.Points.size());
  for (const auto& p : w.Curve.Points)
  {
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

/// FNV-1a over bytes.
struct Hash
{
  std::uint64_t Value = 1469598103934665603ull;
  void Add(const void* data, size_t size)
  {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i)
    {
      this->Value = (this->Value ^ b[i]) * 1099511628211ull;
    }
  }
  template <typename T>
  void Add(const T& v)
  {
    this->Add(&v, sizeof v);
  }
};

std::uint64_t MeshHash(const TriangleMesh& mesh)
{
  Hash h;
  const size_t n = mesh.Points.size(), t = mesh.Triangles.size();
  h.Add(n);
  h.Add(t);
  for (const auto& p : mesh.Points)
  {
    h.Add(p.data(), 3 * sizeof(double));
  }
  for (const auto& tri : mesh.Triangles)
  {
    h.Add(tri.data(), 3 * sizeof(int));
  }
  return h.Value;
}

std::uint64_t WindowHash(const RigWindow& w)
{
  Hash h;
  for (const auto& p : w.Curve.Points)
  {
    h.Add(p.data(), 3 * sizeof(double));
  }
  h.Add(w.Curve.FourSided);
  h.Add(w.Curve.Corners.data(), 4 * sizeof(int));
  h.Add(w.Direction.data(), 3 * sizeof(double));
  h.Add(w.Offset);
  h.Add(static_cast<double>(w.Erosion));
  return h.Value;
}

} // namespace

RigWindowCut::RigWindowCut(const RigPart& part, const TriangleMesh& shell)
{
  if (!part.HasWindow)
  {
    this->ErrorText = "part '" + part.Name + "' has no window mapping in the rig";
    return;
  }
  if (shell.Triangles.empty())
  {
    this->ErrorText = "part '" + part.Name + "' has no triangles for its window";
    return;
  }
  const RigWindow& w = part.Window;
  const std::vector<Eigen::Vector3d> curve = CurvePoints(w);
  if (w.Curve.FourSided)
  {
    FourSidedWindowParameters parameters;
    parameters.Offset = w.Offset;
    parameters.Region = w.Erosion == RigWindow::Surface ? FourSidedWindowParameters::Surface
      : w.Erosion == RigWindow::Planar                  ? FourSidedWindowParameters::Planar
                                                        : FourSidedWindowParameters::Auto;
    this->FourSidedImpl =
      std::make_unique<FourSidedWindow>(shell, curve, w.Curve.Corners, parameters);
    if (!this->FourSidedImpl->IsValid())
    {
      this->ErrorText =
        "the four-sided window of part '" + part.Name + "': " + this->FourSidedImpl->Error();
    }
    return;
  }
  FreeformWindowParameters parameters;
  parameters.Offset = w.Offset;
  parameters.Erosion = w.Erosion == RigWindow::Surface ? FreeformWindowParameters::Surface
    : w.Erosion == RigWindow::Planar                   ? FreeformWindowParameters::Planar
                                                       : FreeformWindowParameters::Auto;
  parameters.Direction = Eigen::Vector3d(w.Direction[0], w.Direction[1], w.Direction[2]);
  this->FreeformImpl = std::make_unique<FreeformWindow>(shell, curve, parameters);
  if (!this->FreeformImpl->IsValid())
  {
    this->ErrorText = "the window's bounding curve encloses no area on part '" + part.Name + "'";
  }
}

RigWindowCut::~RigWindowCut() = default;

bool RigWindowCut::IsValid() const
{
  return this->ErrorText.empty();
}

const std::string& RigWindowCut::Error() const
{
  return this->ErrorText;
}

bool RigWindowCut::IsFourSided() const
{
  return this->FourSidedImpl != nullptr;
}

double RigWindowCut::Erosion(const ParameterRange& range)
{
  if (!(range.U1 > range.U0))
  {
    return 1.0;
  }
  return std::clamp(range.U0 + (1.0 - range.U1), 0.0, 1.0);
}

std::vector<Eigen::Vector3d> RigWindowCut::Boundary(const ParameterRange& range) const
{
  if (!this->IsValid())
  {
    return {};
  }
  if (this->FourSidedImpl)
  {
    return this->FourSidedImpl->Boundary(range);
  }
  const double u = Erosion(range);
  return u >= 1.0 ? std::vector<Eigen::Vector3d>{} : this->FreeformImpl->Boundary(u);
}

CuttingVolume RigWindowCut::Volume(const ParameterRange& range) const
{
  if (!this->IsValid())
  {
    return {};
  }
  if (this->FourSidedImpl)
  {
    return this->FourSidedImpl->Volume(range);
  }
  const double u = Erosion(range);
  return u >= 1.0 ? CuttingVolume{} : this->FreeformImpl->Volume(u);
}

const FreeformWindow* RigWindowCut::Freeform() const
{
  return this->FreeformImpl.get();
}

const FourSidedWindow* RigWindowCut::FourSided() const
{
  return this->FourSidedImpl.get();
}

std::shared_ptr<const RigWindowCut> CachedRigWindow(const RigPart& part, vtkPolyData* mesh)
{
  struct Entry
  {
    const vtkPolyData* Mesh; ///< the mesh object last seen with this content
    vtkMTimeType Time;       ///< its MTime then
    std::uint64_t MeshKey, WindowKey;
    std::shared_ptr<const RigWindowCut> Window;
  };
  static std::mutex lock;
  static std::list<Entry> cache; // most recent first
  const std::uint64_t windowKey = WindowHash(part.Window);
  const vtkMTimeType time = mesh ? mesh->GetMTime() : 0;
  std::lock_guard<std::mutex> guard(lock);
  // Fast path (a drag): the same mesh object, unmodified since.
  for (auto it = cache.begin(); it != cache.end(); ++it)
  {
    if (mesh && it->Mesh == mesh && it->Time == time && it->WindowKey == windowKey)
    {
      cache.splice(cache.begin(), cache, it);
      return cache.front().Window;
    }
  }
  const TriangleMesh shell = mesh ? ToTriangleMesh(mesh) : TriangleMesh{};
  const std::uint64_t meshKey = MeshHash(shell);
  for (auto it = cache.begin(); it != cache.end(); ++it)
  {
    if (it->MeshKey == meshKey && it->WindowKey == windowKey)
    {
      it->Mesh = mesh;
      it->Time = time;
      cache.splice(cache.begin(), cache, it);
      return cache.front().Window;
    }
  }
  // Built under the lock: a four-sided grid takes seconds, and two callers asking for the same
  // window at once (the studio's preview and its pipeline) should not both build it.
  auto window = std::make_shared<const RigWindowCut>(part, shell);
  if (!part.HasWindow)
  {
    return window; // not cached
  }
  cache.push_front(Entry{ mesh, time, meshKey, windowKey, window });
  constexpr size_t Capacity = 8;
  while (cache.size() > Capacity)
  {
    cache.pop_back();
  }
  return window;
}

} // namespace cw
