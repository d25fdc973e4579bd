#include "cwPartRigging.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

namespace cw
{
namespace
{

Vec3 ToVec(const Eigen::Vector3d& v)
{
  return { { v.x(), v.y(), v.z() } };
}

void MeasureCurve(const SkeletalCurve& curve, ShapeMeasures& m)
{
  if (!curve.IsValid() || !(curve.Length > 0))
  {
    return;
  }
  m.CurveClosure =
    std::clamp(1.0 - (curve.Points.back() - curve.Points.front()).norm() / curve.Length, 0.0, 1.0);
  Eigen::Vector3d mean, variances;
  Eigen::Matrix3d axes;
  PrincipalAxes(curve.Points, mean, variances, axes);
  m.CurvePlanarity = variances(1) > 0 ? std::sqrt(variances(2) / variances(1)) : 0.0;
}

/// The axis of a ring or C (a meniscus, a gasket): normal to the plane of its skeletal curve,
/// through the centre of the circle best fitting the curve (algebraic fit, Kasa 1976), radius
/// that circle's plus the cross-section radius, length the extent of the part along the axis.
/// The hull's cylinder fit is poor for these (their hull is not a cylinder's).
bool RingAxis(
  const SkeletalCurve& curve, const std::vector<Eigen::Vector3d>& points, CylinderFit& fit)
{
  if (curve.Points.size() < 3)
  {
    return false;
  }
  Eigen::Vector3d mean, variances;
  Eigen::Matrix3d axes;
  PrincipalAxes(curve.Points, mean, variances, axes);
  const Eigen::Vector3d u = axes.col(0), v = axes.col(1), normal = axes.col(2);
  Eigen::MatrixXd A(curve.Points.size(), 3);
  Eigen::VectorXd b(curve.Points.size());
  for (size_t i = 0; i < curve.Points.size(); ++i)
  {
    const Eigen::Vector3d d = curve.Points[i] - mean;
    const double x = d.dot(u), y = d.dot(v);
    A.row(i) << x, y, 1.0;
    b(i) = -(x * x + y * y);
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  const double cx = -0.5 * c(0), cy = -0.5 * c(1);
  const double r2 = cx * cx + cy * cy - c(2);
  if (!(r2 > 0) || !std::isfinite(r2))
  {
    return false;
  }
  const Eigen::Vector3d centre = mean + cx * u + cy * v;
  fit.Direction = normal;
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(fit.Direction(i)) > std::abs(fit.Direction(k)) + 1e-12)
    {
      k = i;
    }
  }
  if (fit.Direction(k) < 0)
  {
    fit.Direction = -fit.Direction;
  }
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& p : points)
  {
    const double t = (p - centre).dot(fit.Direction);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  fit.Origin = centre + lo * fit.Direction;
  fit.Length = hi - lo;
  fit.Radius = std::sqrt(r2) + curve.MeanRadius;
  fit.Valid = fit.Length > 0;
  return fit.Valid;
}

} // namespace

