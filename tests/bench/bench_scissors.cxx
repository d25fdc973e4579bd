// Intelligent scissors on a 100k-triangle mesh (two overlapping spheres, 100,800 triangles)
// with a 30-pixel-wide stroke (radius 15) drawn sloppily along the crease in an 800x600 view.
// Goal (issue 8): the whole cut, graph included, in <= 100 ms. Run e.g.
//   build/tests/bench/bench_scissors --benchmark_min_time=2
#include "cwIntelligentScissors.h"
#include "cwScissorShapes.h"

#include <benchmark/benchmark.h>

namespace
{

const cw::IndexedMesh& Mesh()
{
  static const cw::IndexedMesh mesh = cwtest::TwoSpheres(0.7, 126, 200);
  return mesh;
}

cw::Stroke Stroke()
{
  cw::Stroke s = cwtest::FrontView(800, 600, 5.0, 15.0);
  std::vector<cwtest::V3> crease;
  const double r = std::sqrt(1 - 0.7 * 0.7);
  for (int i = 0; i <= 60; ++i)
  {
    const double t = 0.35 * cwtest::Pi * (i / 30.0 - 1.0); // +-63 degrees from the front
    crease.push_back({ { 0, r * std::sin(-t), r * std::cos(t) } });
  }
  s.Points = cwtest::Project(s, crease, 6.0, 4.0);
  return s;
}

cw::ScissorParameters Parameters(int threads)
{
  cw::ScissorParameters p;
  p.NumberOfThreads = threads;
  return p;
}

void BM_ScissorCutWhole(benchmark::State& state)
{
  const cw::Stroke s = Stroke();
  const auto p = Parameters(static_cast<int>(state.range(0)));
  int parts = 0;
  for (auto _ : state)
  {
    const cw::ScissorResult r = cw::ScissorCut(Mesh(), { s }, p);
    parts = r.NumberOfParts;
    benchmark::DoNotOptimize(r.TriangleParts.data());
  }
  state.counters["triangles"] = static_cast<double>(Mesh().Triangles.size());
  state.counters["parts"] = parts;
}
BENCHMARK(BM_ScissorCutWhole)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BuildGraph(benchmark::State& state)
{
  for (auto _ : state)
  {
    const cw::ScissorGraph g = cw::BuildScissorGraph(Mesh(), 1e-7);
    benchmark::DoNotOptimize(g.Edges.data());
  }
}
BENCHMARK(BM_BuildGraph)->Unit(benchmark::kMillisecond);

void BM_StrokeCosts(benchmark::State& state)
{
  const cw::ScissorGraph g = cw::BuildScissorGraph(Mesh(), 1e-7);
  const cw::StrokeView view(Stroke());
  size_t cap = 0;
  for (auto _ : state)
  {
    const cw::StrokeCosts c = cw::ComputeStrokeCosts(g, view, {});
    cap = c.FirstCap.size();
    benchmark::DoNotOptimize(c.EdgeCost.data());
  }
  state.counters["cap_vertices"] = static_cast<double>(cap);
}
BENCHMARK(BM_StrokeCosts)->Unit(benchmark::kMillisecond);

/// What the studio pays per stroke: the graph is built once per mesh.
void BM_CutOnly(benchmark::State& state)
{
  cw::IntelligentScissors sc(Mesh(), Parameters(static_cast<int>(state.range(0))));
  const cw::Stroke s = Stroke();
  for (auto _ : state)
  {
    sc.Cut(s);
    benchmark::DoNotOptimize(sc.GetContour().data());
  }
  state.counters["contour"] = static_cast<double>(sc.GetContour().size());
}
BENCHMARK(BM_CutOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

BENCHMARK_MAIN();
