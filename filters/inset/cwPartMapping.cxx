#include "cwPartMapping.h"

#include "cwFourSidedWindow.h"
#include "cwPartCuttingVolume.h"
#include "cwWindowCut.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cw
{
namespace
{
Eigen::Vector3d V(const Vec3& a)
{
  return { a[0], a[1], a[2] };
}
/// Whether q lies inside the closed polygon (even-odd).
bool Inside(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q)
{
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
      q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
    {
      in = !in;
    }
  }
  return in;
}

/// Distance from q to the closed polygon's edges.
double EdgeDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q)
{
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
  {
    const Eigen::Vector2d ab = poly[i] - poly[j];
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((q - poly[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (poly[j] + s * ab - q).norm());
  }
  return best;
}

double Wrap(double v)
{
  v -= std::floor(v);
  return v >= 1.0 ? 0.0 : v;
}
} // namespace

PartCut InterpolateCut(const PartCut& from, const PartCut& to, double t)
{
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0.0)
  {
    return from;
  }
  if ((!from.Open && !to.Open) || t == 1.0)
  {
    return to;
  }
  PartCut a = from, b = to;
  auto collapse = [](PartCut& closed, const PartCut& open)
  {
    closed = open;
    const ParameterRange& r = open.Range;
    closed.Range = { 0.5 * (r.U0 + r.U1), 0.5 * (r.U0 + r.U1), 0.5 * (r.V0 + r.V1),
      0.5 * (r.V0 + r.V1), 0.5 * (r.W0 + r.W1), 0.5 * (r.W0 + r.W1) };
  };
  if (!a.Open)
  {
    collapse(a, b);
  }
  if (!b.Open)
  {
    collapse(b, a);
  }
  PartCut out = b;
  auto lerp = [t](double x, double y) { return x + t * (y - x); };
  out.Range.U0 = lerp(a.Range.U0, b.Range.U0);
  out.Range.U1 = lerp(a.Range.U1, b.Range.U1);
  out.Range.V0 = lerp(a.Range.V0, b.Range.V0);
  out.Range.V1 = lerp(a.Range.V1, b.Range.V1);
  out.Range.W0 = lerp(a.Range.W0, b.Range.W0);
  out.Range.W1 = lerp(a.Range.W1, b.Range.W1);
  out.Phase = a.Phase;
  if (a.Open && b.Open && std::abs(a.Phase - b.Phase) > 1e-12)
  {
    // Phases differ only for tubes cut both times: v is an angle in turns, absolute v =
    // phase + V. The wedge turns the short way round: b's absolute interval is shifted by
    // whole turns to the representative whose centre is nearest a's, both ends are lerped,
    // and the result is put back as phase = its start (wrapped), V = [0, width].
    const double a0 = a.Phase + a.Range.V0, a1 = a.Phase + a.Range.V1;
    double b0 = b.Phase + b.Range.V0, b1 = b.Phase + b.Range.V1;
    const double shift = std::round(0.5 * (a0 + a1) - 0.5 * (b0 + b1));
    b0 += shift;
    b1 += shift;
    const double v0 = lerp(a0, b0), v1 = lerp(a1, b1);
    out.Phase = Wrap(v0);
    out.Range.V0 = 0.0;
    out.Range.V1 = std::clamp(v1 - v0, 0.0, 1.0);
  }
  out.Open =
    out.Range.U1 > out.Range.U0 && out.Range.V1 > out.Range.V0 && out.Range.W1 > out.Range.W0;
  return out;
}

PartMapping::PartMapping(const RigPart& part)
  : Part(part)
{
  this->Part.HasWindow = false; // until a window is made (the frame, when there is one)
  if (part.Type == PartType::LongTube || part.Type == PartType::ShortTube)
  {
    this->Axis = part.Type == PartType::LongTube ? part.Tube : TubeAxisOfCylinder(part.Cylinder);
    const size_t n = this->Axis.Points.size();
    if (n < 2 || this->Axis.Tangents.size() != n || this->Axis.Normals.size() != n ||
      this->Axis.Binormals.size() != n)
    {
      return;
    }
    this->ArcLength.assign(n, 0.0);
    for (size_t i = 1; i < n; ++i)
    {
      this->ArcLength[i] =
        this->ArcLength[i - 1] + (V(this->Axis.Points[i]) - V(this->Axis.Points[i - 1])).norm();
    }
    for (double r : this->Axis.Radii)
    {
      this->Radius = std::max(this->Radius, r);
    }
    if (!(this->ArcLength.back() > 0.0) || !(this->Radius > 0.0))
    {
      return;
    }
    this->Tube = true;
    this->Cuttable = true;
    this->Lengths = { this->ArcLength.back(), 2.0 * M_PI * this->Radius, this->Radius };
    return;
  }
  if (part.Type == PartType::Box || part.HasFrame)
  {
    this->Frame = part.Frame;
    for (int k = 0; k < 3; ++k)
    {
      this->Lengths[k] = this->Frame.ExtentMax[k] - this->Frame.ExtentMin[k];
    }
    this->Cuttable = this->Lengths.minCoeff() > 0.0;
  }
}

