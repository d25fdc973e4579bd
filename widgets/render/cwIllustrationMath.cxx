#include "cwIllustrationMath.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace cw
{

namespace
{
/// The q-quantile (0..1) of v, reordering it; v not empty.
double Quantile(std::vector<float>& v, double q)
{
  const size_t k = static_cast<size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}
} // namespace

double FeatureScale(const std::vector<std::array<float, 3>>& edges, double modelSize)
{
  std::vector<float> c;
  c.reserve(edges.size());
  for (const std::array<float, 3>& e : edges)
  {
    const double l = std::sqrt(double(e[0]) * e[0] + double(e[1]) * e[1] + double(e[2]) * e[2]);
    if (std::isfinite(l))
    {
      c.push_back(static_cast<float>(l));
    }
  }
  if (c.empty())
  {
    return 0.0;
  }
  const double median = Quantile(c, 0.5);
  if (!(Quantile(c, 0.95) <= MaxEdgeSpread * median))
  {
    return 0.0;
  }
  double scale = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    c.clear();
    for (const std::array<float, 3>& e : edges)
    {
      if (std::isfinite(e[axis]))
      {
        c.push_back(std::abs(e[axis]));
      }
    }
    if (c.empty())
    {
      continue;
    }
    scale = std::max(scale, Quantile(c, 0.95));
  }
  return modelSize > 0 ? std::min(scale, MaxScaleFraction * modelSize) : scale;
}

double EdgeShadowGamma(double dImg, double dDepth, double imageRadius, double depthRange,
  double sMin, double sMax, double tMin, double tMax)
{
  if (!(imageRadius > 0) || !(dImg < imageRadius))
  {
    return 0.0;
  }
  dImg = std::max(dImg, 0.0);
  const double alpha = depthRange > 0 ? std::clamp(std::abs(dDepth) / depthRange, 0.0, 1.0) : 1.0;
  const double s = (1 - alpha) * sMax + alpha * sMin;
  const double t = (1 - alpha) * tMax + alpha * tMin;
  return s * std::pow(std::abs(imageRadius - dImg) / imageRadius, t);
}

double EdgeShadowGamma(double dImg, double dDepth, const EdgeShadowStyle& style, double modelSize)
{
  return EdgeShadowGamma(dImg, dDepth, style.ImageRadius, style.DepthFraction * modelSize,
    style.SMin, style.SMax, style.TMin, style.TMax);
}

std::vector<long> PartIdImage::CountPixels(int numberOfParts) const
{
  std::vector<long> counts(std::max(numberOfParts, 0), 0);
  for (int id : this->Ids)
  {
    if (id >= 0 && id < numberOfParts)
    {
      ++counts[id];
    }
  }
  return counts;
}

std::vector<LabelAnchor> ChooseLabelAnchors(const PartIdImage& ids, const std::vector<int>& parts)
{
  const int w = ids.Width, h = ids.Height;
  std::vector<LabelAnchor> anchors(parts.size());
  for (size_t k = 0; k < parts.size(); ++k)
  {
    anchors[k].Part = parts[k];
  }
  if (w <= 0 || h <= 0 || ids.Ids.size() != static_cast<size_t>(w) * h)
  {
    return anchors;
  }
  // 3-4 chamfer distance to the nearest pixel of another part, the background or the border.
  const float inf = std::numeric_limits<float>::max() / 4;
  std::vector<float> dist(ids.Ids.size(), inf);
  auto idx = [w](int x, int y) { return static_cast<size_t>(y) * w + x; };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const int id = ids.At(x, y);
      if (id < 0)
      {
        dist[idx(x, y)] = 0;
        continue;
      }
      const bool edge = x == 0 || y == 0 || x == w - 1 || y == h - 1 || ids.At(x - 1, y) != id ||
        ids.At(x + 1, y) != id || ids.At(x, y - 1) != id || ids.At(x, y + 1) != id;
      dist[idx(x, y)] = edge ? 3.0f : inf;
    }
  }
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      float& d = dist[idx(x, y)];
      if (x > 0)
        d = std::min(d, dist[idx(x - 1, y)] + 3);
      if (y > 0)
      {
        d = std::min(d, dist[idx(x, y - 1)] + 3);
        if (x > 0)
          d = std::min(d, dist[idx(x - 1, y - 1)] + 4);
        if (x + 1 < w)
          d = std::min(d, dist[idx(x + 1, y - 1)] + 4);
      }
    }
  }
  for (int y = h - 1; y >= 0; --y)
  {
    for (int x = w - 1; x >= 0; --x)
    {
      float& d = dist[idx(x, y)];
      if (x + 1 < w)
        d = std::min(d, dist[idx(x + 1, y)] + 3);
      if (y + 1 < h)
      {
        d = std::min(d, dist[idx(x, y + 1)] + 3);
        if (x + 1 < w)
          d = std::min(d, dist[idx(x + 1, y + 1)] + 4);
        if (x > 0)
          d = std::min(d, dist[idx(x - 1, y + 1)] + 4);
      }
    }
  }
  // Best pixel per part in one sweep.
  int maxPart = -1;
  for (int p : parts)
  {
    maxPart = std::max(maxPart, p);
  }
  std::vector<float> best(maxPart + 1, -1.0f);
  std::vector<size_t> bestAt(maxPart + 1, 0);
  std::vector<long> count(maxPart + 1, 0);
  for (size_t i = 0; i < ids.Ids.size(); ++i)
  {
    const int id = ids.Ids[i];
    if (id < 0 || id > maxPart)
    {
      continue;
    }
    ++count[id];
    if (dist[i] > best[id])
    {
      best[id] = dist[i];
      bestAt[id] = i;
    }
  }
  for (LabelAnchor& a : anchors)
  {
    if (a.Part < 0 || a.Part > maxPart || count[a.Part] == 0)
    {
      continue;
    }
    a.VisiblePixels = count[a.Part];
    a.X = static_cast<double>(bestAt[a.Part] % w) + 0.5;
    a.Y = static_cast<double>(bestAt[a.Part] / w) + 0.5;
    a.Depth = best[a.Part] / 3.0;
  }
  return anchors;
}

