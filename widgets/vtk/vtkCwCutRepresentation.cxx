#include "vtkCwCutRepresentation.h"

#include <vtkObjectFactory.h>
#include <vtkProp.h>
#include <vtkPropPicker.h>
#include <vtkRenderer.h>

#include <cmath>

vtkStandardNewMacro(vtkCwCutRepresentation);

vtkCwCutRepresentation::vtkCwCutRepresentation()
{
  this->InteractionState = Outside;
}

vtkCwCutRepresentation::~vtkCwCutRepresentation() = default;

void vtkCwCutRepresentation::AddPartProp(vtkProp* prop, unsigned int part)
{
  this->PartProps[prop] = part;
  this->Modified();
}

void vtkCwCutRepresentation::RemoveAllPartProps()
{
  this->PartProps.clear();
  this->Modified();
}

void vtkCwCutRepresentation::SetGesture(cw::CutGesture gesture, bool constrained)
{
  this->Gesture = gesture;
  this->Constrained = constrained;
}

int vtkCwCutRepresentation::ComputeInteractionState(int X, int Y, int)
{
  this->Part = -1;
  if (this->PickPart)
  {
    this->Part = this->PickPart(X, Y);
  }
  else if (this->Renderer)
  {
    if (!this->Picker)
    {
      this->Picker = vtkSmartPointer<vtkPropPicker>::New();
    }
    if (this->Picker->Pick(X, Y, 0.0, this->Renderer))
    {
      const auto it = this->PartProps.find(this->Picker->GetViewProp());
      this->Part = it != this->PartProps.end() ? int(it->second) : -1;
    }
  }
  this->InteractionState = this->Part >= 0 ? OnPart : Outside;
  return this->InteractionState;
}

void vtkCwCutRepresentation::StartWidgetInteraction(double e[2])
{
  this->Dragger.End();
  this->Missed = false;
  this->InteractionState = this->Part >= 0 ? OnPart : Outside;
  cw::CutTarget target;
  if (this->Part < 0 || !this->TargetOf || !this->TargetOf(unsigned(this->Part), &target))
  {
    return;
  }
  Eigen::Vector3d o, d;
  if (!this->ViewRay(e[0], e[1], o, d) ||
    !this->Dragger.Begin(target, o, d, this->Gesture, this->Constrained))
  {
    this->Missed = true;
    return;
  }
  this->InteractionState = OnCut;
}

void vtkCwCutRepresentation::WidgetInteraction(double e[2])
{
  Eigen::Vector3d o, d;
  if (this->Dragger.IsDragging() && this->ViewRay(e[0], e[1], o, d))
  {
    this->Dragger.Move(o, d);
    this->Modified();
  }
}

void vtkCwCutRepresentation::EndWidgetInteraction(double[2])
{
  this->Dragger.End();
  this->InteractionState = Outside;
}

bool vtkCwCutRepresentation::ViewRay(
  double x, double y, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const
{
  vtkRenderer* r = this->Renderer;
  if (!r)
  {
    return false;
  }
  double near[4], far[4];
  r->SetDisplayPoint(x, y, 0.0);
  r->DisplayToWorld();
  r->GetWorldPoint(near);
  r->SetDisplayPoint(x, y, 1.0);
  r->DisplayToWorld();
  r->GetWorldPoint(far);
  for (int k = 0; k < 3; ++k)
  {
    origin[k] = near[k] / near[3];
    direction[k] = far[k] / far[3] - origin[k];
  }
  const double len = direction.norm();
  if (len > 0)
  {
    direction /= len;
  }
  return true;
}

void vtkCwCutRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Gesture: " << (this->Gesture == cw::CutGesture::Slide ? "Slide" : "Resize")
     << "\n";
  os << indent << "Constrained: " << (this->Constrained ? "On" : "Off") << "\n";
  os << indent << "Part: " << this->Part << "\n";
  os << indent << "Dragging: " << (this->IsDragging() ? "yes" : "no") << "\n";
  os << indent << "PickPart: " << (this->PickPart ? "set" : "(the prop picker)") << "\n";
  os << indent << "PartProps: " << this->PartProps.size() << "\n";
  const cw::ParameterRange& r = this->GetCut().Range;
  os << indent << "Cut: " << (this->GetCut().Open ? "open" : "closed") << " u [" << r.U0 << ", "
     << r.U1 << "] v [" << r.V0 << ", " << r.V1 << "] w [" << r.W0 << ", " << r.W1 << "]\n";
}
