// Optimal alignment (Funkhouser et al. 2004, section 6.1) and its PCA baseline (section 8.3):
// the SO(3) machinery against closed forms and direct evaluation, then the aligner on a
// randomly turned, mirrored, scaled, moved, re-tessellated and noised copy of an asymmetric
// surface, on a copy with a part cropped away, and on a rotation-only copy.
#include "cwAlignmentTestShapes.h"
#include "cwOptimalAlignment.h"
#include "cwShapeSearchModel.h"
#include "cwSo3Correlation.h"
#include "vtkCwOptimalAligner.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;

TEST(So3, WignerTableMatchesTheExplicitSum)
{
  const int B = 8;
  for (const double beta : { 0.1, 1.0, 2.0, 3.0 })
  {
    const cw::WignerTable t(B, beta);
    for (int l = 0; l < B; ++l)
    {
      for (int mp = -l; mp <= l; ++mp)
      {
        for (int m = -l; m <= l; ++m)
        {
          EXPECT_NEAR(t(l, mp, m), cw::WignerSmallD(l, mp, m, beta), 1e-10)
            << l << " " << mp << " " << m << " " << beta;
        }
      }
    }
  }
  // Closed forms: d^1_10 = -sin(b) / sqrt 2, d^1_11 = (1 + cos b) / 2, d^l_00 = P_l(cos b).
  EXPECT_NEAR(cw::WignerSmallD(1, 1, 0, 0.7), -std::sin(0.7) / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(cw::WignerSmallD(1, 1, 1, 0.7), 0.5 * (1 + std::cos(0.7)), 1e-14);
  const double x = std::cos(0.7);
  EXPECT_NEAR(cw::WignerSmallD(2, 0, 0, 0.7), 0.5 * (3 * x * x - 1), 1e-14);
}

TEST(So3, WignerMatricesAreOrthogonalAtHighDegree)
{
  const int B = 32;
  const cw::WignerTable t(B, 1.234);
  for (const int l : { 15, 31 })
  {
    double worst = 0.0;
    for (int a = -l; a <= l; ++a)
    {
      for (int b = -l; b <= l; ++b)
      {
        double dot = 0.0;
        for (int m = -l; m <= l; ++m)
        {
          dot += t(l, a, m) * t(l, b, m);
        }
        worst = std::max(worst, std::abs(dot - (a == b ? 1.0 : 0.0)));
      }
    }
    EXPECT_LT(worst, 1e-9) << "degree " << l;
  }
}

TEST(So3, HarmonicsOfAConstantAndOfALinearFunction)
{
  const int n = 16, B = 8;
  std::vector<float> one(n * n * n, 1.0f), z(n * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int i = 0; i < n * n; ++i)
    {
      z[i + n * n * k] = static_cast<float>(k + 0.5 - 0.5 * n);
    }
  }
  const cw::ShellHarmonics c = cw::DenseShellHarmonics(one, n, B);
  const cw::ShellHarmonics h = cw::DenseShellHarmonics(z, n, B);
  for (int k = 0; k < n / 2; ++k)
  {
    for (int l = 0; l < B; ++l)
    {
      for (int m = -l; m <= l; ++m)
      {
        // 1 = sqrt(4 pi) Y_00; z = rho cos(theta) = rho sqrt(4 pi / 3) Y_10 (inside the
        // grid, where trilinear interpolation is exact for a linear function).
        const double expect1 = (l == 0) ? std::sqrt(4 * Pi) : 0.0;
        EXPECT_NEAR(std::abs(c.Shells[k][cw::HarmonicIndex(l, m)]), expect1, 1e-9);
        if (k < n / 2 - 1)
        {
          const double expectZ = (l == 1 && m == 0) ? (k + 0.5) * std::sqrt(4 * Pi / 3) : 0.0;
          EXPECT_NEAR(h.Shells[k][cw::HarmonicIndex(l, m)].real(), expectZ, 1e-6);
          EXPECT_NEAR(h.Shells[k][cw::HarmonicIndex(l, m)].imag(), 0.0, 1e-6);
        }
      }
    }
  }
}

