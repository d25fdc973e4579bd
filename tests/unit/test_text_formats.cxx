// The hand-written text readers (OBJ, OFF, VRML 2.0) and the OBJ writer: analytic answers on
// tiny inline files, line-numbered errors on broken ones, no crash or hang on garbage or on a
// valid file cut at any byte, and a write/read round trip. The shared-data suite reads the
// BodyParts3D skull (23 OBJs) file by file and as a folder.
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwTestUtil.h"

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>

namespace
{

using Model = vtkSmartPointer<vtkPartitionedDataSetCollection>;

Model Read(const std::string& path, cw::Diagnostics* diag = nullptr)
{
  return cw::ReadModel(path, diag);
}

/// The InputError message of reading path, or "" when it reads.
std::string ReadError(const std::string& path)
{
  try
  {
    cw::ReadModel(path);
  }
  catch (const cw::InputError& e)
  {
    return e.what();
  }
  return std::string();
}

std::array<double, 6> Bounds(vtkPolyData* mesh)
{
  std::array<double, 6> b;
  mesh->GetBounds(b.data());
  return b;
}

void ExpectBounds(vtkPolyData* mesh, std::array<double, 6> expected)
{
  const auto b = Bounds(mesh);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(b[k], expected[k], 1e-12) << "bound " << k;
  }
}

/// Signed volume enclosed by a triangle mesh: positive when its faces point outward.
double SignedVolume(vtkPolyData* mesh)
{
  double v = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  auto polys = mesh->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(n, ids))
  {
    double a[3], b[3], c[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
  }
  return v;
}

/// True when mesh has a point within 1e-9 of (x, y, z).
bool HasPoint(vtkPolyData* mesh, double x, double y, double z)
{
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    if (std::abs(p[0] - x) < 1e-9 && std::abs(p[1] - y) < 1e-9 && std::abs(p[2] - z) < 1e-9)
    {
      return true;
    }
  }
  return false;
}

// A unit cube: 8 vertices, the bottom and 4 sides in group "lower", the top in "upper", all
// faces quads wound outward.
const char* const kCubeVertices = "v 0 0 0\n"
                                  "v 1 0 0\n"
                                  "v 1 1 0\n"
                                  "v 0 1 0\n"
                                  "v 0 0 1\n"
                                  "v 1 0 1\n"
                                  "v 1 1 1\n"
                                  "v 0 1 1\n";

const std::string kCubeObj = std::string("# cube\n") + kCubeVertices +
  "g lower\n"
  "f 1 4 3 2\n"
  "f 1 2 6 5\n"
  "f 2 3 7 6\n"
  "f 3 4 8 7\n"
  "f 4 1 5 8\n"
  "g upper\n"
  "f 5 6 7 8\n";

void ExpectCubeParts(vtkPartitionedDataSetCollection* m)
{
  ASSERT_EQ(cw::GetNumberOfParts(m), 2u);
  EXPECT_EQ(cw::GetPartName(m, 0), "lower");
  EXPECT_EQ(cw::GetPartName(m, 1), "upper");
  vtkPolyData* lower = cw::GetPartMesh(m, 0);
  vtkPolyData* upper = cw::GetPartMesh(m, 1);
  EXPECT_EQ(lower->GetNumberOfPolys(), 10); // 5 quads, triangulated
  EXPECT_EQ(upper->GetNumberOfPolys(), 2);
  EXPECT_EQ(lower->GetNumberOfPoints(), 8);
  EXPECT_EQ(upper->GetNumberOfPoints(), 4); // only the vertices the top uses
  ExpectBounds(lower, { 0, 1, 0, 1, 0, 1 });
  ExpectBounds(upper, { 0, 1, 0, 1, 1, 1 });
  EXPECT_EQ(cw::GetNumberOfTriangles(m), 12);
}

// ---------------------------------------------------------------------------------------------
// OBJ

TEST(ObjReader, CubeWithTwoGroups)
{
  cwtest::TempDir dir;
  Model m = Read(cwtest::WriteText(dir.File("cube.obj"), kCubeObj));
  ExpectCubeParts(m);
  // The whole cube, oriented outward: volume +1.
  EXPECT_NEAR(
    SignedVolume(cw::GetPartMesh(m, 0)) + SignedVolume(cw::GetPartMesh(m, 1)), 1.0, 1e-12);
}

TEST(ObjReader, NegativeIndicesAndSlashForms)
{
  cwtest::TempDir dir;
  // The same cube with relative indices (-8 is the first vertex) and every v/vt/vn form.
  const std::string obj = std::string(kCubeVertices) +
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    "g lower\r\n" // CRLF line ends too
    "f -8 -5 -6 -7\r\n"
    "f -8/1 -7/2 -3/3 -4/4\n"
    "f -7//1 -6//1 -2//1 -3//1\n"
    "f -6/1/1 -5/2/1 -1/3/1 -2/4/1\n"
    "f 4/1/1 1/2/1 5/3/1 8/4/1\n"
    "s off\nl 1 2\np 3\n"
    "g upper\n"
    "# a comment ending in a backslash does not continue \\\n"
    "f -4 -3 \\\n -2 -1\n"; // a statement continued on the next line
  ExpectCubeParts(Read(cwtest::WriteText(dir.File("rel.obj"), obj)));
}

