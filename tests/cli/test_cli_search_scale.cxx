// `cutaway search --engine` and `mpirun -np N cutaway search` (issue 22 item 3) on a small
// synthetic database (300 models from 10 box models indexed by the CLI): FAISS flat and the
// sharded scan give the plain scan's top 10 (same models, same order, same exact distances);
// IVF-PQ runs where it was built; bad input is a clear error with the documented exit code,
// on every rank, without a hang.
#include "cwCliRun.h"
#include "cwFaissSearch.h"
#include "cwSearchTestShapes.h"
#include "cwShapeIndex.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace
{

using cwtest::Box;
using cwtest::RunCommand;
using cwtest::RunCutaway;

using cwtest::HaveMpirun;
using cwtest::Mpirun;

struct Databases
{
  cwtest::TempDir Tmp;
  std::string Real, Synthetic, Query;
  Databases()
  {
    const auto dir = this->Tmp.Path / "models";
    for (int i = 0; i < 10; ++i)
    {
      const double a = 1 + 0.4 * i, b = 2 - 0.1 * i;
      std::vector<Box> boxes = { { 0, 0, 0, a, b, 0.5 } };
      if (i % 2)
        boxes.push_back({ 0, 0, 0.5, 0.4, b, 0.5 + a });
      cwtest::WriteBoxes(dir / ("m" + std::to_string(i) + ".obj"), boxes);
    }
    this->Real = this->Tmp.File("real");
    const auto r = RunCutaway(
      "index " + dir.string() + " -o " + this->Real + " --no-thumbnails -q --dimensions 6");
    EXPECT_EQ(r.Code, 0) << r.Out << r.Err;
    this->Synthetic = this->Tmp.File("synthetic");
    cw::WriteSyntheticShapeIndex(cw::ShapeIndex(this->Real), this->Synthetic, 300, 0.5, 5);
    this->Query = this->Tmp.File("query.obj");
    cwtest::WriteBoxes(this->Query, { { 0, 0, 0, 2.1, 1.7, 0.5 }, { 0, 0, 0.5, 0.4, 1.7, 1.9 } });
  }
};

Databases& Shared()
{
  static Databases d;
  return d;
}

nlohmann::json Json(const cwtest::CliResult& r)
{
  EXPECT_EQ(r.Code, 0) << r.Out << r.Err;
  try
  {
    return nlohmann::json::parse(r.Out);
  }
  catch (const nlohmann::json::exception& e)
  {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.Out << r.Err;
    return nlohmann::json::object();
  }
}

void ExpectSameResults(
  const nlohmann::json& got, const nlohmann::json& want, const std::string& what)
{
  ASSERT_TRUE(got.contains("results")) << what << got.dump();
  ASSERT_EQ(got["results"].size(), want["results"].size()) << what;
  for (std::size_t k = 0; k < want["results"].size(); ++k)
  {
    EXPECT_EQ(got["results"][k]["model"], want["results"][k]["model"]) << what << " rank " << k;
    EXPECT_DOUBLE_EQ(
      got["results"][k]["distance"].get<double>(), want["results"][k]["distance"].get<double>())
      << what << " rank " << k;
  }
}

} // namespace

// On the real index (10 distinct shapes: distinct distances) and the synthetic one (whose
// copies of a model share its record, so equal exact distances are ordered by index: the
// same top 10 needs the same candidates from the compressed stage).
TEST(CliSearchScale, FaissFlatAndMpiShardsGiveThePlainScansTopTen)
{
  auto& d = Shared();
  for (const std::string& db : { d.Real, d.Synthetic })
  {
    // SSD alone: the light field combination (the default on the real index) runs only with
    // the scan on one process.
    const std::string args =
      " search " + db + " --query " + d.Query + " --top 10 --json --no-light-field";
    const nlohmann::json plain = Json(RunCutaway(args));
    ASSERT_EQ(plain["results"].size(), 10u) << plain.dump();
    EXPECT_EQ(plain["engine"], "scan");
    EXPECT_EQ(plain["ranks"], 1);
    if (db == d.Real)
    {
      for (std::size_t k = 0; k + 1 < 10; ++k)
        EXPECT_LT(plain["results"][k]["distance"].get<double>(),
          plain["results"][k + 1]["distance"].get<double>())
          << k;
    }
    const nlohmann::json flat = Json(RunCutaway(args + " --engine faiss-flat"));
    EXPECT_EQ(flat["engine"], "faiss-flat");
    ExpectSameResults(flat, plain, db + " faiss-flat");
    if (!HaveMpirun())
    {
      GTEST_SKIP() << "\n\n*** mpirun is NOT INSTALLED: the MPI search is UNTESTED "
                      "(apt-get install openmpi-bin) ***\n";
    }
    for (const auto& [ranks, extra] : std::vector<std::pair<int, std::string>>{
           { 2, "" }, { 3, "" }, { 2, " --engine faiss-flat" } })
    {
      const auto r = RunCommand(Mpirun(ranks) + args + extra);
      const nlohmann::json mpi = Json(r);
      EXPECT_EQ(mpi["ranks"], ranks) << r.Out;
      ExpectSameResults(mpi, plain, db + ", " + std::to_string(ranks) + " ranks" + extra);
    }
  }
}

