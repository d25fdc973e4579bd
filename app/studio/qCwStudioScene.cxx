#include "qCwStudioScene.h"

#include "cwModelRenderer.h"
#include "cwPartNames.h"
#include "cwPipelineView.h"
#include "cwRigRenderer.h"
#include "qCwStudioController.h"
#include "qCwStudioLod.h"
#include "vtkCwIllustrationPass.h"
#include "vtkCwStudioInteractorStyle.h"

#include <QElapsedTimer>
#include <QTimer>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActorCollection.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <cmath>
#include <set>

qCwStudioScene::qCwStudioScene(qCwStudioController* controller, QVTKOpenGLNativeWidget* view,
  vtkRenderer* renderer, vtkCwStudioInteractorStyle* style, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , View(view)
  , Renderer(renderer)
  , RenderWindow(view->renderWindow())
  , Style(style)
{
  // Level of detail while interacting: copies made on a worker, drawn during gestures.
  this->Lod = new qCwStudioLod(this);
  connect(this->Lod, &qCwStudioLod::ready, this, [this]() { this->updateLod(false); });
  // The copies of the previous model's meshes are of no use any more.
  connect(
    this->Controller, &qCwStudioController::modelChanged, this->Lod, &qCwStudioLod::cancelPending);
}

qCwStudioScene::~qCwStudioScene() = default;

vtkSmartPointer<vtkPolyData> qCwStudioScene::gestureCopy(vtkPolyData* full)
{
  if (!this->Interacting || !this->lodActive())
  {
    return nullptr;
  }
  const vtkIdType target = this->lodTarget(full);
  return target > 0 ? this->Lod->copyOf(full, target, true) : nullptr;
}

namespace
{
/// Whether the style draws the targets' outline (laid out for a camera, as labels are).
bool DrawsOutline(const cw::IllustrationStyle& style)
{
  return style.Emphasis.Enabled && style.Emphasis.Outline && !style.Emphasis.Targets.empty();
}
} // namespace

bool qCwStudioScene::overlaysFollowCamera() const
{
  const cw::IllustrationStyle style =
    cw::PipelineStyle(this->Controller->pipeline().View, this->Controller->shownModel());
  return style.Labels.Enabled || DrawsOutline(style);
}

void qCwStudioScene::relayoutLabels()
{
  for (const auto& prop : this->LabelProps)
  {
    this->Renderer->RemoveViewProp(prop);
  }
  this->LabelProps.clear();
  this->LastLabels = cw::LabelReport();
  this->OutlinePixels = 0;
  qCwStudioController* c = this->Controller;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  const cw::IllustrationStyle style = cw::PipelineStyle(c->pipeline().View, shown);
  const bool outline = DrawsOutline(style);
  if (!shown || (!style.Labels.Enabled && !outline) || this->View->width() <= 0 ||
    this->View->height() <= 0)
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  cw::RenderOptions o;
  o.Width = this->View->width() * this->View->devicePixelRatio();
  o.Height = this->View->height() * this->View->devicePixelRatio();
  o.Camera = c->camera();
  if (!this->LabelIds)
  {
    this->LabelIds = std::make_unique<cw::PartIdRenderer>();
  }
  const cw::PartIdImage ids = this->LabelIds->Render(shown, o);
  this->LabelIdMs = timer.nsecsElapsed() * 1e-6;
  timer.restart();
  // The props AddLabels adds are the ones not there before.
  std::set<vtkProp*> before;
  vtkPropCollection* props = this->Renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
  {
    before.insert(p);
  }
  if (style.Labels.Enabled)
  {
    this->LastLabels = cw::AddLabels(this->Renderer, shown, ids, style.Labels);
  }
  if (outline)
  {
    // Under the labels' props in the list, so a label stays readable over the ring.
    cw::AddOutlineOverlay(this->Renderer, shown, ids, style.Emphasis, &this->OutlinePixels);
  }
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
  {
    if (!before.count(p))
    {
      this->LabelProps.emplace_back(p);
    }
  }
  this->LabelLayoutMs = timer.nsecsElapsed() * 1e-6;
  ++this->LabelLayouts;
}

void qCwStudioScene::interactionStarted()
{
  if (!this->Style->IsWheeling())
  {
    this->setInteracting(true);
  }
}

void qCwStudioScene::cameraMoved()
{
  if (!this->overlaysFollowCamera() || !this->Controller->shownModel())
  {
    if (this->Style->DeferCameraRender)
    {
      this->RenderWindow->Render(); // the frame the style did not draw
    }
    return;
  }
  // The style moved the camera without drawing (DeferCameraRender): lay the labels and the
  // targets' outline out for the new camera, then draw the frame once.
  this->storeCamera();
  this->Renderer->ResetCameraClippingRange();
  this->relayoutLabels();
  this->RenderWindow->Render();
}

void qCwStudioScene::interactionEnded()
{
  // The gesture's last frames drew the level of detail: the still picture is the full one.
  const bool full = this->isInteracting() && this->lodActive();
  this->setInteracting(false);
  if (full)
  {
    this->Renderer->ResetCameraClippingRange(); // for the full meshes' bounds
    if (!this->overlaysFollowCamera())
    {
      this->RenderWindow->Render(); // (with labels or an outline, the relayout draws)
    }
  }
}

bool qCwStudioScene::partAt(int x, int y, int* part)
{
  qCwStudioController* c = this->Controller;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  if (!shown)
  {
    return false;
  }
  this->storeCamera();
  const int* size = this->RenderWindow->GetSize();
  cw::RenderOptions o;
  o.Width = size[0];
  o.Height = size[1];
  o.Camera = c->camera();
  const cw::PartIdImage ids = cw::RenderPartIds(shown, o);
  if (x < 0 || y < 0 || x >= ids.Width || y >= ids.Height)
  {
    return false;
  }
  const int id = ids.Ids[size_t(y) * ids.Width + x];
  if (id < 0)
  {
    return false;
  }
  *part = cw::FindPart(c->sourceModel(), cw::GetPartName(shown, id));
  return true;
}

void qCwStudioScene::viewRay(int x, int y, double origin[3], double direction[3]) const
{
  double near[4], far[4];
  this->Renderer->SetDisplayPoint(x, y, 0.0);
  this->Renderer->DisplayToWorld();
  this->Renderer->GetWorldPoint(near);
  this->Renderer->SetDisplayPoint(x, y, 1.0);
  this->Renderer->DisplayToWorld();
  this->Renderer->GetWorldPoint(far);
  double len = 0;
  for (int k = 0; k < 3; ++k)
  {
    near[k] /= near[3];
    far[k] /= far[3];
    origin[k] = near[k];
    direction[k] = far[k] - near[k];
    len += direction[k] * direction[k];
  }
  len = std::sqrt(len);
  for (int k = 0; k < 3 && len > 0; ++k)
  {
    direction[k] /= len;
  }
}

void qCwStudioScene::storeCamera()
{
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cw::CameraParameters p;
  cam->GetPosition(p.Position.data());
  cam->GetFocalPoint(p.FocalPoint.data());
  cam->GetViewUp(p.ViewUp.data());
  p.ViewAngle = cam->GetViewAngle();
  this->Controller->setCamera(p);
}

std::vector<qCwStudioScene::CachedActor> qCwStudioScene::planActors(
  vtkPartitionedDataSetCollection* shown)
{
  const unsigned int n = cw::GetNumberOfParts(shown);
  std::vector<MeshKey> keys(n);
  std::set<MeshKey> next;
  for (unsigned int i = 0; i < n; ++i)
  {
    if (vtkPolyData* mesh = cw::GetPartMesh(shown, i))
    {
      keys[i] = MeshKey{ mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips() };
      next.insert(keys[i]);
    }
  }
  // The cached actors whose mesh leaves the scene, by part.
  std::map<std::string, CachedActor> spare;
  for (const auto& [key, entry] : this->ActorCache)
  {
    if (!next.count(key) && !entry.Part.empty())
    {
      spare.emplace(entry.Part, entry);
    }
  }
  std::vector<CachedActor> plan(n);
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(shown, i);
    if (!mesh)
    {
      continue;
    }
    const std::string name = cw::GetPartName(shown, i);
    const auto found = this->ActorCache.find(keys[i]);
    if (found != this->ActorCache.end())
    {
      plan[i] = found->second;
      plan[i].Part = name;
      continue;
    }
    const auto old = spare.find(name);
    if (old != spare.end())
    {
      // Its full-resolution mapper (the actor may draw its LOD copy's now) and the normals
      // filter MakePartActor put before it: only the filter's input changes.
      vtkActor* actor = old->second.Actor;
      const auto slot = this->LodSlots.find(actor);
      vtkMapper* full = slot != this->LodSlots.end() && slot->second.Full ? slot->second.Full.Get()
                                                                          : actor->GetMapper();
      auto* normals = vtkPolyDataNormals::SafeDownCast(full ? full->GetInputAlgorithm() : nullptr);
      if (normals)
      {
        normals->SetInputData(mesh);
        plan[i] = CachedActor{ mesh, actor, name };
        spare.erase(old);
        continue;
      }
    }
    plan[i] = CachedActor{ mesh, cw::MakePartActor(mesh), name };
  }
  return plan;
}

