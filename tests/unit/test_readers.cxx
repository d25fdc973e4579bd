// Readers built on VTK (STL, PLY, legacy VTK, VTP), the Slicer scene reader, directory
// models, and the bundled knee sample; bad input of every kind gives an InputError.
#include "cwFormatReaders.h"
#include "cwMeshInfo.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwTestUtil.h"

#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <random>

#include <sys/stat.h>

namespace
{

vtkSmartPointer<vtkPolyData> Sphere(int res = 16)
{
  vtkNew<vtkSphereSource> s;
  s->SetThetaResolution(res);
  s->SetPhiResolution(res);
  s->SetRadius(2.0);
  s->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(s->GetOutput());
  return pd;
}

std::string Write(vtkPolyData* pd, const std::string& path, bool binary = true)
{
  const std::string ext = cw::LowerExtension(path);
  if (ext == ".stl")
  {
    vtkNew<vtkSTLWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII();
    w->Write();
  }
  else if (ext == ".ply")
  {
    vtkNew<vtkPLYWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII();
    w->Write();
  }
  else if (ext == ".vtk")
  {
    vtkNew<vtkPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    binary ? w->SetFileTypeToBinary() : w->SetFileTypeToASCII();
    w->Write();
  }
  else
  {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetInputData(pd);
    w->SetFileName(path.c_str());
    binary ? w->SetDataModeToAppended() : w->SetDataModeToAscii();
    w->Write();
  }
  return path;
}

/// Asserts that reading path fails with an InputError naming the file; returns the problem.
std::string ExpectInputError(const std::string& path)
{
  try
  {
    cw::ReadModel(path);
  }
  catch (const cw::InputError& e)
  {
    EXPECT_EQ(e.File(), path) << e.what();
    EXPECT_FALSE(e.Problem().empty());
    return e.Problem();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << path << ": wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": read succeeded";
  return "";
}

/// Reading must give either a valid model or an InputError — never a crash or another error.
void ReadOrInputError(const std::string& path)
{
  try
  {
    auto model = cw::ReadModel(path);
    ASSERT_GT(cw::GetNumberOfParts(model), 0u);
  }
  catch (const cw::InputError&)
  {
  }
}

} // namespace

class VtkFormats : public ::testing::TestWithParam<std::pair<std::string, bool>>
{
};

TEST_P(VtkFormats, SphereReadsBackExactly)
{
  cwtest::TempDir dir;
  auto sphere = Sphere();
  const std::string path = Write(sphere, dir.File("ball" + GetParam().first), GetParam().second);
  cw::Diagnostics diag;
  auto model = cw::ReadModel(path, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 1u);
  EXPECT_EQ(cw::GetPartName(model, 0), "ball");
  vtkPolyData* mesh = cw::GetPartMesh(model, 0);
  EXPECT_EQ(mesh->GetNumberOfPolys(), sphere->GetNumberOfPolys());
  double b[6];
  mesh->GetBounds(b);
  EXPECT_NEAR(b[5] - b[4], 4.0, 1e-5);
  // vtkSphereSource's mesh is closed; STL loses sharing and must be merged back.
  EXPECT_TRUE(cw::IsClosedSurface(mesh));
}

INSTANTIATE_TEST_SUITE_P(Readers, VtkFormats,
  ::testing::Values(std::make_pair(".stl", true), std::make_pair(".stl", false),
    std::make_pair(".ply", true), std::make_pair(".ply", false), std::make_pair(".vtk", true),
    std::make_pair(".vtk", false), std::make_pair(".vtp", true), std::make_pair(".vtp", false)),
  [](const auto& info)
  { return info.param.first.substr(1) + (info.param.second ? "_binary" : "_ascii"); });

TEST(Readers, CorruptFilesGiveInputErrors)
{
  cwtest::TempDir dir;
  auto sphere = Sphere(8);
  for (const std::string ext : { ".stl", ".ply", ".vtk", ".vtp" })
  {
    for (bool binary : { true, false })
    {
      const std::string good = Write(sphere, dir.File(std::string("good") + ext), binary);
      const std::string bytes = cwtest::ReadText(good);
      // Truncations at many offsets.
      for (size_t cut = 0; cut < bytes.size(); cut += 1 + bytes.size() / 97)
      {
        const std::string path = dir.File("cut" + std::to_string(cut) + ext);
        cwtest::WriteText(path, bytes.substr(0, cut));
        SCOPED_TRACE(path + (binary ? " binary" : " ascii"));
        ReadOrInputError(path);
      }
    }
    // Random bytes, and the empty file.
    std::mt19937 rng(42);
    for (int trial = 0; trial < 20; ++trial)
    {
      std::string noise(64 + rng() % 4000, '\0');
      for (auto& c : noise)
      {
        c = static_cast<char>(rng());
      }
      const std::string path = dir.File("noise" + std::to_string(trial) + ext);
      cwtest::WriteText(path, noise);
      SCOPED_TRACE(path);
      ExpectInputError(path);
    }
    ExpectInputError(cwtest::WriteText(dir.File(std::string("empty") + ext), ""));
  }
}

TEST(Readers, TruncatedBinaryStlSaysSo)
{
  cwtest::TempDir dir;
  const std::string good = Write(Sphere(8), dir.File("s.stl"), true);
  const std::string bytes = cwtest::ReadText(good);
  const std::string path = cwtest::WriteText(dir.File("t.stl"), bytes.substr(0, bytes.size() - 10));
  EXPECT_NE(ExpectInputError(path).find("truncated binary STL"), std::string::npos);
}

TEST(Readers, LegacyVtkNaNAndHugeIndices)
{
  cwtest::TempDir dir;
  const std::string header = "# vtk DataFile Version 3.0\ntest\nASCII\nDATASET POLYDATA\n";
  // NaN in ASCII is a parse error; in binary files it reads, and validation must catch it.
  const std::string nanText = cwtest::WriteText(
    dir.File("nan.vtk"), header + "POINTS 3 float\n0 0 0 1 0 0 nan 1 0\nPOLYGONS 1 4\n3 0 1 2\n");
  EXPECT_NE(ExpectInputError(nanText).find("nan"), std::string::npos);
  auto sphere = Sphere(8);
  sphere->GetPoints()->SetPoint(3, 0, std::nan(""), 0);
  for (const std::string ext : { ".vtk", ".vtp", ".ply" })
  {
    const std::string nanBinary = Write(sphere, dir.File("nanbin" + ext), true);
    EXPECT_NE(
      ExpectInputError(nanBinary).find("point 3 has a non-finite coordinate"), std::string::npos)
      << ext;
  }
  const std::string hugeFile = cwtest::WriteText(dir.File("huge.vtk"),
    header + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2000000000\n");
  EXPECT_NE(ExpectInputError(hugeFile).find("refers to point 2000000000"), std::string::npos);
  const std::string noCells =
    cwtest::WriteText(dir.File("nocells.vtk"), header + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n");
  EXPECT_NE(ExpectInputError(noCells).find("no part with triangles"), std::string::npos);
  const std::string grid = cwtest::WriteText(dir.File("grid.vtk"),
    "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\n");
  EXPECT_NE(ExpectInputError(grid).find("POLYDATA"), std::string::npos);
}

TEST(Readers, PlyHeaderAnnouncingTooMuchIsRejected)
{
  cwtest::TempDir dir;
  const std::string path = cwtest::WriteText(dir.File("big.ply"),
    "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
    "property float y\nproperty float z\nelement face 1\nproperty list uchar int "
    "vertex_indices\nend_header\n\x01\x02");
  EXPECT_NE(ExpectInputError(path).find("truncated PLY"), std::string::npos);
}

TEST(Readers, UnknownExtensionAndMissingFile)
{
  cwtest::TempDir dir;
  EXPECT_NE(ExpectInputError(cwtest::WriteText(dir.File("x.3ds"), "abc")).find("unknown file type"),
    std::string::npos);
  EXPECT_NE(ExpectInputError(dir.File("absent.obj")).find("no such file"), std::string::npos);
}

TEST(Readers, DirectoryModelOnePartPerFileSorted)
{
  cwtest::TempDir dir;
  Write(Sphere(), dir.File("b_ball.vtp"));
  Write(Sphere(6), dir.File("a_ball.stl"));
  cwtest::WriteText(dir.File("notes.txt"), "not a mesh");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(dir.Path.string(), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 2u);
  EXPECT_EQ(cw::GetPartName(model, 0), "a_ball");
  EXPECT_EQ(cw::GetPartName(model, 1), "b_ball");
  ASSERT_EQ(diag.Warnings.size(), 1u);
  EXPECT_NE(diag.Warnings[0].find("notes.txt: not a mesh file"), std::string::npos);
  // A bad file in the folder names that file.
  const std::string bad = cwtest::WriteText(dir.File("c_bad.stl"), "garbage");
  try
  {
    cw::ReadModel(dir.Path.string());
    FAIL();
  }
  catch (const cw::InputError& e)
  {
    EXPECT_EQ(e.File(), bad);
  }
}

TEST(Readers, MrmlSceneNamesColoursGroupsAndMissingFiles)
{
  cwtest::TempDir dir;
  std::filesystem::create_directories(dir.Path / "Data");
  Write(Sphere(), dir.File("Data/bone.vtp"));
  Write(Sphere(6), dir.File("Data/Bone%20Two.vtk"));
  const std::string scene =
    cwtest::WriteText(dir.File("scene.mrml"), R"(<MRML version="Slicer4.4.0">
 <ModelHierarchy id="h1" name="Skeleton"></ModelHierarchy>
 <ModelHierarchy id="h2" name="Leg" parentNodeRef="h1"></ModelHierarchy>
 <Model id="m1" name="tibia" storageNodeRef="s1" displayNodeRef="d1 d9"></Model>
 <ModelStorage id="s1" fileName="Data/bone.vtp"></ModelStorage>
 <ModelDisplay id="d1" color="0.5 0.25 1"></ModelDisplay>
 <ModelHierarchy id="h3" parentNodeRef="h2" associatedNodeRef="m1"></ModelHierarchy>
 <Model id="m2" name="femur" storageNodeRef="s2"></Model>
 <ModelStorage id="s2" fileName="Data/femur.vtk"></ModelStorage>
 <Model id="m3" name="fibula" storageNodeRef="s3"></Model>
 <ModelStorage id="s3" fileName="Data/Bone%2520Two.vtk"></ModelStorage>
 <VolumeArchetypeStorage id="v1" fileName="Data/I.nrrd"></VolumeArchetypeStorage>
 <SceneView id="sv"><Model id="m1" name="snapshot copy" storageNodeRef="s1"></Model></SceneView>
</MRML>
)");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(scene, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 2u);
  EXPECT_EQ(cw::GetPartName(model, 0), "tibia");
  EXPECT_EQ(cw::GetPartName(model, 1), "fibula"); // found through the double-encoded name
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[1], 0.25);
  EXPECT_EQ(cw::GetPartGroups(model, 0), (std::vector<std::string>{ "Skeleton", "Leg" }));
  std::string all;
  for (const auto& w : diag.Warnings)
  {
    all += w + "\n";
  }
  EXPECT_NE(all.find("part 'femur': model file 'Data/femur.vtk' is not there"), std::string::npos)
    << all;
  EXPECT_NE(all.find("'Data/I.nrrd', which is not there"), std::string::npos) << all;

  EXPECT_NE(ExpectInputError(cwtest::WriteText(dir.File("bad.mrml"), "<MRML><Model")).find("XML"),
    std::string::npos);
  EXPECT_NE(
    ExpectInputError(cwtest::WriteText(dir.File("html.mrml"), "<html></html>")).find("<MRML>"),
    std::string::npos);
}

TEST(Readers, BundledKneeSample)
{
  const std::string scene = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
  cw::Diagnostics diag;
  auto model = cw::ReadModel(scene, &diag);
  EXPECT_TRUE(diag.Warnings.empty());
  ASSERT_EQ(cw::GetNumberOfParts(model), 18u);
  const int tibia = cw::FindPart(model, "Model_96_tibia");
  ASSERT_GE(tibia, 0);
  EXPECT_EQ(cw::GetPartGroups(model, tibia), (std::vector<std::string>{ "Bones" }));
  EXPECT_TRUE(cw::IsClosedSurface(cw::GetPartMesh(model, tibia)));
  double rgb[3];
  EXPECT_TRUE(cw::GetPartColor(model, tibia, rgb));
  // All in one frame (RAS, mm): the sample spans the knee, about 12 cm tall.
  double b[6];
  cw::GetPartMesh(model, cw::FindPart(model, "Model_71_popliteal_artery"))->GetBounds(b);
  EXPECT_NEAR(b[5] - b[4], 118.1, 1.0);
}

TEST(Writers, FolderAndSinglePartFormatsRoundTrip)
{
  cwtest::TempDir dir;
  const std::string scene = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
  auto model = cw::ReadModel(scene);
  for (const std::string fmt : { ".vtp", ".ply", ".stl" })
  {
    const std::string out = dir.File("parts" + fmt.substr(1)) + "/";
    cw::WriteModel(model, out, fmt);
    auto back = cw::ReadModel(out);
    ASSERT_EQ(cw::GetNumberOfParts(back), cw::GetNumberOfParts(model)) << fmt;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(back); ++i)
    {
      // Folder order is sorted by file name; look parts up by name.
      const int j = cw::FindPart(model, cw::GetPartName(back, i));
      ASSERT_GE(j, 0) << cw::GetPartName(back, i);
      EXPECT_EQ(
        cw::GetPartMesh(back, i)->GetNumberOfPolys(), cw::GetPartMesh(model, j)->GetNumberOfPolys())
        << fmt << " " << cw::GetPartName(back, i);
    }
  }
  EXPECT_THROW(cw::WriteModel(model, dir.File("one.stl")), cw::WriteError);
  EXPECT_FALSE(std::filesystem::exists(dir.File("one.stl")));
}

TEST(Readers, FifoIsRefusedWithoutBlocking)
{
  cwtest::TempDir dir;
  const std::string fifo = dir.File("pipe.obj");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(ExpectInputError(fifo).find("not a regular file"), std::string::npos);
}
