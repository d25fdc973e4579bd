#include "cwSurfaceIcp.h"

#include "cwCancelPoll.h"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace cw
{

namespace
{
using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using PointMap = CGAL::Pointer_property_map<Point>::type;
using Traits = CGAL::Search_traits_adapter<std::size_t, PointMap, CGAL::Search_traits_3<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;

struct Samples
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<Eigen::Vector3d> Normals;
};

// Area-uniform samples with their face normals, after mapping by the affine (A, t).
Samples Sample(const SurfaceMesh& mesh, int count, const Eigen::Matrix3d& A,
  const Eigen::Vector3d& t, unsigned seed)
{
  std::vector<double> cumulative;
  cumulative.reserve(mesh.Triangles.size());
  double total = 0.0;
  for (const auto& tri : mesh.Triangles)
  {
    const Eigen::Vector3d a(mesh.Points[tri[0]].data()), b(mesh.Points[tri[1]].data()),
      c(mesh.Points[tri[2]].data());
    total += 0.5 * (b - a).cross(c - a).norm();
    cumulative.push_back(total);
  }
  Samples s;
  if (!(total > 0.0))
  {
    return s;
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Matrix3d normalMap = A.inverse().transpose();
  for (int i = 0; i < count; ++i)
  {
    const double x = u(rng) * total;
    const std::size_t k = std::min<std::size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), x) - cumulative.begin(),
      cumulative.size() - 1);
    const auto& tri = mesh.Triangles[k];
    const Eigen::Vector3d a(mesh.Points[tri[0]].data()), b(mesh.Points[tri[1]].data()),
      c(mesh.Points[tri[2]].data());
    double r1 = u(rng), r2 = u(rng);
    if (r1 + r2 > 1.0)
    {
      r1 = 1.0 - r1;
      r2 = 1.0 - r2;
    }
    const Eigen::Vector3d p = a + r1 * (b - a) + r2 * (c - a);
    const Eigen::Vector3d n = normalMap * (b - a).cross(c - a);
    if (!(n.norm() > 0.0))
    {
      continue;
    }
    s.Points.push_back(A * p + t);
    s.Normals.push_back(n.normalized());
  }
  return s;
}

struct Pair
{
  Eigen::Vector3d P; ///< on the moving (source) side
  Eigen::Vector3d Q; ///< on the fixed side
  Eigen::Vector3d N; ///< plane normal at the fixed or the moving point
  double Distance;
};
} // namespace

