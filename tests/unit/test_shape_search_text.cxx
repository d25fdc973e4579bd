// Text search over a shape index (issue 22, item 4): stemming and case folding, TF-IDF
// ranking with analytic scores, the document a model is (word counts from its path, label
// and part names), and the combined query (the text filters, the shape ranks).
#include "cwSearchTestShapes.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"
#include "cwTestUtil.h"
#include "cwTextSearch.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace
{

using cwtest::Box;
using cwtest::Seat;
using cwtest::WriteBoxes;
const std::vector<Box> Bar = { { 0, 0, 0, 5, 0.6, 0.4 } };
const std::vector<Box> Ell = { { 0, 0, 0, 3, 1, 1 }, { 0, 1, 0, 1, 4, 1 } };
const std::vector<Box> Slab = { { 0, 0, 0, 3, 2, 0.2 }, { 1, 1, 0.2, 1.4, 1.3, 1.8 } };

std::vector<std::string> Sorted(std::vector<std::string> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

} // namespace

TEST(TextSearch, StemmingAndCaseFolding)
{
  EXPECT_EQ(cw::StemWord("chairs"), "chair");
  EXPECT_EQ(cw::StemWord("chair"), "chair");
  EXPECT_EQ(cw::StemWord("legs"), "leg");
  EXPECT_EQ(cw::StemWord("02"), "02");
  EXPECT_EQ(cw::TextTerms("Chairs"), cw::TextTerms("chair"));
  EXPECT_EQ(cw::TextTerms("CHAIR"), (std::vector<std::string>{ "chair" }));
  EXPECT_EQ(
    cw::TextTerms("ArmChairs_02.obj"), (std::vector<std::string>{ "arm", "chair", "02", "obj" }));
  EXPECT_EQ(cw::TextTerms("running runs"), cw::TextTerms("run run"));
  EXPECT_TRUE(cw::TextTerms(" -_ ").empty());
}

// Three documents of known word counts; query "Chairs tables". With N = 3, df(chair) =
// df(tabl) = 2, df(leg) = df(lamp) = 1: a = idf(chair) = idf(tabl) = ln 2.5, b = ln 4.
//   D0 = chair x2, leg:   cos = 2a^2 / (a sqrt2 sqrt(4a^2 + b^2))
//   D1 = chair, tabl:     cos = 1
//   D2 = tabl x3, lamp:   cos = 3a^2 / (a sqrt2 sqrt(9a^2 + b^2))
// D2 beats D0 although each matches one query word: its word is repeated more against
// the same rarer extra word.
TEST(TextSearch, TfIdfCosineOnKnownCounts)
{
  const cw::TextIndex index(
    { { "chair", "chair", "leg" }, { "chair", "tabl" }, { "tabl", "lamp", "tabl", "tabl" } });
  const double a = std::log(2.5), b = std::log(4.0);
  EXPECT_EQ(index.DocumentFrequency("chair"), 2u);
  EXPECT_EQ(index.DocumentFrequency("zebra"), 0u);
  EXPECT_NEAR(index.Idf("chair"), a, 1e-12);
  EXPECT_NEAR(index.Idf("lamp"), b, 1e-12);
  const auto m = index.Search(cw::TextTerms("Chairs tables"));
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].Document, 1u);
  EXPECT_EQ(m[1].Document, 2u);
  EXPECT_EQ(m[2].Document, 0u);
  EXPECT_NEAR(m[0].Score, 1.0, 1e-12);
  EXPECT_NEAR(m[1].Score, 3 * a * a / (a * std::sqrt(2.0) * std::sqrt(9 * a * a + b * b)), 1e-12);
  EXPECT_NEAR(m[2].Score, 2 * a * a / (a * std::sqrt(2.0) * std::sqrt(4 * a * a + b * b)), 1e-12);
  // A query word no document holds lowers every score alike (its weight is ln(1 + N)).
  const auto z = index.Search(cw::TextTerms("chair table zebra"));
  ASSERT_EQ(z.size(), 3u);
  const double q2 = std::sqrt(2 * a * a), q3 = std::sqrt(2 * a * a + std::pow(std::log(4.0), 2));
  EXPECT_NEAR(z[0].Score, m[0].Score * q2 / q3, 1e-12);
  EXPECT_EQ(z[1].Document, 2u);
  // Only a matching term makes a match; no terms, no match.
  EXPECT_TRUE(index.Search({ "zebra" }).empty());
  EXPECT_TRUE(index.Search({}).empty());
  EXPECT_TRUE(cw::TextIndex().Search({ "chair" }).empty());
}

