// Frame time of the illustrative style against the plain one, side by side, at 800x600 on Mesa
// llvmpipe (Li et al. 2007 needed seconds for edge shadows; the goal is every frame, at most
// twice the plain frame time): the 115-part engine and the whole knee atlas (2.1M triangles,
// skipped when /work/shared/data is absent). Each iteration turns the camera by one degree
// and renders one frame to completion (glFinish); shader compilation and uploads happen in a
// warm-up frame outside the timing. The illustrative runs report ratio_vs_plain (wall time)
// and cpu_ratio_vs_plain (process CPU time, rasteriser threads included: steadier on a shared
// machine). Use --benchmark_repetitions=5 and read the medians. FramePair/* interleave the
// two styles frame by frame in one loop and report both times and their ratio: on a shared,
// loaded machine those are the figures to quote.
#include "cwDisplay.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

namespace
{

std::map<std::string, vtkSmartPointer<vtkPartitionedDataSetCollection>>& Models()
{
  static std::map<std::string, vtkSmartPointer<vtkPartitionedDataSetCollection>> models;
  return models;
}

/// Plain frame times per model: {wall, process CPU} seconds.
std::map<std::string, std::pair<double, double>>& PlainSeconds()
{
  static std::map<std::string, std::pair<double, double>> seconds;
  return seconds;
}

/// CPU seconds of the whole process, llvmpipe's rasteriser threads included: less sensitive
/// than wall time to other work on a shared machine.
double ProcessCpuSeconds()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

enum Variant
{
  Plain,
  Illustrative,
  NoShadows // depth cueing and emphasis only: the pass's fixed cost
};

void Frame(benchmark::State& state, const std::string& path, int variant)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  auto& model = Models()[path];
  if (!model)
  {
    model = cw::ReadModel(path);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  const bool illustrative = variant != Plain;
  cw::IllustrationStyle style = cw::IllustrativeStyle();
  if (variant == NoShadows)
  {
    style.EdgeShadows.Enabled = false;
    style.EdgeShading.Enabled = false;
  }
  if (illustrative)
  {
    cw::AddIllustrationActors(renderer, model, style);
    cw::InstallIllustrationPass(renderer, style, model);
  }
  else
  {
    cw::AddModelActors(renderer, model);
  }
  cw::RenderOptions options;
  options.Azimuth = 35;
  options.Elevation = 25;
  cw::ApplyRenderCamera(renderer, model, options);
  window->Render(); // warm-up: shaders, buffers
  window->WaitForCompletion();

  double seconds = 0, cpu = 0;
  long frames = 0;
  for (auto _ : state)
  {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    renderer->GetActiveCamera()->Azimuth(1.0);
    renderer->ResetCameraClippingRange();
    window->Render();
    window->WaitForCompletion();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += ProcessCpuSeconds() - c0;
    ++frames;
  }
  const double perFrame = frames ? seconds / frames : 0;
  const double cpuPerFrame = frames ? cpu / frames : 0;
  state.counters["cpu_ms"] = 1e3 * cpuPerFrame;
  if (!illustrative)
  {
    PlainSeconds()[path] = { perFrame, cpuPerFrame };
  }
  else if (PlainSeconds().count(path) && PlainSeconds()[path].first > 0)
  {
    state.counters["ratio_vs_plain"] = perFrame / PlainSeconds()[path].first;
    state.counters["cpu_ratio_vs_plain"] = cpuPerFrame / PlainSeconds()[path].second;
  }
  state.counters["triangles"] = static_cast<double>(cw::GetNumberOfTriangles(model));
  state.counters["fps"] =
    benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
  window->Finalize();
}

/// One window set up in a style, the camera as in Frame.
struct StyledWindow
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  StyledWindow(vtkPartitionedDataSetCollection* model, bool illustrative)
  {
    this->Renderer->SetBackground(1, 1, 1);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(800, 600);
    this->Window->AddRenderer(this->Renderer);
    if (illustrative)
    {
      const cw::IllustrationStyle style = cw::IllustrativeStyle();
      cw::AddIllustrationActors(this->Renderer, model, style);
      cw::InstallIllustrationPass(this->Renderer, style, model);
    }
    else
    {
      cw::AddModelActors(this->Renderer, model);
    }
    cw::RenderOptions options;
    options.Azimuth = 35;
    options.Elevation = 25;
    cw::ApplyRenderCamera(this->Renderer, model, options);
    this->Window->Render(); // warm-up: shaders, buffers
    this->Window->WaitForCompletion();
  }
  ~StyledWindow() { this->Window->Finalize(); }
  /// One frame after a one-degree turn: {wall, process CPU} seconds.
  std::pair<double, double> Frame()
  {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = ProcessCpuSeconds();
    this->Renderer->GetActiveCamera()->Azimuth(1.0);
    this->Renderer->ResetCameraClippingRange();
    this->Window->Render();
    this->Window->WaitForCompletion();
    return { std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
      ProcessCpuSeconds() - c0 };
  }
};

