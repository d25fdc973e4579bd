// The Model data structure, mesh validation, closedness, camera files and atomic saves.
#include "cwAtomicFile.h"
#include "cwCamera.h"
#include "cwMeshCheck.h"
#include "cwMeshInfo.h"
#include "cwModel.h"
#include "cwTestUtil.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataAssembly.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <cmath>
#include <limits>

namespace
{

/// A unit cube, 8 shared points, 6 quads (or, split, 12 triangles).
vtkSmartPointer<vtkPolyData> Cube(bool quads = true)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 8; ++i)
  {
    pts->InsertNextPoint(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  }
  const vtkIdType faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  vtkNew<vtkCellArray> cells;
  for (const auto& f : faces)
  {
    if (quads)
    {
      cells->InsertNextCell(4, f);
    }
    else
    {
      const vtkIdType a[3] = { f[0], f[1], f[2] }, b[3] = { f[0], f[2], f[3] };
      cells->InsertNextCell(3, a);
      cells->InsertNextCell(3, b);
    }
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  return pd;
}

cw::RawPart Part(const std::string& name, std::vector<std::string> groups = {})
{
  cw::RawPart p;
  p.Name = name;
  p.Groups = std::move(groups);
  p.Mesh = Cube(false);
  return p;
}

} // namespace

TEST(Model, UniqueNamesAreDeterministic)
{
  EXPECT_EQ(cw::MakeUniqueNames({ "a", "b", "a", "a" }),
    (std::vector<std::string>{ "a", "b", "a_2", "a_3" }));
  // A later verbatim "a_2" keeps its name; the repeat of "a" skips it.
  EXPECT_EQ(
    cw::MakeUniqueNames({ "a", "a", "a_2" }), (std::vector<std::string>{ "a", "a_3", "a_2" }));
  EXPECT_EQ(
    cw::MakeUniqueNames({ "", "x", "" }), (std::vector<std::string>{ "part_1", "x", "part_3" }));
  EXPECT_EQ(
    cw::MakeUniqueNames({ "part_2", "" }), (std::vector<std::string>{ "part_2", "part_2_2" }));
}

TEST(Model, BuildKeepsNamesColoursAndGroups)
{
  std::vector<cw::RawPart> parts = { Part("tibia", { "Bones" }), Part("tibia", { "Bones" }),
    Part("artery", { "Vascular", "Arteries" }), Part("loose") };
  parts[0].HasColor = true;
  parts[0].Color = { 0.25, 0.5, 0.75 };
  auto model = cw::BuildModel(parts);
  ASSERT_EQ(cw::GetNumberOfParts(model), 4u);
  EXPECT_EQ(cw::GetPartName(model, 0), "tibia");
  EXPECT_EQ(cw::GetPartName(model, 1), "tibia_2");
  EXPECT_EQ(cw::GetPartName(model, 2), "artery");
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[2], 0.75);
  EXPECT_FALSE(cw::GetPartColor(model, 1, rgb));
  EXPECT_EQ(cw::GetPartGroups(model, 0), (std::vector<std::string>{ "Bones" }));
  EXPECT_EQ(cw::GetPartGroups(model, 2), (std::vector<std::string>{ "Vascular", "Arteries" }));
  EXPECT_TRUE(cw::GetPartGroups(model, 3).empty());
  // All parts' groups in one walk: the same as part by part.
  const auto all = cw::GetAllPartGroups(model);
  ASSERT_EQ(all.size(), 4u);
  for (unsigned int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(all[i], cw::GetPartGroups(model, i)) << i;
  }
  EXPECT_TRUE(cw::GetAllPartGroups(nullptr).empty());
  EXPECT_EQ(cw::FindPart(model, "artery"), 2);
  EXPECT_EQ(cw::FindPart(model, "femur"), -1);
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 4 * 12);
  // The assembly is a standard VTK one: its "Bones" group holds parts 0 and 1.
  vtkDataAssembly* assembly = model->GetDataAssembly();
  ASSERT_NE(assembly, nullptr);
  int bones = assembly->FindFirstNodeWithName("Bones");
  ASSERT_GE(bones, 0);
  EXPECT_EQ(assembly->GetDataSetIndices(bones), (std::vector<unsigned int>{ 0, 1 }));
}

