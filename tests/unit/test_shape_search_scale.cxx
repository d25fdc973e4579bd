// Shape search at scale (issue 22 item 3): the FAISS engines and the sharded scan against the
// plain scan on a small synthetic database (300 models made from 10 real box models), the
// flip folding's algebra, the re-rank's pruning against computing every candidate, bad
// input, and a synthetic database with the light fields and radii of its source.
#include "cwFaissSearch.h"
#include "cwLightFieldSearch.h"
#include "cwModelReader.h"
#include "cwSearchTestShapes.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"
#include "cwSsdCompression.h"
#include "cwTestUtil.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

namespace
{

using cwtest::Box;

// 10 box models of different proportions; the index at 16^3, 4 dimensions per component.
struct Fixture
{
  cwtest::TempDir Tmp;
  std::string Real, Synthetic;
  cw::SsdGrid Query;

  Fixture()
  {
    const auto dir = this->Tmp.Path / "models";
    for (int i = 0; i < 10; ++i)
    {
      const double a = 1 + 0.4 * i, b = 2 - 0.1 * i;
      std::vector<Box> boxes = { { 0, 0, 0, a, b, 0.5 } };
      if (i % 2)
      {
        boxes.push_back({ 0, 0, 0.5, 0.4, b, 0.5 + a });
      }
      if (i % 3 == 0)
      {
        boxes.push_back({ 0, 0, -1.5, 0.3, 0.3, 0 });
      }
      cwtest::WriteBoxes(dir / ("m" + std::to_string(i) + ".obj"), boxes);
    }
    cw::ShapeIndexOptions o;
    o.Root = dir.string();
    o.Database = (this->Tmp.Path / "real").string();
    o.Ssd.GridSize = 16;
    o.Ssd.TwiceRmsRadius = 8.0;
    o.Dimensions = 4;
    cw::BuildShapeIndex(o);
    this->Real = o.Database;
    this->Synthetic = (this->Tmp.Path / "synthetic").string();
    cw::WriteSyntheticShapeIndex(cw::ShapeIndex(this->Real), this->Synthetic, 300, 0.5, 3);
    // A query that is none of the models: an L of other proportions.
    const auto q = this->Tmp.Path / "query.obj";
    cwtest::WriteBoxes(q, { { 0, 0, 0, 2.1, 1.7, 0.5 }, { 0, 0, 0.5, 0.4, 1.7, 1.9 } });
    cw::SsdParameters p;
    p.GridSize = 16;
    p.TwiceRmsRadius = 8.0;
    const auto mesh = cw::SurfaceFromModel(cw::ReadModel(q.string()));
    this->Query =
      cw::ComputeSsdGrid(cw::RasterizeSurface(mesh, cw::ComputeSsdNormalization(mesh, p), p), 1.0);
  }
};

Fixture& Shared()
{
  static Fixture f;
  return f;
}

void ExpectSameRanking(const std::vector<cw::ShapeSearchResult>& got,
  const std::vector<cw::ShapeSearchResult>& want, double tolerance, const std::string& what)
{
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < want.size(); ++k)
  {
    EXPECT_EQ(got[k].Index, want[k].Index) << what << ", rank " << k;
    EXPECT_NEAR(got[k].Distance, want[k].Distance, tolerance) << what << ", rank " << k;
    EXPECT_EQ(got[k].Flip, want[k].Flip) << what << ", rank " << k;
  }
}

} // namespace

