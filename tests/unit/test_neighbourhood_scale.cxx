// The neighbourhood scale of shape search (the contextual dissimilarity measure of Jégou et al.
// 2007; issue 22 item 1; cwNeighbourhoodScale.h): the mean of the k nearest of a row, the
// radii of light fields against a brute force (every model, and a sample), the factors
// (sqrt of median over radius, 1 at the median, floored, 1 without a median), the file's round
// trip and its damage refused; the index stores the radii, a search scales by them (and not
// with Context off), an index without them opens and searches unscaled, and a damaged file is
// a clear error naming it.
#include "cwLightField.h"
#include "cwLightFieldSearch.h"
#include "cwNeighbourhoodScale.h"
#include "cwSearchTestShapes.h"
#include "cwShapeIndex.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

namespace
{

std::vector<float> RandomFields(std::size_t count, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> f(count * cw::LightFieldSize);
  for (float& v : f)
  {
    v = u(rng);
  }
  return f;
}

// The brute force: model i's light field distances to the given others, the k smallest's mean.
double BruteRadius(const std::vector<float>& fields, std::size_t i,
  const std::vector<std::size_t>& others, std::size_t k)
{
  std::vector<double> d;
  for (const std::size_t j : others)
  {
    if (j != i)
    {
      d.push_back(cw::LightFieldDistance(
        fields.data() + i * cw::LightFieldSize, fields.data() + j * cw::LightFieldSize));
    }
  }
  std::sort(d.begin(), d.end());
  double s = 0.0;
  for (std::size_t n = 0; n < k; ++n)
  {
    s += d[n];
  }
  return s / static_cast<double>(k);
}

} // namespace

TEST(NeighbourhoodScale, MeanOfNearestIsTheMeanOfTheKSmallestOthers)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> row = { 0.0, 5.0, 1.0, inf, 3.0, nan, 2.0 };
  // Index 0 (itself) left out, the non-finite ignored: 1, 2, 3, 5.
  EXPECT_DOUBLE_EQ(cw::MeanOfNearest(row.data(), row.size(), 0, 1), 1.0);
  EXPECT_DOUBLE_EQ(cw::MeanOfNearest(row.data(), row.size(), 0, 2), 1.5);
  EXPECT_DOUBLE_EQ(cw::MeanOfNearest(row.data(), row.size(), 0, 3), 2.0);
  // Fewer than k: all of them.
  EXPECT_DOUBLE_EQ(cw::MeanOfNearest(row.data(), row.size(), 0, 10), 11.0 / 4.0);
  // Nothing skipped: the 0 counts.
  EXPECT_DOUBLE_EQ(cw::MeanOfNearest(row.data(), row.size(), row.size(), 2), 0.5);
  const std::vector<double> none = { 4.0, inf };
  EXPECT_EQ(cw::MeanOfNearest(none.data(), none.size(), 0, 3), 0.0);
  EXPECT_THROW(cw::MeanOfNearest(row.data(), row.size(), 0, 0), std::invalid_argument);
}

TEST(NeighbourhoodScale, FactorsAreTheRootOfTheMedianOverTheRadius)
{
  const auto f = cw::NeighbourhoodFactors({ 1.0f, 2.0f, 4.0f });
  ASSERT_EQ(f.size(), 3u);
  EXPECT_DOUBLE_EQ(f[0], std::sqrt(2.0)); // a sparse neighbourhood: nearer
  EXPECT_DOUBLE_EQ(f[1], 1.0);            // the median
  EXPECT_DOUBLE_EQ(f[2], std::sqrt(0.5)); // a dense one (a hub): farther
  // A radius of 0 (duplicates) is floored at a thousandth of the median; a non-finite one
  // keeps factor 1; no median (all 0, or none finite): all 1.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto g = cw::NeighbourhoodFactors({ 0.0f, 3.0f, 3.0f, nan });
  EXPECT_DOUBLE_EQ(g[0], std::sqrt(1000.0));
  EXPECT_DOUBLE_EQ(g[1], 1.0);
  EXPECT_DOUBLE_EQ(g[3], 1.0);
  for (const double v : cw::NeighbourhoodFactors({ 0.0f, 0.0f }))
  {
    EXPECT_EQ(v, 1.0);
  }
  for (const double v : cw::NeighbourhoodFactors({ nan }))
  {
    EXPECT_EQ(v, 1.0);
  }
  EXPECT_TRUE(cw::NeighbourhoodFactors({}).empty());
}

