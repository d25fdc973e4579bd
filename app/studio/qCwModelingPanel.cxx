#include "qCwModelingPanel.h"

#include "cwModel.h"
#include "cwModelReader.h"
#include "cwStudioOverlays.h"
#include "qCwStudioController.h"
#include "qCwStudioWindow.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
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

#include <cmath>

namespace
{

const int PartIndexRole = Qt::UserRole + 1; // as qCwStudioWindow's part tree
const int ResultRole = Qt::UserRole + 7;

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
  this->setWidget(body);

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
  auto* like = new QPushButton(tr("Models with a part like the selected"), box);
  like->setObjectName("similarParts");
  this->Weight = new QDoubleSpinBox(box);
  this->Weight->setObjectName("searchWeight");
  this->Weight->setRange(1.0, 1000.0);
  this->Weight->setValue(10.0);
  this->Weight->setToolTip(tr("Weight of the selected part's faces (section 7.2)"));
  connect(like, &QPushButton::clicked, this,
    [this]() {
      this->Modeling->searchSimilarToPart(unsigned(this->selectedPart()), this->Weight->value());
    });
  similar->addWidget(like, 1);
  similar->addWidget(new QLabel(tr("weight"), box));
  similar->addWidget(this->Weight);
  v->addLayout(similar);

  this->Results = new QListWidget(box);
  this->Results->setObjectName("searchResults");
  this->Results->setViewMode(QListView::IconMode);
  this->Results->setIconSize(QSize(120, 90));
  this->Results->setGridSize(QSize(132, 116));
  this->Results->setResizeMode(QListView::Adjust);
  this->Results->setMovement(QListView::Static);
  this->Results->setMinimumHeight(260);
  v->addWidget(this->Results, 1);
  connect(this->Results, &QListWidget::itemDoubleClicked, this,
    [this](QListWidgetItem* item)
    { this->Modeling->openResult(std::size_t(item->data(ResultRole).toInt())); });
  connect(this->Results, &QListWidget::currentItemChanged, this,
    [this](QListWidgetItem* item)
    {
      this->ResultParts->clear();
      if (!item)
      {
        return;
      }
      try
      {
        auto model =
          cw::ReadModel(this->Modeling->resultModelPath(std::size_t(item->data(ResultRole).toInt()))
                          .toStdString());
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
      if (QListWidgetItem* item = this->Results->currentItem())
      {
        this->Modeling->openResult(std::size_t(item->data(ResultRole).toInt()));
      }
    });
  this->ResultParts = new QComboBox(box);
  this->ResultParts->setObjectName("resultParts");
  auto* copy = new QPushButton(tr("Copy part"), box);
  copy->setObjectName("copyResultPart");
  connect(copy, &QPushButton::clicked, this,
    [this]()
    {
      if (QListWidgetItem* item = this->Results->currentItem())
      {
        this->Modeling->copyPartFromFile(
          this->Modeling->resultModelPath(std::size_t(item->data(ResultRole).toInt())),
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
  connect(cancelAlign, &QPushButton::clicked, cancelAlign,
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
  connect(join, &QPushButton::clicked, this,
    [this, m]() { m->joinParts(this->selectedPart(), this->OtherPart->currentIndex()); });
  row2->addWidget(align);
  row2->addWidget(cancelAlign);
  row2->addWidget(join);
  row2->addWidget(this->OtherPart, 1);
  grid->addLayout(row2);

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
  layout->addWidget(box);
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
  this->Results->clear();
  const auto& results = this->Modeling->results();
  for (std::size_t r = 0; r < results.size(); ++r)
  {
    const QString model = this->Modeling->resultModelPath(r);
    auto* item = new QListWidgetItem(QFileInfo(model).completeBaseName(), this->Results);
    const QString thumb = this->Modeling->resultThumbnail(r);
    if (!thumb.isEmpty())
    {
      item->setIcon(QIcon(thumb));
    }
    item->setToolTip(tr("%1\ndistance %2").arg(model).arg(results[r].Distance));
    item->setData(ResultRole, int(r));
  }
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
         static_cast<vtkProp*>(this->CutLine) })
  {
    if (ren->HasViewProp(p))
    {
      ren->RemoveViewProp(p);
      changed = true;
    }
  }
  if (on)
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
  if (!this->ScissorsButton->isChecked())
  {
    return;
  }
  vtkRenderWindowInteractor* iren = this->Window->renderWindow()->GetInteractor();
  const int* pos = iren->GetEventPosition();
  this->Mouse = { { double(pos[0]), double(pos[1]) } };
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