// <x_s, b> = -d_s(q, b) at every flip s: the identity FAISS's inner product search relies on.
TEST(ShapeSearchScale, FlipFoldedQueriesGiveEveryFlipsDistance)
{
  const int k = 5;
  std::mt19937 rng(11);
  std::normal_distribution<float> g;
  std::vector<float> q(16 * k), b(16 * k);
  for (auto& v : q)
    v = g(rng);
  for (auto& v : b)
    v = g(rng);
  const auto x = cw::FlipFoldedQueries(q.data(), k);
  ASSERT_EQ(x.size(), 8u * 16 * k);
  const auto p = cw::CompressedComponentDots(q.data(), b.data(), k);
  double best = 1e300;
  for (int s = 0; s < 8; ++s)
  {
    double ds = 0.0, ip = 0.0;
    for (int c = 0; c < 8; ++c)
      ds += cw::FlipSign(c, s) * p[c];
    for (int i = 0; i < 16 * k; ++i)
      ip += static_cast<double>(x[s * 16 * k + i]) * b[i];
    EXPECT_NEAR(ip, -ds, 1e-4) << "flip " << s;
    best = std::min(best, ds);
  }
  double d;
  cw::CompressedSsdDistances(q.data(), b.data(), 1, k, &d);
  EXPECT_NEAR(best, d, 1e-4);
}

// FAISS flat (exact) = the plain scan: same ids, same order, same flips, distances to float
// rounding; and the whole search through either engine gives the same exact results.
TEST(ShapeSearchScale, FaissFlatReturnsTheScansTopTen)
{
  auto& f = Shared();
  const cw::ShapeIndex index(f.Synthetic);
  ASSERT_EQ(index.Size(), 300u);
  ASSERT_EQ(index.Stride(), 64u);
  const auto q = index.CompressQuery(index.QueryGrid(f.Query));
  for (std::size_t count : { 10, 64 })
  {
    const auto scan = index.ScanCompressed(q.data(), count);
    const auto flat = cw::FaissFlatSearch(index)(q.data(), count);
    ExpectSameRanking(flat, scan, 1e-5, "top " + std::to_string(count));
  }
  // All 300: the same distance for every model (deeper down, near-ties may swap by rounding).
  std::vector<double> byScan(300, -1.0), byFlat(300, -2.0);
  for (const auto& r : index.ScanCompressed(q.data(), 300))
    byScan[r.Index] = r.Distance;
  for (const auto& r : cw::FaissFlatSearch(index)(q.data(), 300))
    byFlat[r.Index] = r.Distance;
  for (std::size_t i = 0; i < 300; ++i)
    EXPECT_NEAR(byFlat[i], byScan[i], 1e-5) << "model " << i;
  // Distinct distances at the top (ties would make the order a matter of rounding).
  const auto scan = index.ScanCompressed(q.data(), 11);
  for (std::size_t k = 0; k + 1 < scan.size(); ++k)
    EXPECT_LT(scan[k].Distance, scan[k + 1].Distance - 1e-5) << k;
  for (int rerank : { 10, 64 })
  {
    const auto plain = index.SearchShape(f.Query, 10, rerank);
    const auto viaFaiss = index.SearchShape(f.Query, 10, rerank, 1, cw::FaissFlatSearch(index));
    ExpectSameRanking(viaFaiss, plain, 0.0, "rerank " + std::to_string(rerank));
  }
}

// Shards: rows [N s / S, N (s + 1) / S); each shard's top 10 merged = the whole scan's.
TEST(ShapeSearchScale, ShardsMergedEqualTheWholeScan)
{
  auto& f = Shared();
  const cw::ShapeIndex whole(f.Synthetic);
  const auto q = whole.CompressQuery(whole.QueryGrid(f.Query));
  const auto want = whole.ScanCompressed(q.data(), 10);
  for (int shards : { 2, 3, 7 })
  {
    std::vector<cw::ShapeSearchResult> scanned, flat;
    std::size_t next = 0;
    for (int s = 0; s < shards; ++s)
    {
      const cw::ShapeIndex shard(f.Synthetic, s, shards);
      EXPECT_EQ(shard.Size(), 300u);
      EXPECT_EQ(shard.RowBegin(), next);
      EXPECT_EQ(shard.RowEnd(), 300u * (s + 1) / shards);
      next = shard.RowEnd();
      EXPECT_TRUE(std::equal(shard.Compressed(shard.RowBegin()),
        shard.Compressed(shard.RowBegin()) + shard.Stride(), whole.Compressed(shard.RowBegin())));
      for (const auto& r : shard.ScanCompressed(q.data(), 10))
        scanned.push_back(r);
      for (const auto& r : cw::FaissFlatSearch(shard)(q.data(), 10))
        flat.push_back(r);
    }
    EXPECT_EQ(next, 300u);
    for (auto* merged : { &scanned, &flat })
    {
      std::sort(merged->begin(), merged->end(),
        [](const cw::ShapeSearchResult& a, const cw::ShapeSearchResult& b)
        { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Index < b.Index); });
      merged->resize(10);
    }
    ExpectSameRanking(scanned, want, 0.0, std::to_string(shards) + " shards, scan");
    ExpectSameRanking(flat, want, 1e-5, std::to_string(shards) + " shards, FAISS flat");
  }
  EXPECT_THROW(cw::ShapeIndex(f.Synthetic, 3, 3), std::invalid_argument);
}

