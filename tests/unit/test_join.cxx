// Part attachment (Funkhouser et al. 2004, section 6.2): two cylinders' open ends joined into
// one closed, consistently oriented manifold without self-intersections (CGAL), with and
// without blending, whichever way part B faces, and through the VTK adaptor.
#include "cwJoinParts.h"
#include "cwJoinTestShapes.h"
#include "vtkCwJoinParts.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace
{
constexpr double Pi = 3.14159265358979323846;

cw::IndexedMesh Flipped(cw::IndexedMesh m)
{
  for (auto& t : m.Triangles)
  {
    std::swap(t[1], t[2]);
  }
  return m;
}

double SignedVolume(const cw::IndexedMesh& m)
{
  double v = 0.0;
  for (const auto& t : m.Triangles)
  {
    const auto& a = m.Points[t[0]];
    const auto& b = m.Points[t[1]];
    const auto& c = m.Points[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
      a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

// Directed edges that are not matched by exactly one reverse edge (0: closed, consistently
// oriented 2-manifold).
int UnmatchedEdges(const cw::IndexedMesh& m)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ t[k], t[(k + 1) % 3] }];
    }
  }
  int bad = 0;
  for (const auto& [e, count] : directed)
  {
    const auto twin = directed.find({ e.second, e.first });
    bad += count != 1 || twin == directed.end() || twin->second != 1;
  }
  return bad;
}

// Closed, consistently oriented 2-manifold: every directed edge once, its reverse once.
void ExpectClosedOrientedManifold(const cw::IndexedMesh& m)
{
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ t[k], t[(k + 1) % 3] }];
    }
  }
  int bad = 0;
  for (const auto& [e, count] : directed)
  {
    const auto twin = directed.find({ e.second, e.first });
    bad += count != 1 || twin == directed.end() || twin->second != 1;
  }
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two consistently oriented faces";
  // Euler characteristic of a sphere: V - E + F = 2 (over the vertices used).
  std::set<int> used;
  for (const auto& t : m.Triangles)
  {
    used.insert(t.begin(), t.end());
  }
  const long V = static_cast<long>(used.size()), E = static_cast<long>(directed.size() / 2),
             F = static_cast<long>(m.Triangles.size());
  EXPECT_EQ(V - E + F, 2);
}

bool SelfIntersects(const cw::IndexedMesh& m)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> points;
  for (const auto& p : m.Points)
  {
    points.emplace_back(p[0], p[1], p[2]);
  }
  std::vector<std::vector<std::size_t>> faces;
  for (const auto& t : m.Triangles)
  {
    faces.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
      static_cast<std::size_t>(t[2]) });
  }
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, mesh);
  return CGAL::Polygon_mesh_processing::does_self_intersect(mesh);
}

TEST(JoinParts, BoundaryLoopsOfAnOpenCylinder)
{
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 4, true);
  const auto loops = cw::BoundaryLoops(a);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 24u);
  for (const int v : loops[0])
  {
    EXPECT_DOUBLE_EQ(a.Points[v][2], 1.0);
  }
}

TEST(JoinParts, TheManifoldCheckCatchesOpenAndMisorientedMeshes)
{
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 4, true);
  EXPECT_EQ(UnmatchedEdges(a), 24); // the open end
  // Two closed halves glued with one half reversed: every seam edge runs the same way twice.
  const cw::IndexedMesh b = cwtest::Cylinder(1.0, 1.3, 2.5, 24, 4, false);
  cw::JoinResult good = cw::JoinParts(a, b);
  EXPECT_EQ(UnmatchedEdges(good.Mesh), 0);
  for (std::size_t i = 0; i < good.Mesh.Triangles.size(); ++i)
  {
    if (good.Origin[i] == 1)
    {
      std::swap(good.Mesh.Triangles[i][1], good.Mesh.Triangles[i][2]);
    }
  }
  EXPECT_GT(UnmatchedEdges(good.Mesh), 0);
}

TEST(JoinParts, TwoCylindersOpenEndsMakeAClosedManifold)
{
  // Different tessellations, turned against each other, a gap between the ends.
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 4, true);
  const cw::IndexedMesh b = cwtest::Cylinder(0.9, 1.3, 2.5, 31, 5, false, 0.37);
  const cw::JoinResult r = cw::JoinParts(a, b);
  EXPECT_FALSE(r.FlippedB);
  EXPECT_EQ(r.FilletTriangles, 24 + 31);
  ExpectClosedOrientedManifold(r.Mesh);
  EXPECT_FALSE(SelfIntersects(r.Mesh));
  // Outward: the volume is about that of the two cylinders and the frustum between them.
  const double expected = Pi * (1.0 * 1.0 + 0.3 / 3 * (1 + 0.9 + 0.81) + 0.81 * 1.2);
  EXPECT_NEAR(SignedVolume(r.Mesh), expected, 0.05 * expected);
}

