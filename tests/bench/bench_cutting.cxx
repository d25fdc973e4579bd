// Re-cut time of one part (Li et al. 2007, sections 5.1 and 7.1: a cut is dragged, so each
// change of the range rebuilds the cutting volume and re-cuts the part). Parts of about 20k
// triangles: a UV sphere cut by a box, a closed tube cut transversely, a cylinder cut by a
// wedge. Goal (issue 4): <= 30 ms for box and tube cuts on the interactive path; this measures
// the exact path (cw::CutPart, CGAL corefinement + winding-number caps). Run e.g.
//   build/tests/bench/bench_cutting --benchmark_min_time=2
#include "cwCut.h"
#include "cwCuttingVolume.h"
#include "cwInteractiveCut.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace
{
using Eigen::Vector3d;

/// Closed tube along z (radius 1, height 4): rings x segments quads plus fan caps.
cw::TriangleMesh Tube(int rings, int segments)
{
  cw::TriangleMesh m;
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      m.Points.emplace_back(std::cos(a), std::sin(a), 4.0 * i / rings);
    }
  }
  auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < segments; ++j)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  const int c = static_cast<int>(m.Points.size());
  m.Points.emplace_back(0, 0, 0);
  m.Points.emplace_back(0, 0, 4);
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { c, id(0, j + 1), id(0, j) } });
    m.Triangles.push_back({ { c + 1, id(rings, j), id(rings, j + 1) } });
  }
  return m;
}

cw::TriangleMesh Sphere(int rings, int segments)
{
  cw::TriangleMesh m;
  m.Points.emplace_back(0, 0, 1);
  for (int i = 1; i < rings; ++i)
  {
    const double p = M_PI * i / rings;
    for (int j = 0; j < segments; ++j)
    {
      const double a = 2 * M_PI * j / segments;
      m.Points.emplace_back(std::sin(p) * std::cos(a), std::sin(p) * std::sin(a), std::cos(p));
    }
  }
  m.Points.emplace_back(0, 0, -1);
  const int bottom = static_cast<int>(m.Points.size()) - 1;
  auto id = [&](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j)
  {
    m.Triangles.push_back({ { 0, id(1, j + 1), id(1, j) } });
    m.Triangles.push_back({ { bottom, id(rings - 1, j), id(rings - 1, j + 1) } });
    for (int i = 1; i + 1 < rings; ++i)
    {
      m.Triangles.push_back({ { id(i, j), id(i, j + 1), id(i + 1, j + 1) } });
      m.Triangles.push_back({ { id(i, j), id(i + 1, j + 1), id(i + 1, j) } });
    }
  }
  return m;
}

cw::RigTubeAxis Axis()
{
  cw::RigCylinderAxis c;
  c.Radius = 1.0;
  c.Length = 4.0;
  return cw::TubeAxisOfCylinder(c);
}

void BM_BoxCutSphere(benchmark::State& state)
{
  static const cw::TriangleMesh sphere = Sphere(100, 101); // 20,000 triangles
  cw::RigBoxFrame frame;
  frame.ExtentMin = { { -1, -1, -1 } };
  frame.ExtentMax = { { 1, 1, 1 } };
  double u = 0.6;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.U0 = u;
    u = u > 0.7 ? 0.6 : u + 0.0137; // a drag: a new range every frame
    const cw::CutResult cut = cw::CutPart(sphere, cw::BoxCuttingVolume(frame, range).Mesh);
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(sphere.Triangles.size());
}
BENCHMARK(BM_BoxCutSphere)->Unit(benchmark::kMillisecond);

void BM_TransverseCutTube(benchmark::State& state)
{
  static const cw::TriangleMesh tube = Tube(207, 48); // 19,968 + 96 triangles
  double u = 0.3;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.U0 = u;
    range.U1 = u + 0.2;
    u = u > 0.5 ? 0.3 : u + 0.0137;
    const cw::CutResult cut =
      cw::CutPart(tube, cw::TransverseTubeCuttingVolume(Axis(), range).Mesh);
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(tube.Triangles.size());
}
BENCHMARK(BM_TransverseCutTube)->Unit(benchmark::kMillisecond);

void BM_WedgeCutTube(benchmark::State& state)
{
  static const cw::TriangleMesh tube = Tube(207, 48);
  double v = 0.013;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.V0 = v;
    range.V1 = v + 0.25;
    v = v > 0.3 ? 0.013 : v + 0.0137;
    const cw::CutResult cut = cw::CutPart(tube, cw::WedgeCuttingVolume(Axis(), range).Mesh);
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
}
BENCHMARK(BM_WedgeCutTube)->Unit(benchmark::kMillisecond);

// The interactive path: the part is prepared once (its winding-number hierarchy), as while a
// cut is dragged; each iteration builds the volume and re-cuts.
void BM_InteractiveBoxCutSphere(benchmark::State& state)
{
  static const cw::TriangleMesh sphere = Sphere(100, 101);
  const cw::InteractiveCutter cutter(sphere);
  cw::RigBoxFrame frame;
  frame.ExtentMin = { { -1, -1, -1 } };
  frame.ExtentMax = { { 1, 1, 1 } };
  double u = 0.6;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.U0 = u;
    u = u > 0.7 ? 0.6 : u + 0.0137;
    const cw::CutResult cut = cutter.Cut(cw::BoxCuttingVolume(frame, range));
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(sphere.Triangles.size());
}
BENCHMARK(BM_InteractiveBoxCutSphere)->Unit(benchmark::kMillisecond);

void BM_InteractiveTransverseCutTube(benchmark::State& state)
{
  static const cw::TriangleMesh tube = Tube(207, 48);
  const cw::InteractiveCutter cutter(tube);
  double u = 0.3;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.U0 = u;
    range.U1 = u + 0.2;
    u = u > 0.5 ? 0.3 : u + 0.0137;
    const cw::CutResult cut = cutter.Cut(cw::TransverseTubeCuttingVolume(Axis(), range));
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(tube.Triangles.size());
}
BENCHMARK(BM_InteractiveTransverseCutTube)->Unit(benchmark::kMillisecond);

void BM_InteractiveWedgeCutTube(benchmark::State& state)
{
  static const cw::TriangleMesh tube = Tube(207, 48);
  const cw::InteractiveCutter cutter(tube);
  double v = 0.013;
  for (auto _ : state)
  {
    cw::ParameterRange range;
    range.V0 = v;
    range.V1 = v + 0.25;
    v = v > 0.3 ? 0.013 : v + 0.0137;
    const cw::CutResult cut = cutter.Cut(cw::WedgeCuttingVolume(Axis(), range));
    benchmark::DoNotOptimize(cut.Mesh.Triangles.data());
  }
}
BENCHMARK(BM_InteractiveWedgeCutTube)->Unit(benchmark::kMillisecond);

/// Preparing a part (once per part, when a drag starts).
void BM_InteractivePrepare(benchmark::State& state)
{
  static const cw::TriangleMesh sphere = Sphere(100, 101);
  for (auto _ : state)
  {
    const cw::InteractiveCutter cutter(sphere);
    benchmark::DoNotOptimize(&cutter);
  }
}
BENCHMARK(BM_InteractivePrepare)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