// The re-rank skips candidates by a lower bound; its top 10 must be computing every one's.
TEST(ShapeSearchScale, RerankPruningKeepsTheExactTopTen)
{
  auto& f = Shared();
  const cw::ShapeIndex index(f.Real);
  // The query with the index's E (a bounded transform by default), as SearchShape makes it.
  const cw::SsdGrid query = index.QueryGrid(f.Query);
  const auto q = index.CompressQuery(query);
  const auto candidates = index.ScanCompressed(q.data(), index.Size());
  std::vector<cw::ShapeSearchResult> all;
  for (const auto& c : candidates)
  {
    const auto grid = index.Grid(c.Index);
    const auto d = cw::SsdDistance(query, grid);
    EXPECT_LE(cw::SsdDistanceLowerBound(query, index.Boundary(c.Index)), d.Distance + 1e-12);
    all.push_back({ c.Index, d.Distance, d.Flip });
  }
  std::sort(all.begin(), all.end(),
    [](const cw::ShapeSearchResult& a, const cw::ShapeSearchResult& b)
    { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Index < b.Index); });
  for (int top : { 1, 3, 10 })
  {
    auto want = all;
    want.resize(std::min<std::size_t>(want.size(), top));
    for (int threads : { 1, 2 })
      ExpectSameRanking(index.RerankExactly(query, candidates, top, threads), want, 0.0,
        "top " + std::to_string(top));
  }
}