void qCwStudioScene::rebuild()
{
  ++this->Rebuilds;
  qCwStudioController* c = this->Controller;
  std::vector<CachedActor> plan; // the plain style's actors, by part
  {
    // Off the renderer, but the cached part actors that the new scene draws again keep their
    // graphics resources (RemoveAllViewProps would release them: every rebuild, a drag frame
    // included, re-uploaded every mesh). Everything else releases them now.
    std::set<vtkProp*> reused;
    vtkPartitionedDataSetCollection* next = c->shownModel();
    const bool plain = next && !cw::PipelineStyle(c->pipeline().View, next).Illustrative;
    if (plain)
    {
      plan = this->planActors(next);
      for (const CachedActor& a : plan)
      {
        reused.insert(a.Actor);
      }
    }
    vtkPropCollection* props = this->Renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      // Illustrative actors the next scene may draw again: the cache's Sweep releases the rest.
      if (!reused.count(prop) && (plain || !this->IllustrationActors.Holds(prop)))
      {
        prop->ReleaseGraphicsResources(this->RenderWindow);
      }
      prop->RemoveConsumer(this->Renderer);
    }
    props->RemoveAllItems();
    this->Renderer->Modified();
  }
  // The illustrative pass stays while the style does (its buffers and shaders: a drag frame
  // made them all again); otherwise it goes with its resources.
  vtkSmartPointer<vtkCwIllustrationPass> keptPass;
  if (vtkRenderPass* pass = this->Renderer->GetPass())
  {
    vtkPartitionedDataSetCollection* next = c->shownModel();
    if (next && cw::PipelineStyle(c->pipeline().View, next).Illustrative)
    {
      keptPass = vtkCwIllustrationPass::SafeDownCast(pass);
    }
    if (!keptPass)
    {
      pass->ReleaseGraphicsResources(this->RenderWindow);
      this->Renderer->SetPass(nullptr);
    }
  }
  this->PartActors = 0;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  if (!shown)
  {
    this->Style->DeferCameraRender = false;
    this->View->renderWindow()->Render();
    return;
  }
  const cw::IllustrationStyle style = cw::PipelineStyle(c->pipeline().View, shown);
  std::vector<std::pair<vtkActor*, vtkPolyData*>> drawn; // what the level of detail may swap
  // The same scene set-up as cw::RenderIllustration, so that the view and the headless render
  // of the same pipeline draw the same pixels.
  if (style.Illustrative)
  {
    // Actors kept by mesh: a drag frame splits and shades the dragged part's only.
    cw::AddIllustrationActors(this->Renderer, shown, style, &this->IllustrationActors);
    this->IllustrationActors.Sweep(this->RenderWindow);
    // Parts with cut faces are drawn in full while interacting (a copy's caps would fight
    // with the cut actor's); the dragged part is small already (re-cut from its copy).
    for (const auto& [key, e] : this->IllustrationActors.Entries)
    {
      if (!e.Cut)
      {
        drawn.emplace_back(e.Outer, e.Mesh);
      }
    }
    if (keptPass)
    {
      keptPass->SetStyle(style);
      keptPass->SetFeatureScale(cw::ModelFeatureScale(shown)); // as the headless render
    }
    else
    {
      cw::InstallIllustrationPass(this->Renderer, style, shown);
    }
  }
  else
  {
    this->IllustrationActors.Sweep(this->RenderWindow); // none drawn now
    // cw::AddModelActors, with the actors (and their normals) kept between rebuilds for the
    // meshes that did not change: hiding a part or recolouring one rebuilds nothing else.
    std::map<MeshKey, CachedActor> kept;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(shown) && i < plan.size(); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(shown, i);
      const CachedActor& entry = plan[i];
      if (!mesh || !entry.Actor)
      {
        continue;
      }
      const MeshKey key{ mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips() };
      double rgb[3];
      if (!cw::GetPartColor(shown, i, rgb))
      {
        const auto c = cw::PaletteColor(i);
        std::copy(c.begin(), c.end(), rgb);
      }
      entry.Actor->GetProperty()->SetColor(rgb);
      entry.Actor->GetProperty()->SetOpacity(1.0);
      this->Renderer->AddActor(entry.Actor);
      kept[key] = entry;
      drawn.emplace_back(entry.Actor, mesh);
    }
    this->ActorCache = std::move(kept);
  }
  {
    this->ShownTriangles = 0;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(shown); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(shown, i);
      this->ShownTriangles += mesh ? mesh->GetNumberOfCells() : 0;
    }
    if (!this->Interacting)
    {
      this->SourceTriangles = 0;
      vtkPartitionedDataSetCollection* source = c->sourceModel();
      for (unsigned int i = 0; source && i < cw::GetNumberOfParts(source); ++i)
      {
        vtkPolyData* mesh = cw::GetPartMesh(source, i);
        this->SourceTriangles += mesh ? mesh->GetNumberOfCells() : 0;
      }
      if (!this->LodRequestQueued)
      {
        // After the frame is drawn: the first frame of an open does not wait for the copies.
        this->LodRequestQueued = true;
        QTimer::singleShot(0, this, [this]() { this->requestLods(); });
      }
    }
    this->setLodActors(drawn);
    this->updateLod(false);
  }
  this->PartActors = this->Renderer->GetActors()->GetNumberOfItems();
  if (this->ShowMappings && c->rig())
  {
    vtkActorCollection* actors = this->Renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor())
    {
      a->GetProperty()->SetOpacity(cw::RigOverlayStyle().ModelOpacity);
    }
    cw::AddRigActors(this->Renderer, *c->rig());
  }
  // New parts' normals on both cores (issue 7: half of opening the knee atlas), before the
  // bounds below and the render would compute them one after the other on this thread.
  cw::UpdatePartNormals(this->Renderer);
  this->SeeThrough = nullptr; // every actor's opacity was set above
  this->updateSeeThrough(false);
  this->storeCamera();
  this->resetClippingRange(shown);
  this->LabelProps.clear(); // removed with the other props above
  this->Style->DeferCameraRender = this->overlaysFollowCamera();
  this->relayoutLabels();
  this->View->renderWindow()->Render();
  this->View->update();
}

