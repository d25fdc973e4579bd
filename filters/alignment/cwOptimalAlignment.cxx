#include "cwOptimalAlignment.h"

#include "cwAlignmentEvaluation.h"

#include "cwCancelPoll.h"
#include "cwResourceLimits.h"

#include "cwSo3Correlation.h"
#include "cwSurfaceIcp.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cw
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Mat3 = Eigen::Matrix3d;

Mat3 ToMat(const std::array<double, 9>& a)
{
  Mat3 m;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m(r, c) = a[3 * r + c];
    }
  }
  return m;
}

std::array<double, 9> ToArray(const Mat3& m)
{
  std::array<double, 9> a;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[3 * r + c] = m(r, c);
    }
  }
  return a;
}

void CheckParameters(const AlignmentParameters& p)
{
  CheckGridSize("alignment grid size", static_cast<uint64_t>(std::max(0, p.GridSize)));
  if (p.GridSize < 16 || p.GridSize > 256 || p.GridSize % 2 != 0)
  {
    throw std::invalid_argument("alignment grid size must be even and in 16..256");
  }
  if (p.Bandwidth < 4 || p.Bandwidth > 32)
  {
    throw std::invalid_argument("alignment bandwidth must be in 4..32");
  }
  if (p.Candidates < 1 || p.Candidates > 64)
  {
    throw std::invalid_argument("alignment candidates must be in 1..64");
  }
  if (p.Finish < 1 || p.Finish > 8)
  {
    throw std::invalid_argument("alignment finish count must be in 1..8");
  }
  if (!(p.MaxAnisotropy >= 1.0) || p.MaxAnisotropy > 4.0)
  {
    throw std::invalid_argument("alignment maximum anisotropy must be in [1, 4]");
  }
  if (!(p.RefineTolerance > 0.0) || p.RefineTolerance > 10.0)
  {
    throw std::invalid_argument("alignment refinement tolerance must be in (0, 10] degrees");
  }
}

// One surface on its SSD grid: centre and scale (no rotation: the SO(3) search is global),
// R (boundary voxels, unit norm) and E (squared distance transform, unit norm).
struct PreparedSurface
{
  SsdNormalization Normalization; ///< with the principal axes (for PCA)
  SsdGrid Grid;
  std::vector<Eigen::Vector3d> Points; ///< voxel centres relative to the grid centre
};

// Tells parameters.Progress, when set, the step and its share of the whole.
void Tell(const AlignmentParameters& parameters, const std::string& step, double fraction)
{
  if (parameters.Progress)
  {
    parameters.Progress(step, std::min(1.0, std::max(0.0, fraction)));
  }
}

PreparedSurface Prepare(const SurfaceMesh& mesh, const AlignmentParameters& p)
{
  SsdParameters sp;
  sp.GridSize = p.GridSize;
  // Section 7.2's "twice the mean variance is 32 voxels" of a 64^3 grid, at any grid size.
  sp.TwiceRmsRadius = 0.5 * p.GridSize;
  PreparedSurface s;
  s.Normalization = ComputeSsdNormalization(mesh, sp);
  SsdNormalization unrotated = s.Normalization;
  unrotated.Axes = { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  s.Grid = ComputeSsdGrid(RasterizeSurface(mesh, unrotated, sp), sp.Weight);
  const std::uint32_t n = static_cast<std::uint32_t>(p.GridSize);
  const double h = 0.5 * p.GridSize;
  s.Points.reserve(s.Grid.Voxels.size());
  for (const std::uint32_t v : s.Grid.Voxels)
  {
    s.Points.emplace_back((v % n) + 0.5 - h, ((v / n) % n) + 0.5 - h, (v / (n * n)) + 0.5 - h);
  }
  return s;
}

// sum_i value_i E(M p_i + c), M row-major 3 x 3 (plain loops: this is the refinement's inner
// loop, and Eigen's small products are slow in unoptimized builds).
double SumOver(const PreparedSurface& s, const std::vector<float>& E, const double* M, double c)
{
  const int n = s.Grid.GridSize;
  double d = 0.0;
  for (std::size_t i = 0; i < s.Points.size(); ++i)
  {
    const double x = s.Points[i].x(), y = s.Points[i].y(), z = s.Points[i].z();
    d += s.Grid.Values[i] *
      Trilinear(E, n, M[0] * x + M[1] * y + M[2] * z + c, M[3] * x + M[4] * y + M[5] * z + c,
        M[6] * x + M[7] * y + M[8] * z + c);
  }
  return d;
}

// d(G) = sum_v R_A(v) E_B(G v) + sum_u R_B(u) E_A(G^T u): the SSD distance of section 5 with
// the source turned (and possibly reflected) by the orthonormal G about the grid centres.
double VoxelDistance(const PreparedSurface& a, const PreparedSurface& b, const Mat3& G)
{
  const double c = 0.5 * a.Grid.GridSize;
  double M[9], Mt[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      M[3 * r + k] = G(r, k);
      Mt[3 * r + k] = G(k, r);
    }
  }
  return SumOver(a, b.Grid.E, M, c) + SumOver(b, a.Grid.E, Mt, c);
}

