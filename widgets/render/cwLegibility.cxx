// The colour arithmetic (sRGB -> CIE L*a*b*, CIE76) is a few textbook formulas, hand-written
// because no Debian library that Cutaway already links offers them (VTK's vtkMath::RGBToLab
// assumes linear RGB input; here the picture's bytes are sRGB). The raster drawing (discs,
// rings, lines on a picture already read back) is equally small; VTK would need a second
// render window and compositing pass for the same few hundred pixels.
#include "cwLegibility.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cw
{

namespace
{

double SrgbToLinear(double c)
{
  c = std::min(std::max(c, 0.0), 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double LabF(double t)
{
  const double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
}

/// Exact Euclidean distance transform (Felzenszwalb-Huttenlocher) of a binary image: squared
/// distance in pixels to the nearest set pixel, per pixel.
std::vector<double> SquaredDistanceTo(const std::vector<char>& set, int w, int h)
{
  // Finite "far": keeps the parabola intersections exact in doubles for any picture size.
  const double inf = 1e12;
  std::vector<double> d(static_cast<size_t>(w) * h);
  for (size_t k = 0; k < d.size(); ++k)
  {
    d[k] = set[k] ? 0.0 : inf;
  }
  auto pass1d = [](std::vector<double>& f, int n)
  {
    // z[0] = -infinity stops the back-tracking at the first parabola.
    std::vector<double> out(n), z(n + 1);
    std::vector<int> v(n);
    int k = 0;
    v[0] = 0;
    z[0] = -std::numeric_limits<double>::infinity();
    z[1] = std::numeric_limits<double>::infinity();
    auto meet = [&f](int q, int p)
    { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p); };
    for (int q = 1; q < n; ++q)
    {
      double s = meet(q, v[k]);
      while (s <= z[k])
      {
        --k;
        s = meet(q, v[k]);
      }
      ++k;
      v[k] = q;
      z[k] = s;
      z[k + 1] = std::numeric_limits<double>::infinity();
    }
    k = 0;
    for (int q = 0; q < n; ++q)
    {
      while (z[k + 1] < q)
      {
        ++k;
      }
      const double dq = q - v[k];
      out[q] = dq * dq + f[v[k]];
    }
    f = out;
  };
  std::vector<double> line;
  for (int x = 0; x < w; ++x)
  {
    line.resize(h);
    for (int y = 0; y < h; ++y)
    {
      line[y] = d[static_cast<size_t>(y) * w + x];
    }
    pass1d(line, h);
    for (int y = 0; y < h; ++y)
    {
      d[static_cast<size_t>(y) * w + x] = line[y];
    }
  }
  for (int y = 0; y < h; ++y)
  {
    line.assign(d.begin() + static_cast<size_t>(y) * w, d.begin() + static_cast<size_t>(y + 1) * w);
    pass1d(line, w);
    std::copy(line.begin(), line.end(), d.begin() + static_cast<size_t>(y) * w);
  }
  return d;
}

void Blend(unsigned char* px, const Rgb& ink, double alpha)
{
  alpha = std::min(std::max(alpha, 0.0), 1.0);
  for (int c = 0; c < 3; ++c)
  {
    const double v = (1.0 - alpha) * px[c] + alpha * 255.0 * ink[c];
    px[c] = static_cast<unsigned char>(std::lround(std::min(std::max(v, 0.0), 255.0)));
  }
}

/// Distance from point p to segment ab.
double SegmentDistance(double px, double py, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / len2 : 0.0;
  t = std::min(std::max(t, 0.0), 1.0);
  const double qx = ax + t * dx - px, qy = ay + t * dy - py;
  return std::sqrt(qx * qx + qy * qy);
}

} // namespace

Lab RgbToLab(const Rgb& rgb)
{
  const double r = SrgbToLinear(rgb[0]), g = SrgbToLinear(rgb[1]), b = SrgbToLinear(rgb[2]);
  const double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  const double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  const double fx = LabF(x / 0.95047), fy = LabF(y / 1.0), fz = LabF(z / 1.08883);
  return { 116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz) };
}

double DeltaE76(const Lab& x, const Lab& y)
{
  const double dl = x.L - y.L, da = x.A - y.A, db = x.B - y.B;
  return std::sqrt(dl * dl + da * da + db * db);
}

double DeltaE76(const Rgb& x, const Rgb& y)
{
  return DeltaE76(RgbToLab(x), RgbToLab(y));
}

double Chroma(const Lab& c)
{
  return std::sqrt(c.A * c.A + c.B * c.B);
}

const std::vector<Rgb>& HighlightPalette()
{
  static const std::vector<Rgb> palette = {
    { 0.85, 0.20, 0.10 }, // vermilion
    { 0.10, 0.35, 0.85 }, // blue
    { 0.10, 0.60, 0.20 }, // green
    { 0.80, 0.15, 0.65 }, // magenta
    { 0.95, 0.50, 0.00 }, // orange
    { 0.00, 0.55, 0.60 }, // teal
    { 0.45, 0.20, 0.80 }, // violet
    { 0.70, 0.05, 0.20 }, // crimson
  };
  return palette;
}

Rgb DeemphasiseColor(const Rgb& c, double desaturation, double lighten, const Rgb& paper)
{
  const double grey = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
  Rgb out;
  for (int k = 0; k < 3; ++k)
  {
    const double v = c[k] + desaturation * (grey - c[k]);
    out[k] = v + lighten * (paper[k] - v);
  }
  return out;
}

Rgb DarkenColor(const Rgb& c, double amount)
{
  amount = std::min(std::max(amount, 0.0), 1.0);
  return { c[0] * (1 - amount), c[1] * (1 - amount), c[2] * (1 - amount) };
}

bool ParseColor(const std::string& textIn, Rgb& color)
{
  std::string text;
  for (char ch : textIn)
  {
    if (!std::isspace(static_cast<unsigned char>(ch)))
    {
      text += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    }
  }
  static const std::map<std::string, Rgb> names = {
    { "vermilion", HighlightPalette()[0] },
    { "red", HighlightPalette()[0] },
    { "blue", HighlightPalette()[1] },
    { "green", HighlightPalette()[2] },
    { "magenta", HighlightPalette()[3] },
    { "orange", HighlightPalette()[4] },
    { "teal", HighlightPalette()[5] },
    { "violet", HighlightPalette()[6] },
    { "crimson", HighlightPalette()[7] },
    { "yellow", { 0.95, 0.80, 0.05 } },
    { "black", { 0, 0, 0 } },
    { "white", { 1, 1, 1 } },
    { "grey", { 0.5, 0.5, 0.5 } },
    { "gray", { 0.5, 0.5, 0.5 } },
  };
  const auto it = names.find(text);
  if (it != names.end())
  {
    color = it->second;
    return true;
  }
  std::string hex = text[0] == '#' ? text.substr(1) : text;
  if (hex.size() == 6 && hex.find_first_not_of("0123456789abcdef") == std::string::npos)
  {
    for (int k = 0; k < 3; ++k)
    {
      color[k] = std::stoi(hex.substr(2 * k, 2), nullptr, 16) / 255.0;
    }
    return true;
  }
  std::istringstream in(text);
  std::array<double, 3> v{};
  char sep = 0;
  if (!(in >> v[0] >> sep) || sep != ',' || !(in >> v[1] >> sep) || sep != ',' || !(in >> v[2]))
  {
    return false;
  }
  in >> std::ws;
  if (!in.eof())
  {
    return false;
  }
  const bool bytes = v[0] > 1 || v[1] > 1 || v[2] > 1;
  for (int k = 0; k < 3; ++k)
  {
    const double c = bytes ? v[k] / 255.0 : v[k];
    if (!(c >= 0 && c <= 1))
    {
      return false;
    }
    color[k] = c;
  }
  return true;
}

std::vector<Rgb> ChooseTargetColors(const std::vector<Rgb>& targets,
  const std::vector<Rgb>& context, const EmphasisColorParameters& p)
{
  std::vector<Lab> taken;
  for (const Rgb& c : context)
  {
    taken.push_back(RgbToLab(c));
  }
  const size_t contextCount = taken.size();
  auto nearest = [&](const Lab& c, size_t upTo)
  {
    double best = std::numeric_limits<double>::max();
    for (size_t i = 0; i < upTo; ++i)
    {
      best = std::min(best, DeltaE76(c, taken[i]));
    }
    return best;
  };
  std::vector<Rgb> out;
  std::vector<char> used(HighlightPalette().size(), 0);
  for (const Rgb& own : targets)
  {
    const Lab lab = RgbToLab(own);
    if (Chroma(lab) >= p.MinimumChroma && nearest(lab, contextCount) >= p.MinimumContrast &&
      nearest(lab, taken.size()) >= 0.5 * p.MinimumContrast)
    {
      out.push_back(own);
      taken.push_back(lab);
      continue;
    }
    // The palette colour farthest from everything drawn so far; an unused one first.
    size_t best = 0;
    double bestScore = -1;
    for (size_t k = 0; k < HighlightPalette().size(); ++k)
    {
      const double score =
        nearest(RgbToLab(HighlightPalette()[k]), taken.size()) + (used[k] ? 0.0 : 1000.0);
      if (score > bestScore)
      {
        bestScore = score;
        best = k;
      }
    }
    used[best] = 1;
    out.push_back(HighlightPalette()[best]);
    taken.push_back(RgbToLab(HighlightPalette()[best]));
  }
  return out;
}

std::vector<TargetLegibility> MeasureTargetLegibility(const unsigned char* rgb, int components,
  const PartIdImage& ids, const std::vector<int>& targets, double ringRadius)
{
  const int w = ids.Width, h = ids.Height;
  if (w <= 0 || h <= 0 || ids.Ids.size() != static_cast<size_t>(w) * h || components < 3 || !rgb)
  {
    throw std::invalid_argument("MeasureTargetLegibility: the picture and the ID render differ");
  }
  std::vector<char> isTarget;
  int maxId = -1;
  for (int id : ids.Ids)
  {
    maxId = std::max(maxId, id);
  }
  for (int t : targets)
  {
    maxId = std::max(maxId, t);
  }
  isTarget.assign(maxId + 2, 0);
  for (int t : targets)
  {
    if (t >= 0)
    {
      isTarget[t] = 1;
    }
  }
  std::vector<TargetLegibility> out;
  const double r2 = ringRadius * ringRadius;
  for (int t : targets)
  {
    TargetLegibility m;
    m.Part = t;
    std::vector<char> set(ids.Ids.size(), 0);
    double sum[3] = { 0, 0, 0 };
    int x0 = w, y0 = h, x1 = -1, y1 = -1;
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const size_t k = static_cast<size_t>(y) * w + x;
        if (ids.Ids[k] != t)
        {
          continue;
        }
        set[k] = 1;
        ++m.Pixels;
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += rgb[k * components + c];
        }
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
    if (m.Pixels == 0)
    {
      out.push_back(m);
      continue;
    }
    m.X0 = x0;
    m.Y0 = y0;
    m.X1 = x1 + 1;
    m.Y1 = y1 + 1;
    m.Extent = std::max(double(m.X1 - m.X0) / w, double(m.Y1 - m.Y0) / h);
    const std::vector<double> d2 = SquaredDistanceTo(set, w, h);
    double ring[3] = { 0, 0, 0 };
    for (size_t k = 0; k < d2.size(); ++k)
    {
      const int id = ids.Ids[k];
      if (id >= 0 && !isTarget[id] && d2[k] > 0 && d2[k] <= r2)
      {
        ++m.RingPixels;
        for (int c = 0; c < 3; ++c)
        {
          ring[c] += rgb[k * components + c];
        }
      }
    }
    if (m.RingPixels > 0)
    {
      const Rgb a = { sum[0] / (255.0 * m.Pixels), sum[1] / (255.0 * m.Pixels),
        sum[2] / (255.0 * m.Pixels) };
      const Rgb b = { ring[0] / (255.0 * m.RingPixels), ring[1] / (255.0 * m.RingPixels),
        ring[2] / (255.0 * m.RingPixels) };
      m.Contrast = DeltaE76(a, b);
    }
    out.push_back(m);
  }
  return out;
}

