#include "cwCutDrag.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cw
{

namespace
{

double* Bounds(ParameterRange& r, int k)
{
  return k == 0 ? &r.U0 : k == 1 ? &r.V0 : &r.W0;
}

/// The screen parameters a drag may change.
bool OnScreen(const CutDrag& d, int k)
{
  return k != d.DepthAxis && (!d.Transverse || k == 0);
}

} // namespace

CutDrag BeginCutDrag(const PartCut& start, const Eigen::Vector3d& pressed, int depthAxis,
  const Eigen::Vector3d& axisLengths, CutGesture gesture, bool constrained, bool transverse,
  bool periodicV)
{
  CutDrag d;
  d.Gesture = gesture;
  d.Constrained = constrained;
  d.Transverse = transverse;
  d.PeriodicV = periodicV;
  d.DepthAxis = depthAxis;
  d.AxisLengths = axisLengths;
  d.Pressed = pressed;
  d.Start = start;
  ParameterRange r = start.Range;
  double best = std::numeric_limits<double>::max();
  for (int k = 0; k < 3; ++k)
  {
    if (!OnScreen(d, k))
    {
      continue;
    }
    const double* b = Bounds(r, k);
    for (int side = 0; side < 2; ++side)
    {
      const double dist = std::abs(pressed[k] - b[side]) * axisLengths[k];
      if (dist < best)
      {
        best = dist;
        d.FaceAxis = k;
        d.FaceSide = side;
      }
    }
  }
  if (transverse && depthAxis == 0)
  {
    d.FaceAxis = 0; // looking down the tube: u is still the only parameter
    d.FaceSide = std::abs(pressed[0] - r.U0) < std::abs(pressed[0] - r.U1) ? 0 : 1;
  }
  return d;
}

PartCut DragCut(const CutDrag& drag, const Eigen::Vector3d& q)
{
  auto delta = [&drag, &q](int k)
  {
    double d = q[k] - drag.Pressed[k];
    if (k == 1 && drag.PeriodicV)
    {
      d -= std::round(d); // v is periodic
    }
    return d;
  };
  const Eigen::Vector3d& L = drag.AxisLengths;
  PartCut cut = drag.Start;
  ParameterRange& r = cut.Range;
  if (!drag.Start.Open)
  {
    if (drag.Gesture == CutGesture::Slide)
    {
      return cut; // nothing to slide
    }
    // Opens from the pressed point: each screen parameter spans from it to the mouse.
    cut.Open = true;
    int most = -1;
    double moved = -1;
    // Transverse: u, even looking down the tube.
    auto opens = [&drag](int k) { return drag.Transverse ? k == 0 : k != drag.DepthAxis; };
    for (int k = 0; k < 3; ++k)
    {
      double* b = Bounds(r, k);
      if (!opens(k))
      {
        b[0] = 0.0; // the depth (and a transverse cut's v, w): through the part
        b[1] = 1.0;
        continue;
      }
      const double p = std::clamp(drag.Pressed[k], 0.0, 1.0);
      const double x = std::clamp(drag.Pressed[k] + delta(k), 0.0, 1.0);
      b[0] = std::min(p, x);
      b[1] = std::max(p, x);
      if ((b[1] - b[0]) * L[k] > moved)
      {
        moved = (b[1] - b[0]) * L[k];
        most = k;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (k == most || !opens(k))
      {
        continue;
      }
      double* b = Bounds(r, k);
      if (drag.Constrained)
      {
        b[0] = 0.0; // one parameter only: a slab across the other
        b[1] = 1.0;
      }
      else if ((b[1] - b[0]) * L[k] < moved && L[k] > 0)
      {
        // A square at least: the narrower side widened about the pressed point.
        const double p = std::clamp(drag.Pressed[k], 0.0, 1.0);
        const double half = 0.5 * moved / L[k];
        b[0] = std::clamp(std::min(b[0], p - half), 0.0, 1.0);
        b[1] = std::clamp(std::max(b[1], p + half), 0.0, 1.0);
      }
    }
  }
  else if (drag.Gesture == CutGesture::Resize)
  {
    const int k = drag.FaceAxis;
    double* b = Bounds(r, k);
    const double x = std::clamp(drag.Pressed[k] + delta(k), 0.0, 1.0);
    if (drag.FaceSide == 0)
    {
      b[0] = std::min(x, b[1]);
    }
    else
    {
      b[1] = std::max(x, b[0]);
    }
    if (!drag.Constrained && !drag.Transverse)
    {
      // The other screen parameter grows to hold the point.
      for (int j = 0; j < 3; ++j)
      {
        if (j != k && j != drag.DepthAxis)
        {
          const double y = std::clamp(drag.Pressed[j] + delta(j), 0.0, 1.0);
          double* c = Bounds(r, j);
          c[0] = std::min(c[0], y);
          c[1] = std::max(c[1], y);
        }
      }
    }
  }
  else
  {
    int only = -1;
    if (drag.Constrained || drag.Transverse)
    {
      double most = -1;
      for (int j = 0; j < 3; ++j)
      {
        const double m = std::abs(delta(j)) * L[j];
        if (OnScreen(drag, j) && m > most)
        {
          most = m;
          only = j;
        }
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      if (j == drag.DepthAxis || (only >= 0 && j != only))
      {
        continue;
      }
      double* b = Bounds(r, j);
      const double width = b[1] - b[0];
      const double shift = std::clamp(delta(j), -b[0], 1.0 - b[1]);
      b[0] += shift;
      b[1] = b[0] + width;
    }
  }
  cut.Open = r.U0 < r.U1 && r.V0 < r.V1 && r.W0 < r.W1;
  return cut;
}

} // namespace cw
