// The modeling-by-example session of the studio (Funkhouser et al. 2004, Fig. 2 and sections
// 3-6), as a non-widget controller beside qCwStudioController: search the shape database by
// text or by a part of the current model (part-in-whole, 7.2), open a result, copy a part
// (from the model, a search result or the scissors), paste it as a new part, insert a box,
// align a part to a part or a box (6.1, vtkCwOptimalAligner's kernel on a worker thread),
// transform it (the gizmo's matrix), join two parts along open boundaries (6.2), cut a part
// with the intelligent scissors (section 4: stroke, over-draw, accept), save a multi-part
// .glb. Every model edit is one undoable document edit (qCwStudioController::commitModel):
// the document holds the model, so undo/redo of every step is the studio's snapshot undo.
#ifndef qCwModelingController_h
#define qCwModelingController_h

#include "cwIntelligentScissors.h"
#include "cwJoinParts.h"
#include "cwOptimalAlignment.h"
#include "cwResourceLimits.h"
#include "cwShapeIndex.h"
#include "cwStroke.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <thread>
#include <vector>

class qCwStudioController;

class qCwModelingController : public QObject
{
  Q_OBJECT
public:
  explicit qCwModelingController(qCwStudioController* studio, QObject* parent = nullptr);
  ~qCwModelingController() override;

  qCwStudioController* studio() const { return this->Studio; }

  // --- shape database (section 7) ---------------------------------------------------------
  /// Opens a database made by `cutaway index`; false (errorOccurred) when it cannot be read.
  bool openDatabase(const QString& dir);
  const cw::ShapeIndex* database() const { return this->Index.get(); }
  /// Text search over the models' keywords; the results replace results().
  bool searchText(const QString& text, int top = 12);
  /// Part-in-whole shape search: the whole current model as the query, the faces of `part`
  /// weighted by `weight` (section 7.2; 1 = the whole model, unweighted).
  bool searchSimilarToPart(unsigned int part, double weight = 10.0, int top = 12);
  /// Part-in-whole search from a selection (Fig. 2 (b): two boxes): the whole current model as
  /// the query, the faces of `parts` and the faces painted with brushFaces() weighted by
  /// `weight`. Nothing selected: refused with the reason.
  bool searchSimilarToSelection(
    const std::vector<unsigned int>& parts, double weight = 10.0, int top = 12);

  // --- face selection (the face brush) -------------------------------------------------------
  /// Selects (erase: deselects) the faces under a paint stroke over every part of the current
  /// model (cw::FacesUnderStroke: in the stroke's corridor, not hidden); returns how many
  /// faces changed, -1 on error. Not a model edit (no undo step); cleared with the model.
  int brushFaces(const cw::Stroke& stroke, bool erase = false);
  void clearFaceSelection();
  /// Selected faces over all parts.
  std::size_t selectedFaceCount() const;
  /// Per part index: one flag per triangle of its polygons (fanned, in cell order), or empty.
  std::vector<std::uint8_t> selectedFaces(unsigned int part) const;
  const std::vector<cw::ShapeSearchResult>& results() const { return this->Results; }
  /// Full path of the model of result r (the database's root + its relative path).
  QString resultModelPath(std::size_t r) const;
  /// Full path of its thumbnail, or "".
  QString resultThumbnail(std::size_t r) const;
  /// Opens result r as the current model (resets the document, like File > Open).
  bool openResult(std::size_t r);

  // --- clipboard --------------------------------------------------------------------------
  /// Copies part i of the current model.
  bool copyPart(unsigned int part);
  /// Copies a part of another model file (a search result): by name, or the whole model
  /// merged into one part when partName is empty.
  bool copyPartFromFile(const QString& model, const QString& partName);
  bool hasClipboard() const { return this->Clipboard != nullptr; }
  QString clipboardName() const { return this->ClipboardName; }
  /// Pastes the clipboard as a new part (a deep copy, so it can be moved alone); returns its
  /// index or -1.
  int pastePart();