// IVF-PQ: approximate, but with every list probed most of the flat top 10 is in its top 64
// (a wrong folding, or a sign, finds next to none); refined, it is the flat top 10; saved and
// read back it answers the same; a database without one says how to build it.
TEST(ShapeSearchScale, IvfPqFindsTheFlatTopTenAndBadInputIsReported)
{
  auto& f = Shared();
  const cw::ShapeIndex index(f.Synthetic);
  const auto q = index.CompressQuery(index.QueryGrid(f.Query));
  EXPECT_THROW(
    {
      try
      {
        cw::FaissIvfPqSearch(index, 4);
      }
      catch (const std::runtime_error& e)
      {
        EXPECT_NE(std::string(e.what()).find("no FAISS IVF-PQ index"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("--ivfpq"), std::string::npos);
        throw;
      }
    },
    std::runtime_error);
  cw::IvfPqParameters p;
  p.Lists = 4;
  p.SubQuantizers = 16; // 4 floats each
  cw::BuildFaissIvfPq(index, p);
  const auto ivf = cw::FaissIvfPqSearch(index, 4, 1, 1); // the PQ estimates alone
  const auto got = ivf(q.data(), 64);
  ASSERT_EQ(got.size(), 64u);
  std::set<std::size_t> found;
  for (const auto& r : got)
    found.insert(r.Index);
  int hits = 0;
  for (const auto& r : index.ScanCompressed(q.data(), 10))
    hits += static_cast<int>(found.count(r.Index));
  EXPECT_GE(hits, 8);
  const cw::FaissIvfPq reread(cw::FaissIvfPqPath(index));
  EXPECT_EQ(reread.Size(), 300u);
  ExpectSameRanking(reread.Search(q.data(), 64, 4), got, 0.0, "read back");
  // Refined (FaissIvfPq::Search's refine): 4 x 10 PQ candidates a folded query, re-scored by
  // the exact compressed distance, give the scan's top 10 itself: the same models, order,
  // flips and distances (the scan's own arithmetic), from 2 of the 4 lists.
  const auto scan10 = index.ScanCompressed(q.data(), 10);
  const auto refined = cw::FaissIvfPqSearch(index, 2, 1, 4)(q.data(), 10);
  ExpectSameRanking(refined, scan10, 0.0, "refined x4");
  ExpectSameRanking(
    reread.Search(q.data(), 10, 2, 1, index.CompressedMatrix().data(), 4), scan10, 0.0, "reread");
  // The default engine is refined too; refine 1 is the PQ estimates alone.
  ExpectSameRanking(cw::FaissIvfPqSearch(index, 2)(q.data(), 10), scan10, 0.0, "default refine");
  ExpectSameRanking(cw::FaissIvfPqSearch(index, 4, 1, 1)(q.data(), 64), got, 0.0, "refine 1");
  EXPECT_THROW(cw::FaissIvfPqSearch(index, 4, 1, 0), std::invalid_argument);
  EXPECT_THROW(cw::FaissIvfPqSearch(cw::ShapeIndex(f.Synthetic, 0, 2), 4), std::invalid_argument);
  p.Lists = 100; // needs 3900 training vectors
  EXPECT_THROW(cw::BuildFaissIvfPq(index, p), std::invalid_argument);
  EXPECT_THROW(cw::WriteSyntheticShapeIndex(index, f.Synthetic, 10), std::runtime_error);
}

TEST(ShapeSearchScale, SyntheticIndexWithLightFieldsCarriesTheSourcesFieldsAndRadii)
{
  // The light field search's benchmark database (bench_search_scale EndToEndLightField): model
  // j's light field and neighbourhood radius are its source model's; the search runs on it.
  auto& f = Shared();
  const cw::ShapeIndex real(f.Real);
  ASSERT_TRUE(real.HasLightField());
  ASSERT_TRUE(real.HasNeighbourhood());
  const std::string db = (f.Tmp.Path / "synthetic-lf").string();
  cw::WriteSyntheticShapeIndex(real, db, 40, 0.5, 3, true);
  const cw::ShapeIndex synthetic(db);
  ASSERT_EQ(synthetic.Size(), 40u);
  ASSERT_TRUE(synthetic.HasLightField());
  ASSERT_TRUE(synthetic.HasNeighbourhood());
  const std::size_t S = real.Size();
  for (std::size_t j = 0; j < synthetic.Size(); ++j)
  {
    for (int k = 0; k < cw::LightFieldSize; ++k)
    {
      ASSERT_EQ(synthetic.LightField(j)[k], real.LightField(j % S)[k]) << j << " " << k;
    }
  }
  // The factors are of the copied radii: 4 copies of each source model shift the median by
  // nothing (each radius as often as the others).
  for (std::size_t j = 0; j < synthetic.Size(); ++j)
  {
    EXPECT_DOUBLE_EQ(synthetic.NeighbourhoodFactor(j), real.NeighbourhoodFactor(j % S)) << j;
  }
  // Every copy of model 3 is it exactly (its record): the first results, at distance 0.
  cw::LightFieldSearchOptions lf;
  lf.Top = 4;
  const auto r = cw::SearchShapeWithLightField(synthetic, real.Grid(3), lf);
  ASSERT_EQ(r.size(), 4u);
  for (const auto& x : r)
  {
    EXPECT_EQ(x.Index % S, 3u);
    EXPECT_EQ(x.Distance, 0.0);
  }
  // Without the flag (the default): no light fields, as before.
  EXPECT_FALSE(cw::ShapeIndex(f.Synthetic).HasLightField());
}
