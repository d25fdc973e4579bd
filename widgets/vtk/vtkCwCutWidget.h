/**
 * @class vtkCwCutWidget
 * @brief The Cut tool's gestures (Li et al. 2007, section 7.1) as a VTK widget: a press on a
 * part drags its cut, a click is left to the application (the studio opens or closes the cut).
 *
 * Events (vtkWidgetEventTranslator, every Shift/Alt combination alike):
 *  - left press: Resize (the range's nearest face follows the surface under the mouse); with
 *    Ctrl: constrained (one parameter only); a closed cut opens from the pressed point;
 *  - middle press: Slide (the range moves keeping its widths); with Ctrl: one parameter;
 *  - mouse move: the drag follows (after the first move of more than 2 pixels, Manhattan);
 *  - the release of the pressed button ends the gesture; Shift held then is GetBelow()
 *    (the studio's layer mode: the layers below, not above).
 * A press on the background (vtkCwCutRepresentation::Outside) is not the widget's: the event
 * goes on to the interactor style (the camera moves). A press on a part is, whether or not it
 * has a cut to drag: the widget grabs the mouse until the release, so it sees every move.
 * It invokes StartInteractionEvent after the press (the representation has asked for the
 * part's cut: IsDragging says whether a drag runs), InteractionEvent at each move of a drag
 * (the representation's GetCut is the new cut) and EndInteractionEvent at the release
 * (GetClick: the mouse never moved past 2 pixels). It renders nothing itself and changes no
 * cursor; the application re-cuts and redraws. KeyPressActivation is off.
 *
 * StartGesture / MoveGesture / EndGesture are what the event callbacks call, in display
 * pixels (lower-left origin); an application or a test may call them directly.
 */
#ifndef vtkCwCutWidget_h
#define vtkCwCutWidget_h

#include "cwvtkwidgets_export.h"

#include <vtkAbstractWidget.h>
#include <vtkWidgetEvent.h>

class vtkCwCutRepresentation;

class CWVTKWIDGETS_EXPORT vtkCwCutWidget : public vtkAbstractWidget
{
public:
  static vtkCwCutWidget* New();
  vtkTypeMacro(vtkCwCutWidget, vtkAbstractWidget);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetRepresentation(vtkCwCutRepresentation* rep);
  vtkCwCutRepresentation* GetCutRepresentation();
  void CreateDefaultRepresentation() override;
  /// Disabled during a gesture: the gesture ends first (EndInteractionEvent, not a click), so
  /// the mouse is not left grabbed by a widget that no longer listens.
  void SetEnabled(int enabling) override;

  /// The widget's own events, past VTK's (the constrained presses).
  enum WidgetEventIds
  {
    ConstrainedResize = vtkWidgetEvent::HoverLeave + 100,
    ConstrainedSlide
  };
  enum WidgetStateType
  {
    Start = 0, ///< no gesture
    Active     ///< a press on a part, until its button's release
  };
  int GetWidgetState() const { return this->WidgetState; }

  /// A press at (x, y); button 0 left (Resize), 1 middle (Slide). True: on a part, the gesture
  /// runs (the mouse is the widget's until EndGesture). False: the background, or a gesture
  /// runs already.
  bool StartGesture(int x, int y, int button, bool constrained);
  /// The mouse at (x, y): the drag follows once it has moved more than 2 pixels.
  void MoveGesture(int x, int y);
  /// Ends the gesture running (nothing otherwise). click: the mouse did not move; below:
  /// Shift at the release.
  void EndGesture(bool click, bool below);

  /// The button of the gesture running or last run (0 left, 1 middle).
  int GetButton() const { return this->Button; }
  /// The last gesture ended where it began.
  bool GetClick() const { return this->Click; }
  /// Shift was held at the last release.
  bool GetBelow() const { return this->Below; }

protected:
  vtkCwCutWidget();
  ~vtkCwCutWidget() override;

  static void ResizeAction(vtkAbstractWidget* w);
  static void ConstrainedResizeAction(vtkAbstractWidget* w);
  static void SlideAction(vtkAbstractWidget* w);
  static void ConstrainedSlideAction(vtkAbstractWidget* w);
  static void MoveAction(vtkAbstractWidget* w);
  static void EndResizeAction(vtkAbstractWidget* w);
  static void EndSlideAction(vtkAbstractWidget* w);

private:
  static void Press(vtkAbstractWidget* w, int button, bool constrained);
  static void Release(vtkAbstractWidget* w, int button);

  int WidgetState = Start;
  int Button = -1;
  int PressedAt[2] = { 0, 0 };
  int Last[2] = { 0, 0 };
  bool Moved = false;
  bool Click = false;
  bool Below = false;

  vtkCwCutWidget(const vtkCwCutWidget&) = delete;
  void operator=(const vtkCwCutWidget&) = delete;
};

#endif