  // --- model edits (each one undoable) ------------------------------------------------------
  /// A box part (12 outward triangles, cw::BoxSurface): the placeholder of Fig. 2 (b), (e).
  int insertBox(const std::array<double, 3>& centre, const std::array<double, 3>& size,
    const QString& name = QStringLiteral("box"));
  /// Maps the part's points by the row-major 4x4 matrix (triangles reversed when it mirrors).
  bool transformPart(
    unsigned int part, const std::array<double, 16>& matrix, const QString& text = QString());
  /// Optimal alignment (section 6.1) of `part` onto `target` (a part or an inserted box), on a
  /// worker thread; alignmentFinished reports; the move is one undoable edit.
  bool startAlign(unsigned int part, unsigned int target);
  bool isAligning() const { return this->Worker != nullptr; }
  /// Cancels the running alignment: the aligner stops at its next poll (cw::CancelFlag), the
  /// model is left unchanged and no result is applied, even one that was already on its way;
  /// alignmentFinished(false) and alignmentCancelled() report once the worker has stopped.
  void cancelAlign();
  /// Runs startAlign and waits for it (the CLI-like path for tests and scripts).
  bool alignPart(unsigned int part, unsigned int target);
  const cw::AlignmentResult& lastAlignment() const { return this->LastAlignment; }
  /// "Next alignment" (issue 23): a symmetric target has several equally good placements; this
  /// moves the part last aligned to the next of the best distinct ones onto the same target
  /// (cw::AlignAlternatives, AlternativesWanted of them, best first, wrapping round). The first
  /// call computes them on the worker (alignmentFinished reports, Cancel works as for Align);
  /// later calls move the part at once. Each move is one undoable edit. Refused, with a message,
  /// when no alignment was made or the model changed since the last one (an edit, an undo).
  bool startNextAlignment();
  /// Runs startNextAlignment and waits for it.
  bool nextAlignment();
  /// Whether startNextAlignment would be taken now.
  bool canNextAlignment() const;
  /// The distinct placements found (0 before the first next alignment) and the one applied.
  int alternativeCount() const { return int(this->Aligned.Alternatives.size()); }
  int alternativeIndex() const { return this->Aligned.Index; }
  static constexpr int AlternativesWanted = 4;
  /// Parameters of the alignments that follow (default: cw::AlignmentParameters{}, 64^3, B 16).
  void setAlignmentParameters(const cw::AlignmentParameters& p) { this->AlignParameters = p; }
  const cw::AlignmentParameters& alignmentParameters() const { return this->AlignParameters; }
  /// Whether the alignment also tries the mirrored part (section 6.1; default on).
  void setAllowMirror(bool on) { this->AlignParameters.AllowMirror = on; }
  bool allowMirror() const { return this->AlignParameters.AllowMirror; }

  /// Joins part b onto part a along their closest open boundary loops (section 6.2): a
  /// becomes the joined part, b is removed. previewJoin + acceptJoin.
  bool joinParts(unsigned int a, unsigned int b, double smoothingDistance = 0.0);
  /// The same with every parameter: the loops (-1: the closest pair), the blending distance
  /// (model units), weight and iterations (cw::JoinParameters).
  bool joinParts(unsigned int a, unsigned int b, const cw::JoinParameters& parameters);
  /// Computes the join of b onto a without editing the model: joinPreview() is the joined
  /// surface, drawn by the panel until acceptJoin() commits it (one undoable edit) or
  /// cancelJoin() drops it. A model edit, undo or a new model drops it too.
  bool previewJoin(unsigned int a, unsigned int b, const cw::JoinParameters& parameters = {});
  bool hasJoinPreview() const { return this->JoinPreview != nullptr; }
  vtkPolyData* joinPreview() const { return this->JoinPreview; }
  const cw::JoinResult& joinPreviewResult() const { return this->JoinPreviewResult; }
  bool acceptJoin();
  void cancelJoin();
  /// The open boundary loops of a part, numbered as cw::JoinParameters::LoopA/LoopB number
  /// them (vtkCwJoinParts's mesh); empty when it has none or its boundary is not simple loops.
  std::vector<std::vector<std::array<double, 3>>> boundaryLoops(unsigned int part) const;
  /// The loop of `part` nearest the view pixel (x, y) (origin top-left, y down) of a w x h view
  /// seen through `camera`, when within maxPixels of it; else -1. pixels: its distance.
  int nearestLoop(unsigned int part, const cw::CameraParameters& camera, int w, int h, double x,
    double y, double maxPixels, double* pixels = nullptr) const;
  bool removePart(unsigned int part);
  /// Writes the current model (after model edits, before pipeline steps) as a multi-part
  /// .glb (atomic).
  bool saveGlb(const QString& path);

  // --- intelligent scissors (section 4) ----------------------------------------------------
  /// The first stroke on a part proposes the least-cost closed cut (4.2); a further stroke
  /// on the same part over-draws it (4.3). The proposal is proposedCut(); nothing is edited
  /// until acceptCut().
  /// In laser mode a stroke adds a laser cut instead (Fig. 3: through everything under it).
  bool scissorStroke(unsigned int part, const cw::Stroke& stroke);
  bool hasProposedCut() const { return !this->ProposedCut.empty() || !this->LaserLines.empty(); }
  void setLaserMode(bool on) { this->Laser = on; }
  bool laserMode() const { return this->Laser; }
  /// The cost weights (exponents alpha, beta, gamma, delta of section 4.1) and the rest of
  /// cw::ScissorParameters; they apply from the next scissors session (the next first stroke).
  void setScissorParameters(const cw::ScissorParameters& p) { this->ScissorSettings = p; }
  const cw::ScissorParameters& scissorParameters() const { return this->ScissorSettings; }
  /// The laser cuts of the current session, as polylines (a closed one ends at its first point).
  const std::vector<std::vector<std::array<double, 3>>>& proposedLaser() const
  {
    return this->LaserLines;
  }
  int scissorPart() const { return this->ScissorPart; }
  /// Strokes of the current scissors session: 1 after the cut, +1 per over-draw.
  int strokeCount() const { return this->Strokes; }
  /// The proposed contour, closed (first point not repeated).
  const std::vector<std::array<double, 3>>& proposedCut() const { return this->ProposedCut; }
  /// Splits the part along the proposed cut: its pieces become parts "<name>.<k>" (largest
  /// first), one undoable edit. The first piece also goes to the clipboard (copy a cut part).
  bool acceptCut();
  void cancelCut();

