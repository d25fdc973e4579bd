#include "cwAutomaticWindow.h"

#include "cwModel.h"
#include "cwViewRays.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace cw
{
namespace
{

/// A binary image of the ray grid.
struct Mask
{
  int W = 0, H = 0;
  std::vector<char> On;
  Mask(int w, int h)
    : W(w)
    , H(h)
    , On(static_cast<size_t>(w) * h, 0)
  {
  }
  bool At(int x, int y) const { return x >= 0 && y >= 0 && x < W && y < H && On[y * W + x]; }
};

Mask Dilate(const Mask& m, int r, bool erode)
{
  Mask out(m.W, m.H);
  for (int y = 0; y < m.H; ++y)
  {
    for (int x = 0; x < m.W; ++x)
    {
      bool any = false, all = true;
      for (int dy = -r; dy <= r; ++dy)
      {
        for (int dx = -r; dx <= r; ++dx)
        {
          if (dx * dx + dy * dy > r * r)
          {
            continue;
          }
          const bool v = m.At(x + dx, y + dy);
          any = any || v;
          all = all && v;
        }
      }
      out.On[y * m.W + x] = erode ? all : any;
    }
  }
  return out;
}

/// Fills the holes: cells off that the border cannot reach through cells off.
void FillHoles(Mask& m)
{
  std::vector<char> outside(m.On.size(), 0);
  std::vector<int> stack;
  for (int x = 0; x < m.W; ++x)
  {
    stack.push_back(x);
    stack.push_back((m.H - 1) * m.W + x);
  }
  for (int y = 0; y < m.H; ++y)
  {
    stack.push_back(y * m.W);
    stack.push_back(y * m.W + m.W - 1);
  }
  while (!stack.empty())
  {
    const int c = stack.back();
    stack.pop_back();
    if (m.On[c] || outside[c])
    {
      continue;
    }
    outside[c] = 1;
    const int x = c % m.W, y = c / m.W;
    if (x > 0)
      stack.push_back(c - 1);
    if (x + 1 < m.W)
      stack.push_back(c + 1);
    if (y > 0)
      stack.push_back(c - m.W);
    if (y + 1 < m.H)
      stack.push_back(c + m.W);
  }
  for (size_t c = 0; c < m.On.size(); ++c)
  {
    m.On[c] = !outside[c];
  }
}

int CountComponents(const Mask& m)
{
  std::vector<char> seen(m.On.size(), 0);
  int count = 0;
  std::vector<int> stack;
  for (size_t start = 0; start < m.On.size(); ++start)
  {
    if (!m.On[start] || seen[start])
    {
      continue;
    }
    ++count;
    stack.push_back(static_cast<int>(start));
    seen[start] = 1;
    while (!stack.empty())
    {
      const int c = stack.back();
      stack.pop_back();
      const int x = c % m.W, y = c / m.W;
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          if (m.At(x + dx, y + dy) && !seen[(y + dy) * m.W + x + dx])
          {
            seen[(y + dy) * m.W + x + dx] = 1;
            stack.push_back((y + dy) * m.W + x + dx);
          }
        }
      }
    }
  }
  return count;
}

/// The cells inside the convex hull of the cells on (Andrew's monotone chain).
Mask Hull(const Mask& m)
{
  std::vector<std::array<double, 2>> p;
  for (int y = 0; y < m.H; ++y)
  {
    for (int x = 0; x < m.W; ++x)
    {
      if (m.At(x, y))
      {
        p.push_back({ { double(x), double(y) } });
      }
    }
  }
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                 const std::array<double, 2>& b)
  { return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]); };
  std::sort(p.begin(), p.end());
  std::vector<std::array<double, 2>> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  h.resize(k > 1 ? k - 1 : k);
  Mask out(m.W, m.H);
  for (int y = 0; y < m.H; ++y)
  {
    for (int x = 0; x < m.W; ++x)
    {
      bool inside = h.size() >= 3;
      for (size_t i = 0; inside && i < h.size(); ++i)
      {
        inside = cross(h[i], h[(i + 1) % h.size()], { { double(x), double(y) } }) >= -1e-9;
      }
      out.On[y * m.W + x] = inside || m.At(x, y);
    }
  }
  return out;
}