// Smooth dense function (Gaussian blobs) and a few point masses: the SO(3) transform of their
// correlation terms equals sum_v value_v h(R x_v) computed directly, on the whole grid, for the
// rotation R = Rz(alpha) Ry(beta) Rz(gamma) of each grid point, and with the masses reflected.
TEST(So3, CorrelationGridMatchesDirectEvaluation)
{
  const int n = 32, B = 12;
  std::vector<float> h(n * n * n);
  const double blobs[3][3] = { { 6, 2, -3 }, { -4, 5, 4 }, { 1, -6, 2 } };
  auto smooth = [&](double x, double y, double z)
  {
    double s = 0.0;
    for (const auto& b : blobs)
    {
      const double d2 = (x - b[0]) * (x - b[0]) + (y - b[1]) * (y - b[1]) + (z - b[2]) * (z - b[2]);
      s += std::exp(-d2 / (2 * 25.0));
    }
    return s;
  };
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        h[i + n * (j + n * k)] =
          static_cast<float>(smooth(i + 0.5 - n / 2.0, j + 0.5 - n / 2.0, k + 0.5 - n / 2.0));
      }
    }
  }
  const std::vector<std::uint32_t> voxels = { 16 + 32 * (20 + 32 * 18), 9 + 32 * (14 + 32 * 22),
    22 + 32 * (11 + 32 * 12), 18 + 32 * (16 + 32 * 7) };
  const std::vector<float> values = { 1.0f, 0.5f, 2.0f, 1.5f };
  const cw::ShellHarmonics f = cw::SparseShellHarmonics(voxels, values, n, B);
  const cw::ShellHarmonics eh = cw::DenseShellHarmonics(h, n, B);
  for (const bool mirror : { false, true })
  {
    std::vector<std::complex<double>> terms;
    cw::AccumulateCorrelationTerms(mirror ? cw::ReflectX(f) : f, eh, terms);
    const std::vector<double> c = cw::InverseSo3Transform(terms, B);
    const int N = 2 * B;
    double worst = 0.0, scale = 0.0;
    for (int j = 0; j < N; j += 3)
    {
      for (int a = 0; a < N; a += 2)
      {
        for (int g = 0; g < N; g += 5)
        {
          const auto e = cw::So3GridAngles(a, j, g, B);
          const auto R = cw::EulerZyzMatrix(e[0], e[1], e[2]);
          double direct = 0.0;
          for (std::size_t v = 0; v < voxels.size(); ++v)
          {
            double p[3] = { voxels[v] % n + 0.5 - n / 2.0, (voxels[v] / n) % n + 0.5 - n / 2.0,
              voxels[v] / (n * n) + 0.5 - n / 2.0 };
            if (mirror)
            {
              p[0] = -p[0];
            }
            // The shell samples lie at radius k + 0.5 of the mass's shell k.
            const double rho = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            const double s = (std::floor(rho) + 0.5) / rho;
            const double q[3] = { s * (R[0] * p[0] + R[1] * p[1] + R[2] * p[2]),
              s * (R[3] * p[0] + R[4] * p[1] + R[5] * p[2]),
              s * (R[6] * p[0] + R[7] * p[1] + R[8] * p[2]) };
            direct += values[v] * smooth(q[0], q[1], q[2]);
          }
          const double got = c[(static_cast<std::size_t>(j) * N + a) * N + g];
          worst = std::max(worst, std::abs(got - direct));
          scale = std::max(scale, std::abs(direct));
        }
      }
    }
    EXPECT_LT(worst, 0.02 * scale) << (mirror ? "mirrored" : "plain");
  }
}

// Unoptimized builds (the ASan + UBSan Debug stage) run fewer trials: the same checks, a few
// seconds there; the Release suite runs them all.
#ifdef NDEBUG
constexpr int TrialScale = 4;
#else
constexpr int TrialScale = 1;
#endif

// The 20-trial unit version of the 100-trial test (bench_alignment and
// `cutaway eval-align` run more): a smaller grid and bandwidth keep it fast under ASan.
cw::AlignmentParameters UnitParameters()
{
  cw::AlignmentParameters p;
  p.GridSize = 32;
  p.Bandwidth = 8;
  p.Candidates = 4;
  p.IcpSamples = 1000;
  return p;
}

