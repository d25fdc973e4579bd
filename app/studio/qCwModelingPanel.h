// The studio's "Modeling" dock (Funkhouser et al. 2004, Fig. 2): the search panel (text query,
// part-in-whole search with a weight, a thumbnail grid of the results, open or copy from a
// result), the clipboard (copy, paste), insert box, align, the affine gizmo (vtkBoxWidget2 on
// the selected part; the move is applied to the part's points on release), join, save .glb,
// and the intelligent-scissors tool in the view (a visible brush, the stroke, the proposed cut
// drawn on the mesh, Accept or over-draw). Every action calls qCwModelingController; the view
// overlays are drawn here.
#ifndef qCwModelingPanel_h
#define qCwModelingPanel_h

#include "qCwModelingController.h"
#include "qCwSearchResultGrid.h"

#include <QDockWidget>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;
class qCwStudioWindow;
class vtkObject;

class qCwModelingPanel : public QDockWidget
{
  Q_OBJECT
public:
  explicit qCwModelingPanel(qCwStudioWindow* window);
  ~qCwModelingPanel() override;

  qCwModelingController* modeling() { return this->Modeling; }
  QLineEdit* searchEdit() { return this->SearchEdit; }
  qCwSearchResultGrid* resultGrid() { return this->Results; }
  QPushButton* scissorsButton() { return this->ScissorsButton; }
  QPushButton* acceptCutButton() { return this->AcceptButton; }
  QSpinBox* brushRadius() { return this->BrushRadius; }
  QPushButton* faceBrushButton() { return this->FaceBrushButton; }
  QPushButton* pickLoopsButton() { return this->PickLoopsButton; }
  QCheckBox* mirrorBox() { return this->Mirror; }
  QCheckBox* laserBox() { return this->LaserBox; }
  /// The blending of the next join (distance, weight, iterations) and the loops chosen by
  /// click (-1: the closest pair), as cw::JoinParameters.
  cw::JoinParameters joinParameters() const;
  /// The loops chosen by click for the selected part (A) and the "other" part (B); -1 none.
  int chosenLoopA() const { return this->LoopA; }
  int chosenLoopB() const { return this->LoopB; }
  QPushButton* gizmoButton() { return this->GizmoButton; }
  vtkBoxWidget2* gizmo() { return this->Gizmo; }
  /// The part selected in the part tree (its current item), or -1.
  int selectedPart() const;
  /// Every part selected in the part tree (Ctrl/Shift-click there, Ctrl-click in the view),
  /// in part order; the current part when it is the only one.
  std::vector<unsigned int> selectedParts() const;
  /// The stroke drawn last (view camera, view size, centreline in pixels, brush radius).
  const cw::Stroke& lastStroke() const { return this->Stroke; }
  /// The view's current camera as a cw::CameraParameters.
  cw::CameraParameters viewCamera() const;

private:
  void buildSearch(class QVBoxLayout* layout);
  void buildTools(class QVBoxLayout* layout);
  void refreshResults();
  void refreshPartChoices();
  /// After a model edit: selects the part selected before (by name), or a part just added.
  void restoreSelection();
  void refreshOverlays(); ///< re-adds the overlays after the window rebuilt its scene
  void placeGizmo();
  /// A click in the view while Choose loops is on: the nearest open loop of A or B.
  void pickLoop(const std::array<double, 2>& display);
  void readScissorWeights();
  void gizmoReleased();
  static void OnViewEvent(vtkObject* caller, unsigned long event, void* self, void* data);
  void viewEvent(unsigned long event);

  qCwStudioWindow* Window;
  qCwModelingController* Modeling;
  QLineEdit* SearchEdit = nullptr;
  qCwSearchResultGrid* Results = nullptr;
  QComboBox* ResultParts = nullptr;
  QDoubleSpinBox* Weight = nullptr;
  QComboBox* OtherPart = nullptr;
  QPushButton* ScissorsButton = nullptr;
  QPushButton* AcceptButton = nullptr;
  QPushButton* GizmoButton = nullptr;
  QSpinBox* BrushRadius = nullptr;
  QPushButton* FaceBrushButton = nullptr;
  QPushButton* PickLoopsButton = nullptr;
  QPushButton* AcceptJoinButton = nullptr;
  QPushButton* CancelJoinButton = nullptr;
  QCheckBox* Mirror = nullptr;
  QCheckBox* LaserBox = nullptr;
  QDoubleSpinBox* BlendDistance = nullptr;
  QDoubleSpinBox* BlendWeight = nullptr;
  QSpinBox* BlendIterations = nullptr;
  std::array<QDoubleSpinBox*, 4> ScissorWeights{ { nullptr, nullptr, nullptr, nullptr } };
  int LoopA = -1, LoopB = -1;
  QString LoopPartA, LoopPartB; ///< the parts the chosen loops belong to

  /// Kept: the window's members go before its child docks.
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkCallbackCommand> ViewObserver;
  vtkSmartPointer<vtkActor2D> Brush;         ///< the brush circle under the mouse
  vtkSmartPointer<vtkActor2D> StrokeLine;    ///< the stroke being drawn
  vtkSmartPointer<vtkActor> CutLine;         ///< the proposed cut on the mesh
  vtkSmartPointer<vtkActor> LaserLine;       ///< the laser cuts on the mesh
  vtkSmartPointer<vtkActor> FaceActor;       ///< the brushed faces
  vtkSmartPointer<vtkActor> JoinActor;       ///< the join preview
  vtkSmartPointer<vtkActor> LoopActor;       ///< the open loops of A and B (Choose loops)
  vtkSmartPointer<vtkActor> ChosenLoopActor; ///< the chosen ones
  vtkSmartPointer<vtkBoxWidget2> Gizmo;
  vtkSmartPointer<vtkCallbackCommand> GizmoObserver;
  int GizmoPart = -1;
  QString SelectedName; ///< the part selected before a model edit rebuilt the tree
  unsigned int PartsBefore = 0;
  bool Drawing = false;
  std::vector<std::array<double, 2>> Points; ///< stroke, VTK display pixels (lower-left)
  std::array<double, 2> Mouse{ { -1000, -1000 } };
  cw::Stroke Stroke;
};

#endif
