#include "qCwStudioWindowSketcher.h"

#include "qCwStudioController.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioProgress.h"
#include "qCwStudioWindow.h"

#include "cwCancelPoll.h"
#include "cwModel.h"
#include "cwRigModel.h"
#include "cwStudioOverlays.h"
#include "cwWindowSketch.h"

#include <QAction>
#include <QKeySequence>
#include <QMenu>
#include <QShortcut>
#include <QTreeWidget>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <cmath>
#include <utility>

namespace
{
const int PartIndexRole = Qt::UserRole + 1; // as qCwStudioWindow's part tree

} // namespace

qCwStudioWindowSketcher::qCwStudioWindowSketcher(qCwStudioWindow* window)
  : QObject(window)
  , Window(window)
{
  this->Brush = cw::MakeOverlay2D(0.1, 0.4, 1.0, 1.5);
  this->StrokeLine = cw::MakeOverlay2D(0.1, 0.4, 1.0, 3.0);
  this->FirstLine = cw::MakeOverlay2D(0.1, 0.4, 1.0, 3.0);
  vtkNew<vtkPolyDataMapper> curveMapper;
  curveMapper->SetInputData(cw::OverlayPolyline({}, true));
  this->CurveLine = vtkSmartPointer<vtkActor>::New();
  this->CurveLine->SetMapper(curveMapper);
  this->CurveLine->GetProperty()->SetColor(0.95, 0.55, 0.0);
  this->CurveLine->GetProperty()->SetLineWidth(4);
  this->CurveLine->GetProperty()->LightingOff();
  this->CurveLine->PickableOff();

  this->Observer = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Observer->SetCallback(&qCwStudioWindowSketcher::OnViewEvent);
  this->Observer->SetClientData(this);
  // Above the Modeling dock's scissors (2.0), the window's click observer (1.0) and the camera
  // style (0): while a sketch mode is on, a left drag paints instead of turning the camera.
  vtkRenderWindowInteractor* iren = window->renderWindow()->GetInteractor();
  this->Interactor = iren; // outlives the window's render window, which goes first
  for (unsigned long e : { vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::MouseMoveEvent })
  {
    iren->AddObserver(e, this->Observer, 2.5);
  }
  // Esc only while a mode is on, so that it reaches the rest of the window otherwise.
  this->Escape = new QShortcut(QKeySequence(Qt::Key_Escape), window);
  this->Escape->setObjectName("shortcutCancelSketch");
  this->Escape->setEnabled(false);
  connect(this->Escape, &QShortcut::activated, this, &qCwStudioWindowSketcher::cancel);
}

void qCwStudioWindowSketcher::attach()
{
  // After the window's own slots (which rebuild the renderer's props), the overlays again.
  qCwStudioController* c = this->Window->controller();
  connect(c, &qCwStudioController::sceneChanged, this, &qCwStudioWindowSketcher::refreshOverlays);
  connect(c, &qCwStudioController::rigChanged, this, &qCwStudioWindowSketcher::refreshOverlays);
  connect(this->Window->partTree(), &QTreeWidget::currentItemChanged, this,
    &qCwStudioWindowSketcher::refreshOverlays);
}

struct qCwStudioWindowSketcher::SketchJob
{
  unsigned int Part = 0;
  vtkSmartPointer<vtkPolyData> Mesh; ///< the part's mesh it was made on (still the part's?)
  cw::TriangleMesh Surface;          ///< the worker's copy
  std::vector<cw::Stroke> Strokes;
  cw::WindowSketchResult Result;
  cw::CancelFlag Cancel;
  bool Cancelled = false; ///< seen by the worker (skipped or dropped)
};

qCwStudioWindowSketcher::~qCwStudioWindowSketcher()
{
  this->Interactor->RemoveObserver(this->Observer);
  for (auto& [job, thread] : this->Workers)
  {
    job->Cancel.Cancel();
    thread.join();
  }
}

