// Cutaway Studio interactivity (issue 7), on llvmpipe under the private Xvfb:
//  - OpenAndShow: open a model in the main window until its first frame is on screen (read
//    back), for the knee sample, the real knee atlas (../shared/data) and the 115-part engine
//    (goal <= 3 s);
//  - OrbitFrame: one frame of a camera drag (rotate 2 degrees, render) in the plain and the
//    illustrative style, at the window's view size;
//  - HideUndo: hide a part and undo it (two scene rebuilds through the controller);
//  - CutEdit: the tibia's exact cut re-run at a new parameter, rebuilt and drawn;
//  - DragFrame: one frame of a Cut-tool drag of the tibia's cut (issue 7 goal <= 50 ms on the
//    knee atlas): the interactive re-cut of the dragged part and the preview model
//    (counter recut_ms), then the scene rebuilt from the actor cache and drawn (render_ms).
//  - ...Lod variants: the same gestures with the level of detail while interacting (the
//    window's default: above 50,000 shown triangles, decimated copies of about half as many;
//    the dragged part re-cut from its copy); drawn_triangles counts what a frame draws.
// Run: build/tests/bench/bench_studio
#include "cwDisplay.h"
#include "cwIllustrationRenderer.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioLod.h"
#include "qCwStudioWindow.h"

#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkOpenGLRenderWindow.h>

#include <benchmark/benchmark.h>

// Frames profiled under callgrind (--instr-atstart=no): the timed loops only, dumped by name.
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define CW_PROFILE_BEGIN()                                                                         \
  CALLGRIND_START_INSTRUMENTATION;                                                                 \
  CALLGRIND_ZERO_STATS
#define CW_PROFILE_END(name)                                                                       \
  CALLGRIND_DUMP_STATS_AT(name);                                                                   \
  CALLGRIND_STOP_INSTRUMENTATION
#else
#define CW_PROFILE_BEGIN()
#define CW_PROFILE_END(name)
#endif

#include <array>
#include <chrono>
#include <iostream>
#include <memory>