TEST(Model, ValidNodeNames)
{
  EXPECT_TRUE(vtkDataAssembly::IsNodeNameValid(cw::MakeValidNodeName("Vascular System").c_str()));
  EXPECT_TRUE(vtkDataAssembly::IsNodeNameValid(cw::MakeValidNodeName("9 lives").c_str()));
  EXPECT_TRUE(vtkDataAssembly::IsNodeNameValid(cw::MakeValidNodeName("xmlThing").c_str()));
  EXPECT_TRUE(vtkDataAssembly::IsNodeNameValid(cw::MakeValidNodeName("").c_str()));
  EXPECT_TRUE(vtkDataAssembly::IsNodeNameValid(cw::MakeValidNodeName("ä/ö<>").c_str()));
}

TEST(MeshCheck, TriangulatesPolygonsAndKeepsGeometry)
{
  cw::Diagnostics diag;
  auto clean = cw::CleanPartMesh(Cube(true), "cube.obj", "cube", diag);
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->GetNumberOfPolys(), 12);
  EXPECT_EQ(clean->GetNumberOfPoints(), 8);
  EXPECT_TRUE(diag.Warnings.empty());
  EXPECT_TRUE(cw::IsClosedSurface(clean));
}

TEST(MeshCheck, ConcavePolygonIsEarCut)
{
  // An L-shaped hexagon: a fan from vertex 0 would put a triangle outside it.
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  const double xy[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
  for (const auto& p : xy)
  {
    pts->InsertNextPoint(p[0], p[1], 0);
  }
  vtkNew<vtkCellArray> cells;
  const vtkIdType ids[6] = { 3, 4, 5, 0, 1, 2 }; // start at the reflex vertex
  cells->InsertNextCell(6, ids);
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  cw::Diagnostics diag;
  auto clean = cw::CleanPartMesh(pd, "l.obj", "L", diag);
  ASSERT_TRUE(clean);
  ASSERT_EQ(clean->GetNumberOfPolys(), 4);
  double area = 0;
  auto it = vtk::TakeSmartPointer(clean->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* t;
    it->GetCurrentCell(n, t);
    double a[3], b[3], c[3];
    clean->GetPoint(t[0], a);
    clean->GetPoint(t[1], b);
    clean->GetPoint(t[2], c);
    area += 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  EXPECT_NEAR(area, 3.0, 1e-12); // the L's area; a wrong fan would cover more or overlap
}

TEST(MeshCheck, NonFiniteCoordinateIsAnError)
{
  auto pd = Cube(false);
  pd->GetPoints()->SetPoint(5, 0, std::numeric_limits<double>::quiet_NaN(), 0);
  cw::Diagnostics diag;
  try
  {
    cw::CleanPartMesh(pd, "bad.ply", "lid", diag);
    FAIL() << "NaN accepted";
  }
  catch (const cw::InputError& e)
  {
    EXPECT_EQ(e.File(), "bad.ply");
    EXPECT_EQ(e.Part(), "lid");
    EXPECT_NE(e.Problem().find("point 5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.ply: part 'lid'"), std::string::npos);
  }
  pd->GetPoints()->SetPoint(5, std::numeric_limits<double>::infinity(), 0, 0);
  EXPECT_THROW(cw::CleanPartMesh(pd, "bad.ply", "lid", diag), cw::InputError);
}

TEST(MeshCheck, OutOfRangeIndexIsAnError)
{
  auto pd = Cube(false);
  const vtkIdType huge[3] = { 0, 1, vtkIdType(1) << 40 };
  pd->GetPolys()->InsertNextCell(3, huge);
  cw::Diagnostics diag;
  try
  {
    cw::CleanPartMesh(pd, "bad.vtk", "p", diag);
    FAIL() << "index accepted";
  }
  catch (const cw::InputError& e)
  {
    EXPECT_NE(e.Problem().find("polygon 12"), std::string::npos) << e.what();
    EXPECT_NE(e.Problem().find("8 points"), std::string::npos) << e.what();
  }
  const vtkIdType negative[3] = { 0, -1, 2 };
  auto pd2 = Cube(false);
  pd2->GetPolys()->InsertNextCell(3, negative);
  EXPECT_THROW(cw::CleanPartMesh(pd2, "bad.vtk", "p", diag), cw::InputError);
}

TEST(MeshCheck, DegenerateTrianglesRemovedWithCount)
{
  auto pd = Cube(false);
  const vtkIdType repeated[3] = { 0, 0, 1 };
  const vtkIdType collinear[3] = { 0, 1, 1 };
  pd->GetPolys()->InsertNextCell(3, repeated);
  pd->GetPolys()->InsertNextCell(3, collinear);
  pd->GetPoints()->InsertNextPoint(2, 0, 0); // point 8, collinear with 0 and 1
  const vtkIdType zeroArea[3] = { 0, 1, 8 };
  pd->GetPolys()->InsertNextCell(3, zeroArea);
  cw::Diagnostics diag;
  auto clean = cw::CleanPartMesh(pd, "f.stl", "x", diag);
  ASSERT_TRUE(clean);
  EXPECT_EQ(clean->GetNumberOfPolys(), 12);
  ASSERT_EQ(diag.Warnings.size(), 1u);
  EXPECT_NE(diag.Warnings[0].find("3 degenerate triangles"), std::string::npos);
}

TEST(MeshCheck, EmptyPartIsSkippedWithWarning)
{
  cw::Diagnostics diag;
  auto empty = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_FALSE(cw::CleanPartMesh(empty, "e.obj", "nothing", diag));
  ASSERT_EQ(diag.Warnings.size(), 1u);
  EXPECT_NE(diag.Warnings[0].find("part 'nothing'"), std::string::npos);
  EXPECT_FALSE(cw::CleanPartMesh(nullptr, "e.obj", "null", diag));
}

TEST(MeshCheck, StripsBecomeConsistentlyOrientedTriangles)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  for (int i = 0; i < 6; ++i)
  {
    pts->InsertNextPoint(i / 2, i % 2, 0);
  }
  vtkNew<vtkCellArray> strips;
  const vtkIdType s[6] = { 0, 1, 2, 3, 4, 5 };
  strips->InsertNextCell(6, s);
  pd->SetPoints(pts);
  pd->SetStrips(strips);
  cw::Diagnostics diag;
  auto clean = cw::CleanPartMesh(pd, "s.vtk", "s", diag);
  ASSERT_TRUE(clean);
  ASSERT_EQ(clean->GetNumberOfPolys(), 4);
  // Every triangle's normal points the same way (-z for this strip).
  auto it = vtk::TakeSmartPointer(clean->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* t;
    it->GetCurrentCell(n, t);
    double a[3], b[3], c[3];
    clean->GetPoint(t[0], a);
    clean->GetPoint(t[1], b);
    clean->GetPoint(t[2], c);
    const double nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_LT(nz, 0);
  }
}

TEST(MeshInfo, ClosedAfterMergingDuplicatedCornerPoints)
{
  // CAD style: each face has its own 4 corner points (24 points); still closed once merged.
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  auto cube = Cube(true);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  auto it = vtk::TakeSmartPointer(cube->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* f;
    it->GetCurrentCell(n, f);
    vtkIdType base = pts->GetNumberOfPoints();
    for (vtkIdType k = 0; k < 4; ++k)
    {
      pts->InsertNextPoint(cube->GetPoint(f[k]));
    }
    const vtkIdType a[3] = { base, base + 1, base + 2 }, b[3] = { base, base + 2, base + 3 };
    cells->InsertNextCell(3, a);
    cells->InsertNextCell(3, b);
  }
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  EXPECT_TRUE(cw::IsClosedSurface(pd));
  // Remove one triangle: open.
  vtkNew<vtkCellArray> open;
  it = vtk::TakeSmartPointer(cells->NewIterator());
  int k = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++k)
  {
    vtkIdType n;
    const vtkIdType* t;
    it->GetCurrentCell(n, t);
    if (k != 7)
    {
      open->InsertNextCell(n, t);
    }
  }
  pd->SetPolys(open);
  EXPECT_FALSE(cw::IsClosedSurface(pd));
}