bool qCwStudioWindowSketcher::startSketch(unsigned int part, const std::vector<cw::Stroke>& strokes)
{
  qCwStudioController* c = this->Window->controller();
  if (this->Job)
  {
    c->reportError(tr("Sketch window"), tr("The last window is still being made."));
    return false;
  }
  vtkPolyData* mesh =
    c->sourceModel() && part < c->partCount() ? cw::GetPartMesh(c->sourceModel(), part) : nullptr;
  if (!mesh || mesh->GetNumberOfPolys() == 0 || strokes.empty() || strokes.size() > 2)
  {
    return c->sketchWindow(part, strokes); // refuses with the reason
  }
  auto job = std::make_shared<SketchJob>();
  job->Part = part;
  job->Mesh = mesh;
  job->Surface = cw::ToTriangleMesh(mesh); // a plain copy: the worker touches no VTK object
  job->Strokes = strokes;
  this->Job = job;
  qCwStudioProgress* progress = this->Window->progress();
  this->Task = progress->begin(
    (strokes.size() == 1 ? tr("Sketch window of %1") : tr("Sketch four-sided window of %1"))
      .arg(c->partName(part)),
    [this]() { this->cancelSketch(); });
  progress->report(this->Task, -1.0,
    strokes.size() == 1 ? tr("projecting the stroke, closing it along the surface")
                        : tr("projecting the strokes, joining their ends"));
  std::thread worker(
    [this, job]()
    {
      // A poll before the kernel (which has none inside): a Cancel clicked by then skips it,
      // one clicked later drops its result.
      if (!cw::CancelRequested(&job->Cancel, "sketching"))
      {
        job->Result = job->Strokes.size() == 1
          ? cw::SketchFreeformWindow(job->Surface, job->Strokes[0])
          : cw::SketchFourSidedWindow(job->Surface, job->Strokes[0], job->Strokes[1]);
      }
      job->Cancelled = cw::CancelRequested(&job->Cancel, "sketching");
      QMetaObject::invokeMethod(
        this, [this, job]() { this->landSketch(job); }, Qt::QueuedConnection);
    });
  this->Workers.emplace_back(job, std::move(worker));
  return true;
}

void qCwStudioWindowSketcher::cancelSketch()
{
  if (!this->Job)
  {
    return;
  }
  // At once: the rig stays as it is and the next sketch may start; the worker's result, when
  // it comes, is dropped.
  this->Job->Cancel.Cancel();
  this->Job = nullptr;
  this->Window->progress()->end(std::exchange(this->Task, 0));
  emit this->message(tr("Sketch window cancelled; the rig is unchanged"));
  emit this->sketchFinished(false);
}

void qCwStudioWindowSketcher::landSketch(const std::shared_ptr<SketchJob>& job)
{
  for (auto it = this->Workers.begin(); it != this->Workers.end(); ++it)
  {
    if (it->first == job)
    {
      it->second.join(); // it has posted this as its last act
      this->Workers.erase(it);
      break;
    }
  }
  if (job != this->Job)
  {
    return; // cancelled
  }
  this->Job = nullptr;
  this->Window->progress()->end(std::exchange(this->Task, 0));
  qCwStudioController* c = this->Window->controller();
  if (job->Cancelled)
  {
    emit this->sketchFinished(false);
    return;
  }
  if (!c->sourceModel() || job->Part >= c->partCount() ||
    cw::GetPartMesh(c->sourceModel(), job->Part) != job->Mesh)
  {
    c->reportError(
      tr("Sketch window"), tr("The model changed while the window was made; sketch it again."));
    emit this->sketchFinished(false);
    return;
  }
  qCwStudioCutEditor* editor = this->Window->cutEditor();
  const bool ok = c->applySketchedWindow(job->Part, job->Result,
    [editor](const QString& text, const qCwStudioDocument& doc)
    { return editor->commitCuts(text, doc); });
  this->refreshOverlays();
  emit this->sketchFinished(ok);
}

