#include "cwStrokeView.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cw
{
namespace
{

using V3 = std::array<double, 3>;

V3 Sub(const V3& a, const V3& b)
{
  return { { a[0] - b[0], a[1] - b[1], a[2] - b[2] } };
}
double Dot(const V3& a, const V3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 Cross(const V3& a, const V3& b)
{
  return { { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] } };
}
V3 Normalized(const V3& a)
{
  const double n = std::sqrt(Dot(a, a));
  return n > 0 ? V3{ { a[0] / n, a[1] / n, a[2] / n } } : V3{ { 0, 0, 0 } };
}

} // namespace

StrokeView::StrokeView(const Stroke& stroke)
  : S(stroke)
{
  if (stroke.Width <= 0 || stroke.Height <= 0)
  {
    throw std::invalid_argument("stroke: the viewport size must be positive");
  }
  if (stroke.Points.empty())
  {
    throw std::invalid_argument("stroke: no points");
  }
  if (!(stroke.Radius > 0))
  {
    throw std::invalid_argument("stroke: the radius must be positive");
  }
  // vtkPerspectiveTransform::SetupCamera: rows of the view rotation.
  const V3 eye = stroke.Camera.Position;
  const V3 back = Normalized(Sub(eye, stroke.Camera.FocalPoint));
  const V3 right = Normalized(Cross(stroke.Camera.ViewUp, back));
  if (Dot(back, back) == 0 || Dot(right, right) == 0)
  {
    throw std::invalid_argument(
      "stroke: degenerate camera (position equals focal point, or view up parallel to the view "
      "direction)");
  }
  this->Eye = eye;
  this->Back = back;
  this->Right = right;
  this->Up = Cross(back, right);
  this->TanHalf = std::tan(stroke.Camera.ViewAngle * 0.5 * 3.14159265358979323846 / 180.0);
  this->Aspect = static_cast<double>(stroke.Width) / stroke.Height;
  const double distance =
    std::sqrt(Dot(Sub(eye, stroke.Camera.FocalPoint), Sub(eye, stroke.Camera.FocalPoint)));
  this->NearDepth = 1e-6 * distance;

  double b[4] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  for (const auto& p : stroke.Points)
  {
    b[0] = std::min(b[0], p[0]);
    b[1] = std::max(b[1], p[0]);
    b[2] = std::min(b[2], p[1]);
    b[3] = std::max(b[3], p[1]);
  }
  this->Bounds = { { b[0] - stroke.Radius, b[1] + stroke.Radius, b[2] - stroke.Radius,
    b[3] + stroke.Radius } };
}

ProjectedPoint StrokeView::Project(const std::array<double, 3>& p) const
{
  const V3 v = Sub(p, this->Eye);
  ProjectedPoint out;
  out.Depth = -Dot(v, this->Back);
  if (!(out.Depth > this->NearDepth))
  {
    return out;
  }
  const double ndcX = Dot(v, this->Right) / (out.Depth * this->TanHalf * this->Aspect);
  const double ndcY = Dot(v, this->Up) / (out.Depth * this->TanHalf);
  // vtkViewport::ViewToDisplay: (ndc + 1) / 2 * size, display y up; flip to y down.
  out.X = (ndcX + 1.0) * 0.5 * this->S.Width;
  out.Y = (1.0 - ndcY) * 0.5 * this->S.Height;
  out.Valid = std::isfinite(out.X) && std::isfinite(out.Y);
  return out;
}

void StrokeView::Ray(
  double x, double y, std::array<double, 3>& origin, std::array<double, 3>& direction) const
{
  // Project's display -> NDC step inverted; the direction at unit depth along -Back.
  const double ndcX = 2.0 * x / this->S.Width - 1.0;
  const double ndcY = 1.0 - 2.0 * y / this->S.Height;
  const double sx = ndcX * this->TanHalf * this->Aspect, sy = ndcY * this->TanHalf;
  origin = this->Eye;
  direction = Normalized({ { -this->Back[0] + sx * this->Right[0] + sy * this->Up[0],
    -this->Back[1] + sx * this->Right[1] + sy * this->Up[1],
    -this->Back[2] + sx * this->Right[2] + sy * this->Up[2] } });
}

std::array<double, 3> StrokeView::ToEye(const std::array<double, 3>& p) const
{
  return Normalized(Sub(this->Eye, p));
}

double StrokeView::DistanceToCentreline(double x, double y) const
{
  const auto& pts = this->S.Points;
  double best = std::hypot(x - pts[0][0], y - pts[0][1]);
  for (size_t i = 1; i < pts.size(); ++i)
  {
    const double ax = pts[i - 1][0], ay = pts[i - 1][1];
    const double dx = pts[i][0] - ax, dy = pts[i][1] - ay;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(x - (ax + t * dx), y - (ay + t * dy)));
  }
  return best;
}