TEST(OptimalAlignment, RecoversAKnownRotationOfARotationOnlyCopy)
{
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(3);
  const cw::Similarity truth = { cw::EulerZyzMatrix(0.7, 1.1, -2.3), 1.0, { 0, 0, 0 }, false };
  const cw::SurfaceMesh target = cwtest::Transformed(source, truth);
  cw::AlignmentParameters p = UnitParameters();
  p.IcpSamples = 4000;
  const cw::AlignmentResult r = cw::AlignOptimal(source, target, p);
  EXPECT_FALSE(r.Mirror);
  // The same triangles turned: ICP finishes on exact correspondences.
  const double error = cw::RotationErrorDegrees(r.Rotation, truth.Orthonormal());
  std::printf("rotation-only copy: error %.5f degrees, distance %.3g\n", error, r.Distance);
  EXPECT_LT(error, 0.05);
  EXPECT_NEAR(r.Scale, 1.0, 1e-9);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_NEAR(r.Translation[i], 0.0, 1e-3);
  }
}

TEST(OptimalAlignment, RandomTurnedMirroredRetessellatedNoisedCopies)
{
  std::mt19937 rng(20040808);
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(3);
  const int trials = 5 * TrialScale; // 20 in Release
  int ssdOk = 0, pcaOk = 0, mirrored = 0;
  double worst = 0.0;
  for (int t = 0; t < trials; ++t)
  {
    const cw::Similarity truth = cw::RandomSimilarity(rng, t % 2 == 1);
    mirrored += truth.Mirror;
    const cw::SurfaceMesh target =
      cwtest::Transformed(cw::AddNoise(cwtest::BumpyUvSphere(40, 80), rng, 0.005), truth);
    const cw::AlignmentResult ssd = cw::AlignOptimal(source, target, UnitParameters());
    const cw::AlignmentResult pca = cw::AlignPca(source, target, UnitParameters());
    const double e = cw::RotationErrorDegrees(ssd.Rotation, truth.Orthonormal());
    ssdOk += e <= 5.0;
    pcaOk += cw::RotationErrorDegrees(pca.Rotation, truth.Orthonormal()) <= 5.0;
    EXPECT_LE(e, 5.0) << "trial " << t << (truth.Mirror ? " (mirrored)" : "");
    worst = std::max(worst, e);
    EXPECT_EQ(ssd.Mirror, truth.Mirror) << "trial " << t;
    EXPECT_NEAR(ssd.Scale, truth.Scale, 0.02 * truth.Scale) << "trial " << t;
  }
  EXPECT_EQ(mirrored, trials / 2);
  EXPECT_GE(ssdOk, static_cast<int>(std::ceil(0.98 * trials)));
  ::testing::Test::RecordProperty("ssd_within_5deg", ssdOk);
  ::testing::Test::RecordProperty("pca_within_5deg", pcaOk);
  std::printf(
    "within 5 degrees of %d trials: SSD %d (worst %.2f), PCA %d\n", trials, ssdOk, worst, pcaOk);
}

TEST(OptimalAlignment, APartialCopyStillAligns)
{
  std::mt19937 rng(7);
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(3);
  for (int t = 0; t < (TrialScale > 1 ? 2 : 1); ++t)
  {
    const cw::Similarity truth = cw::RandomSimilarity(rng, t == 1);
    // Crop a part away (the surface beyond x = 1.1: about an eighth of the area), then move.
    const cw::SurfaceMesh cropped = cwtest::CroppedAbove(cwtest::BumpyUvSphere(40, 80), 0, 1.1);
    ASSERT_LT(cropped.Triangles.size(), 40u * 80u * 2u * 95 / 100);
    const cw::SurfaceMesh target = cwtest::Transformed(cropped, truth);
    const cw::AlignmentResult r = cw::AlignOptimal(source, target, UnitParameters());
    const double e = cw::RotationErrorDegrees(r.Rotation, truth.Orthonormal());
    std::printf("partial copy %d: error %.2f degrees\n", t, e);
    EXPECT_LE(e, 5.0) << "trial " << t;
    EXPECT_EQ(r.Mirror, truth.Mirror);
  }
}