TEST(NeighbourhoodScale, RadiiAreTheMeanLightFieldDistanceToTheKNearest)
{
  const std::size_t N = 13;
  const auto fields = RandomFields(N, 7);
  std::vector<std::size_t> all(N);
  for (std::size_t i = 0; i < N; ++i)
  {
    all[i] = i;
  }
  cw::NeighbourhoodParameters p;
  p.Neighbours = 3;
  for (const int threads : { 1, 3 })
  {
    const auto r = cw::LightFieldNeighbourhoodRadii(fields, N, p, threads);
    ASSERT_EQ(r.size(), N);
    for (std::size_t i = 0; i < N; ++i)
    {
      EXPECT_FLOAT_EQ(r[i], static_cast<float>(BruteRadius(fields, i, all, 3))) << i;
    }
  }
  // A sample of 5 (models 0, 2, 5, 7, 10: s N / 5): each model's 3 nearest among them, itself
  // left out where sampled.
  p.Sample = 5;
  const std::vector<std::size_t> sample = { 0, 2, 5, 7, 10 };
  const auto r = cw::LightFieldNeighbourhoodRadii(fields, N, p, 2);
  for (std::size_t i = 0; i < N; ++i)
  {
    EXPECT_FLOAT_EQ(r[i], static_cast<float>(BruteRadius(fields, i, sample, 3))) << i;
  }
  // Bad input: a fields size that is not N x LightFieldSize, k < 1, a sample of k or fewer.
  EXPECT_THROW(cw::LightFieldNeighbourhoodRadii(fields, N + 1, {}, 1), std::invalid_argument);
  cw::NeighbourhoodParameters bad;
  bad.Neighbours = 0;
  EXPECT_THROW(cw::LightFieldNeighbourhoodRadii(fields, N, bad, 1), std::invalid_argument);
  bad.Neighbours = 4;
  bad.Sample = 4;
  EXPECT_THROW(cw::LightFieldNeighbourhoodRadii(fields, N, bad, 1), std::invalid_argument);
}

TEST(NeighbourhoodScale, FileRoundTripsAndDamageIsRefused)
{
  cwtest::TempDir tmp;
  const std::string path = tmp.File("neighbourhood-1.bin");
  const std::vector<float> radii = { 0.5f, 1.25f, 3.0f };
  cw::NeighbourhoodParameters p;
  p.Neighbours = 7;
  p.Sample = 99;
  cw::WriteNeighbourhoodFile(path, radii, p);
  std::vector<float> back;
  cw::NeighbourhoodParameters q;
  ASSERT_TRUE(cw::ReadNeighbourhoodFile(path, 3, back, &q));
  EXPECT_EQ(back, radii);
  EXPECT_EQ(q.Neighbours, 7);
  EXPECT_EQ(q.Sample, 99u);
  EXPECT_FALSE(cw::ReadNeighbourhoodFile(path, 4, back));                    // another count
  EXPECT_FALSE(cw::ReadNeighbourhoodFile(tmp.File("missing.bin"), 3, back)); // missing
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  for (const std::size_t at : { std::size_t(0), std::size_t(9), bytes.size() - 12 })
  {
    std::string damaged = bytes;
    damaged[at] ^= 0x20;
    cwtest::WriteText(path, damaged);
    EXPECT_FALSE(cw::ReadNeighbourhoodFile(path, 3, back)) << "byte " << at;
  }
  cwtest::WriteText(path, bytes.substr(0, bytes.size() - 1)); // truncated
  EXPECT_FALSE(cw::ReadNeighbourhoodFile(path, 3, back));
}

