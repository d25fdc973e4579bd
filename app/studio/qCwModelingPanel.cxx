#include "qCwModelingPanel.h"

#include "cwModel.h"
#include "cwModelReader.h"
#include "cwStudioOverlays.h"
#include "qCwStudioController.h"
#include "qCwStudioWindow.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAppendPolyData.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <algorithm>
#include <cmath>

namespace
{

constexpr int PartIndexRole = qCwPartTreeWidget::PartIndexRole;

/// Several polylines as one polydata (each closed when asked).
vtkSmartPointer<vtkPolyData> Polylines(
  const std::vector<std::vector<std::array<double, 3>>>& lines, bool closed)
{
  vtkNew<vtkAppendPolyData> append;
  for (const auto& l : lines)
  {
    append->AddInputData(cw::OverlayPolyline(l, closed));
  }
  if (lines.empty())
  {
    return cw::OverlayPolyline({}, closed);
  }
  append->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->ShallowCopy(append->GetOutput());
  return pd;
}

/// A line overlay on the meshes (no lighting, never picked).
vtkSmartPointer<vtkActor> LineActor(double r, double g, double b, double width)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(cw::OverlayPolyline({}, true));
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  return actor;
}

/// A surface overlay drawn over the part it lies on (polygon offset towards the eye).
vtkSmartPointer<vtkActor> SurfaceActor(double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->PickableOff();
  return actor;
}

/// The flagged triangles of a part, fanned as cw::SurfaceFromModel counts them.
void AppendFlaggedTriangles(
  vtkPolyData* mesh, const std::vector<std::uint8_t>& flags, vtkPoints* points, vtkCellArray* polys)
{
  vtkCellArray* cells = mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  std::size_t t = 0;
  for (cells->InitTraversal(); cells->GetNextCell(npts, pts);)
  {
    for (vtkIdType k = 1; k + 1 < npts; ++k, ++t)
    {
      if (t < flags.size() && flags[t])
      {
        vtkIdType ids[3];
        for (int j = 0; j < 3; ++j)
        {
          double p[3];
          mesh->GetPoint(pts[j == 0 ? 0 : k + j - 1], p);
          ids[j] = points->InsertNextPoint(p);
        }
        polys->InsertNextCell(3, ids);
      }
    }
  }
}

} // namespace

qCwModelingPanel::qCwModelingPanel(qCwStudioWindow* window)
  : QDockWidget(tr("Modeling"), window)
  , Window(window)
{
  this->setObjectName("dockModeling");
  this->Modeling = new qCwModelingController(window->controller(), this);
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  this->buildSearch(layout);
  this->buildTools(layout);
  layout->addStretch(1);
  // In a scroll area: the panel's many controls must not widen the dock it shares with the
  // pipeline and targets (the 3D view lost most of its width to them).
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName("modelingScroll");
  scroll->setWidget(body);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  this->setWidget(scroll);

  qCwStudioController* c = window->controller();
  connect(
    this->Modeling, &qCwModelingController::errorOccurred, c, &qCwStudioController::errorOccurred);
  connect(
    this->Modeling, &qCwModelingController::statusMessage, c, &qCwStudioController::statusMessage);
  connect(this->Modeling, &qCwModelingController::resultsChanged, this,
    &qCwModelingPanel::refreshResults);
  connect(c, &qCwStudioController::modelChanged, this, &qCwModelingPanel::refreshPartChoices);
  connect(c, &qCwStudioController::partsChanged, this, &qCwModelingPanel::refreshPartChoices);
  connect(c, &qCwStudioController::partsChanged, this, &qCwModelingPanel::restoreSelection);
  connect(c, &qCwStudioController::modelChanged, this,
    [this]() { this->PartsBefore = this->Window->controller()->partCount(); });
  connect(window->partTree(), &QTreeWidget::currentItemChanged, this,
    [this]()
    {
      const int part = this->selectedPart();
      if (part >= 0)
      {
        this->SelectedName = this->Window->controller()->partName(part);
      }
    });
  // Connected after the window's own slot: the window clears the renderer, then the overlays
  // are added again.
  connect(c, &qCwStudioController::sceneChanged, this, &qCwModelingPanel::refreshOverlays);
  connect(this->Modeling, &qCwModelingController::scissorsChanged, this,
    &qCwModelingPanel::refreshOverlays);

  this->Brush = cw::MakeOverlay2D(0.1, 0.4, 1.0, 1.5);
  this->StrokeLine = cw::MakeOverlay2D(0.1, 0.4, 1.0, 3.0);
  vtkNew<vtkPolyDataMapper> cutMapper;
  cutMapper->SetInputData(cw::OverlayPolyline({}, true));
  this->CutLine = vtkSmartPointer<vtkActor>::New();
  this->CutLine->SetMapper(cutMapper);
  this->CutLine->GetProperty()->SetColor(0.9, 0.1, 0.1);
  this->CutLine->GetProperty()->SetLineWidth(4);
  this->CutLine->GetProperty()->LightingOff();
  this->CutLine->PickableOff();
  this->LaserLine = LineActor(0.9, 0.1, 0.6, 4);
  this->LoopActor = LineActor(0.45, 0.45, 0.45, 3);
  this->ChosenLoopActor = LineActor(0.1, 0.7, 0.2, 5);
  this->FaceActor = SurfaceActor(1.0, 0.55, 0.0);
  this->JoinActor = SurfaceActor(0.35, 0.8, 0.45);
  connect(this->Modeling, &qCwModelingController::joinPreviewChanged, this,
    [this]()
    {
      const bool on = this->Modeling->hasJoinPreview();
      this->AcceptJoinButton->setEnabled(on);
      this->CancelJoinButton->setEnabled(on);
      this->refreshOverlays();
    });
  connect(this->Modeling, &qCwModelingController::faceSelectionChanged, this,
    &qCwModelingPanel::refreshOverlays);

  this->ViewObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->ViewObserver->SetCallback(&qCwModelingPanel::OnViewEvent);
  this->ViewObserver->SetClientData(this);
  vtkRenderWindowInteractor* iren = window->renderWindow()->GetInteractor();
  this->Interactor = iren;
  // Above the window's click observer (1.0) and the camera style (0): while the scissors are
  // on, a drag paints instead of turning the camera.
  for (unsigned long e : { vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
         vtkCommand::MouseMoveEvent })
  {
    iren->AddObserver(e, this->ViewObserver, 2.0);
  }

  this->Gizmo = vtkSmartPointer<vtkBoxWidget2>::New();
  this->Gizmo->SetInteractor(iren);
  this->Gizmo->SetPriority(3.0);
  vtkNew<vtkBoxRepresentation> rep;
  rep->SetPlaceFactor(1.0);
  // VTK's white outline and handles vanish on the studio's white background.
  rep->GetOutlineProperty()->SetColor(0.15, 0.15, 0.15);
  rep->GetOutlineProperty()->SetLineWidth(1.5);
  rep->GetHandleProperty()->SetColor(0.1, 0.4, 1.0);
  rep->GetSelectedHandleProperty()->SetColor(1.0, 0.5, 0.0);
  this->Gizmo->SetRepresentation(rep);
  this->Gizmo->SetRotationEnabled(true);
  this->Gizmo->SetScalingEnabled(true);
  this->Gizmo->SetTranslationEnabled(true);
  this->GizmoObserver = vtkSmartPointer<vtkCallbackCommand>::New();
  this->GizmoObserver->SetClientData(this);
  this->GizmoObserver->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<qCwModelingPanel*>(self)->gizmoReleased(); });
  this->Gizmo->AddObserver(vtkCommand::EndInteractionEvent, this->GizmoObserver);
}

