// Part attachment (Funkhouser et al. 2004, section 6.2; issue 10): cw::JoinParts of two
// cylinders' open ends, N segments round each (A: N, B: N + 7), 32 rings, without and with
// blending within a quarter radius of the seam (10 iterations).
// Run: build/tests/bench/bench_attach
#include "cwJoinParts.h"
#include "cwJoinTestShapes.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
void BM_Join(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const cw::IndexedMesh a = cwtest::Cylinder(1.0, 0.0, 1.0, n, 32, true);
  const cw::IndexedMesh b = cwtest::Cylinder(0.9, 1.2, 2.2, n + 7, 32, false);
  cw::JoinParameters p;
  p.SmoothingDistance = state.range(1) ? 0.25 : 0.0;
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(cw::JoinParts(a, b, p));
  }
  state.counters["triangles"] = static_cast<double>(a.Triangles.size() + b.Triangles.size());
}
BENCHMARK(BM_Join)
  ->ArgNames({ "segments", "smooth" })
  ->Args({ 64, 0 })
  ->Args({ 256, 0 })
  ->Args({ 256, 1 })
  ->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
