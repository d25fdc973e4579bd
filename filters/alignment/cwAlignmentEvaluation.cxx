#include "cwAlignmentEvaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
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

AlignmentTrial RunAlignmentTrial(const SurfaceMesh& mesh, std::mt19937& rng, bool mirror,
  const AlignmentParameters& parameters, double noise, std::size_t subdivideBelow)
{
  AlignmentTrial trial;
  trial.Truth = RandomSimilarity(rng, mirror);
  SurfaceMesh copy = mesh.Triangles.size() <= subdivideBelow ? SubdivideMidpoints(mesh) : mesh;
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
