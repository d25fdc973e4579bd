#include "cwPartCuttingVolume.h"

#include "cwBevel.h"

#include <vtkPoints.h>
#include <vtkPolyData.h>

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

bool IsTube(const RigPart& part)
{
  return part.Type == PartType::LongTube || part.Type == PartType::ShortTube;
}

/// The axis' frames turned about the tangent by phase turns, so a wedge starts where the
/// range does.
RigTubeAxis Turned(RigTubeAxis axis, double phase)
{
  if (phase == 0.0)
  {
    return axis;
  }
  const double a = 2.0 * M_PI * phase;
  for (size_t i = 0; i < axis.Points.size() && i < axis.Normals.size() && i < axis.Binormals.size();
       ++i)
  {
    const Eigen::Vector3d n = V(axis.Normals[i]), b = V(axis.Binormals[i]);
    const Eigen::Vector3d rn = std::cos(a) * n + std::sin(a) * b;
    const Eigen::Vector3d rb = -std::sin(a) * n + std::cos(a) * b;
    axis.Normals[i] = { { rn.x(), rn.y(), rn.z() } };
    axis.Binormals[i] = { { rb.x(), rb.y(), rb.z() } };
  }
  return axis;
}
} // namespace

const char* CuttingVolumeKindName(CuttingVolumeKind kind)
{
  switch (kind)
  {
    case CuttingVolumeKind::Window:
      return "window";
    case CuttingVolumeKind::Mapping:
      return "mapping";
    case CuttingVolumeKind::Box:
      return "box";
    case CuttingVolumeKind::Transverse:
      return "transverse";
    case CuttingVolumeKind::Wedge:
      return "wedge";
    case CuttingVolumeKind::Auto:
    default:
      return "auto";
  }
}

bool ParseCuttingVolumeKind(const std::string& text, CuttingVolumeKind& kind)
{
  for (CuttingVolumeKind k :
    { CuttingVolumeKind::Auto, CuttingVolumeKind::Window, CuttingVolumeKind::Mapping,
      CuttingVolumeKind::Box, CuttingVolumeKind::Transverse, CuttingVolumeKind::Wedge })
  {
    if (text == CuttingVolumeKindName(k))
    {
      kind = k;
      return true;
    }
  }
  return false;
}

TubeCutFit FitTubeCut(const RigTubeAxis& axis, double radius,
  const std::vector<Eigen::Vector3d>& points, const TubeCutFit& minimum)
{
  const size_t n = axis.Points.size();
  double length = 0.0;
  for (size_t i = 1; i < n; ++i)
  {
    length += (V(axis.Points[i]) - V(axis.Points[i - 1])).norm();
  }
  if (n < 2 || !(length > 0.0) || !(radius > 0.0))
  {
    return minimum;
  }
  const Eigen::Vector3d first = V(axis.Points[0]), last = V(axis.Points[n - 1]);
  const Eigen::Vector3d t0 = (V(axis.Points[1]) - first).normalized();
  const Eigen::Vector3d t1 = (last - V(axis.Points[n - 2])).normalized();
  double overshoot = 0.0, radial = 0.0;
  for (const Eigen::Vector3d& p : points)
  {
    // Distance to the axis polyline (past an end: to the end point, an over-estimate of the
    // distance from the extended end's tangent line).
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i + 1 < n; ++i)
    {
      const Eigen::Vector3d a = V(axis.Points[i]), b = V(axis.Points[i + 1]);
      const Eigen::Vector3d ab = b - a;
      const double len2 = ab.squaredNorm();
      const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + s * ab - p).squaredNorm());
    }
    radial = std::max(radial, std::sqrt(best));
    overshoot = std::max({ overshoot, (first - p).dot(t0), (p - last).dot(t1) });
  }
  TubeCutFit fit;
  fit.EndMargin = std::clamp(std::max(minimum.EndMargin, 1.05 * overshoot / length), 0.0, 1.0);
  fit.OuterRadiusScale =
    std::clamp(std::max(minimum.OuterRadiusScale, 1.05 * radial / radius), 1.0, 100.0);
  return fit;
}

std::vector<Eigen::Vector3d> SurfacePoints(vtkPolyData* surface)
{
  std::vector<Eigen::Vector3d> points;
  if (!surface || !surface->GetPoints())
  {
    return points;
  }
  points.resize(static_cast<size_t>(surface->GetNumberOfPoints()));
  for (vtkIdType k = 0; k < surface->GetNumberOfPoints(); ++k)
  {
    surface->GetPoint(k, points[static_cast<size_t>(k)].data());
  }
  return points;
}

RigTubeAxis PartTubeAxis(const RigPart& part)
{
  return part.Type == PartType::ShortTube ? TubeAxisOfCylinder(part.Cylinder) : part.Tube;
}

