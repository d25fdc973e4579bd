// Rigging times of real models (Li et al. 2007, section 6: the automatic mappings of every
// part): the 115-part engine (goal <= 3 s) and the 47-part knee atlas (2.13M triangles, goal
// <= 5 s), on one core (rigging runs on the calling thread). Loading is not timed.
#include "cwModelReader.h"
#include "cwRigModel.h"

#include <benchmark/benchmark.h>

#include <filesystem>

namespace
{

void Rig(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  auto model = cw::ReadModel(path);
  for (auto _ : state)
  {
    const cw::Rig rig = cw::RigModel(model, path);
    benchmark::DoNotOptimize(rig.Parts.data());
  }
  state.counters["parts"] = cw::GetNumberOfParts(model);
  state.counters["triangles"] = static_cast<double>(cw::GetNumberOfTriangles(model));
}

} // namespace

BENCHMARK_CAPTURE(Rig, Engine,
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb")
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3);
BENCHMARK_CAPTURE(Rig, KneeAtlas, std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data")
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3);

BENCHMARK_MAIN();