qCwModelingPanel::~qCwModelingPanel()
{
  this->Gizmo->EnabledOff();
  this->Interactor->RemoveObserver(this->ViewObserver);
}

void qCwModelingPanel::buildSearch(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Search"), this);
  auto* v = new QVBoxLayout(box);
  auto* open = new QPushButton(tr("Open shape database..."), box);
  open->setObjectName("openDatabase");
  connect(open, &QPushButton::clicked, this,
    [this]()
    {
      const QString dir = QFileDialog::getExistingDirectory(this, tr("Shape database"));
      if (!dir.isEmpty())
      {
        this->Modeling->openDatabase(dir);
      }
    });
  v->addWidget(open);
  auto* row = new QHBoxLayout();
  this->SearchEdit = new QLineEdit(box);
  this->SearchEdit->setObjectName("searchText");
  this->SearchEdit->setPlaceholderText(tr("Text query (keywords)"));
  auto* go = new QPushButton(tr("Search"), box);
  go->setObjectName("searchButton");
  auto run = [this]() { this->Modeling->searchText(this->SearchEdit->text()); };
  connect(go, &QPushButton::clicked, this, run);
  connect(this->SearchEdit, &QLineEdit::returnPressed, this, run);
  row->addWidget(this->SearchEdit, 1);
  row->addWidget(go);
  v->addLayout(row);

  auto* similar = new QHBoxLayout();
  auto* like = new QPushButton(tr("Models with parts like the selected"), box);
  like->setObjectName("similarParts");
  this->Weight = new QDoubleSpinBox(box);
  this->Weight->setObjectName("searchWeight");
  this->Weight->setRange(1.0, 1000.0);
  this->Weight->setValue(10.0);
  this->Weight->setToolTip(tr("Weight of the selected parts' and painted faces (section 7.2)"));
  like->setToolTip(tr("The whole model as the query, the parts selected in the Parts tree "
                      "(Ctrl-click there or in the view) and the painted faces weighted"));
  connect(like, &QPushButton::clicked, this,
    [this]()
    { this->Modeling->searchSimilarToSelection(this->selectedParts(), this->Weight->value()); });
  similar->addWidget(like, 1);
  similar->addWidget(new QLabel(tr("weight"), box));
  similar->addWidget(this->Weight);
  v->addLayout(similar);

  auto* facesRow = new QHBoxLayout();
  this->FaceBrushButton = new QPushButton(tr("Select faces"), box);
  this->FaceBrushButton->setObjectName("selectFaces");
  this->FaceBrushButton->setCheckable(true);
  this->FaceBrushButton->setToolTip(
    tr("Paint over the faces the query should weight (the brush's radius); Shift-paint clears"));
  auto* clearFaces = new QPushButton(tr("Clear faces"), box);
  clearFaces->setObjectName("clearFaces");
  connect(
    clearFaces, &QPushButton::clicked, this->Modeling, &qCwModelingController::clearFaceSelection);
  facesRow->addWidget(this->FaceBrushButton);
  facesRow->addWidget(clearFaces);
  v->addLayout(facesRow);

  this->Results = new qCwSearchResultGrid(box);
  v->addWidget(this->Results, 1);
  connect(this->Results, &qCwSearchResultGrid::resultActivated, this,
    [this](int rank) { this->Modeling->openResult(std::size_t(rank)); });
  connect(this->Results, &qCwSearchResultGrid::currentResultChanged, this,
    [this](int rank)
    {
      this->ResultParts->clear();
      if (rank < 0)
      {
        return;
      }
      try
      {
        auto model =
          cw::ReadModel(this->Modeling->resultModelPath(std::size_t(rank)).toStdString());
        for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
        {
          this->ResultParts->addItem(QString::fromStdString(cw::GetPartName(model, i)));
        }
      }
      catch (const std::exception&)
      {
        // Listed as failed by the index or gone since: Open says why.
      }
    });

  auto* actions = new QHBoxLayout();
  auto* openResult = new QPushButton(tr("Open"), box);
  openResult->setObjectName("openResult");
  connect(openResult, &QPushButton::clicked, this,
    [this]()
    {
      if (this->Results->currentResult() >= 0)
      {
        this->Modeling->openResult(std::size_t(this->Results->currentResult()));
      }
    });
  this->ResultParts = new QComboBox(box);
  this->ResultParts->setObjectName("resultParts");
  auto* copy = new QPushButton(tr("Copy part"), box);
  copy->setObjectName("copyResultPart");
  connect(copy, &QPushButton::clicked, this,
    [this]()
    {
      if (this->Results->currentResult() >= 0)
      {
        this->Modeling->copyPartFromFile(
          this->Modeling->resultModelPath(std::size_t(this->Results->currentResult())),
          this->ResultParts->currentText());
      }
    });
  actions->addWidget(openResult);
  actions->addWidget(this->ResultParts, 1);
  actions->addWidget(copy);
  v->addLayout(actions);
  layout->addWidget(box, 1);
}

