// Intelligent scissors on real meshes of the knee atlas (../shared/data; skipped, loudly,
// when absent): a stroke across the middle of a long bone (fibula, tibia), from a view facing
// its broad side, splits it into two connected parts.
#include "cwIntelligentScissors.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace
{

cw::IndexedMesh Load(const std::string& path)
{
  auto model = cw::ReadModel(path);
  vtkPolyData* pd = cw::GetPartMesh(model, 0);
  cw::IndexedMesh m;
  m.Points.resize(pd->GetNumberOfPoints());
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    pd->GetPoint(i, m.Points[i].data());
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < pd->GetPolys()->GetNumberOfCells(); ++c)
  {
    pd->GetPolys()->GetCellAtId(c, ids);
    for (vtkIdType k = 2; k < ids->GetNumberOfIds(); ++k)
    {
      m.Triangles.push_back({ { static_cast<int>(ids->GetId(0)),
        static_cast<int>(ids->GetId(k - 1)), static_cast<int>(ids->GetId(k)) } });
    }
  }
  return m;
}

/// Cuts the mesh across the middle of its long axis, seen along its thinnest axis.
void CutAcrossTheMiddle(const std::string& path)
{
  const cw::IndexedMesh mesh = Load(path);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : mesh.Points)
  {
    mean += Eigen::Vector3d(p[0], p[1], p[2]);
  }
  mean /= static_cast<double>(mesh.Points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : mesh.Points)
  {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d axis = eig.eigenvectors().col(2), thin = eig.eigenvectors().col(0);
  // The middle: the mean of the vertices in the slab around the median along the axis.
  std::vector<double> along;
  for (const auto& p : mesh.Points)
  {
    along.push_back((Eigen::Vector3d(p[0], p[1], p[2]) - mean).dot(axis));
  }
  std::vector<double> sorted = along;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2], length = sorted.back() - sorted.front();
  Eigen::Vector3d middle = Eigen::Vector3d::Zero();
  int count = 0;
  for (size_t i = 0; i < along.size(); ++i)
  {
    if (std::abs(along[i] - median) < 0.02 * length)
    {
      middle += Eigen::Vector3d(mesh.Points[i][0], mesh.Points[i][1], mesh.Points[i][2]);
      ++count;
    }
  }
  ASSERT_GT(count, 0);
  middle /= count;

  cw::Stroke s;
  // Zoomed, as a user would, so that the part's middle spans half the viewport's width.
  const Eigen::Vector3d across = axis.cross(thin);
  double lo = 1e300, hi = -1e300;
  for (size_t i = 0; i < along.size(); ++i)
  {
    if (std::abs(along[i] - median) < 0.02 * length)
    {
      const double x =
        Eigen::Vector3d(mesh.Points[i][0], mesh.Points[i][1], mesh.Points[i][2]).dot(across);
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  }
  const double distance = (hi - lo) / (std::tan(15.0 * M_PI / 180.0) * 500.0 / 800.0);
  const Eigen::Vector3d eye = middle + thin * distance;
  s.Camera.Position = { { eye[0], eye[1], eye[2] } };
  s.Camera.FocalPoint = { { middle[0], middle[1], middle[2] } };
  s.Camera.ViewUp = { { axis[0], axis[1], axis[2] } };
  s.Camera.ViewAngle = 30;
  s.Width = 500;
  s.Height = 800;
  s.Points = { { { 0, 0 } } };
  const cw::StrokeView view(s);
  // The part's visible width on the middle row.
  double x0 = 1e9, x1 = -1e9;
  for (const auto& p : mesh.Points)
  {
    const cw::ProjectedPoint q = view.Project(p);
    if (q.Valid && std::abs(q.Y - 400) < 2)
    {
      x0 = std::min(x0, q.X);
      x1 = std::max(x1, q.X);
    }
  }
  ASSERT_LT(x0, x1);
  const double w = x1 - x0;
  // Across the whole visible width, ends just inside the silhouette, as a user cuts a limb
  // (a stroke ending mid-surface lets the cheapest closure run round its ends on the front).
  s.Points = { { { x0 + 0.03 * w, 402 } }, { { 0.5 * (x0 + x1), 398 } },
    { { x1 - 0.03 * w, 401 } } };
  s.Radius = std::max(4.0, 0.2 * w);

  cw::IntelligentScissors sc(mesh, {});
  std::vector<int> labels;
  const int before = cw::LabelParts(sc.GetGraph(), {}, labels);
  sc.Cut(s);
  const cw::ScissorResult r = sc.Split();
  std::printf("%s: %zu triangles, visible width %.1f px, contour %zu vertices, %d -> %d parts "
              "(%d + %d triangles)\n",
    path.c_str(), mesh.Triangles.size(), w, sc.GetContour().size(), before, r.NumberOfParts,
    r.PartTriangles[0], r.NumberOfParts > 1 ? r.PartTriangles[1] : 0);
  EXPECT_TRUE(r.Warnings.empty());
  ASSERT_EQ(r.NumberOfParts, before + 1);
  // Both sides of the middle are substantial parts.
  const double total = std::accumulate(r.PartAreas.begin(), r.PartAreas.end(), 0.0);
  EXPECT_GT(r.PartAreas[1] / total, 0.2);
  // The cut lies near the middle.
  for (const auto& p : r.Contours[0])
  {
    EXPECT_LT(std::abs((Eigen::Vector3d(p[0], p[1], p[2]) - middle).dot(axis)), 0.15 * length);
  }
}

} // namespace

TEST(ScissorsShared, FibulaSplitsIntoTwoConnectedParts)
{
  CW_REQUIRE_SHARED(path, "knee-atlas/Data/Model_97_fibula.vtk");
  CutAcrossTheMiddle(path);
}

TEST(ScissorsShared, TibiaSplitsIntoTwoConnectedParts)
{
  CW_REQUIRE_SHARED(path, "knee-atlas/Data/Model_96_tibia.vtk");
  CutAcrossTheMiddle(path);
}
