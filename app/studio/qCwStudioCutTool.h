// The Cut tool's gestures in the view (Li et al. 2007, section 7.1): the Qt adapter of the VTK
// widget pair vtkCwCutWidget + vtkCwCutRepresentation (widgets/vtk: the events, the picking,
// the drag arithmetic of cw::CutDragger), which it owns on the view's interactor, to the cut
// editor (qCwStudioCutEditor: the preview, the commit with undo), the click cuts
// (qCwStudioClickCuts) and the inset constraints (qCwStudioExposer). A press on a part starts
// a drag (left: the nearest cutting face follows the surface under the mouse; middle: the cut
// slides; Ctrl: one parameter only), a move follows it (the widget's InteractionEvent), the
// release commits it (EndInteractionEvent: one undo step) or, for a click, opens or closes the
// part's cut. qCwStudioWindow makes it and wires it; it knows no widget but two actions.
#ifndef qCwStudioCutTool_h
#define qCwStudioCutTool_h

#include "cwCutDragger.h"
#include "cwPartMapping.h"

#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

class QAction;
class qCwStudioClickCuts;
class qCwStudioController;
class qCwStudioCutEditor;
class qCwStudioExposer;
class qCwStudioScene;
class vtkCwCutWidget;
class vtkRenderWindow;

class qCwStudioCutTool : public QObject
{
  Q_OBJECT
public:
  qCwStudioCutTool(qCwStudioController* controller, qCwStudioCutEditor* editor,
    qCwStudioExposer* exposer, qCwStudioClickCuts* clickCuts, qCwStudioScene* scene,
    vtkRenderWindow* renderWindow, QObject* parent = nullptr);
  ~qCwStudioCutTool() override;

  /// Picks the part at the view pixel (the window's pickAt: selects it, emits partPicked);
  /// returns its index or -1.
  std::function<int(int, int)> Pick;
  /// Redraws the scene from the document (the window's rebuildScene).
  std::function<void()> Rebuild;

  /// View > Inset constraints (computed for the current view when switched on, dropped when
  /// the exposer cannot) and View > Layer mode.
  void setActions(QAction* insetConstraints, QAction* layerMode);

  /// The Cut tool on (the widget takes the presses on parts) or off (the camera has them all).
  void setEnabled(bool on);
  bool isEnabled() const;
  /// The widget (its representation picks with Pick and drags the editor's targets).
  vtkCwCutWidget* widget() const;

  /// The gestures as the widget's events run them (x, y: VTK's lower-left origin), for
  /// callers without mouse events (tests). press returns whether it was on a part (then the
  /// camera does not move); button 0 left, 1 middle (the middle slides the range, the left
  /// resizes it); ctrl: one parameter.
  bool press(int x, int y, int button, bool ctrl);
  void move(int x, int y);
  /// click: the button came up where it went down; below: layer mode's Shift-click.
  void release(bool click, bool below);
  /// Click on a part: an open cut closes, a closed one opens (to the range it had last in this
  /// session, else the whole range); with the constraints as far as they allow; layer mode:
  /// the layers above part, or below it.
  bool toggleCut(unsigned int part, bool below = false);
  /// The bevel of the cut steps of the named parts (all when none; cw::BevelSteps) toward the
  /// current view, one undo step; false when no step changed.
  bool setBevel(int degrees, const std::vector<std::string>& parts);

  /// The part under the press of the gesture running now, or -1.
  int pressedPart() const { return this->CutPart; }
  /// The cut part had when last open in this session (a closed cut reopens to it).
  bool lastOpenCut(unsigned int part, cw::PartCut* cut) const;

signals:
  /// A refusal or a note for the status bar.
  void message(const QString& text);

private:
  void gestureStarted();
  void gestureMoved();
  void gestureEnded();
  void finish(bool click, bool below);

  qCwStudioController* Controller;
  qCwStudioCutEditor* CutEditor;
  qCwStudioExposer* Exposer;
  qCwStudioClickCuts* ClickCuts;
  qCwStudioScene* Scene;
  vtkRenderWindow* RenderWindow;
  QAction* InsetConstraints = nullptr;
  QAction* LayerMode = nullptr;
  vtkSmartPointer<vtkCwCutWidget> Widget;
  int CutPart = -1;     ///< the part under the press
  QString PressRefused; ///< why the pressed part has no cut to drag
  cw::CutTarget Target; ///< what the press drags, from the press to gestureStarted
  std::map<unsigned int, cw::PartCut> LastOpenCut;
};

#endif
