#include "cwBoxMapping.h"

#include <Eigen/Geometry>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cw
{
namespace
{

/// Flips v so that its largest-magnitude component is positive (ties: the first).
Eigen::Vector3d CanonicalSign(const Eigen::Vector3d& v)
{
  int k = 0;
  for (int i = 1; i < 3; ++i)
  {
    if (std::abs(v(i)) > std::abs(v(k)) + 1e-12)
    {
      k = i;
    }
  }
  return v(k) < 0 ? Eigen::Vector3d(-v) : v;
}

Eigen::Matrix3d SnapToCanonicalAxes(const Eigen::Matrix3d& axes)
{
  // Greedy: the principal axis most aligned with some model axis claims it first.
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  bool axisUsed[3] = { false, false, false }, modelUsed[3] = { false, false, false };
  for (int round = 0; round < 3; ++round)
  {
    int bi = -1, bj = -1;
    double best = -1;
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        if (!axisUsed[i] && !modelUsed[j] && std::abs(axes(j, i)) > best)
        {
          best = std::abs(axes(j, i));
          bi = i;
          bj = j;
        }
      }
    }
    axisUsed[bi] = modelUsed[bj] = true;
    out(bj, bi) = axes(bj, bi) < 0 ? -1.0 : 1.0;
  }
  if (out.col(0).cross(out.col(1)).dot(out.col(2)) < 0)
  {
    out.col(2) = -out.col(2);
  }
  return out;
}

} // namespace

void AxesOfCovariance(const Eigen::Matrix3d& cov, Eigen::Vector3d& variances, Eigen::Matrix3d& axes)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Eigen sorts increasing; we want decreasing variance.
  for (int k = 0; k < 3; ++k)
  {
    variances(k) = std::max(0.0, eig.eigenvalues()(2 - k));
    axes.col(k) = eig.eigenvectors().col(2 - k).normalized();
  }
  axes.col(0) = CanonicalSign(axes.col(0));
  axes.col(1) = CanonicalSign(axes.col(1));
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
}

void PrincipalAxes(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& mean,
  Eigen::Vector3d& variances, Eigen::Matrix3d& axes)
{
  mean.setZero();
  for (const auto& p : points)
  {
    mean += p;
  }
  mean /= static_cast<double>(std::max<size_t>(points.size(), 1));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points)
  {
    const Eigen::Vector3d d = p - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(std::max<size_t>(points.size(), 1));
  AxesOfCovariance(cov, variances, axes);
}

namespace
{

void FinishBox(BoxMapping& box, const std::vector<Eigen::Vector3d>& extent,
  const Eigen::Matrix3d& covariance, const BoxMappingParameters& parameters)
{
  using Mode = BoxMappingParameters::AxesMode;
  if (parameters.Mode == Mode::Canonical)
  {
    box.Axes.setIdentity();
  }
  else if (parameters.Mode == Mode::User)
  {
    Eigen::Vector3d a = parameters.UserAxes[0];
    Eigen::Vector3d b = parameters.UserAxes[1];
    if (!(a.norm() > 0))
    {
      return; // degenerate user axes: Valid stays false
    }
    a.normalize();
    b -= b.dot(a) * a;
    if (!(b.norm() > 1e-12 * parameters.UserAxes[1].norm()))
    {
      return;
    }
    b.normalize();
    box.Axes.col(0) = a;
    box.Axes.col(1) = b;
    box.Axes.col(2) = a.cross(b);
  }
  else if (parameters.SnapToCanonical)
  {
    box.Axes = SnapToCanonicalAxes(box.Axes);
  }
  box.ExtentMin.setConstant(std::numeric_limits<double>::max());
  box.ExtentMax.setConstant(-std::numeric_limits<double>::max());
  for (const auto& p : extent)
  {
    const Eigen::Vector3d t = box.Axes.transpose() * (p - box.Origin);
    box.ExtentMin = box.ExtentMin.cwiseMin(t);
    box.ExtentMax = box.ExtentMax.cwiseMax(t);
  }
  if (extent.empty())
  {
    box.ExtentMin.setZero();
    box.ExtentMax.setZero();
  }
  box.Variances = (box.Axes.transpose() * covariance * box.Axes).diagonal();
  box.Valid = true;
}

} // namespace

BoxMapping FitBoxMappingFromMoments(const Eigen::Vector3d& mean, const Eigen::Matrix3d& covariance,
  const std::vector<Eigen::Vector3d>& extentPoints, const BoxMappingParameters& parameters)
{
  BoxMapping box;
  box.Origin = mean;
  Eigen::Vector3d variances;
  AxesOfCovariance(covariance, variances, box.Axes);
  FinishBox(box, extentPoints, covariance, parameters);
  return box;
}

BoxMapping FitBoxMapping(const std::vector<Eigen::Vector3d>& samples,
  const std::vector<Eigen::Vector3d>& extentPoints, const BoxMappingParameters& parameters)
{
  if (samples.empty())
  {
    return BoxMapping();
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : samples)
  {
    mean += p;
  }
  mean /= static_cast<double>(samples.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : samples)
  {
    cov += (p - mean) * (p - mean).transpose();
  }
  cov /= static_cast<double>(samples.size());
  return FitBoxMappingFromMoments(
    mean, cov, extentPoints.empty() ? samples : extentPoints, parameters);
}

} // namespace cw
