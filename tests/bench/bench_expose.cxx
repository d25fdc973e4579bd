// Automatic cutaways (issue 5), at 512x512: the occlusion graph of one view (goal <= 2 s) by
// the two measurements: OcclusionGraph renders ID images on Mesa llvmpipe (one per layer, the
// alone counts batched), OcclusionGraphFragments rasterizes once in software into an A-buffer
// (cwFragmentBuffer.h, the model's triangles converted in the loop too), with the layer and
// edge counts of each to compare; and the solve after the graph
// (view rays of the model, then the inset solver for the part with the most occluders among
// those covering at least 2000 pixels; goal
// <= 1 s), on the 115-part engine and the whole knee atlas (2.1M triangles; skipped when
// /work/shared/data is absent). The exact cut and the verification render are not part of the
// solve; `cutaway expose --json` reports them. Camera: the default view at azimuth 35,
// elevation 25. CPU time is the whole process's (llvmpipe and the rasterizer both run
// threads). Run: nice build/tests/bench/bench_expose --benchmark_repetitions=3
#include "cwDisplay.h"
#include "cwInsetSolver.h"
#include "cwModelFragments.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwRigModel.h"
#include "cwViewRays.h"
#include "cwVisibilityRenderer.h"

#include <vtkNew.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>

namespace
{

struct Scene
{
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  cw::CameraParameters Camera;
  cw::OcclusionGraph Graph;
  std::vector<cw::PartMapping> Mappings;
  std::unique_ptr<cw::ModelRayCaster> Caster;
  int Target = -1;
};

constexpr int Size = 512;

Scene* Load(const std::string& path, bool withRig)
{
  static std::map<std::string, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[path];
  if (!s)
  {
    s = std::make_unique<Scene>();
    s->Model = cw::ReadModel(path);
    vtkNew<vtkRenderer> renderer;
    s->Camera = cw::ApplyCamera(renderer, cw::DefaultCamera(s->Model), 35.0, 25.0);
  }
  if (withRig && s->Mappings.empty())
  {
    s->Graph = cw::ComputeVisibilityGraph(s->Model, s->Camera, Size, Size);
    const cw::Rig rig = cw::RigModel(s->Model, path);
    for (const auto& p : rig.Parts)
    {
      s->Mappings.emplace_back(p);
    }
    s->Caster = std::make_unique<cw::ModelRayCaster>(s->Model);
    size_t most = 0;
    for (int p = 0; p < s->Graph.NumberOfParts(); ++p)
    {
      // The deepest part that is large enough to see (a hidden screw gives no work).
      const size_t a = s->Graph.Ancestors(p).size();
      if (a > most && s->Graph.AlonePixels[p] >= 2000)
      {
        most = a;
        s->Target = p;
      }
    }
  }
  return s.get();
}

void OcclusionGraph(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  Scene* s = Load(path, false);
  cw::OcclusionGraph g;
  for (auto _ : state)
  {
    g = cw::ComputeVisibilityGraph(s->Model, s->Camera, Size, Size);
  }
  state.counters["parts"] = g.NumberOfParts();
  state.counters["layers"] = static_cast<double>(g.Layers.size());
  state.counters["edges"] = static_cast<double>(g.Edges.size());
  state.counters["renders"] = g.Renders;
}

void OcclusionGraphFragments(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  Scene* s = Load(path, false);
  cw::OcclusionGraph g;
  size_t fragments = 0;
  for (auto _ : state)
  {
    cw::FragmentBufferParameters raster;
    raster.Width = raster.Height = Size;
    cw::FragmentVisibility m(cw::ModelRasterMeshes(s->Model), s->Camera, raster);
    g = cw::ComputeOcclusionGraph(m);
    fragments = m.Buffer().NumberOfFragments();
  }
  state.counters["parts"] = g.NumberOfParts();
  state.counters["layers"] = static_cast<double>(g.Layers.size());
  state.counters["edges"] = static_cast<double>(g.Edges.size());
  state.counters["fragments"] = static_cast<double>(fragments);
}

void SolveAfterGraph(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  Scene* s = Load(path, true);
  cw::AutomaticCutaway sol;
  size_t rays = 0;
  for (auto _ : state)
  {
    cw::InsetProblem problem;
    problem.Mappings = s->Mappings;
    problem.Graph = s->Graph;
    problem.Rays = s->Caster->CastGrid(s->Camera, Size, Size, 4);
    rays = problem.Rays.size();
    sol = cw::SolveAutomaticCutaway(problem, { s->Target });
  }
  int open = 0;
  for (const auto& c : sol.Final.Cuts)
  {
    open += c.Open;
  }
  state.counters["rays"] = static_cast<double>(rays);
  state.counters["target_occluders"] = static_cast<double>(s->Graph.Ancestors(s->Target).size());
  state.counters["cuts_open"] = open;
}

const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
const std::string Atlas = std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data";

BENCHMARK_CAPTURE(OcclusionGraph, Engine, Engine)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(OcclusionGraphFragments, Engine, Engine)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(SolveAfterGraph, Engine, Engine)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(OcclusionGraph, KneeAtlas, Atlas)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(OcclusionGraphFragments, KneeAtlas, Atlas)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(SolveAfterGraph, KneeAtlas, Atlas)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->MeasureProcessCPUTime();

} // namespace

int main(int argc, char** argv)
{
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::fprintf(stderr, "bench_expose: %s\n", why.c_str());
    return 5;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