void qCwStudioScene::updateSeeThrough(bool render)
{
  vtkActor* edited = nullptr;
  const int part = this->EditedPart ? this->EditedPart() : -1;
  if (part >= 0 && unsigned(part) < this->Controller->partCount())
  {
    // The plain style's actor of the part (the illustrative style draws its own passes).
    const std::string name = this->Controller->partName(unsigned(part)).toStdString();
    for (const auto& [key, entry] : this->ActorCache)
    {
      if (entry.Part == name && this->Renderer->HasViewProp(entry.Actor))
      {
        edited = entry.Actor;
      }
    }
  }
  if (edited == this->SeeThrough)
  {
    return;
  }
  if (this->SeeThrough)
  {
    this->SeeThrough->GetProperty()->SetOpacity(this->SeeThroughWas);
  }
  this->SeeThrough = edited;
  if (edited)
  {
    this->SeeThroughWas = edited->GetProperty()->GetOpacity();
    edited->GetProperty()->SetOpacity(EditedPartOpacity);
  }
  if (render)
  {
    this->View->renderWindow()->Render();
    this->View->update();
  }
}

void qCwStudioScene::resetClippingRange(vtkPartitionedDataSetCollection* shown)
{
  if (!this->Interacting || this->ShowMappings)
  {
    this->Renderer->ResetCameraClippingRange();
    return;
  }
  // A gesture (a Cut-tool drag re-cuts a part every frame): the camera stands still, so the
  // range only has to hold the scene, and the meshes' own bounds (cached by VTK until a mesh
  // changes) say where it is, without asking every actor's mapper pipeline for its bounds
  // (ComputeVisiblePropBounds: 6 M instructions a frame on the knee atlas). The uncut parts
  // count too: a part whose cut closes during the drag grows back to its whole mesh.
  double all[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkPartitionedDataSetCollection* model : { shown, this->Controller->sourceModel() })
  {
    for (unsigned int i = 0; model && i < cw::GetNumberOfParts(model); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(model, i);
      if (!mesh || mesh->GetNumberOfPoints() == 0)
      {
        continue;
      }
      const double* b = mesh->GetBounds();
      for (int k = 0; k < 3; ++k)
      {
        all[2 * k] = std::min(all[2 * k], b[2 * k]);
        all[2 * k + 1] = std::max(all[2 * k + 1], b[2 * k + 1]);
      }
    }
  }
  if (all[0] > all[1])
  {
    this->Renderer->ResetCameraClippingRange();
    return;
  }
  this->Renderer->ResetCameraClippingRange(all);
}

