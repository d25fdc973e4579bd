// Crash safety of Cutaway Studio (issue 11, item 4): autosave and crash recovery.
//
// Each studio process is a session with two files in the autosave folder
// (QStandardPaths::AppDataLocation/autosave, or $CUTAWAY_STUDIO_AUTOSAVE_DIR):
//  - SESSION.lock: the marker, written when the session starts: {"pid", "start_time" (the
//    process's start in clock ticks after boot, /proc/PID/stat field 22, so that a reused pid is
//    not mistaken for the old process), "host"};
//  - SESSION.autosave.json: the document (pipeline, rig, camera), written atomically
//    (cwAtomicFile) after edits: debounced, DebounceMs after the last edit, and at most
//    MaxDelayMs after the first edit not yet autosaved, so that a stream of edits still saves.
//  - SESSION.model-N.glb: only while the model itself is edited (the Modeling dock: pasted,
//    moved, joined, cut parts): the edited model as a multi-part .glb, named by the autosave
//    that refers to it. A new model is written under a new N before the autosave that names it,
//    and the previous one is removed only after that autosave is written, so the autosave on
//    disk always names a complete model.
// A clean exit (finish(), the destructor) removes them all. On start, a marker whose process is
// gone (no such pid, or a pid of a later process) with an autosave beside it is a crashed
// session: offerRecovery() asks the user (or $CUTAWAY_STUDIO_RECOVER=recover|discard answers),
// and recover() restores the document exactly — the same pipeline JSON, rig JSON and camera —
// with a fresh undo history starting there. A marker without an autosave (a crash before the
// first edit) is removed silently.
#ifndef qCwAutosave_h
#define qCwAutosave_h

#include "qCwStudioController.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <vector>

class QWidget;

/// The document in the autosave format: {"format": "cutaway-studio-autosave", "version": 1,
/// "pipeline": pipeline JSON, "rig": rig JSON or null, "camera": camera JSON, "edited_model":
/// path of the edited model's .glb or null (the pipeline's model as read)}.
std::string qCwAutosaveToJson(const qCwStudioDocument& doc, const cw::CameraParameters& camera,
  const std::string& editedModel = std::string());
/// Reads it back; throws cw::InputError naming source and the problem. The edited model's path
/// (empty when none) goes to editedModel; reading that model is the caller's (recover()).
qCwStudioDocument qCwAutosaveFromJson(const std::string& json, const std::string& source,
  cw::CameraParameters* camera, std::string* editedModel = nullptr);

class qCwAutosave : public QObject
{
  Q_OBJECT
public:
  /// A crashed session found in the folder.
  struct Session
  {
    QString Lock;     ///< its marker
    QString Autosave; ///< its document
    qint64 Pid = 0;
    QString Model;       ///< the model its document names
    QString EditedModel; ///< its edited model (.glb), empty when the model was not edited
    qint64 SavedAt = 0;  ///< modification time of the autosave, ms since the epoch
  };

  explicit qCwAutosave(qCwStudioController* controller, QObject* parent = nullptr);
  /// A clean end: removes this session's files (see finish()).
  ~qCwAutosave() override;

  /// $CUTAWAY_STUDIO_AUTOSAVE_DIR, else QStandardPaths::AppDataLocation + "/autosave".
  static QString defaultDirectory();
  /// Before start(); default defaultDirectory().
  void setDirectory(const QString& dir) { this->Dir = dir; }
  QString directory() const { return this->Dir; }
  /// Debounce after the last edit and the longest wait after the first unsaved one (ms).
  void setDelays(int debounceMs, int maxDelayMs);

  /// Creates the folder and this session's marker, and autosaves from now on. false (the
  /// reason in lastError()) when the folder cannot be written: the studio runs without.
  bool start();
  /// Removes this session's marker and autosave and stops (a clean exit).
  void finish();
  bool isRunning() const { return !this->Lock.isEmpty(); }

  /// This session's files.
  QString lockPath() const { return this->Lock; }
  QString autosavePath() const { return this->File; }
  /// The debounce timer (tests: check it is armed, or fire it with timer()->timeout()).
  QTimer* timer() { return &this->Timer; }
  /// Autosaves written by this session, and the last failure.
  int saveCount() const { return this->Saves; }
  QString lastError() const { return this->LastError; }

  /// Crashed sessions in the folder (dead pids with an autosave), newest first. Stale markers
  /// without an autosave are removed on the way.
  std::vector<Session> crashedSessions() const;
  /// Whether the process of a marker is alive (same pid and same start time).
  static bool isProcessAlive(qint64 pid, const QString& startTime);
  /// Restores the session's document into the controller, autosaves it as this session's, and
  /// removes the crashed session's files. false (files kept, error reported) on failure.
  bool recover(const Session& session);
  /// Removes a crashed session's files.
  static void discard(const Session& session);
  /// On start: for the newest crashed session, asks whether to recover it (a dialog on parent;
  /// $CUTAWAY_STUDIO_RECOVER=recover or discard answers without asking). Older crashed sessions
  /// stay for the next start. Returns true when a document was recovered.
  bool offerRecovery(QWidget* parent);

public slots:
  /// An edit happened: (re)arms the debounce timer.
  void noteEdit();
  /// Writes the autosave now (when a model is open and the document differs from the last
  /// one written). false on a failed write: the previous autosave stays, lastError() and the
  /// controller's status bar say why.
  bool saveNow();

signals:
  void autosaved(const QString& path);
  void autosaveFailed(const QString& message);

private:
  qCwStudioController* Controller;
  QString Dir;
  QString Lock, File;
  QTimer Timer;
  int DebounceMs = 2000;
  int MaxDelayMs = 30000;
  qint64 PendingSince = -1; ///< ms since the epoch of the first edit not autosaved, -1 none
  std::string LastWritten;
  /// The edited model last written and its file (empty: none written).
  vtkSmartPointer<vtkPartitionedDataSetCollection> WrittenModel;
  QString ModelFile;
  int ModelFiles = 0;
  int Saves = 0;
  QString LastError;
};

#endif
