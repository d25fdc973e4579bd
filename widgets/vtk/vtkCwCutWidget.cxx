#include "vtkCwCutWidget.h"

#include "vtkCwCutRepresentation.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkEvent.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkWidgetCallbackMapper.h>
#include <vtkWidgetEventTranslator.h>

#include <cstdlib>

vtkStandardNewMacro(vtkCwCutWidget);

vtkCwCutWidget::vtkCwCutWidget()
{
  this->ManagesCursor = 0; // and enabling it then picks nothing
  this->KeyPressActivation = 0;
  vtkWidgetCallbackMapper* m = this->CallbackMapper;
  // Ctrl decides the press; Shift and Alt do not (Shift matters at the release only).
  for (int shift : { 0, int(vtkEvent::ShiftModifier) })
  {
    for (int alt : { 0, int(vtkEvent::AltModifier) })
    {
      const int free = shift | alt, ctrl = free | vtkEvent::ControlModifier;
      m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, free, 0, 0, nullptr,
        vtkWidgetEvent::Resize, this, vtkCwCutWidget::ResizeAction);
      m->SetCallbackMethod(vtkCommand::LeftButtonPressEvent, ctrl, 0, 0, nullptr, ConstrainedResize,
        this, vtkCwCutWidget::ConstrainedResizeAction);
      m->SetCallbackMethod(vtkCommand::MiddleButtonPressEvent, free, 0, 0, nullptr,
        vtkWidgetEvent::Translate, this, vtkCwCutWidget::SlideAction);
      m->SetCallbackMethod(vtkCommand::MiddleButtonPressEvent, ctrl, 0, 0, nullptr,
        ConstrainedSlide, this, vtkCwCutWidget::ConstrainedSlideAction);
    }
  }
  m->SetCallbackMethod(vtkCommand::MouseMoveEvent, vtkEvent::AnyModifier, 0, 0, nullptr,
    vtkWidgetEvent::Move, this, vtkCwCutWidget::MoveAction);
  m->SetCallbackMethod(vtkCommand::LeftButtonReleaseEvent, vtkEvent::AnyModifier, 0, 0, nullptr,
    vtkWidgetEvent::EndResize, this, vtkCwCutWidget::EndResizeAction);
  m->SetCallbackMethod(vtkCommand::MiddleButtonReleaseEvent, vtkEvent::AnyModifier, 0, 0, nullptr,
    vtkWidgetEvent::EndTranslate, this, vtkCwCutWidget::EndSlideAction);
}

vtkCwCutWidget::~vtkCwCutWidget() = default;

void vtkCwCutWidget::SetRepresentation(vtkCwCutRepresentation* rep)
{
  this->Superclass::SetWidgetRepresentation(rep);
}

vtkCwCutRepresentation* vtkCwCutWidget::GetCutRepresentation()
{
  this->CreateDefaultRepresentation();
  return static_cast<vtkCwCutRepresentation*>(this->WidgetRep);
}

void vtkCwCutWidget::CreateDefaultRepresentation()
{
  if (!this->WidgetRep)
  {
    this->WidgetRep = vtkCwCutRepresentation::New();
  }
}

void vtkCwCutWidget::SetEnabled(int enabling)
{
  if (!enabling && this->WidgetState == Active)
  {
    this->EndGesture(false, false);
  }
  this->Superclass::SetEnabled(enabling);
}

bool vtkCwCutWidget::StartGesture(int x, int y, int button, bool constrained)
{
  vtkCwCutRepresentation* rep = this->GetCutRepresentation();
  if (this->WidgetState == Active)
  {
    return false;
  }
  if (!rep->GetRenderer() && this->CurrentRenderer)
  {
    rep->SetRenderer(this->CurrentRenderer);
  }
  rep->SetGesture(button == 1 ? cw::CutGesture::Slide : cw::CutGesture::Resize, constrained);
  if (rep->ComputeInteractionState(x, y) == vtkCwCutRepresentation::Outside)
  {
    return false; // the background: the camera's
  }
  this->WidgetState = Active;
  this->Button = button;
  this->PressedAt[0] = this->Last[0] = x;
  this->PressedAt[1] = this->Last[1] = y;
  this->Moved = false;
  this->Click = false;
  this->Below = false;
  double e[2] = { double(x), double(y) };
  rep->StartWidgetInteraction(e);
  if (this->Enabled)
  {
    this->GrabFocus(this->EventCallbackCommand); // every move and the release are ours
  }
  this->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  return true;
}