void qCwStudioScene::setLodThreshold(int triangles)
{
  this->LodThreshold = std::max(1, triangles);
}

bool qCwStudioScene::lodActive() const
{
  return this->LodEnabled && this->ShownTriangles > this->LodThreshold;
}

vtkIdType qCwStudioScene::lodTarget(vtkPolyData* mesh) const
{
  // The copies hold about half the threshold in all, each part its share of the model.
  const vtkIdType n = mesh ? mesh->GetNumberOfCells() : 0;
  const double share =
    0.5 * double(this->LodThreshold) / double(std::max<vtkIdType>(this->SourceTriangles, 1));
  const vtkIdType target = std::max<vtkIdType>(100, vtkIdType(double(n) * share));
  return n > 2 * target ? target : 0;
}

void qCwStudioScene::setLodActors(const std::vector<std::pair<vtkActor*, vtkPolyData*>>& drawn)
{
  std::map<vtkActor*, LodSlot> next;
  for (const auto& [actor, mesh] : drawn)
  {
    auto found = this->LodSlots.find(actor);
    if (found != this->LodSlots.end() && found->second.Mesh == mesh)
    {
      next[actor] = found->second;
      this->LodSlots.erase(found);
      continue;
    }
    LodSlot slot;
    slot.Actor = actor;
    slot.Mesh = mesh;
    slot.Full = found != this->LodSlots.end() ? found->second.Full.Get() : actor->GetMapper();
    if (found != this->LodSlots.end())
    {
      if (found->second.LodMapper)
      {
        found->second.LodMapper->ReleaseGraphicsResources(this->RenderWindow);
      }
      this->LodSlots.erase(found);
    }
    next[actor] = slot;
  }
  // Actors no longer drawn: their full mapper back, both mappers' resources released.
  for (auto& [actor, slot] : this->LodSlots)
  {
    if (slot.Full && actor->GetMapper() != slot.Full)
    {
      actor->SetMapper(slot.Full);
    }
    for (vtkMapper* m : { slot.Full.Get(), slot.LodMapper.Get() })
    {
      if (m)
      {
        m->ReleaseGraphicsResources(this->RenderWindow);
      }
    }
  }
  this->LodSlots = std::move(next);
}