TEST(OptimalAlignment, APartGoesIntoAnInsertedBox)
{
  // Fig. 2e: a slab-shaped part (a re-tessellated 3 x 1 x 0.5 box) onto a box twice its size,
  // turned and moved: the part's long, middle and short axes land on the box's (up to sign:
  // the box is symmetric), at twice the scale, centred in it.
  const cw::SurfaceMesh part = cw::SubdivideMidpoints(
    cw::SubdivideMidpoints(cw::BoxSurface({ { 0, 0, 0 } }, { { 3, 1, 0.5 } })));
  const auto axes = cw::EulerZyzMatrix(0.4, 1.2, -0.7);
  const cw::SurfaceMesh box = cw::BoxSurface({ { 5, -1, 2 } }, { { 6, 2, 1 } }, axes);
  EXPECT_GT(cwtest::SignedVolume(box), 0.0);
  const cw::AlignmentResult r = cw::AlignOptimal(part, box, UnitParameters());
  EXPECT_NEAR(r.Scale, 2.0, 0.02);
  for (int a = 0; a < 3; ++a)
  {
    // Image of the part's axis a: column a of the rotation, against row a of the box's axes.
    double dot = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      dot += r.Rotation[3 * k + a] * axes[3 * a + k];
    }
    EXPECT_GT(std::abs(dot), std::cos(5 * Pi / 180)) << "axis " << a;
  }
  EXPECT_NEAR(r.Translation[0], 5.0, 0.05);
  EXPECT_NEAR(r.Translation[1], -1.0, 0.05);
  EXPECT_NEAR(r.Translation[2], 2.0, 0.05);
}

TEST(OptimalAlignment, BadInputThrows)
{
  cw::SurfaceMesh empty;
  EXPECT_THROW(cw::AlignOptimal(empty, cwtest::BumpyIcosphere(1)), std::invalid_argument);
  cw::AlignmentParameters p;
  p.GridSize = 33;
  EXPECT_THROW(cw::AlignOptimal(cwtest::BumpyIcosphere(1), cwtest::BumpyIcosphere(1), p),
    std::invalid_argument);
  cw::AlignmentParameters finish;
  finish.Finish = 0;
  EXPECT_THROW(cw::AlignOptimal(cwtest::BumpyIcosphere(1), cwtest::BumpyIcosphere(1), finish),
    std::invalid_argument);
  cw::AlignmentParameters stretch;
  stretch.MaxAnisotropy = 0.5;
  EXPECT_THROW(cw::AlignOptimal(cwtest::BumpyIcosphere(1), cwtest::BumpyIcosphere(1), stretch),
    std::invalid_argument);
  EXPECT_THROW(cw::AlignAlternatives(cwtest::BumpyIcosphere(1), cwtest::BumpyIcosphere(1), 0),
    std::invalid_argument);
}

TEST(OptimalAlignment, TransformSurfaceAppliesTheMatrixAndKeepsOrientation)
{
  const cw::SurfaceMesh s = cwtest::BumpyIcosphere(1);
  const cw::Similarity m = { cw::EulerZyzMatrix(0.3, 0.2, 0.1), 2.0, { 1, 2, 3 }, true };
  const cw::SurfaceMesh t = cwtest::Transformed(s, m);
  // Mirrored: triangle order reversed, so the signed volume keeps its sign.
  EXPECT_GT(cwtest::SignedVolume(s), 0.0);
  EXPECT_NEAR(
    cwtest::SignedVolume(t), 8.0 * cwtest::SignedVolume(s), 1e-9 * cwtest::SignedVolume(t));
}

} // namespace

namespace
{

TEST(AlignmentEvaluation, SubdivisionKeepsTheSurfaceAndRandomSimilaritiesAreRotations)
{
  const cw::SurfaceMesh m = cwtest::BumpyIcosphere(2);
  const cw::SurfaceMesh s = cw::SubdivideMidpoints(m);
  EXPECT_EQ(s.Triangles.size(), 4 * m.Triangles.size());
  // Closed: V - E + F = 2 with E = 3F / 2; the volume of a flat-faced split is unchanged.
  EXPECT_EQ(static_cast<long>(s.Points.size()) - 3 * static_cast<long>(s.Triangles.size()) / 2 +
      static_cast<long>(s.Triangles.size()),
    2);
  EXPECT_NEAR(cwtest::SignedVolume(s), cwtest::SignedVolume(m), 1e-9);
  std::mt19937 rng(3);
  for (int i = 0; i < 10; ++i)
  {
    const cw::Similarity t = cw::RandomSimilarity(rng, i % 2 == 0);
    const auto q = t.Orthonormal();
    const double det = q[0] * (q[4] * q[8] - q[5] * q[7]) - q[1] * (q[3] * q[8] - q[5] * q[6]) +
      q[2] * (q[3] * q[7] - q[4] * q[6]);
    EXPECT_NEAR(det, t.Mirror ? -1.0 : 1.0, 1e-12);
    EXPECT_NEAR(cw::RotationErrorDegrees(q, q), 0.0, 1e-9);

    // q turned by 30 degrees about z: 30 degrees apart.
    const auto z30 = cw::EulerZyzMatrix(30 * Pi / 180, 0, 0);
    std::array<double, 9> turned{};
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        for (int k = 0; k < 3; ++k)
        {
          turned[3 * r + c] += q[3 * r + k] * z30[3 * k + c];
        }
      }
    }
    EXPECT_NEAR(cw::RotationErrorDegrees(q, turned), 30.0, 1e-9);
    EXPECT_GE(t.Scale, 0.5);
    EXPECT_LE(t.Scale, 2.0);
  }
}

