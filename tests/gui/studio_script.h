// A scripted Cutaway Studio session for soaks (issue 11, item 5): random cut drags on the
// knee sample with the Cut tool (synthesized mouse events on the VTK widget: left, middle,
// with and without Ctrl), random undo and redo, and an Expose every ExposeEvery drags; the
// resident set size (/proc/self/statm) sampled every SampleEvery drags. Shared by the short
// GUI test (tests/gui/test_studio_cuts) and the long soak (tests/bench/soak_studio).
#ifndef studio_script_h
#define studio_script_h

#include "cwGuiTestFixture.h"
#include "cwIllustrationRenderer.h"
#include "cwModelRenderer.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioExposer.h"
#include "qCwStudioWindow.h"

#include <QAction>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>
#include <QUndoStack>

#include <QVTKOpenGLNativeWidget.h>

#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace cwstudio
{

struct SoakOptions
{
  int Drags = 1000;
  int ExposeEvery = 100;
  int SampleEvery = 50;
  /// Drags before the reference sample: the undo history (100 steps) fills by then.
  int WarmUp = 300;
  unsigned Seed = 7;
  std::vector<std::string> CutParts = { "Model_96_tibia", "Model_97_fibula", "Model_98_patella",
    "Model_22_popliteus_muscle" };
  std::string Target = "Model_31_anterior_cruciate_ligament";
  /// Called with each sample (drag, kB) as it is taken (the long soak streams its curve).
  std::function<void(int, long)> OnSample;
};

struct SoakReport
{
  long Start = 0, AfterWarmUp = 0, PeakAfterWarmUp = 0, Peak = 0, End = 0; ///< RSS, kB
  std::vector<std::pair<int, long>> Samples;                               ///< (drag, kB)
  int Drags = 0;   ///< drags that changed a cut (one undo step each)
  int Exposes = 0; ///< exposes applied
  int Undos = 0, Redos = 0;
  double Seconds = 0.0;
  std::string Error;
};

inline long ResidentKb()
{
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

/// Runs the session on a window that shows the rigged knee sample. Adds a cut step (opened to
/// a random range) on each of options.CutParts first.
inline SoakReport RunSoak(qCwStudioWindow* w, const SoakOptions& options)
{
  SoakReport r;
  QElapsedTimer clock;
  clock.start();
  qCwStudioController* c = w->controller();
  std::mt19937 rng(options.Seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (const std::string& name : options.CutParts)
  {
    if (!c->addStep("cut", -1, { QString::fromStdString(name) }))
    {
      r.Error = "cannot add a cut on " + name + ": " + c->lastError().toStdString();
      return r;
    }
    const int s = int(c->pipeline().Steps.size()) - 1;
    const double a = 0.2 + 0.3 * uniform(rng);
    // u1 first: a new cut step is closed (u0 = u1), so raising u0 first would be refused.
    if (!c->setStepParameter(s, "u1", cw::PipelineValue::FromNumber(a + 0.3)) ||
      !c->setStepParameter(s, "u0", cw::PipelineValue::FromNumber(a)))
    {
      r.Error = "cannot open the cut on " + name + ": " + c->lastError().toStdString();
      return r;
    }
  }
  w->cutToolAction()->setChecked(true);
  r.Start = ResidentKb();
  QWidget* view = w->view();
  const qreal dpr = view->devicePixelRatioF();
  auto sample = [&r, &options](int drag)
  {
    const long kb = ResidentKb();
    r.Samples.emplace_back(drag, kb);
    if (options.OnSample)
    {
      options.OnSample(drag, kb);
    }
    r.Peak = std::max(r.Peak, kb);
    if (drag == options.WarmUp)
    {
      r.AfterWarmUp = kb;
    }
    if (drag >= options.WarmUp)
    {
      r.PeakAfterWarmUp = std::max(r.PeakAfterWarmUp, kb);
    }
  };
  sample(0);
  for (int step = 1; step <= options.Drags; ++step)
  {
    // Where the cut parts are drawn now.
    const int* size = w->renderWindow()->GetSize();
    cw::RenderOptions o;
    o.Width = size[0];
    o.Height = size[1];
    o.Camera = c->camera();
    const cw::PartIdImage ids = cw::RenderPartIds(c->shownModel(), o);
    std::vector<std::pair<int, int>> pixels;
    for (int y = 0; y < ids.Height; y += 2)
    {
      for (int x = 0; x < ids.Width; x += 2)
      {
        const int id = ids.At(x, y);
        if (id >= 0)
        {
          const int part = cw::FindPart(c->sourceModel(), cw::GetPartName(c->shownModel(), id));
          if (w->cutEditor()->stepOf(unsigned(part)) >= 0)
          {
            pixels.emplace_back(x, y);
          }
        }
      }
    }
    if (pixels.empty())
    {
      r.Error = "no cut part is drawn at drag " + std::to_string(step);
      break;
    }
    const auto [x, y] = pixels[size_t(uniform(rng) * double(pixels.size())) % pixels.size()];
    const QPoint a(int(x / dpr), int((ids.Height - 1 - y) / dpr));
    const double angle = 2.0 * M_PI * uniform(rng), length = 20.0 + 100.0 * uniform(rng);
    const QPoint b = a + QPoint(int(length * std::cos(angle)), int(length * std::sin(angle)));
    const Qt::MouseButton button = uniform(rng) < 0.7 ? Qt::LeftButton : Qt::MiddleButton;
    const Qt::KeyboardModifiers mods = uniform(rng) < 0.3 ? Qt::ControlModifier : Qt::NoModifier;
    const int before = c->undoStack()->index();
    QTest::mousePress(view, button, mods, a);
    for (int k = 1; k <= 4; ++k)
    {
      cwtest::MoveMouse(view, a + (b - a) * k / 4, button, mods);
    }
    QTest::mouseRelease(view, button, mods, b);
    QCoreApplication::processEvents();
    r.Drags += c->undoStack()->index() != before ? 1 : 0;
    if (uniform(rng) < 0.3 && c->undoStack()->canUndo())
    {
      c->undoStack()->undo();
      ++r.Undos;
      if (uniform(rng) < 0.5 && c->undoStack()->canRedo())
      {
        c->undoStack()->redo();
        ++r.Redos;
      }
    }
    if (options.ExposeEvery > 0 && step % options.ExposeEvery == 0)
    {
      qCwStudioExposer* e = w->exposer();
      // From the view the drags are made in (the best view would move the camera, and the
      // next drags would pick other parts: the soak's figures stay comparable).
      const qCwStudioExposer::ViewMode views = e->Views;
      e->Views = qCwStudioExposer::ViewMode::ThisView;
      bool finished = false, ok = false;
      auto connection = QObject::connect(e, &qCwStudioExposer::finished,
        [&finished, &ok](bool success)
        {
          finished = true;
          ok = success;
        });
      if (e->start(c->camera(), size[0], size[1], { QString::fromStdString(options.Target) }))
      {
        while (!finished)
        {
          QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        }
      }
      QObject::disconnect(connection);
      e->Views = views;
      r.Exposes += ok ? 1 : 0;
      // Half the time the expose is taken back: the next drags cut the first parts again.
      if (ok && uniform(rng) < 0.5)
      {
        c->undoStack()->undo();
        ++r.Undos;
      }
    }
    // The warm-up point is sampled whatever the sampling period (`soak_studio 60 20 30` warms
    // up for 12 drags: its reference RSS was never taken, and the soak read 0 kB and failed).
    if (step % options.SampleEvery == 0 || step == options.WarmUp)
    {
      sample(step);
    }
  }
  r.End = ResidentKb();
  r.Seconds = clock.elapsed() / 1000.0;
  return r;
}

} // namespace cwstudio

#endif