/// Plain and illustrative frames interleaved in one loop (same camera path, same moment of a
/// loaded machine's load): each iteration renders one plain and one illustrative frame, in
/// alternating order. The ratio that issue 6 asks for, least sensitive to other work.
void FramePair(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  auto& model = Models()[path];
  if (!model)
  {
    model = cw::ReadModel(path);
  }
  StyledWindow plain(model, false);
  StyledWindow illustrative(model, true);
  double wall[2] = { 0, 0 }, cpu[2] = { 0, 0 };
  long frames = 0;
  for (auto _ : state)
  {
    const bool plainFirst = frames % 2 == 0;
    for (int k = 0; k < 2; ++k)
    {
      const bool isPlain = (k == 0) == plainFirst;
      const auto t = (isPlain ? plain : illustrative).Frame();
      wall[isPlain ? 0 : 1] += t.first;
      cpu[isPlain ? 0 : 1] += t.second;
    }
    ++frames;
  }
  if (frames == 0 || wall[0] <= 0 || cpu[0] <= 0)
  {
    return;
  }
  state.counters["plain_ms"] = 1e3 * wall[0] / frames;
  state.counters["illustrative_ms"] = 1e3 * wall[1] / frames;
  state.counters["plain_cpu_ms"] = 1e3 * cpu[0] / frames;
  state.counters["illustrative_cpu_ms"] = 1e3 * cpu[1] / frames;
  state.counters["ratio"] = wall[1] / wall[0];
  state.counters["cpu_ratio"] = cpu[1] / cpu[0];
  state.counters["triangles"] = static_cast<double>(cw::GetNumberOfTriangles(model));
}

/// Live labels (issue 6): per camera move (one degree), the ID render of the parts
/// (cw::PartIdRenderer, kept between moves as the studio keeps it) and the two-column layout
/// (cw::AddLabels: anchors, text boxes, layout, props), at 800x600. Counters: id_ms,
/// layout_ms, labels (placed).
void LabelLayout(benchmark::State& state, const std::string& path)
{
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError((path + " is absent").c_str());
    return;
  }
  auto& model = Models()[path];
  if (!model)
  {
    model = cw::ReadModel(path);
  }
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  cw::RenderOptions options;
  options.Width = 800;
  options.Height = 600;
  options.Azimuth = 35;
  options.Elevation = 25;
  const cw::CameraParameters start = cw::ApplyRenderCamera(renderer, model, options);
  options.Azimuth = options.Elevation = 0;
  cw::PartIdRenderer ids;
  cw::LabelStyle style;
  style.Enabled = true;
  double idSeconds = 0, layoutSeconds = 0;
  long frames = 0, placed = 0;
  cw::CameraParameters camera = start;
  for (auto _ : state)
  {
    renderer->RemoveAllViewProps();
    renderer->GetActiveCamera()->Azimuth(1.0);
    camera.Position = { { renderer->GetActiveCamera()->GetPosition()[0],
      renderer->GetActiveCamera()->GetPosition()[1],
      renderer->GetActiveCamera()->GetPosition()[2] } };
    options.Camera = camera;
    const auto t0 = std::chrono::steady_clock::now();
    const cw::PartIdImage image = ids.Render(model, options);
    const auto t1 = std::chrono::steady_clock::now();
    const cw::LabelReport report = cw::AddLabels(renderer, model, image, style);
    const auto t2 = std::chrono::steady_clock::now();
    idSeconds += std::chrono::duration<double>(t1 - t0).count();
    layoutSeconds += std::chrono::duration<double>(t2 - t1).count();
    placed = 0;
    for (const auto& p : report.Placements)
    {
      placed += p.Placed ? 1 : 0;
    }
    ++frames;
  }
  if (frames > 0)
  {
    state.counters["id_ms"] = 1e3 * idSeconds / frames;
    state.counters["layout_ms"] = 1e3 * layoutSeconds / frames;
    state.counters["labels"] = static_cast<double>(placed);
  }
  window->Finalize();
}

const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
const std::string Atlas = std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data";

} // namespace

// Plain first, then illustrative, per model: the ratio needs the plain time.
BENCHMARK_CAPTURE(Frame, EnginePlain, Engine, Plain)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Frame, EngineIllustrative, Engine, Illustrative)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK_CAPTURE(Frame, EngineIllustrativeNoShadows, Engine, NoShadows)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK_CAPTURE(Frame, KneeAtlasPlain, Atlas, Plain)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK_CAPTURE(Frame, KneeAtlasIllustrative, Atlas, Illustrative)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Interleaved: the figures to quote (see FramePair).
BENCHMARK_CAPTURE(FramePair, Engine, Engine)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(FramePair, KneeAtlas, Atlas)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_CAPTURE(LabelLayout, Engine, Engine)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(LabelLayout, KneeAtlas, Atlas)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::fprintf(stderr, "bench_render: %s\n", why.c_str());
    return 1;
  }
  cw::UseSoftwareRendering();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