double Area(const cw::SurfaceMesh& m)
{
  double a = 0.0;
  for (const auto& t : m.Triangles)
  {
    const Eigen::Vector3d p(m.Points[t[0]].data()), q(m.Points[t[1]].data()),
      r(m.Points[t[2]].data());
    a += 0.5 * (q - p).cross(r - p).norm();
  }
  return a;
}

TEST(AlignmentEvaluation, ClassMemberDeformationStretchesBendsAndCutsAsAsked)
{
  const cw::SurfaceMesh m = cwtest::BumpyIcosphere(3);
  std::mt19937 rng(23);
  // Nothing asked: the same surface.
  cw::ClassMemberDeformation none;
  none.Anisotropy = none.Bend = none.CutAway = 0.0;
  const cw::SurfaceMesh same = cw::DeformLikeClassMember(m, rng, none);
  ASSERT_EQ(same.Points.size(), m.Points.size());
  ASSERT_EQ(same.Triangles.size(), m.Triangles.size());
  for (std::size_t i = 0; i < m.Points.size(); ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      ASSERT_NEAR(same.Points[i][c], m.Points[i][c], 1e-12);
    }
  }
  // The cut alone: 8% of the area gone (to within one triangle), the rest untouched.
  cw::ClassMemberDeformation cut = none;
  cut.CutAway = 0.08;
  const cw::SurfaceMesh cutAway = cw::DeformLikeClassMember(m, rng, cut);
  const double kept = Area(cutAway) / Area(m);
  EXPECT_LE(kept, 0.92);
  EXPECT_GE(kept, 0.92 - 2.0 * Area(m) / m.Triangles.size());
  // The stretch alone: p' - c = L (p - c), L symmetric with eigenvalues in [0.67, 1.33].
  cw::ClassMemberDeformation stretch = none;
  stretch.Anisotropy = 0.33;
  const cw::SurfaceMesh stretched = cw::DeformLikeClassMember(m, rng, stretch);
  const auto c = cw::ComputeSsdNormalization(m).Center;
  Eigen::MatrixXd X(m.Points.size(), 4), Y(m.Points.size(), 3);
  for (std::size_t i = 0; i < m.Points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      X(i, k) = m.Points[i][k] - c[k];
      Y(i, k) = stretched.Points[i][k] - c[k];
    }
    X(i, 3) = 1.0;
  }
  const Eigen::MatrixXd fit = X.colPivHouseholderQr().solve(Y); // rows 0-2: L^T, row 3: 0
  const Eigen::Matrix3d L = fit.topRows(3).transpose();
  EXPECT_LT((X * fit - Y).norm(), 1e-9);
  EXPECT_LT((L - L.transpose()).norm(), 1e-9);
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(L).eigenvalues();
  EXPECT_GE(e.minCoeff(), 0.67 - 1e-9);
  EXPECT_LE(e.maxCoeff(), 1.33 + 1e-9);
  EXPECT_GT(e.maxCoeff() - e.minCoeff(), 0.01);
  // The bend alone moves points by k t^2 rho along one direction: not an affine map.
  cw::ClassMemberDeformation bend = none;
  bend.Bend = 0.15;
  const cw::SurfaceMesh bent = cw::DeformLikeClassMember(m, rng, bend);
  for (std::size_t i = 0; i < m.Points.size(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      Y(i, k) = bent.Points[i][k] - c[k];
    }
  }
  const Eigen::MatrixXd bentFit = X.colPivHouseholderQr().solve(Y);
  EXPECT_GT((X * bentFit - Y).norm() / std::sqrt(static_cast<double>(m.Points.size())), 1e-3);
  cw::ClassMemberDeformation bad = none;
  bad.CutAway = 0.7;
  EXPECT_THROW(cw::DeformLikeClassMember(m, rng, bad), std::invalid_argument);
}