TEST(ObjReader, FacesBeforeAnyGroupAndEmptyGroups)
{
  cwtest::TempDir dir;
  const std::string obj = std::string("g default\n") + kCubeVertices +
    "f 1 2 3\n"      // before any named group: part named after the file
    "g empty\n"      // no faces: dropped
    "o object one\n" // names may hold spaces
    "f 5 6 7 8\n";
  cw::Diagnostics diag;
  Model m = Read(cwtest::WriteText(dir.File("my model.obj"), obj), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(m), 2u);
  EXPECT_EQ(cw::GetPartName(m, 0), "default");
  EXPECT_EQ(cw::GetPartName(m, 1), "object one");

  const std::string obj2 = std::string(kCubeVertices) + "f 1 2 3\ng empty\n";
  Model m2 = Read(cwtest::WriteText(dir.File("stem name.obj"), obj2));
  ASSERT_EQ(cw::GetNumberOfParts(m2), 1u);
  EXPECT_EQ(cw::GetPartName(m2, 0), "stem name");
  EXPECT_EQ(cw::GetNumberOfTriangles(m2), 1);
}

TEST(ObjReader, MaterialColours)
{
  cwtest::TempDir dir;
  cwtest::WriteText(dir.File("cube.mtl"),
    "# materials\nnewmtl red\nKa 0 0 0\nKd 1 0 0\n\nnewmtl sky blue\nKd 0.25 0.5 0.75\n");
  const std::string obj = "mtllib cube.mtl\n" + std::string(kCubeVertices) +
    "g lower\nusemtl red\nf 1 4 3 2\nusemtl sky blue\nf 1 2 6 5\n" // first usemtl wins
    "g upper\nf 5 6 7 8\n"                                         // carries "sky blue" over
    "g plain\nusemtl\nf 1 2 3\n";                                  // bare usemtl: no material
  Model m = Read(cwtest::WriteText(dir.File("cube.obj"), obj));
  ASSERT_EQ(cw::GetNumberOfParts(m), 3u);
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(m, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[0], 1.0);
  EXPECT_DOUBLE_EQ(rgb[1], 0.0);
  EXPECT_DOUBLE_EQ(rgb[2], 0.0);
  ASSERT_TRUE(cw::GetPartColor(m, 1, rgb));
  EXPECT_DOUBLE_EQ(rgb[0], 0.25);
  EXPECT_DOUBLE_EQ(rgb[1], 0.5);
  EXPECT_DOUBLE_EQ(rgb[2], 0.75);
  EXPECT_FALSE(cw::GetPartColor(m, 2, rgb));
}

TEST(ObjReader, MissingMaterialLibraryIsAWarning)
{
  cwtest::TempDir dir;
  const std::string obj =
    "mtllib nowhere.mtl\n" + std::string(kCubeVertices) + "usemtl red\nf 1 2 3\n";
  cw::Diagnostics diag;
  Model m = Read(cwtest::WriteText(dir.File("a.obj"), obj), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(m), 1u);
  double rgb[3];
  EXPECT_FALSE(cw::GetPartColor(m, 0, rgb));
  bool warned = false;
  for (const auto& w : diag.Warnings)
  {
    warned = warned || w.find("nowhere.mtl") != std::string::npos;
  }
  EXPECT_TRUE(warned);
}

TEST(ObjReader, ErrorsNameTheLine)
{
  cwtest::TempDir dir;
  // Line 11 refers to vertex 9 of 8.
  std::string e = ReadError(cwtest::WriteText(
    dir.File("range.obj"), std::string("# x\ng top\n") + kCubeVertices + "f 1 2 9\n"));
  EXPECT_NE(e.find("line 11"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 9"), std::string::npos) << e;
  EXPECT_NE(e.find("top"), std::string::npos) << e; // the part

  e = ReadError(cwtest::WriteText(dir.File("neg.obj"), std::string(kCubeVertices) + "f -9 1 2\n"));
  EXPECT_NE(e.find("line 9"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("zero.obj"), std::string(kCubeVertices) + "f 0 1 2\n"));
  EXPECT_NE(e.find("line 9"), std::string::npos) << e;
  EXPECT_NE(e.find("vertex 0"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("num.obj"), "v 0 0 0\nv 1 0 0\nv 0 1.5x 0\nf 1 2 3\n"));
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("1.5x"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("nan.obj"), "v 0 0 0\nv 1 0 0\nv 0 nan 0\nf 1 2 3\n"));
  EXPECT_NE(e.find("non-finite coordinate at line 3"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("inf.obj"), "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n"));
  EXPECT_NE(e.find("non-finite coordinate at line 2"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("few.obj"), "v 0 0\nf 1 1 1\n"));
  EXPECT_NE(e.find("line 1"), std::string::npos) << e;

  e =
    ReadError(cwtest::WriteText(dir.File("slash.obj"), std::string(kCubeVertices) + "f 1/a 2 3\n"));
  EXPECT_NE(e.find("line 9"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("bin.obj"), std::string("v 0 0 0\n\0\x01\x02", 11)));
  EXPECT_NE(e.find("binary"), std::string::npos) << e;

  // No faces at all: ReadModel has no part.
  EXPECT_FALSE(ReadError(cwtest::WriteText(dir.File("nofaces.obj"), kCubeVertices)).empty());
}

// ---------------------------------------------------------------------------------------------
// OFF

const char* const kCubeOff = "OFF\n"
                             "# a unit cube\n"
                             "8 6 12\n"
                             "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                             "0 0 1\n1 0 1\n1 1 1\n0 1 1   # comment after a vertex\n"
                             "4 0 3 2 1\n"
                             "4 0 1 5 4\n"
                             "4 1 2 6 5\n"
                             "4 2 3 7 6\n"
                             "4 3 0 4 7\n"
                             "4 4 5 6 7\n";

TEST(OffReader, CubeExactCounts)
{
  cwtest::TempDir dir;
  Model m = Read(cwtest::WriteText(dir.File("cube.off"), kCubeOff));
  ASSERT_EQ(cw::GetNumberOfParts(m), 1u);
  EXPECT_EQ(cw::GetPartName(m, 0), "cube");
  vtkPolyData* mesh = cw::GetPartMesh(m, 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), 8);
  EXPECT_EQ(mesh->GetNumberOfPolys(), 12);
  ExpectBounds(mesh, { 0, 1, 0, 1, 0, 1 });
  EXPECT_NEAR(SignedVolume(mesh), 1.0, 1e-12);
}

