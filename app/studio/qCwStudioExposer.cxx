#include "qCwStudioExposer.h"

#include "cwExpose.h"
#include "cwModel.h"
#include "qCwStudioController.h"
#include "qCwStudioCutAnimation.h"
#include "qCwStudioCutEditor.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <malloc.h>
#include <map>

namespace
{

/// What a worker runs an ExposeSession on: its own copy of the meshes and of the rig, seen
/// from the given view only, measured at most maxSize pixels on a side.
struct WorkerInput
{
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  cw::Rig Rig;
  cwcli::ExposeOptions Options;
};

WorkerInput CopyForWorker(
  qCwStudioController* c, const cw::CameraParameters& camera, int width, int height, int maxSize)
{
  std::vector<cw::RawPart> parts;
  for (unsigned int i = 0; i < c->partCount(); ++i)
  {
    cw::RawPart p;
    p.Name = cw::GetPartName(c->sourceModel(), i);
    p.Mesh = vtkSmartPointer<vtkPolyData>::New();
    p.Mesh->DeepCopy(cw::GetPartMesh(c->sourceModel(), i));
    parts.push_back(p);
  }
  WorkerInput in;
  in.Model = cw::BuildModel(parts);
  in.Rig = *c->rig();
  in.Rig.Views.clear();
  cw::RigView view;
  view.Name = "studio view";
  view.Camera = camera;
  in.Rig.Views.push_back(view);
  const double scale = double(maxSize) / std::max(1, std::max(width, height));
  in.Options.Width = std::max(16, int(std::lround(width * std::min(1.0, scale))));
  in.Options.Height = std::max(16, int(std::lround(height * std::min(1.0, scale))));
  return in;
}

} // namespace

struct qCwStudioExposer::Solution
{
  QStringList Targets;
  std::vector<cw::PartCut> Cuts; ///< per part of the model
  std::vector<char> Removed;     ///< per part
  std::vector<double> Visibility;
};