TEST(AlignmentEvaluation, PlacementErrorIsZeroForASymmetryAndGrowsWithTheAngle)
{
  // A 3 x 2 x 1 box turned half a turn about its long axis is the same surface; the bumpy
  // surface (no symmetry) turned by 5, 10, 20 degrees moves further each time.
  const cw::SurfaceMesh box =
    cw::SubdivideMidpoints(cw::BoxSurface({ { 1, 2, 3 } }, { { 3, 2, 1 } }));
  const cw::Similarity identity;
  cw::Similarity half;
  half.Rotation = { { 1, 0, 0, 0, -1, 0, 0, 0, -1 } };
  half.Translation = { { 0, 4, 6 } }; // about the box's centre (1, 2, 3)
  EXPECT_LT(cw::PlacementError(box, half.Matrix(), identity.Matrix()), 1e-9);
  cw::Similarity quarter;
  quarter.Rotation = { { 1, 0, 0, 0, 0, -1, 0, 1, 0 } }; // a quarter turn is no symmetry
  quarter.Translation = { { 0, 5, 1 } };
  EXPECT_GT(cw::PlacementError(box, quarter.Matrix(), identity.Matrix()), 0.05);

  const cw::SurfaceMesh bumpy = cwtest::BumpyIcosphere(3);
  double previous = 0.0;
  for (const double degrees : { 5.0, 10.0, 20.0 })
  {
    cw::Similarity turned;
    turned.Rotation = cw::EulerZyzMatrix(degrees * Pi / 180, 0, 0);
    turned.Scale = 2.0; // relative to the truly placed radius: the same figure
    cw::Similarity truth;
    truth.Scale = 2.0;
    const double e = cw::PlacementError(bumpy, turned.Matrix(), truth.Matrix());
    std::printf("bumpy surface turned %.0f degrees: placement error %.4f radii\n", degrees, e);
    EXPECT_GT(e, previous * 1.5);
    previous = e;
  }
}

TEST(OptimalAlignment, AStretchedCopyAlignsByItsAffineFit)
{
  // A class member stretched by 1.3 and squeezed by 0.75 along turned axes, then turned: the
  // best rigid fit turns to make up for the stretch, the rotation of the affine fit does not.
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(3);
  const cw::Similarity axes = { cw::EulerZyzMatrix(0.4, 0.9, 0.2), 1.0, { 0, 0, 0 }, false };
  const Eigen::Matrix3d U =
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(axes.Rotation.data());
  const Eigen::Matrix3d L = U * Eigen::Vector3d(1.3, 1.0, 0.75).asDiagonal() * U.transpose();
  cw::SurfaceMesh stretched = source;
  for (auto& p : stretched.Points)
  {
    const Eigen::Vector3d q = L * Eigen::Vector3d(p[0], p[1], p[2]);
    p = { { q[0], q[1], q[2] } };
  }
  const cw::Similarity truth = { cw::EulerZyzMatrix(-1.2, 2.0, 0.6), 1.5, { 1, 2, 3 }, false };
  const cw::SurfaceMesh target = cwtest::Transformed(stretched, truth);
  cw::AlignmentParameters p = UnitParameters();
  // The bumps are small beside the stretch, which is mirror-symmetric: a reflected placement
  // fits about as well, so only rotations are searched here.
  p.AllowMirror = false;
  const cw::AlignmentResult affine = cw::AlignOptimal(source, target, p);
  p.Anisotropic = false;
  const cw::AlignmentResult rigid = cw::AlignOptimal(source, target, p);
  const double ea = cw::RotationErrorDegrees(affine.Rotation, truth.Orthonormal());
  const double er = cw::RotationErrorDegrees(rigid.Rotation, truth.Orthonormal());
  std::printf("stretched copy: affine fit %.2f degrees, rigid fit %.2f degrees\n", ea, er);
  EXPECT_LT(ea, 2.0);
  EXPECT_GT(er, ea);
  EXPECT_FALSE(affine.Mirror);
  // Matrix stays a similarity: scale times the rotation.
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(affine.Matrix[4 * r + c], affine.Scale * affine.Rotation[3 * r + c], 1e-9);
    }
  }
}

