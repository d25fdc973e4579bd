#include "cwAlignmentEvaluation.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace cw
{

std::array<double, 9> Similarity::Orthonormal() const
{
  std::array<double, 9> q = this->Rotation;
  if (this->Mirror)
  {
    q[0] = -q[0];
    q[3] = -q[3];
    q[6] = -q[6];
  }
  return q;
}

std::array<double, 16> Similarity::Matrix() const
{
  const auto q = this->Orthonormal();
  std::array<double, 16> m{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = this->Scale * q[3 * r + c];
    }
    m[4 * r + 3] = this->Translation[r];
  }
  m[15] = 1.0;
  return m;
}

Similarity RandomSimilarity(std::mt19937& rng, bool mirror, double extent)
{
  // A uniformly random unit quaternion (normalized 4-D Gaussian).
  std::normal_distribution<double> g(0.0, 1.0);
  double q[4];
  double len = 0.0;
  for (double& c : q)
  {
    c = g(rng);
    len += c * c;
  }
  len = std::sqrt(len);
  const double w = q[0] / len, x = q[1] / len, y = q[2] / len, z = q[3] / len;
  Similarity s;
  s.Rotation = { { 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
    2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 2 * (x * z - y * w),
    2 * (y * z + x * w), 1 - 2 * (x * x + y * y) } };
  std::uniform_real_distribution<double> logScale(std::log(0.5), std::log(2.0));
  std::uniform_real_distribution<double> shift(-extent, extent);
  s.Scale = std::exp(logScale(rng));
  s.Translation = { { shift(rng), shift(rng), shift(rng) } };
  s.Mirror = mirror;
  return s;
}

SurfaceMesh SubdivideMidpoints(const SurfaceMesh& mesh)
{
  SurfaceMesh out;
  out.Points = mesh.Points;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b)
  {
    const auto key = std::minmax(a, b);
    const auto it = mid.find(key);
    if (it != mid.end())
    {
      return it->second;
    }
    const auto& p = mesh.Points[a];
    const auto& q = mesh.Points[b];
    out.Points.push_back({ { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) } });
    const auto id = static_cast<std::uint32_t>(out.Points.size() - 1);
    mid.emplace(key, id);
    return id;
  };
  const bool selected = !mesh.Selected.empty();
  for (std::size_t i = 0; i < mesh.Triangles.size(); ++i)
  {
    const auto& t = mesh.Triangles[i];
    const auto a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
    out.Triangles.push_back({ { t[0], a, c } });
    out.Triangles.push_back({ { t[1], b, a } });
    out.Triangles.push_back({ { t[2], c, b } });
    out.Triangles.push_back({ { a, b, c } });
    if (selected)
    {
      out.Selected.insert(out.Selected.end(), 4, mesh.Selected[i]);
    }
  }
  return out;
}

SurfaceMesh AddNoise(SurfaceMesh mesh, std::mt19937& rng, double sigma)
{
  std::normal_distribution<double> noise(0.0, sigma);
  for (auto& p : mesh.Points)
  {
    for (double& c : p)
    {
      c += noise(rng);
    }
  }
  return mesh;
}

double RmsRadius(const SurfaceMesh& mesh)
{
  const SsdNormalization n = ComputeSsdNormalization(mesh);
  return std::sqrt(n.Variances[0] + n.Variances[1] + n.Variances[2]);
}

namespace
{
using Vec3 = Eigen::Vector3d;

Vec3 P(const std::array<double, 3>& p)
{
  return Vec3(p[0], p[1], p[2]);
}

double TriangleArea(const SurfaceMesh& m, const std::array<std::uint32_t, 3>& t)
{
  return 0.5 *
    (P(m.Points[t[1]]) - P(m.Points[t[0]])).cross(P(m.Points[t[2]]) - P(m.Points[t[0]])).norm();
}

Eigen::Matrix3d RandomRotation(std::mt19937& rng)
{
  const Similarity s = RandomSimilarity(rng, false, 0.0);
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      R(r, c) = s.Rotation[3 * r + c];
    }
  }
  return R;
}

