// The Cut tool's gestures in the view (Li et al. 2007, section 7.1): the glue between the
// interactor style (vtkCwStudioInteractorStyle's Press/Move/Release) and the cut editor
// (qCwStudioCutEditor: the drag arithmetic of cwCutDrag, the commit), the click cuts
// (qCwStudioClickCuts) and the inset constraints (qCwStudioExposer). A press on a part starts
// a drag (left or right: the nearest cutting face follows the surface under the mouse; middle:
// the cut slides; Ctrl: one parameter only), a move follows it, the release commits it (one
// undo step) or, for a click, opens or closes the part's cut. qCwStudioWindow makes it and
// wires it; it knows no widget but two actions.
#ifndef qCwStudioCutTool_h
#define qCwStudioCutTool_h

#include "cwPartMapping.h"

#include <QObject>
#include <QString>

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
class vtkRenderWindow;

class qCwStudioCutTool : public QObject
{
  Q_OBJECT
public:
  qCwStudioCutTool(qCwStudioController* controller, qCwStudioCutEditor* editor,
    qCwStudioExposer* exposer, qCwStudioClickCuts* clickCuts, qCwStudioScene* scene,
    vtkRenderWindow* renderWindow, QObject* parent = nullptr);

  /// Picks the part at the view pixel (the window's pickAt: selects it, emits partPicked);
  /// returns its index or -1.
  std::function<int(int, int)> Pick;
  /// Redraws the scene from the document (the window's rebuildScene).
  std::function<void()> Rebuild;

  /// View > Inset constraints (computed for the current view when switched on, dropped when
  /// the exposer cannot) and View > Layer mode.
  void setActions(QAction* insetConstraints, QAction* layerMode);

  /// The gestures (x, y: VTK's lower-left origin). press returns whether it was on a part
  /// (then the camera does not move); button as the style numbers them (0 left, 1 middle,
  /// 2 right): the middle slides the range, the others resize it; ctrl: one parameter.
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
  qCwStudioController* Controller;
  qCwStudioCutEditor* CutEditor;
  qCwStudioExposer* Exposer;
  qCwStudioClickCuts* ClickCuts;
  qCwStudioScene* Scene;
  vtkRenderWindow* RenderWindow;
  QAction* InsetConstraints = nullptr;
  QAction* LayerMode = nullptr;
  int CutPart = -1; ///< the part under the press
  std::map<unsigned int, cw::PartCut> LastOpenCut;
};

#endif