// The same ranking through a real (small, 16^3) index: a model's document is its path words
// with repeats, its label and its part names; "chairs", "Chair" and "chair" find the same
// models; the combined query keeps only text matches, in shape order.
TEST(TextSearch, ShapeIndexTextAndCombinedQuery)
{
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  WriteBoxes(dir / "chair" / "chair_chair.obj", Seat); // chair x3
  WriteBoxes(dir / "chair" / "ArmChairs.obj", Ell);    // chair x2, arm
  WriteBoxes(dir / "chair" / "stool.obj", Slab);       // chair, stool
  WriteBoxes(dir / "table" / "table.obj", Bar);        // tabl x2
  WriteBoxes(dir / "table" / "seat_twin.obj", Seat);   // the chair's shape, not its words
  cwtest::WriteText(tmp.File("labels.csv"),
    "class,relpath\nSeating,chair/chair_chair.obj\nSeating,chair/ArmChairs.obj\n");
  cw::ShapeIndexOptions o;
  o.Root = dir.string();
  o.Database = (tmp.Path / "db").string();
  o.Labels = tmp.File("labels.csv");
  o.Ssd.GridSize = 16;
  o.Ssd.TwiceRmsRadius = 8.0;
  o.Dimensions = 4;
  cw::BuildShapeIndex(o);
  const cw::ShapeIndex index(o.Database);
  ASSERT_EQ(index.Size(), 5u);
  const auto at = [&](const std::string& model)
  {
    const long i = index.Find(model);
    EXPECT_GE(i, 0) << model;
    return static_cast<std::size_t>(std::max(0L, i));
  };
  EXPECT_EQ(cw::ShapeIndexTextTerms(index.Entries()[at("chair/chair_chair.obj")]),
    (std::vector<std::string>{ "chair", "chair", "chair", "seat" }));
  EXPECT_EQ(Sorted(cw::ShapeIndexTextTerms(index.Entries()[at("chair/ArmChairs.obj")])),
    (std::vector<std::string>{ "arm", "chair", "chair", "seat" }));
  EXPECT_EQ(cw::ShapeIndexTextTerms(index.Entries()[at("table/table.obj")]),
    (std::vector<std::string>{ "tabl", "tabl" }));

  const auto chairs = index.SearchText("chairs", 10);
  const auto Chair = index.SearchText("Chair", 10);
  ASSERT_EQ(chairs.size(), 3u); // every model of the chair folder
  ASSERT_EQ(Chair.size(), chairs.size());
  for (std::size_t k = 0; k < chairs.size(); ++k)
  {
    EXPECT_EQ(chairs[k].Index, Chair[k].Index);
    EXPECT_EQ(chairs[k].Distance, Chair[k].Distance);
    EXPECT_EQ(index.Entries()[chairs[k].Index].Model.rfind("chair/", 0), 0u);
  }
  // TF-IDF on the index's own counts: chair_chair (chair x3, seat) is the closest to "chair"
  // and the stool (chair, stool) the farthest; the distance is 1 - cosine. N = 5,
  // df(chair) = df(seat) = 3 (seat_twin holds "seat"), df(arm) = df(stool) = 1.
  EXPECT_EQ(chairs[0].Index, at("chair/chair_chair.obj"));
  EXPECT_EQ(chairs[1].Index, at("chair/ArmChairs.obj"));
  EXPECT_EQ(chairs[2].Index, at("chair/stool.obj"));
  const double c = std::log(1 + 5.0 / 3), t = std::log(1 + 5.0);
  EXPECT_NEAR(chairs[0].Distance, 1 - 3 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(chairs[1].Distance, 1 - 2 * c / std::sqrt(5 * c * c + t * t), 1e-12);
  EXPECT_NEAR(chairs[2].Distance, 1 - c / std::sqrt(c * c + t * t), 1e-12);
  EXPECT_TRUE(index.SearchText("zebra", 10).empty());
  EXPECT_TRUE(index.SearchText("", 10).empty());
  EXPECT_EQ(index.SearchText("chair", 1).size(), 1u);

  // Combined: the seat-shaped query finds its twin in the table folder by shape alone, but
  // with --text chair only chair models, by SSD distance, the chair of that shape first at 0.
  const cw::SsdGrid query = index.Grid(at("chair/chair_chair.obj"));
  const auto byShape = index.SearchShape(query, 5, 5);
  ASSERT_EQ(byShape.size(), 5u);
  EXPECT_EQ(byShape[0].Distance, 0.0);
  EXPECT_EQ(byShape[1].Distance, 0.0); // the twin
  const auto both = index.SearchTextAndShape("Chairs", query, 5, 5);
  ASSERT_EQ(both.size(), 3u);
  EXPECT_EQ(both[0].Index, at("chair/chair_chair.obj"));
  EXPECT_EQ(both[0].Distance, 0.0);
  std::map<std::size_t, double> shapeDistance;
  for (const auto& r : byShape)
  {
    shapeDistance[r.Index] = r.Distance;
  }
  for (std::size_t k = 0; k < both.size(); ++k)
  {
    EXPECT_EQ(index.Entries()[both[k].Index].Model.rfind("chair/", 0), 0u);
    EXPECT_EQ(both[k].Distance, shapeDistance.at(both[k].Index)); // the same exact distance
    if (k > 0)
    {
      EXPECT_LE(both[k - 1].Distance, both[k].Distance);
    }
  }
  EXPECT_EQ(index.SearchTextAndShape("chair", query, 1, 1).size(), 1u);
  EXPECT_TRUE(index.SearchTextAndShape("zebra", query, 5, 5).empty());
}