// Area-weighted random points on the surface.
std::vector<Vec3> SamplePoints(const SurfaceMesh& m, int count, std::mt19937& rng)
{
  std::vector<double> cumulative(m.Triangles.size());
  double total = 0.0;
  for (std::size_t i = 0; i < m.Triangles.size(); ++i)
  {
    total += TriangleArea(m, m.Triangles[i]);
    cumulative[i] = total;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> out;
  out.reserve(count);
  for (int k = 0; k < count && total > 0; ++k)
  {
    const std::size_t i = std::min(m.Triangles.size() - 1,
      static_cast<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) -
        cumulative.begin()));
    double a = u(rng), b = u(rng);
    if (a + b > 1)
    {
      a = 1 - a;
      b = 1 - b;
    }
    const auto& t = m.Triangles[i];
    out.push_back(P(m.Points[t[0]]) + a * (P(m.Points[t[1]]) - P(m.Points[t[0]])) +
      b * (P(m.Points[t[2]]) - P(m.Points[t[0]])));
  }
  return out;
}

// The similarity of a row-major 4 x 4: x -> L x + t.
struct Affine
{
  Eigen::Matrix3d L;
  Vec3 T;
  explicit Affine(const std::array<double, 16>& m)
  {
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->L(r, c) = m[4 * r + c];
      }
      this->T[r] = m[4 * r + 3];
    }
  }
  Vec3 operator()(const Vec3& x) const { return this->L * x + this->T; }
  Vec3 Inverse(const Vec3& y) const { return this->L.partialPivLu().solve(y - this->T); }
  double Scale() const { return std::cbrt(std::abs(this->L.determinant())); }
};
} // namespace

SurfaceMesh DeformLikeClassMember(
  const SurfaceMesh& mesh, std::mt19937& rng, const ClassMemberDeformation& d)
{
  if (!(d.Anisotropy >= 0 && d.Anisotropy <= 0.9) || !(d.Bend >= 0 && d.Bend <= 1) ||
    !(d.CutAway >= 0 && d.CutAway <= 0.5))
  {
    throw std::invalid_argument("class-member deformation: anisotropy must be in [0, 0.9], "
                                "bend in [0, 1] and the cut-away fraction in [0, 0.5]");
  }
  const SsdNormalization n = ComputeSsdNormalization(mesh);
  const double rho = std::sqrt(n.Variances[0] + n.Variances[1] + n.Variances[2]);
  if (!(rho > 0))
  {
    throw std::invalid_argument("class-member deformation: the surface has no area");
  }
  const Vec3 c(n.Center[0], n.Center[1], n.Center[2]);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // Anisotropic scale along random orthogonal axes: L = U S U^T.
  const Eigen::Matrix3d U = RandomRotation(rng);
  Eigen::Vector3d factors;
  for (int i = 0; i < 3; ++i)
  {
    factors[i] = 1.0 + d.Anisotropy * (2 * u(rng) - 1);
  }
  const Eigen::Matrix3d L = U * factors.asDiagonal() * U.transpose();
  // Bend: along direction bd (column 0 of a random frame), by k t^2 rho, t along column 1.
  const Eigen::Matrix3d F = RandomRotation(rng);
  const Vec3 bd = F.col(0), axis = F.col(1);
  const double k = d.Bend * (0.5 + 0.5 * u(rng));
  SurfaceMesh out = mesh;
  for (auto& p : out.Points)
  {
    Vec3 x = L * (P(p) - c);
    const double t = x.dot(axis) / rho;
    x += bd * (k * t * t * rho);
    p = { { c[0] + x[0], c[1] + x[1], c[2] + x[2] } };
  }
  // Cut away the cap of the given area fraction farthest along a random direction.
  if (d.CutAway > 0)
  {
    const Vec3 dir = RandomRotation(rng).col(2);
    std::vector<std::pair<double, std::size_t>> order;
    double total = 0.0;
    for (std::size_t i = 0; i < out.Triangles.size(); ++i)
    {
      const auto& t = out.Triangles[i];
      const Vec3 centroid = (P(out.Points[t[0]]) + P(out.Points[t[1]]) + P(out.Points[t[2]])) / 3;
      order.emplace_back(-centroid.dot(dir), i);
      total += TriangleArea(out, t);
    }
    std::sort(order.begin(), order.end());
    std::vector<char> removed(out.Triangles.size(), 0);
    double cut = 0.0;
    for (const auto& [key, i] : order)
    {
      if (cut >= d.CutAway * total)
      {
        break;
      }
      removed[i] = 1;
      cut += TriangleArea(out, out.Triangles[i]);
    }
    SurfaceMesh kept;
    kept.Points = out.Points;
    const bool selected = !out.Selected.empty();
    for (std::size_t i = 0; i < out.Triangles.size(); ++i)
    {
      if (!removed[i])
      {
        kept.Triangles.push_back(out.Triangles[i]);
        if (selected)
        {
          kept.Selected.push_back(out.Selected[i]);
        }
      }
    }
    out = std::move(kept);
  }
  return out;
}

