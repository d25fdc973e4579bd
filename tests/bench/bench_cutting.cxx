// Re-cut time of one part (Li et al. 2007, sections 5.1 and 7.1: a cut is dragged, so each
// change of the range rebuilds the cutting volume and re-cuts the part). Parts of about 20k
// triangles: a UV sphere cut by a box, a closed tube cut transversely, a cylinder cut by a
// wedge. Goal (issue 4): <= 30 ms for box and tube cuts on the interactive path; this measures
// the exact path (cw::CutPart, CGAL corefinement + winding-number caps). Run e.g.
//   build/tests/bench/bench_cutting --benchmark_min_time=2
#include "cwCut.h"
#include "cwCutModel.h"
#include "cwCuttingVolume.h"
#include "cwInteractiveCut.h"
#include "cwModelReader.h"
#include "cwRigModel.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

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

// Real parts: per model, the largest part of each mapping type, re-cut on both paths (the
// exact path refuses self-intersecting CAD and atlas parts; that is reported as an error row).
struct RealPart
{
  std::string Label;
  cw::TriangleMesh Mesh;
  cw::RigPart Rig;
  cw::CutRequest Cut;
};

void RealCut(benchmark::State& state, std::shared_ptr<RealPart> part, bool interactive)
{
  std::unique_ptr<cw::InteractiveCutter> cutter;
  if (interactive)
  {
    cutter = std::make_unique<cw::InteractiveCutter>(part->Mesh);
  }
  double shift = 0.0;
  int caps = 0;
  for (auto _ : state)
  {
    cw::CutRequest cut = part->Cut; // a drag: the range moves a little every frame
    cut.Range.U0 += shift;
    cut.Range.U1 += shift;
    shift = shift > 0.05 ? 0.0 : shift + 0.0137;
    const cw::CuttingVolume volume = cw::PartCuttingVolume(part->Rig, cut);
    const cw::CutResult r =
      interactive ? cutter->Cut(volume) : cw::CutPart(part->Mesh, volume.Mesh);
    if (!r.Ok)
    {
      state.SkipWithError(("refused: " + r.Error).c_str());
      return;
    }
    caps = r.NumberOfCapTriangles;
    benchmark::DoNotOptimize(r.Mesh.Triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(part->Mesh.Triangles.size());
  state.counters["caps"] = caps;
}

void RegisterModel(const std::string& label, const std::string& path,
  const std::map<std::string, cw::PartType>& types)
{
  if (!std::filesystem::exists(path))
  {
    std::fprintf(stderr, "bench_cutting: %s is absent; its benchmarks are skipped\n", path.c_str());
    return;
  }
  auto model = cw::ReadModel(path);
  cw::RigModelOptions options;
  options.Types = types;
  const cw::Rig rig = cw::RigModel(model, path, options);
  // The largest part per cut kind.
  struct Kind
  {
    const char* Name;
    std::vector<cw::PartType> Types;
    cw::CutRequest Cut;
  };
  std::vector<Kind> kinds(3);
  kinds[0] = { "box", { cw::PartType::Box }, {} };
  kinds[0].Cut.Range.U0 = 0.4;
  kinds[0].Cut.Range.U1 = 0.7;
  kinds[1] = { "transverse", { cw::PartType::LongTube, cw::PartType::ShortTube }, {} };
  kinds[1].Cut.Range.U0 = 0.3;
  kinds[1].Cut.Range.U1 = 0.5;
  kinds[2] = { "wedge", { cw::PartType::ShortTube, cw::PartType::LongTube }, {} };
  kinds[2].Cut.HasVW = true;
  kinds[2].Cut.Range.U0 = 0.1;
  kinds[2].Cut.Range.U1 = 0.8;
  kinds[2].Cut.Range.V0 = 0.013;
  kinds[2].Cut.Range.V1 = 0.263;
  for (const Kind& kind : kinds)
  {
    int best = -1;
    size_t bestTriangles = 0;
    // Short tubes first for wedges, long tubes first for transverse cuts.
    for (cw::PartType type : kind.Types)
    {
      for (size_t i = 0; i < rig.Parts.size(); ++i)
      {
        if (rig.Parts[i].Type != type)
        {
          continue;
        }
        const int index = cw::FindPart(model, rig.Parts[i].Name);
        const size_t n = index < 0 ? 0 : cw::GetPartMesh(model, index)->GetNumberOfPolys();
        if (n > bestTriangles)
        {
          best = static_cast<int>(i);
          bestTriangles = n;
        }
      }
      if (best >= 0)
      {
        break;
      }
    }
    if (best < 0)
    {
      continue;
    }
    auto part = std::make_shared<RealPart>();
    part->Rig = rig.Parts[best];
    part->Mesh = cw::ToTriangleMesh(cw::GetPartMesh(model, cw::FindPart(model, part->Rig.Name)));
    part->Cut = kind.Cut;
    part->Cut.Part = part->Rig.Name;
    for (const bool interactive : { true, false })
    {
      const std::string name = std::string("Real/") + label + "/" + kind.Name + "/" +
        part->Rig.Name + (interactive ? "/interactive" : "/exact");
      benchmark::RegisterBenchmark(name.c_str(), RealCut, part, interactive)
        ->Unit(benchmark::kMillisecond);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  RegisterModel("engine",
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb",
    { { "body_2", cw::PartType::ShortTube }, { "body_1", cw::PartType::Box } });
  RegisterModel("knee-atlas", std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data", {});
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
