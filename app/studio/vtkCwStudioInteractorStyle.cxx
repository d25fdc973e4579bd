#include "vtkCwStudioInteractorStyle.h"

#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

vtkStandardNewMacro(vtkCwStudioInteractorStyle);

void vtkCwStudioInteractorStyle::OnMouseMove()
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