struct PlacementMeter::Tree
{
  using K = CGAL::Simple_cartesian<double>;
  using Triangle = K::Triangle_3;
  using AabbTree = CGAL::AABB_tree<
    CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::iterator>>>;
  std::vector<Triangle> Triangles;
  AabbTree Aabb;
};

PlacementMeter::PlacementMeter(const SurfaceMesh& source, int samples)
  : Search(std::make_unique<Tree>())
{
  using K = Tree::K;
  for (const auto& t : source.Triangles)
  {
    const auto &a = source.Points[t[0]], &b = source.Points[t[1]], &c = source.Points[t[2]];
    const Tree::Triangle tri(
      K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]), K::Point_3(c[0], c[1], c[2]));
    if (!tri.is_degenerate())
    {
      this->Search->Triangles.push_back(tri);
    }
  }
  if (this->Search->Triangles.empty())
  {
    throw std::invalid_argument("placement error: the source has no area");
  }
  this->Search->Aabb.insert(this->Search->Triangles.begin(), this->Search->Triangles.end());
  this->Search->Aabb.build();
  this->Search->Aabb.accelerate_distance_queries();
  std::mt19937 rng(2004); // the same samples for every placement
  for (const Vec3& p : SamplePoints(source, samples, rng))
  {
    this->Samples.push_back({ { p[0], p[1], p[2] } });
  }
  this->Radius = RmsRadius(source);
}

PlacementMeter::~PlacementMeter() = default;

double PlacementMeter::operator()(
  const std::array<double, 16>& matrix, const std::array<double, 16>& truth) const
{
  using K = Tree::K;
  const Affine m(matrix), t(truth);
  // Distances in the source's frame, scaled back: |x - A(S)| = scale(A) |A^-1 x - S| for a
  // similarity A.
  auto squared = [&](const Affine& from, const Affine& to)
  {
    double sum = 0.0;
    for (const auto& s : this->Samples)
    {
      const Vec3 q = to.Inverse(from(P(s)));
      sum += this->Search->Aabb.squared_distance(K::Point_3(q[0], q[1], q[2]));
    }
    return to.Scale() * to.Scale() * sum / std::max<std::size_t>(1, this->Samples.size());
  };
  const double rms = std::sqrt(0.5 * (squared(m, t) + squared(t, m)));
  return rms / (t.Scale() * this->Radius);
}

double PlacementError(const SurfaceMesh& source, const std::array<double, 16>& matrix,
  const std::array<double, 16>& truth, int samples)
{
  return PlacementMeter(source, samples)(matrix, truth);
}