TEST(CliSearchScale, IvfPqWhereBuiltAndBadInput)
{
  auto& d = Shared();
  const std::string search = " search " + d.Synthetic + " --query " + d.Query + " --json";
  auto r = RunCutaway(search + " --engine bogus");
  EXPECT_EQ(r.Code, 2) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("--engine: bogus not in {scan,faiss-flat,faiss-ivfpq}"), std::string::npos)
    << r.Err;
  r = RunCutaway(search + " --engine faiss-ivfpq");
  EXPECT_EQ(r.Code, 3) << r.Out << r.Err;
  EXPECT_NE(r.Err.find(d.Synthetic + ": no FAISS IVF-PQ index"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("--ivfpq LISTS"), std::string::npos) << r.Err;
  // 10 models cannot train it (FAISS wants 39 points a list, 256 for 8-bit codes).
  r = RunCutaway("index " + d.Tmp.File("models") + " -o " + d.Real + " -q --no-thumbnails " +
    "--dimensions 6 --ivfpq 2");
  EXPECT_EQ(r.Code, 3) << r.Out << r.Err;
  EXPECT_NE(
    r.Err.find("--ivfpq: IVF-PQ of 2 lists needs at least 256 training vectors"), std::string::npos)
    << r.Err;
  // Built (2 lists of 300 models), it searches; its top 10 is re-ranked exactly.
  cw::IvfPqParameters p;
  p.Lists = 2;
  cw::BuildFaissIvfPq(cw::ShapeIndex(d.Synthetic), p);
  const nlohmann::json ivf =
    Json(RunCutaway(search + " --engine faiss-ivfpq --probes 2 --refine 1"));
  EXPECT_EQ(ivf["engine"], "faiss-ivfpq");
  EXPECT_EQ(ivf["results"].size(), 10u);
  // Refined (the default: 16 x the 64 candidates, every model here, re-scored by the exact
  // compressed distance): the plain scan's results (the unit test refines fewer, from fewer
  // lists).
  const nlohmann::json plain = Json(RunCutaway(search));
  ExpectSameResults(
    Json(RunCutaway(search + " --engine faiss-ivfpq --probes 2")), plain, "refined IVF-PQ");
  r = RunCutaway(search + " --engine faiss-ivfpq --refine 0");
  EXPECT_EQ(r.Code, 2) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("--refine"), std::string::npos) << r.Err;
  if (!HaveMpirun())
  {
    GTEST_SKIP() << "\n\n*** mpirun is NOT INSTALLED: the MPI search's errors are UNTESTED ***\n";
  }
  r = RunCommand(Mpirun(2) + search + " --engine faiss-ivfpq");
  EXPECT_EQ(r.Code, 2) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("--engine faiss-ivfpq is not sharded over MPI ranks"), std::string::npos)
    << r.Err;
  // Not an index: every rank fails at once (no rank waits for a query that never comes).
  r = RunCommand(Mpirun(2) + " search " + d.Tmp.File("models") + " --query " + d.Query);
  EXPECT_EQ(r.Code, 3) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("not a shape index (no catalog.json)"), std::string::npos) << r.Err;
  // A query that cannot be read: rank 0 says so, the others stop.
  r = RunCommand(Mpirun(2) + " search " + d.Synthetic + " --query " + d.Tmp.File("none.obj"));
  EXPECT_EQ(r.Code, 3) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("none.obj"), std::string::npos) << r.Err;
}

// A folder with no model file: `index` says so (and that symlinked folders are not followed),
// the index it writes opens, and every search of it, under mpirun too, finds nothing and exits 0
// (it was "catalog.json: grid, dimensions or d2_bins out of range", exit 3).
TEST(CliSearchScale, AnIndexOfNoModelSaysSoAndSearchesFindNothing)
{
  cwtest::TempDir tmp;
  const auto empty = tmp.Path / "empty";
  std::filesystem::create_directories(empty);
  cwtest::WriteBoxes(tmp.Path / "query.obj", { { 0, 0, 0, 1, 2, 0.5 } });
  const std::string db = tmp.File("db");
  auto r = RunCutaway("index " + empty.string() + " -o " + db + " --no-thumbnails -q");
  EXPECT_EQ(r.Code, 0) << r.Out << r.Err;
  EXPECT_NE(r.Err.find("no model file found"), std::string::npos) << r.Err;
  const std::string search = " search " + db + " --query " + tmp.File("query.obj") + " --json";
  r = RunCutaway(search);
  ASSERT_EQ(r.Code, 0) << r.Out << r.Err;
  EXPECT_TRUE(nlohmann::json::parse(r.Out)["results"].empty()) << r.Out;
  r = RunCutaway(" search " + db + " --text box --json");
  ASSERT_EQ(r.Code, 0) << r.Out << r.Err;
  EXPECT_TRUE(nlohmann::json::parse(r.Out)["results"].empty()) << r.Out;
  if (!HaveMpirun())
  {
    GTEST_SKIP() << "\n\n*** mpirun is NOT INSTALLED: the MPI search of an empty index is "
                    "UNTESTED ***\n";
  }
  r = RunCommand(Mpirun(2) + search);
  EXPECT_EQ(r.Code, 0) << r.Out << r.Err;
}