CuttingVolume PartCuttingVolume(const RigPart& part, const PartVolumeRequest& request,
  vtkPolyData* surface, bool* closed, std::vector<std::string>* warnings)
{
  const std::string& name = part.Name;
  // The callers name the part (CutModelError::Part: the CLI's and the pipeline's InputError).
  auto error = [&name](const std::string& problem) { return CutModelError(name, problem); };
  if (closed)
  {
    *closed = false;
  }
  CuttingVolume volume;
  std::string what;
  if (request.Given)
  {
    if (!request.Given->IsValid())
    {
      throw CutModelError(name,
        "the window cutting volume of part '" + name +
          "' is empty (a closed window, or a window that misses the part)");
    }
    volume = *request.Given;
    what = "window";
  }
  else
  {
    const ParameterRange& range = request.Range;
    if (range.U0 > range.U1 || range.V0 > range.V1 || range.W0 > range.W1)
    {
      throw error("each lower bound (u0, v0, w0) must not exceed its upper one");
    }
    if (closed && (range.U0 == range.U1 || range.V0 == range.V1 || range.W0 == range.W1))
    {
      *closed = true;
      return {}; // a closed cut removes nothing
    }
    const bool tube = IsTube(part);
    CuttingVolumeKind kind = request.Kind;
    if (kind == CuttingVolumeKind::Auto && part.Type == PartType::Shell && !part.HasWindow &&
      !part.HasFrame)
    {
      throw CutModelError(name,
        "part '" + name +
          "' is a shell with neither a window nor a frame in the rig: no cut for it "
          "(`cutaway rig --window` attaches a window)");
    }
    if (kind == CuttingVolumeKind::Auto || (kind == CuttingVolumeKind::Mapping && part.HasWindow))
    {
      kind = tube ? (kind == CuttingVolumeKind::Mapping ? kind : CuttingVolumeKind::Transverse)
                  : (part.HasWindow ? CuttingVolumeKind::Window : CuttingVolumeKind::Box);
    }
    switch (kind)
    {
      case CuttingVolumeKind::Window:
      {
        if (!part.HasWindow)
        {
          throw error(std::string("a window cut needs a window mapping; the part is a ") +
            PartTypeName(part.Type) + " without one (`cutaway rig --window` attaches one)");
        }
        if (!request.Window && !surface)
        {
          throw error("a window cut needs the part's surface");
        }
        const auto window = request.Window ? request.Window : CachedRigWindow(part, surface);
        if (!window->IsValid())
        {
          throw CutModelError(name, window->Error());
        }
        volume = window->Volume(range);
        what = window->IsFourSided() ? "four-sided window" : "freeform window";
        if (!volume.IsValid() && closed && RigWindowCut::Erosion(range) >= 1.0)
        {
          *closed = true;
          return {};
        }
        break;
      }
      case CuttingVolumeKind::Box:
      case CuttingVolumeKind::Mapping:
        if (kind == CuttingVolumeKind::Box || !tube)
        {
          if (part.Type != PartType::Box && !part.HasFrame)
          {
            throw error(kind == CuttingVolumeKind::Box
                ? std::string("a box cut needs a box frame; the part is a ") +
                  PartTypeName(part.Type)
                : std::string("the part's mapping cannot be cut (a ") + PartTypeName(part.Type) +
                  " without a frame)");
          }
          volume = BoxCuttingVolume(part.Frame, range, request.Box);
          what = part.Type == PartType::Box ? "box" : "box (shell frame)";
          break;
        }
        [[fallthrough]];
      case CuttingVolumeKind::Transverse:
      case CuttingVolumeKind::Wedge:
      default:
      {
        if (!tube)
        {
          throw error(std::string("a ") + CuttingVolumeKindName(kind) +
            " cut needs a tube mapping; the part is a " + PartTypeName(part.Type));
        }
        const RigTubeAxis axis = PartTubeAxis(part);
        TubeCutParameters parameters = request.Tube;
        if (part.Type == PartType::ShortTube)
        {
          parameters.Radius = part.Cylinder.Radius;
        }
        if (request.FitToPart && surface)
        {
          double radius = parameters.Radius; // as the volume kernels take it
          if (!(radius > 0.0))
          {
            radius = 0.0;
            for (double r : axis.Radii)
            {
              radius = std::max(radius, r);
            }
          }
          // The outer radius of a wedge and the half side of a transverse rectangle: each
          // widened to the fit.
          const TubeCutFit fit =
            FitTubeCut(axis, radius, SurfacePoints(surface), { parameters.EndMargin, 1.0 });
          parameters.EndMargin = fit.EndMargin;
          parameters.OuterRadiusScale = std::max(parameters.OuterRadiusScale, fit.OuterRadiusScale);
          parameters.RectangleScale = std::max(parameters.RectangleScale, fit.OuterRadiusScale);
        }
        if (kind == CuttingVolumeKind::Transverse)
        {
          volume = TransverseTubeCuttingVolume(axis, range, parameters);
          what = "transverse tube";
          break;
        }
        ParameterRange r = range;
        if (kind == CuttingVolumeKind::Mapping && r.V1 - r.V0 >= 1.0 - 1e-12)
        {
          r.V0 = 0.0; // the solver's full turn: a round transverse cut
          r.V1 = 1.0;
          r.W0 = 0.0;
        }
        volume = WedgeCuttingVolume(Turned(axis, request.Phase), r, parameters);
        what = "wedge";
        break;
      }
    }
  }
  if (!volume.IsValid())
  {
    throw CutModelError(name,
      "no " + what + " cutting volume for part '" + name +
        "' with that range (empty range, a full-turn ring, a closed window, a window that "
        "misses the part, or a degenerate mapping)");
  }
  if (request.BevelDegrees > 0.0)
  {
    BevelResult bevel =
      BevelCuttingVolumeWithStatus(volume, request.ViewDirection, request.BevelDegrees);
    if (!bevel.Complete)
    {
      if (!warnings)
      {
        throw error("the bevelled cutting volume could not be built: " + bevel.Problem);
      }
      warnings->push_back("part '" + name + "': " + what + " bevel: " + bevel.Problem);
    }
    volume = std::move(bevel.Volume);
  }
  return volume;
}

} // namespace cw