std::array<double, 16> RefineByIcp(const SurfaceMesh& source, const SurfaceMesh& target,
  const std::array<double, 16>& m, const IcpParameters& parameters)
{
  Eigen::Matrix3d L;
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      L(r, c) = m[4 * r + c];
    }
    t[r] = m[4 * r + 3];
  }
  const int count = std::max(100, parameters.Samples);
  // Source samples already mapped onto the target; both sides then move together.
  Samples a = Sample(source, count, L, t, 1u);
  const Samples b = Sample(target, count, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), 2u);
  if (a.Points.size() < 10 || b.Points.size() < 10)
  {
    return m;
  }
  std::vector<Point> bp;
  for (const auto& p : b.Points)
  {
    bp.emplace_back(p.x(), p.y(), p.z());
  }
  const PointMap bMap(bp.data());
  const Tree bTree(boost::counting_iterator<std::size_t>(0),
    boost::counting_iterator<std::size_t>(bp.size()), Tree::Splitter(), Traits(bMap));
  const Search::Distance bDistance(bMap);

  // Accumulated motion (R, d) applied to the mapped source: x -> R x + d (R a rotation, or
  // with Affine a general map).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  std::vector<Point> ap;
  for (const auto& p : a.Points)
  {
    ap.emplace_back(p.x(), p.y(), p.z());
  }
  const PointMap aMap(ap.data());
  const Tree aTree(boost::counting_iterator<std::size_t>(0),
    boost::counting_iterator<std::size_t>(ap.size()), Tree::Splitter(), Traits(aMap));
  const Search::Distance aDistance(aMap);
  std::vector<Pair> pairs;
  for (int iteration = 0; iteration < parameters.Iterations; ++iteration)
  {
    PollCancel(parameters.Cancel, "align");
    pairs.clear();
    std::vector<Eigen::Vector3d> moved(a.Points.size()), movedNormals(a.Points.size());
    const Eigen::Matrix3d normalMap = R.inverse().transpose(); // R itself when rigid
    for (std::size_t i = 0; i < a.Points.size(); ++i)
    {
      moved[i] = R * a.Points[i] + d;
      movedNormals[i] = (normalMap * a.Normals[i]).normalized();
    }
    // Source -> target (target's normal) ...
    for (std::size_t i = 0; i < moved.size(); ++i)
    {
      const Search search(
        bTree, Point(moved[i].x(), moved[i].y(), moved[i].z()), 1, 0, true, bDistance);
      const std::size_t j = search.begin()->first;
      pairs.push_back({ moved[i], b.Points[j], b.Normals[j], std::sqrt(search.begin()->second) });
    }
    // ... and target -> source (the source's normal), so neither side's extra parts pull:
    // the fixed tree of the unmoved source samples, queried at R^T (q - d).
    const Eigen::Matrix3d Rt = R.inverse(); // the transpose when rigid
    for (std::size_t j = 0; j < b.Points.size(); ++j)
    {
      const Eigen::Vector3d back = Rt * (b.Points[j] - d);
      const Search search(aTree, Point(back.x(), back.y(), back.z()), 1, 0, true, aDistance);
      const std::size_t i = search.begin()->first;
      pairs.push_back(
        { moved[i], b.Points[j], movedNormals[i], std::sqrt(search.begin()->second) });
    }
    std::vector<double> distances;
    distances.reserve(pairs.size());
    for (const auto& p : pairs)
    {
      distances.push_back(p.Distance);
    }
    std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
    const double median = distances[distances.size() / 2];
    const double cutoff = parameters.Trim * std::max(median, 1e-12);
    // Linearized point-to-plane: r = (p - q).n + w.(p x n) + dt.n about the centroid of the
    // pairs (better conditioned).
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    int used = 0;
    for (const auto& p : pairs)
    {
      if (p.Distance <= cutoff)
      {
        centre += p.P;
        ++used;
      }
    }
    if (used < 6)
    {
      break;
    }
    centre /= used;
    if (parameters.Affine)
    {
      // x -> R x + d with R general: r = n.(R (x - centre) + d' - q), d' = d + R centre,
      // exactly linear in (R, d'); damped towards the current R (lambda) so that one
      // iteration's pairs cannot collapse the map.
      Eigen::Matrix<double, 12, 12> H = Eigen::Matrix<double, 12, 12>::Zero();
      Eigen::Matrix<double, 12, 1> g = Eigen::Matrix<double, 12, 1>::Zero();
      double spread = 0.0;
      for (const auto& p : pairs)
      {
        if (p.Distance > cutoff)
        {
          continue;
        }
        // The unmoved (mapped-source) point: p.P = R x + d.
        const Eigen::Vector3d x = Rt * (p.P - d) - Rt * (centre - d);
        Eigen::Matrix<double, 12, 1> J;
        for (int r = 0; r < 3; ++r)
        {
          for (int c = 0; c < 3; ++c)
          {
            J[3 * r + c] = p.N[r] * x[c];
          }
          J[9 + r] = p.N[r];
        }
        H.selfadjointView<Eigen::Upper>().rankUpdate(J);
        g += J * p.N.dot(p.Q);
        spread += x.squaredNorm();
      }
      H = H.selfadjointView<Eigen::Upper>();
      const double lambda = 0.05 * spread / 3.0;
      Eigen::Matrix<double, 12, 1> current;
      const Eigen::Vector3d dc = R * (Rt * (centre - d)) + d; // d' of the current map
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          current[3 * r + c] = R(r, c);
        }
        current[9 + r] = dc[r];
      }
      for (int k = 0; k < 9; ++k)
      {
        H(k, k) += lambda;
        g[k] += lambda * current[k];
      }
      const Eigen::Matrix<double, 12, 1> theta = H.ldlt().solve(g);
      if (!theta.allFinite())
      {
        break;
      }
      Eigen::Matrix3d A;
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          A(r, c) = theta[3 * r + c];
        }
      }
      // Keep the stretch bounded: A = U S V^T, S clamped about its geometric mean.
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
      Eigen::Vector3d sv = svd.singularValues();
      if (!(sv.minCoeff() > 0))
      {
        break;
      }
      const double mean = std::cbrt(sv.prod());
      const double x = std::max(1.0, parameters.MaxAnisotropy);
      for (int k = 0; k < 3; ++k)
      {
        sv[k] = std::clamp(sv[k], mean / x, mean * x);
      }
      A = svd.matrixU() * sv.asDiagonal() * svd.matrixV().transpose();
      const Eigen::Vector3d dNew = theta.tail<3>();
      // The anchor: R (y - centre') + d' with centre' = Rt (centre - d) the unmoved centroid.
      const Eigen::Vector3d anchor = Rt * (centre - d);
      const Eigen::Matrix3d previous = R;
      const Eigen::Vector3d previousD = d;
      R = A;
      d = dNew - A * anchor;
      const double change = (R - previous).norm();
      if (change < 1e-4 && (d - previousD).norm() < 1e-3 * std::max(median, 1e-12))
      {
        break;
      }
      continue;
    }
    // Normal equations accumulated in plain arrays (Eigen's 6 x 6 outer products dominate
    // unoptimized builds).
    double h[6][6] = {}, gv[6] = {};
    for (const auto& p : pairs)
    {
      if (p.Distance > cutoff)
      {
        continue;
      }
      const Eigen::Vector3d arm = p.P - centre;
      const double J[6] = { arm.y() * p.N.z() - arm.z() * p.N.y(),
        arm.z() * p.N.x() - arm.x() * p.N.z(), arm.x() * p.N.y() - arm.y() * p.N.x(), p.N.x(),
        p.N.y(), p.N.z() };
      const double r = (p.P.x() - p.Q.x()) * p.N.x() + (p.P.y() - p.Q.y()) * p.N.y() +
        (p.P.z() - p.Q.z()) * p.N.z();
      for (int u = 0; u < 6; ++u)
      {
        for (int v = u; v < 6; ++v)
        {
          h[u][v] += J[u] * J[v];
        }
        gv[u] += J[u] * r;
      }
    }
    Eigen::Matrix<double, 6, 6> H;
    Eigen::Matrix<double, 6, 1> g;
    for (int u = 0; u < 6; ++u)
    {
      for (int v = 0; v < 6; ++v)
      {
        H(u, v) = u <= v ? h[u][v] : h[v][u];
      }
      g[u] = gv[u];
    }
    const Eigen::Matrix<double, 6, 1> x = H.ldlt().solve(-g);
    if (!x.allFinite())
    {
      break;
    }
    const Eigen::Vector3d w = x.head<3>();
    const double angle = w.norm();
    const Eigen::Matrix3d dR = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                         : Eigen::Matrix3d::Identity();
    // x -> dR (x - centre) + centre + dt
    R = dR * R;
    d = dR * (d - centre) + centre + x.tail<3>();
    // Converged: a step below 0.001 degree and a thousandth of the median pair distance.
    if (angle < 2e-5 && x.tail<3>().norm() < 1e-3 * std::max(median, 1e-12))
    {
      break;
    }
  }
  // Final map: p -> R (L p + t) + d.
  const Eigen::Matrix3d L2 = R * L;
  const Eigen::Vector3d t2 = R * t + d;
  std::array<double, 16> out = m;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[4 * r + c] = L2(r, c);
    }
    out[4 * r + 3] = t2[r];
  }
  return out;
}

} // namespace cw
