// The studio view's interactor style: the trackball camera, with what the view's level of
// detail and live labels need to know of its gestures (a wheel step, a deferred render). The
// Cut tool's gestures are not the style's: qCwStudioCutTool's vtkCwCutWidget (widgets/vtk)
// observes the interactor before it and takes the presses on parts; a press on the
// background, or with the tool off, reaches the style and moves the camera.
#ifndef vtkCwStudioInteractorStyle_h
#define vtkCwStudioInteractorStyle_h

#include <vtkInteractorStyleTrackballCamera.h>

class vtkCwStudioInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkCwStudioInteractorStyle* New();
  vtkTypeMacro(vtkCwStudioInteractorStyle, vtkInteractorStyleTrackballCamera);

  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;

  /// True while a wheel step zooms (its Start/EndInteraction pair draws one frame: the view
  /// draws it in full, with no level of detail).
  bool IsWheeling() const { return this->Wheeling; }
  /// A camera drag's move does not render: its InteractionEvent observer draws the frame
  /// (the studio's live labels are laid out for the moved camera first, one render a move).
  bool DeferCameraRender = false;

protected:
  vtkCwStudioInteractorStyle() = default;
  ~vtkCwStudioInteractorStyle() override = default;

private:
  bool Wheeling = false;

  vtkCwStudioInteractorStyle(const vtkCwStudioInteractorStyle&) = delete;
  void operator=(const vtkCwStudioInteractorStyle&) = delete;
};

#endif
