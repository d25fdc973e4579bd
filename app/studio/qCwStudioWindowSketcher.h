// Rig > Sketch window / Sketch four-sided window (Li et al. 2007, section 5.1, last paragraph,
// Figure 11): while a mode is on, a left drag over the selected part (or the part under the
// press) paints a stroke (the scissors' brush and line overlay); the release hands it, with
// the view's camera and size, to cw::SketchFreeformWindow / cw::SketchFourSidedWindow (freeform:
// one stroke; four-sided: the second stroke completes the first) on a worker thread over a copy
// of the part's surface (issue 19: the GUI keeps answering; the window's progress display shows
// it, busy, with Cancel, which drops the result); when it lands, qCwStudioController::
// applySketchedWindow makes it one undo step. The selected part's window curve is drawn on its
// surface while a mode is on. Esc cancels a pending first stroke and leaves the mode. No
// geometry here.
#ifndef qCwStudioWindowSketcher_h
#define qCwStudioWindowSketcher_h

#include "cwStroke.h"

#include <QObject>

#include <vtkSmartPointer.h>

#include <array>
#include <list>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QAction;
class QMenu;
class QShortcut;
class qCwStudioWindow;
class vtkActor;
class vtkActor2D;
class vtkCallbackCommand;
class vtkObject;
class vtkRenderWindowInteractor;

class qCwStudioWindowSketcher : public QObject
{
  Q_OBJECT
public:
  enum class Mode
  {
    Off,
    Freeform,
    FourSided
  };

  explicit qCwStudioWindowSketcher(qCwStudioWindow* window);
  ~qCwStudioWindowSketcher() override;

  /// Connects to the controller's scene and rig signals and the part tree; called once the
  /// window has connected its own (which rebuild the renderer's props first).
  void attach();
  /// Adds the two checkable actions (actionSketchWindow, actionSketchFourSidedWindow).
  void addActions(QMenu* menu);
  Mode mode() const { return this->Current; }
  void setMode(Mode mode);
  /// Esc: drops a pending first stroke and leaves the mode.
  void cancel();
  /// The four-sided mode's first stroke, waiting for the second.
  bool hasPendingStroke() const { return this->First.has_value(); }
  const cw::Stroke& lastStroke() const { return this->Last; }
  /// Makes the window of part from strokes (one: freeform, two: four-sided) on the worker;
  /// false (with the reason) when it cannot start. The drag's release calls it.
  bool startSketch(unsigned int part, const std::vector<cw::Stroke>& strokes);
  /// A window being made on the worker.
  bool isSketching() const { return this->Job != nullptr; }
  /// Cancel (the progress display): the window being made is dropped, the rig unchanged.
  void cancelSketch();
  QAction* freeformAction() const { return this->FreeformAction; }
  QAction* fourSidedAction() const { return this->FourSidedAction; }

signals:
  void message(const QString& text);
  /// A window made on the worker landed: applied (true), refused, failed or cancelled (false).
  void sketchFinished(bool applied);

private:
  static void OnViewEvent(vtkObject*, unsigned long event, void* self, void*);
  void viewEvent(unsigned long event);
  void refreshOverlays();
  int targetPart(int x, int y) const;

  qCwStudioWindow* Window;
  Mode Current = Mode::Off;
  QAction* FreeformAction = nullptr;
  QAction* FourSidedAction = nullptr;
  QShortcut* Escape = nullptr;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkCallbackCommand> Observer;
  vtkSmartPointer<vtkActor2D> Brush, StrokeLine, FirstLine;
  vtkSmartPointer<vtkActor> CurveLine;
  bool Drawing = false;
  int Part = -1;
  std::vector<std::array<double, 2>> Points; // display coordinates, y up
  std::optional<cw::Stroke> First;
  std::vector<std::array<double, 2>> FirstPoints;
  cw::Stroke Last;

  struct SketchJob;
  void landSketch(const std::shared_ptr<SketchJob>& job);
  std::shared_ptr<SketchJob> Job; ///< the one whose result will be applied
  /// Every worker not joined yet (a cancelled one runs on until its kernel returns).
  std::list<std::pair<std::shared_ptr<SketchJob>, std::thread>> Workers;
  int Task = 0; ///< the progress display's task
};

#endif
