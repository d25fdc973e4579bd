// The one progress-and-Cancel display of the studio's long operations (issue 19, item 5):
// opening a model, auto-rig, sketching a window, Expose, align and the exact cuts on idle each
// run on a worker thread and show here while they run, the GUI thread free meanwhile.
//
// A task begins with its title and what its Cancel does, reports a fraction and the step it
// is at, and ends; all on the GUI thread (the workers queue their reports to their owners,
// which call report()). The status bar shows the newest running task: its title and step, a
// bar (busy while no fraction is known) and Cancel, which calls that task's cancel once and
// shows "cancelling". Tasks overlap (the exact cuts of a commit under a running align):
// ending the shown one shows the one begun before it. A modal task (an open, which replaces
// the document) is shown instead in a window-modal progress dialog after MinimumDurationMs,
// so the window repaints but takes no edits while it runs.
#ifndef qCwStudioProgress_h
#define qCwStudioProgress_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <vector>

class QLabel;
class QMainWindow;
class QProgressBar;
class QProgressDialog;
class QPushButton;

class qCwStudioProgress : public QObject
{
  Q_OBJECT
public:
  /// Adds the label, bar and Cancel button to window's status bar (hidden while idle).
  explicit qCwStudioProgress(QMainWindow* window);
  ~qCwStudioProgress() override;

  enum class Style
  {
    StatusBar, ///< the status bar's label, bar and Cancel; the window takes edits
    Modal      ///< a window-modal QProgressDialog (objectName = dialogName) after the delay
  };
  /// A new task, shown after delayMs (0: at once; a modal one after MinimumDurationMs too:
  /// a short task never flashes). cancel: what Cancel does (null: no Cancel). Returns its id
  /// (never 0).
  int begin(const QString& title, std::function<void()> cancel, Style style = Style::StatusBar,
    const QString& dialogName = QStringLiteral("taskProgress"), int delayMs = 0);
  /// fraction in [0, 1] (clamped), negative: busy (unknown); step: what the task is doing
  /// (empty: keeps the last). Ignored for a task that has ended.
  void report(int task, double fraction, const QString& step = QString());
  /// The task is over (done, failed or cancelled); the next one down is shown.
  void end(int task);

  bool isRunning(int task) const;
  int runningCount() const { return int(this->Tasks.size()); }
  /// The shown task (the newest whose delay has passed), for the tests and the status: its id (0:
  /// none), title, step and fraction (negative: busy).
  int shownTask() const;
  QString title() const;
  QString step() const;
  double fraction() const;
  /// The shown task's Cancel (the button, the dialog's Cancel).
  void cancelShown();
  /// Cancels a task by id (no-op when it ended or has no cancel, or was cancelled already).
  void cancel(int task);

  QLabel* label() const { return this->Label; }
  QProgressBar* bar() const { return this->Bar; }
  QPushButton* cancelButton() const { return this->Button; }
  /// The shown modal task's dialog and its bar (null when none is shown).
  QProgressDialog* dialog() const;
  QProgressBar* dialogBar() const;

  int MinimumDurationMs = 400;

signals:
  /// The shown task, its step or its fraction changed (or the last one ended).
  void changed();

private:
  struct Task
  {
    int Id = 0;
    QString Title, Step;
    double Fraction = -1.0;
    std::function<void()> Cancel;
    Style Kind = Style::StatusBar;
    QString DialogName;
    bool Cancelling = false;
    QElapsedTimer Since;
    int DelayMs = 0;
  };
  const Task* shown() const;
  Task* find(int id);
  void refresh();

  QMainWindow* Window;
  QLabel* Label;
  QProgressBar* Bar;
  QPushButton* Button;
  QPointer<QProgressDialog> Dialog;
  QPointer<QProgressBar> DialogBar;
  int DialogTask = 0;
  bool InCancel = false; ///< in a task's cancel (maybe the dialog's Cancel handler)
  std::vector<Task> Tasks;
  int Next = 1;
};

#endif