void qCwModelingPanel::buildTools(QVBoxLayout* layout)
{
  auto* box = new QGroupBox(tr("Model"), this);
  auto* grid = new QVBoxLayout(box);
  auto button = [box](const char* name, const QString& text)
  {
    auto* b = new QPushButton(text, box);
    b->setObjectName(name);
    return b;
  };
  qCwModelingController* m = this->Modeling;
  auto* row1 = new QHBoxLayout();
  QPushButton* copy = button("copyPart", tr("Copy"));
  QPushButton* paste = button("pastePart", tr("Paste"));
  QPushButton* insert = button("insertBox", tr("Insert box"));
  QPushButton* remove = button("removePart", tr("Remove"));
  connect(copy, &QPushButton::clicked, this, [this, m]() { m->copyPart(this->selectedPart()); });
  connect(paste, &QPushButton::clicked, this, [m]() { m->pastePart(); });
  connect(insert, &QPushButton::clicked, this,
    [this, m]()
    {
      vtkPartitionedDataSetCollection* model = m->studio()->sourceModel();
      if (!model)
      {
        m->pastePart(); // reports "open a model first"
        return;
      }
      // A box a quarter of the selected part's (or the model's) extent, at its centre.
      double b[6];
      const int part = this->selectedPart();
      if (part >= 0)
      {
        cw::GetPartMesh(model, part)->GetBounds(b);
      }
      else
      {
        model->GetBounds(b);
      }
      m->insertBox({ { (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2 } },
        { { std::max(1e-6, (b[1] - b[0]) / 2), std::max(1e-6, (b[3] - b[2]) / 2),
          std::max(1e-6, (b[5] - b[4]) / 2) } });
    });
  connect(
    remove, &QPushButton::clicked, this, [this, m]() { m->removePart(this->selectedPart()); });
  row1->addWidget(copy);
  row1->addWidget(paste);
  row1->addWidget(insert);
  row1->addWidget(remove);
  grid->addLayout(row1);

  auto* row2 = new QHBoxLayout();
  this->OtherPart = new QComboBox(box);
  this->OtherPart->setObjectName("otherPart");
  this->OtherPart->setToolTip(
    tr("The part (or box) to align the selected part to, or join it with"));
  QPushButton* align = button("alignPart", tr("Align to"));
  QPushButton* join = button("joinParts", tr("Join with"));
  connect(align, &QPushButton::clicked, this,
    [this, m]() { m->startAlign(this->selectedPart(), this->OtherPart->currentIndex()); });
  // Cancel: enabled while the worker aligns; the aligner stops at its next poll and no
  // result is applied.
  QPushButton* cancelAlign = button("cancelAlign", tr("Cancel align"));
  cancelAlign->setToolTip(tr("Stop the alignment; the part stays where it is"));
  cancelAlign->setEnabled(false);
  connect(cancelAlign, &QPushButton::clicked, m, &qCwModelingController::cancelAlign);
  connect(m, &qCwModelingController::alignmentCancelling, cancelAlign,
    [cancelAlign]() { cancelAlign->setEnabled(false); });
  connect(m, &qCwModelingController::alignmentFinished, align,
    [align, cancelAlign]()
    {
      align->setEnabled(true);
      cancelAlign->setEnabled(false);
    });
  connect(align, &QPushButton::clicked, align,
    [align, cancelAlign, m]()
    {
      align->setEnabled(!m->isAligning());
      cancelAlign->setEnabled(m->isAligning());
    });
  // Next alignment (issue 23): a symmetric target has several equally good placements; each
  // click moves the part to the next distinct one (the first click computes them on the worker).
  QPushButton* next = button("nextAlignment", tr("Next"));
  next->setToolTip(tr("Move the aligned part to the next best distinct placement on the same "
                      "target (a symmetric target has several)"));
  next->setEnabled(false);
  connect(next, &QPushButton::clicked, m,
    [align, cancelAlign, next, m]()
    {
      if (m->startNextAlignment())
      {
        const bool running = m->isAligning();
        align->setEnabled(!running);
        next->setEnabled(!running && m->canNextAlignment());
        cancelAlign->setEnabled(running);
      }
    });
  auto updateNext = [next, m]() { next->setEnabled(m->canNextAlignment()); };
  connect(m, &qCwModelingController::alignmentFinished, next, updateNext);
  connect(this->Window->controller(), &qCwStudioController::modelChanged, next, updateNext);
  connect(this->Window->controller(), &qCwStudioController::partsChanged, next, updateNext);
  connect(align, &QPushButton::clicked, next, [next]() { next->setEnabled(false); });
  this->Mirror = new QCheckBox(tr("mirror"), box);
  this->Mirror->setObjectName("allowMirror");
  this->Mirror->setChecked(m->allowMirror());
  this->Mirror->setToolTip(tr("Also try the mirrored part (section 6.1)"));
  connect(this->Mirror, &QCheckBox::toggled, m, &qCwModelingController::setAllowMirror);
  row2->addWidget(align);
  row2->addWidget(next);
  row2->addWidget(this->Mirror);
  row2->addWidget(cancelAlign);
  row2->addWidget(this->OtherPart, 1);
  grid->addLayout(row2);

  // Join (section 6.2): blending, the loops chosen by click, a preview until Accept.
  auto* joinRow = new QHBoxLayout();
  join->setToolTip(tr("Preview the join of the selected part with the other part"));
  connect(join, &QPushButton::clicked, this,
    [this, m]()
    {
      m->previewJoin(unsigned(this->selectedPart()), unsigned(this->OtherPart->currentIndex()),
        this->joinParameters());
    });
  this->BlendDistance = new QDoubleSpinBox(box);
  this->BlendDistance->setObjectName("blendDistance");
  this->BlendDistance->setRange(0.0, 1e6);
  this->BlendDistance->setDecimals(3);
  this->BlendDistance->setSingleStep(0.05);
  this->BlendDistance->setToolTip(
    tr("Vertices within this distance of the seam are blended (model units; 0: none)"));
  this->BlendWeight = new QDoubleSpinBox(box);
  this->BlendWeight->setObjectName("blendWeight");
  this->BlendWeight->setRange(0.0, 1.0);
  this->BlendWeight->setSingleStep(0.1);
  this->BlendWeight->setValue(0.5);
  this->BlendWeight->setToolTip(tr("Weight of the neighbours' average per blending step"));
  this->BlendIterations = new QSpinBox(box);
  this->BlendIterations->setObjectName("blendIterations");
  this->BlendIterations->setRange(0, 1000);
  this->BlendIterations->setValue(10);
  this->BlendIterations->setToolTip(tr("Blending steps"));
  joinRow->addWidget(join);
  joinRow->addWidget(new QLabel(tr("blend"), box));
  joinRow->addWidget(this->BlendDistance);
  joinRow->addWidget(new QLabel(tr("w"), box));
  joinRow->addWidget(this->BlendWeight);
  joinRow->addWidget(this->BlendIterations);
  grid->addLayout(joinRow);
  auto* joinRow2 = new QHBoxLayout();
  this->PickLoopsButton = button("pickLoops", tr("Choose loops"));
  this->PickLoopsButton->setCheckable(true);
  this->PickLoopsButton->setToolTip(
    tr("Click near an open boundary of the selected or the other part to join along it"));
  connect(
    this->PickLoopsButton, &QPushButton::toggled, this, [this]() { this->refreshOverlays(); });
  this->AcceptJoinButton = button("acceptJoin", tr("Accept join"));
  this->CancelJoinButton = button("cancelJoin", tr("Cancel join"));
  this->AcceptJoinButton->setEnabled(false);
  this->CancelJoinButton->setEnabled(false);
  connect(this->AcceptJoinButton, &QPushButton::clicked, m, &qCwModelingController::acceptJoin);
  connect(this->CancelJoinButton, &QPushButton::clicked, m, &qCwModelingController::cancelJoin);
  joinRow2->addWidget(this->PickLoopsButton);
  joinRow2->addWidget(this->AcceptJoinButton);
  joinRow2->addWidget(this->CancelJoinButton);
  grid->addLayout(joinRow2);
  // The chosen loops apply while the same parts are A and B (joinParameters() checks the
  // names); an edit of the model numbers its loops anew.
  auto redrawLoops = [this]()
  {
    if (this->PickLoopsButton->isChecked())
    {
      this->refreshOverlays();
    }
  };
  connect(this->Window->partTree(), &QTreeWidget::currentItemChanged, this, redrawLoops);
  connect(this->OtherPart, qOverload<int>(&QComboBox::currentIndexChanged), this, redrawLoops);
  connect(this->Window->controller(), &qCwStudioController::partsChanged, this,
    [this]()
    {
      this->LoopA = this->LoopB = -1;
      this->LoopPartA.clear();
      this->LoopPartB.clear();
    });

  auto* row3 = new QHBoxLayout();
  this->GizmoButton = button("gizmo", tr("Transform"));
  this->GizmoButton->setCheckable(true);
  this->GizmoButton->setToolTip(tr("Move, rotate, scale the selected part; applied on release"));
  connect(this->GizmoButton, &QPushButton::toggled, this,
    [this](bool on)
    {
      if (on)
      {
        this->placeGizmo();
      }
      else
      {
        this->Gizmo->Off();
        this->GizmoPart = -1;
        this->Window->renderWindow()->Render();
      }
    });
  connect(this->Window->partTree(), &QTreeWidget::currentItemChanged, this,
    [this]()
    {
      if (this->GizmoButton->isChecked())
      {
        this->placeGizmo();
      }
    });
  QPushButton* save = button("saveGlb", tr("Save .glb..."));
  connect(save, &QPushButton::clicked, this,
    [this, m]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Save model"), QString(), tr("glTF binary (*.glb)"));
      if (!path.isEmpty())
      {
        m->saveGlb(path);
      }
    });
  row3->addWidget(this->GizmoButton);
  row3->addWidget(save);
  grid->addLayout(row3);

  auto* row4 = new QHBoxLayout();
  this->ScissorsButton = button("scissors", tr("Scissors"));
  this->ScissorsButton->setCheckable(true);
  this->ScissorsButton->setToolTip(
    tr("Paint a stroke across the part where it should be cut; paint again to over-draw"));
  this->BrushRadius = new QSpinBox(box);
  this->BrushRadius->setObjectName("brushRadius");
  this->BrushRadius->setRange(2, 200);
  this->BrushRadius->setValue(15);
  this->BrushRadius->setSuffix(tr(" px"));
  this->AcceptButton = button("acceptCut", tr("Accept"));
  QPushButton* cancel = button("cancelCut", tr("Cancel"));
  connect(this->ScissorsButton, &QPushButton::toggled, this,
    [this, m](bool on)
    {
      if (!on)
      {
        m->cancelCut();
      }
      this->refreshOverlays();
    });
  connect(this->AcceptButton, &QPushButton::clicked, this, [m]() { m->acceptCut(); });
  connect(cancel, &QPushButton::clicked, this, [m]() { m->cancelCut(); });
  row4->addWidget(this->ScissorsButton);
  row4->addWidget(new QLabel(tr("brush"), box));
  row4->addWidget(this->BrushRadius);
  row4->addWidget(this->AcceptButton);
  row4->addWidget(cancel);
  grid->addLayout(row4);

  // Laser mode (Fig. 3) and the cost weights of section 4.1 (exponents of c_ang, c_dist,
  // c_vis, c_dot), applied from the next first stroke.
  auto* row5 = new QHBoxLayout();
  this->LaserBox = new QCheckBox(tr("laser"), box);
  this->LaserBox->setObjectName("laserMode");
  this->LaserBox->setToolTip(tr("A stroke cuts through everything under it (Fig. 3)"));
  connect(this->LaserBox, &QCheckBox::toggled, m, &qCwModelingController::setLaserMode);
  row5->addWidget(this->LaserBox);
  const char* names[4] = { "scissorAlpha", "scissorBeta", "scissorGamma", "scissorDelta" };
  const QString labels[4] = { tr("ang"), tr("dist"), tr("vis"), tr("dot") };
  const QString tips[4] = { tr("alpha: exponent of the dihedral-angle cost c_ang"),
    tr("beta: exponent of the distance-to-centreline cost c_dist"),
    tr("gamma: exponent of the visibility cost c_vis"),
    tr("delta: exponent of the facing cost c_dot") };
  const cw::ScissorParameters defaults = m->scissorParameters();
  const double values[4] = { defaults.Alpha, defaults.Beta, defaults.Gamma, defaults.Delta };
  for (int k = 0; k < 4; ++k)
  {
    auto* w = new QDoubleSpinBox(box);
    w->setObjectName(names[k]);
    w->setRange(0.0, 10.0);
    w->setSingleStep(0.25);
    w->setValue(values[k]);
    w->setToolTip(tips[k]);
    connect(w, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
      [this]() { this->readScissorWeights(); });
    this->ScissorWeights[std::size_t(k)] = w;
    row5->addWidget(new QLabel(labels[k], box));
    row5->addWidget(w);
  }
  grid->addLayout(row5);
  layout->addWidget(box);

  // One view tool at a time: scissors, face brush, loop picking.
  const std::array<QPushButton*, 3> tools{ { this->ScissorsButton, this->FaceBrushButton,
    this->PickLoopsButton } };
  for (QPushButton* t : tools)
  {
    connect(t, &QPushButton::toggled, this,
      [tools, t](bool on)
      {
        for (QPushButton* o : tools)
        {
          if (on && o != t && o->isChecked())
          {
            o->setChecked(false);
          }
        }
      });
  }
  connect(
    this->FaceBrushButton, &QPushButton::toggled, this, [this]() { this->refreshOverlays(); });
}