TEST(NeighbourhoodIndex, StoredSearchedScaledAndOptional)
{
  cwtest::TempDir tmp;
  const auto dir = tmp.Path / "models";
  for (int i = 0; i < 6; ++i)
  {
    const double l = 2.0 + 0.5 * i;
    std::vector<std::array<double, 6>> boxes = { { 0, 0, 0, l, 0.6, 0.4 } };
    if (i % 2)
    {
      boxes.push_back({ 0, 0.6, 0, 0.5, 1.5 + 0.3 * i, 0.4 });
    }
    cwtest::WriteBoxes(dir / ("m" + std::to_string(i) + ".obj"), boxes);
  }
  cw::ShapeIndexOptions o;
  o.Root = dir.string();
  o.Database = (tmp.Path / "db").string();
  o.Dimensions = 4;
  cw::BuildShapeIndex(o);
  const cw::ShapeIndex index(o.Database);
  ASSERT_EQ(index.Size(), 6u);
  ASSERT_TRUE(index.HasNeighbourhood());
  // The stored radii are those of the index's light fields, the factors theirs.
  std::vector<float> fields;
  for (std::size_t i = 0; i < index.Size(); ++i)
  {
    fields.insert(fields.end(), index.LightField(i), index.LightField(i) + cw::LightFieldSize);
  }
  const auto factors =
    cw::NeighbourhoodFactors(cw::LightFieldNeighbourhoodRadii(fields, index.Size()));
  bool differ = false;
  for (std::size_t i = 0; i < index.Size(); ++i)
  {
    EXPECT_DOUBLE_EQ(index.NeighbourhoodFactor(i), factors[i]) << i;
    differ = differ || std::abs(factors[i] - 1.0) > 1e-3;
  }
  EXPECT_TRUE(differ) << "every model at the median density: the test shows nothing";
  // A search scales each model's combined distance by its factor; with Context off it does not.
  // Its first `top` (the pruned re-rank keyed by the factors) are the first of the whole
  // scaled ranking; for some query and top they are not the unscaled ranking's.
  int reordered = 0;
  for (std::size_t q = 0; q < index.Size(); ++q)
  {
    cw::LightFieldSearchOptions on, off;
    on.Top = off.Top = 6;
    off.Context = false;
    cw::LightFieldSearchScales s1, s0;
    const auto a = cw::SearchShapeWithLightField(index, index.Grid(q), on, &s1);
    const auto b = cw::SearchShapeWithLightField(index, index.Grid(q), off, &s0);
    EXPECT_TRUE(s1.Context);
    EXPECT_FALSE(s0.Context);
    ASSERT_EQ(a.size(), 6u);
    ASSERT_EQ(b.size(), 6u);
    EXPECT_EQ(a[0].Index, q);
    EXPECT_EQ(a[0].Distance, 0.0);
    for (const auto& r : b)
    {
      const auto same = std::find_if(
        a.begin(), a.end(), [&](const cw::ShapeSearchResult& x) { return x.Index == r.Index; });
      ASSERT_NE(same, a.end());
      EXPECT_NEAR(
        same->Distance, r.Distance * index.NeighbourhoodFactor(r.Index), 1e-12 * (1.0 + r.Distance))
        << "query " << q << ", model " << r.Index;
    }
    for (int top = 1; top < 6; ++top)
    {
      cw::LightFieldSearchOptions first;
      first.Top = top;
      first.Rerank = 6;
      const auto c = cw::SearchShapeWithLightField(index, index.Grid(q), first);
      ASSERT_EQ(c.size(), static_cast<std::size_t>(top));
      bool same = true;
      for (int k = 0; k < top; ++k)
      {
        EXPECT_EQ(c[k].Index, a[k].Index) << "query " << q << ", top " << top << ", " << k;
        EXPECT_EQ(c[k].Distance, a[k].Distance) << "query " << q << ", top " << top;
        same = same && a[k].Index == b[k].Index;
      }
      reordered += same ? 0 : 1;
    }
  }
  EXPECT_GT(reordered, 0) << "the factors change no ranking: the test shows nothing";
  // Without the file named in the catalog (an index of session 12): opens, searches unscaled.
  const auto catalogPath = std::filesystem::path(o.Database) / "catalog.json";
  nlohmann::json catalog;
  {
    std::ifstream in(catalogPath);
    catalog = nlohmann::json::parse(in);
  }
  const std::string file = catalog.at("neighbourhood").get<std::string>();
  auto older = catalog;
  older.erase("neighbourhood");
  cwtest::WriteText(catalogPath.string(), older.dump());
  {
    const cw::ShapeIndex old(o.Database);
    EXPECT_FALSE(old.HasNeighbourhood());
    cw::LightFieldSearchScales s;
    const auto r = cw::SearchShapeWithLightField(old, old.Grid(1), {}, &s);
    EXPECT_FALSE(s.Context);
    EXPECT_EQ(r.at(0).Index, 1u);
  }
  // Named but damaged: a clear error naming the file.
  cwtest::WriteText(catalogPath.string(), catalog.dump());
  cwtest::WriteText((std::filesystem::path(o.Database) / file).string(), "not radii");
  try
  {
    const cw::ShapeIndex damaged(o.Database);
    FAIL() << "a damaged neighbourhood file must throw";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}