Mat3 AxisRotation(int axis, double radians)
{
  return Eigen::AngleAxisd(radians, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// Pattern search over small rotations G <- Rot(axis, +-step) G, halving the step when no
// move improves, down to the tolerance (degrees).
double Refine(const PreparedSurface& a, const PreparedSurface& b, Mat3& G, double stepDegrees,
  double toleranceDegrees, int maxEvaluations, const CancelFlag* cancel)
{
  double best = VoxelDistance(a, b, G);
  int evaluations = 1;
  double step = stepDegrees * Pi / 180.0;
  const double tolerance = toleranceDegrees * Pi / 180.0;
  while (step >= tolerance && evaluations < maxEvaluations)
  {
    PollCancel(cancel, "align"); // per batch of 6 rotations
    double bestMove = best;
    Mat3 bestG = G;
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const double sign : { -1.0, 1.0 })
      {
        const Mat3 candidate = AxisRotation(axis, sign * step) * G;
        const double d = VoxelDistance(a, b, candidate);
        ++evaluations;
        if (d < bestMove)
        {
          bestMove = d;
          bestG = candidate;
        }
      }
    }
    if (bestMove < best)
    {
      best = bestMove;
      G = bestG;
    }
    else
    {
      step *= 0.5;
    }
  }
  // Keep G orthonormal after many products.
  Eigen::JacobiSVD<Mat3> svd(G, Eigen::ComputeFullU | Eigen::ComputeFullV);
  G = svd.matrixU() * svd.matrixV().transpose();
  return best;
}

AlignmentResult Compose(
  const PreparedSurface& source, const PreparedSurface& target, const Mat3& G, double distance)
{
  AlignmentResult r;
  r.Scale = source.Normalization.Scale / target.Normalization.Scale;
  const Eigen::Vector3d cs(
    source.Normalization.Center[0], source.Normalization.Center[1], source.Normalization.Center[2]);
  const Eigen::Vector3d ct(
    target.Normalization.Center[0], target.Normalization.Center[1], target.Normalization.Center[2]);
  const Eigen::Vector3d t = ct - r.Scale * (G * cs);
  r.Rotation = ToArray(G);
  r.Translation = { { t.x(), t.y(), t.z() } };
  r.Mirror = G.determinant() < 0;
  r.Distance = distance;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      r.Matrix[4 * i + j] = r.Scale * G(i, j);
    }
    r.Matrix[4 * i + 3] = t[i];
  }
  r.Matrix[12] = r.Matrix[13] = r.Matrix[14] = 0.0;
  r.Matrix[15] = 1.0;
  return r;
}

// The SSD distance of section 5 at a source-to-target matrix: the moved source rasterized in
// the target's grid, d = <R_A, E_B> + <E_A, R_B> (unit-norm grids, no interpolation).
double SsdDistanceAt(const SurfaceMesh& source, const PreparedSurface& b,
  const std::array<double, 16>& matrix, const AlignmentParameters& p)
{
  SsdParameters sp;
  sp.GridSize = p.GridSize;
  sp.TwiceRmsRadius = 0.5 * p.GridSize;
  SsdNormalization unrotated = b.Normalization;
  unrotated.Axes = { { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  const SsdRasterization raster = RasterizeSurface(TransformSurface(source, matrix), unrotated, sp);
  if (raster.Boundary.empty())
  {
    return std::numeric_limits<double>::infinity();
  }
  const SsdGrid a = ComputeSsdGrid(raster, sp.Weight);
  double d = 0.0;
  for (std::size_t i = 0; i < a.Voxels.size(); ++i)
  {
    d += static_cast<double>(a.Values[i]) * b.Grid.E[a.Voxels[i]];
  }
  for (std::size_t i = 0; i < b.Grid.Voxels.size(); ++i)
  {
    d += static_cast<double>(b.Grid.Values[i]) * a.E[b.Grid.Voxels[i]];
  }
  return d;
}

// The result of a source-to-target similarity matrix.
AlignmentResult FromMatrix(const std::array<double, 16>& m, double distance)
{
  AlignmentResult r;
  r.Matrix = m;
  Mat3 L;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      L(i, j) = m[4 * i + j];
    }
    r.Translation[i] = m[4 * i + 3];
  }
  r.Scale = std::cbrt(std::abs(L.determinant()));
  const Mat3 Q = L / r.Scale;
  Eigen::JacobiSVD<Mat3> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
  r.Rotation = ToArray(svd.matrixU() * svd.matrixV().transpose());
  r.Mirror = L.determinant() < 0;
  r.Distance = distance;
  return r;
}