/// A four-sided window's grid of (u, v) samples (Point(u, v)), in its plane and on the shell,
/// with buckets of the cells over the plane for the inverse.
struct PartMapping::FourSidedGrid
{
  static constexpr int N = 33; ///< samples per side: 32 x 32 cells
  static constexpr int B = 48; ///< buckets per side
  const ShellWindowProjection* Projection = nullptr;
  std::vector<Eigen::Vector2d> Plane; ///< index j * N + i: u = i / (N - 1), v = j / (N - 1)
  std::vector<Eigen::Vector3d> Points;
  Eigen::Vector2d Min, Max;
  std::vector<std::vector<int>> Buckets; ///< cell index j * (N - 1) + i
  std::vector<int> Rim;                  ///< grid indices around the window, in order

  int Bucket(const Eigen::Vector2d& q, int axis) const
  {
    const double x = (q[axis] - this->Min[axis]) / (this->Max[axis] - this->Min[axis]);
    return std::clamp(static_cast<int>(std::floor(x * B)), 0, B - 1);
  }

  /// (s, t) of q in cell (i, j), bilinearly (Newton); false when it does not converge inside.
  bool Invert(int i, int j, const Eigen::Vector2d& q, double& s, double& t) const
  {
    const Eigen::Vector2d &a = this->Plane[j * N + i], &b = this->Plane[j * N + i + 1],
                          &c = this->Plane[(j + 1) * N + i + 1], &d = this->Plane[(j + 1) * N + i];
    s = t = 0.5;
    for (int k = 0; k < 12; ++k)
    {
      const Eigen::Vector2d f =
        (1 - s) * (1 - t) * a + s * (1 - t) * b + s * t * c + (1 - s) * t * d - q;
      const Eigen::Vector2d fs = (1 - t) * (b - a) + t * (c - d);
      const Eigen::Vector2d ft = (1 - s) * (d - a) + s * (c - b);
      const double det = fs.x() * ft.y() - fs.y() * ft.x();
      if (!(std::abs(det) > 1e-300))
      {
        return false;
      }
      const double ds = (f.x() * ft.y() - f.y() * ft.x()) / det;
      const double dt = (fs.x() * f.y() - fs.y() * f.x()) / det;
      s -= ds;
      t -= dt;
      if (std::abs(ds) + std::abs(dt) < 1e-12)
      {
        break;
      }
    }
    constexpr double Slack = 1e-9;
    return s >= -Slack && s <= 1 + Slack && t >= -Slack && t <= 1 + Slack;
  }

  Eigen::Vector3d Lerp3(int i, int j, double s, double t) const
  {
    return (1 - s) * (1 - t) * this->Points[j * N + i] + s * (1 - t) * this->Points[j * N + i + 1] +
      s * t * this->Points[(j + 1) * N + i + 1] + (1 - s) * t * this->Points[(j + 1) * N + i];
  }
};