TEST(JoinParts, APartFacingTheOtherWayIsFlipped)
{
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 4, true);
  const cw::IndexedMesh b = Flipped(cwtest::Cylinder(1.0, 1.2, 2.0, 20, 3, false, 0.1));
  const cw::JoinResult r = cw::JoinParts(a, b);
  EXPECT_TRUE(r.FlippedB);
  ExpectClosedOrientedManifold(r.Mesh);
  EXPECT_FALSE(SelfIntersects(r.Mesh));
  EXPECT_GT(SignedVolume(r.Mesh), 0.0);
}

TEST(JoinParts, ConsistentPartsAreNotFlippedWhereThe10PercentTestIsFooled)
{
  // B faces A consistently (both outward), but where the seam starts the contours run opposite
  // ways: B's rim is offset (a thin tube standing on the wide one's rim), or it has a long
  // spike just after V2, so the vertex 10% of its length around lies on the spike. The
  // paper's local 10% test then says "flip"; B must not be turned inside out for it (the loops
  // as a whole run the same way round), and the fillet must not fold onto itself.
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 4, true);
  cw::IndexedMesh offset = cwtest::Cylinder(0.4, 1.3, 2.5, 16, 4, false, Pi);
  for (auto& p : offset.Points)
  {
    p[0] += 1.5;
  }
  cw::IndexedMesh spiked = cwtest::Cylinder(1.0, 1.3, 2.5, 24, 4, false);
  spiked.Points[0][2] = 1.2;     // V2: at angle 0, the closest to A's rim
  const double spike = -Pi / 24; // between the rim vertices at 0 and -15 degrees
  spiked.Points[23] = { { 10 * std::cos(spike), 10 * std::sin(spike), 1.3 } };
  for (const cw::IndexedMesh* b : { &offset, &spiked })
  {
    const cw::JoinResult r = cw::JoinParts(a, *b);
    EXPECT_FALSE(r.FlippedB);
    ExpectClosedOrientedManifold(r.Mesh);
    // Outward: more than A's volume (pi); B's (0.19 pi offset, 1.2 pi spiked) and the gap add.
    EXPECT_GT(SignedVolume(r.Mesh), Pi);
  }
}

TEST(JoinParts, BlendingNearTheSeamKeepsItWatertight)
{
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 24, 8, true);
  const cw::IndexedMesh b = cwtest::Cylinder(0.6, 1.2, 2.4, 18, 8, false, 0.2);
  cw::JoinParameters p;
  p.SmoothingDistance = 0.35;
  p.SmoothingWeight = 0.5;
  p.SmoothingIterations = 10;
  const cw::JoinResult r = cw::JoinParts(a, b, p);
  EXPECT_GT(r.SmoothedVertices, 24 + 18);
  ExpectClosedOrientedManifold(r.Mesh);
  EXPECT_FALSE(SelfIntersects(r.Mesh));
  // Vertices far from the seam did not move (the caps' centres).
  EXPECT_DOUBLE_EQ(r.Mesh.Points[a.Points.size() - 1][2], 0.0);
  EXPECT_DOUBLE_EQ(r.Mesh.Points.back()[2], 2.4);
}

TEST(JoinParts, AClosedPartHasNothingToJoin)
{
  cw::IndexedMesh tetra;
  tetra.Points = { { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { 0, 0, 1 } } };
  tetra.Triangles = { { { 0, 2, 1 } }, { { 0, 1, 3 } }, { { 1, 2, 3 } }, { { 0, 3, 2 } } };
  EXPECT_THROW(cw::JoinParts(tetra, cwtest::Cylinder(1, 0, 1, 8, 1, true)), std::invalid_argument);
}

vtkSmartPointer<vtkPolyData> ToPolyData(const cw::IndexedMesh& m)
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

TEST(JoinParts, VtkFilterJoinsAndLabelsOrigins)
{
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, 16, 2, true);
  const cw::IndexedMesh b = cwtest::Cylinder(1.0, 1.5, 2.0, 12, 2, false);
  vtkNew<vtkCwJoinParts> join;
  join->SetInputData(ToPolyData(a));
  join->SetPartBData(ToPolyData(b));
  join->Update();
  vtkPolyData* out = join->GetOutput();
  ASSERT_EQ(out->GetNumberOfPolys(),
    static_cast<vtkIdType>(a.Triangles.size() + b.Triangles.size() + 16 + 12));
  auto* origin = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("JoinOrigin"));
  ASSERT_NE(origin, nullptr);
  EXPECT_EQ(origin->GetValue(0), 0);
  EXPECT_EQ(origin->GetValue(static_cast<vtkIdType>(a.Triangles.size())), 1);
  EXPECT_EQ(origin->GetValue(out->GetNumberOfPolys() - 1), 2);
  EXPECT_EQ(join->GetResult().FilletTriangles, 28);
}

} // namespace