struct Candidate
{
  double Value;
  Mat3 G;
};

// Local minima of the correlation grid ([j][a][c], alpha and gamma periodic).
void CollectMinima(const std::vector<double>& c, int B, bool mirror, std::vector<Candidate>& out)
{
  const int N = 2 * B;
  auto at = [&](int j, int a, int g)
  { return c[(static_cast<std::size_t>(j) * N + ((a + N) % N)) * N + ((g + N) % N)]; };
  Mat3 P = Mat3::Identity();
  if (mirror)
  {
    P(0, 0) = -1.0;
  }
  for (int j = 0; j < N; ++j)
  {
    for (int a = 0; a < N; ++a)
    {
      for (int g = 0; g < N; ++g)
      {
        const double v = at(j, a, g);
        bool minimum = true;
        for (int dj = -1; dj <= 1 && minimum; ++dj)
        {
          if (j + dj < 0 || j + dj >= N)
          {
            continue;
          }
          for (int da = -1; da <= 1 && minimum; ++da)
          {
            for (int dg = -1; dg <= 1 && minimum; ++dg)
            {
              if ((dj || da || dg) && at(j + dj, a + da, g + dg) < v)
              {
                minimum = false;
              }
            }
          }
        }
        if (minimum)
        {
          const auto e = So3GridAngles(a, j, g, B);
          out.push_back({ v, ToMat(EulerZyzMatrix(e[0], e[1], e[2])) * P });
        }
      }
    }
  }
}

// Exact third moment of the area along axis u about centre c: for a linear function f on a
// triangle of area A, int f^3 = A / 10 * sum_{i+j+k=3} f_a^i f_b^j f_c^k.
double ThirdMoment(const SurfaceMesh& mesh, const Eigen::Vector3d& c, const Eigen::Vector3d& u)
{
  double sum = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    Eigen::Vector3d p[3];
    double f[3];
    for (int k = 0; k < 3; ++k)
    {
      p[k] = Eigen::Vector3d(mesh.Points[t[k]][0], mesh.Points[t[k]][1], mesh.Points[t[k]][2]);
      f[k] = u.dot(p[k] - c);
    }
    const double area = 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    const double a = f[0], b = f[1], d = f[2];
    const double h3 = a * a * a + b * b * b + d * d * d + a * a * (b + d) + b * b * (a + d) +
      d * d * (a + b) + a * b * d;
    sum += area / 10.0 * h3;
  }
  return sum;
}

// Principal axes (rows) directed to their heavier side.
Mat3 PcaFrame(const SurfaceMesh& mesh, const SsdNormalization& n)
{
  const Eigen::Vector3d c(n.Center[0], n.Center[1], n.Center[2]);
  Mat3 frame;
  for (int i = 0; i < 3; ++i)
  {
    Eigen::Vector3d u(n.Axes[3 * i], n.Axes[3 * i + 1], n.Axes[3 * i + 2]);
    if (ThirdMoment(mesh, c, u) < 0)
    {
      u = -u;
    }
    frame.row(i) = u.transpose();
  }
  return frame;
}
} // namespace