TEST(OffReader, KeywordAndCountsOnOneLine)
{
  cwtest::TempDir dir;
  std::string off = kCubeOff;
  off.replace(0, off.find("0 0 0\n"), "OFF 8 6 0\n");
  Model m = Read(cwtest::WriteText(dir.File("joined.off"), off));
  EXPECT_EQ(cw::GetPartMesh(m, 0)->GetNumberOfPoints(), 8);
  EXPECT_EQ(cw::GetNumberOfTriangles(m), 12);
}

TEST(OffReader, CoffVertexColours)
{
  cwtest::TempDir dir;
  // Float colours 0..1, scaled to bytes (0.5 -> 128).
  const char* coff = "COFF\n4 1 0\n"
                     "0 0 0 1 0 0 1\n"
                     "1 0 0 0 0.5 0 1\n"
                     "0 1 0 0 0 1 1\n"
                     "0 0 1 0.25 0.5 1 0.5\n"
                     "4 0 1 2 3\n";
  Model m = Read(cwtest::WriteText(dir.File("c.off"), coff));
  auto* colors =
    vtkUnsignedCharArray::SafeDownCast(cw::GetPartMesh(m, 0)->GetPointData()->GetArray("Colors"));
  ASSERT_NE(colors, nullptr);
  ASSERT_EQ(colors->GetNumberOfComponents(), 3);
  ASSERT_EQ(colors->GetNumberOfTuples(), 4);
  const unsigned char expected[4][3] = { { 255, 0, 0 }, { 0, 128, 0 }, { 0, 0, 255 },
    { 64, 128, 255 } };
  for (int i = 0; i < 4; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(colors->GetTypedComponent(i, k), expected[i][k]) << i << " " << k;
    }
  }

  // Integer colours 0..255 are kept as they are.
  const char* bytes = "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 200 0 255\n0 1 0 0 0 7 255\n"
                      "3 0 1 2\n";
  Model m2 = Read(cwtest::WriteText(dir.File("b.off"), bytes));
  auto* c2 =
    vtkUnsignedCharArray::SafeDownCast(cw::GetPartMesh(m2, 0)->GetPointData()->GetArray("Colors"));
  ASSERT_NE(c2, nullptr);
  EXPECT_EQ(c2->GetTypedComponent(0, 0), 255);
  EXPECT_EQ(c2->GetTypedComponent(1, 1), 200);
  EXPECT_EQ(c2->GetTypedComponent(2, 2), 7);
}

TEST(OffReader, SharedFaceColourIsThePartColour)
{
  cwtest::TempDir dir;
  const char* off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3 255 0 0\n";
  Model m = Read(cwtest::WriteText(dir.File("f.off"), off));
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(m, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[0], 1.0);
  EXPECT_DOUBLE_EQ(rgb[1], 0.0);
}

