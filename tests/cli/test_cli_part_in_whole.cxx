// `cutaway eval-retrieval --part-in-whole SPEC` end to end (issue 22, item 2): a data file
// labelling the parts of one generated OBJ (eight cubes at the corners of a box, two
// classes), the region wholes and queries it makes (counted by hand), both curves, the plot,
// and bad data files (exit 3 naming the file and the problem) and bad usage (exit 2).
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace
{

constexpr auto Cutaway = cwtest::RunCutaway;

// Eight unit cubes "cube0".."cube7" at the corners of a 4 x 4 x 4 box; cube i has x = 3 when
// bit 0 of i is set, y = 3 for bit 1, z = 3 for bit 2.
std::string WriteCubes(const cwtest::TempDir& dir)
{
  std::ofstream out(dir.File("cubes.obj"));
  int base = 1;
  for (int c = 0; c < 8; ++c)
  {
    const double x = c & 1 ? 3 : 0, y = c & 2 ? 3 : 0, z = c & 4 ? 3 : 0;
    out << "o cube" << c << "\n";
    for (int i = 0; i < 8; ++i)
    {
      out << "v " << x + (i & 1) << " " << y + ((i >> 1) & 1) << " " << z + ((i >> 2) & 1) << "\n";
    }
    const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
      { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (const auto& q : quads)
    {
      out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << " " << base + q[3]
          << "\n";
    }
    base += 8;
  }
  return dir.File("cubes.obj");
}

std::string Spec(const std::string& evenClass, const std::string& oddMeshes)
{
  return R"({"format": "cutaway-part-in-whole", "version": 1,
  "classes": [{"name": "even", "why": "cubes 0, 2, 4, 6"}, {"name": "odd", "why": "the rest"}],
  "sources": [{"name": "cubes", "model": "cubes.obj",
    "parts": [{"class": ")" +
    evenClass + R"(", "meshes": ["re:^cube[0246]$"]},
              {"class": "odd", "meshes": [)" +
    oddMeshes + R"(]}]}]})";
}

} // namespace

TEST(CliPartInWhole, RegionWholesQueriesAndBothCurves)
{
  cwtest::TempDir dir;
  WriteCubes(dir);
  const std::string spec =
    cwtest::WriteText(dir.File("spec.json"), Spec("even", R"("cube1", "cube3", "re:^cube[57]$")"));
  const auto r = Cutaway("-q eval-retrieval --part-in-whole " + spec + " --threads 1 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  // 1 whole + 6 halves (4 cubes) + 12 quarters (2 cubes); the eighths hold one cube: dropped.
  EXPECT_EQ(j.at("wholes").get<int>(), 19);
  EXPECT_EQ(j.at("whole_names").size(), 19u);
  EXPECT_EQ(j.at("queries").get<int>(), 8 + 6 * 4 + 12 * 2);
  // Every class is in some other whole (the whole model holds both), so every query counts.
  EXPECT_EQ(j.at("ranked_queries").get<int>(), 56);
  EXPECT_EQ(j.at("sources").at(0).at("parts").get<int>(), 8);
  EXPECT_TRUE(j.at("sources").at(0).at("unlabelled").empty());
  EXPECT_EQ(j.at("weight").get<double>(), 10.0);
  for (const char* curve : { "weighted", "unweighted" })
  {
    const auto& c = j.at(curve);
    EXPECT_EQ(c.at("queries").get<int>(), 56);
    EXPECT_EQ(c.at("precision").size(), 20u);
    const double area = c.at("area").get<double>();
    EXPECT_GT(area, 0.0);
    EXPECT_LE(area, 1.0);
    // Interpolated precision never rises with recall.
    for (std::size_t l = 1; l < 20; ++l)
    {
      EXPECT_LE(c.at("precision")[l].get<double>(), c.at("precision")[l - 1].get<double>() + 1e-12);
    }
  }
  EXPECT_EQ(j.at("per_class").at("even").at("queries").get<int>(), 28);
  EXPECT_EQ(j.at("whole_kind"), "regions");

  // Class-subset copies instead: each whole is the model without one or both classes' cubes
  // (dropping both leaves nothing), so each holds one class, and has no relevant whole
  // unless another copy keeps the same class.
  const auto v = Cutaway("-q eval-retrieval --part-in-whole " + spec + " --wholes variants --json");
  ASSERT_EQ(v.Code, 0) << v.Err;
  const auto jv = nlohmann::json::parse(v.Out);
  EXPECT_EQ(jv.at("whole_kind"), "variants");
  EXPECT_LE(jv.at("wholes").get<int>(), 2); // only "no even" and "no odd" are possible
  for (const auto& [name, parts] : jv.at("whole_parts").items())
  {
    EXPECT_EQ(parts.size(), 4u) << name;
  }
  EXPECT_EQ(Cutaway("-q eval-retrieval --part-in-whole " + spec + " --wholes octants").Code, 2);

  // Text output and the plot.
  const std::string png = dir.File("pr.png");
  const auto t =
    Cutaway("-q eval-retrieval --part-in-whole " + spec + " --threads 1 --plot " + png);
  ASSERT_EQ(t.Code, 0) << t.Err;
  EXPECT_NE(t.Out.find("19 wholes"), std::string::npos) << t.Out;
  EXPECT_NE(t.Out.find("weighted (w = 10)"), std::string::npos) << t.Out;
  EXPECT_NE(t.Out.find("unweighted (w = 1)"), std::string::npos) << t.Out;
  ASSERT_TRUE(std::filesystem::exists(png));
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
}

TEST(CliPartInWhole, BadDataFilesAndUsage)
{
  cwtest::TempDir dir;
  WriteCubes(dir);
  const auto run = [&](const std::string& text)
  {
    return Cutaway(
      "-q eval-retrieval --part-in-whole " + cwtest::WriteText(dir.File("bad.json"), text));
  };

  auto r = run(Spec("round", R"("cube1")"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("bad.json"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("unknown class 'round'"), std::string::npos) << r.Err;

  r = run(Spec("even", R"("cube9")"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("'cube9' matches no part"), std::string::npos) << r.Err;

  r = run(Spec("even", R"("cube1", "cube2")"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("part 'cube2' is labelled twice"), std::string::npos) << r.Err;

  r = run(R"({"format": "cutaway-part-in-whole", "classes": [], "sources": [{"name": "x",
    "model": "missing.obj", "parts": []}]})");
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("missing.obj does not exist"), std::string::npos) << r.Err;

  r = run("{ not json");
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("not valid JSON"), std::string::npos) << r.Err;

  // An unlabelled cube is kept in the wholes but never queried.
  r = Cutaway("-q eval-retrieval --json --part-in-whole " +
    cwtest::WriteText(dir.File("partial.json"), Spec("even", R"("cube1", "cube3", "cube5")")));
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_EQ(j.at("sources").at(0).at("unlabelled"), nlohmann::json::array({ "cube7" }));
  EXPECT_EQ(j.at("queries").get<int>(), 56 - 1 - 3 - 3); // cube7 is in 1 + 3 + 3 wholes

  const std::string spec = cwtest::WriteText(dir.File("spec.json"), Spec("even", R"("cube1")"));
  EXPECT_EQ(Cutaway("-q eval-retrieval --part-in-whole " + spec + " " + dir.Path.string()).Code, 2);
  EXPECT_EQ(Cutaway("-q eval-retrieval --part-in-whole " + spec + " --folds 3").Code, 2);
  const auto none = Cutaway("-q eval-retrieval");
  EXPECT_EQ(none.Code, 2);
  EXPECT_NE(none.Err.find("--part-in-whole"), std::string::npos) << none.Err;
}

TEST(CliPartInWhole, ModelWholesOfComponentSources)
{
  // The eight cubes read as one mesh (the groups ignored) split into connected components:
  // the cubes share no point, so component i is cube i. Two sources on the same file label
  // different components; --wholes models makes each source one whole.
  cwtest::TempDir dir;
  WriteCubes(dir);
  const std::string spec = cwtest::WriteText(dir.File("models.json"),
    R"({"format": "cutaway-part-in-whole", "version": 1,
  "classes": [{"name": "low"}, {"name": "high"}, {"name": "corner"}],
  "sources": [
    {"name": "A", "model": "cubes.obj", "split": "components",
     "parts": [{"class": "low", "components": ["0-3"], "part": "low cubes"},
               {"class": "corner", "components": [7]}]},
    {"name": "B", "model": "cubes.obj", "split": "components",
     "parts": [{"class": "low", "components": [0, 1]}, {"class": "high", "components": ["4-6"]}]}]})");
  const auto r = Cutaway("-q eval-retrieval --part-in-whole " + spec + " --wholes models --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  EXPECT_EQ(j.at("whole_kind"), "models");
  EXPECT_EQ(j.at("wholes").get<int>(), 2);
  EXPECT_EQ(j.at("whole_names"), nlohmann::json::array({ "A", "B" }));
  // A: "low cubes" (one part of four), component 7, unlabelled 4-6; B: components 0, 1
  // ("low", a part each), 4, 5, 6 ("high"), unlabelled 2, 3, 7.
  EXPECT_EQ(j.at("whole_parts").at("A"),
    nlohmann::json::array(
      { "low cubes", "component 7", "component 4", "component 5", "component 6" }));
  EXPECT_EQ(j.at("sources").at(1).at("unlabelled"),
    nlohmann::json::array({ "component 2", "component 3", "component 7" }));
  // Queries: A's 2 labelled parts, B's 5; only "low" is in the other whole.
  EXPECT_EQ(j.at("queries").get<int>(), 7);
  EXPECT_EQ(j.at("ranked_queries").get<int>(), 3);
  // The text output names the protocol and counts the parts (A 5, B 8).
  const auto t = Cutaway("-q eval-retrieval --part-in-whole " + spec + " --wholes models");
  ASSERT_EQ(t.Code, 0) << t.Err;
  EXPECT_NE(t.Out.find("2 wholes (models) from 2 sources (13 parts)"), std::string::npos) << t.Out;

  // --sources keeps the matching sources only; no match is a data error, a bad pattern usage.
  const auto onlyB =
    Cutaway("-q eval-retrieval --part-in-whole " + spec + " --wholes models --sources ^B$ --json");
  ASSERT_EQ(onlyB.Code, 0) << onlyB.Err;
  const auto jb = nlohmann::json::parse(onlyB.Out);
  EXPECT_EQ(jb.at("whole_names"), nlohmann::json::array({ "B" }));
  EXPECT_EQ(jb.at("queries").get<int>(), 5);
  EXPECT_EQ(jb.at("ranked_queries").get<int>(), 0); // no other whole
  const auto none = Cutaway("-q eval-retrieval --part-in-whole " + spec + " --sources ^C$");
  EXPECT_EQ(none.Code, 3);
  EXPECT_NE(none.Err.find("no source name matches --sources '^C$'"), std::string::npos) << none.Err;
  EXPECT_EQ(Cutaway("-q eval-retrieval --part-in-whole " + spec + " --sources '('").Code, 2);

  const auto bad = Cutaway("-q eval-retrieval --part-in-whole " +
    cwtest::WriteText(dir.File("bad.json"),
      R"({"format": "cutaway-part-in-whole", "classes": [{"name": "a"}], "sources": [{"name":
      "A", "model": "cubes.obj", "split": "components", "parts": [{"class": "a",
      "components": [8]}]}]})") +
    " --wholes models");
  EXPECT_EQ(bad.Code, 3);
  EXPECT_NE(bad.Err.find("bad.json"), std::string::npos) << bad.Err;
  EXPECT_NE(bad.Err.find("component 8 does not exist (the model has 8 connected components"),
    std::string::npos)
    << bad.Err;
}