void qCwModelingPanel::readScissorWeights()
{
  cw::ScissorParameters p = this->Modeling->scissorParameters();
  p.Alpha = this->ScissorWeights[0]->value();
  p.Beta = this->ScissorWeights[1]->value();
  p.Gamma = this->ScissorWeights[2]->value();
  p.Delta = this->ScissorWeights[3]->value();
  this->Modeling->setScissorParameters(p);
}

cw::JoinParameters qCwModelingPanel::joinParameters() const
{
  cw::JoinParameters p;
  p.SmoothingDistance = this->BlendDistance->value();
  p.SmoothingWeight = this->BlendWeight->value();
  p.SmoothingIterations = this->BlendIterations->value();
  const int a = this->selectedPart();
  qCwStudioController* c = this->Window->controller();
  p.LoopA = a >= 0 && c->partName(unsigned(a)) == this->LoopPartA ? this->LoopA : -1;
  p.LoopB = this->OtherPart->currentText() == this->LoopPartB ? this->LoopB : -1;
  return p;
}

std::vector<unsigned int> qCwModelingPanel::selectedParts() const
{
  std::vector<unsigned int> parts;
  for (QTreeWidgetItem* item : this->Window->partTree()->selectedItems())
  {
    if (item->data(0, PartIndexRole).isValid())
    {
      parts.push_back(item->data(0, PartIndexRole).toUInt());
    }
  }
  if (parts.empty() && this->selectedPart() >= 0)
  {
    parts.push_back(unsigned(this->selectedPart()));
  }
  std::sort(parts.begin(), parts.end());
  parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
  return parts;
}