void qCwStudioScene::updateLod(bool request)
{
  const bool active = this->lodActive();
  bool changed = false;
  for (auto& [actor, e] : this->LodSlots)
  {
    const vtkIdType target = active ? this->lodTarget(e.Mesh) : 0;
    vtkPolyData* lod = target > 0 ? this->Lod->copyOf(e.Mesh, target, request) : nullptr;
    if (lod != e.LodMesh)
    {
      if (e.LodMapper)
      {
        e.LodMapper->ReleaseGraphicsResources(this->RenderWindow);
      }
      e.LodMapper = nullptr;
      e.LodMesh = lod;
      if (lod)
      {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(lod);
        mapper->ScalarVisibilityOff();
        e.LodMapper = mapper;
      }
    }
    vtkMapper* want = this->Interacting && e.LodMapper ? e.LodMapper.Get() : e.Full.Get();
    if (want && actor->GetMapper() != want)
    {
      actor->SetMapper(want);
      changed = true;
    }
  }
  if (changed)
  {
    this->Renderer->Modified();
  }
}

void qCwStudioScene::finishLodCopies()
{
  this->requestLods();
  this->Lod->waitForIdle();
}

void qCwStudioScene::requestLods()
{
  this->LodRequestQueued = false;
  if (this->Interacting || !this->lodActive())
  {
    return;
  }
  this->updateLod(true);
  // The uncut parts too: a Cut-tool drag re-cuts the dragged part's copy.
  vtkPartitionedDataSetCollection* source = this->Controller->sourceModel();
  for (unsigned int i = 0; source && i < cw::GetNumberOfParts(source); ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(source, i);
    const vtkIdType target = mesh ? this->lodTarget(mesh) : 0;
    if (target > 0)
    {
      this->Lod->request(mesh, target);
    }
  }
}

void qCwStudioScene::setInteracting(bool on)
{
  if (this->Interacting == on)
  {
    return;
  }
  this->Interacting = on;
  this->updateLod(false);
}

long long qCwStudioScene::drawnTriangles() const
{
  long long n = 0;
  vtkActorCollection* actors = this->Renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* a = actors->GetNextActor(it))
  {
    vtkMapper* m = a->GetMapper();
    if (m && a->GetVisibility())
    {
      m->Update();
      if (vtkDataSet* d = m->GetInputAsDataSet())
      {
        n += d->GetNumberOfCells();
      }
    }
  }
  return n;
}
