// Part attachment (Funkhouser et al. 2004, section 6.2; issue 10): cw::JoinParts of two
// cylinders' open ends, N segments round each (A: N, B: N + 7), 32 rings, without and with
// blending within a quarter radius of the seam (10 iterations).
// Run: build/tests/bench/bench_attach
#include "cwJoinParts.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
cw::TriangleMesh Cylinder(
  double radius, double z0, double z1, int segments, int rings, bool capAtStart)
{
  const double pi = 3.14159265358979323846;
  cw::TriangleMesh m;
  for (int r = 0; r <= rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      const double a = 2 * pi * s / segments;
      m.Points.push_back(
        { { radius * std::cos(a), radius * std::sin(a), z0 + (z1 - z0) * r / rings } });
    }
  }
  auto id = [&](int r, int s) { return r * segments + (s % segments); };
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      m.Triangles.push_back({ { id(r, s), id(r, s + 1), id(r + 1, s + 1) } });
      m.Triangles.push_back({ { id(r, s), id(r + 1, s + 1), id(r + 1, s) } });
    }
  }
  const int centre = static_cast<int>(m.Points.size());
  m.Points.push_back({ { 0, 0, capAtStart ? z0 : z1 } });
  for (int s = 0; s < segments; ++s)
  {
    m.Triangles.push_back(capAtStart
        ? std::array<int, 3>{ { centre, id(0, s + 1), id(0, s) } }
        : std::array<int, 3>{ { centre, id(rings, s), id(rings, s + 1) } });
  }
  return m;
}

void BM_Join(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const cw::TriangleMesh a = Cylinder(1.0, 0.0, 1.0, n, 32, true);
  const cw::TriangleMesh b = Cylinder(0.9, 1.2, 2.2, n + 7, 32, false);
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
