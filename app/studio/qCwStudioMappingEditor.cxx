#include "qCwStudioMappingEditor.h"

#include "qCwStudioController.h"

#include <Eigen/Dense>

#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

qCwStudioMappingEditor::qCwStudioMappingEditor(qCwStudioController* controller,
  vtkRenderWindowInteractor* interactor, vtkRenderer* renderer, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , Renderer(renderer)
{
  this->Widget = vtkSmartPointer<vtkBoxWidget2>::New();
  this->Widget->SetInteractor(interactor);
  this->Widget->SetPriority(3.0); // before the Cut tool's style and the click observer
  vtkNew<vtkBoxRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  rep->GetOutlineProperty()->SetColor(0.15, 0.15, 0.15);
  rep->GetOutlineProperty()->SetLineWidth(1.5);
  rep->GetHandleProperty()->SetColor(0.1, 0.4, 1.0);
  rep->GetSelectedHandleProperty()->SetColor(1.0, 0.5, 0.0);
  this->Widget->SetRepresentation(rep);
  this->Widget->SetRotationEnabled(true);
  this->Widget->SetScalingEnabled(true);
  this->Widget->SetTranslationEnabled(true);
  this->Released = vtkSmartPointer<vtkCallbackCommand>::New();
  this->Released->SetClientData(this);
  this->Released->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<qCwStudioMappingEditor*>(self)->commitBox(); });
  this->Widget->AddObserver(vtkCommand::EndInteractionEvent, this->Released);
  // Undo, redo, a loaded rig: the widget shows the frame the rig has now. Queued: the window
  // rebuilds its scene on the same signals (taking every prop off the renderer) first.
  connect(
    controller, &qCwStudioController::rigChanged, this, [this]() { this->place(); },
    Qt::QueuedConnection);
  connect(
    controller, &qCwStudioController::sceneChanged, this, [this]() { this->place(); },
    Qt::QueuedConnection);
}

qCwStudioMappingEditor::~qCwStudioMappingEditor()
{
  this->Widget->EnabledOff();
}

void qCwStudioMappingEditor::setActive(bool on)
{
  this->Active = on;
  this->place();
}

const cw::RigPart* qCwStudioMappingEditor::rigPart() const
{
  const auto& rig = this->Controller->rig();
  if (!rig || this->Part < 0 || unsigned(this->Part) >= this->Controller->partCount())
  {
    return nullptr;
  }
  const std::string name = this->Controller->partName(unsigned(this->Part)).toStdString();
  for (const cw::RigPart& p : rig->Parts)
  {
    if (p.Name == name)
    {
      return &p;
    }
  }
  return nullptr;
}

bool qCwStudioMappingEditor::setPart(int part, QString* why)
{
  this->Part = part;
  this->place();
  const cw::RigPart* p = this->rigPart();
  const bool ok =
    p && p->HasFrame && (p->Type == cw::PartType::Box || p->Type == cw::PartType::Shell);
  if (!ok && why)
  {
    *why = !p ? tr("The part has no mapping: rig the model first (Rig > Auto-rig)")
              : tr("%1 is a tube: editing its axis by hand is not here yet")
                  .arg(QString::fromStdString(p->Name));
  }
  return ok;
}

vtkSmartPointer<vtkTransform> qCwStudioMappingEditor::FrameTransform(const cw::RigBoxFrame& f)
{
  vtkNew<vtkMatrix4x4> m;
  for (int k = 0; k < 3; ++k)
  {
    const double size = f.ExtentMax[k] - f.ExtentMin[k];
    for (int r = 0; r < 3; ++r)
    {
      m->SetElement(r, k, f.Axes[k][r] * size);
    }
  }
  for (int r = 0; r < 3; ++r)
  {
    double c = f.Origin[r];
    for (int k = 0; k < 3; ++k)
    {
      c += 0.5 * (f.ExtentMin[k] + f.ExtentMax[k]) * f.Axes[k][r];
    }
    m->SetElement(r, 3, c);
  }
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->SetMatrix(m);
  return t;
}

cw::RigBoxFrame qCwStudioMappingEditor::FrameFromTransform(vtkTransform* box)
{
  vtkMatrix4x4* m = box->GetMatrix();
  Eigen::Matrix3d cols;
  Eigen::Vector3d centre;
  for (int r = 0; r < 3; ++r)
  {
    for (int k = 0; k < 3; ++k)
    {
      cols(r, k) = m->GetElement(r, k);
    }
    centre[r] = m->GetElement(r, 3);
  }
  // Rotations and scalings along the box's own axes keep the columns orthogonal; Gram-Schmidt
  // (axes[0] first: the largest-variance axis stays first) removes what rounding left, and the
  // third axis is the cross product (the widget does not mirror: right-handed).
  const Eigen::Vector3d sizes = cols.colwise().norm();
  Eigen::Matrix3d axes;
  axes.col(0) = cols.col(0).normalized();
  axes.col(1) = (cols.col(1) - axes.col(0).dot(cols.col(1)) * axes.col(0)).normalized();
  axes.col(2) = axes.col(0).cross(axes.col(1));
  cw::RigBoxFrame f;
  for (int k = 0; k < 3; ++k)
  {
    f.Origin[k] = centre[k];
    f.ExtentMin[k] = -0.5 * sizes[k];
    f.ExtentMax[k] = 0.5 * sizes[k];
    for (int r = 0; r < 3; ++r)
    {
      f.Axes[k][r] = axes(r, k);
    }
  }
  return f;
}