PartMapping::PartMapping(const RigPart& part, std::shared_ptr<const RigWindowCut> window)
  : PartMapping(part)
{
  if (!window || !window->IsValid())
  {
    return;
  }
  if (const FourSidedWindow* four = window->FourSided())
  {
    if (!four->Projection())
    {
      return;
    }
    constexpr int N = FourSidedGrid::N, B = FourSidedGrid::B;
    auto grid = std::make_shared<FourSidedGrid>();
    grid->Projection = four->Projection();
    grid->Min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    grid->Max = -grid->Min;
    for (int j = 0; j < N; ++j)
    {
      for (int i = 0; i < N; ++i)
      {
        const Eigen::Vector3d x = four->Point(i / (N - 1.0), j / (N - 1.0));
        grid->Points.push_back(x);
        grid->Plane.push_back(grid->Projection->Project(x));
        grid->Min = grid->Min.cwiseMin(grid->Plane.back());
        grid->Max = grid->Max.cwiseMax(grid->Plane.back());
      }
    }
    if (!((grid->Max - grid->Min).minCoeff() > 0.0))
    {
      return;
    }
    grid->Buckets.resize(B * B);
    for (int j = 0; j + 1 < N; ++j)
    {
      for (int i = 0; i + 1 < N; ++i)
      {
        Eigen::Vector2d lo = grid->Plane[j * N + i], hi = lo;
        for (int c : { j * N + i + 1, (j + 1) * N + i, (j + 1) * N + i + 1 })
        {
          lo = lo.cwiseMin(grid->Plane[c]);
          hi = hi.cwiseMax(grid->Plane[c]);
        }
        for (int by = grid->Bucket(lo, 1); by <= grid->Bucket(hi, 1); ++by)
        {
          for (int bx = grid->Bucket(lo, 0); bx <= grid->Bucket(hi, 0); ++bx)
          {
            grid->Buckets[by * B + bx].push_back(j * (N - 1) + i);
          }
        }
      }
    }
    for (int i = 0; i + 1 < N; ++i)
    {
      grid->Rim.push_back(i); // v = 0
    }
    for (int j = 0; j + 1 < N; ++j)
    {
      grid->Rim.push_back(j * N + N - 1); // u = 1
    }
    for (int i = N - 1; i > 0; --i)
    {
      grid->Rim.push_back((N - 1) * N + i); // v = 1
    }
    for (int j = N - 1; j > 0; --j)
    {
      grid->Rim.push_back(j * N); // u = 0
    }
    // Axis lengths: the mean length of the grid lines along u and along v; w the thickness.
    double lu = 0.0, lv = 0.0;
    for (int k = 0; k < N; ++k)
    {
      for (int m = 0; m + 1 < N; ++m)
      {
        lu += (grid->Points[k * N + m + 1] - grid->Points[k * N + m]).norm();
        lv += (grid->Points[(m + 1) * N + k] - grid->Points[m * N + k]).norm();
      }
    }
    lu /= N;
    lv /= N;
    const double thickness = 2.0 * four->Offset();
    if (!(lu > 0.0 && lv > 0.0 && thickness > 0.0))
    {
      return;
    }
    this->Grid = std::move(grid);
    this->FourSided = std::move(window);
    this->Part.HasWindow = true;
    this->Tube = false;
    this->Cuttable = true;
    this->Lengths = { lu, lv, thickness };
    return;
  }
  if (!window->Freeform())
  {
    return;
  }
  // The plane the window is seen in: along its direction, or the curve's best-fit plane.
  const auto& curve = part.Window.Curve.Points;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for (const auto& q : curve)
  {
    center += V(q);
  }
  center /= static_cast<double>(curve.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : curve)
  {
    cov += (V(q) - center) * (V(q) - center).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d normal = V(part.Window.Direction);
  normal = normal.norm() > 0.0 ? Eigen::Vector3d(normal.normalized()) : eig.eigenvectors().col(0);
  Eigen::Vector3d e1 = eig.eigenvectors().col(2);
  e1 -= e1.dot(normal) * normal;
  if (!(e1.norm() > 1e-9))
  {
    e1 = normal.unitOrthogonal();
  }
  this->PlaneOrigin = center;
  this->PlaneE1 = e1.normalized();
  this->PlaneE2 = normal.cross(this->PlaneE1);
  constexpr int Count = 33;
  ParameterRange r;
  for (int k = 0; k < Count; ++k)
  {
    r.U0 = static_cast<double>(k) / (Count - 1); // erosion k / (Count - 1)
    std::vector<Eigen::Vector2d> poly;
    if (k + 1 < Count)
    {
      for (const Eigen::Vector3d& q : window->Boundary(r))
      {
        poly.emplace_back((q - center).dot(this->PlaneE1), (q - center).dot(this->PlaneE2));
      }
    }
    this->Levels.push_back(poly.size() >= 3 ? poly : std::vector<Eigen::Vector2d>{});
  }
  if (this->Levels.empty() || this->Levels[0].empty())
  {
    this->Levels.clear();
    return;
  }
  double area = 0.0;
  const auto& whole = this->Levels[0];
  for (size_t i = 0, j = whole.size() - 1; i < whole.size(); j = i++)
  {
    area += whole[j].x() * whole[i].y() - whole[i].x() * whole[j].y();
  }
  this->WindowRadius = std::sqrt(std::abs(0.5 * area) / M_PI);
  if (!(this->WindowRadius > 0.0))
  {
    this->Levels.clear();
    return;
  }
  this->Window = std::move(window);
  this->Part.HasWindow = true;
  this->Tube = false;
  this->Cuttable = true;
  this->Lengths = Eigen::Vector3d::Constant(this->WindowRadius);
}

double PartMapping::WindowParameter(const Eigen::Vector3d& p) const
{
  const Eigen::Vector2d q(
    (p - this->PlaneOrigin).dot(this->PlaneE1), (p - this->PlaneOrigin).dot(this->PlaneE2));
  const int n = static_cast<int>(this->Levels.size());
  if (!Inside(this->Levels[0], q))
  {
    return 1.0 + EdgeDistance(this->Levels[0], q) / this->WindowRadius;
  }
  // The last level (from the rim) that still holds q, and the next, which does not.
  int k = 0;
  while (k + 1 < n && !this->Levels[k + 1].empty() && Inside(this->Levels[k + 1], q))
  {
    ++k;
  }
  const double step = 1.0 / (n - 1);
  double erosion = k * step;
  if (k + 1 < n)
  {
    const double in = EdgeDistance(this->Levels[k], q);
    const double out = this->Levels[k + 1].empty() ? in : EdgeDistance(this->Levels[k + 1], q);
    erosion += in + out > 0.0 ? step * in / (in + out) : 0.0;
  }
  return std::clamp(1.0 - erosion, 0.0, 1.0);
}

Eigen::Vector3d PartMapping::FourSidedParameters(const Eigen::Vector3d& p) const
{
  const FourSidedGrid& g = *this->Grid;
  constexpr int N = FourSidedGrid::N, B = FourSidedGrid::B;
  const Eigen::Vector2d q = g.Projection->Project(p);
  const Eigen::Vector3d& normal = g.Projection->Normal();
  auto depth = [&](const Eigen::Vector3d& on)
  { return std::clamp(0.5 + (p - on).dot(normal) / this->Lengths[2], 0.0, 1.0); };
  if ((q.array() >= g.Min.array()).all() && (q.array() <= g.Max.array()).all())
  {
    for (int cell : g.Buckets[g.Bucket(q, 1) * B + g.Bucket(q, 0)])
    {
      const int i = cell % (N - 1), j = cell / (N - 1);
      double s = 0.0, t = 0.0;
      if (g.Invert(i, j, q, s, t))
      {
        s = std::clamp(s, 0.0, 1.0);
        t = std::clamp(t, 0.0, 1.0);
        return { (i + s) / (N - 1), (j + t) / (N - 1), depth(g.Lerp3(i, j, s, t)) };
      }
    }
  }
  // Outside: the nearest point of the window's edge, pushed past it by the distance.
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  const size_t n = g.Rim.size();
  for (size_t k = 0; k < n; ++k)
  {
    const int ia = g.Rim[k], ib = g.Rim[(k + 1) % n];
    const Eigen::Vector2d &a = g.Plane[ia], &b = g.Plane[ib];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double f = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + f * ab - q).norm();
    if (d < best)
    {
      best = d;
      const Eigen::Vector2d uva((ia % N) / (N - 1.0), (ia / N) / (N - 1.0));
      const Eigen::Vector2d uvb((ib % N) / (N - 1.0), (ib / N) / (N - 1.0));
      const Eigen::Vector2d uv = uva + f * (uvb - uva);
      out = { uv.x(), uv.y(), depth(g.Points[ia] + f * (g.Points[ib] - g.Points[ia])) };
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    constexpr double Tiny = 1e-9;
    if (out[k] <= Tiny)
    {
      out[k] -= best / this->Lengths[k];
    }
    else if (out[k] >= 1.0 - Tiny)
    {
      out[k] += best / this->Lengths[k];
    }
  }
  if (!(out[0] < 0.0 || out[0] > 1.0 || out[1] < 0.0 || out[1] > 1.0))
  {
    out[0] = -best / this->Lengths[0] - 1e-9; // a gap between cells: never in a cut
  }
  return out;
}

Eigen::Vector3d PartMapping::ToParameters(const Eigen::Vector3d& p, double phase) const
{
  if (this->Grid)
  {
    return this->FourSidedParameters(p);
  }
  if (this->Window)
  {
    return { this->WindowParameter(p), 0.5, 0.5 };
  }
  if (!this->Tube)
  {
    Eigen::Vector3d t;
    for (int k = 0; k < 3; ++k)
    {
      const double s = (p - V(this->Frame.Origin)).dot(V(this->Frame.Axes[k]).normalized());
      t[k] = std::clamp((s - this->Frame.ExtentMin[k]) / this->Lengths[k], 0.0, 1.0);
    }
    return t;
  }
  // Nearest point of the axis polyline; the frame interpolated there.
  double best = std::numeric_limits<double>::infinity(), bestS = 0.0;
  size_t bestI = 0;
  for (size_t i = 0; i + 1 < this->Axis.Points.size(); ++i)
  {
    const Eigen::Vector3d a = V(this->Axis.Points[i]), b = V(this->Axis.Points[i + 1]);
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + s * ab - p).squaredNorm();
    if (d < best)
    {
      best = d;
      bestS = s;
      bestI = i;
    }
  }
  const Eigen::Vector3d a = V(this->Axis.Points[bestI]), b = V(this->Axis.Points[bestI + 1]);
  // Rotated between the ends' normals, never through zero (cwCuttingVolume.h).
  const ExtrusionProfile::Frame frame = InterpolateAxisFrame(this->Axis, bestI, bestS);
  const Eigen::Vector3d &c = frame.Point, &n = frame.Normal, &bn = frame.Binormal;
  const Eigen::Vector3d d = p - c;
  const double arc = this->ArcLength[bestI] + bestS * (b - a).norm();
  const double angle = std::atan2(d.dot(bn), d.dot(n)) / (2.0 * M_PI);
  const double radial = std::sqrt(std::pow(d.dot(n), 2) + std::pow(d.dot(bn), 2));
  return { std::clamp(arc / this->Lengths[0], 0.0, 1.0), Wrap(angle - phase),
    std::clamp(radial / this->Radius, 0.0, 1.0) };
}