  /// Seconds of the last search, alignment, join or scissors step (for the session figures).
  double lastSeconds() const { return this->LastSeconds; }

signals:
  void resultsChanged();
  void clipboardChanged();
  void scissorsChanged();      ///< the proposal changed (drawn on the mesh) or was cleared
  void joinPreviewChanged();   ///< a join preview came or went
  void faceSelectionChanged(); ///< brushed faces changed
  /// An alignment began on the worker ("Align PART", "Next alignment of PART").
  void alignmentStarted(const QString& title);
  /// The aligner's stage (cw::AlignmentParameters::Progress: rasterizing, harmonics,
  /// correlating, refining i/n, ICP) and fraction, queued from the worker.
  void alignmentProgress(double fraction, const QString& step);
  void alignmentFinished(bool ok);
  void alignmentCancelled(); ///< before alignmentFinished(false), after cancelAlign()
  /// cancelAlign() was called (the panel's button or the window's progress Cancel); the
  /// worker stops at its next poll.
  void alignmentCancelling();
  void errorOccurred(const QString& title, const QString& message);
  void statusMessage(const QString& message);

private:
  /// The current model with part i's mesh replaced (nullptr: removed) and parts appended.
  vtkSmartPointer<vtkPartitionedDataSetCollection> EditedModel(
    const std::vector<std::pair<unsigned int, vtkSmartPointer<vtkPolyData>>>& replace,
    const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& append) const;
  bool validPart(unsigned int part, const QString& title);
  void fail(const QString& title, const QString& message);
  /// The worker of Align and Next alignment: AlignOptimal, or AlignAlternatives when
  /// `alternatives`, of the two surfaces; finishAlign applies the result on the GUI thread.
  bool launchAlign(unsigned int part, unsigned int target,
    std::shared_ptr<const cw::SurfaceMesh> source, std::shared_ptr<const cw::SurfaceMesh> goal,
    bool alternatives);

  qCwStudioController* Studio;
  std::unique_ptr<cw::ShapeIndex> Index;
  std::vector<cw::ShapeSearchResult> Results;
  vtkSmartPointer<vtkPolyData> Clipboard;
  QString ClipboardName;
  std::unique_ptr<cw::IntelligentScissors> Scissors;
  cw::IndexedMesh ScissorMesh;
  vtkPolyData* ScissorSource = nullptr; ///< the mesh the scissors were built on
  int ScissorPart = -1;
  int Strokes = 0;
  std::vector<std::array<double, 3>> ProposedCut;
  std::vector<std::vector<std::array<double, 3>>> LaserLines;
  bool Laser = false;
  cw::ScissorParameters ScissorSettings;
  vtkSmartPointer<vtkPolyData> JoinPreview;
  cw::JoinResult JoinPreviewResult;
  vtkPartitionedDataSetCollection* JoinModel = nullptr; ///< the model the preview was made on
  unsigned int JoinA = 0, JoinB = 0;
  /// Brushed faces by part name, with the mesh they were painted on (dropped when it changes).
  std::map<std::string, std::pair<vtkPolyData*, std::vector<std::uint8_t>>> Faces;
  cw::AlignmentResult LastAlignment;
  /// The last alignment, for Next alignment: the surfaces it was computed on (the part before
  /// it moved), the placement applied to that surface now, and the model it is valid for.
  struct AlignedPart
  {
    unsigned int Part = 0, Target = 0;
    std::shared_ptr<const cw::SurfaceMesh> Source, Goal;
    std::array<double, 16> Applied{};
    vtkWeakPointer<vtkPartitionedDataSetCollection> Model;
    std::vector<cw::AlignmentResult> Alternatives;
    int Index = 0;
  };
  AlignedPart Aligned;
  void finishAlign(AlignedPart aligned, std::shared_ptr<std::vector<cw::AlignmentResult>> results,
    const QString& error, vtkPartitionedDataSetCollection* model, bool alternatives);
  /// Moves the aligned part from its applied placement to Aligned.Alternatives[index].
  bool applyAlternative(int index);
  cw::AlignmentParameters AlignParameters;
  double LastSeconds = 0.0;
  std::unique_ptr<std::thread> Worker;
  std::shared_ptr<cw::CancelFlag> AlignCancel; ///< the running alignment's flag
};

#endif