void qCwStudioMappingEditor::place()
{
  if (this->Axes)
  {
    this->Renderer->RemoveActor(this->Axes);
  }
  const cw::RigPart* p = this->Active ? this->rigPart() : nullptr;
  this->Widget->Off(); // On() below adds its props to the renderer again
  if (!p || !p->HasFrame || !(p->Type == cw::PartType::Box || p->Type == cw::PartType::Shell))
  {
    if (this->Renderer->GetRenderWindow())
    {
      this->Renderer->GetRenderWindow()->Render();
    }
    return;
  }
  this->Placed = p->Frame;
  auto* rep = static_cast<vtkBoxRepresentation*>(this->Widget->GetRepresentation());
  double unit[6] = { -0.5, 0.5, -0.5, 0.5, -0.5, 0.5 };
  rep->PlaceWidget(unit);
  rep->SetTransform(FrameTransform(this->Placed));
  // The frame's axes from the box centre, half the box's size each, red/green/blue.
  const vtkSmartPointer<vtkTransform> t = FrameTransform(this->Placed);
  double c[3];
  t->TransformPoint(std::array<double, 3>{ { 0, 0, 0 } }.data(), c);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  for (int k = 0; k < 3; ++k)
  {
    const double half = 0.5 * (this->Placed.ExtentMax[k] - this->Placed.ExtentMin[k]);
    const vtkIdType a = pts->InsertNextPoint(c);
    const vtkIdType b = pts->InsertNextPoint(c[0] + half * this->Placed.Axes[k][0],
      c[1] + half * this->Placed.Axes[k][1], c[2] + half * this->Placed.Axes[k][2]);
    const vtkIdType ids[2] = { a, b };
    lines->InsertNextCell(2, ids);
    const unsigned char rgb[3][3] = { { 220, 30, 30 }, { 30, 170, 30 }, { 30, 60, 220 } };
    colors->InsertNextTypedTuple(rgb[k]);
  }
  vtkNew<vtkPolyData> axes;
  axes->SetPoints(pts);
  axes->SetLines(lines);
  axes->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(axes);
  this->Axes = vtkSmartPointer<vtkActor>::New();
  this->Axes->SetMapper(mapper);
  this->Axes->GetProperty()->SetLineWidth(3.0);
  this->Axes->PickableOff();
  this->Renderer->AddActor(this->Axes);
  this->Widget->On();
  if (this->Renderer->GetRenderWindow())
  {
    this->Renderer->GetRenderWindow()->Render();
  }
}

bool qCwStudioMappingEditor::commitBox()
{
  const cw::RigPart* p = this->rigPart();
  if (!this->Active || !p || !p->HasFrame)
  {
    return false;
  }
  // The box as the widget has it: its transform of the unit cube it was placed on.
  vtkNew<vtkTransform> t;
  static_cast<vtkBoxRepresentation*>(this->Widget->GetRepresentation())->GetTransform(t);
  vtkMatrix4x4* placed = FrameTransform(this->Placed)->GetMatrix();
  double scale = 0;
  for (int k = 0; k < 3; ++k)
  {
    scale = std::max(scale, this->Placed.ExtentMax[k] - this->Placed.ExtentMin[k]);
  }
  bool same = true;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      same = same &&
        std::abs(t->GetMatrix()->GetElement(r, c) - placed->GetElement(r, c)) <= 1e-9 * scale;
    }
  }
  if (same)
  {
    return false; // a click on the widget, no move
  }
  qCwStudioDocument doc = this->Controller->document();
  for (cw::RigPart& q : doc.Rig->Parts)
  {
    if (q.Name == p->Name)
    {
      q.Frame = FrameFromTransform(t);
    }
  }
  const bool ok = this->Controller->commitDocument(
    tr("Edit the frame of %1").arg(QString::fromStdString(p->Name)), doc);
  if (!ok)
  {
    this->place(); // refused: back on the rig's frame
  }
  emit this->message(ok ? tr("Frame of %1 edited").arg(QString::fromStdString(p->Name))
                        : tr("The frame edit was refused"));
  return ok;
}
