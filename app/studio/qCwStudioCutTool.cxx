#include "qCwStudioCutTool.h"

#include "cwStudioEdits.h"
#include "qCwStudioClickCuts.h"
#include "qCwStudioController.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioExposer.h"
#include "qCwStudioScene.h"

#include <QAction>
#include <QSignalBlocker>

#include <vtkRenderWindow.h>

#include <cmath>

qCwStudioCutTool::qCwStudioCutTool(qCwStudioController* controller, qCwStudioCutEditor* editor,
  qCwStudioExposer* exposer, qCwStudioClickCuts* clickCuts, qCwStudioScene* scene,
  vtkRenderWindow* renderWindow, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , CutEditor(editor)
  , Exposer(exposer)
  , ClickCuts(clickCuts)
  , Scene(scene)
  , RenderWindow(renderWindow)
{
}

void qCwStudioCutTool::setActions(QAction* insetConstraints, QAction* layerMode)
{
  this->InsetConstraints = insetConstraints;
  this->LayerMode = layerMode;
  connect(this->InsetConstraints, &QAction::toggled, this,
    [this](bool on)
    {
      this->CutEditor->setConstraints(nullptr);
      if (on)
      {
        this->Scene->storeCamera();
        const int* size = this->RenderWindow->GetSize();
        if (!this->Exposer->prepareConstraints(this->Controller->camera(), size[0], size[1]))
        {
          QSignalBlocker b(this->InsetConstraints);
          this->InsetConstraints->setChecked(false);
        }
      }
    });
  connect(this->Exposer, &qCwStudioExposer::constraintsReady, this,
    [this](bool ok)
    {
      if (ok && this->InsetConstraints->isChecked())
      {
        this->CutEditor->setConstraints(this->Exposer->constraints());
      }
      else
      {
        QSignalBlocker b(this->InsetConstraints);
        this->InsetConstraints->setChecked(false);
      }
    });
}

bool qCwStudioCutTool::press(int x, int y, int button, bool ctrl)
{
  this->CutPart = -1;
  const int part = this->Pick(x, y);
  if (part < 0)
  {
    return false; // the background: the camera moves
  }
  this->CutPart = part;
  this->Scene->setInteracting(true); // the level of detail until the release
  if (this->CutEditor->hasConstraints())
  {
    // Constraints hold for the view they were computed for.
    this->Scene->storeCamera();
    const cw::CameraParameters &now = this->Controller->camera(),
                               &then = this->Exposer->constraintsCamera();
    if (now.Position != then.Position || now.FocalPoint != then.FocalPoint ||
      now.ViewUp != then.ViewUp)
    {
      this->CutEditor->setConstraints(nullptr);
      const int* size = this->RenderWindow->GetSize();
      this->Exposer->prepareConstraints(now, size[0], size[1]);
      emit this->message(tr("The view moved: inset constraints are being computed for it again"));
    }
  }
  double o[3], d[3];
  this->Scene->viewRay(x, y, o, d);
  QString why;
  if (!this->CutEditor->begin(unsigned(part), Eigen::Vector3d(o[0], o[1], o[2]),
        Eigen::Vector3d(d[0], d[1], d[2]),
        button == 1 ? qCwStudioCutEditor::Gesture::Slide : qCwStudioCutEditor::Gesture::Resize,
        ctrl, &why))
  {
    emit this->message(why);
  }
  return true; // a gesture on a part never moves the camera
}

void qCwStudioCutTool::move(int x, int y)
{
  if (!this->CutEditor->isDragging())
  {
    return;
  }
  double o[3], d[3];
  this->Scene->viewRay(x, y, o, d);
  this->CutEditor->move(Eigen::Vector3d(o[0], o[1], o[2]), Eigen::Vector3d(d[0], d[1], d[2]));
}

void qCwStudioCutTool::release(bool click, bool below)
{
  const int part = this->CutPart;
  this->CutPart = -1;
  // Full resolution again; the edit (or the cancelled preview) redraws the scene.
  // Only a drag drew frames (a click or a refused press drew none).
  qCwStudioScene* scene = this->Scene;
  const bool full =
    scene->isInteracting() && scene->lodActive() && !click && this->CutEditor->isDragging();
  scene->setInteracting(false);
  const int rebuilds = scene->rebuilds();
  if (click)
  {
    this->CutEditor->cancel();
    if (part >= 0)
    {
      this->toggleCut(unsigned(part), below);
    }
  }
  else if (this->CutEditor->isDragging())
  {
    const cw::PartCut cut = this->CutEditor->currentCut();
    if (this->CutEditor->end() && cut.Open)
    {
      this->LastOpenCut[unsigned(part)] = cut;
    }
  }
  if (full && scene->rebuilds() == rebuilds)
  {
    this->Rebuild(); // nothing redrew it: the full meshes again
  }
}

bool qCwStudioCutTool::toggleCut(unsigned int part, bool below)
{
  if (this->LayerMode && this->LayerMode->isChecked())
  {
    if (!this->CutEditor->hasConstraints())
    {
      emit this->message(
        tr("Layer mode needs the inset constraints of this view (View > Inset constraints)"));
      return false;
    }
    return below ? this->ClickCuts->toggleLayersBelow(part)
                 : this->ClickCuts->toggleLayersAbove(part);
  }
  if (this->CutEditor->hasConstraints())
  {
    return this->ClickCuts->openOrClose(part); // as far as the inset constraints allow
  }
  const int step = this->CutEditor->stepOf(part);
  if (step < 0)
  {
    emit this->message(tr("%1 has no cut step: add one (Pipeline dock) or Expose a target")
                         .arg(this->Controller->partName(part)));
    return false;
  }
  cw::PartCut cut = this->CutEditor->cutOf(part);
  if (cut.Open)
  {
    this->LastOpenCut[part] = cut;
    cut.Open = false;
  }
  else
  {
    const auto last = this->LastOpenCut.find(part);
    cut = last != this->LastOpenCut.end() ? last->second : cw::PartCut{ true, {}, 0.0, false };
    cut.Open = true;
  }
  qCwStudioDocument doc = this->Controller->document();
  qCwStudioCutEditor::writeCut(doc.Pipeline.Steps[size_t(step)], cut, false);
  return this->Controller->commitDocument(
    (cut.Open ? tr("Open cut of %1") : tr("Close cut of %1")).arg(this->Controller->partName(part)),
    doc);
}

bool qCwStudioCutTool::setBevel(int degrees, const std::vector<std::string>& parts)
{
  this->Scene->storeCamera();
  const cw::CameraParameters& cam = this->Controller->camera();
  std::array<double, 3> view{ { cam.Position[0] - cam.FocalPoint[0],
    cam.Position[1] - cam.FocalPoint[1], cam.Position[2] - cam.FocalPoint[2] } };
  const double len = std::sqrt(view[0] * view[0] + view[1] * view[1] + view[2] * view[2]);
  for (double& x : view)
  {
    x /= len > 0 ? len : 1.0;
  }
  qCwStudioDocument doc = this->Controller->document();
  const std::vector<int> steps = cw::BevelSteps(doc.Pipeline.Steps, parts);
  if (cw::SetBevel(doc.Pipeline.Steps, steps, degrees, view) == 0)
  {
    return false;
  }
  return this->Controller->commitDocument(parts.empty()
      ? tr("Bevel %1 degrees").arg(degrees)
      : tr("Bevel %1 degrees (%n selected cut(s))", nullptr, int(steps.size())).arg(degrees),
    doc);
}

bool qCwStudioCutTool::lastOpenCut(unsigned int part, cw::PartCut* cut) const
{
  const auto last = this->LastOpenCut.find(part);
  if (last == this->LastOpenCut.end())
  {
    return false;
  }
  *cut = last->second;
  return true;
}
