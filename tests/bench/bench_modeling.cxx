// The modeling-by-example session in Cutaway Studio (Funkhouser et al. 2004, Fig. 2; issues 8,
// 9, 10): each step as the studio runs it (the controller's edit, the model rebuilt, the
// pipeline re-run, the scene redrawn), on llvmpipe under the private Xvfb, on real models:
//  - Paste / Transform / InsertBox: one model edit plus its undo on the 115-part engine;
//  - AlignToBox: vtkCwOptimalAligner's kernel (64^3, B = 16, on the worker) moving an engine
//    part onto an inserted box, and the edit;
//  - SaveGlb: the edited engine written as a multi-part .glb;
//  - TextSearch / PartInWholeSearch: over a database of retrieval-dev (one model per class,
//    68 models, indexed once before the runs; ../shared/data);
//  - ScissorsStroke: the least-cost closed cut proposed for a stroke across the middle of the
//    knee atlas's tibia (../shared/data), and Accept (split, edit, redraw).
// Run: build/tests/bench/bench_modeling
#include "cwDisplay.h"
#include "cwModel.h"
#include "cwShapeIndex.h"
#include "qCwModelingPanel.h"
#include "qCwStudioController.h"
#include "qCwStudioWindow.h"

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTreeWidget>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

namespace
{

const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
const std::string Retrieval = std::string(CUTAWAY_SHARED_DATA) + "/retrieval-dev";
const std::string Work = std::string(CUTAWAY_BINARY_DIR) + "/test-tmp/bench-modeling";

qCwStudioWindow* Window()
{
  static std::unique_ptr<qCwStudioWindow> w;
  if (!w)
  {
    w = std::make_unique<qCwStudioWindow>();
    w->resize(1280, 800);
    w->show();
    QCoreApplication::processEvents();
  }
  return w.get();
}

qCwModelingController* Modeling()
{
  return Window()->findChild<qCwModelingPanel*>()->modeling();
}

bool OpenEngine(benchmark::State& state)
{
  qCwStudioWindow* w = Window();
  if (!w->openFile(QString::fromStdString(Engine)))
  {
    state.SkipWithError(w->controller()->lastError().toStdString().c_str());
    return false;
  }
  QCoreApplication::processEvents();
  return true;
}

/// The engine's part with the most triangles.
unsigned int LargestPart(qCwStudioController* c)
{
  unsigned int best = 0;
  for (unsigned int i = 0; i < c->partCount(); ++i)
  {
    if (cw::GetPartMesh(c->sourceModel(), i)->GetNumberOfPolys() >
      cw::GetPartMesh(c->sourceModel(), best)->GetNumberOfPolys())
    {
      best = i;
    }
  }
  return best;
}

void Paste(benchmark::State& state)
{
  if (!OpenEngine(state))
  {
    return;
  }
  qCwStudioController* c = Window()->controller();
  Modeling()->copyPart(LargestPart(c));
  for (auto _ : state)
  {
    if (Modeling()->pastePart() < 0)
    {
      state.SkipWithError(c->lastError().toStdString().c_str());
      return;
    }
    c->undoStack()->undo();
  }
  state.counters["parts"] = c->partCount();
}
BENCHMARK(Paste)->Unit(benchmark::kMillisecond)->Iterations(10);

void Transform(benchmark::State& state)
{
  if (!OpenEngine(state))
  {
    return;
  }
  qCwStudioController* c = Window()->controller();
  const unsigned int part = LargestPart(c);
  const std::array<double, 16> m{ { 0, -1, 0, 10, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 } };
  for (auto _ : state)
  {
    Modeling()->transformPart(part, m);
    c->undoStack()->undo();
  }
}
BENCHMARK(Transform)->Unit(benchmark::kMillisecond)->Iterations(10);

void InsertBox(benchmark::State& state)
{
  if (!OpenEngine(state))
  {
    return;
  }
  qCwStudioController* c = Window()->controller();
  for (auto _ : state)
  {
    Modeling()->insertBox({ { 0, 0, 0 } }, { { 100, 50, 50 } });
    c->undoStack()->undo();
  }
}
BENCHMARK(InsertBox)->Unit(benchmark::kMillisecond)->Iterations(10);

void AlignToBox(benchmark::State& state)
{
  if (!OpenEngine(state))
  {
    return;
  }
  qCwStudioController* c = Window()->controller();
  const unsigned int part = LargestPart(c);
  const int box = Modeling()->insertBox({ { 0, 0, 0 } }, { { 100, 50, 50 } });
  for (auto _ : state)
  {
    if (!Modeling()->alignPart(part, unsigned(box)))
    {
      state.SkipWithError("alignment failed");
      return;
    }
    state.PauseTiming();
    c->undoStack()->undo();
    state.ResumeTiming();
  }
  state.counters["triangles"] = cw::GetPartMesh(c->sourceModel(), part)->GetNumberOfPolys();
  state.counters["distance"] = Modeling()->lastAlignment().Distance;
}
BENCHMARK(AlignToBox)->Unit(benchmark::kMillisecond)->Iterations(3);

void SaveGlb(benchmark::State& state)
{
  if (!OpenEngine(state))
  {
    return;
  }
  std::filesystem::create_directories(Work);
  Modeling()->insertBox({ { 0, 0, 0 } }, { { 100, 50, 50 } });
  const QString path = QString::fromStdString(Work + "/engine-edited.glb");
  for (auto _ : state)
  {
    if (!Modeling()->saveGlb(path))
    {
      state.SkipWithError("save failed");
      return;
    }
  }
  state.counters["bytes"] = double(std::filesystem::file_size(path.toStdString()));
}
BENCHMARK(SaveGlb)->Unit(benchmark::kMillisecond)->Iterations(5);

/// retrieval-dev, one model per class, indexed once (no thumbnails).
bool OpenDatabase(benchmark::State& state)
{
  static bool built = false;
  if (!std::filesystem::exists(Retrieval + "/labels.csv"))
  {
    state.SkipWithError("../shared/data/retrieval-dev is absent");
    return false;
  }
  const std::string root = Work + "/retrieval-one-per-class";
  const std::string db = Work + "/retrieval-db";
  if (!built)
  {
    std::filesystem::create_directories(root);
    std::ifstream labels(Retrieval + "/labels.csv");
    std::string line;
    std::getline(labels, line);
    std::set<std::string> classes;
    while (std::getline(labels, line))
    {
      const std::string cls = line.substr(0, line.find(','));
      const std::string rel = line.substr(line.find(',') + 1);
      if (classes.insert(cls).second)
      {
        std::filesystem::create_directories(root + "/" + cls);
        std::error_code ec;
        std::filesystem::create_symlink(Retrieval + "/" + rel, root + "/" + rel, ec);
      }
    }
    cw::ShapeIndexOptions o;
    o.Root = root;
    o.Database = db;
    o.Jobs = 2;
    o.Dimensions = 32;
    const cw::ShapeIndexReport r = cw::BuildShapeIndex(o);
    std::cerr << "bench_modeling: indexed " << r.Files << " models in " << r.Seconds << " s\n";
    built = true;
  }
  return Modeling()->openDatabase(QString::fromStdString(db));
}

void TextSearch(benchmark::State& state)
{
  if (!OpenDatabase(state))
  {
    return;
  }
  for (auto _ : state)
  {
    Modeling()->searchText("round table");
    QCoreApplication::processEvents(); // the thumbnail grid is refilled
  }
  state.counters["results"] = double(Modeling()->results().size());
}
BENCHMARK(TextSearch)->Unit(benchmark::kMillisecond)->Iterations(20);

void PartInWholeSearch(benchmark::State& state)
{
  if (!OpenEngine(state) || !OpenDatabase(state))
  {
    return;
  }
  const unsigned int part = LargestPart(Window()->controller());
  for (auto _ : state)
  {
    if (!Modeling()->searchSimilarToPart(part, 10.0))
    {
      state.SkipWithError("search failed");
      return;
    }
  }
}
BENCHMARK(PartInWholeSearch)->Unit(benchmark::kMillisecond)->Iterations(5);

void ScissorsStroke(benchmark::State& state)
{
  const std::string model =
    std::string(CUTAWAY_SHARED_DATA) + "/knee-atlas/Data/Model_96_tibia.vtk";
  qCwStudioWindow* w = Window();
  if (!std::filesystem::exists(model) || !w->openFile(QString::fromStdString(model)))
  {
    state.SkipWithError("../shared/data/knee-atlas/Data/Model_96_tibia.vtk cannot be opened");
    return;
  }
  QCoreApplication::processEvents();
  // A stroke across the model (the cut of Fig. 3): along the row at half its drawn height,
  // over the longest run of model pixels, 4 px inside its silhouette at both ends.
  vtkSmartPointer<vtkImageData> img = w->grabView();
  int dims[3];
  img->GetDimensions(dims);
  auto drawn = [&](int x, int y)
  {
    const auto* p = static_cast<unsigned char*>(img->GetScalarPointer(x, y, 0));
    return p[0] < 250 || p[1] < 250 || p[2] < 250;
  };
  int low = -1, high = -1;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      if (drawn(x, y))
      {
        low = low < 0 ? y : low;
        high = y;
        break;
      }
    }
  }
  const int row = (low + high) / 2;
  int bestStart = -1, bestLength = 0;
  for (int x = 0, start = -1; x <= dims[0]; ++x)
  {
    const bool in = x < dims[0] && drawn(x, row);
    if (in && start < 0)
    {
      start = x;
    }
    if (!in && start >= 0)
    {
      if (x - start > bestLength)
      {
        bestLength = x - start;
        bestStart = start;
      }
      start = -1;
    }
  }
  if (low < 0 || bestLength < 30)
  {
    state.SkipWithError("the model is not drawn in the view");
    return;
  }
  cw::Stroke s;
  s.Camera = w->findChild<qCwModelingPanel*>()->viewCamera();
  s.Width = w->renderWindow()->GetSize()[0];
  s.Height = w->renderWindow()->GetSize()[1];
  s.Radius = std::min(30.0, std::max(6.0, 0.2 * bestLength)); // as test_scissors_shared
  for (int x = bestStart + 4; x <= bestStart + bestLength - 5; x += 4)
  {
    s.Points.push_back({ { double(x), double(s.Height - 1 - row) } });
  }
  qCwStudioController* c = w->controller();
  std::string error;
  auto watch = QObject::connect(Modeling(), &qCwModelingController::errorOccurred,
    [&](const QString&, const QString& m) { error = m.toStdString(); });
  for (auto _ : state)
  {
    if (!Modeling()->scissorStroke(0, s))
    {
      state.SkipWithError(error.c_str());
      QObject::disconnect(watch);
      return;
    }
    if (!Modeling()->acceptCut())
    {
      state.SkipWithError(error.c_str());
      QObject::disconnect(watch);
      return;
    }
    state.PauseTiming();
    c->undoStack()->undo();
    state.ResumeTiming();
  }
  QObject::disconnect(watch);
  state.counters["triangles"] = cw::GetPartMesh(c->sourceModel(), 0)->GetNumberOfPolys();
}
BENCHMARK(ScissorsStroke)->Unit(benchmark::kMillisecond)->Iterations(3);

} // namespace

int main(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::cerr << "bench_modeling: " << why << "\n";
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
  QApplication::setApplicationName("ModelingBench");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