void vtkCwCutWidget::MoveGesture(int x, int y)
{
  if (this->WidgetState != Active)
  {
    return;
  }
  this->Last[0] = x;
  this->Last[1] = y;
  if (!this->Moved && std::abs(x - this->PressedAt[0]) + std::abs(y - this->PressedAt[1]) <= 2)
  {
    return; // still a click
  }
  this->Moved = true;
  vtkCwCutRepresentation* rep = this->GetCutRepresentation();
  if (!rep->IsDragging())
  {
    return; // a part with no cut to drag: nothing follows
  }
  double e[2] = { double(x), double(y) };
  rep->WidgetInteraction(e);
  this->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
}

void vtkCwCutWidget::EndGesture(bool click, bool below)
{
  if (this->WidgetState != Active)
  {
    return;
  }
  this->WidgetState = Start;
  this->Click = click;
  this->Below = below;
  double e[2] = { double(this->Last[0]), double(this->Last[1]) };
  this->GetCutRepresentation()->EndWidgetInteraction(e);
  if (this->Enabled)
  {
    this->ReleaseFocus();
  }
  this->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
}

void vtkCwCutWidget::Press(vtkAbstractWidget* w, int button, bool constrained)
{
  vtkCwCutWidget* self = static_cast<vtkCwCutWidget*>(w);
  const int* p = self->Interactor->GetEventPosition();
  if (self->StartGesture(p[0], p[1], button, constrained))
  {
    self->EventCallbackCommand->SetAbortFlag(1);
  }
}

void vtkCwCutWidget::Release(vtkAbstractWidget* w, int button)
{
  vtkCwCutWidget* self = static_cast<vtkCwCutWidget*>(w);
  if (self->WidgetState != Active || self->Button != button)
  {
    return;
  }
  const int* p = self->Interactor->GetEventPosition();
  self->Last[0] = p[0];
  self->Last[1] = p[1];
  self->EndGesture(!self->Moved, self->Interactor->GetShiftKey() != 0);
  self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkCwCutWidget::ResizeAction(vtkAbstractWidget* w)
{
  Press(w, 0, false);
}

void vtkCwCutWidget::ConstrainedResizeAction(vtkAbstractWidget* w)
{
  Press(w, 0, true);
}

void vtkCwCutWidget::SlideAction(vtkAbstractWidget* w)
{
  Press(w, 1, false);
}

void vtkCwCutWidget::ConstrainedSlideAction(vtkAbstractWidget* w)
{
  Press(w, 1, true);
}

void vtkCwCutWidget::MoveAction(vtkAbstractWidget* w)
{
  vtkCwCutWidget* self = static_cast<vtkCwCutWidget*>(w);
  if (self->WidgetState != Active)
  {
    return; // the camera's
  }
  const int* p = self->Interactor->GetEventPosition();
  self->MoveGesture(p[0], p[1]);
  self->EventCallbackCommand->SetAbortFlag(1);
}

void vtkCwCutWidget::EndResizeAction(vtkAbstractWidget* w)
{
  Release(w, 0);
}

void vtkCwCutWidget::EndSlideAction(vtkAbstractWidget* w)
{
  Release(w, 1);
}

void vtkCwCutWidget::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WidgetState: " << (this->WidgetState == Active ? "Active" : "Start") << "\n";
  os << indent << "Button: " << this->Button << "\n";
  os << indent << "Click: " << (this->Click ? "yes" : "no") << "\n";
  os << indent << "Below: " << (this->Below ? "yes" : "no") << "\n";
}
