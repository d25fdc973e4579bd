// Expose in the studio (Li et al. 2007, section 7.2): the automatic cutaway of the checked
// targets. The engine `cutaway expose` runs (app/engine/cwExpose.h, cwcli::ExposeSession:
// occlusion graphs and view rays, view selection by E_v (section 5.3), inset solve, exact cut
// with cut-loose parts removed, verification and repair) works on a worker thread over a deep
// copy of the model and rig; progress (its stages) and the result come back as queued calls,
// Cancel drops the result. Views (ViewMode): the best view, chosen as the CLI chooses it among
// the rig's saved views, else candidate views; or the view the user looks through
// (ExposeOptions::FromView). Then the cut parameters are animated from their current values to
// the solved ones (cw::InterpolateCut, ~0.6 s, every frame re-cut on the interactive path)
// while the camera goes to the chosen view, and the cuts are committed as one undoable edit: a
// "cut" step (volume "mapping") per cut part, removed parts hidden, the targets set and drawn
// in the illustrative style (non-targets desaturated). Undo returns the cuts; the camera stays
// where Expose took it (a camera move is never an edit in the studio).
#ifndef qCwStudioExposer_h
#define qCwStudioExposer_h

#include "cwCamera.h"
#include "cwInsetSolver.h"
#include "cwPartMapping.h"
#include "cwResourceLimits.h"

#include <QElapsedTimer>
#include <QObject>
#include <QStringList>

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

class qCwStudioController;
class qCwStudioCutAnimation;
class qCwStudioCutEditor;

class qCwStudioExposer : public QObject
{
  Q_OBJECT
public:
  qCwStudioExposer(
    qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent = nullptr);
  ~qCwStudioExposer() override;

  /// Which views Expose considers.
  enum class ViewMode
  {
    BestView, ///< as `cutaway expose`: the rig's saved views, else candidate views (default)
    ThisView  ///< the camera given to start() alone
  };
  ViewMode Views = ViewMode::BestView;
  /// The view the last Expose chose, and how it was measured.
  struct ChosenView
  {
    QString Name; ///< the rig view's or candidate view's name; "this view" for ThisView
    cw::CameraParameters Camera;
    bool Given = false;        ///< ViewMode::ThisView: the camera given to start()
    bool FromRig = false;      ///< one of the rig's saved views
    int Considered = 0;        ///< views whose E_v was compared
    int Width = 0, Height = 0; ///< pixels of the graph renders (as `cutaway expose --size`)
    double Seconds = 0.0;      ///< the worker's wall time: graphs, rays, selection, solve, cuts
  };
  const ChosenView& lastView() const { return this->Chosen; }

  bool isRunning() const;
  /// Animation length in milliseconds (0: no animation, the result at once). Default 600.
  int AnimationMs = 600;
  /// Renders of the solver are at most this many pixels on a side (the view's aspect).
  int MaxRenderSize = 512;
  /// The last solve: per target, the visibility ratio the verification render measured.
  const std::vector<double>& lastVisibility() const { return this->Visibility; }
  /// The last Expose's open cuts its exact cuts did not serve (the commit cut them again): the
  /// parts its verification cut on the interactive path (corefinement refused them; the cut
  /// step cuts them the same way), window mappings and ranges a cut step cannot store. The
  /// others' cut steps take the worker's exact cuts (qCwStudioCutCache::Given).
  const QStringList& recutParts() const { return this->Recut; }

public slots:
  /// Exposes targets (part names; empty: the pipeline's view.targets) in a view of width x
  /// height pixels: the best view (Views) or camera's. False (errorOccurred on the controller)
  /// when it cannot start.
  bool start(
    const cw::CameraParameters& camera, int width, int height, const QStringList& targets = {});
  void cancel();
  /// Section 7.1's inset constraints for the view camera (width x height): the occlusion graph
  /// and view rays of that view, computed on the worker; constraintsReady when done.
  bool prepareConstraints(const cw::CameraParameters& camera, int width, int height);

public:
  /// The constraints of the last prepared view (null before), and that view's camera.
  std::shared_ptr<const cw::InsetProblem> constraints() const { return this->Problem; }
  const cw::CameraParameters& constraintsCamera() const { return this->ProblemCamera; }

signals:
  void constraintsReady(bool ok);
  /// A status line: what Expose is doing, then what it did.
  void progress(const QString& stage);
  /// start() began an Expose (the window shows its progress and Cancel).
  void started();
  /// The engine filter's progress while it solves (vtkCwExposeFilter's ProgressEvents: the
  /// fraction and the step as its progress text: "occlusion graph 3/14", "solving", ...).
  void stepProgress(double fraction, const QString& step);
  /// ok: the cutaway was applied (one undo step); false: cancelled or failed.
  void finished(bool ok);

private:
  struct Solution;
  void solved(std::shared_ptr<Solution> solution, const QString& error);
  void apply();

  qCwStudioController* Controller;
  qCwStudioCutEditor* Editor;
  std::unique_ptr<std::thread> Worker;
  std::shared_ptr<cw::CancelFlag> Cancelled;
  std::shared_ptr<Solution> Result;
  qCwStudioCutAnimation* Animation;
  std::vector<double> Visibility;
  QStringList Recut;
  ChosenView Chosen;
  QElapsedTimer Timer; ///< since start()
  std::shared_ptr<const cw::InsetProblem> Problem;
  cw::CameraParameters ProblemCamera;
};

#endif