qCwStudioExposer::qCwStudioExposer(
  qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , Editor(editor)
  , Animation(new qCwStudioCutAnimation(controller, editor, this))
{
}

bool qCwStudioExposer::isRunning() const
{
  return this->Worker != nullptr || this->Animation->isRunning();
}

qCwStudioExposer::~qCwStudioExposer()
{
  if (this->Worker)
  {
    this->Cancelled->Cancel();
    this->Worker->join();
  }
}

bool qCwStudioExposer::start(
  const cw::CameraParameters& camera, int width, int height, const QStringList& names)
{
  qCwStudioController* c = this->Controller;
  if (this->isRunning())
  {
    return false;
  }
  if (!c->hasModel() || !c->rig())
  {
    c->reportError(tr("Expose"), tr("Rig the model first (Rig > Auto-rig, or load a rig)."));
    return false;
  }
  QStringList targets = names;
  if (targets.isEmpty())
  {
    for (const std::string& t : c->pipeline().View.Targets)
    {
      targets << QString::fromStdString(t);
    }
  }
  if (targets.isEmpty())
  {
    c->reportError(tr("Expose"), tr("Check the parts to expose in the Targets list first."));
    return false;
  }
  std::vector<int> ids;
  for (const QString& t : targets)
  {
    const int k = cw::FindPart(c->sourceModel(), t.toStdString());
    if (k < 0)
    {
      c->reportError(tr("Expose"), tr("The model has no part '%1'.").arg(t));
      return false;
    }
    ids.push_back(k);
  }
  WorkerInput in = CopyForWorker(c, camera, width, height, this->MaxRenderSize);
  this->Cancelled = std::make_shared<cw::CancelFlag>();
  auto cancelled = this->Cancelled;
  // Cancel interrupts every phase: the occlusion graphs, view rays, inset solve, exact cuts
  // (mid-corefinement) and verification (the flag outlives the worker: the lambda holds it).
  in.Options.Cancel = cancelled.get();
  emit this->progress(
    tr("Exposing %1: occlusion graph, view rays, inset solve, cut...").arg(targets.join(", ")));
  this->Worker = std::make_unique<std::thread>(
    [this, in, ids, targets, cancelled]()
    {
      auto solution = std::make_shared<Solution>();
      QString error;
      try
      {
        cwcli::ExposeSession session(in.Model, in.Rig, in.Options);
        const cwcli::ExposeResult r = session.Expose(ids);
        if (r.View < 0)
        {
          error = tr("No view exposes the targets.");
        }
        else
        {
          solution->Targets = targets;
          solution->Cuts = r.Solution.Final.Cuts;
          solution->Removed = r.Cut.Removed;
          solution->Visibility = r.Visibility;
        }
      }
      catch (const std::exception& e)
      {
        error = QString::fromStdString(e.what());
      }
      QMetaObject::invokeMethod(
        this, [this, solution, error]() { this->solved(solution, error); }, Qt::QueuedConnection);
    });
  return true;
}

bool qCwStudioExposer::prepareConstraints(const cw::CameraParameters& camera, int width, int height)
{
  qCwStudioController* c = this->Controller;
  if (this->isRunning() || !c->hasModel() || !c->rig())
  {
    return false;
  }
  WorkerInput in = CopyForWorker(c, camera, width, height, this->MaxRenderSize);
  this->Cancelled = std::make_shared<cw::CancelFlag>();
  auto cancelled = this->Cancelled;
  in.Options.Cancel = cancelled.get(); // Cancel stops the graph and the rays
  emit this->progress(tr("Inset constraints: occlusion graph and view rays of this view..."));
  this->Worker = std::make_unique<std::thread>(
    [this, in, camera, cancelled]()
    {
      std::shared_ptr<cw::InsetProblem> problem;
      QString error;
      try
      {
        cwcli::ExposeSession session(in.Model, in.Rig, in.Options);
        session.Prepare();
        problem = std::make_shared<cw::InsetProblem>();
        problem->Mappings = session.Mappings();
        problem->Graph = session.Views().at(0).Graph;
        problem->Rays = session.Views().at(0).Rays;
        problem->Parameters = in.Options.Inset;
      }
      catch (const std::exception& e)
      {
        error = QString::fromStdString(e.what());
      }
      QMetaObject::invokeMethod(
        this,
        [this, problem, error, camera]()
        {
          if (this->Worker)
          {
            this->Worker->join();
            this->Worker.reset();
          }
          if (!problem || this->Cancelled->IsCancelled())
          {
            if (!error.isEmpty() && !this->Cancelled->IsCancelled())
            {
              this->Controller->reportError(tr("Inset constraints"), error);
            }
            emit this->constraintsReady(false);
            return;
          }
          this->Problem = problem;
          this->ProblemCamera = camera;
          emit this->progress(tr("Inset constraints ready for this view (%1 occlusion edges)")
                                .arg(problem->Graph.Edges.size()));
          emit this->constraintsReady(true);
        },
        Qt::QueuedConnection);
    });
  return true;
}

void qCwStudioExposer::cancel()
{
  if (this->Cancelled)
  {
    this->Cancelled->Cancel();
  }
  if (this->Animation->isRunning())
  {
    this->Animation->stop();
    this->Controller->endPreview();
    emit this->finished(false);
  }
}

void qCwStudioExposer::solved(std::shared_ptr<Solution> solution, const QString& error)
{
  if (this->Worker)
  {
    this->Worker->join();
    this->Worker.reset();
  }
  // The solve freed hundreds of MB in its thread's malloc arena (renders, rays, exact cuts);
  // glibc keeps them mapped unless asked, and each worker may get another arena.
  malloc_trim(0);
  if (this->Cancelled->IsCancelled())
  {
    emit this->progress(tr("Expose cancelled; the cuts are unchanged"));
    emit this->finished(false);
    return;
  }
  const unsigned int n = this->Controller->partCount();
  if (!error.isEmpty() || solution->Cuts.size() != n || solution->Removed.size() != n)
  {
    this->Controller->reportError(
      tr("Expose failed"), error.isEmpty() ? tr("The solver returned no cuts.") : error);
    emit this->finished(false);
    return;
  }
  this->Result = solution;
  this->Visibility = solution->Visibility;
  // The parts whose cut changes (removed parts are hidden at the end, not animated).
  std::map<unsigned int, cw::PartCut> from, to;
  for (unsigned int i = 0; i < n; ++i)
  {
    const cw::PartCut now = this->Editor->cutOf(i);
    const cw::PartCut& solved = solution->Cuts[i];
    if ((now.Open || solved.Open) && !solved.Removed)
    {
      from[i] = now;
      to[i] = solved;
    }
  }
  if (this->AnimationMs > 0)
  {
    emit this->progress(tr("Opening the cuts..."));
  }
  this->Animation->start(from, to, this->AnimationMs, [this]() { this->apply(); });
}

void qCwStudioExposer::apply()
{
  qCwStudioController* c = this->Controller;
  qCwStudioDocument doc = c->document();
  auto& steps = doc.Pipeline.Steps;
  auto& hidden = doc.Pipeline.View.Hidden;
  for (unsigned int i = 0; i < this->Result->Cuts.size(); ++i)
  {
    const std::string name = c->partName(i).toStdString();
    const cw::PartCut& cut = this->Result->Cuts[i];
    if (this->Result->Removed[i] || cut.Removed)
    {
      if (std::find(hidden.begin(), hidden.end(), name) == hidden.end())
      {
        hidden.push_back(name);
      }
      continue;
    }
    this->Editor->setCut(steps, i, cut);
  }
  doc.Pipeline.View.Targets.clear();
  for (const QString& t : this->Result->Targets)
  {
    doc.Pipeline.View.Targets.push_back(t.toStdString());
  }
  doc.Pipeline.View.Style = "illustrative";
  const bool ok = this->Editor->commitCuts(
    tr("Expose %1").arg(this->Result->Targets.join(", ")), doc); // exact cuts on the worker
  if (!ok)
  {
    c->endPreview();
  }
  emit this->progress(ok ? tr("Exposed %1").arg(this->Result->Targets.join(", "))
                         : tr("Expose: the cuts could not be applied"));
  emit this->finished(ok);
}
