// Issue 7: scenes and folders read on a pool of threads (cw::ReadOptions::Threads) give the very
// model a serial read gives — same parts in the same order, same points, triangles, names,
// groups, colours, same warnings in the same order — and a broken file among many is still the
// one the error names (the first broken one in scene order, as the serial read). The pool
// itself (cw::RunJobs): every job once, the lowest failing job's error, cancellation.
#include "cwCancelPoll.h"
#include "cwModelReader.h"
#include "cwParallelJobs.h"
#include "cwTestUtil.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPoints.h>

#include <atomic>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace
{

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";

cw::ReadOptions WithThreads(unsigned threads)
{
  cw::ReadOptions o;
  o.Threads = threads;
  return o;
}

/// Every part equal: name, groups, colour, each point and each triangle.
void ExpectSameModel(vtkPartitionedDataSetCollection* a, vtkPartitionedDataSetCollection* b)
{
  ASSERT_EQ(cw::GetNumberOfParts(a), cw::GetNumberOfParts(b));
  for (unsigned int i = 0; i < cw::GetNumberOfParts(a); ++i)
  {
    SCOPED_TRACE(cw::GetPartName(a, i));
    EXPECT_EQ(cw::GetPartName(a, i), cw::GetPartName(b, i));
    EXPECT_EQ(cw::GetPartGroups(a, i), cw::GetPartGroups(b, i));
    double ca[3] = { -1, -1, -1 }, cb[3] = { -1, -1, -1 };
    EXPECT_EQ(cw::GetPartColor(a, i, ca), cw::GetPartColor(b, i, cb));
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(ca[k], cb[k]);
    }
    vtkPolyData* ma = cw::GetPartMesh(a, i);
    vtkPolyData* mb = cw::GetPartMesh(b, i);
    ASSERT_EQ(ma->GetNumberOfPoints(), mb->GetNumberOfPoints());
    ASSERT_EQ(ma->GetNumberOfPolys(), mb->GetNumberOfPolys());
    for (vtkIdType p = 0; p < ma->GetNumberOfPoints(); ++p)
    {
      double pa[3], pb[3];
      ma->GetPoint(p, pa);
      mb->GetPoint(p, pb);
      ASSERT_TRUE(pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2]) << "point " << p;
    }
    vtkCellArray* ta = ma->GetPolys();
    vtkCellArray* tb = mb->GetPolys();
    ASSERT_EQ(ta->GetNumberOfConnectivityIds(), tb->GetNumberOfConnectivityIds());
    for (vtkIdType c = 0; c < ta->GetNumberOfConnectivityIds(); ++c)
    {
      ASSERT_EQ(ta->GetConnectivityArray()->GetComponent(c, 0),
        tb->GetConnectivityArray()->GetComponent(c, 0))
        << "connectivity " << c;
    }
  }
}

/// A legacy VTK (ASCII) surface: an n-sided cone (apex, base fan), shifted along x by `at`.
std::string Cone(int n, double at)
{
  std::ostringstream s;
  s << "# vtk DataFile Version 3.0\ncone\nASCII\nDATASET POLYDATA\nPOINTS " << n + 2 << " float\n";
  s << at << " 0 2\n" << at << " 0 0\n";
  for (int k = 0; k < n; ++k)
  {
    const double t = 2.0 * M_PI * k / n;
    s << at + std::cos(t) << " " << std::sin(t) << " 0\n";
  }
  s << "POLYGONS " << 2 * n << " " << 8 * n << "\n";
  for (int k = 0; k < n; ++k)
  {
    const int a = 2 + k, b = 2 + (k + 1) % n;
    s << "3 0 " << a << " " << b << "\n3 1 " << b << " " << a << "\n";
  }
  return s.str();
}

