// `cutaway align` and `cutaway join` end to end: the JSON schema of the issue, the matrix
// placing a turned, mirrored, scaled, moved copy onto its original, -o writing the moved
// source, the PCA method, and the documented exit codes for bad input and usage; join writes
// a closed surface; --alternatives on a box target; eval-align --deform with its plot.
#include "cwAlignmentEvaluation.h"
#include "cwAlignmentTestShapes.h"
#include "cwCliRun.h"
#include "cwJoinTestShapes.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwOptimalAlignment.h"
#include "cwSo3Correlation.h"
#include "cwTestUtil.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace
{

using cwtest::RunCutaway;

template <typename Mesh>
void WriteVtp(const Mesh& m, const std::string& path)
{
  vtkNew<vtkPoints> pts;
  for (const auto& p : m.Points)
  {
    pts->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : m.Triangles)
  {
    const vtkIdType ids[3] = { static_cast<vtkIdType>(t[0]), static_cast<vtkIdType>(t[1]),
      static_cast<vtkIdType>(t[2]) };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(polys);
  cw::WritePartMesh(pd, path);
}

TEST(CliAlign, JsonMatrixPlacesTheSourceOntoATurnedMirroredCopy)
{
  cwtest::TempDir dir;
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(3);
  cw::Similarity truth;
  truth.Rotation = cw::EulerZyzMatrix(2.1, 0.8, -0.4);
  truth.Scale = 1.7;
  truth.Translation = { { 3, -2, 10 } };
  truth.Mirror = true;
  const cw::SurfaceMesh target = cwtest::Transformed(source, truth);
  WriteVtp(source, dir.File("source.vtp"));
  WriteVtp(target, dir.File("target.vtp"));

  const auto r = RunCutaway("align " + dir.File("source.vtp") + " " + dir.File("target.vtp") +
    " --json -o " + dir.File("aligned.vtp"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  for (const char* key :
    { "matrix", "rotation", "translation", "scale", "mirror", "distance", "seconds" })
  {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  ASSERT_EQ(j["matrix"].size(), 16u);
  ASSERT_EQ(j["rotation"].size(), 9u);
  ASSERT_EQ(j["translation"].size(), 3u);
  EXPECT_TRUE(j["mirror"].get<bool>());
  EXPECT_NEAR(j["scale"].get<double>(), 1.7, 1e-6);
  const auto rotation = j["rotation"].get<std::array<double, 9>>();
  EXPECT_LT(cw::RotationErrorDegrees(rotation, truth.Orthonormal()), 0.5);
  // matrix = [scale * rotation | translation; 0 0 0 1]
  const auto m = j["matrix"].get<std::array<double, 16>>();
  for (int r3 = 0; r3 < 3; ++r3)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(m[4 * r3 + c], j["scale"].get<double>() * rotation[3 * r3 + c], 1e-9);
    }
    EXPECT_NEAR(m[4 * r3 + 3], j["translation"][r3].get<double>(), 1e-9);
  }
  EXPECT_EQ(m[15], 1.0);
  EXPECT_LT(j["distance"].get<double>(), 1e-3);

  // The written source lies on the target, vertex by vertex (same triangles).
  auto aligned = cw::ReadModel(dir.File("aligned.vtp"));
  vtkPolyData* pd = cw::GetPartMesh(aligned, 0);
  ASSERT_EQ(pd->GetNumberOfPoints(), static_cast<vtkIdType>(target.Points.size()));
  double worst = 0.0;
  for (vtkIdType i = 0; i < pd->GetNumberOfPoints(); ++i)
  {
    double p[3];
    pd->GetPoint(i, p);
    const auto& q = target.Points[i];
    worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
  }
  EXPECT_LT(worst, 0.05); // the surface is about 5 units across at scale 1.7
}

TEST(CliAlign, PcaMethodAndHumanOutput)
{
  cwtest::TempDir dir;
  const cw::SurfaceMesh source = cwtest::BumpyIcosphere(2);
  cw::Similarity truth;
  truth.Rotation = cw::EulerZyzMatrix(0.3, 1.0, 0.2);
  WriteVtp(source, dir.File("a.vtp"));
  WriteVtp(cwtest::Transformed(source, truth), dir.File("b.vtp"));
  const auto r =
    RunCutaway("align " + dir.File("a.vtp") + " " + dir.File("b.vtp") + " --method pca --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_LT(
    cw::RotationErrorDegrees(j["rotation"].get<std::array<double, 9>>(), truth.Orthonormal()), 1.0);
  const auto h = RunCutaway("align " + dir.File("a.vtp") + " " + dir.File("b.vtp"));
  ASSERT_EQ(h.Code, 0) << h.Err;
  EXPECT_NE(h.Out.find("SSD alignment"), std::string::npos) << h.Out;
}

TEST(CliAlign, BadInputAndUsage)
{
  cwtest::TempDir dir;
  WriteVtp(cwtest::BumpyIcosphere(1), dir.File("a.vtp"));
  const auto missing = RunCutaway("align " + dir.File("nope.vtp") + " " + dir.File("a.vtp"));
  EXPECT_EQ(missing.Code, 3);
  EXPECT_NE(missing.Err.find("nope.vtp"), std::string::npos) << missing.Err;
  const auto method =
    RunCutaway("align " + dir.File("a.vtp") + " " + dir.File("a.vtp") + " --method icp");
  EXPECT_EQ(method.Code, 2);
  const auto out =
    RunCutaway("align " + dir.File("a.vtp") + " " + dir.File("a.vtp") + " -o " + dir.File("x.xyz"));
  EXPECT_EQ(out.Code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir.File("x.xyz")));
}

TEST(CliAlign, IntoAnInsertedBox)
{
  cwtest::TempDir dir;
  WriteVtp(cw::SubdivideMidpoints(cw::BoxSurface({ { 0, 0, 0 } }, { { 3, 1, 0.5 } })),
    dir.File("slab.vtp"));
  const auto r = RunCutaway("align " + dir.File("slab.vtp") + " --box 5,-1,2,6,2,1 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_NEAR(j["scale"].get<double>(), 2.0, 0.02);
  EXPECT_NEAR(j["translation"][0].get<double>(), 5.0, 0.05);
  // The long axis stays along x (up to sign).
  EXPECT_GT(std::abs(j["rotation"][0].get<double>()), 0.99);
  EXPECT_EQ(RunCutaway("align " + dir.File("slab.vtp") + " --box 1,2,3").Code, 2);
  EXPECT_EQ(RunCutaway("align " + dir.File("slab.vtp")).Code, 2);
  EXPECT_EQ(
    RunCutaway("align " + dir.File("slab.vtp") + " " + dir.File("slab.vtp") + " --box 0,0,0,1,1,1")
      .Code,
    2);
}

TEST(CliAlign, AlternativesOnABoxTargetAreDistinctPlacements)
{
  // An asymmetric part (a 3 x 2 x 1 slab with a cube on one corner) into a box of twice its
  // size: the box's symmetries give several equally good placements, the cube in different
  // corners. --alternatives 3 returns three, each axis-aligned, far apart as placements and
  // about equally good.
  cwtest::TempDir dir;
  cw::SurfaceMesh part = cw::SubdivideMidpoints(cw::BoxSurface({ { 0, 0, 0 } }, { { 3, 2, 1 } }));
  const cw::SurfaceMesh cube =
    cw::SubdivideMidpoints(cw::BoxSurface({ { 1.2, 0.7, 0.7 } }, { { 0.6, 0.6, 0.6 } }));
  const auto offset = static_cast<std::uint32_t>(part.Points.size());
  part.Points.insert(part.Points.end(), cube.Points.begin(), cube.Points.end());
  for (auto t : cube.Triangles)
  {
    part.Triangles.push_back({ { t[0] + offset, t[1] + offset, t[2] + offset } });
  }
  WriteVtp(part, dir.File("part.vtp"));
  const auto r =
    RunCutaway("align " + dir.File("part.vtp") + " --box 0,0,0,6,4,2 --alternatives 3 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  ASSERT_TRUE(j.contains("alternatives"));
  const auto& alt = j["alternatives"];
  ASSERT_EQ(alt.size(), 3u);
  EXPECT_EQ(alt[0]["matrix"], j["matrix"]);
  std::vector<std::array<double, 16>> m;
  for (const auto& x : alt)
  {
    m.push_back(x["matrix"].get<std::array<double, 16>>());
    // Axis-aligned: every row of the rotation is +-1 on one axis.
    const auto q = x["rotation"].get<std::array<double, 9>>();
    for (int row = 0; row < 3; ++row)
    {
      EXPECT_GT(
        std::max({ std::abs(q[3 * row]), std::abs(q[3 * row + 1]), std::abs(q[3 * row + 2]) }),
        0.98)
        << x.dump();
    }
    EXPECT_LE(x["distance"].get<double>(), 1.5 * alt[0]["distance"].get<double>());
  }
  for (int a = 0; a < 3; ++a)
  {
    for (int b = a + 1; b < 3; ++b)
    {
      const double e = cw::PlacementError(part, m[a], m[b]);
      std::printf("alternatives %d, %d: distances %.4g, %.4g; placements %.3f radii apart\n", a + 1,
        b + 1, alt[a]["distance"].get<double>(), alt[b]["distance"].get<double>(), e);
      EXPECT_GT(e, 0.05) << a << " " << b;
      // Different turns of the box (or a mirror): at least a quarter turn apart.
      EXPECT_GE(cw::RotationErrorDegrees(alt[a]["rotation"].get<std::array<double, 9>>(),
                  alt[b]["rotation"].get<std::array<double, 9>>()),
        89.0);
    }
  }
  EXPECT_EQ(
    RunCutaway("align " + dir.File("part.vtp") + " --box 0,0,0,6,4,2 --alternatives 2 --method pca")
      .Code,
    2);
}

TEST(CliEvalAlign, DeformedCopiesAndTheCumulativeCurvePlot)
{
  // Two models, two deformed-copy trials each: the Fig. 14 curves in the JSON (share within
  // 0..180 degrees, rising to 1), the up-to-symmetry share at least the raw one, and the plot.
  cwtest::TempDir dir;
  std::filesystem::create_directories(dir.File("models"));
  WriteVtp(cwtest::BumpyIcosphere(2), dir.File("models/a.vtp"));
  WriteVtp(cwtest::BumpyUvSphere(20, 40), dir.File("models/b.vtp"));
  const auto r = RunCutaway("eval-align " + dir.File("models") +
    " --deform --anisotropy 0.1 --bend 0.05 --cut-away 0.04 --trials 2 --bandwidth 8 --plot " +
    dir.File("fig14.png") + " --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_TRUE(j["deform"].get<bool>());
  EXPECT_EQ(j["trials"].get<int>(), 4);
  for (const char* method : { "ssd", "pca" })
  {
    const auto curve = j[method]["cumulative"].get<std::vector<double>>();
    const auto sym = j[method]["cumulative_up_to_symmetry"].get<std::vector<double>>();
    ASSERT_EQ(curve.size(), 181u);
    ASSERT_EQ(sym.size(), 181u);
    for (std::size_t k = 1; k < curve.size(); ++k)
    {
      EXPECT_GE(curve[k], curve[k - 1]);
      EXPECT_GE(sym[k] + 1e-12, curve[k]); // up to symmetry is never worse
    }
    EXPECT_DOUBLE_EQ(curve.back(), 1.0);
    EXPECT_DOUBLE_EQ(curve[10], j[method]["within_10"].get<double>());
    EXPECT_GE(
      j[method]["within_10_up_to_symmetry"].get<double>(), j[method]["within_10"].get<double>());
  }
  // The bumpy surface has no symmetry, but its bumps are small: stretched by up to 33% it is an
  // ellipsoid to the aligner (a quarter found in a first try); mildly deformed, it is found.
  EXPECT_GE(j["ssd"]["within_10"].get<double>(), 0.75) << r.Out;
  for (const auto& row : j["trial_rows"])
  {
    EXPECT_GE(row["ssd_placement"].get<double>(), 0.0);
    EXPECT_GT(row["placement_10"].get<double>(), 0.0);
  }
  EXPECT_GT(std::filesystem::file_size(dir.File("fig14.png")), 1000u);
  EXPECT_EQ(
    RunCutaway("eval-align " + dir.File("models") + " --plot " + dir.File("x.jpg")).Code, 2);
}

TEST(CliJoin, TwoOpenCylindersBecomeOneClosedSurface)
{
  cwtest::TempDir dir;
  WriteVtp(cwtest::Cylinder(1.0, 0.0, 1.0, 20, 3, true), dir.File("a.vtp"));
  WriteVtp(cwtest::Cylinder(0.8, 1.4, 2.0, 27, 3, false, 0.3), dir.File("b.vtp"));
  const auto r = RunCutaway("join " + dir.File("a.vtp") + " " + dir.File("b.vtp") + " -o " +
    dir.File("joined.vtp") + " --smooth 0.2 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_EQ(j["fillet_triangles"].get<int>(), 47);
  EXPECT_FALSE(j["flipped_b"].get<bool>());
  auto joined = cw::ReadModel(dir.File("joined.vtp"));
  vtkPolyData* pd = cw::GetPartMesh(joined, 0);
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  auto it = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++directed[{ ids[k], ids[(k + 1) % n] }];
    }
  }
  int unmatched = 0;
  for (const auto& [e, c] : directed)
  {
    unmatched += c != 1 || directed.count({ e.second, e.first }) != 1;
  }
  EXPECT_EQ(unmatched, 0);

  // A closed part has no contour: exit 3 naming the files.
  const auto closed = RunCutaway(
    "join " + dir.File("joined.vtp") + " " + dir.File("b.vtp") + " -o " + dir.File("again.vtp"));
  EXPECT_EQ(closed.Code, 3);
  EXPECT_NE(closed.Err.find("boundary"), std::string::npos) << closed.Err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("again.vtp")));
}

} // namespace