void qCwModelingPanel::pickLoop(const std::array<double, 2>& display)
{
  qCwStudioController* c = this->Window->controller();
  const int a = this->selectedPart();
  const int b = this->OtherPart->currentIndex();
  const int* size = this->Window->renderWindow()->GetSize();
  const double x = display[0], y = double(size[1] - 1) - display[1];
  const double maxPixels = 15.0;
  double da = 1e300, db = 1e300;
  const cw::CameraParameters cam = this->viewCamera();
  const int la = a >= 0
    ? this->Modeling->nearestLoop(unsigned(a), cam, size[0], size[1], x, y, maxPixels, &da)
    : -1;
  const int lb = b >= 0 && b != a
    ? this->Modeling->nearestLoop(unsigned(b), cam, size[0], size[1], x, y, maxPixels, &db)
    : -1;
  if (la < 0 && lb < 0)
  {
    emit this->Modeling->statusMessage(
      tr("No open boundary of %1 or %2 within %3 px of the click")
        .arg(a >= 0 ? c->partName(unsigned(a)) : tr("(no part)"), this->OtherPart->currentText())
        .arg(maxPixels));
    return;
  }
  if (la >= 0 && (lb < 0 || da <= db))
  {
    this->LoopA = la;
    this->LoopPartA = c->partName(unsigned(a));
  }
  else
  {
    this->LoopB = lb;
    this->LoopPartB = this->OtherPart->currentText();
  }
  emit this->Modeling->statusMessage(
    tr("Join along loop %1 of %2 and loop %3 of %4")
      .arg(this->LoopA < 0 ? tr("(closest)") : QString::number(this->LoopA))
      .arg(a >= 0 ? c->partName(unsigned(a)) : QString())
      .arg(this->LoopB < 0 ? tr("(closest)") : QString::number(this->LoopB))
      .arg(this->OtherPart->currentText()));
  if (this->Modeling->hasJoinPreview())
  {
    this->Modeling->previewJoin(unsigned(a), unsigned(b), this->joinParameters());
  }
  this->refreshOverlays();
}