Eigen::Vector3d PartMapping::ToParameterDistance(double d) const
{
  return { d / this->Lengths[0], d / this->Lengths[1], d / this->Lengths[2] };
}

double PartMapping::InsetDistance(double fraction) const
{
  if (this->Window)
  {
    return fraction * 2.0 * this->WindowRadius; // the window's diameter
  }
  // The cutting volume's maximum extents: the frame box, or the tube's length and diameter.
  const double largest =
    this->Tube ? std::max(this->Lengths[0], 2.0 * this->Radius) : this->Lengths.maxCoeff();
  return fraction * largest;
}

Eigen::Vector3d PartMapping::InsetAmount(double fraction) const
{
  return this->ToParameterDistance(this->InsetDistance(fraction));
}

bool PartMapping::Contains(const PartCut& cut, const Eigen::Vector3d& p) const
{
  if (cut.Removed)
  {
    return true;
  }
  if (!cut.Open || !this->Cuttable)
  {
    return false;
  }
  const Eigen::Vector3d t = this->ToParameters(p, cut.Phase);
  const ParameterRange& r = cut.Range;
  if (this->Window)
  {
    return t[0] <= r.U1 && r.U1 > r.U0;
  }
  const bool fullTurn = this->Tube && r.V1 - r.V0 >= 1.0 - 1e-12;
  return t[0] >= r.U0 && t[0] <= r.U1 && (fullTurn || (t[1] >= r.V0 && t[1] <= r.V1)) &&
    t[2] >= r.W0 && (t[2] <= r.W1 || r.W1 >= 1.0);
}