bool SilhouetteProfile::Empty() const
{
  return std::all_of(this->MinX.begin(), this->MinX.end(), [](int v) { return v < 0; });
}

SilhouetteProfile ComputeSilhouetteProfile(const PartIdImage& ids)
{
  SilhouetteProfile p;
  p.MinX.assign(std::max(ids.Height, 0), -1);
  p.MaxX.assign(std::max(ids.Height, 0), -1);
  for (int y = 0; y < ids.Height; ++y)
  {
    for (int x = 0; x < ids.Width; ++x)
    {
      if (ids.At(x, y) >= 0)
      {
        if (p.MinX[y] < 0)
        {
          p.MinX[y] = x;
        }
        p.MaxX[y] = x;
      }
    }
  }
  return p;
}

namespace
{

double Cross(double ax, double ay, double bx, double by, double cx, double cy)
{
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/// Positions c_0 <= ... (sorted desired y) with c_{i+1} - c_i >= pitch, within [lo, hi],
/// minimising sum (c_i - y_i)^2: isotonic regression (pool adjacent violators) on
/// y_i - i pitch, then clamping, which keeps it optimal.
std::vector<double> StackPositions(const std::vector<double>& y, double pitch, double lo, double hi)
{
  const size_t n = y.size();
  std::vector<double> value;
  std::vector<size_t> size;
  for (size_t i = 0; i < n; ++i)
  {
    value.push_back(y[i] - static_cast<double>(i) * pitch);
    size.push_back(1);
    while (value.size() > 1 && value[value.size() - 2] > value.back())
    {
      const double v = value.back();
      const size_t s = size.back();
      value.pop_back();
      size.pop_back();
      value.back() = (value.back() * size.back() + v * s) / (size.back() + s);
      size.back() += s;
    }
  }
  std::vector<double> c;
  const double uHi = hi - (n > 0 ? static_cast<double>(n - 1) * pitch : 0.0);
  for (size_t b = 0; b < value.size(); ++b)
  {
    for (size_t k = 0; k < size[b]; ++k)
    {
      const double u = std::max(lo, std::min(value[b], uHi));
      c.push_back(u + static_cast<double>(c.size()) * pitch);
    }
  }
  return c;
}

} // namespace

bool SegmentsCross(
  double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy)
{
  const double d1 = Cross(cx, cy, dx, dy, ax, ay);
  const double d2 = Cross(cx, cy, dx, dy, bx, by);
  const double d3 = Cross(ax, ay, bx, by, cx, cy);
  const double d4 = Cross(ax, ay, bx, by, dx, dy);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

std::array<double, 2> LeaderEnd(const LabelPlacement& lp, double ax, double ay)
{
  if (ax >= lp.X && ax <= lp.X + lp.Width && ay >= lp.Y && ay <= lp.Y + lp.Height)
  {
    return { lp.LeaderX, lp.LeaderY }; // the anchor under the label: the layout's leader
  }
  if (ax < lp.X)
  {
    return { lp.X, lp.LeaderY };
  }
  if (ax > lp.X + lp.Width)
  {
    return { lp.X + lp.Width, lp.LeaderY };
  }
  return { ax, ay < lp.Y ? lp.Y : lp.Y + lp.Height };
}

int SegmentPixelsOnParts(
  const PartIdImage& ids, const std::vector<int>& parts, double ax, double ay, double bx, double by)
{
  const double length = std::hypot(bx - ax, by - ay);
  const int steps = std::max(1, static_cast<int>(std::ceil(length)));
  int count = 0, lastX = -1, lastY = -1;
  for (int i = 0; i <= steps; ++i)
  {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::floor(ax + t * (bx - ax)));
    const int y = static_cast<int>(std::floor(ay + t * (by - ay)));
    if ((x == lastX && y == lastY) || x < 0 || y < 0 || x >= ids.Width || y >= ids.Height)
    {
      continue;
    }
    lastX = x;
    lastY = y;
    const int id = ids.At(x, y);
    if (id >= 0 && std::find(parts.begin(), parts.end(), id) != parts.end())
    {
      ++count;
    }
  }
  return count;
}

bool LabelsOverlap(const LabelPlacement& a, const LabelPlacement& b)
{
  const double eps = 1e-9;
  return a.X + a.Width > b.X + eps && b.X + b.Width > a.X + eps && a.Y + a.Height > b.Y + eps &&
    b.Y + b.Height > a.Y + eps;
}

std::vector<LabelPlacement> LayoutLabels(const std::vector<LabelRequest>& requests,
  const SilhouetteProfile* profile, const LabelLayoutParameters& par)
{
  const size_t n = requests.size();
  std::vector<LabelPlacement> out(n);
  if (n == 0)
  {
    return out;
  }
  double hMax = 0, wMax = 0;
  for (const LabelRequest& r : requests)
  {
    hMax = std::max(hMax, r.Height);
    wMax = std::max(wMax, r.Width);
  }
  const double pitch = hMax + par.Spacing;
  const double lo = par.Margin + 0.5 * hMax, hi = par.ImageHeight - par.Margin - 0.5 * hMax;
  const size_t capacity =
    hi >= lo ? static_cast<size_t>(std::floor((hi - lo) / pitch + 1e-9)) + 1 : 0;
  // Requests beyond two full columns stay unplaced (the caller orders by priority).
  const size_t m = std::min(n, 2 * capacity);
  if (m == 0)
  {
    return out;
  }

  // The silhouette's horizontal extent, per row and overall.
  int rows = profile ? static_cast<int>(profile->MinX.size()) : 0;
  double silMin = std::numeric_limits<double>::max(), silMax = -silMin;
  if (profile)
  {
    for (int y = 0; y < rows; ++y)
    {
      if (profile->MinX[y] >= 0)
      {
        silMin = std::min(silMin, double(profile->MinX[y]));
        silMax = std::max(silMax, double(profile->MaxX[y]) + 1);
      }
    }
  }
  if (silMin > silMax)
  {
    for (size_t i = 0; i < m; ++i)
    {
      silMin = std::min(silMin, requests[i].AnchorX);
      silMax = std::max(silMax, requests[i].AnchorX);
    }
    rows = 0;
  }

  // Columns: by anchor x, balanced so neither holds more than it can.
  std::vector<size_t> byX(m);
  std::iota(byX.begin(), byX.end(), 0);
  std::stable_sort(byX.begin(), byX.end(),
    [&](size_t a, size_t b) { return requests[a].AnchorX < requests[b].AnchorX; });
  const double centre = 0.5 * (silMin + silMax);
  size_t k = 0;
  while (k < m && requests[byX[k]].AnchorX < centre)
  {
    ++k;
  }
  k = std::max(std::min(k, capacity), m > capacity ? m - capacity : size_t(0));
  double split = centre;
  if (k > 0 && k < m)
  {
    split = 0.5 * (requests[byX[k - 1]].AnchorX + requests[byX[k]].AnchorX);
  }

  // A request with a side goes to that column; a column over its capacity then gives its
  // free members nearest the split to the other, and drops its last requests (by priority)
  // if only requests bound to it are left.
  std::vector<size_t> columns[2];
  for (size_t i = 0; i < m; ++i)
  {
    const size_t r = byX[i];
    const int side =
      requests[r].Side == 0 || requests[r].Side == 1 ? requests[r].Side : (i < k ? 0 : 1);
    columns[side].push_back(r);
  }
  for (int side = 0; side < 2; ++side)
  {
    std::vector<size_t>& column = columns[side];
    while (column.size() > capacity)
    {
      auto freeNearest = column.end();
      for (auto it = column.begin(); it != column.end(); ++it)
      {
        if (requests[*it].Side != side &&
          (freeNearest == column.end() ||
            (side == 0 ? requests[*it].AnchorX > requests[*freeNearest].AnchorX
                       : requests[*it].AnchorX < requests[*freeNearest].AnchorX)))
        {
          freeNearest = it;
        }
      }
      if (freeNearest != column.end() && columns[1 - side].size() < capacity)
      {
        columns[1 - side].push_back(*freeNearest);
        column.erase(freeNearest);
      }
      else
      {
        column.erase(std::max_element(column.begin(), column.end()));
      }
    }
  }

  // Slots: (leader x, centre y) per column.
  struct Slot
  {
    bool Left;
    double X, Y;
  };
  std::vector<Slot> slots;
  std::vector<size_t> assigned; // request per slot
  auto bandExtent = [&](double yc, bool left)
  {
    // Silhouette extent in the rows the label spans (and a little more), else overall.
    double best = left ? std::numeric_limits<double>::max() : -std::numeric_limits<double>::max();
    const int y0 = std::max(0, static_cast<int>(std::floor(yc - pitch)));
    const int y1 = std::min(rows - 1, static_cast<int>(std::ceil(yc + pitch)));
    for (int y = y0; y <= y1; ++y)
    {
      if (profile->MinX[y] >= 0)
      {
        best = left ? std::min(best, double(profile->MinX[y]))
                    : std::max(best, double(profile->MaxX[y]) + 1);
      }
    }
    if (best == std::numeric_limits<double>::max() || best == -std::numeric_limits<double>::max())
    {
      best = left ? silMin : silMax;
    }
    return best;
  };
  for (int side = 0; side < 2; ++side)
  {
    const bool left = side == 0;
    std::vector<size_t> members = columns[side];
    std::stable_sort(members.begin(), members.end(),
      [&](size_t a, size_t b) { return requests[a].AnchorY < requests[b].AnchorY; });
    std::vector<double> desired;
    for (size_t r : members)
    {
      desired.push_back(requests[r].AnchorY);
    }
    const std::vector<double> ys = StackPositions(desired, pitch, lo, hi);
    for (size_t i = 0; i < members.size(); ++i)
    {
      double x;
      if (left)
      {
        x = (rows > 0 ? bandExtent(ys[i], true) : silMin) - par.Gap;
        x = std::min(std::max(x, par.Margin + wMax), split);
      }
      else
      {
        x = (rows > 0 ? bandExtent(ys[i], false) : silMax) + par.Gap;
        x = std::max(std::min(x, par.ImageWidth - par.Margin - wMax), split);
      }
      slots.push_back({ left, x, ys[i] });
      assigned.push_back(members[i]);
    }
  }

  // Exchange labels between slots while two leaders cross: each exchange of crossing segments
  // strictly shortens the total leader length, so this ends; the cap is a safety net only.
  auto crosses = [&](size_t i, size_t j)
  {
    const LabelRequest& a = requests[assigned[i]];
    const LabelRequest& b = requests[assigned[j]];
    return SegmentsCross(
      a.AnchorX, a.AnchorY, slots[i].X, slots[i].Y, b.AnchorX, b.AnchorY, slots[j].X, slots[j].Y);
  };
  const size_t cap = 100 * m * m + 100;
  size_t swaps = 0;
  bool changed = true;
  while (changed && swaps < cap)
  {
    changed = false;
    for (size_t i = 0; i < slots.size() && swaps < cap; ++i)
    {
      for (size_t j = i + 1; j < slots.size() && swaps < cap; ++j)
      {
        const int sideI = requests[assigned[i]].Side, sideJ = requests[assigned[j]].Side;
        const bool keepsSides = slots[i].Left == slots[j].Left ||
          ((sideI < 0 || sideI == (slots[j].Left ? 0 : 1)) &&
            (sideJ < 0 || sideJ == (slots[i].Left ? 0 : 1)));
        if (keepsSides && crosses(i, j))
        {
          std::swap(assigned[i], assigned[j]);
          ++swaps;
          changed = true;
        }
      }
    }
  }

  for (size_t i = 0; i < slots.size(); ++i)
  {
    const LabelRequest& r = requests[assigned[i]];
    LabelPlacement& p = out[assigned[i]];
    p.Placed = true;
    p.Left = slots[i].Left;
    p.Width = r.Width;
    p.Height = r.Height;
    p.LeaderX = slots[i].X;
    p.LeaderY = slots[i].Y;
    p.X = p.Left ? slots[i].X - r.Width : slots[i].X;
    p.Y = slots[i].Y - 0.5 * r.Height;
  }
  return out;
}

} // namespace cw