namespace
{
// Both surfaces on their grids, and the lowest local minima of the correlation (both
// handednesses), at most keep of them, lowest first.
struct Correlated
{
  PreparedSurface A, B;
  std::vector<Candidate> Candidates;
  double Minimum = 0.0;
};

Correlated Correlate(const SurfaceMesh& source, const SurfaceMesh& target,
  const AlignmentParameters& parameters, int keep)
{
  const CancelFlag* cancel = parameters.Cancel;
  Correlated c;
  PollCancel(cancel, "align");
  Tell(parameters, "rasterizing the source", 0.0);
  c.A = Prepare(source, parameters);
  PollCancel(cancel, "align");
  Tell(parameters, "rasterizing the target", 0.1);
  c.B = Prepare(target, parameters);
  const int n = parameters.GridSize;
  const int B = parameters.Bandwidth;

  PollCancel(cancel, "align");
  Tell(parameters, "spherical harmonics", 0.2);
  const ShellHarmonics ra = SparseShellHarmonics(c.A.Grid.Voxels, c.A.Grid.Values, n, B);
  PollCancel(cancel, "align");
  const ShellHarmonics ea = DenseShellHarmonics(c.A.Grid.E, n, B);
  PollCancel(cancel, "align");
  const ShellHarmonics rb = SparseShellHarmonics(c.B.Grid.Voxels, c.B.Grid.Values, n, B);
  PollCancel(cancel, "align");
  const ShellHarmonics eb = DenseShellHarmonics(c.B.Grid.E, n, B);

  for (const bool mirror : { false, true })
  {
    if (mirror && !parameters.AllowMirror)
    {
      continue;
    }
    // C(g) = <R_A o g^-1, E_B> + <E_A o g^-1, R_B>, the reflected source's with mirror.
    PollCancel(cancel, "align");
    Tell(parameters, mirror ? "correlating mirrored rotations" : "correlating rotations",
      mirror ? 0.4 : 0.3);
    std::vector<std::complex<double>> terms;
    AccumulateCorrelationTerms(mirror ? ReflectX(ra) : ra, eb, terms);
    AccumulateCorrelationTerms(mirror ? ReflectX(ea) : ea, rb, terms);
    CollectMinima(InverseSo3Transform(terms, B), B, mirror, c.Candidates);
  }
  std::sort(c.Candidates.begin(), c.Candidates.end(),
    [](const Candidate& x, const Candidate& y) { return x.Value < y.Value; });
  if (c.Candidates.size() > static_cast<std::size_t>(keep))
  {
    c.Candidates.resize(keep);
  }
  c.Minimum = c.Candidates.empty() ? 0.0 : c.Candidates.front().Value;
  return c;
}

// Coarse refinement of every candidate (grid spacing down to 1 degree), lowest first.
std::vector<std::pair<double, Mat3>> CoarseRefine(
  const Correlated& c, const AlignmentParameters& parameters)
{
  const double spacing = 360.0 / (2 * parameters.Bandwidth);
  std::vector<std::pair<double, Mat3>> refined;
  for (const Candidate& k : c.Candidates)
  {
    const std::size_t i = refined.size();
    Tell(parameters,
      "refining rotation " + std::to_string(i + 1) + "/" + std::to_string(c.Candidates.size()),
      0.5 + 0.2 * static_cast<double>(i) / static_cast<double>(c.Candidates.size()));
    Mat3 G = k.G;
    const double d = Refine(c.A, c.B, G, 0.5 * spacing, std::max(1.0, parameters.RefineTolerance),
      200, parameters.Cancel);
    refined.emplace_back(d, G);
  }
  std::sort(
    refined.begin(), refined.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  return refined;
}

// From a refined rotation to the result: scale and translation, the SSD distance, then the
// surface ICP (rigid, or the affine fit's rotation).
AlignmentResult Finish(const SurfaceMesh& source, const SurfaceMesh& target, const Correlated& c,
  const Mat3& G, double voxelDistance, const AlignmentParameters& parameters)
{
  const PreparedSurface& a = c.A;
  const PreparedSurface& b = c.B;
  AlignmentResult r = Compose(a, b, G, voxelDistance);
  r.Distance = SsdDistanceAt(source, b, r.Matrix, parameters);
  IcpParameters icpParameters;
  icpParameters.Samples = parameters.IcpSamples;
  icpParameters.Cancel = parameters.Cancel;
  icpParameters.MaxAnisotropy = parameters.MaxAnisotropy;
  if (parameters.Icp && !parameters.Anisotropic)
  {
    // ICP from the voxel optimum; kept when the SSD distance agrees it is better.
    const std::array<double, 16> icp = RefineByIcp(source, target, r.Matrix, icpParameters);
    const double d = SsdDistanceAt(source, b, icp, parameters);
    if (d <= r.Distance)
    {
      r = FromMatrix(icp, d);
    }
  }
  r.AffineMatrix = r.Matrix;
  if (parameters.Icp && parameters.Anisotropic)
  {
    // An affine fit from there; its rotation (polar decomposition) with Horn's scale, the
    // source's centre of mass put where the affine map puts it.
    icpParameters.Affine = true;
    const std::array<double, 16> affine = RefineByIcp(source, target, r.Matrix, icpParameters);
    if (SsdDistanceAt(source, b, affine, parameters) <= r.Distance)
    {
      Mat3 L;
      Eigen::Vector3d t;
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          L(i, j) = affine[4 * i + j];
        }
        t[i] = affine[4 * i + 3];
      }
      Eigen::JacobiSVD<Mat3> svd(L, Eigen::ComputeFullU | Eigen::ComputeFullV);
      const Mat3 Q = svd.matrixU() * svd.matrixV().transpose();
      const Eigen::Vector3d cs(
        a.Normalization.Center[0], a.Normalization.Center[1], a.Normalization.Center[2]);
      const Eigen::Vector3d moved = L * cs + t;
      std::array<double, 16> similarity = affine;
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          similarity[4 * i + j] = r.Scale * Q(i, j);
        }
        similarity[4 * i + 3] = moved[i] - r.Scale * (Q.row(i).dot(cs));
      }
      r = FromMatrix(similarity, SsdDistanceAt(source, b, similarity, parameters));
      r.AffineMatrix = affine;
    }
  }
  r.CorrelationDistance = c.Minimum;
  return r;
}
} // namespace