ScreenRect ScreenRect::United(const ScreenRect& o) const
{
  if (this->Empty())
  {
    return o;
  }
  if (o.Empty())
  {
    return *this;
  }
  return { std::min(this->X0, o.X0), std::min(this->Y0, o.Y0), std::max(this->X1, o.X1),
    std::max(this->Y1, o.Y1) };
}

ScreenRect PartsScreenRect(const PartIdImage& ids, const std::vector<int>& parts)
{
  int x0 = ids.Width, y0 = ids.Height, x1 = -1, y1 = -1;
  for (int y = 0; y < ids.Height; ++y)
  {
    for (int x = 0; x < ids.Width; ++x)
    {
      const int id = ids.At(x, y);
      if (id >= 0 && std::find(parts.begin(), parts.end(), id) != parts.end())
      {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  if (x1 < 0)
  {
    return {};
  }
  return { double(x0), double(y0), double(x1 + 1), double(y1 + 1) };
}

Framing FrameTargets(const ScreenRect& targets, const ScreenRect& cutRegion, int width, int height,
  const ScreenRect& availableIn, const FramingParameters& p)
{
  Framing f;
  f.CenterX = 0.5 * width;
  f.CenterY = 0.5 * height;
  if (targets.Empty() || width <= 0 || height <= 0)
  {
    return f;
  }
  const ScreenRect available = availableIn.Empty() ? ScreenRect{ p.Margin * width,
    p.Margin * height, (1 - p.Margin) * width, (1 - p.Margin) * height }
                                                   : availableIn;
  const double aw = available.Width(), ah = available.Height();
  const double acx = 0.5 * (available.X0 + available.X1), acy = 0.5 * (available.Y0 + available.Y1);
  // The targets' extent at zoom z is z * extent1.
  const double extent1 = std::max(targets.Width() / width, targets.Height() / height);
  // The most the targets can grow and still fit the available rectangle.
  const double fitTargets = std::min(aw / targets.Width(), ah / targets.Height());
  const ScreenRect whole = targets.United(cutRegion);
  const double fitWhole = std::min(aw / whole.Width(), ah / whole.Height());
  double zoom;
  double cx, cy;
  if (fitWhole * extent1 >= p.MinimumTargetExtent)
  {
    // The cut region and the targets fit together: as large as they fit, the targets no
    // larger than MaximumTargetExtent.
    zoom = std::min(fitWhole, p.MaximumTargetExtent / extent1);
    cx = 0.5 * (whole.X0 + whole.X1);
    cy = 0.5 * (whole.Y0 + whole.Y1);
  }
  else
  {
    zoom = std::min(p.MinimumTargetExtent / extent1, fitTargets);
    // Towards the cut region's centre as far as keeps the targets in the available rectangle.
    const double wcx = 0.5 * (whole.X0 + whole.X1), wcy = 0.5 * (whole.Y0 + whole.Y1);
    // After the zoom about the new centre c, a picture point q lands at
    // acx + zoom * (q - c) (x; likewise y): keep the targets within [X0, X1] of available.
    auto clampCentre = [zoom](double want, double t0, double t1, double a0, double a1, double ac)
    {
      // acx + zoom (t0 - c) >= a0  <=>  c <= t0 - (a0 - ac) / zoom
      const double hi = t0 - (a0 - ac) / zoom;
      const double lo = t1 - (a1 - ac) / zoom;
      return lo <= hi ? std::min(std::max(want, lo), hi) : 0.5 * (t0 + t1);
    };
    cx = clampCentre(wcx, targets.X0, targets.X1, available.X0, available.X1, acx);
    cy = clampCentre(wcy, targets.Y0, targets.Y1, available.Y0, available.Y1, acy);
  }
  zoom = std::min(zoom, p.MaximumZoom);
  if (!(zoom > 1.0 + 1e-9))
  {
    return f; // never zoom out: the view already shows all of it
  }
  // The picture centre, not the available rectangle's, is what the camera zooms about: pan so
  // that c lands at the available rectangle's centre after the zoom.
  f.Zoom = zoom;
  f.CenterX = cx - (acx - 0.5 * width) / zoom;
  f.CenterY = cy - (acy - 0.5 * height) / zoom;
  return f;
}

CalloutPlacement PlaceCallout(
  const PartIdImage& ids, const ScreenRect& target, double radiusFraction, double margin)
{
  CalloutPlacement c;
  if (target.Empty() || ids.Width <= 0 || ids.Height <= 0)
  {
    return c;
  }
  const double r = radiusFraction * std::min(ids.Width, ids.Height);
  const double sx = 0.5 * (target.X0 + target.X1), sy = 0.5 * (target.Y0 + target.Y1);
  const double spot = std::max(6.0, 0.5 * std::hypot(target.Width(), target.Height()) + 3.0);
  long bestCovered = std::numeric_limits<long>::max();
  double bestDistance = -1;
  for (int corner = 0; corner < 4; ++corner)
  {
    const double cx = (corner & 1) ? ids.Width - margin - r : margin + r;
    const double cy = (corner & 2) ? ids.Height - margin - r : margin + r;
    // The disc must leave the spot's circle free.
    if (std::hypot(cx - sx, cy - sy) < r + spot + margin)
    {
      continue;
    }
    long covered = 0;
    for (int y = std::max(0, int(cy - r)); y < std::min(ids.Height, int(cy + r) + 1); ++y)
    {
      for (int x = std::max(0, int(cx - r)); x < std::min(ids.Width, int(cx + r) + 1); ++x)
      {
        if (std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= r && ids.At(x, y) >= 0)
        {
          ++covered;
        }
      }
    }
    const double distance = std::hypot(cx - sx, cy - sy);
    // Fewest model pixels covered (coarsely: by 2% of the disc), then farthest from the spot.
    const long bucket = static_cast<long>(covered / std::max(1.0, 0.02 * M_PI * r * r));
    if (bucket < bestCovered || (bucket == bestCovered && distance > bestDistance))
    {
      bestCovered = bucket;
      bestDistance = distance;
      c.Placed = true;
      c.CenterX = cx;
      c.CenterY = cy;
      c.Radius = r;
    }
  }
  c.SpotX = sx;
  c.SpotY = sy;
  c.SpotRadius = spot;
  return c;
}

void DrawCallout(unsigned char* picture, int width, int height, int components,
  const unsigned char* inset, int side, int insetComponents, const CalloutPlacement& c,
  const Rgb& ink, double lineWidth)
{
  if (!c.Placed || !picture || !inset || side <= 0)
  {
    return;
  }
  const double half = 0.5 * lineWidth;
  // The leader: from the spot's ring to the inset's ring, along the line between centres.
  const double dx = c.CenterX - c.SpotX, dy = c.CenterY - c.SpotY;
  const double len = std::hypot(dx, dy);
  const double ux = len > 0 ? dx / len : 0, uy = len > 0 ? dy / len : 0;
  const double ax = c.SpotX + ux * c.SpotRadius, ay = c.SpotY + uy * c.SpotRadius;
  const double bx = c.CenterX - ux * c.Radius, by = c.CenterY - uy * c.Radius;
  const double x0 = c.CenterX - c.Radius, y0 = c.CenterY - c.Radius;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      const double px = x + 0.5, py = y + 0.5;
      unsigned char* out = picture + (static_cast<size_t>(y) * width + x) * components;
      const double dInset = std::hypot(px - c.CenterX, py - c.CenterY);
      // The magnified picture inside the disc (coverage-blended at its rim).
      if (dInset <= c.Radius + 0.5)
      {
        const int ix = std::min(std::max(int(px - x0), 0), side - 1);
        const int iy = std::min(std::max(int(py - y0), 0), side - 1);
        const unsigned char* in = inset + (static_cast<size_t>(iy) * side + ix) * insetComponents;
        const double cover = std::min(1.0, c.Radius + 0.5 - dInset);
        const Rgb src = { in[0] / 255.0, in[1] / 255.0, in[2] / 255.0 };
        Blend(out, src, cover);
      }
      const double ringInset = std::abs(dInset - c.Radius);
      const double ringSpot = std::abs(std::hypot(px - c.SpotX, py - c.SpotY) - c.SpotRadius);
      const double leader = SegmentDistance(px, py, ax, ay, bx, by);
      const double d = std::min({ ringInset, ringSpot, leader });
      if (d < half + 1.0)
      {
        Blend(out, ink, std::min(1.0, half + 1.0 - d));
      }
    }
  }
}

std::vector<float> OutlineCoverage(
  const PartIdImage& ids, const std::vector<int>& parts, double width)
{
  const int w = ids.Width, h = ids.Height;
  std::vector<float> coverage;
  std::vector<char> set(ids.Ids.size(), 0);
  bool any = false;
  for (size_t k = 0; k < set.size(); ++k)
  {
    const int id = ids.Ids[k];
    set[k] = id >= 0 && std::find(parts.begin(), parts.end(), id) != parts.end();
    any = any || set[k];
  }
  if (!any)
  {
    return coverage;
  }
  coverage.assign(set.size(), 0.0f);
  const std::vector<double> d2 = SquaredDistanceTo(set, w, h);
  for (size_t k = 0; k < d2.size(); ++k)
  {
    if (set[k] || d2[k] > (width + 1.0) * (width + 1.0))
    {
      continue;
    }
    // Pixel centres at distance d from the nearest target pixel centre: full ink up to
    // `width`, fading over the next pixel.
    const double d = std::sqrt(d2[k]);
    coverage[k] = static_cast<float>(std::min(1.0, std::max(0.0, width + 1.0 - d)));
  }
  return coverage;
}

long DrawOutline(unsigned char* picture, int components, const PartIdImage& ids,
  const std::vector<int>& parts, const Rgb& ink, double width)
{
  const std::vector<float> coverage = OutlineCoverage(ids, parts, width);
  long drawn = 0;
  for (size_t k = 0; k < coverage.size(); ++k)
  {
    if (coverage[k] > 0)
    {
      Blend(picture + k * components, ink, coverage[k]);
      ++drawn;
    }
  }
  return drawn;
}

} // namespace cw
