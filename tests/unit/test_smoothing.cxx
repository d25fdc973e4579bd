// cw::SmoothModel (issue 18): a marching-cubes staircase ball gets closer to the analytic sphere,
// stays closed, keeps its points and its colour; a CAD-like part is left alone; bad
// parameters are refused.
#include "cwModel.h"
#include "cwSmoothModel.h"
#include "vtkCwSmoothModelFilter.h"

#include <vtkCylinderSource.h>
#include <vtkFeatureEdges.h>
#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace
{

constexpr double Radius = 12.0;
const double Centre[3] = { 15.2, 14.7, 15.4 };

/// The voxelized ball (1 inside, 0 outside), contoured at 0.5: the voxels' stair steps.
vtkSmartPointer<vtkPolyData> StaircaseBall()
{
  const int n = 31;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedCharArray> v;
  v->SetNumberOfTuples(vtkIdType(n) * n * n);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double d2 = (i - Centre[0]) * (i - Centre[0]) + (j - Centre[1]) * (j - Centre[1]) +
          (k - Centre[2]) * (k - Centre[2]);
        v->SetValue((vtkIdType(k) * n + j) * n + i, d2 <= Radius * Radius ? 1 : 0);
      }
    }
  }
  image->GetPointData()->SetScalars(v);
  vtkNew<vtkMarchingCubes> mc;
  mc->SetInputData(image);
  mc->SetValue(0, 0.5);
  mc->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(mc->GetOutput());
  return out;
}

/// Root mean square of |p - centre| - radius over the points: 0 on the analytic sphere.
double SphereError(vtkPolyData* mesh)
{
  double sum = 0;
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const double r = std::sqrt((p[0] - Centre[0]) * (p[0] - Centre[0]) +
      (p[1] - Centre[1]) * (p[1] - Centre[1]) + (p[2] - Centre[2]) * (p[2] - Centre[2]));
    sum += (r - Radius) * (r - Radius);
  }
  return std::sqrt(sum / mesh->GetNumberOfPoints());
}

vtkIdType OpenEdges(vtkPolyData* mesh)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfCells();
}

} // namespace

TEST(Smoothing, StaircaseBallGetsCloserToTheSphere)
{
  std::vector<cw::RawPart> parts(1);
  parts[0].Name = "ball";
  parts[0].Mesh = StaircaseBall();
  parts[0].HasColor = true;
  parts[0].Color = { 0.8, 0.6, 0.5 };
  auto model = cw::BuildModel(parts);
  vtkPolyData* mesh = cw::GetPartMesh(model, 0);
  const vtkIdType points = mesh->GetNumberOfPoints(), cells = mesh->GetNumberOfCells();
  ASSERT_EQ(OpenEdges(mesh), 0) << "the ball must start closed";
  EXPECT_TRUE(cw::IsUniformlyTriangulated(mesh));
  const double before = SphereError(mesh);
  const vtkMTimeType t = model->GetMTime();

  const cw::SmoothReport report = cw::SmoothModel(model);
  EXPECT_EQ(report.Smoothed, 1);
  mesh = cw::GetPartMesh(model, 0);
  const double after = SphereError(mesh);
  std::printf("RMS distance to the sphere: %.4f voxels before, %.4f after\n", before, after);
  EXPECT_GT(before, 0.1) << "not a staircase";
  EXPECT_LT(after, 0.5 * before);
  EXPECT_EQ(mesh->GetNumberOfPoints(), points);
  EXPECT_EQ(mesh->GetNumberOfCells(), cells);
  EXPECT_EQ(OpenEdges(mesh), 0) << "the ball must stay closed";
  EXPECT_GT(model->GetMTime(), t);
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[0], 0.8);
}

TEST(Smoothing, CadTessellationIsLeftAlone)
{
  // A cylinder's long side triangles beside its short cap edges: not a segmentation.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(64);
  cylinder->SetHeight(10);
  cylinder->SetRadius(1);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  triangles->Update();
  std::vector<cw::RawPart> parts(1);
  parts[0].Name = "shaft";
  parts[0].Mesh = vtkSmartPointer<vtkPolyData>::New();
  parts[0].Mesh->DeepCopy(triangles->GetOutput());
  auto model = cw::BuildModel(parts);
  EXPECT_FALSE(cw::IsUniformlyTriangulated(cw::GetPartMesh(model, 0)));
  double p0[3];
  cw::GetPartMesh(model, 0)->GetPoint(0, p0);
  const cw::SmoothReport report = cw::SmoothModel(model);
  EXPECT_EQ(report.Smoothed, 0);
  EXPECT_EQ(report.Skipped, 1);
  double p1[3];
  cw::GetPartMesh(model, 0)->GetPoint(0, p1);
  EXPECT_EQ(p0[0], p1[0]);
  EXPECT_EQ(p0[1], p1[1]);
  EXPECT_EQ(p0[2], p1[2]);
}

TEST(Smoothing, BadParametersAreRefused)
{
  cw::SmoothParameters p;
  p.Iterations = 0;
  EXPECT_THROW(cw::SmoothModel(nullptr, p), std::invalid_argument);
  p = cw::SmoothParameters();
  p.PassBand = 0;
  EXPECT_THROW(cw::SmoothModel(nullptr, p), std::invalid_argument);
  EXPECT_EQ(cw::SmoothModel(nullptr).Smoothed, 0); // nothing to do is no error
}

// vtkCwSmoothModelFilter: the CLI's --smooth as a pipeline step gives SmoothModel's points and
// leaves its input as it was.
TEST(Smoothing, FilterGivesSmoothModelsPointsAndKeepsItsInput)
{
  std::vector<cw::RawPart> parts(1);
  parts[0].Name = "ball";
  parts[0].Mesh = StaircaseBall();
  auto model = cw::BuildModel(parts);
  auto copy = cw::BuildModel(parts);
  copy->DeepCopy(model);
  cw::SmoothModel(copy);
  const double before = SphereError(cw::GetPartMesh(model, 0));

  vtkNew<vtkCwSmoothModelFilter> filter;
  filter->SetInputDataObject(model);
  filter->Update();
  EXPECT_EQ(filter->GetSmoothed(), 1);
  EXPECT_EQ(filter->GetSkipped(), 0);
  vtkPartitionedDataSetCollection* out = filter->GetOutput();
  ASSERT_EQ(cw::GetNumberOfParts(out), 1u);
  EXPECT_EQ(cw::GetPartName(out, 0), "ball");
  vtkPolyData* smoothed = cw::GetPartMesh(out, 0);
  vtkPolyData* expected = cw::GetPartMesh(copy, 0);
  ASSERT_EQ(smoothed->GetNumberOfPoints(), expected->GetNumberOfPoints());
  for (vtkIdType i = 0; i < smoothed->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    smoothed->GetPoint(i, p);
    expected->GetPoint(i, q);
    ASSERT_EQ(p[0], q[0]);
    ASSERT_EQ(p[1], q[1]);
    ASSERT_EQ(p[2], q[2]);
  }
  EXPECT_LT(SphereError(smoothed), 0.5 * before);
  EXPECT_EQ(SphereError(cw::GetPartMesh(model, 0)), before) << "the input was changed";
}
