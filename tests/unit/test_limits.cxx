// Resource limits and cancellation (issue 11, item 3): every hand-written reader refuses a
// small synthetic file whose header claims more triangles than a low cap, naming the file and
// the cap, before allocating; the file size and grid caps; the defaults let the bundled
// sample through; a set cancel flag stops reading, rigging and the cut with cw::Cancelled.
#include "cwCut.h"
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwResourceLimits.h"
#include "cwRigModel.h"
#include "cwSsdDescriptor.h"
#include "cwTestUtil.h"

#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

namespace
{

/// Sets low caps for one test and restores the previous ones.
class LimitsGuard
{
public:
  LimitsGuard()
    : Saved(cw::Limits())
  {
  }
  ~LimitsGuard()
  {
    cw::Limits() = this->Saved;
    cw::GlobalCancel().Reset();
  }

private:
  cw::ResourceLimits Saved;
};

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
  return "";
}

void ExpectTriangleCapError(const std::string& path, const std::string& claimed)
{
  const std::string m = ReadError(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("triangle cap of 10"), std::string::npos) << m;
  EXPECT_NE(m.find(claimed), std::string::npos) << m;
  EXPECT_NE(m.find("--max-triangles"), std::string::npos) << m;
}

std::string KneeSample()
{
  return std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
}

} // namespace

TEST(ResourceLimits, ParseAndFormatSizes)
{
  EXPECT_EQ(cw::ParseSize("123"), 123u);
  EXPECT_EQ(cw::ParseSize("64K"), 64u << 10);
  EXPECT_EQ(cw::ParseSize("512m"), 512u << 20);
  EXPECT_EQ(cw::ParseSize("2GiB"), uint64_t(2) << 30);
  EXPECT_EQ(cw::ParseSize("1TB"), uint64_t(1) << 40);
  EXPECT_THROW(cw::ParseSize(""), std::invalid_argument);
  EXPECT_THROW(cw::ParseSize("12Q"), std::invalid_argument);
  EXPECT_THROW(cw::ParseSize("-5"), std::invalid_argument);
  EXPECT_THROW(cw::ParseSize("99999999999T"), std::invalid_argument);
  EXPECT_EQ(cw::FormatSize(900), "900 bytes");
  EXPECT_EQ(cw::FormatSize(uint64_t(3) << 29), "1.5 GiB");
}

TEST(ResourceLimits, DefaultsLetRealModelsThrough)
{
  const cw::ResourceLimits d;
  EXPECT_GE(d.MaxTriangles, 50000000u); // knee atlas 2.13M, engine 121k
  EXPECT_GE(d.MaxFileBytes, uint64_t(1) << 30);
  LimitsGuard guard;
  cw::Limits() = d;
  EXPECT_EQ(ReadError(KneeSample()), "");
}

TEST(ResourceLimits, BinaryStlHeaderCountOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  std::string bytes(84 + 50 * 1000, '\0');
  const uint32_t n = 1000;
  std::memcpy(&bytes[80], &n, 4);
  const std::string path = cwtest::WriteText(dir.File("claims.stl"), bytes);
  ExpectTriangleCapError(path, "1000 triangles");
}

TEST(ResourceLimits, AsciiStlCountedAsItGrows)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  std::string text = "solid s\n";
  for (int i = 0; i < 20; ++i)
  {
    text += "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 " +
      std::to_string(i) + "\nendloop\nendfacet\n";
  }
  text += "endsolid s\n";
  ExpectTriangleCapError(cwtest::WriteText(dir.File("grow.stl"), text), "11 triangles");
}

TEST(ResourceLimits, PlyFaceCountOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  // Claims a billion faces in a 150-byte file: refused by the cap, before any allocation.
  const std::string path = cwtest::WriteText(dir.File("claims.ply"),
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1000000000\nproperty list uchar int vertex_indices\n"
    "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectTriangleCapError(path, "1000000000 triangles");
}

TEST(ResourceLimits, OffHeaderCountOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  const std::string path =
    cwtest::WriteText(dir.File("claims.off"), "OFF\n3 5000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  ExpectTriangleCapError(path, "5000000 triangles");
}

TEST(ResourceLimits, ObjCountedAsItGrows)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 20; ++i)
  {
    text += "f 1 2 3\n";
  }
  ExpectTriangleCapError(cwtest::WriteText(dir.File("grow.obj"), text), "11 triangles");
}

TEST(ResourceLimits, GltfAccessorCountOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  // Three float positions (36 bytes of zeros, base64) and an index accessor that claims
  // 300000 indices its buffer does not hold: the cap speaks before the indices are read.
  const std::string zeros36 = "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA";
  const std::string path = cwtest::WriteText(dir.File("claims.gltf"),
    R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],
"buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
      zeros36 + R"("}],