TEST(OffReader, TruncatedAndHugeCounts)
{
  cwtest::TempDir dir;
  std::string e = ReadError(
    cwtest::WriteText(dir.File("t.off"), "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n"));
  EXPECT_NE(e.find("truncated: expected 8 vertices, found 5"), std::string::npos) << e;

  // A corrupt count must fail at once, without allocating for two billion vertices (under
  // AddressSanitizer such an allocation aborts the test).
  const auto start = std::chrono::steady_clock::now();
  e = ReadError(cwtest::WriteText(dir.File("huge.off"), "OFF\n2000000000 1 0\n"));
  EXPECT_NE(e.find("truncated: expected 2000000000 vertices, found 0"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(
    dir.File("hugef.off"), "OFF\n3 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  // Over the default triangle cap (cwResourceLimits.h): refused from the header count.
  EXPECT_NE(e.find("2000000000 triangles or more, over the triangle cap"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(
    dir.File("hugen.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n"));
  EXPECT_NE(e.find("face 0"), std::string::npos) << e;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
}

TEST(OffReader, ErrorsNameTheFaceAndLine)
{
  cwtest::TempDir dir;
  std::string e = ReadError(cwtest::WriteText(
    dir.File("r.off"), "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 4\n"));
  EXPECT_NE(e.find("face 1 refers to vertex 4"), std::string::npos) << e;
  EXPECT_NE(e.find("line 8"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("m.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 x 0\n3 0 1 2\n"));
  EXPECT_NE(e.find("line 5"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(dir.File("n.off"), "OFF\n-3 1 0\n"));
  EXPECT_NE(e.find("negative"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(dir.File("h.off"), "PLY\n3 1 0\n"));
  EXPECT_NE(e.find("not an OFF file"), std::string::npos) << e;
  e =
    ReadError(cwtest::WriteText(dir.File("c.off"), "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_NE(e.find("colour"), std::string::npos) << e;
}

// ---------------------------------------------------------------------------------------------
// VRML 2.0

// Tri: scaled by 2, turned 90 degrees about z, then moved by (10, 0, 0):
//   (1,0,0) -> (10,2,0); (0,1,0) -> (8,0,0); (0,0,1) -> (10,0,2).
// The unnamed quad takes its name from the nearest DEF'd grouping node, Outer.
const char* const kNestedWrl = "#VRML V2.0 utf8\n"
                               "# two shapes under nested transforms\n"
                               "WorldInfo { title \"test\" info [ \"a\", \"b\" ] }\n"
                               "DEF Outer Transform {\n"
                               "  translation 10 0 0\n"
                               "  children [\n"
                               "    DEF Inner Transform {\n"
                               "      rotation 0 0 1 1.5707963267948966\n"
                               "      scale 2 2 2\n"
                               "      children [\n"
                               "        DEF Tri Shape {\n"
                               "          appearance Appearance {\n"
                               "            material Material { diffuseColor 1 0 0 }\n"
                               "          }\n"
                               "          geometry IndexedFaceSet {\n"
                               "            coord Coordinate { point [ 1 0 0, 0 1 0, 0 0 1 ] }\n"
                               "            coordIndex [ 0, 1, 2, -1 ]\n"
                               "            solid FALSE ccw TRUE\n"
                               "          }\n"
                               "        }\n"
                               "      ]\n"
                               "    }\n"
                               "    Shape {\n"
                               "      geometry IndexedFaceSet {\n"
                               "        coord Coordinate { point [ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ] }\n"
                               "        coordIndex [ 0 1 2 3 ]\n"
                               "      }\n"
                               "    }\n"
                               "  ]\n"
                               "}\n";

TEST(VrmlReader, NestedTransformsNamesColours)
{
  cwtest::TempDir dir;
  Model m = Read(cwtest::WriteText(dir.File("scene.wrl"), kNestedWrl));
  ASSERT_EQ(cw::GetNumberOfParts(m), 2u);
  EXPECT_EQ(cw::GetPartName(m, 0), "Tri");
  EXPECT_EQ(cw::GetPartName(m, 1), "Outer");
  vtkPolyData* tri = cw::GetPartMesh(m, 0);
  ASSERT_EQ(tri->GetNumberOfPoints(), 3);
  double p[3];
  tri->GetPoint(0, p);
  EXPECT_NEAR(p[0], 10, 1e-12);
  EXPECT_NEAR(p[1], 2, 1e-12);
  EXPECT_NEAR(p[2], 0, 1e-12);
  tri->GetPoint(1, p);
  EXPECT_NEAR(p[0], 8, 1e-12);
  EXPECT_NEAR(p[1], 0, 1e-12);
  EXPECT_NEAR(p[2], 0, 1e-12);
  tri->GetPoint(2, p);
  EXPECT_NEAR(p[0], 10, 1e-12);
  EXPECT_NEAR(p[1], 0, 1e-12);
  EXPECT_NEAR(p[2], 2, 1e-12);
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(m, 0, rgb));
  EXPECT_EQ(rgb[0], 1.0);
  EXPECT_EQ(rgb[1], 0.0);
  EXPECT_FALSE(cw::GetPartColor(m, 1, rgb)); // no Material
  EXPECT_EQ(cw::GetPartGroups(m, 0), (std::vector<std::string>{ "Outer", "Inner" }));
  EXPECT_EQ(cw::GetPartGroups(m, 1), (std::vector<std::string>{ "Outer" }));

  vtkPolyData* quad = cw::GetPartMesh(m, 1);
  EXPECT_EQ(quad->GetNumberOfPolys(), 2);
  ExpectBounds(quad, { 10, 11, 0, 1, 0, 0 });
}

TEST(VrmlReader, CenterAndScaleOrientation)
{
  cwtest::TempDir dir;
  // center (1,0,0), 90 degrees about z: (2,0,0) -> (1,1,0), (2,1,0) -> (0,1,0), (2,0,1) -> (1,1,1).
  // scale 2 1 1 along x turned 90 degrees about z doubles y: (0,1,0) -> (0,2,0).
  const char* wrl =
    "#VRML V2.0 utf8\n"
    "Transform { center 1 0 0 rotation 0 0 1 1.5707963267948966 children [\n"
    " DEF A Shape { geometry IndexedFaceSet {\n"
    "  coord Coordinate { point [ 2 0 0, 2 1 0, 2 0 1 ] } coordIndex [ 0 1 2 ] } }\n"
    "] }\n"
    "Transform { scale 2 1 1 scaleOrientation 0 0 1 1.5707963267948966 children\n"
    " DEF B Shape { geometry IndexedFaceSet {\n"
    "  coord Coordinate { point [ 1 0 0, 0 1 0, 0 0 1 ] } coordIndex [ 0 1 2 ] } }\n"
    "}\n";
  Model m = Read(cwtest::WriteText(dir.File("c.wrl"), wrl));
  ASSERT_EQ(cw::GetNumberOfParts(m), 2u);
  vtkPolyData* a = cw::GetPartMesh(m, 0);
  EXPECT_TRUE(HasPoint(a, 1, 1, 0));
  EXPECT_TRUE(HasPoint(a, 0, 1, 0));
  EXPECT_TRUE(HasPoint(a, 1, 1, 1));
  vtkPolyData* b = cw::GetPartMesh(m, 1);
  EXPECT_TRUE(HasPoint(b, 1, 0, 0));
  EXPECT_TRUE(HasPoint(b, 0, 2, 0));
  EXPECT_TRUE(HasPoint(b, 0, 0, 1));
  EXPECT_TRUE(cw::GetPartGroups(m, 0).empty()); // the Transforms are not DEF'd
}

TEST(VrmlReader, UseInstancesWithTheirOwnTransform)
{
  cwtest::TempDir dir;
  const char* wrl =
    "#VRML V2.0 utf8\n"
    "DEF S Shape {\n"
    "  appearance Appearance { material Material { diffuseColor 0 0 1 } }\n"
    "  geometry IndexedFaceSet { coord DEF C Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
    "    coordIndex [ 0 1 2 -1 ] }\n"
    "}\n"
    "Transform { translation 0 0 5 children [ USE S ] }\n"
    "Shape { geometry IndexedFaceSet { coord USE C coordIndex [ 2 1 0 ] } }\n";
  Model m = Read(cwtest::WriteText(dir.File("u.wrl"), wrl));
  ASSERT_EQ(cw::GetNumberOfParts(m), 3u);
  EXPECT_EQ(cw::GetPartName(m, 0), "S");
  EXPECT_EQ(cw::GetPartName(m, 1), "S_2");
  EXPECT_EQ(cw::GetPartName(m, 2), "part_3");
  ExpectBounds(cw::GetPartMesh(m, 0), { 0, 1, 0, 1, 0, 0 });
  ExpectBounds(cw::GetPartMesh(m, 1), { 0, 1, 0, 1, 5, 5 });
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(m, 1, rgb));
  EXPECT_EQ(rgb[2], 1.0);
}

TEST(VrmlReader, BoxIsOutwardEvenUnderAMirror)
{
  cwtest::TempDir dir;
  const char* wrl =
    "#VRML V2.0 utf8\n"
    "DEF Plain Shape { geometry Box { size 2 4 6 } }\n"
    "Transform { scale -1 1 1 children DEF Mirrored Shape { geometry Box { size 2 4 6 } } }\n"
    "Transform { scale -1 1 1 children DEF Cw Shape { geometry IndexedFaceSet {\n"
    "  coord Coordinate { point [0 0 0, 1 0 0, 0 1 0, 0 0 1] }\n"
    "  ccw FALSE coordIndex [0 1 2 -1 0 3 1 -1 0 2 3 -1 1 3 2 -1] } } }\n";
  Model m = Read(cwtest::WriteText(dir.File("b.wrl"), wrl));
  ASSERT_EQ(cw::GetNumberOfParts(m), 3u);
  for (unsigned int i = 0; i < 2; ++i)
  {
    vtkPolyData* box = cw::GetPartMesh(m, i);
    EXPECT_EQ(box->GetNumberOfPolys(), 12);
    ExpectBounds(box, { -1, 1, -2, 2, -3, 3 });
    EXPECT_NEAR(SignedVolume(box), 48.0, 1e-9) << cw::GetPartName(m, i);
  }
  // A tetrahedron wound clockwise (ccw FALSE) seen through a mirror: outward again.
  EXPECT_NEAR(SignedVolume(cw::GetPartMesh(m, 2)), 1.0 / 6.0, 1e-12);
}

TEST(VrmlReader, SkipsProtosRoutesAndUnknownNodes)
{
  cwtest::TempDir dir;
  const char* wrl =
    "#VRML V2.0 utf8\n"
    "PROTO Arrow [ field SFVec3f where 0 0 0 eventIn SFBool go ] {\n"
    "  Transform { translation IS where children [ Shape { geometry Box { } } ] } }\n"
    "EXTERNPROTO Far [ field SFFloat x ] [ \"far.wrl#Far\", \"http://x/far.wrl\" ]\n"
    "Arrow { where 1 2 3 }\n"
    "DEF T TimeSensor { loop TRUE }\n"
    "Viewpoint { position 0 0 10 description \"front { [ view\" }\n"
    "Switch { whichChoice 1 choice [ Shape { geometry Box { } } DEF Chosen Shape {\n"
    "  geometry IndexedFaceSet { coord Coordinate { point [0 0 0 1 0 0 0 1 0] } coordIndex [0 1 2] "
    "}\n"
    "} ] }\n"
    "LOD { range [ 10 ] level [ DEF Near Shape { geometry Box { size 1 1 1 } } Shape { } ] }\n"
    "Shape { geometry Sphere { radius 3 } }\n"
    "Anchor { url \"x.wrl\" children [ Collision { collide FALSE children [ Billboard {\n"
    "  children [ DEF Deep Shape { geometry Box { } } ] } ] } ] }\n"
    "Script { field SFNode n USE T eventIn SFTime t url \"javascript: function t() {}\" }\n"
    "ROUTE T.cycleTime TO T.set_startTime\n";
  cw::Diagnostics diag;
  Model m = Read(cwtest::WriteText(dir.File("p.wrl"), wrl), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(m), 3u);
  EXPECT_EQ(cw::GetPartName(m, 0), "Chosen");
  EXPECT_EQ(cw::GetPartName(m, 1), "Near");
  EXPECT_EQ(cw::GetPartName(m, 2), "Deep");
  bool sphere = false, proto = false;
  for (const auto& w : diag.Warnings)
  {
    sphere = sphere || w.find("Sphere is not supported") != std::string::npos;
    proto = proto || w.find("PROTO") != std::string::npos;
  }
  EXPECT_TRUE(sphere);
  EXPECT_TRUE(proto);
}

TEST(VrmlReader, ErrorsNameTheLine)
{
  cwtest::TempDir dir;
  std::string e =
    ReadError(cwtest::WriteText(dir.File("v1.wrl"), "#VRML V1.0 ascii\nSeparator { }\n"));
  EXPECT_NE(e.find("VRML 1.0 is not supported, convert to 2.0"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(dir.File("none.wrl"), "solid x\n"));
  EXPECT_NE(e.find("not a VRML 2.0 file"), std::string::npos) << e;

  e = ReadError(cwtest::WriteText(dir.File("range.wrl"),
    "#VRML V2.0 utf8\nShape { geometry IndexedFaceSet {\n"
    "  coord Coordinate { point [ 0 0 0, 1 0 0, 0 1 0 ] }\n"
    "  coordIndex [ 0 1 3 ] } }\n"));
  EXPECT_NE(e.find("line 4"), std::string::npos) << e;
  EXPECT_NE(e.find("refers to point 3"), std::string::npos) << e;

  e =
    ReadError(cwtest::WriteText(dir.File("trunc.wrl"), "#VRML V2.0 utf8\nGroup {\n children [\n"));
  EXPECT_NE(e.find("end of the file"), std::string::npos) << e;
  e = ReadError(
    cwtest::WriteText(dir.File("use.wrl"), "#VRML V2.0 utf8\nGroup {\n children USE X }\n"));
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(
    dir.File("vec.wrl"), "#VRML V2.0 utf8\n\nTransform { translation 1 2 children [] }\n"));
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  EXPECT_NE(e.find("translation needs 3 numbers"), std::string::npos) << e;
  e = ReadError(cwtest::WriteText(
    dir.File("num.wrl"), "#VRML V2.0 utf8\nTransform {\n translation 1 2 3x }\n"));
  EXPECT_NE(e.find("line 3"), std::string::npos) << e;
  e = ReadError(
    cwtest::WriteText(dir.File("str.wrl"), "#VRML V2.0 utf8\nWorldInfo { title \"abc }\n"));
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
}

TEST(VrmlReader, DepthAndUseExpansionAreBounded)
{
  cwtest::TempDir dir;
  std::string deep = "#VRML V2.0 utf8\n";
  for (int i = 0; i < 5000; ++i)
  {
    deep += "Group { children [ ";
  }
  std::string e = ReadError(cwtest::WriteText(dir.File("deep.wrl"), deep));
  EXPECT_NE(e.find("deeper than 256"), std::string::npos) << e;

  // Each level USEs the previous one twice: 2^40 instances if nothing stopped it.
  std::string wide = "#VRML V2.0 utf8\nDEF G0 Group { }\n";
  for (int i = 1; i <= 40; ++i)
  {
    wide += "DEF G" + std::to_string(i) + " Group { children [ USE G" + std::to_string(i - 1) +
      " USE G" + std::to_string(i - 1) + " ] }\n";
  }
  e = ReadError(cwtest::WriteText(dir.File("wide.wrl"), wide));
  EXPECT_NE(e.find("USE expands"), std::string::npos) << e;

  // USE chains deeper than the limit (each file level shallow).
  std::string chain = "#VRML V2.0 utf8\nDEF G0 Group { }\n";
  for (int i = 1; i <= 300; ++i)
  {
    chain +=
      "DEF G" + std::to_string(i) + " Group { children USE G" + std::to_string(i - 1) + " }\n";
  }
  e = ReadError(cwtest::WriteText(dir.File("chain.wrl"), chain));
  EXPECT_NE(e.find("deeper than 256"), std::string::npos) << e;
}

// ---------------------------------------------------------------------------------------------
// Garbage and truncation: InputError or a valid model, never a crash, hang or other exception.

void ExpectInputErrorOrModel(const std::string& path, const std::string& what)
{
  try
  {
    Model m = cw::ReadModel(path);
    ASSERT_GT(cw::GetNumberOfParts(m), 0u) << what;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(m); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(m, i);
      ASSERT_NE(mesh, nullptr) << what;
      ASSERT_GT(mesh->GetNumberOfPolys(), 0) << what;
    }
  }
  catch (const cw::InputError&)
  {
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << what << ": not an InputError: " << e.what();
  }
}

const char* const kOffWithColours = "COFF\n4 2 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n1 1 0 0 0 1 1\n"
                                    "0 1 0 1 1 1 1\n3 0 1 2 1 0 0\n3 0 2 3\n";

TEST(TextFormats, RandomBytes)
{
  cwtest::TempDir dir;
  std::mt19937 rng(20240611);
  const std::vector<std::pair<std::string, std::string>> prefixes = { { ".obj", "" },
    { ".obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n" }, { ".off", "" }, { ".off", "OFF\n" }, { ".wrl", "" },
    { ".wrl", "#VRML V2.0 utf8\n" } };
  for (const auto& [ext, prefix] : prefixes)
  {
    for (int trial = 0; trial < 150; ++trial)
    {
      std::string bytes = prefix;
      const size_t n = rng() % 600;
      for (size_t k = 0; k < n; ++k)
      {
        // Half the trials stay printable, so the parsers get past their first check.
        bytes += trial % 2 ? static_cast<char>(rng() % 256) : static_cast<char>(9 + rng() % 118);
      }
      const std::string path = dir.File("g" + std::to_string(trial) + ext);
      cwtest::WriteText(path, bytes);
      ExpectInputErrorOrModel(path, ext + " trial " + std::to_string(trial));
    }
  }
}

TEST(TextFormats, RandomTokens)
{
  // Token soup from each format's own vocabulary reaches deep into the parsers.
  cwtest::TempDir dir;
  std::mt19937 rng(7);
  const std::vector<std::string> wrl = { "{", "}", "[", "]", "DEF", "USE", "A", "B", "Transform",
    "Group", "Shape", "Switch", "LOD", "children", "choice", "whichChoice", "level", "geometry",
    "appearance", "Appearance", "material", "Material", "diffuseColor", "IndexedFaceSet", "Box",
    "size", "coord", "Coordinate", "point", "coordIndex", "ccw", "translation", "rotation", "scale",
    "center", "scaleOrientation", "0", "1", "-1", "2.5", "1e40", "nan", "TRUE", "FALSE", "NULL",
    "\"s\"", "PROTO", "EXTERNPROTO", "ROUTE", "TO", "IS", "#c\n", "\n", "," };
  const std::vector<std::string> obj = { "v", "f", "o", "g", "usemtl", "mtllib", "vt", "vn", "1",
    "2", "3", "-1", "-4", "0", "1/2", "1//3", "1/2/3", "/", "0.5", "x", "\n", "\n", "\n", "#",
    "\\\n" };
  const std::vector<std::string> off = { "OFF", "COFF", "NOFF", "3", "4", "0", "1", "2", "-1",
    "0.5", "255", "\n", "\n", "#", "9999999999" };
  const std::vector<std::tuple<std::string, std::string, const std::vector<std::string>*>> sets = {
    { ".wrl", "#VRML V2.0 utf8\n", &wrl }, { ".obj", "", &obj }, { ".off", "", &off }
  };
  for (const auto& [ext, header, vocab] : sets)
  {
    for (int trial = 0; trial < 300; ++trial)
    {
      std::string text = header;
      const size_t n = 1 + rng() % 200;
      for (size_t k = 0; k < n; ++k)
      {
        text += (*vocab)[rng() % vocab->size()];
        text += ' ';
      }
      const std::string path = dir.File("t" + std::to_string(trial) + ext);
      cwtest::WriteText(path, text);
      ExpectInputErrorOrModel(path, ext + " token trial " + std::to_string(trial));
    }
  }
}

TEST(TextFormats, RandomEditsOfValidFiles)
{
  // A few random cuts, copies and byte changes of a valid file: mostly near-valid input,
  // which gets past the first checks and into transforms, USE and index validation.
  cwtest::TempDir dir;
  std::mt19937 rng(99);
  static const char kBytes[] = "{}[]-01 9\n#\"/,.eE";
  const std::vector<std::pair<std::string, std::string>> files = { { ".wrl", kNestedWrl },
    { ".obj", kCubeObj }, { ".off", kCubeOff }, { ".off", kOffWithColours } };
  for (const auto& [ext, original] : files)
  {
    for (int trial = 0; trial < 300; ++trial)
    {
      std::string text = original;
      for (int edit = 1 + rng() % 3; edit > 0 && !text.empty(); --edit)
      {
        const size_t at = rng() % text.size();
        const size_t len = 1 + rng() % 20;
        switch (rng() % 3)
        {
          case 0:
            text.erase(at, len);
            break;
          case 1:
            text.insert(at, text.substr(rng() % text.size(), len));
            break;
          default:
            text[at] = kBytes[rng() % sizeof(kBytes)]; // the final NUL too, deliberately
            break;
        }
      }
      const std::string path = dir.File("e" + std::to_string(trial) + ext);
      cwtest::WriteText(path, text);
      ExpectInputErrorOrModel(path, ext + " edit trial " + std::to_string(trial) + ":\n" + text);
    }
  }
}

TEST(TextFormats, TruncatedAtEveryByte)
{
  cwtest::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> files = { { ".wrl", kNestedWrl },
    { ".obj", kCubeObj }, { ".off", kCubeOff }, { ".off", kOffWithColours } };
  int valid = 0;
  for (const auto& [ext, text] : files)
  {
    for (size_t cut = 0; cut <= text.size(); ++cut)
    {
      const std::string path = dir.File("cut" + ext);
      cwtest::WriteText(path, text.substr(0, cut));
      try
      {
        Model m = cw::ReadModel(path);
        EXPECT_GT(cw::GetNumberOfTriangles(m), 0);
        ++valid;
      }
      catch (const cw::InputError&)
      {
      }
      catch (const std::exception& e)
      {
        ADD_FAILURE() << ext << " cut at " << cut << ": " << e.what();
      }
    }
  }
  EXPECT_GT(valid, 4); // at least each whole file reads
}

// ---------------------------------------------------------------------------------------------
// OBJ writer

vtkSmartPointer<vtkPolyData> Tetrahedron(double shift, int type)
{
  vtkNew<vtkPoints> points;
  points->SetDataType(type);
  const double p[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const auto& q : p)
  {
    points->InsertNextPoint(q[0] + shift, q[1] * 0.1 + shift, q[2] / 3.0 + 1e-7);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> tris;
  const vtkIdType t[4][3] = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };
  for (const auto& c : t)
  {
    tris->InsertNextCell(3, c);
  }
  mesh->SetPolys(tris);
  return mesh;
}

TEST(ObjWriter, RoundTrip)
{
  cwtest::TempDir dir;
  std::vector<cw::RawPart> parts(3);
  parts[0].Name = "left bone";
  parts[0].Mesh = Tetrahedron(-123.456789, VTK_DOUBLE);
  parts[0].HasColor = true;
  parts[0].Color = { { 0.1, 0.2, 0.3 } };
  parts[1].Name = "no colour";
  parts[1].Mesh = Tetrahedron(5.0, VTK_FLOAT);
  parts[2].Name = "right";
  parts[2].Mesh = Tetrahedron(1e4, VTK_DOUBLE);
  parts[2].HasColor = true;
  parts[2].Color = { { 1.0, 0.5, 0.0 } };
  Model model = cw::BuildModel(parts);

  const std::string path = dir.File("model out.obj");
  cw::WriteModel(model, path);
  EXPECT_TRUE(std::filesystem::exists(dir.File("model out.mtl")));
  cw::Diagnostics diag;
  Model back = cw::ReadModel(path, &diag);
  EXPECT_TRUE(diag.Warnings.empty()) << diag.Warnings.front();
  ASSERT_EQ(cw::GetNumberOfParts(back), 3u);
  for (unsigned int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(cw::GetPartName(back, i), parts[i].Name);
    vtkPolyData* a = cw::GetPartMesh(model, i);
    vtkPolyData* b = cw::GetPartMesh(back, i);
    ASSERT_EQ(b->GetNumberOfPoints(), a->GetNumberOfPoints());
    EXPECT_EQ(b->GetNumberOfPolys(), a->GetNumberOfPolys());
    for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
    {
      double pa[3], pb[3];
      a->GetPoint(p, pa);
      b->GetPoint(p, pb);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(pb[k], pa[k], 1e-6 * std::max(1.0, std::abs(pa[k]))) << i << " " << p;
      }
    }
    double ca[3], cb[3];
    const bool hasA = cw::GetPartColor(model, i, ca);
    ASSERT_EQ(cw::GetPartColor(back, i, cb), hasA) << i;
    for (int k = 0; hasA && k < 3; ++k)
    {
      EXPECT_DOUBLE_EQ(cb[k], ca[k]);
    }
    EXPECT_NEAR(SignedVolume(b), SignedVolume(a), 1e-6);
  }
  // Double points come back exactly (shortest round-trip formatting).
  double p0[3], q0[3];
  cw::GetPartMesh(model, 0)->GetPoint(1, p0);
  cw::GetPartMesh(back, 0)->GetPoint(1, q0);
  EXPECT_EQ(p0[0], q0[0]);
  EXPECT_EQ(p0[2], q0[2]);
}

TEST(ObjWriter, NoColoursNoMaterialLibrary)
{
  cwtest::TempDir dir;
  std::vector<cw::RawPart> parts(1);
  parts[0].Name = "only";
  parts[0].Mesh = Tetrahedron(0, VTK_DOUBLE);
  const std::string path = dir.File("plain.obj");
  cw::WriteObj(cw::BuildModel(parts), path);
  EXPECT_FALSE(std::filesystem::exists(dir.File("plain.mtl")));
  const std::string text = cwtest::ReadText(path);
  EXPECT_EQ(text.find("mtllib"), std::string::npos);
  EXPECT_NE(text.find("o only\n"), std::string::npos);
  EXPECT_NE(text.find("\nf 1 3 2\n"), std::string::npos);
  EXPECT_EQ(cw::GetNumberOfTriangles(cw::ReadModel(path)), 4);
}

// ---------------------------------------------------------------------------------------------
// Shared data: the BodyParts3D skull

TEST(SharedData, SkullObjsOneByOne)
{
  CW_REQUIRE_SHARED(folder, "skull-bodyparts3d");
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    if (entry.path().extension() == ".obj")
    {
      files.push_back(entry.path().string());
    }
  }
  ASSERT_EQ(files.size(), 23u);
  vtkIdType total = 0;
  for (const auto& file : files)
  {
    // BodyParts3D files hold one group, "grp1", of triangles: the part takes the file's name
    // and has one triangle per "f" line (the small bones have a few hundred, the parietals
    // several thousand).
    const std::string text = cwtest::ReadText(file);
    vtkIdType faces = 0;
    for (size_t at = text.find("\nf "); at != std::string::npos; at = text.find("\nf ", at + 1))
    {
      ++faces;
    }
    cw::Diagnostics diag;
    Model m = cw::ReadModel(file, &diag);
    ASSERT_EQ(cw::GetNumberOfParts(m), 1u) << file;
    EXPECT_EQ(cw::GetPartName(m, 0), cw::PartNameFromPath(file)) << file;
    EXPECT_GT(faces, 200) << file;
    EXPECT_EQ(cw::GetNumberOfTriangles(m), faces) << file;
    EXPECT_TRUE(diag.Warnings.empty()) << file << ": " << diag.Warnings.front();
    // Each file's header states its bounds, "# Bounds(mm): (x0,y0,z0)-(x1,y1,z1)", of the
    // full-resolution mesh the file was reduced from: they agree to within a mm.
    double e[6];
    const size_t at = text.find("Bounds(mm): (");
    ASSERT_NE(at, std::string::npos) << file;
    ASSERT_EQ(std::sscanf(text.c_str() + at, "Bounds(mm): (%lf,%lf,%lf)-(%lf,%lf,%lf)", &e[0],
                &e[2], &e[4], &e[1], &e[3], &e[5]),
      6)
      << file;
    const auto b = Bounds(cw::GetPartMesh(m, 0));
    for (int k = 0; k < 6; ++k)
    {
      EXPECT_NEAR(b[k], e[k], 1.0) << file << " bound " << k;
    }
    total += faces;
  }
  EXPECT_EQ(total, 67914); // the f lines of all 23 files
}

TEST(SharedData, SkullFolderAsAModel)
{
  CW_REQUIRE_SHARED(folder, "skull-bodyparts3d");
  Model m = cw::ReadModel(folder);
  ASSERT_EQ(cw::GetNumberOfParts(m), 23u);
  std::set<std::string> stems, names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
  {
    stems.insert(entry.path().stem().string());
  }
  for (unsigned int i = 0; i < cw::GetNumberOfParts(m); ++i)
  {
    names.insert(cw::GetPartName(m, i));
  }
  EXPECT_EQ(names, stems);
  EXPECT_NE(cw::FindPart(m, "FJ699_BP62994_FMA52748_Mandible"), -1);
  EXPECT_EQ(cw::GetNumberOfTriangles(m), 67914); // as file by file
}

} // namespace

TEST(ObjNaming, OneGroupTakesTheFileNameButObjectsKeepTheirs)
{
  cwtest::TempDir dir;
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  auto name = [&](const std::string& file, const std::string& text)
  { return cw::GetPartName(cw::ReadModel(cwtest::WriteText(dir.File(file), text)), 0); };
  EXPECT_EQ(name("mandible.obj", tri + "g grp1\nf 1 2 3\n"), "mandible");
  EXPECT_EQ(name("single.obj", tri + "o Mandible\nf 1 2 3\n"), "Mandible");
  EXPECT_EQ(name("bare.obj", tri + "f 1 2 3\n"), "bare");
  auto two = cw::ReadModel(
    cwtest::WriteText(dir.File("two.obj"), tri + "g left\nf 1 2 3\ng right\nf 1 3 2\n"));
  EXPECT_EQ(cw::GetPartName(two, 0), "left");
  EXPECT_EQ(cw::GetPartName(two, 1), "right");
}