TEST(Camera, ParsesAndRoundTrips)
{
  cw::CameraParameters c = cw::ParseCamera(
    R"({"position":[1,2,3],"focal_point":[0,0,0],"view_up":[0,0,1],"view_angle":40})", "c.json");
  EXPECT_DOUBLE_EQ(c.Position[2], 3);
  EXPECT_DOUBLE_EQ(c.ViewAngle, 40);
  cw::CameraParameters back = cw::ParseCamera(cw::CameraToJson(c), "again");
  EXPECT_EQ(back.Position, c.Position);
  EXPECT_EQ(back.ViewUp, c.ViewUp);
  // view_angle is optional (VTK's default, 30 degrees).
  EXPECT_DOUBLE_EQ(
    cw::ParseCamera(R"({"position":[1,0,0],"focal_point":[0,0,0],"view_up":[0,0,1]})", "d")
      .ViewAngle,
    30);
}

TEST(Camera, ErrorsNameTheField)
{
  auto problem = [](const std::string& json)
  {
    try
    {
      cw::ParseCamera(json, "cam.json");
    }
    catch (const cw::InputError& e)
    {
      EXPECT_EQ(e.File(), "cam.json");
      return e.Problem();
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem("{").find("not valid JSON"), std::string::npos);
  EXPECT_NE(problem(R"({"focal_point":[0,0,0],"view_up":[0,0,1]})").find("\"position\""),
    std::string::npos);
  EXPECT_NE(
    problem(R"({"position":[1,0],"focal_point":[0,0,0],"view_up":[0,0,1]})").find("\"position\""),
    std::string::npos);
  EXPECT_NE(
    problem(R"({"position":[1,0,"a"],"focal_point":[0,0,0],"view_up":[0,0,1]})").find("finite"),
    std::string::npos);
  EXPECT_NE(
    problem(R"({"position":[0,0,0],"focal_point":[0,0,0],"view_up":[0,0,1]})").find("equals"),
    std::string::npos);
  EXPECT_NE(
    problem(R"({"position":[1,0,0],"focal_point":[0,0,0],"view_up":[0,0,0]})").find("view_up"),
    std::string::npos);
  EXPECT_NE(
    problem(R"({"position":[1,0,0],"focal_point":[0,0,0],"view_up":[0,0,1],"view_angle":0})")
      .find("view_angle"),
    std::string::npos);
}

TEST(AtomicFile, FailedWriteKeepsTheOldFile)
{
  cwtest::TempDir dir;
  const std::string path = dir.File("rig.json");
  cw::AtomicWriteBytes(path, "old");
  EXPECT_THROW(cw::AtomicWrite(path,
                 [](const std::string& tmp)
                 {
                   cwtest::WriteText(tmp, "half-writ");
                   return false;
                 }),
    cw::WriteError);
  EXPECT_EQ(cwtest::ReadText(path), "old");
  EXPECT_THROW(cw::AtomicWrite(path,
                 [](const std::string& tmp) -> bool
                 {
                   cwtest::WriteText(tmp, "half-writ");
                   throw std::runtime_error("disk full");
                 }),
    cw::WriteError);
  EXPECT_EQ(cwtest::ReadText(path), "old");
  // No temporary files are left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.Path))
  {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 1);
  cw::AtomicWriteBytes(path, "new");
  EXPECT_EQ(cwtest::ReadText(path), "new");
  EXPECT_THROW(cw::AtomicWriteBytes(dir.File("no/such/folder/x"), "y"), cw::WriteError);
}
