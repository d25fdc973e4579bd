// Shape search on real models: a handful of ../shared/data/retrieval-dev (3 classes, 12 OBJ
// files) indexed with labels; each model queried with itself comes first at distance 0, text
// search by class (folder) name finds that class, and the SSD descriptor beats chance.
#include "cwRetrievalEvaluation.h"
#include "cwShapeIndex.h"
#include "cwTestUtil.h"

#include <filesystem>
#include <fstream>
#include <map>

TEST(ShapeSearchShared, IndexAndSearchAHandfulOfRetrievalDevModels)
{
  CW_REQUIRE_SHARED(dev, "retrieval-dev/labels.csv");
  const auto root = std::filesystem::path(dev).parent_path();
  cwtest::TempDir tmp;
  std::map<std::string, int> perClass;
  std::ofstream labels(tmp.File("labels.csv"));
  labels << "class,relpath\n";
  for (const auto& [cls, rel] : cw::ReadShapeLabels(dev))
  {
    if ((cls == "Bed" || cls == "Mug" || cls == "Sword") && perClass[cls] < 4)
    {
      ++perClass[cls];
      std::filesystem::create_directories(tmp.Path / "models" / cls);
      std::filesystem::copy_file(root / rel, tmp.Path / "models" / rel);
      labels << cls << "," << rel << "\n";
    }
  }
  labels.close();
  ASSERT_EQ(perClass.size(), 3u);
  cw::ShapeIndexOptions o;
  o.Root = (tmp.Path / "models").string();
  o.Database = (tmp.Path / "db").string();
  o.Labels = tmp.File("labels.csv");
  o.Jobs = 2;
  const auto report = cw::BuildShapeIndex(o);
  EXPECT_EQ(report.Files, 12u);
  EXPECT_EQ(report.Failed, 0u);
  const cw::ShapeIndex index(o.Database);
  ASSERT_EQ(index.Size(), 12u);
  std::vector<int> classes;
  std::map<std::string, int> ids;
  for (std::size_t i = 0; i < index.Size(); ++i)
  {
    const auto res = index.SearchShape(index.Grid(i), 1);
    ASSERT_EQ(res.size(), 1u);
    EXPECT_EQ(res[0].Index, i) << index.Entries()[i].Model;
    EXPECT_EQ(res[0].Distance, 0.0);
    classes.push_back(
      ids.emplace(index.Entries()[i].Label, static_cast<int>(ids.size())).first->second);
  }
  const auto mugs = index.SearchText("mug", 20);
  ASSERT_EQ(mugs.size(), 4u);
  for (const auto& r : mugs)
    EXPECT_EQ(index.Entries()[r.Index].Label, "Mug");
  // Retrieval among 3 classes of 4: chance first tier is 3/11.
  std::vector<double> d(index.Size() * index.Size());
  for (std::size_t q = 0; q < index.Size(); ++q)
    cw::CompressedSsdDistances(index.Compressed(q), index.Compressed(0), index.Size(),
      index.Dimensions(), d.data() + q * index.Size());
  const auto scores = cw::EvaluateRetrieval(d, classes);
  RecordProperty("first_tier", std::to_string(scores.FirstTier));
  EXPECT_GT(scores.FirstTier, 0.5);
}