/// A scene of `count` cone files (Data/part_<k>.vtk), each part coloured and grouped; the
/// files listed in `missing` are referenced but not written.
std::string ConeScene(const cwtest::TempDir& dir, int count, const std::vector<int>& missing = {})
{
  std::filesystem::create_directories(dir.Path / "Data");
  std::ostringstream mrml;
  mrml << "<MRML version=\"Slicer4.4.0\">\n"
       << " <ModelHierarchy id=\"g0\" name=\"Even\"></ModelHierarchy>\n"
       << " <ModelHierarchy id=\"g1\" name=\"Odd\"></ModelHierarchy>\n";
  for (int k = 0; k < count; ++k)
  {
    const std::string file = "Data/part_" + std::to_string(k) + ".vtk";
    if (std::find(missing.begin(), missing.end(), k) == missing.end())
    {
      cwtest::WriteText(dir.File(file), Cone(8 + k % 13, 3.0 * k));
    }
    const std::string id = std::to_string(k);
    mrml << " <Model id=\"m" << id << "\" name=\"part " << id << "\" storageNodeRef=\"s" << id
         << "\" displayNodeRef=\"d" << id << "\"></Model>\n"
         << " <ModelStorage id=\"s" << id << "\" fileName=\"" << file << "\"></ModelStorage>\n"
         << " <ModelDisplay id=\"d" << id << "\" color=\"" << (k % 10) / 10.0 << " 0.5 "
         << 1.0 - (k % 7) / 7.0 << "\"></ModelDisplay>\n"
         << " <ModelHierarchy id=\"h" << id << "\" parentNodeRef=\"g" << k % 2
         << "\" associatedNodeRef=\"m" << id << "\"></ModelHierarchy>\n";
  }
  mrml << "</MRML>\n";
  return cwtest::WriteText(dir.File("scene.mrml"), mrml.str());
}

/// The message of the InputError ReadModel throws (with the options), and the file it names.
std::pair<std::string, std::string> ReadError(const std::string& path, const cw::ReadOptions& o)
{
  try
  {
    cw::ReadModel(path, nullptr, o);
  }
  catch (const cw::InputError& e)
  {
    return { e.what(), e.File() };
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return {};
  }
  ADD_FAILURE() << path << " was read";
  return {};
}

} // namespace

TEST(ParallelRead, KneeSampleSameModelAsSerial)
{
  cw::Diagnostics serialDiag, parallelDiag;
  auto serial = cw::ReadModel(Knee, &serialDiag, WithThreads(1));
  auto parallel = cw::ReadModel(Knee, &parallelDiag, WithThreads(4));
  ASSERT_EQ(cw::GetNumberOfParts(serial), 18u);
  ExpectSameModel(serial, parallel);
  EXPECT_EQ(serialDiag.Warnings, parallelDiag.Warnings);
  // The default (the machine's cores) too.
  ExpectSameModel(serial, cw::ReadModel(Knee));
}

TEST(ParallelRead, GeneratedSceneSameModelAndWarningsInSceneOrder)
{
  cwtest::TempDir dir;
  const std::string scene = ConeScene(dir, 40, { 7, 23 });
  cw::Diagnostics serialDiag, parallelDiag;
  auto serial = cw::ReadModel(scene, &serialDiag, WithThreads(1));
  auto parallel = cw::ReadModel(scene, &parallelDiag, WithThreads(3));
  ASSERT_EQ(cw::GetNumberOfParts(serial), 38u);
  ExpectSameModel(serial, parallel);
  EXPECT_EQ(cw::GetPartName(parallel, 0), "part 0");
  EXPECT_EQ(cw::GetPartName(parallel, 7), "part 8"); // part 7's file is not there
  EXPECT_EQ(cw::GetPartGroups(parallel, 7), (std::vector<std::string>{ "Even" }));
  EXPECT_EQ(cw::GetPartMesh(parallel, 7)->GetNumberOfPolys(), 2 * (8 + 8 % 13));
  ASSERT_EQ(parallelDiag.Warnings.size(), 2u);
  EXPECT_EQ(serialDiag.Warnings, parallelDiag.Warnings);
  EXPECT_NE(parallelDiag.Warnings[0].find("part_7.vtk"), std::string::npos);
  EXPECT_NE(parallelDiag.Warnings[1].find("part_23.vtk"), std::string::npos);
}

