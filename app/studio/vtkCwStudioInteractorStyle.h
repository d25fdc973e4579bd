// The studio view's interactor style: trackball camera, plus the "Cut" tool (Li et al. 2007,
// section 7.1). With the tool on, a left or middle press on a part goes to the cut editor
// (resize, slide; Ctrl at the press constrains to one parameter) and the camera does not move;
// the style keeps the mouse until the release, so the editor sees every move and the release
// (observers on the interactor do not: the trackball style grabs the mouse). A press on the
// background, or with the tool off, moves the camera as before.
#ifndef vtkCwStudioInteractorStyle_h
#define vtkCwStudioInteractorStyle_h

#include <vtkInteractorStyleTrackballCamera.h>

#include <functional>

class vtkCwStudioInteractorStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static vtkCwStudioInteractorStyle* New();
  vtkTypeMacro(vtkCwStudioInteractorStyle, vtkInteractorStyleTrackballCamera);

  /// The Cut tool; off (default): the plain trackball camera.
  bool CutTool = false;
  /// button 0 = left, 1 = middle; (x, y) in VTK's lower-left pixel origin. True: the press
  /// starts a cut gesture, which then owns the mouse until the release.
  std::function<bool(int x, int y, int button, bool ctrl)> Press;
  std::function<void(int x, int y)> Move;
  /// click: the mouse did not move between press and release.
  std::function<void(int x, int y, bool click)> Release;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;

  /// True while a wheel step zooms (its Start/EndInteraction pair draws one frame: the view
  /// draws it in full, with no level of detail).
  bool IsWheeling() const { return this->Wheeling; }
  /// A camera drag's move does not render: its InteractionEvent observer draws the frame
  /// (the studio's live labels are laid out for the moved camera first, one render a move).
  bool DeferCameraRender = false;

  bool IsCutGesture() const { return this->Gesture >= 0; }

protected:
  vtkCwStudioInteractorStyle() = default;
  ~vtkCwStudioInteractorStyle() override = default;

private:
  bool StartGesture(int button);
  bool EndGesture(int button);
  int Gesture = -1;
  int PressedAt[2] = { 0, 0 };
  bool Moved = false;
  bool Wheeling = false;

  vtkCwStudioInteractorStyle(const vtkCwStudioInteractorStyle&) = delete;
  void operator=(const vtkCwStudioInteractorStyle&) = delete;
};

#endif