void qCwStudioWindowSketcher::addActions(QMenu* menu)
{
  this->FreeformAction = menu->addAction(tr("&Sketch window"));
  this->FreeformAction->setObjectName("actionSketchWindow");
  this->FreeformAction->setCheckable(true);
  this->FreeformAction->setToolTip(tr("Draw a closed loop on the selected shell part: its window "
                                      "(one undo step); Esc leaves"));
  this->FourSidedAction = menu->addAction(tr("Sketch &four-sided window"));
  this->FourSidedAction->setObjectName("actionSketchFourSidedWindow");
  this->FourSidedAction->setCheckable(true);
  this->FourSidedAction->setToolTip(tr("Draw two strokes across the selected shell part: the "
                                       "four-sided window between them; Esc leaves"));
  connect(this->FreeformAction, &QAction::toggled, this,
    [this](bool on)
    {
      if (on)
      {
        this->setMode(Mode::Freeform);
      }
      else if (this->Current == Mode::Freeform)
      {
        this->setMode(Mode::Off);
      }
    });
  connect(this->FourSidedAction, &QAction::toggled, this,
    [this](bool on)
    {
      if (on)
      {
        this->setMode(Mode::FourSided);
      }
      else if (this->Current == Mode::FourSided)
      {
        this->setMode(Mode::Off);
      }
    });
}

void qCwStudioWindowSketcher::setMode(Mode mode)
{
  this->Current = mode;
  this->Escape->setEnabled(mode != Mode::Off);
  this->Drawing = false;
  this->Points.clear();
  this->First.reset();
  this->FirstPoints.clear();
  cw::SetOverlay2DLine(this->StrokeLine, {});
  cw::SetOverlay2DLine(this->FirstLine, {});
  cw::SetOverlay2DLine(this->Brush, {});
  for (auto [action, m] : { std::pair(this->FreeformAction, Mode::Freeform),
         std::pair(this->FourSidedAction, Mode::FourSided) })
  {
    if (action && action->isChecked() != (mode == m))
    {
      action->setChecked(mode == m);
    }
  }
  if (mode == Mode::Freeform)
  {
    emit this->message(tr("Sketch window: draw a closed loop on the part"));
  }
  else if (mode == Mode::FourSided)
  {
    emit this->message(tr("Sketch four-sided window: draw the first of two strokes"));
  }
  this->refreshOverlays();
}

void qCwStudioWindowSketcher::cancel()
{
  if (this->Current != Mode::Off)
  {
    this->setMode(Mode::Off);
    emit this->message(tr("Sketch cancelled"));
  }
}

int qCwStudioWindowSketcher::targetPart(int x, int y) const
{
  if (QTreeWidgetItem* item = this->Window->partTree()->currentItem())
  {
    if (item->data(0, PartIndexRole).isValid())
    {
      return item->data(0, PartIndexRole).toInt();
    }
  }
  if (this->Window->controller()->partCount() == 1)
  {
    return 0;
  }
  return this->Window->pickAt(x, y);
}

void qCwStudioWindowSketcher::refreshOverlays()
{
  // Connected to sceneChanged, which every drag move emits after the window has drawn the
  // frame: with no sketch mode and no overlay shown there is nothing to draw again (an
  // unconditional Render here drew every drag frame twice).
  vtkRenderer* ren = this->Window->renderer();
  bool removed = false;
  for (vtkProp* p : { static_cast<vtkProp*>(this->Brush), static_cast<vtkProp*>(this->StrokeLine),
         static_cast<vtkProp*>(this->FirstLine), static_cast<vtkProp*>(this->CurveLine) })
  {
    if (ren->HasViewProp(p))
    {
      ren->RemoveViewProp(p);
      removed = true;
    }
  }
  if (this->Current == Mode::Off)
  {
    if (removed)
    {
      this->Window->renderWindow()->Render();
    }
    return;
  }
  ren->AddViewProp(this->Brush);
  ren->AddViewProp(this->StrokeLine);
  ren->AddViewProp(this->FirstLine);
  // The selected part's window curve, lifted a little toward the eye so the surface does not
  // hide it.
  qCwStudioController* c = this->Window->controller();
  const int part = [this]()
  {
    QTreeWidgetItem* item = this->Window->partTree()->currentItem();
    return item && item->data(0, PartIndexRole).isValid() ? item->data(0, PartIndexRole).toInt()
                                                          : (this->Part >= 0 ? this->Part : -1);
  }();
  if (part >= 0 && unsigned(part) < c->partCount() && c->rig() && c->sourceModel())
  {
    const std::string name = c->partName(unsigned(part)).toStdString();
    for (const cw::RigPart& p : c->rig()->Parts)
    {
      if (p.Name != name || !p.HasWindow)
      {
        continue;
      }
      double eye[3], b[6];
      ren->GetActiveCamera()->GetPosition(eye);
      cw::GetPartMesh(c->sourceModel(), unsigned(part))->GetBounds(b);
      const double lift = 2e-3 *
        std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
          (b[5] - b[4]) * (b[5] - b[4]));
      std::vector<std::array<double, 3>> curve = p.Window.Curve.Points;
      for (auto& q : curve)
      {
        const double d[3] = { eye[0] - q[0], eye[1] - q[1], eye[2] - q[2] };
        const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        for (int k = 0; k < 3 && n > 0; ++k)
        {
          q[k] += lift * d[k] / n;
        }
      }
      static_cast<vtkPolyDataMapper*>(this->CurveLine->GetMapper())
        ->SetInputData(cw::OverlayPolyline(curve, true));
      ren->AddViewProp(this->CurveLine);
    }
  }
  this->Window->renderWindow()->Render();
}