/// The longest closed loop of the region's boundary cracks, as the inside cell of each crack
/// (counter-clockwise with y up).
std::vector<int> TraceBoundary(const Mask& m)
{
  struct Crack
  {
    std::pair<int, int> From, To;
    int Cell;
  };
  std::vector<Crack> cracks;
  std::multimap<std::pair<int, int>, int> from;
  for (int y = 0; y < m.H; ++y)
  {
    for (int x = 0; x < m.W; ++x)
    {
      if (!m.At(x, y))
      {
        continue;
      }
      const int c = y * m.W + x;
      if (!m.At(x, y - 1))
        cracks.push_back({ { x, y }, { x + 1, y }, c });
      if (!m.At(x + 1, y))
        cracks.push_back({ { x + 1, y }, { x + 1, y + 1 }, c });
      if (!m.At(x, y + 1))
        cracks.push_back({ { x + 1, y + 1 }, { x, y + 1 }, c });
      if (!m.At(x - 1, y))
        cracks.push_back({ { x, y + 1 }, { x, y }, c });
    }
  }
  for (size_t i = 0; i < cracks.size(); ++i)
  {
    from.emplace(cracks[i].From, static_cast<int>(i));
  }
  std::vector<char> used(cracks.size(), 0);
  std::vector<int> best;
  for (size_t start = 0; start < cracks.size(); ++start)
  {
    if (used[start])
    {
      continue;
    }
    std::vector<int> loop;
    int e = static_cast<int>(start);
    while (e >= 0 && !used[e])
    {
      used[e] = 1;
      loop.push_back(cracks[e].Cell);
      int next = -1;
      auto range = from.equal_range(cracks[e].To);
      for (auto it = range.first; it != range.second; ++it)
      {
        if (!used[it->second])
        {
          next = it->second;
          break;
        }
      }
      e = next;
    }
    if (loop.size() > best.size())
    {
      best = std::move(loop);
    }
  }
  return best;
}

} // namespace