"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":0,"byteLength":36}],
"accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[0,0,0]},
{"bufferView":1,"componentType":5125,"count":300000,"type":"SCALAR"}]})");
  ExpectTriangleCapError(path, "100000 triangles");
}

TEST(ResourceLimits, LegacyVtkPolygonCountOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  const std::string path = cwtest::WriteText(dir.File("claims.vtk"),
    "# vtk DataFile Version 3.0\nclaims\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
    "0 0 0 1 0 0 0 1 0\nPOLYGONS 7000000 28000000\n3 0 1 2\n");
  ExpectTriangleCapError(path, "7000000 triangles");
}

TEST(ResourceLimits, VtpNumberOfPolysOverTheCap)
{
  LimitsGuard guard;
  cw::Limits().MaxTriangles = 10;
  cwtest::TempDir dir;
  const std::string path = cwtest::WriteText(dir.File("claims.vtp"),
    R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
<PolyData><Piece NumberOfPoints="3" NumberOfPolys="800000">
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0</DataArray></Points>
<Polys><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray></Polys>
</Piece></PolyData></VTKFile>
)");
  ExpectTriangleCapError(path, "800000 triangles");
}

TEST(ResourceLimits, WholeModelCapCoversScenes)
{
  LimitsGuard guard;
  // Every VTP of the scene (about 4000 triangles each) is under 50000, the 18 together are
  // not: the scene is refused as a whole, by name.
  cw::Limits().MaxTriangles = 50000;
  std::string m = ReadError(KneeSample());
  EXPECT_NE(m.find("knee-sample.mrml: holds 71994 triangles"), std::string::npos) << m;
  // Under 4000, the first part file is refused from its NumberOfPolys.
  cw::Limits().MaxTriangles = 10;
  m = ReadError(KneeSample());
  EXPECT_NE(m.find(".vtp: holds"), std::string::npos) << m;
  EXPECT_NE(m.find("triangle cap of 10;"), std::string::npos) << m;
}

TEST(ResourceLimits, FileSizeCapCheckedBeforeReading)
{
  LimitsGuard guard;
  cw::Limits().MaxFileBytes = 100;
  cwtest::TempDir dir;
  const std::string path = cwtest::WriteText(dir.File("big.obj"), std::string(1000, '#'));
  const std::string m = ReadError(path);
  EXPECT_NE(m.find(path), std::string::npos) << m;
  EXPECT_NE(m.find("1000 bytes"), std::string::npos) << m;
  EXPECT_NE(m.find("file size cap of 100 bytes"), std::string::npos) << m;
  EXPECT_NE(m.find("--max-file-size"), std::string::npos) << m;
}

TEST(ResourceLimits, GridCapInSsdOptions)
{
  LimitsGuard guard;
  cw::Limits().MaxGridSize = 32;
  cw::SurfaceMesh mesh;
  mesh.Points = { { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 0, 1, 0 } } };
  mesh.Triangles = { { { 0, 1, 2 } } };
  cw::SsdParameters p;
  p.GridSize = 64;
  try
  {
    cw::ComputeSsdNormalization(mesh, p);
    FAIL() << "a 64 grid passed a cap of 32";
  }
  catch (const std::invalid_argument& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("SSD grid size 64"), std::string::npos) << m;
    EXPECT_NE(m.find("cap of 32"), std::string::npos) << m;
  }
  p.GridSize = 32;
  EXPECT_NO_THROW(cw::ComputeSsdNormalization(mesh, p));
}

TEST(Cancellation, ReadingStopsWithCancelled)
{
  LimitsGuard guard;
  cw::GlobalCancel().Cancel();
  EXPECT_THROW(cw::ReadModel(KneeSample()), cw::Cancelled);
  cw::GlobalCancel().Reset();
  EXPECT_NO_THROW(cw::ReadModel(KneeSample()));
}

TEST(Cancellation, RiggingStopsBetweenParts)
{
  auto model = cw::ReadModel(KneeSample());
  cw::CancelFlag flag;
  cw::RigModelOptions o;
  o.Cancel = &flag;
  unsigned int done = 0;
  // Set from another thread after the third part.
  o.Progress = [&](unsigned int i, unsigned int)
  {
    done = i;
    if (i == 3)
    {
      std::thread([&] { flag.Cancel(); }).join();
    }
  };
  try
  {
    cw::RigModel(model, "knee", o);
    FAIL() << "rigging was not cancelled";
  }
  catch (const cw::Cancelled& e)
  {
    EXPECT_STREQ(e.what(), "rigging cancelled");
  }
  EXPECT_EQ(done, 3u); // stopped right at the next part
}

TEST(Cancellation, CutStopsBeforeCorefinement)
{
  LimitsGuard guard;
  cw::GlobalCancel().Cancel();
  EXPECT_THROW(cw::CutPart(cw::TriangleMesh{}, cw::TriangleMesh{}), cw::Cancelled);
}