void qCwStudioWindowSketcher::OnViewEvent(vtkObject*, unsigned long event, void* self, void*)
{
  static_cast<qCwStudioWindowSketcher*>(self)->viewEvent(event);
}

void qCwStudioWindowSketcher::viewEvent(unsigned long event)
{
  if (this->Current == Mode::Off)
  {
    return;
  }
  vtkRenderWindowInteractor* iren = this->Window->renderWindow()->GetInteractor();
  const int* pos = iren->GetEventPosition();
  const std::array<double, 2> mouse{ { double(pos[0]), double(pos[1]) } };
  const int* size = this->Window->renderWindow()->GetSize();
  if (event == vtkCommand::LeftButtonPressEvent)
  {
    this->Part = this->targetPart(pos[0], size[1] - 1 - pos[1]);
    if (this->Part < 0)
    {
      emit this->message(tr("Sketch window: select the part to draw on, or start over it"));
      this->Observer->SetAbortFlag(1);
      return;
    }
    this->Drawing = true;
    this->Points = { mouse };
  }
  else if (event == vtkCommand::MouseMoveEvent && this->Drawing)
  {
    const auto& last = this->Points.back();
    if (std::hypot(mouse[0] - last[0], mouse[1] - last[1]) >= 1.0)
    {
      this->Points.push_back(mouse);
    }
  }
  // The brush under the mouse and the stroke so far, as the scissors draw them.
  cw::SetOverlay2DLine(this->Brush, cw::ScreenCircle(mouse, 6, 32), true);
  cw::SetOverlay2DLine(this->StrokeLine, this->Points);

  if (event == vtkCommand::LeftButtonReleaseEvent && this->Drawing)
  {
    this->Drawing = false;
    cw::Stroke s;
    vtkCamera* cam = this->Window->renderer()->GetActiveCamera();
    cam->GetPosition(s.Camera.Position.data());
    cam->GetFocalPoint(s.Camera.FocalPoint.data());
    cam->GetViewUp(s.Camera.ViewUp.data());
    s.Camera.ViewAngle = cam->GetViewAngle();
    s.Width = size[0];
    s.Height = size[1];
    s.Radius = 6;
    for (const auto& p : this->Points)
    {
      s.Points.push_back({ { p[0], double(size[1] - 1) - p[1] } }); // top-left origin, y down
    }
    this->Last = s;
    if (this->Current == Mode::FourSided && !this->First)
    {
      this->First = s;
      this->FirstPoints = this->Points;
      cw::SetOverlay2DLine(this->FirstLine, this->FirstPoints);
      emit this->message(tr("Sketch four-sided window: draw the second stroke"));
    }
    else
    {
      std::vector<cw::Stroke> strokes;
      if (this->First)
      {
        strokes.push_back(*this->First);
      }
      strokes.push_back(s);
      this->First.reset();
      this->FirstPoints.clear();
      cw::SetOverlay2DLine(this->FirstLine, {});
      if (this->Part >= 0)
      {
        this->startSketch(unsigned(this->Part), strokes); // errors: the controller's signal
      }
    }
    this->Points.clear();
    cw::SetOverlay2DLine(this->StrokeLine, {});
    this->refreshOverlays();
  }
  this->Observer->SetAbortFlag(1);
  this->Window->renderWindow()->Render();
}