double BoxFaceFraction(
  const TriangleMesh& mesh, const Eigen::Matrix3d& candidateAxes, double toleranceDegrees)
{
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> areas;
  normals.reserve(mesh.Triangles.size());
  areas.reserve(mesh.Triangles.size());
  double total = 0.0;
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.Triangles)
  {
    const Eigen::Vector3d c =
      (mesh.Points[t[1]] - mesh.Points[t[0]]).cross(mesh.Points[t[2]] - mesh.Points[t[0]]);
    const double twice = c.norm();
    if (!(twice > 0) || !std::isfinite(twice))
    {
      continue;
    }
    normals.push_back(c / twice);
    areas.push_back(0.5 * twice);
    total += 0.5 * twice;
    tensor += 0.5 * twice * normals.back() * normals.back().transpose();
  }
  if (!(total > 0))
  {
    return 0.0;
  }
  const double cosTolerance = std::cos(std::clamp(toleranceDegrees, 0.0, 45.0) * M_PI / 180);
  auto fraction = [&](const Eigen::Matrix3d& frame)
  {
    double aligned = 0.0;
    for (size_t i = 0; i < normals.size(); ++i)
    {
      if ((frame.transpose() * normals[i]).cwiseAbs().maxCoeff() >= cosTolerance)
      {
        aligned += areas[i];
      }
    }
    return aligned / total;
  };
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(tensor);
  Eigen::Matrix<double, 3, 6> candidates;
  candidates << candidateAxes, eigen.eigenvectors();
  double best = 0.0;
  for (int k = 0; k < 6; ++k)
  {
    const Eigen::Vector3d a = candidates.col(k).normalized();
    if (!a.allFinite())
    {
      continue;
    }
    const Eigen::Vector3d e1 = a.unitOrthogonal(), e2 = a.cross(e1);
    // Side normals' directions round a, weighted so that normals near a count little; at
    // right angles their fourth harmonic adds up, its angle / 4 is the sides' direction.
    std::complex<double> harmonic = 0.0;
    for (size_t i = 0; i < normals.size(); ++i)
    {
      const double x = normals[i].dot(e1), y = normals[i].dot(e2);
      const double r2 = x * x + y * y;
      harmonic += areas[i] * r2 * r2 * std::polar(1.0, 4.0 * std::atan2(y, x));
    }
    const double phase = std::abs(harmonic) > 0 ? std::arg(harmonic) / 4.0 : 0.0;
    Eigen::Matrix3d frame;
    frame.col(0) = a;
    frame.col(1) = std::cos(phase) * e1 + std::sin(phase) * e2;
    frame.col(2) = a.cross(frame.col(1));
    best = std::max(best, fraction(frame));
  }
  return best;
}

PartRigging ComputePartRigging(
  const TriangleMesh& input, const PartRiggingParameters& par, const PartType* userType)
{
  PartRigging out;
  const double diagonal = BoundingDiagonal(input.Points);
  const TriangleMesh mesh =
    MergeCoincidentPoints(input, std::clamp(par.MergeTolerance, 0.0, 1e-2) * diagonal);
  if (mesh.Points.empty())
  {
    return out;
  }

  // Hull samples: the paper's input to PCA and the cylinder fit. A flat or degenerate part
  // has no hull volume; its own surface is sampled instead.
  const TriangleMesh hull = ConvexHull(mesh.Points);
  const TriangleMesh& sampled = hull.Triangles.empty() ? mesh : hull;
  const int count = std::clamp(par.NumberOfSamples, 16, 1000000);
  SurfaceSamples samples = SampleSurface(sampled, count, par.Seed);
  if (samples.Points.empty())
  {
    samples.Points = mesh.Points; // no area at all: fall back to the points themselves
  }
  const std::vector<Eigen::Vector3d>& extent = hull.Triangles.empty() ? mesh.Points : hull.Points;

  // The paper samples the hull for PCA; the same area-weighted distribution is integrated
  // exactly here (the limit of infinitely many samples): at 8192 samples the axes of a
  // 30 x 20 x 12 box were still 1.6 degrees off.
  Eigen::Vector3d mean;
  Eigen::Matrix3d covariance;
  if (SurfaceMoments(sampled, mean, covariance))
  {
    out.Box = FitBoxMappingFromMoments(mean, covariance, extent, par.Box);
  }
  else
  {
    out.Box = FitBoxMapping(samples.Points, extent, par.Box);
  }
  SkeletalCurveParameters curvePar = par.Curve;
  curvePar.MergePoints = false;
  out.Curve = ExtractSkeletalCurve(mesh, curvePar);
  SurfaceSamples fitSamples = samples;
  const size_t fitCount = static_cast<size_t>(std::clamp(par.NumberOfFitSamples, 16, count));
  if (fitSamples.Points.size() > fitCount)
  {
    fitSamples.Points.resize(fitCount);
  }
  if (fitSamples.Normals.size() > fitCount)
  {
    fitSamples.Normals.resize(fitCount);
  }
  out.Cylinder = FitCylinder(fitSamples, extent, par.Cylinder);

  ShapeMeasures& m = out.Measures;
  double capArea = 0.0;
  m.Area = SurfaceArea(mesh);
  m.Volume = ClosedVolume(mesh, &capArea);
  m.Thickness = m.Area + capArea > 0 ? 2.0 * m.Volume / (m.Area + capArea) : 0.0;
  m.CrossSectionAspect = m.Thickness > 0 ? out.Curve.MeanRadius / m.Thickness : 1e6;
  m.Slenderness =
    out.Curve.MeanRadius > 0 ? out.Curve.GeodesicExtent / (2.0 * out.Curve.MeanRadius) : 1.0;
  MeasureCurve(out.Curve, m);
  if (out.Cylinder.Valid)
  {
    m.CylinderResidual = out.Cylinder.RelativeResidual;
    m.CylinderSideFraction = out.Cylinder.SideFraction;
    m.CylinderCoverage = out.Cylinder.AngularCoverage;
    m.CylinderAspect = out.Cylinder.Length / (2.0 * out.Cylinder.Radius);
  }
  const double hullVolume = hull.Triangles.empty() ? 0.0 : ClosedVolume(hull);
  m.Solidity = hullVolume > 0 ? std::min(1.0, m.Volume / hullVolume) : 0.0;
  const Eigen::Vector3d& var = out.Box.Variances;
  m.Elongation = var(1) > 0 ? std::sqrt(var(0) / var(1)) : 1e6;
  m.Flatness = var(2) > 0 ? std::sqrt(var(1) / var(2)) : 1e6;
  m.BoxFaces = BoxFaceFraction(mesh, out.Box.Axes);

  out.Typing = ClassifyPart(m, par.Typing);
  out.Type = userType ? *userType : out.Typing.Type;
  out.Auto = userType == nullptr;
  out.Confidence = userType ? 1.0 : out.Typing.Confidence;
  // A ring typed short_tube by its curve (not a solid of revolution filling its hull) takes
  // the ring's axis: the hull of a C is no cylinder, whatever its fit residual says.
  const bool solidOfRevolution = out.Cylinder.Valid &&
    m.CylinderResidual < 2 * par.Typing.CylinderResidual && m.CylinderCoverage >= 0.7 &&
    m.Solidity >= par.Typing.CylinderSolidity;
  if (out.Type == PartType::ShortTube && !solidOfRevolution &&
    m.CurveClosure > par.Typing.RingClosure)
  {
    CylinderFit ring = out.Cylinder;
    if (RingAxis(out.Curve, extent, ring))
    {
      ring.RelativeResidual = out.Cylinder.RelativeResidual;
      out.Cylinder = ring;
    }
  }
  if ((out.Type == PartType::LongTube && !out.Curve.IsValid()) ||
    (out.Type == PartType::ShortTube && !out.Cylinder.Valid))
  {
    out.Type = PartType::Box;
    out.Confidence = out.Typing.Probabilities[static_cast<int>(PartType::Box)];
  }
  return out;
}