AutomaticWindowResult AutomaticWindowCurve(vtkPartitionedDataSetCollection* model, int shell,
  const CameraParameters& camera, const AutomaticWindowParameters& parameters)
{
  AutomaticWindowResult result;
  if (!model || shell < 0 || shell >= static_cast<int>(GetNumberOfParts(model)))
  {
    result.Error = "no such part (index " + std::to_string(shell) + ")";
    return result;
  }
  const std::string name = GetPartName(model, shell);
  const int width = std::clamp(parameters.Width, 8, 4096);
  const int height = std::clamp(parameters.Height, 8, 4096);
  const int stride = std::clamp(parameters.Stride, 1, 64);
  const int gw = (width - stride / 2 + stride - 1) / stride;
  const int gh = (height - stride / 2 + stride - 1) / stride;
  const ModelRayCaster caster(model);
  const std::vector<ViewRay> rays = caster.CastGrid(camera, width, height, stride);

  Mask occluding(gw, gh);
  std::vector<Eigen::Vector3d> shellPoint(static_cast<size_t>(gw) * gh);
  std::vector<double> spread(shellPoint.size(), 0.0); ///< model distance between rays there
  std::vector<char> onShell(shellPoint.size(), 0);
  for (const ViewRay& ray : rays)
  {
    const int x = ray.X / stride, y = ray.Y / stride;
    if (x < 0 || y < 0 || x >= gw || y >= gh)
    {
      continue;
    }
    const size_t c = static_cast<size_t>(y) * gw + x;
    bool seenShell = false;
    for (const RayHit& h : ray.Hits)
    {
      if (h.Part == shell)
      {
        if (!seenShell)
        {
          shellPoint[c] = h.Point;
          spread[c] = ray.SpacingAt(h.T);
          onShell[c] = 1;
          ++result.ShellRays;
        }
        seenShell = true;
      }
      else if (seenShell)
      {
        occluding.On[c] = 1;
        ++result.OccludingRays;
        break;
      }
    }
  }
  if (result.OccludingRays == 0)
  {
    result.Error = result.ShellRays == 0
      ? "part '" + name + "' is not in view"
      : "part '" + name + "' hides no other part in this view: no window to cut";
    return result;
  }
  const int closing = std::clamp(parameters.ClosingRadius, 0, 64);
  Mask region = Dilate(Dilate(occluding, closing, false), closing, true);
  // Closing keeps every occluding ray in the region (erosion cannot remove what the dilation
  // of an on cell covers), but a border cell may be lost: add them back.
  for (size_t c = 0; c < region.On.size(); ++c)
  {
    region.On[c] = region.On[c] || occluding.On[c];
  }
  FillHoles(region);
  result.Regions = CountComponents(region);
  if (result.Regions > 1)
  {
    region = Hull(region);
  }
  region = Dilate(region, std::clamp(parameters.DilationRadius, 0, 64), false);

  // The boundary, lifted: each crack's inside cell at its first crossing of the shell; a cell
  // past the shell's outline (the region is closed and dilated) at the depth of the nearest
  // cell that has one, moved across the view to its own place.
  std::vector<int> nearest(shellPoint.size(), -1);
  std::vector<int> queue;
  for (size_t c = 0; c < onShell.size(); ++c)
  {
    if (onShell[c])
    {
      nearest[c] = static_cast<int>(c);
      queue.push_back(static_cast<int>(c));
    }
  }
  for (size_t head = 0; head < queue.size(); ++head)
  {
    const int c = queue[head], x = c % gw, y = c / gw;
    const int next[4][2] = { { x - 1, y }, { x + 1, y }, { x, y - 1 }, { x, y + 1 } };
    for (const auto& q : next)
    {
      if (q[0] >= 0 && q[1] >= 0 && q[0] < gw && q[1] < gh && nearest[q[1] * gw + q[0]] < 0)
      {
        nearest[q[1] * gw + q[0]] = nearest[c];
        queue.push_back(q[1] * gw + q[0]);
      }
    }
  }
  const Eigen::Vector3d position(camera.Position[0], camera.Position[1], camera.Position[2]);
  const Eigen::Vector3d forward =
    (Eigen::Vector3d(camera.FocalPoint[0], camera.FocalPoint[1], camera.FocalPoint[2]) - position)
      .normalized();
  const Eigen::Vector3d right =
    forward.cross(Eigen::Vector3d(camera.ViewUp[0], camera.ViewUp[1], camera.ViewUp[2]))
      .normalized();
  const Eigen::Vector3d up = right.cross(forward);
  std::vector<Eigen::Vector3d> curve;
  int last = -1;
  for (int c : TraceBoundary(region))
  {
    if (c != last && nearest[c] >= 0)
    {
      const int n = nearest[c];
      curve.push_back(
        shellPoint[n] + spread[n] * ((c % gw - n % gw) * right + (c / gw - n / gw) * up));
    }
    last = c;
  }
  while (curve.size() > 1 && (curve.front() - curve.back()).norm() == 0.0)
  {
    curve.pop_back();
  }
  if (curve.size() < 3)
  {
    result.Error = "the boundary of the region part '" + name +
      "' occludes does not lie on the part in this view";
    return result;
  }
  const int n = std::clamp(parameters.CurvePoints, 8, 4096);
  if (static_cast<int>(curve.size()) > n)
  {
    std::vector<Eigen::Vector3d> resampled;
    for (int k = 0; k < n; ++k)
    {
      resampled.push_back(curve[static_cast<size_t>(k) * curve.size() / n]);
    }
    curve.swap(resampled);
  }
  result.Curve = std::move(curve);
  result.Ok = true;
  return result;
}

} // namespace cw
