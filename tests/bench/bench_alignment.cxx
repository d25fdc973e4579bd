// Optimal alignment (Funkhouser et al. 2004, section 6.1; issue 10):
//  - AlignSsd: one pair at 64^3, B = 16 (the default): the asymmetric test surface (5120
//    triangles) onto a turned, mirrored, re-tessellated, noised copy; with and without the
//    final ICP; and the knee sample's lateral onto its medial meniscus (goal <= 0.5 s a pair).
//  - AlignPca: the baseline on the same pair.
//  - Trials100: the 100 random trials (half mirrored) on the test surface, counters
//    ssd_within_5 and pca_within_5 (shares of the trials).
// Run: build/tests/bench/bench_alignment
#include "cwAlignmentEvaluation.h"
#include "cwAlignmentTestShapes.h"
#include "cwModelReader.h"
#include "cwOptimalAlignment.h"
#include "cwShapeSearchModel.h"

#include <benchmark/benchmark.h>

#include <random>

namespace
{

struct Pair
{
  cw::SurfaceMesh Source, Target;
};

const Pair& TestPair()
{
  static const Pair pair = []()
  {
    std::mt19937 rng(1);
    Pair p;
    p.Source = cwtest::BumpyIcosphere(4);
    const cw::Similarity truth = cw::RandomSimilarity(rng, true);
    p.Target = cwtest::Transformed(cw::AddNoise(cwtest::BumpyUvSphere(60, 120), rng, 0.005), truth);
    return p;
  }();
  return pair;
}

const Pair& KneePair()
{
  static const Pair pair = []()
  {
    const std::string data = std::string(CUTAWAY_RESOURCES) + "/knee-sample/Data/";
    Pair p;
    p.Source = cw::SurfaceFromModel(cw::ReadModel(data + "Model_81_lateral_meniscus.vtp"));
    p.Target = cw::SurfaceFromModel(cw::ReadModel(data + "Model_82_medial_meniscus.vtp"));
    return p;
  }();
  return pair;
}

void AlignSsd(benchmark::State& state, const Pair& pair)
{
  cw::AlignmentParameters p;
  p.Bandwidth = static_cast<int>(state.range(0));
  p.Icp = state.range(1) != 0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(cw::AlignOptimal(pair.Source, pair.Target, p));
  }
  state.counters["triangles"] =
    static_cast<double>(pair.Source.Triangles.size() + pair.Target.Triangles.size());
}

void BM_AlignSsdTestSurface(benchmark::State& state)
{
  AlignSsd(state, TestPair());
}
BENCHMARK(BM_AlignSsdTestSurface)
  ->ArgNames({ "B", "icp" })
  ->Args({ 16, 1 })
  ->Args({ 16, 0 })
  ->Args({ 8, 1 })
  ->Args({ 24, 1 })
  ->Unit(benchmark::kMillisecond);

void BM_AlignSsdKneeMenisci(benchmark::State& state)
{
  AlignSsd(state, KneePair());
}
BENCHMARK(BM_AlignSsdKneeMenisci)
  ->ArgNames({ "B", "icp" })
  ->Args({ 16, 1 })
  ->Args({ 16, 0 })
  ->Unit(benchmark::kMillisecond);

void BM_AlignPca(benchmark::State& state)
{
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(cw::AlignPca(TestPair().Source, TestPair().Target));
  }
}
BENCHMARK(BM_AlignPca)->Unit(benchmark::kMillisecond);

void BM_Trials100(benchmark::State& state)
{
  const cw::SurfaceMesh mesh = cwtest::BumpyIcosphere(3);
  for (auto _ : state)
  {
    std::mt19937 rng(100);
    int ssd = 0, pca = 0;
    for (int t = 0; t < 100; ++t)
    {
      const cw::AlignmentTrial r = cw::RunAlignmentTrial(mesh, rng, t % 2 == 1);
      ssd += r.SsdError <= 5.0;
      pca += r.PcaError <= 5.0;
    }
    state.counters["ssd_within_5"] = ssd / 100.0;
    state.counters["pca_within_5"] = pca / 100.0;
  }
}
BENCHMARK(BM_Trials100)->Iterations(1)->Unit(benchmark::kSecond);

} // namespace

BENCHMARK_MAIN();