int qCwModelingPanel::selectedPart() const
{
  QTreeWidgetItem* item = this->Window->partTree()->currentItem();
  if (!item || !item->data(0, PartIndexRole).isValid())
  {
    return -1;
  }
  return int(item->data(0, PartIndexRole).toUInt());
}

cw::CameraParameters qCwModelingPanel::viewCamera() const
{
  vtkCamera* cam = this->Window->renderer()->GetActiveCamera();
  cw::CameraParameters p;
  cam->GetPosition(p.Position.data());
  cam->GetFocalPoint(p.FocalPoint.data());
  cam->GetViewUp(p.ViewUp.data());
  p.ViewAngle = cam->GetViewAngle();
  return p;
}

void qCwModelingPanel::refreshResults()
{
  std::vector<qCwSearchResultGrid::Result> rows;
  const auto& results = this->Modeling->results();
  for (std::size_t r = 0; r < results.size(); ++r)
  {
    rows.push_back({ this->Modeling->resultModelPath(r), this->Modeling->resultThumbnail(r),
      results[r].Distance });
  }
  this->Results->setResults(rows);
}

void qCwModelingPanel::refreshPartChoices()
{
  const int keep = this->OtherPart->currentIndex();
  this->OtherPart->clear();
  qCwStudioController* c = this->Window->controller();
  for (unsigned int i = 0; i < c->partCount(); ++i)
  {
    this->OtherPart->addItem(c->partName(i));
  }
  if (keep >= 0 && keep < this->OtherPart->count())
  {
    this->OtherPart->setCurrentIndex(keep);
  }
}