AlignmentResult AlignOptimal(
  const SurfaceMesh& source, const SurfaceMesh& target, const AlignmentParameters& parameters)
{
  CheckParameters(parameters);
  const Correlated c = Correlate(source, target, parameters, parameters.Candidates);
  const auto refined = CoarseRefine(c, parameters);
  // The best two (or Finish) to the tolerance, lowest first.
  std::vector<std::pair<double, Mat3>> fine;
  const std::size_t fineCount =
    std::min(refined.size(), std::max<std::size_t>(2, parameters.Finish));
  for (std::size_t i = 0; i < fineCount; ++i)
  {
    Tell(parameters, "fine refinement " + std::to_string(i + 1) + "/" + std::to_string(fineCount),
      0.7 + 0.1 * static_cast<double>(i) / static_cast<double>(fineCount));
    Mat3 G = refined[i].second;
    const double d = Refine(c.A, c.B, G, 1.0, parameters.RefineTolerance, 400, parameters.Cancel);
    fine.emplace_back(d, G);
  }
  std::stable_sort(
    fine.begin(), fine.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // The first Finish of them through the surface ICP; the lowest SSD distance wins.
  AlignmentResult best;
  best.Distance = std::numeric_limits<double>::infinity();
  const std::size_t finishCount =
    std::min(fine.size(), static_cast<std::size_t>(parameters.Finish));
  for (std::size_t i = 0; i < finishCount; ++i)
  {
    Tell(parameters, "surface ICP", 0.8 + 0.2 * static_cast<double>(i) / finishCount);
    AlignmentResult r = Finish(source, target, c, fine[i].second, fine[i].first, parameters);
    if (i == 0 || r.Distance < best.Distance)
    {
      best = r;
    }
  }
  if (fine.empty())
  {
    best = Finish(
      source, target, c, Mat3::Identity(), std::numeric_limits<double>::infinity(), parameters);
  }
  Tell(parameters, "aligned", 1.0);
  return best;
}

std::vector<AlignmentResult> AlignAlternatives(const SurfaceMesh& source, const SurfaceMesh& target,
  int count, const AlignmentParameters& parameters, double distinct)
{
  CheckParameters(parameters);
  if (count < 1 || count > 16)
  {
    throw std::invalid_argument("alignment alternatives must be in 1..16");
  }
  const Correlated c =
    Correlate(source, target, parameters, std::min(64, std::max(parameters.Candidates, 4 * count)));
  const auto refined = CoarseRefine(c, parameters);
  std::vector<AlignmentResult> finished;
  const std::size_t finishCount = std::min(refined.size(), static_cast<std::size_t>(3 * count + 3));
  for (std::size_t i = 0; i < finishCount; ++i)
  {
    Tell(parameters,
      "finishing placement " + std::to_string(i + 1) + "/" + std::to_string(finishCount),
      0.7 + 0.3 * static_cast<double>(i) / static_cast<double>(finishCount));
    Mat3 G = refined[i].second;
    const double d = Refine(c.A, c.B, G, 1.0, parameters.RefineTolerance, 400, parameters.Cancel);
    finished.push_back(Finish(source, target, c, G, d, parameters));
  }
  std::stable_sort(finished.begin(), finished.end(),
    [](const AlignmentResult& x, const AlignmentResult& y) { return x.Distance < y.Distance; });
  // Distinct: the source placed by one lies at least `distinct` RMS radii from the other's
  // placement (placements that put a symmetric source on the same surface are one).
  const PlacementMeter meter(source, 500);
  std::vector<AlignmentResult> out;
  for (const AlignmentResult& r : finished)
  {
    bool same = false;
    for (const AlignmentResult& kept : out)
    {
      same = same || meter(r.Matrix, kept.Matrix) < distinct;
    }
    if (!same)
    {
      out.push_back(r);
    }
    if (static_cast<int>(out.size()) == count)
    {
      break;
    }
  }
  Tell(parameters, "aligned", 1.0);
  return out;
}

AlignmentResult AlignPca(
  const SurfaceMesh& source, const SurfaceMesh& target, const AlignmentParameters& parameters)
{
  CheckParameters(parameters);
  Tell(parameters, "rasterizing the source", 0.0);
  const PreparedSurface a = Prepare(source, parameters);
  Tell(parameters, "rasterizing the target", 0.4);
  const PreparedSurface b = Prepare(target, parameters);
  Tell(parameters, "principal axes", 0.8);
  const Mat3 G = PcaFrame(target, b.Normalization).transpose() * PcaFrame(source, a.Normalization);
  AlignmentResult r = Compose(a, b, G, 0.0);
  r.Distance = SsdDistanceAt(source, b, r.Matrix, parameters);
  r.CorrelationDistance = r.Distance;
  Tell(parameters, "aligned", 1.0);
  return r;
}

double SsdDistanceAtMatrix(const SurfaceMesh& source, const SurfaceMesh& target,
  const std::array<double, 16>& matrix, const AlignmentParameters& parameters)
{
  CheckParameters(parameters);
  return SsdDistanceAt(source, Prepare(target, parameters), matrix, parameters);
}

double RotationErrorDegrees(const std::array<double, 9>& a, const std::array<double, 9>& b)
{
  const Mat3 A = ToMat(a), Bm = ToMat(b);
  if ((A.determinant() < 0) != (Bm.determinant() < 0))
  {
    return 180.0;
  }
  // atan2 of the sine (from the skew part) and cosine (from the trace): accurate near 0 and
  // 180 degrees, where acos of the trace alone loses half the digits.
  const Mat3 R = A.transpose() * Bm;
  const Eigen::Vector3d v(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (R.trace() - 1.0)) * 180.0 / Pi;
}

SurfaceMesh BoxSurface(const std::array<double, 3>& centre, const std::array<double, 3>& size,
  const std::array<double, 9>& axes)
{
  SurfaceMesh box;
  for (int k = 0; k < 8; ++k)
  {
    std::array<double, 3> p = centre;
    for (int a = 0; a < 3; ++a)
    {
      const double s = ((k >> a) & 1 ? 0.5 : -0.5) * size[a];
      for (int r = 0; r < 3; ++r)
      {
        p[r] += s * axes[3 * a + r];
      }
    }
    box.Points.push_back(p);
  }
  // Corner k has bit a set on the + side of axis a; two triangles per face, outward for a
  // right-handed frame.
  box.Triangles = { { { 0, 2, 3 } }, { { 0, 3, 1 } }, { { 4, 5, 7 } }, { { 4, 7, 6 } },
    { { 0, 1, 5 } }, { { 0, 5, 4 } }, { { 2, 6, 7 } }, { { 2, 7, 3 } }, { { 0, 4, 6 } },
    { { 0, 6, 2 } }, { { 1, 3, 7 } }, { { 1, 7, 5 } } };
  const Mat3 A = ToMat(axes);
  if (A.determinant() < 0)
  {
    for (auto& t : box.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  return box;
}

SurfaceMesh TransformSurface(const SurfaceMesh& mesh, const std::array<double, 16>& m)
{
  SurfaceMesh out = mesh;
  for (auto& p : out.Points)
  {
    const double x = p[0], y = p[1], z = p[2];
    for (int r = 0; r < 3; ++r)
    {
      p[r] = m[4 * r] * x + m[4 * r + 1] * y + m[4 * r + 2] * z + m[4 * r + 3];
    }
  }
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (det < 0)
  {
    for (auto& t : out.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  return out;
}

} // namespace cw