TEST(ParallelRead, FolderSameModelAsSerial)
{
  cwtest::TempDir dir;
  for (int k = 0; k < 12; ++k)
  {
    cwtest::WriteText(dir.File("c" + std::to_string(k) + ".vtk"), Cone(5 + k, k));
  }
  cwtest::WriteText(dir.File("notes.txt"), "not a mesh");
  cw::Diagnostics serialDiag, parallelDiag;
  auto serial = cw::ReadModel(dir.Path.string(), &serialDiag, WithThreads(1));
  auto parallel = cw::ReadModel(dir.Path.string(), &parallelDiag, WithThreads(4));
  ASSERT_EQ(cw::GetNumberOfParts(serial), 12u);
  ExpectSameModel(serial, parallel);
  EXPECT_EQ(serialDiag.Warnings, parallelDiag.Warnings);
}

TEST(ParallelRead, BrokenFileAmongManyIsNamed)
{
  cwtest::TempDir dir;
  const std::string scene = ConeScene(dir, 30);
  // A file the parser rejects (truncated) and, later in the scene, one that parses but fails
  // validation (a triangle index past the points): the first in scene order is the error.
  const std::string truncated = dir.File("Data/part_17.vtk");
  const std::string whole = Cone(8, 0);
  cwtest::WriteText(truncated, whole.substr(0, whole.size() / 2));
  const std::string badIndex = dir.File("Data/part_21.vtk");
  std::string text = Cone(8, 0);
  text.replace(text.rfind("3 1 "), 4, "3 99 ");
  cwtest::WriteText(badIndex, text);
  for (unsigned threads : { 1u, 2u, 4u })
  {
    SCOPED_TRACE(threads);
    const auto [message, file] = ReadError(scene, WithThreads(threads));
    EXPECT_EQ(file, truncated);
    EXPECT_NE(message.find("part_17.vtk"), std::string::npos) << message;
  }
  // Alone, the validation failure names its file (and the part) too.
  cwtest::WriteText(truncated, whole);
  for (unsigned threads : { 1u, 4u })
  {
    const auto [message, file] = ReadError(scene, WithThreads(threads));
    EXPECT_EQ(file, badIndex);
    EXPECT_NE(message.find("part_21.vtk"), std::string::npos) << message;
    EXPECT_NE(message.find("part 21"), std::string::npos) << message;
  }
}

TEST(ParallelRead, CancelStopsTheRead)
{
  cwtest::TempDir dir;
  const std::string scene = ConeScene(dir, 20);
  cw::CancelFlag flag;
  cw::ReadOptions o = WithThreads(2);
  o.Cancel = &flag;
  flag.Cancel();
  EXPECT_THROW(cw::ReadModel(scene, nullptr, o), cw::Cancelled);
  // Cancelled at the 5th poll between files: the pool stops, no model.
  flag.Reset();
  std::atomic<int> polls{ 0 };
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag& f)
    {
      if (std::string(what) == "reading" && &f == &flag && ++polls == 5)
      {
        flag.Cancel();
      }
    });
  EXPECT_THROW(cw::ReadModel(scene, nullptr, o), cw::Cancelled);
  cw::SetCancelPollHook({});
  EXPECT_LT(polls.load(), 20 + 2);
}

TEST(ParallelJobs, EveryJobOnceLowestFailureRethrown)
{
  for (unsigned threads : { 1u, 2u, 5u })
  {
    std::vector<int> ran(100, 0);
    cw::CancelFlag never;
    cw::RunJobs(ran.size(), threads, &never, "test", [&](std::size_t i) { ++ran[i]; });
    EXPECT_EQ(std::count(ran.begin(), ran.end(), 1), 100) << threads;

    std::vector<std::atomic<int>> seen(100);
    try
    {
      cw::RunJobs(seen.size(), threads, &never, "test",
        [&](std::size_t i)
        {
          ++seen[i];
          if (i == 60 || i == 31 || i == 90)
          {
            throw std::runtime_error("job " + std::to_string(i));
          }
        });
      ADD_FAILURE() << "no exception";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_STREQ(e.what(), "job 31") << threads;
    }
    for (std::size_t i = 0; i <= 31; ++i)
    {
      EXPECT_EQ(seen[i].load(), 1) << "job " << i << " before the failure ran, " << threads;
    }
  }
}