namespace
{

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
const std::string Atlas =
  std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml";
const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

/// Destroyed in main() before the QApplication (a window outliving it crashed at exit).
std::unique_ptr<qCwStudioWindow> w;

qCwStudioWindow* Window()
{
  if (!w)
  {
    w = std::make_unique<qCwStudioWindow>();
    w->resize(1280, 800);
    w->show();
    QCoreApplication::processEvents();
  }
  return w.get();
}

void OpenAndShow(benchmark::State& state, const std::string& path)
{
  qCwStudioWindow* w = Window();
  CW_PROFILE_BEGIN();
  for (auto _ : state)
  {
    if (!w->openFile(QString::fromStdString(path)))
    {
      state.SkipWithError(w->controller()->lastError().toStdString().c_str());
      return;
    }
    QCoreApplication::processEvents();
    benchmark::DoNotOptimize(w->grabView());
  }
  CW_PROFILE_END("OpenAndShow");
  state.counters["parts"] = w->controller()->partCount();
}
BENCHMARK_CAPTURE(OpenAndShow, Knee, Knee)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(OpenAndShow, Engine, Engine)->Unit(benchmark::kMillisecond)->MinTime(2.0);
// The real SPL knee atlas (47 parts, 2.1 M triangles; ../shared/data, skipped when absent).
BENCHMARK_CAPTURE(OpenAndShow, KneeAtlas, Atlas)->Unit(benchmark::kMillisecond)->Iterations(3);

/// The level of detail on (threshold 50,000) or off, its copies made before timing.
void SetLod(qCwStudioWindow* w, bool lod)
{
  w->lodAction()->setChecked(lod);
  if (w->lodThreshold() != 50000)
  {
    w->setLodThreshold(50000);
  }
  w->finishLodCopies();
  QCoreApplication::processEvents();
}

void OrbitFrame(
  benchmark::State& state, const std::string& path, bool illustrative, bool lod = false)
{
  qCwStudioWindow* w = Window();
  if (!w->openFile(QString::fromStdString(path)))
  {
    state.SkipWithError("cannot open");
    return;
  }
  w->controller()->setIllustrative(illustrative);
  SetLod(w, lod);
  QCoreApplication::processEvents();
  w->setInteracting(true); // what the style's StartInteractionEvent does
  state.counters["drawn_triangles"] = double(w->drawnTriangles());
  vtkCamera* camera = w->renderer()->GetActiveCamera();
  CW_PROFILE_BEGIN();
  for (auto _ : state)
  {
    camera->Azimuth(2.0);
    w->renderer()->ResetCameraClippingRange();
    w->renderWindow()->Render();
    // Render() only draws into the widget's framebuffer; finish like a real frame does.
    w->renderWindow()->WaitForCompletion();
  }
  CW_PROFILE_END("OrbitFrame");
  w->setInteracting(false);
  state.counters["width"] = w->view()->width();
  state.counters["height"] = w->view()->height();
}
BENCHMARK_CAPTURE(OrbitFrame, KneePlain, Knee, false)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(OrbitFrame, KneeIllustrative, Knee, true)
  ->Unit(benchmark::kMillisecond)
  ->MinTime(2.0);
BENCHMARK_CAPTURE(OrbitFrame, KneeAtlasPlain, Atlas, false)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(20);
BENCHMARK_CAPTURE(OrbitFrame, KneeAtlasPlainLod, Atlas, false, true)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(20);
BENCHMARK_CAPTURE(OrbitFrame, KneePlainLod, Knee, false, true)
  ->Unit(benchmark::kMillisecond)
  ->MinTime(2.0);
BENCHMARK_CAPTURE(OrbitFrame, EnginePlain, Engine, false)
  ->Unit(benchmark::kMillisecond)
  ->MinTime(2.0);

void HideUndo(benchmark::State& state)
{
  qCwStudioWindow* w = Window();
  w->openFile(QString::fromStdString(Knee));
  for (auto _ : state)
  {
    w->controller()->setPartVisible(15, false);
    w->controller()->undoStack()->undo();
  }
}
BENCHMARK(HideUndo)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// One step of a cut being opened from the properties panel: the tibia's box cut (exact,
/// capped, CGAL corefinement) re-run at a new u1, the scene rebuilt and drawn. The nearest thing
/// to "a frame while dragging a cut" until the interactive cut path (issue 4) lands.
void CutEdit(benchmark::State& state)
{
  qCwStudioWindow* w = Window();
  qCwStudioController* c = w->controller();
  w->openFile(QString::fromStdString(Knee));
  c->startAutoRig();
  while (c->isRigging())
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  if (!c->rig() || !c->addStep("cut", -1, { "Model_96_tibia" }))
  {
    state.SkipWithError(c->lastError().toStdString().c_str());
    return;
  }
  double u1 = 0.3;
  for (auto _ : state)
  {
    u1 = u1 > 0.7 ? 0.3 : u1 + 0.01;
    c->setStepParameter(0, "u1", cw::PipelineValue::FromNumber(u1));
    w->renderWindow()->WaitForCompletion();
  }
}
BENCHMARK(CutEdit)->Unit(benchmark::kMillisecond)->MinTime(2.0);

/// A frame of dragging the tibia's cut face with the Cut tool: the editor's move() (re-cut on
/// the interactive path, preview model) and the redraw, timed apart.
void DragFrame(
  benchmark::State& state, const std::string& path, bool lod = false, bool illustrative = false)
{
  qCwStudioWindow* w = Window();
  qCwStudioController* c = w->controller();
  if (!w->openFile(QString::fromStdString(path)))
  {
    state.SkipWithError("cannot open (../shared/data absent?)");
    return;
  }
  c->startAutoRig();
  while (c->isRigging())
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  const int tibia = cw::FindPart(c->sourceModel(), "Model_96_tibia");
  if (!c->rig() || tibia < 0 || !c->addStep("cut", -1, { "Model_96_tibia" }) ||
    !c->setStepParameter(0, "u1", cw::PipelineValue::FromNumber(0.4)))
  {
    state.SkipWithError(c->lastError().toStdString().c_str());
    return;
  }
  c->setIllustrative(illustrative);
  SetLod(w, lod);
  // Tibia pixels of the view, from its ID render: press on one, drag over the others.
  const int* size = w->renderWindow()->GetSize();
  cw::RenderOptions o;
  o.Width = size[0];
  o.Height = size[1];
  o.Camera = c->camera();
  const cw::PartIdImage ids = cw::RenderPartIds(c->shownModel(), o);
  const int shown = cw::FindPart(c->shownModel(), "Model_96_tibia");
  std::vector<std::array<double, 6>> rays;
  for (int y = 0; y < ids.Height; y += 4)
  {
    for (int x = 0; x < ids.Width; x += 4)
    {
      if (ids.At(x, y) == shown)
      {
        std::array<double, 6> r;
        w->viewRay(x, y, r.data(), r.data() + 3);
        rays.push_back(r);
      }
    }
  }
  qCwStudioCutEditor* e = w->cutEditor();
  auto ray = [&rays](size_t k, int j)
  {
    const auto& r = rays[k % rays.size()];
    return Eigen::Vector3d(r[j], r[j + 1], r[j + 2]);
  };
  w->setInteracting(true); // what the Cut tool's press does
  if (rays.empty() ||
    !e->begin(unsigned(tibia), ray(rays.size() / 2, 0), ray(rays.size() / 2, 3),
      qCwStudioCutEditor::Gesture::Resize, false))
  {
    state.SkipWithError("no tibia under the mouse");
    return;
  }
  double recut = 0, render = 0;
  size_t k = 0;
  CW_PROFILE_BEGIN();
  for (auto _ : state)
  {
    k += 7;
    const auto t0 = std::chrono::steady_clock::now();
    // Re-cut and preview model, then (sceneChanged) the scene rebuilt and drawn.
    e->move(ray(k, 0), ray(k, 3));
    w->renderWindow()->WaitForCompletion();
    const double all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    recut += e->lastRecutSeconds();
    render += all - e->lastRecutSeconds();
  }
  CW_PROFILE_END("DragFrame");
  state.counters["drawn_triangles"] = double(w->drawnTriangles());
  e->cancel();
  w->setInteracting(false);
  state.counters["recut_ms"] = 1e3 * recut / double(state.iterations());
  state.counters["render_ms"] = 1e3 * render / double(state.iterations());
  state.counters["tibia_triangles"] =
    double(cw::GetPartMesh(c->sourceModel(), unsigned(tibia))->GetNumberOfCells());
}
BENCHMARK_CAPTURE(DragFrame, Knee, Knee)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DragFrame, KneeAtlas, Atlas)->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(DragFrame, KneeLod, Knee, true)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK_CAPTURE(DragFrame, KneeAtlasLod, Atlas, true)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(20);
BENCHMARK_CAPTURE(DragFrame, KneeAtlasIllustrative, Atlas, false, true)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(10);
BENCHMARK_CAPTURE(DragFrame, KneeAtlasIllustrativeLod, Atlas, true, true)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(20);

} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::cerr << "bench_studio: " << why << "\n";
    return 1;
  }
  cw::UseSoftwareRendering();
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
    QString::fromStdString(std::string(CUTAWAY_BINARY_DIR) + "/test-tmp/bench-settings"));
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CutawayBench");
  QApplication::setApplicationName("StudioBench");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  w.reset();
  return 0;
}