void qCwModelingPanel::restoreSelection()
{
  qCwStudioController* c = this->Window->controller();
  const unsigned int n = c->partCount();
  int part = -1;
  if (n > this->PartsBefore && n > 0)
  {
    part = int(n) - 1; // pasted, inserted or cut: the new part, ready to align or move
  }
  else if (!this->SelectedName.isEmpty())
  {
    part = cw::FindPart(c->sourceModel(), this->SelectedName.toStdString());
  }
  this->PartsBefore = n;
  if (QTreeWidgetItem* item = part >= 0 ? this->Window->partItem(unsigned(part)) : nullptr)
  {
    this->Window->partTree()->setCurrentItem(item);
  }
}

void qCwModelingPanel::refreshOverlays()
{
  vtkRenderer* ren = this->Window->renderer();
  const bool on = this->ScissorsButton->isChecked();
  // Drawn again only when an overlay comes or goes: after a scene rebuild (every drag frame
  // comes through here) with none shown, the window's frame is the picture already.
  bool changed = false;
  for (vtkProp* p : { static_cast<vtkProp*>(this->Brush), static_cast<vtkProp*>(this->StrokeLine),
         static_cast<vtkProp*>(this->CutLine), static_cast<vtkProp*>(this->LaserLine),
         static_cast<vtkProp*>(this->FaceActor), static_cast<vtkProp*>(this->JoinActor),
         static_cast<vtkProp*>(this->LoopActor), static_cast<vtkProp*>(this->ChosenLoopActor) })
  {
    if (ren->HasViewProp(p))
    {
      ren->RemoveViewProp(p);
      changed = true;
    }
  }
  qCwStudioController* c = this->Window->controller();
  vtkPartitionedDataSetCollection* model = c->sourceModel();
  if (on || this->FaceBrushButton->isChecked())
  {
    ren->AddViewProp(this->Brush);
    ren->AddViewProp(this->StrokeLine);
    changed = true;
  }
  // The proposed cut, lifted a little towards the eye so the mesh does not hide it.
  std::vector<std::array<double, 3>> cut = this->Modeling->proposedCut();
  if (!cut.empty())
  {
    double eye[3];
    ren->GetActiveCamera()->GetPosition(eye);
    double b[6];
    cw::GetPartMesh(this->Window->controller()->sourceModel(), this->Modeling->scissorPart())
      ->GetBounds(b);
    const double lift = 2e-3 *
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
    for (auto& p : cut)
    {
      double d[3] = { eye[0] - p[0], eye[1] - p[1], eye[2] - p[2] };
      const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int k = 0; k < 3 && n > 0; ++k)
      {
        p[k] += lift * d[k] / n;
      }
    }
    static_cast<vtkPolyDataMapper*>(this->CutLine->GetMapper())
      ->SetInputData(cw::OverlayPolyline(cut, true));
    ren->AddViewProp(this->CutLine);
    changed = true;
  }
  if (!this->Modeling->proposedLaser().empty())
  {
    static_cast<vtkPolyDataMapper*>(this->LaserLine->GetMapper())
      ->SetInputData(Polylines(this->Modeling->proposedLaser(), false));
    ren->AddViewProp(this->LaserLine);
    changed = true;
  }
  // Brushed faces (orange), over their parts.
  if (model && this->Modeling->selectedFaceCount() > 0)
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> polys;
    for (unsigned int i = 0; i < c->partCount(); ++i)
    {
      const std::vector<std::uint8_t> flags = this->Modeling->selectedFaces(i);
      if (!flags.empty() && c->isPartVisible(i))
      {
        AppendFlaggedTriangles(cw::GetPartMesh(model, i), flags, points, polys);
      }
    }
    vtkNew<vtkPolyData> faces;
    faces->SetPoints(points);
    faces->SetPolys(polys);
    static_cast<vtkPolyDataMapper*>(this->FaceActor->GetMapper())->SetInputData(faces);
    ren->AddViewProp(this->FaceActor);
    changed = true;
  }
  // The join preview (green) until Accept or Cancel.
  if (vtkPolyData* preview = this->Modeling->joinPreview())
  {
    static_cast<vtkPolyDataMapper*>(this->JoinActor->GetMapper())->SetInputData(preview);
    ren->AddViewProp(this->JoinActor);
    changed = true;
  }
  // Choose loops: the open loops of A and B (grey), the chosen ones (green).
  if (this->PickLoopsButton->isChecked() && model)
  {
    const cw::JoinParameters jp = this->joinParameters();
    std::vector<std::vector<std::array<double, 3>>> all, chosen;
    const int parts[2] = { this->selectedPart(), this->OtherPart->currentIndex() };
    for (int k = 0; k < 2; ++k)
    {
      if (parts[k] < 0 || (k == 1 && parts[1] == parts[0]))
      {
        continue;
      }
      const auto loops = this->Modeling->boundaryLoops(unsigned(parts[k]));
      const int pick = k == 0 ? jp.LoopA : jp.LoopB;
      for (std::size_t l = 0; l < loops.size(); ++l)
      {
        (int(l) == pick ? chosen : all).push_back(loops[l]);
      }
    }
    static_cast<vtkPolyDataMapper*>(this->LoopActor->GetMapper())
      ->SetInputData(Polylines(all, true));
    static_cast<vtkPolyDataMapper*>(this->ChosenLoopActor->GetMapper())
      ->SetInputData(Polylines(chosen, true));
    ren->AddViewProp(this->LoopActor);
    ren->AddViewProp(this->ChosenLoopActor);
    changed = true;
  }
  if (this->GizmoButton->isChecked())
  {
    this->placeGizmo();
    changed = true;
  }
  if (changed)
  {
    this->Window->renderWindow()->Render();
  }
}

