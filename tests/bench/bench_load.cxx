// Load times of real models: the knee atlas (as a folder of 47 legacy VTK files and as its
// Slicer scene), the 115-part engine (glTF binary), and the bundled knee sample.
#include "cwModelReader.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace
{

void Load(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  vtkIdType triangles = 0;
  unsigned int parts = 0;
  for (auto _ : state)
  {
    auto model = cw::ReadModel(path);
    triangles = cw::GetNumberOfTriangles(model);
    parts = cw::GetNumberOfParts(model);
    benchmark::DoNotOptimize(model.Get());
  }
  state.counters["parts"] = parts;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles/s"] = benchmark::Counter(
    static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK_CAPTURE(Load, KneeAtlasFolder, std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data")
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Load, KneeAtlasScene,
  std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml")
  ->Unit(benchmark::kMillisecond);
// Issue 21: the same 47 files through the atlas's atlasStructure.json (names, colours, groups).
BENCHMARK_CAPTURE(
  Load, KneeAtlasStructure, std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/atlasStructure.json")
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Load, Engine,
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb")
  ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(
  Load, KneeSample, std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml")
  ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