AlignmentTrial RunAlignmentTrial(const SurfaceMesh& mesh, std::mt19937& rng, bool mirror,
  const AlignmentParameters& parameters, double noise, std::size_t subdivideBelow,
  const ClassMemberDeformation* deformation)
{
  AlignmentTrial trial;
  trial.Truth = RandomSimilarity(rng, mirror);
  SurfaceMesh copy = deformation ? DeformLikeClassMember(mesh, rng, *deformation) : mesh;
  copy = copy.Triangles.size() <= subdivideBelow ? SubdivideMidpoints(copy) : std::move(copy);
  copy = AddNoise(std::move(copy), rng, noise * RmsRadius(mesh));
  const SurfaceMesh target = TransformSurface(copy, trial.Truth.Matrix());
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  trial.Ssd = AlignOptimal(mesh, target, parameters);
  auto t1 = Clock::now();
  trial.Pca = AlignPca(mesh, target, parameters);
  auto t2 = Clock::now();
  trial.SsdSeconds = std::chrono::duration<double>(t1 - t0).count();
  trial.PcaSeconds = std::chrono::duration<double>(t2 - t1).count();
  trial.SsdError = RotationErrorDegrees(trial.Ssd.Rotation, trial.Truth.Orthonormal());
  trial.PcaError = RotationErrorDegrees(trial.Pca.Rotation, trial.Truth.Orthonormal());
  // The rotations' placements with the true centre and scale: the error of the orientation
  // alone, whichever symmetry it picked (the translation by centres of mass and the scale are
  // off by the deformation, for every rotation alike).
  const std::array<double, 16> truth = trial.Truth.Matrix();
  const SsdNormalization sn = ComputeSsdNormalization(mesh);
  auto oriented = [&](const std::array<double, 9>& q)
  {
    std::array<double, 16> m = truth;
    for (int r = 0; r < 3; ++r)
    {
      double moved = truth[4 * r + 3], turned = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        moved += truth[4 * r + c] * sn.Center[c];
        m[4 * r + c] = trial.Truth.Scale * q[3 * r + c];
        turned += m[4 * r + c] * sn.Center[c];
      }
      m[4 * r + 3] = moved - turned; // the source's centre lands where the truth puts it
    }
    return m;
  };
  const PlacementMeter placement(mesh);
  trial.SsdPlacement = placement(oriented(trial.Ssd.Rotation), truth);
  trial.PcaPlacement = placement(oriented(trial.Pca.Rotation), truth);
  // The same for the truth turned by 10 degrees about x, y and z (mean): the placement error
  // that counts as "within 10 degrees" up to a symmetry.
  const Eigen::Matrix3d Q = [&]
  {
    Eigen::Matrix3d q;
    const auto o = trial.Truth.Orthonormal();
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        q(r, c) = o[3 * r + c];
      }
    }
    return q;
  }();
  trial.Placement10 = 0.0;
  for (int axis = 0; axis < 3; ++axis)
  {
    const Eigen::Matrix3d turned =
      Eigen::AngleAxisd(10.0 * 3.14159265358979323846 / 180.0, Vec3::Unit(axis))
        .toRotationMatrix() *
      Q;
    std::array<double, 9> q;
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        q[3 * r + c] = turned(r, c);
      }
    }
    trial.Placement10 += placement(oriented(q), truth) / 3.0;
  }
  auto symmetric = [&](double angle, double p)
  { return std::min(angle, 10.0 * p / std::max(trial.Placement10, 1e-12)); };
  trial.SsdSymmetricError = symmetric(trial.SsdError, trial.SsdPlacement);
  trial.PcaSymmetricError = symmetric(trial.PcaError, trial.PcaPlacement);
  trial.TruthDistance = SsdDistanceAtMatrix(mesh, target, trial.Truth.Matrix(), parameters);
  const auto centre = ComputeSsdNormalization(target).Center;
  for (const double degrees : { 5.0, 10.0 })
  {
    double sum = 0.0;
    for (int axis = 0; axis < 3; ++axis)
    {
      // p -> c + Rot (M p - c)
      const double a = degrees * 3.14159265358979323846 / 180.0;
      std::array<double, 9> rot{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      rot[3 * u + u] = std::cos(a);
      rot[3 * u + v] = -std::sin(a);
      rot[3 * v + u] = std::sin(a);
      rot[3 * v + v] = std::cos(a);
      const std::array<double, 16> m = trial.Truth.Matrix();
      std::array<double, 16> turned = m;
      for (int r = 0; r < 3; ++r)
      {
        double t = centre[r];
        for (int c = 0; c < 3; ++c)
        {
          double l = 0.0;
          for (int k = 0; k < 3; ++k)
          {
            l += rot[3 * r + k] * m[4 * k + c];
          }
          turned[4 * r + c] = l;
          t += rot[3 * r + c] * (m[4 * c + 3] - centre[c]);
        }
        turned[4 * r + 3] = t;
      }
      sum += SsdDistanceAtMatrix(mesh, target, turned, parameters);
    }
    (degrees == 5.0 ? trial.Distance5 : trial.Distance10) = sum / 3.0;
  }
  return trial;
}

} // namespace cw