void qCwModelingPanel::placeGizmo()
{
  const int part = this->selectedPart();
  vtkPartitionedDataSetCollection* model = this->Window->controller()->sourceModel();
  this->Gizmo->Off();
  this->GizmoPart = -1;
  if (part < 0 || !model)
  {
    return;
  }
  double b[6];
  cw::GetPartMesh(model, part)->GetBounds(b);
  this->Gizmo->GetRepresentation()->PlaceWidget(b);
  this->GizmoPart = part;
  this->Gizmo->On();
}

void qCwModelingPanel::gizmoReleased()
{
  if (this->GizmoPart < 0)
  {
    return;
  }
  vtkNew<vtkTransform> t;
  static_cast<vtkBoxRepresentation*>(this->Gizmo->GetRepresentation())->GetTransform(t);
  vtkMatrix4x4* mat = t->GetMatrix();
  std::array<double, 16> m;
  bool identity = true;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      m[4 * r + c] = mat->GetElement(r, c);
      identity = identity && std::abs(m[4 * r + c] - (r == c ? 1.0 : 0.0)) < 1e-12;
    }
  }
  if (!identity)
  {
    // Re-placed on the moved part by the sceneChanged the edit emits.
    this->Modeling->transformPart(unsigned(this->GizmoPart), m);
  }
}

void qCwModelingPanel::OnViewEvent(vtkObject*, unsigned long event, void* self, void*)
{
  static_cast<qCwModelingPanel*>(self)->viewEvent(event);
}

void qCwModelingPanel::viewEvent(unsigned long event)
{
  const bool faces = this->FaceBrushButton->isChecked();
  if (!this->ScissorsButton->isChecked() && !faces && !this->PickLoopsButton->isChecked())
  {
    return;
  }
  vtkRenderWindowInteractor* iren = this->Window->renderWindow()->GetInteractor();
  const int* pos = iren->GetEventPosition();
  this->Mouse = { { double(pos[0]), double(pos[1]) } };
  if (this->PickLoopsButton->isChecked())
  {
    // A click picks a loop; the camera does not move meanwhile (drags do nothing).
    if (event == vtkCommand::LeftButtonReleaseEvent)
    {
      this->pickLoop(this->Mouse);
    }
    if (event != vtkCommand::MouseMoveEvent)
    {
      this->ViewObserver->SetAbortFlag(1);
    }
    return;
  }
  if (event == vtkCommand::LeftButtonPressEvent)
  {
    this->Drawing = true;
    this->Points = { this->Mouse };
  }
  else if (event == vtkCommand::MouseMoveEvent && this->Drawing)
  {
    const auto& last = this->Points.back();
    if (std::hypot(this->Mouse[0] - last[0], this->Mouse[1] - last[1]) >= 1.0)
    {
      this->Points.push_back(this->Mouse);
    }
  }
  // The brush: a circle of the stroke's radius r under the mouse (the cut's uncertainty).
  const double r = this->BrushRadius->value();
  cw::SetOverlay2DLine(this->Brush, cw::ScreenCircle(this->Mouse, r), true);
  cw::SetOverlay2DLine(this->StrokeLine, this->Points);

  if (event == vtkCommand::LeftButtonReleaseEvent && this->Drawing)
  {
    this->Drawing = false;
    const int* size = this->Window->renderWindow()->GetSize();
    cw::Stroke s;
    s.Camera = this->viewCamera();
    s.Width = size[0];
    s.Height = size[1];
    s.Radius = r;
    for (const auto& p : this->Points)
    {
      s.Points.push_back({ { p[0], double(size[1] - 1) - p[1] } }); // top-left origin, y down
    }
    this->Stroke = s;
    if (faces)
    {
      this->Points.clear();
      cw::SetOverlay2DLine(this->StrokeLine, {});
      this->Modeling->brushFaces(s, iren->GetShiftKey() != 0); // redraws through its signal
      this->ViewObserver->SetAbortFlag(1);
      this->Window->renderWindow()->Render();
      return;
    }
    int part = this->selectedPart();
    if (part < 0 && this->Window->controller()->partCount() == 1)
    {
      part = 0;
    }
    if (part < 0)
    {
      const auto& mid = this->Points[this->Points.size() / 2];
      part = this->Window->pickAt(int(mid[0]), int(mid[1]));
    }
    this->Points.clear();
    if (part >= 0)
    {
      this->Modeling->scissorStroke(unsigned(part), s);
    }
    else
    {
      emit this->Modeling->errorOccurred(
        tr("Scissors"), tr("Select the part to cut, or start the stroke over it."));
    }
    cw::SetOverlay2DLine(this->StrokeLine, {});
  }
  this->ViewObserver->SetAbortFlag(1);
  this->Window->renderWindow()->Render();
}