RigPart ToRigPart(const std::string& name, const PartRigging& r)
{
  RigPart part;
  part.Name = name;
  part.Type = r.Type;
  part.Confidence = std::clamp(r.Confidence, 0.0, 1.0);
  part.Auto = r.Auto;
  if (r.Box.Valid)
  {
    part.HasFrame = r.Type == PartType::Box || r.Type == PartType::Shell;
    part.Frame.Origin = ToVec(r.Box.Origin);
    for (int k = 0; k < 3; ++k)
    {
      part.Frame.Axes[k] = ToVec(r.Box.Axes.col(k));
    }
    part.Frame.ExtentMin = ToVec(r.Box.ExtentMin);
    part.Frame.ExtentMax = ToVec(r.Box.ExtentMax);
  }
  for (size_t i = 0; i < r.Curve.Points.size(); ++i)
  {
    part.Tube.Points.push_back(ToVec(r.Curve.Points[i]));
    part.Tube.Tangents.push_back(ToVec(r.Curve.Tangents[i]));
    part.Tube.Normals.push_back(ToVec(r.Curve.Normals[i]));
    part.Tube.Binormals.push_back(ToVec(r.Curve.Binormals[i]));
  }
  part.Tube.Radii = r.Curve.Radii;
  part.Cylinder.Origin = ToVec(r.Cylinder.Origin);
  part.Cylinder.Direction = ToVec(r.Cylinder.Direction);
  part.Cylinder.Radius = r.Cylinder.Radius;
  part.Cylinder.Length = r.Cylinder.Length;
  return part;
}

} // namespace cw