vtkSmartPointer<vtkPolyData> ToPolyData(const cw::SurfaceMesh& m)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (const auto& p : m.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

TEST(OptimalAligner, FilterMovesTheSourceOntoTheTargetAndReportsTheMatrix)
{
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(2);
  cw::Similarity truth;
  truth.Rotation = cw::EulerZyzMatrix(1.0, 0.5, 2.0);
  truth.Scale = 0.5;
  truth.Translation = { { 1, 2, 3 } };
  truth.Mirror = true;
  const cw::SurfaceMesh target = cwtest::Transformed(source, truth);
  vtkNew<vtkCwOptimalAligner> aligner;
  aligner->SetInputData(ToPolyData(source));
  aligner->SetTargetData(ToPolyData(target));
  aligner->SetGridSize(32);
  aligner->SetBandwidth(8);
  struct Log
  {
    std::vector<double> Fractions;
    std::vector<std::string> Texts;
  } log;
  vtkNew<vtkCallbackCommand> progress;
  progress->SetClientData(&log);
  progress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      static_cast<Log*>(data)->Fractions.push_back(algorithm->GetProgress());
      static_cast<Log*>(data)->Texts.emplace_back(
        algorithm->GetProgressText() ? algorithm->GetProgressText() : "");
    });
  aligner->AddObserver(vtkCommand::ProgressEvent, progress);
  aligner->Update();
  // Progress: the kernel's stages, rising to 1, each named (the CLI's progress line shows them).
  ASSERT_GE(log.Fractions.size(), 8u);
  EXPECT_TRUE(std::is_sorted(log.Fractions.begin(), log.Fractions.end()));
  EXPECT_DOUBLE_EQ(log.Fractions.back(), 1.0);
  EXPECT_EQ(log.Texts.front(), "aligning");
  for (const char* step : { "rasterizing the source", "rasterizing the target",
         "spherical harmonics", "correlating rotations", "correlating mirrored rotations",
         "refining rotation 1/", "fine refinement 1/", "surface ICP", "aligned" })
  {
    EXPECT_TRUE(std::any_of(log.Texts.begin(), log.Texts.end(),
      [step](const std::string& t) { return t.rfind(step, 0) == 0; }))
      << step;
  }
  aligner->RemoveObserver(progress);
  vtkPolyData* out = aligner->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), static_cast<vtkIdType>(target.Points.size()));
  double worst = 0.0;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    const auto& q = target.Points[i];
    worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_TRUE(aligner->GetMirror());
  auto* matrix = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("AlignmentMatrix"));
  ASSERT_NE(matrix, nullptr);
  ASSERT_EQ(matrix->GetNumberOfValues(), 16);
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_EQ(matrix->GetValue(i), aligner->GetMatrix()[i]);
  }
  ASSERT_NE(out->GetFieldData()->GetArray("AlignmentDistance"), nullptr);
  ASSERT_NE(out->GetFieldData()->GetArray("AlignmentMirror"), nullptr);
  // Mirrored: faces reversed, so the moved closed surface still encloses positive volume.
  EXPECT_GT(cwtest::SignedVolume(cw::SurfaceFromPolyData(out)), 0.0);

  aligner->SetMethodToPCA();
  aligner->Update();
  EXPECT_EQ(aligner->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
}

TEST(OptimalAligner, EmptySourceGivesEmptyOutputAndAMissingTargetIsAnError)
{
  vtkNew<vtkCwOptimalAligner> aligner;
  vtkNew<vtkPolyData> empty;
  aligner->SetInputData(empty);
  aligner->SetTargetData(empty);
  aligner->Update();
  EXPECT_EQ(aligner->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<vtkCwOptimalAligner> noTarget;
  noTarget->SetInputData(ToPolyData(cwtest::BumpyIcosphere(1)));
  noTarget->SetTargetData(empty);
  noTarget->GlobalWarningDisplayOff();
  noTarget->GetExecutive()->GlobalWarningDisplayOff();
  EXPECT_EQ(noTarget->GetExecutive()->Update(), 0);
  noTarget->GlobalWarningDisplayOn();
}

} // namespace
