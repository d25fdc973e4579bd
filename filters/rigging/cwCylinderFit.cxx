#include "cwCylinderFit.h"

#include "cwBoxMapping.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cw
{
namespace
{

struct Candidate
{
  Eigen::Vector3d Axis;
  Eigen::Vector3d Point;
  double Radius = 0.0;
  double Residual = std::numeric_limits<double>::infinity();
  double SideFraction = 0.0;
  double Coverage = 0.0;
  int Iterations = 0;
};

void Basis(const Eigen::Vector3d& a, Eigen::Vector3d& e1, Eigen::Vector3d& e2)
{
  e1 = (std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  e1 = (e1 - e1.dot(a) * a).normalized();
  e2 = a.cross(e1);
}

double RadialDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, const Eigen::Vector3d& a)
{
  const Eigen::Vector3d d = p - c;
  return (d - d.dot(a) * a).norm();
}

double AngularCoverage(
  const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& c, const Eigen::Vector3d& a)
{
  Eigen::Vector3d e1, e2;
  Basis(a, e1, e2);
  bool sector[16] = {};
  for (const auto& p : pts)
  {
    const Eigen::Vector3d d = p - c;
    const double angle = std::atan2(d.dot(e2), d.dot(e1)); // [-pi, pi]
    sector[std::clamp(static_cast<int>((angle + M_PI) / (2 * M_PI) * 16), 0, 15)] = true;
  }
  return static_cast<double>(std::count(sector, sector + 16, true)) / 16.0;
}

/// Levenberg-Marquardt on r_i = |(p_i - c) x a| - R over 5 local parameters: the axis tilted
/// by (u, v) along e1, e2, the axis point moved by (s, t) along e1, e2, and the radius.
int Refine(const std::vector<Eigen::Vector3d>& pts, Eigen::Vector3d& a, Eigen::Vector3d& c,
  double& radius, int maxIterations)
{
  const int m = static_cast<int>(pts.size());
  auto residuals =
    [&](const Eigen::Vector3d& ax, const Eigen::Vector3d& cp, double r, Eigen::VectorXd& out)
  {
    out.resize(m);
    for (int i = 0; i < m; ++i)
    {
      out(i) = RadialDistance(pts[i], cp, ax) - r;
    }
  };
  Eigen::VectorXd res, res2;
  residuals(a, c, radius, res);
  double cost = res.squaredNorm();
  double lambda = 1e-3;
  int it = 0;
  for (; it < maxIterations; ++it)
  {
    Eigen::Vector3d e1, e2;
    Basis(a, e1, e2);
    auto apply =
      [&](const Eigen::Matrix<double, 5, 1>& x, Eigen::Vector3d& ax, Eigen::Vector3d& cp, double& r)
    {
      ax = (a + x(0) * e1 + x(1) * e2).normalized();
      cp = c + x(2) * e1 + x(3) * e2;
      r = radius + x(4);
    };
    // Forward-difference Jacobian (the data are normalised to unit scale).
    Eigen::MatrixXd J(m, 5);
    const double h = 1e-7;
    for (int k = 0; k < 5; ++k)
    {
      Eigen::Matrix<double, 5, 1> x = Eigen::Matrix<double, 5, 1>::Zero();
      x(k) = h;
      Eigen::Vector3d ax, cp;
      double r;
      apply(x, ax, cp, r);
      residuals(ax, cp, r, res2);
      J.col(k) = (res2 - res) / h;
    }
    const Eigen::Matrix<double, 5, 5> JtJ = J.transpose() * J;
    const Eigen::Matrix<double, 5, 1> Jtr = J.transpose() * res;
    bool accepted = false;
    for (int tries = 0; tries < 10 && !accepted; ++tries)
    {
      Eigen::Matrix<double, 5, 5> A = JtJ;
      for (int k = 0; k < 5; ++k)
      {
        A(k, k) += lambda * std::max(JtJ(k, k), 1e-12);
      }
      const Eigen::Matrix<double, 5, 1> step = -A.ldlt().solve(Jtr);
      Eigen::Vector3d ax, cp;
      double r;
      apply(step, ax, cp, r);
      residuals(ax, cp, r, res2);
      const double newCost = res2.squaredNorm();
      if (std::isfinite(newCost) && newCost < cost)
      {
        const double gain = cost - newCost;
        a = ax;
        c = cp;
        radius = r;
        res = res2;
        cost = newCost;
        lambda = std::max(lambda / 3.0, 1e-12);
        accepted = true;
        if (step.norm() < 1e-12 || gain < 1e-15 * std::max(cost, 1e-30))
        {
          return it + 1;
        }
      }
      else
      {
        lambda *= 4.0;
      }
    }
    if (!accepted)
    {
      break;
    }
  }
  return it;
}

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

} // namespace

CylinderFit FitCylinder(const SurfaceSamples& samples,
  const std::vector<Eigen::Vector3d>& extentPoints, const CylinderFitParameters& parameters)
{
  CylinderFit fit;
  const size_t n = samples.Points.size();
  if (n < 6)
  {
    return fit;
  }
  const bool haveNormals = samples.Normals.size() == n;
  // Normalise to unit scale for a well-conditioned fit.
  Eigen::Vector3d mean, variances;
  Eigen::Matrix3d axes;
  PrincipalAxes(samples.Points, mean, variances, axes);
  const double scale = std::sqrt(std::max(variances.sum(), 1e-300));
  std::vector<Eigen::Vector3d> unit(n);
  for (size_t i = 0; i < n; ++i)
  {
    unit[i] = (samples.Points[i] - mean) / scale;
  }

  std::vector<Eigen::Vector3d> starts = { axes.col(0), axes.col(1), axes.col(2) };
  if (haveNormals)
  {
    Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
    for (const auto& nrm : samples.Normals)
    {
      tensor += nrm * nrm.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
    const Eigen::Vector3d ev = eig.eigenvalues();
    // The eigenvalue farthest from the mean of the other two marks the symmetry axis.
    int odd = 0;
    double oddness = -1;
    for (int k = 0; k < 3; ++k)
    {
      const double others = 0.5 * (ev((k + 1) % 3) + ev((k + 2) % 3));
      if (std::abs(ev(k) - others) > oddness)
      {
        oddness = std::abs(ev(k) - others);
        odd = k;
      }
    }
    starts.insert(starts.begin(), eig.eigenvectors().col(odd).normalized());
  }

  const double sideSin =
    std::sin(std::clamp(parameters.SideAngle, 1.0, 90.0) * M_PI / 180.0) + 1e-12;
  Candidate best;
  double bestScore = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& start : starts)
  {
    Candidate cand;
    cand.Axis = start;
    cand.Point = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector3d> side;
    for (int round = 0; round < std::clamp(parameters.Refits, 1, 20); ++round)
    {
      side.clear();
      for (size_t i = 0; i < n; ++i)
      {
        if (!haveNormals || std::abs(samples.Normals[i].dot(cand.Axis)) < sideSin)
        {
          side.push_back(unit[i]);
        }
      }
      if (side.size() < 6)
      {
        break;
      }
      if (round == 0)
      {
        // Start at the side samples' mean and mean radial distance.
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (const auto& p : side)
        {
          c += p;
        }
        cand.Point = c / static_cast<double>(side.size());
        double r = 0;
        for (const auto& p : side)
        {
          r += RadialDistance(p, cand.Point, cand.Axis);
        }
        cand.Radius = r / static_cast<double>(side.size());
      }
      cand.Iterations += Refine(side, cand.Axis, cand.Point, cand.Radius,
        std::clamp(parameters.MaximumIterations, 1, 1000));
    }
    if (side.size() < 6 || !(cand.Radius > 0))
    {
      continue;
    }
    double sq = 0;
    for (const auto& p : side)
    {
      const double r = RadialDistance(p, cand.Point, cand.Axis) - cand.Radius;
      sq += r * r;
    }
    cand.Residual = std::sqrt(sq / static_cast<double>(side.size())) / cand.Radius;
    cand.SideFraction = static_cast<double>(side.size()) / static_cast<double>(n);
    cand.Coverage = AngularCoverage(side, cand.Point, cand.Axis);
    // A good fit to a handful of samples, or to samples on one side of the axis, is no fit.
    const double score =
      cand.Residual / std::min(1.0, cand.SideFraction / 0.25) / std::min(1.0, cand.Coverage / 0.75);
    if (score < bestScore)
    {
      bestScore = score;
      best = cand;
    }
  }
  if (!std::isfinite(bestScore))
  {
    return fit;
  }
  fit.Direction = CanonicalSign(best.Axis.normalized());
  const Eigen::Vector3d point = mean + scale * best.Point;
  fit.Radius = scale * best.Radius;
  fit.RelativeResidual = best.Residual;
  fit.SideFraction = best.SideFraction;
  fit.AngularCoverage = best.Coverage;
  fit.Iterations = best.Iterations;
  const std::vector<Eigen::Vector3d>& extent = extentPoints.empty() ? samples.Points : extentPoints;
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for (const auto& p : extent)
  {
    const double t = (p - point).dot(fit.Direction);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  fit.Origin = point + lo * fit.Direction;
  fit.Length = hi - lo;
  fit.Valid = fit.Length > 0 && fit.Radius > 0 && std::isfinite(fit.Radius);
  return fit;
}

} // namespace cw