int StrokeView::SideOfCentreline(double x, double y) const
{
  const auto& pts = this->S.Points;
  double best = std::numeric_limits<double>::max();
  double side = 0;
  for (size_t i = 1; i < pts.size(); ++i)
  {
    const double ax = pts[i - 1][0], ay = pts[i - 1][1];
    const double dx = pts[i][0] - ax, dy = pts[i][1] - ay;
    const double len2 = dx * dx + dy * dy;
    if (len2 == 0)
    {
      continue;
    }
    const double t = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0);
    const double d = std::hypot(x - (ax + t * dx), y - (ay + t * dy));
    if (d < best)
    {
      best = d;
      side = dx * (y - ay) - dy * (x - ax);
    }
  }
  return side > 0 ? 1 : (side < 0 ? -1 : 0);
}

DepthBuffer::DepthBuffer(int width, int height)
  : W(width)
  , H(height)
  , InverseDepth(static_cast<size_t>(width) * height, 0.0f)
  , Item(static_cast<size_t>(width) * height, -1)
{
}

void DepthBuffer::Rasterize(const std::vector<ProjectedPoint>& points,
  const std::vector<std::array<int, 3>>& triangles, bool cullBackFaces)
{
  for (size_t ti = 0; ti < triangles.size(); ++ti)
  {
    const auto& t = triangles[ti];
    const ProjectedPoint& a = points[t[0]];
    const ProjectedPoint& b = points[t[1]];
    const ProjectedPoint& c = points[t[2]];
    if (!a.Valid || !b.Valid || !c.Valid)
    {
      continue;
    }
    const double area = (b.X - a.X) * (c.Y - a.Y) - (b.Y - a.Y) * (c.X - a.X);
    // Pixels have y down, so a triangle facing the eye winds clockwise: negative area.
    if (area == 0 || (cullBackFaces && area > 0))
    {
      continue;
    }
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min({ a.X, b.X, c.X }) - 0.5)));
    const int i1 =
      std::min(this->W - 1, static_cast<int>(std::ceil(std::max({ a.X, b.X, c.X }) - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min({ a.Y, b.Y, c.Y }) - 0.5)));
    const int j1 =
      std::min(this->H - 1, static_cast<int>(std::ceil(std::max({ a.Y, b.Y, c.Y }) - 0.5)));
    if (i0 > i1 || j0 > j1)
    {
      continue;
    }
    const double inv = 1.0 / area;
    const double za = 1.0 / a.Depth, zb = 1.0 / b.Depth, zc = 1.0 / c.Depth;
    for (int j = j0; j <= j1; ++j)
    {
      const double py = j + 0.5;
      for (int i = i0; i <= i1; ++i)
      {
        const double px = i + 0.5;
        // Barycentric weights; inside for either winding when all share the area's sign.
        const double wa = ((b.X - px) * (c.Y - py) - (b.Y - py) * (c.X - px)) * inv;
        const double wb = ((c.X - px) * (a.Y - py) - (c.Y - py) * (a.X - px)) * inv;
        const double wc = 1.0 - wa - wb;
        if (wa < 0 || wb < 0 || wc < 0)
        {
          continue;
        }
        // 1/depth is affine in screen space under perspective.
        const float z = static_cast<float>(wa * za + wb * zb + wc * zc);
        const size_t cell = static_cast<size_t>(j) * this->W + i;
        if (z > this->InverseDepth[cell])
        {
          this->InverseDepth[cell] = z;
          this->Item[cell] = static_cast<int>(ti);
        }
      }
    }
  }
}

double DepthBuffer::At(int i, int j) const
{
  if (i < 0 || j < 0 || i >= this->W || j >= this->H)
  {
    return std::numeric_limits<double>::infinity();
  }
  const float z = this->InverseDepth[static_cast<size_t>(j) * this->W + i];
  return z > 0 ? 1.0 / z : std::numeric_limits<double>::infinity();
}

bool DepthBuffer::Visible(const ProjectedPoint& p, double tolerance) const
{
  return this->Visible(p, tolerance, -1, {});
}

bool DepthBuffer::Visible(const ProjectedPoint& p, double tolerance, int vertex,
  const std::vector<std::array<int, 3>>& triangles) const
{
  if (!p.Valid || p.X < 0 || p.Y < 0 || p.X >= this->W || p.Y >= this->H)
  {
    return false;
  }
  // The farthest surface drawn around p; empty pixels say nothing about what lies in front of
  // p (counting them as +inf made everything within a pixel of a silhouette visible).
  const int ci = static_cast<int>(p.X), cj = static_cast<int>(p.Y);
  double farthest = -1;
  for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, this->H - 1); ++j)
  {
    for (int i = std::max(ci - 1, 0); i <= std::min(ci + 1, this->W - 1); ++i)
    {
      const size_t cell = static_cast<size_t>(j) * this->W + i;
      const int t = this->Item[cell];
      if (t < 0)
      {
        continue;
      }
      if (vertex >= 0 && static_cast<size_t>(t) < triangles.size() &&
        (triangles[t][0] == vertex || triangles[t][1] == vertex || triangles[t][2] == vertex))
      {
        return true; // its own surface shows beside it
      }
      farthest = std::max(farthest, 1.0 / this->InverseDepth[cell]);
    }
  }
  return farthest < 0 || p.Depth <= farthest + tolerance;
}

} // namespace cw