CuttingVolume PartMapping::Volume(const PartCut& cut) const
{
  if (!cut.Open || !this->Cuttable)
  {
    return {};
  }
  // The one cutting-volume path (cwPartCuttingVolume.h), with this mapping's window and fit.
  PartVolumeRequest request;
  request.Kind = CuttingVolumeKind::Mapping;
  request.Range = cut.Range;
  if (this->Window)
  {
    request.Range.U0 = 0.0; // the window eroded by 1 - U1
  }
  request.Phase = cut.Phase;
  request.Window = this->Window ? this->Window : this->FourSided;
  request.FitToPart = false; // fitted once, by FitVolumeToPoints
  request.Tube.EndMargin = this->EndMargin;
  request.Tube.OuterRadiusScale = this->OuterRadiusScale;
  try
  {
    return PartCuttingVolume(this->Part, request);
  }
  catch (const CutModelError&)
  {
    return {}; // no volume for this range (a ring, a window closed or missing the part)
  }
}

void PartMapping::FitVolumeToPoints(const std::vector<Eigen::Vector3d>& points)
{
  if (!this->Tube)
  {
    return;
  }
  const TubeCutFit fit = FitTubeCut(this->Axis, this->Radius, points);
  this->EndMargin = fit.EndMargin;
  this->OuterRadiusScale = fit.OuterRadiusScale;
}

} // namespace cw
