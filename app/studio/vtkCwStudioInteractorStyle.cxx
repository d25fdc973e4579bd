#include "vtkCwStudioInteractorStyle.h"

#include <vtkCallbackCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

#include <cstdlib>

vtkStandardNewMacro(vtkCwStudioInteractorStyle);

bool vtkCwStudioInteractorStyle::StartGesture(int button)
{
  vtkRenderWindowInteractor* rwi = this->Interactor;
  if (!this->CutTool || !this->Press || !rwi || this->Gesture >= 0)
  {
    return false;
  }
  const int* p = rwi->GetEventPosition();
  if (!this->Press(p[0], p[1], button, rwi->GetControlKey() != 0))
  {
    return false;
  }
  this->Gesture = button;
  this->PressedAt[0] = p[0];
  this->PressedAt[1] = p[1];
  this->Moved = false;
  this->GrabFocus(this->EventCallbackCommand);
  return true;
}

bool vtkCwStudioInteractorStyle::EndGesture(int button)
{
  if (this->Gesture != button)
  {
    return false;
  }
  this->Gesture = -1;
  const int* p = this->Interactor->GetEventPosition();
  if (this->Release)
  {
    this->Release(p[0], p[1], !this->Moved);
  }
  this->ReleaseFocus();
  return true;
}

void vtkCwStudioInteractorStyle::OnLeftButtonDown()
{
  if (!this->StartGesture(0))
  {
    this->Superclass::OnLeftButtonDown();
  }
}

void vtkCwStudioInteractorStyle::OnLeftButtonUp()
{
  if (!this->EndGesture(0))
  {
    this->Superclass::OnLeftButtonUp();
  }
}

void vtkCwStudioInteractorStyle::OnMiddleButtonDown()
{
  if (!this->StartGesture(1))
  {
    this->Superclass::OnMiddleButtonDown();
  }
}

void vtkCwStudioInteractorStyle::OnMiddleButtonUp()
{
  if (!this->EndGesture(1))
  {
    this->Superclass::OnMiddleButtonUp();
  }
}

void vtkCwStudioInteractorStyle::OnMouseMove()
{
  if (this->Gesture < 0)
  {
    vtkRenderWindowInteractor* rwi = this->Interactor;
    const bool defer =
      this->DeferCameraRender && this->State != VTKIS_NONE && rwi && rwi->GetEnableRender();
    if (defer)
    {
      rwi->EnableRenderOff();
    }
    this->Superclass::OnMouseMove();
    if (defer)
    {
      rwi->EnableRenderOn();
    }
    return;
  }
  const int* p = this->Interactor->GetEventPosition();
  if (std::abs(p[0] - this->PressedAt[0]) + std::abs(p[1] - this->PressedAt[1]) > 2)
  {
    this->Moved = true;
  }
  if (this->Moved && this->Move)
  {
    this->Move(p[0], p[1]);
  }
}

void vtkCwStudioInteractorStyle::OnMouseWheelForward()
{
  this->Wheeling = true;
  this->Superclass::OnMouseWheelForward();
  this->Wheeling = false;
}

void vtkCwStudioInteractorStyle::OnMouseWheelBackward()
{
  this->Wheeling = true;
  this->Superclass::OnMouseWheelBackward();
  this->Wheeling = false;
}
