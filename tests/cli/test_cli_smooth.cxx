// `cutaway --smooth` (issue 18): segmentation-derived parts smoothed on load, before the
// command runs; the global option may follow the subcommand.
#include "cwCliRun.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

#include <vtkMath.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>

TEST(CliSmooth, ConvertWithSmoothMovesPointsKeepsParts)
{
  cwtest::TempDir dir;
  const std::string sample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
  cwtest::CliResult plain = cwtest::RunCutaway("convert " + sample + " -o " + dir.File("a") + "/");
  ASSERT_EQ(plain.Code, 0) << plain.Err;
  cwtest::CliResult smooth =
    cwtest::RunCutaway("--smooth convert " + sample + " -o " + dir.File("b") + "/");
  ASSERT_EQ(smooth.Code, 0) << smooth.Err;
  cwtest::CliResult after =
    cwtest::RunCutaway("convert " + sample + " -o " + dir.File("c") + "/ --smooth");
  ASSERT_EQ(after.Code, 0) << after.Err;
  auto a = cw::ReadModel(dir.File("a") + "/");
  auto b = cw::ReadModel(dir.File("b") + "/");
  auto c = cw::ReadModel(dir.File("c"));
  ASSERT_EQ(cw::GetNumberOfParts(a), cw::GetNumberOfParts(b));
  ASSERT_EQ(cw::GetNumberOfParts(a), cw::GetNumberOfParts(c));
  double moved = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(a); ++i)
  {
    vtkPolyData* pa = cw::GetPartMesh(a, i);
    vtkPolyData* pb = cw::GetPartMesh(b, i);
    vtkPolyData* pc = cw::GetPartMesh(c, i);
    ASSERT_EQ(pa->GetNumberOfPoints(), pb->GetNumberOfPoints()) << cw::GetPartName(a, i);
    ASSERT_EQ(pa->GetNumberOfCells(), pb->GetNumberOfCells()) << cw::GetPartName(a, i);
    double partMoved = 0;
    for (vtkIdType k = 0; k < pa->GetNumberOfPoints(); ++k)
    {
      double x[3], y[3];
      pa->GetPoint(k, x);
      pb->GetPoint(k, y);
      partMoved = std::max(partMoved, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
    }
    // The sample's parts are coarse (2000 points): the low pass moves them by a triangle or two.
    EXPECT_LT(partMoved, 0.1 * pa->GetLength()) << cw::GetPartName(a, i) << " lost its shape";
    for (vtkIdType k = 0; k < pa->GetNumberOfPoints(); ++k)
    {
      double x[3], y[3], z[3];
      pa->GetPoint(k, x);
      pb->GetPoint(k, y);
      pc->GetPoint(k, z);
      moved = std::max(moved, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
      ASSERT_EQ(y[0], z[0]) << "--smooth before and after the subcommand differ";
    }
  }
  EXPECT_GT(moved, 0.01) << "--smooth moved no point";
}
