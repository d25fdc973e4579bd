#include "qCwStudioWindow.h"

#include "qCwModelingPanel.h"
#include "qCwPartTreeWidget.h"
#include "qCwPipelineBrowserWidget.h"

#include "cwFilterRegistry.h"
#include "cwIllustrationRenderer.h"
#include "cwModelRenderer.h"
#include "cwPartNames.h"
#include "cwPipelineView.h"
#include "cwRigRenderer.h"
#include "cwStudioEdits.h"
#include "qCwStudioClickCuts.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioExposer.h"
#include "qCwStudioLod.h"
#include "qCwStudioMappingEditor.h"
#include "qCwStudioWindowSketcher.h"
#include "vtkCwIllustrationPass.h"
#include "vtkCwStudioInteractorStyle.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QColorDialog>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>
#include <iostream>
#include <set>

namespace
{

/// VTK's messages in the window, not only on stderr: errors as dialogs, warnings in the status
/// bar. VTK may report from any thread, so the text travels by a queued call.
class StudioOutputWindow : public vtkOutputWindow
{
public:
  static StudioOutputWindow* New();
  vtkTypeMacro(StudioOutputWindow, vtkOutputWindow);
  QPointer<qCwStudioWindow> Window;

  void DisplayText(const char* text) override
  {
    if (text)
    {
      std::cerr << text;
    }
  }
  void DisplayErrorText(const char* text) override { this->Forward(text, true); }
  void DisplayWarningText(const char* text) override { this->Forward(text, false); }
  void DisplayGenericWarningText(const char* text) override { this->Forward(text, false); }

private:
  void Forward(const char* text, bool error)
  {
    const QString message = QString::fromUtf8(text ? text : "").trimmed();
    std::cerr << message.toStdString() << "\n";
    QPointer<qCwStudioWindow> w = this->Window;
    if (w)
    {
      QMetaObject::invokeMethod(
        w,
        [w, message, error]()
        {
          if (!w)
          {
            return;
          }
          // VTK's text starts with "ERROR: In file, line N\nvtkClass (0x..): what".
          const int cut = message.indexOf("): ");
          const QString what = cut >= 0 ? message.mid(cut + 3) : message;
          if (error)
          {
            w->showVtkError(what);
          }
          else
          {
            w->statusBar()->showMessage(QObject::tr("VTK warning: %1").arg(what), 10000);
          }
        },
        Qt::QueuedConnection);
    }
  }
};
vtkStandardNewMacro(StudioOutputWindow);

const int MaxRecent = 8;

/// The Targets filter box matches a part's display name or its identifier.
bool TargetMatches(const QListWidgetItem* item, const QString& text)
{
  return item->text().contains(text, Qt::CaseInsensitive) ||
    item->data(Qt::UserRole).toString().contains(text, Qt::CaseInsensitive);
}

void OnEndInteraction(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<qCwStudioWindow*>(clientData)->interactionEnded();
}

void OnStartInteraction(vtkObject* caller, unsigned long, void* clientData, void*)
{
  // A wheel step's Start/End pair draws one frame: in full.
  auto* style = vtkCwStudioInteractorStyle::SafeDownCast(caller);
  if (!style || !style->IsWheeling())
  {
    static_cast<qCwStudioWindow*>(clientData)->setInteracting(true);
  }
}

void OnInteraction(vtkObject*, unsigned long, void* clientData, void*)
{
  static_cast<qCwStudioWindow*>(clientData)->cameraMovedDuringInteraction();
}

/// Remembers where the left button went down; interactionEnded() picks when it came up there.
/// (The interactor style grabs the mouse on press, so the release reaches only the style.)
void OnLeftButtonPress(vtkObject* caller, unsigned long, void* clientData, void*)
{
  const int* p = static_cast<vtkRenderWindowInteractor*>(caller)->GetEventPosition();
  static_cast<qCwStudioWindow*>(clientData)->leftButtonPressed(p[0], p[1]);
}

/// The registry's descriptions as the Pipeline browser shows them (widgets/ knows no registry).
std::vector<qCwPipelineBrowserWidget::Filter> BrowserFilters()
{
  std::vector<qCwPipelineBrowserWidget::Filter> out;
  for (const cw::FilterDescription& f : cw::FilterRegistry())
  {
    qCwPipelineBrowserWidget::Filter b{ f.Type, f.Label, f.VtkClass, f.Help, f.NeedsRig, {} };
    for (const cw::ParameterDescription& p : f.Parameters)
    {
      b.Parameters.push_back({ p.Name, qCwPipelineBrowserWidget::Parameter::Kind(int(p.Type)),
        p.Default, p.Min, p.Max, p.Choices, p.Help });
    }
    out.push_back(std::move(b));
  }
  return out;
}

} // namespace

qCwStudioWindow::qCwStudioWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setObjectName("CutawayStudio");
  this->setWindowTitle(tr("Cutaway Studio"));
  this->setAcceptDrops(true);
  this->Controller = new qCwStudioController(this);
  vtkNew<StudioOutputWindow> output;
  output->Window = this;
  vtkOutputWindow::SetInstance(output);

  this->View = new QVTKOpenGLNativeWidget(this);
  this->View->setObjectName("view");
  this->RenderWindow = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  this->RenderWindow->SetMultiSamples(0); // the same pixels as the offscreen renders
  this->View->setRenderWindow(this->RenderWindow);
  this->Renderer = vtkSmartPointer<vtkRenderer>::New();
  this->Renderer->SetBackground(1, 1, 1);
  this->RenderWindow->AddRenderer(this->Renderer);
  vtkNew<vtkCwStudioInteractorStyle> style; // trackball camera + the Cut tool's gestures
  this->Style = style;
  style->Press = [this](int x, int y, int b, bool ctrl) { return this->cutPress(x, y, b, ctrl); };
  style->Move = [this](int x, int y) { this->cutMove(x, y); };
  style->Release = [this](int x, int y, bool click) { this->cutRelease(x, y, click); };
  this->RenderWindow->GetInteractor()->SetInteractorStyle(style);
  this->CutEditor = new qCwStudioCutEditor(this->Controller, this);
  this->Exposer = new qCwStudioExposer(this->Controller, this->CutEditor, this);
  this->ClickCuts = new qCwStudioClickCuts(this->Controller, this->CutEditor, this);
  connect(this->ClickCuts, &qCwStudioClickCuts::message, this,
    [this](const QString& text) { this->statusBar()->showMessage(text, 8000); });
  this->MappingEditor = new qCwStudioMappingEditor(
    this->Controller, this->RenderWindow->GetInteractor(), this->Renderer, this);
  connect(this->MappingEditor, &qCwStudioMappingEditor::message, this,
    [this](const QString& text) { this->statusBar()->showMessage(text, 8000); });
  connect(this, &qCwStudioWindow::partPicked, this->MappingEditor,
    [this](int part)
    {
      QString why;
      if (this->MappingEditor->isActive() && !this->MappingEditor->setPart(part, &why))
      {
        this->statusBar()->showMessage(why, 8000);
      }
      this->updateSeeThrough();
    });
  vtkNew<vtkCallbackCommand> end;
  end->SetCallback(OnEndInteraction);
  end->SetClientData(this);
  style->AddObserver(vtkCommand::EndInteractionEvent, end);
  vtkNew<vtkCallbackCommand> moved;
  moved->SetCallback(OnInteraction);
  moved->SetClientData(this);
  style->AddObserver(vtkCommand::InteractionEvent, moved);
  vtkNew<vtkCallbackCommand> started;
  started->SetCallback(OnStartInteraction);
  started->SetClientData(this);
  style->AddObserver(vtkCommand::StartInteractionEvent, started);
  // Level of detail while interacting: copies made on a worker, drawn during gestures.
  this->Lod = new qCwStudioLod(this);
  {
    QSettings settings;
    this->LodThreshold = std::max(1, settings.value("view/lodThreshold", 50000).toInt());
  }
  connect(this->Lod, &qCwStudioLod::ready, this, [this]() { this->updateLod(false); });
  // The copies of the previous model's meshes are of no use any more.
  connect(
    this->Controller, &qCwStudioController::modelChanged, this->Lod, &qCwStudioLod::cancelPending);
  this->CutEditor->setLodProvider(
    [this](vtkPolyData* full) -> vtkSmartPointer<vtkPolyData>
    {
      if (!this->Interacting || !this->lodActive())
      {
        return nullptr;
      }
      const vtkIdType target = this->lodTarget(full);
      return target > 0 ? this->Lod->copyOf(full, target, true) : nullptr;
    });
  vtkNew<vtkCallbackCommand> click;
  click->SetCallback(OnLeftButtonPress);
  click->SetClientData(this);
  this->RenderWindow->GetInteractor()->AddObserver(vtkCommand::LeftButtonPressEvent, click, 1.0);
  this->setCentralWidget(this->View);

  this->buildActions();
  this->buildDocks();

  this->Progress = new QProgressBar(this);
  this->Progress->setObjectName("rigProgress");
  this->Progress->setMaximumWidth(200);
  this->Progress->hide();
  this->CancelButton = new QPushButton(tr("Cancel"), this);
  this->CancelButton->setObjectName("cancelRig");
  this->CancelButton->hide();
  this->statusBar()->addPermanentWidget(this->Progress);
  this->statusBar()->addPermanentWidget(this->CancelButton);
  connect(this->CancelButton, &QPushButton::clicked, this->Controller,
    &qCwStudioController::cancelAutoRig);

  qCwStudioController* c = this->Controller;
  connect(c, &qCwStudioController::modelChanged, this, &qCwStudioWindow::refreshTree);
  connect(c, &qCwStudioController::sceneChanged, this, &qCwStudioWindow::rebuildScene);
  connect(c, &qCwStudioController::rigChanged, this, &qCwStudioWindow::refreshTreeTypes);
  connect(c, &qCwStudioController::rigChanged, this, &qCwStudioWindow::refreshViews);
  this->WindowSketcher->attach(); // its overlays after the scene rebuilds
  connect(c, &qCwStudioController::pipelineChanged, this, &qCwStudioWindow::refreshSteps);
  connect(c, &qCwStudioController::pipelineChanged, this, &qCwStudioWindow::refreshTargets);
  connect(c, &qCwStudioController::modelChanged, this,
    [this]()
    {
      this->TargetList->clear();
      this->refreshTargets();
    });
  connect(c, &qCwStudioController::cameraChanged, this, &qCwStudioWindow::applyControllerCamera);
  connect(c, &qCwStudioController::errorOccurred, this, &qCwStudioWindow::showError);
  connect(c, &qCwStudioController::statusMessage, this,
    [this](const QString& m) { this->statusBar()->showMessage(m, 8000); });
  // Opening a model reads on a worker thread (the controller turns the event loop meanwhile):
  // a window-modal progress dialog after 0.4 s, whose Cancel stops the read between files.
  connect(c, &qCwStudioController::openStarted, this,
    [this](const QString& path)
    {
      auto* dialog = new QProgressDialog(
        tr("Opening %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 0, this);
      dialog->setObjectName("openProgress");
      dialog->setWindowModality(Qt::WindowModal);
      dialog->setMinimumDuration(400);
      dialog->setAutoClose(false);
      dialog->setAutoReset(false);
      connect(
        dialog, &QProgressDialog::canceled, this->Controller, &qCwStudioController::cancelOpen);
      this->OpenDialog = dialog;
    });
  connect(c, &qCwStudioController::openFinished, this,
    [this]()
    {
      delete this->OpenDialog; // emitted by openModel after its loop: no handler of it runs
      this->OpenDialog = nullptr;
    });
  connect(c, &qCwStudioController::rigProgress, this, &qCwStudioWindow::onRigProgress);
  connect(c, &qCwStudioController::rigFinished, this, &qCwStudioWindow::onRigFinished);
  connect(this->CancelButton, &QPushButton::clicked, this->Exposer, &qCwStudioExposer::cancel);
  connect(this->Exposer, &qCwStudioExposer::progress, this,
    [this](const QString& m) { this->statusBar()->showMessage(m, 8000); });
  connect(c, &qCwStudioController::pipelineChanged, this, &qCwStudioWindow::refreshBevel);
  connect(this->PartTree, &QTreeWidget::itemSelectionChanged, this, &qCwStudioWindow::refreshBevel);
  connect(this->InsetConstraints, &QAction::toggled, this,
    [this](bool on)
    {
      this->CutEditor->setConstraints(nullptr);
      if (on)
      {
        this->storeCamera();
        const int* size = this->RenderWindow->GetSize();
        if (!this->Exposer->prepareConstraints(this->Controller->camera(), size[0], size[1]))
        {
          QSignalBlocker b(this->InsetConstraints);
          this->InsetConstraints->setChecked(false);
        }
      }
    });
  connect(this->Exposer, &qCwStudioExposer::constraintsReady, this,
    [this](bool ok)
    {
      if (ok && this->InsetConstraints->isChecked())
      {
        this->CutEditor->setConstraints(this->Exposer->constraints());
      }
      else
      {
        QSignalBlocker b(this->InsetConstraints);
        this->InsetConstraints->setChecked(false);
      }
    });
  connect(this->Exposer, &qCwStudioExposer::finished, this,
    [this](bool)
    {
      this->ExposeButton->setEnabled(true);
      this->Progress->hide();
      this->CancelButton->hide();
    });

  // Unsaved edits show in the title ("[*]"); a failed save leaves the mark on.
  connect(c->undoStack(), &QUndoStack::cleanChanged, this,
    [this](bool clean) { this->setWindowModified(!clean); });

  // Modeling by example (Funkhouser et al. 2004, Fig. 2): a model edit changes the parts but
  // keeps the camera; the Modeling dock is made after the scene connections above, so its
  // view overlays are added after each rebuild.
  connect(c, &qCwStudioController::partsChanged, this, &qCwStudioWindow::refreshTree);
  connect(c, &qCwStudioController::partsChanged, this, &qCwStudioWindow::refreshTargets);
  auto* modelingDock = new qCwModelingPanel(this);
  this->addDockWidget(Qt::RightDockWidgetArea, modelingDock);
  // A tab beside Pipeline and Targets: the view keeps its width.
  if (auto* pipeDock = this->findChild<QDockWidget*>("dockPipeline"))
  {
    this->tabifyDockWidget(pipeDock, modelingDock);
    pipeDock->raise();
  }

  QSettings settings;
  this->restoreGeometry(settings.value("window/geometry").toByteArray());
  this->restoreState(settings.value("window/state").toByteArray());
  if (settings.value("window/geometry").isNull())
  {
    this->resize(1280, 800);
  }
  this->refreshRecentMenu();
}

qCwStudioWindow::~qCwStudioWindow()
{
  // VTK holds the output window installed above until its own static clean-up; one that
  // forwards to this window goes with it (./dev leakcheck reported it held at exit).
  auto* output = StudioOutputWindow::SafeDownCast(vtkOutputWindow::GetInstance());
  if (output && output->Window == this)
  {
    vtkOutputWindow::SetInstance(nullptr);
  }
}

void qCwStudioWindow::buildActions()
{
  auto add = [this](QMenu* menu, const QString& name, const QString& text,
               const QKeySequence& key = QKeySequence())
  {
    QAction* a = menu->addAction(text);
    a->setObjectName(name);
    if (!key.isEmpty())
    {
      a->setShortcut(key);
    }
    return a;
  };
  qCwStudioController* c = this->Controller;

  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  connect(add(file, "actionOpen", tr("&Open model..."), QKeySequence::Open), &QAction::triggered,
    this,
    [this]()
    {
      const QString path = QFileDialog::getOpenFileName(this, tr("Open model"), QString(),
        tr("Models (*.glb *.gltf *.obj *.ply *.stl *.off *.vtk *.vtp *.wrl *.mrml "
           "atlasStructure.json);;All (*)"));
      if (!path.isEmpty())
      {
        this->openFile(path);
      }
    });
  this->RecentMenu = file->addMenu(tr("Open &recent"));
  this->RecentMenu->setObjectName("menuRecent");
  file->addSeparator();
  connect(add(file, "actionLoadRig", tr("&Load rig...")), &QAction::triggered, this,
    [this, c]()
    {
      const QString path =
        QFileDialog::getOpenFileName(this, tr("Load rig"), QString(), tr("Rig (*.json)"));
      if (!path.isEmpty())
      {
        c->loadRig(path);
      }
    });
  connect(add(file, "actionSaveRig", tr("&Save rig..."), QKeySequence::Save), &QAction::triggered,
    this,
    [this, c]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Save rig"), QString(), tr("Rig (*.json)"));
      if (!path.isEmpty())
      {
        c->saveRig(path);
      }
    });
  connect(add(file, "actionLoadPipeline", tr("Load &pipeline...")), &QAction::triggered, this,
    [this]()
    {
      const QString path =
        QFileDialog::getOpenFileName(this, tr("Load pipeline"), QString(), tr("Pipeline (*.json)"));
      if (!path.isEmpty())
      {
        this->openFile(path);
      }
    });
  connect(add(file, "actionSavePipeline", tr("Save p&ipeline...")), &QAction::triggered, this,
    [this, c]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Save pipeline"), QString(), tr("Pipeline (*.json)"));
      if (!path.isEmpty())
      {
        this->savePipelineTo(path);
      }
    });
  connect(add(file, "actionExportImage", tr("&Export image...")), &QAction::triggered, this,
    [this, c]()
    {
      const QString path =
        QFileDialog::getSaveFileName(this, tr("Export image"), QString(), tr("PNG (*.png)"));
      if (!path.isEmpty())
      {
        this->exportImageTo(path);
      }
    });
  connect(add(file, "actionExportCut", tr("Export &cut geometry...")), &QAction::triggered, this,
    [this, c]()
    {
      const QString dir = QFileDialog::getExistingDirectory(this, tr("Export cut geometry"));
      if (!dir.isEmpty())
      {
        this->storeCamera();
        c->exportCutGeometry(dir);
      }
    });
  connect(add(file, "actionStudyGuide", tr("Study &guide...")), &QAction::triggered, this,
    [this]()
    {
      const QString dir = QFileDialog::getExistingDirectory(this, tr("Study guide: folder"));
      if (!dir.isEmpty())
      {
        this->writeStudyGuideTo(dir);
      }
    });
  file->addSeparator();
  connect(add(file, "actionQuit", tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
    &QWidget::close);

  QMenu* edit = this->menuBar()->addMenu(tr("&Edit"));
  QAction* undo = c->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setObjectName("actionUndo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = c->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setObjectName("actionRedo");
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  this->Illustrative = add(view, "actionIllustrative", tr("&Illustrative style"));
  this->Illustrative->setCheckable(true);
  connect(this->Illustrative, &QAction::toggled, c, &qCwStudioController::setIllustrative);
  this->Labels = add(view, "actionLabels", tr("&Labels"));
  this->Labels->setCheckable(true);
  connect(this->Labels, &QAction::toggled, c, &qCwStudioController::setLabels);
  // How the targets stand out (issue 18), as `cutaway expose --emphasis` and --highlight.
  QMenu* emphasis = view->addMenu(tr("Target &emphasis"));
  emphasis->setObjectName("menuEmphasis");
  auto* modes = new QActionGroup(emphasis);
  const std::pair<const char*, QString> names[] = {
    { "auto", tr("&Automatic (own colour or highlight, outlined)") },
    { "colour", tr("&Colour (own colour or highlight)") },
    { "outline", tr("&Outline (own colours, outlined)") }, { "none", tr("&None") }
  };
  for (const auto& [mode, text] : names)
  {
    QAction* a = emphasis->addAction(text);
    a->setObjectName(QString("actionEmphasis_") + mode);
    a->setCheckable(true);
    a->setData(QString(mode));
    modes->addAction(a);
    this->EmphasisModes.push_back(a);
    connect(a, &QAction::triggered, c, [c, a]() { c->setEmphasis(a->data().toString()); });
  }
  emphasis->addSeparator();
  QAction* highlight = emphasis->addAction(tr("&Highlight colour..."));
  highlight->setObjectName("actionHighlightColour");
  connect(highlight, &QAction::triggered, this,
    [this, c]()
    {
      const auto& now = c->pipeline().View.Highlight;
      const QColor start = now ? QColor::fromRgbF((*now)[0], (*now)[1], (*now)[2])
                               : QColor::fromRgbF(0.85, 0.20, 0.10);
      const QColor picked = QColorDialog::getColor(start, this, tr("Highlight colour"));
      if (picked.isValid())
      {
        c->setHighlight(std::array<double, 3>{ picked.redF(), picked.greenF(), picked.blueF() });
      }
    });
  QAction* perPicture = emphasis->addAction(tr("Highlight colour chosen &per picture"));
  perPicture->setObjectName("actionHighlightPerPicture");
  connect(perPicture, &QAction::triggered, c, [c]() { c->setHighlight(std::nullopt); });
  this->ShowMappings = add(view, "actionShowMappings", tr("Show &mappings"));
  this->ShowMappings->setCheckable(true);
  connect(this->ShowMappings, &QAction::toggled, this, &qCwStudioWindow::rebuildScene);
  this->EditMapping = add(view, "actionEditMapping", tr("&Edit mapping"));
  this->EditMapping->setCheckable(true);
  this->EditMapping->setToolTip(tr("The selected part's box frame as a box widget: move, rotate "
                                   "or scale it; the release edits the rig (one undo step)"));
  connect(this->EditMapping, &QAction::toggled, this->MappingEditor,
    [this](bool on)
    {
      if (const int part = this->PartTree->currentPart(); part >= 0 && on)
      {
        this->MappingEditor->setPart(part);
      }
      this->MappingEditor->setActive(on);
      this->updateSeeThrough();
    });
  this->LodAction = add(view, "actionLod", tr("Level of &detail while interacting"));
  this->LodAction->setCheckable(true);
  this->LodAction->setChecked(QSettings().value("view/lod", true).toBool());
  this->LodAction->setToolTip(tr("Above the threshold, camera and cut drags draw decimated "
                                 "copies of the parts; the full meshes on release"));
  connect(this->LodAction, &QAction::toggled, this,
    [this](bool on)
    {
      QSettings().setValue("view/lod", on);
      this->rebuildScene(); // the copies are requested (the uncut parts' too)
    });
  connect(add(view, "actionLodThreshold", tr("Level of detail &threshold...")), &QAction::triggered,
    this,
    [this]()
    {
      bool ok = false;
      const int t = QInputDialog::getInt(this, tr("Level of detail"),
        tr("Draw decimated copies while interacting above this many triangles:"),
        this->LodThreshold, 1000, 100000000, 10000, &ok);
      if (ok)
      {
        this->setLodThreshold(t);
      }
    });
  connect(add(view, "actionResetCamera", tr("&Reset camera")), &QAction::triggered, this,
    [this, c]()
    {
      if (c->hasModel())
      {
        c->setCamera(cw::DefaultCamera(c->sourceModel()));
        this->applyControllerCamera();
      }
    });

  connect(add(view, "actionLoadWarnings", tr("Load &warnings...")), &QAction::triggered, this,
    [this, c]()
    {
      const QStringList w = c->loadWarnings();
      auto* box = new QMessageBox(QMessageBox::Information, tr("Load warnings"),
        w.isEmpty() ? tr("The model loaded without warnings.")
                    : tr("%1 warnings while reading %2.").arg(w.size()).arg(c->modelPath()),
        QMessageBox::Ok, this);
      box->setObjectName("warningsDialog");
      box->setDetailedText(w.join("\n"));
      box->setAttribute(Qt::WA_DeleteOnClose);
      box->open();
    });

  QMenu* rig = this->menuBar()->addMenu(tr("&Rig"));
  connect(add(rig, "actionAutoRig", tr("&Auto-rig")), &QAction::triggered, c,
    &qCwStudioController::startAutoRig);
  connect(add(rig, "actionCancelRig", tr("&Cancel auto-rig")), &QAction::triggered, c,
    &qCwStudioController::cancelAutoRig);
  rig->addSeparator();
  // Section 6: orient the view along the tube, select (click) the part, set its axis.
  auto tubeAxis = [this, c](qCwStudioController::AxisAnchor anchor)
  {
    const int part = this->PartTree->currentPart();
    if (part < 0)
    {
      this->showError(
        tr("Tube axis"), tr("Select a part first (click it in the view or the tree)."));
      return;
    }
    this->storeCamera();
    c->setTubeAxisFromView(unsigned(part), anchor);
  };
  connect(
    add(rig, "actionTubeAxisPart", tr("Tube axis along the view, through the &part's centroid")),
    &QAction::triggered, this,
    [tubeAxis]() { tubeAxis(qCwStudioController::AxisAnchor::PartCentroid); });
  connect(
    add(rig, "actionTubeAxisModel", tr("Tube axis along the view, through the &model's centroid")),
    &QAction::triggered, this,
    [tubeAxis]() { tubeAxis(qCwStudioController::AxisAnchor::ModelCentroid); });
  // Placed by a click: the axis runs along the view ray under the click, through the middle of
  // the part there (one click, then the tool is off again).
  this->TubeAxisClick =
    add(rig, "actionTubeAxisClick", tr("Tube axis along the view, placed by a c&lick"));
  this->TubeAxisClick->setCheckable(true);
  this->TubeAxisClick->setToolTip(tr("Orient the view along the tube, then click on the part: "
                                     "its axis runs along the view through the clicked point"));
  connect(this->TubeAxisClick, &QAction::toggled, this,
    [this](bool on)
    {
      if (on)
      {
        if (this->CutTool)
        {
          this->CutTool->setChecked(false); // the click is the axis tool's
        }
        this->statusBar()->showMessage(
          tr("Click on the part where its axis runs along the view"), 8000);
      }
    });
  // Section 5.1, last paragraph: window boundaries drawn on the surface.
  rig->addSeparator();
  this->WindowSketcher = new qCwStudioWindowSketcher(this);
  this->WindowSketcher->addActions(rig);
  connect(this->WindowSketcher, &qCwStudioWindowSketcher::message, this,
    [this](const QString& text) { this->statusBar()->showMessage(text, 8000); });

  // The Cut tool (section 7.1): drags on parts edit their cuts instead of moving the camera.
  QToolBar* tools = this->addToolBar(tr("Tools"));
  tools->setObjectName("toolBarTools");
  this->CutTool = add(view, "actionCutTool", tr("&Cut tool"), QKeySequence(Qt::Key_C));
  this->CutTool->setCheckable(true);
  this->CutTool->setToolTip(tr("Left-drag a part: its nearest cutting face follows the surface "
                               "under the mouse; middle-drag: slide the cut; Ctrl: one "
                               "parameter only; click: open or close the cut"));
  tools->addAction(this->CutTool);
  this->InsetConstraints = add(view, "actionInsetConstraints", tr("&Inset constraints"));
  this->InsetConstraints->setCheckable(true);
  this->InsetConstraints->setToolTip(
    tr("While dragging a cut, keep the cuts of the parts above and below it terraced (section "
       "7.1); computed for the current view"));
  tools->addAction(this->InsetConstraints);
  this->LayerMode = add(view, "actionLayerMode", tr("La&yer mode"));
  this->LayerMode->setCheckable(true);
  this->LayerMode->setToolTip(tr("With the Cut tool and the inset constraints: a click on a part "
                                 "opens the layers above it, a second click closes them; "
                                 "Shift-click: the layers below it"));
  tools->addAction(this->LayerMode);
  // Which views Expose considers (section 5.3), remembered: the best view, as `cutaway
  // expose` chooses it (the rig's saved views, else candidate views; the camera goes there),
  // or the view the user looks through.
  QMenu* exposeFrom = view->addMenu(tr("E&xpose from"));
  exposeFrom->setObjectName("menuExposeFrom");
  auto* exposeModes = new QActionGroup(exposeFrom);
  this->ExposeBestView = add(exposeFrom, "actionExposeBestView", tr("Expose: &best view"));
  this->ExposeBestView->setToolTip(
    tr("Expose chooses the view as cutaway expose does (the rig's saved views, else candidate "
       "views; least occluded, targets largest) and the camera goes there with the cuts"));
  this->ExposeThisView = add(exposeFrom, "actionExposeThisView", tr("Expose from &this view"));
  this->ExposeThisView->setToolTip(tr("Expose cuts for the view you look through"));
  this->ExposeBestView->setIconText(tr("Best view")); // the toolbar's shorter words
  this->ExposeThisView->setIconText(tr("This view"));
  tools->addSeparator();
  for (QAction* a : { this->ExposeBestView, this->ExposeThisView })
  {
    a->setCheckable(true);
    exposeModes->addAction(a);
    tools->addAction(a);
  }
  const bool thisView = QSettings().value("expose/fromThisView", false).toBool();
  (thisView ? this->ExposeThisView : this->ExposeBestView)->setChecked(true);
  this->Exposer->Views =
    thisView ? qCwStudioExposer::ViewMode::ThisView : qCwStudioExposer::ViewMode::BestView;
  connect(this->ExposeThisView, &QAction::toggled, this,
    [this](bool on)
    {
      QSettings().setValue("expose/fromThisView", on);
      this->Exposer->Views =
        on ? qCwStudioExposer::ViewMode::ThisView : qCwStudioExposer::ViewMode::BestView;
    });
  tools->addWidget(new QLabel(tr(" Bevel "), tools));
  this->BevelSlider = new QSlider(Qt::Horizontal, tools);
  this->BevelSlider->setObjectName("bevel");
  this->BevelSlider->setRange(0, 60);
  this->BevelSlider->setMaximumWidth(140);
  this->BevelSlider->setToolTip(tr("Bevel the selected parts' cuts (all cuts when no part is "
                                   "selected) toward the viewer (degrees, section 5.1)"));
  tools->addWidget(this->BevelSlider);
  this->BevelScope = new QLabel(tr(" all cuts"), tools);
  this->BevelScope->setObjectName("bevelScope");
  tools->addWidget(this->BevelScope);
  connect(this->BevelSlider, &QSlider::sliderReleased, this,
    [this]() { this->setBevel(this->BevelSlider->value()); });
  connect(this->BevelSlider, &QSlider::valueChanged, this,
    [this](int v)
    {
      if (!this->BevelSlider->isSliderDown() && !this->Refreshing)
      {
        this->setBevel(v); // keys and clicks on the groove
      }
    });
  connect(this->CutTool, &QAction::toggled, this,
    [this](bool on)
    {
      this->Style->CutTool = on;
      if (!on)
      {
        this->CutEditor->cancel();
      }
      else
      {
        this->TubeAxisClick->setChecked(false); // clicks cut again
      }
    });
}

void qCwStudioWindow::buildDocks()
{
  qCwStudioController* c = this->Controller;

  // Parts: hierarchy, visibility, colour, type with confidence.
  this->PartTree = new qCwPartTreeWidget(this);
  connect(this->PartTree, &qCwPartTreeWidget::partVisibilityToggled, c,
    [c](unsigned int i, bool visible)
    {
      if (visible != c->isPartVisible(i))
      {
        c->setPartVisible(i, visible);
      }
    });
  connect(this->PartTree, &qCwPartTreeWidget::partColorChosen, c,
    [c](unsigned int i, const QColor& q) {
      c->setPartColor(i, { { q.redF(), q.greenF(), q.blueF() } });
    });
  connect(this->PartTree, &qCwPartTreeWidget::partTypeChosen, c, &qCwStudioController::setPartType);
  connect(this->PartTree, &qCwPartTreeWidget::exposeGroupRequested, this,
    &qCwStudioWindow::exposeSelectedGroup);
  auto* parts = new QDockWidget(tr("Parts"), this);
  parts->setObjectName("dockParts");
  parts->setWidget(this->PartTree);
  this->addDockWidget(Qt::LeftDockWidgetArea, parts);

  // Pipeline browser: source, steps (checked = enabled), add/remove/reorder, properties.
  this->Pipeline = new qCwPipelineBrowserWidget(this);
  this->Pipeline->setFilters(BrowserFilters());
  qCwPipelineBrowserWidget* pipe = this->Pipeline;
  connect(pipe, &qCwPipelineBrowserWidget::addStepRequested, this,
    [this, c, pipe](const QString& type, int at, bool needsRig)
    {
      // A filter that needs mappings (a cut) starts on the part selected in the tree.
      QStringList parts;
      if (needsRig && this->PartTree->currentPart() >= 0)
      {
        parts << c->partName(unsigned(this->PartTree->currentPart()));
      }
      if (c->addStep(type, at, parts))
      {
        pipe->setCurrentStep(at < 0 ? pipe->stepList()->count() - 1 : at);
      }
    });
  connect(
    pipe, &qCwPipelineBrowserWidget::removeStepRequested, c, &qCwStudioController::removeStep);
  connect(pipe, &qCwPipelineBrowserWidget::moveStepRequested, this,
    [c, pipe](int from, int to)
    {
      if (c->moveStep(from, to))
      {
        pipe->setCurrentStep(to);
      }
    });
  connect(
    pipe, &qCwPipelineBrowserWidget::stepEnabledChanged, c, &qCwStudioController::setStepEnabled);
  connect(pipe, &qCwPipelineBrowserWidget::stepParameterChanged, c,
    &qCwStudioController::setStepParameter);
  connect(pipe, &qCwPipelineBrowserWidget::stepPartsChanged, c, &qCwStudioController::setStepParts);
  auto* pipeDock = new QDockWidget(tr("Pipeline"), this);
  pipeDock->setObjectName("dockPipeline");
  pipeDock->setWidget(pipe);
  this->addDockWidget(Qt::RightDockWidgetArea, pipeDock);

  // Saved views of the rig.
  auto* views = new QWidget(this);
  auto* vl = new QVBoxLayout(views);
  this->ViewList = new QListWidget(views);
  this->ViewList->setObjectName("viewList");
  vl->addWidget(this->ViewList);
  auto* vrow = new QHBoxLayout();
  this->ViewName = new QLineEdit(views);
  this->ViewName->setObjectName("viewName");
  this->ViewName->setPlaceholderText(tr("view name"));
  this->SaveViewButton = new QPushButton(tr("Save view"), views);
  this->SaveViewButton->setObjectName("saveView");
  vrow->addWidget(this->ViewName, 1);
  vrow->addWidget(this->SaveViewButton);
  vl->addLayout(vrow);
  connect(this->SaveViewButton, &QPushButton::clicked, this,
    [this, c]()
    {
      this->storeCamera();
      if (c->saveView(this->ViewName->text()))
      {
        this->ViewName->clear();
      }
    });
  connect(this->ViewList, &QListWidget::itemDoubleClicked, this,
    [this, c](QListWidgetItem* item) { c->showView(this->ViewList->row(item)); });
  auto* viewDock = new QDockWidget(tr("Views"), this);
  viewDock->setObjectName("dockViews");
  viewDock->setWidget(views);
  this->addDockWidget(Qt::LeftDockWidgetArea, viewDock);
  // Targets (section 7.2): the parts to expose, found by a filter box; checked = target.
  auto* targets = new QWidget(this);
  auto* tl = new QVBoxLayout(targets);
  this->TargetFilter = new QLineEdit(targets);
  this->TargetFilter->setObjectName("targetFilter");
  this->TargetFilter->setPlaceholderText(tr("filter parts"));
  this->TargetFilter->setClearButtonEnabled(true);
  tl->addWidget(this->TargetFilter);
  this->TargetList = new QListWidget(targets);
  this->TargetList->setObjectName("targetList");
  tl->addWidget(this->TargetList);
  auto* expose = new QPushButton(tr("Expose"), targets);
  expose->setObjectName("expose");
  expose->setToolTip(tr("Cut away what hides the checked targets (section 7.2), from the best "
                        "view or this view (View > Expose from); undo returns to the cuts "
                        "before"));
  tl->addWidget(expose);
  this->ExposeButton = expose;
  connect(expose, &QPushButton::clicked, this, &qCwStudioWindow::exposeTargets);
  connect(this->TargetFilter, &QLineEdit::textChanged, this,
    [this](const QString& text)
    {
      for (int k = 0; k < this->TargetList->count(); ++k)
      {
        QListWidgetItem* item = this->TargetList->item(k);
        item->setHidden(!TargetMatches(item, text));
      }
    });
  connect(this->TargetList, &QListWidget::itemChanged, this,
    [this, c](QListWidgetItem*)
    {
      if (this->Refreshing)
      {
        return;
      }
      QStringList names;
      for (int k = 0; k < this->TargetList->count(); ++k)
      {
        if (this->TargetList->item(k)->checkState() == Qt::Checked)
        {
          names << this->TargetList->item(k)->data(Qt::UserRole).toString();
        }
      }
      c->setTargets(names);
    });
  auto* targetDock = new QDockWidget(tr("Targets"), this);
  targetDock->setObjectName("dockTargets");
  targetDock->setWidget(targets);
  this->addDockWidget(Qt::RightDockWidgetArea, targetDock);
  this->tabifyDockWidget(pipeDock, targetDock);
  pipeDock->raise();

  this->resizeDocks({ parts, pipeDock }, { 380, 340 }, Qt::Horizontal);
  this->resizeDocks({ parts, viewDock }, { 560, 200 }, Qt::Vertical);
}

QListWidget* qCwStudioWindow::stepList()
{
  return this->Pipeline->stepList();
}

QWidget* qCwStudioWindow::propertiesPanel()
{
  return this->Pipeline->propertiesPanel();
}

QComboBox* qCwStudioWindow::filterChooser()
{
  return this->Pipeline->filterChooser();
}

QPushButton* qCwStudioWindow::addStepButton()
{
  return this->Pipeline->addStepButton();
}

QTreeWidgetItem* qCwStudioWindow::partItem(unsigned int i) const
{
  return this->PartTree->partItem(i);
}

void qCwStudioWindow::refreshTree()
{
  qCwStudioController* c = this->Controller;
  this->PartTree->setModel(c->sourceModel());
  this->Pipeline->setSourceName(QFileInfo(c->modelPath()).fileName());
  this->setWindowTitle(tr("Cutaway Studio - %1[*]").arg(QFileInfo(c->modelPath()).fileName()));
  this->setWindowModified(c->isModified());
  this->refreshTreeTypes();
}

void qCwStudioWindow::refreshTreeTypes()
{
  this->Refreshing = true;
  qCwStudioController* c = this->Controller;
  for (unsigned int i = 0; i < c->partCount(); ++i)
  {
    this->PartTree->setPartState(i, c->isPartVisible(i), c->partColor(i));
    QString type, confidence;
    for (const cw::RigPart& p : c->rig() ? c->rig()->Parts : std::vector<cw::RigPart>())
    {
      if (QString::fromStdString(p.Name) == c->partName(i))
      {
        type = QString(cw::PartTypeName(p.Type)) + (p.Auto ? "" : tr(" (user)"));
        confidence = QString::number(p.Confidence, 'f', 2);
      }
    }
    this->PartTree->setPartType(i, type, confidence);
  }
  this->PartTree->setTypesEditable(bool(c->rig()));
  if (this->Illustrative->isChecked() != (c->pipeline().View.Style == "illustrative"))
  {
    QSignalBlocker b(this->Illustrative);
    this->Illustrative->setChecked(c->pipeline().View.Style == "illustrative");
  }
  if (this->Labels->isChecked() != c->pipeline().View.Labels)
  {
    QSignalBlocker b(this->Labels);
    this->Labels->setChecked(c->pipeline().View.Labels);
  }
  for (QAction* a : this->EmphasisModes)
  {
    const bool on = a->data().toString().toStdString() == c->pipeline().View.Emphasis;
    if (a->isChecked() != on)
    {
      QSignalBlocker b(a);
      a->setChecked(on);
    }
  }
  this->Refreshing = false;
}

void qCwStudioWindow::refreshSteps()
{
  this->Pipeline->setSteps(this->Controller->pipeline().Steps);
}

void qCwStudioWindow::refreshTargets()
{
  this->Refreshing = true;
  qCwStudioController* c = this->Controller;
  if (this->TargetList->count() != int(c->partCount()))
  {
    this->TargetList->clear();
    for (unsigned int i = 0; i < c->partCount(); ++i)
    {
      auto* item = new QListWidgetItem(
        QString::fromStdString(cw::PartDisplayName(c->sourceModel(), i)), this->TargetList);
      item->setData(Qt::UserRole, c->partName(i)); // the identifier the pipeline names
      item->setToolTip(c->partName(i));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(Qt::Unchecked);
      item->setHidden(!TargetMatches(item, this->TargetFilter->text()));
    }
  }
  const auto& targets = c->pipeline().View.Targets;
  for (int k = 0; k < this->TargetList->count(); ++k)
  {
    QListWidgetItem* item = this->TargetList->item(k);
    const bool on = std::find(targets.begin(), targets.end(),
                      item->data(Qt::UserRole).toString().toStdString()) != targets.end();
    item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
  this->Refreshing = false;
}

void qCwStudioWindow::refreshViews()
{
  this->ViewList->clear();
  if (!this->Controller->rig())
  {
    return;
  }
  for (const cw::RigView& v : this->Controller->rig()->Views)
  {
    this->ViewList->addItem(QString::fromStdString(v.Name));
  }
}

void qCwStudioWindow::storeCamera()
{
  vtkCamera* cam = this->Renderer->GetActiveCamera();
  cw::CameraParameters p;
  cam->GetPosition(p.Position.data());
  cam->GetFocalPoint(p.FocalPoint.data());
  cam->GetViewUp(p.ViewUp.data());
  p.ViewAngle = cam->GetViewAngle();
  this->Controller->setCamera(p);
}

void qCwStudioWindow::leftButtonPressed(int x, int y)
{
  this->PressedAt = { { x, y } };
}

void qCwStudioWindow::interactionEnded()
{
  // The gesture's last frames drew the level of detail: the still picture is the full one.
  const bool full = this->Interacting && this->lodActive();
  this->setInteracting(false);
  if (full)
  {
    this->Renderer->ResetCameraClippingRange(); // for the full meshes' bounds
    if (!this->overlaysFollowCamera())
    {
      this->RenderWindow->Render(); // (with labels or an outline, the relayout below draws)
    }
  }
  const int* p = this->RenderWindow->GetInteractor()->GetEventPosition();
  if (std::abs(p[0] - this->PressedAt[0]) + std::abs(p[1] - this->PressedAt[1]) <= 2)
  {
    this->PressedAt = { { -1000, -1000 } };
    const int part = this->pickAt(p[0], p[1], // a click, not a drag
      this->RenderWindow->GetInteractor()->GetControlKey() != 0);
    if (part >= 0 && this->TubeAxisClick->isChecked())
    {
      this->storeCamera();
      double o[3], d[3];
      this->viewRay(p[0], p[1], o, d);
      if (this->Controller->setTubeAxisAt(
            unsigned(part), Eigen::Vector3d(o[0], o[1], o[2]), Eigen::Vector3d(d[0], d[1], d[2])))
      {
        this->TubeAxisClick->setChecked(false);
        this->statusBar()->showMessage(
          tr("Tube axis of %1 placed along the view").arg(this->Controller->partName(part)), 8000);
      }
    }
  }
  this->storeCamera();
  if (this->overlaysFollowCamera())
  {
    this->relayoutLabels(); // labels and the outline are laid out for a camera
    this->RenderWindow->Render();
  }
}

namespace
{
/// Whether the style draws the targets' outline (laid out for a camera, as labels are).
bool DrawsOutline(const cw::IllustrationStyle& style)
{
  return style.Emphasis.Enabled && style.Emphasis.Outline && !style.Emphasis.Targets.empty();
}
} // namespace

bool qCwStudioWindow::overlaysFollowCamera() const
{
  const cw::IllustrationStyle style =
    cw::PipelineStyle(this->Controller->pipeline().View, this->Controller->shownModel());
  return style.Labels.Enabled || DrawsOutline(style);
}

void qCwStudioWindow::cameraMovedDuringInteraction()
{
  if (!this->overlaysFollowCamera() || !this->Controller->shownModel())
  {
    if (this->Style->DeferCameraRender)
    {
      this->RenderWindow->Render(); // the frame the style did not draw
    }
    return;
  }
  // The style moved the camera without drawing (DeferCameraRender): lay the labels and the
  // targets' outline out for the new camera, then draw the frame once (live labels, issue 6;
  // the outline, issue 18).
  this->storeCamera();
  this->Renderer->ResetCameraClippingRange();
  this->relayoutLabels();
  this->RenderWindow->Render();
}

void qCwStudioWindow::relayoutLabels()
{
  for (const auto& prop : this->LabelProps)
  {
    this->Renderer->RemoveViewProp(prop);
  }
  this->LabelProps.clear();
  this->LastLabels = cw::LabelReport();
  this->OutlinePixels = 0;
  qCwStudioController* c = this->Controller;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  const cw::IllustrationStyle style = cw::PipelineStyle(c->pipeline().View, shown);
  const bool outline = DrawsOutline(style);
  if (!shown || (!style.Labels.Enabled && !outline) || this->View->width() <= 0 ||
    this->View->height() <= 0)
  {
    return;
  }
  QElapsedTimer timer;
  timer.start();
  cw::RenderOptions o;
  o.Width = this->View->width() * this->View->devicePixelRatio();
  o.Height = this->View->height() * this->View->devicePixelRatio();
  o.Camera = c->camera();
  if (!this->LabelIds)
  {
    this->LabelIds = std::make_unique<cw::PartIdRenderer>();
  }
  const cw::PartIdImage ids = this->LabelIds->Render(shown, o);
  this->LabelIdMs = timer.nsecsElapsed() * 1e-6;
  timer.restart();
  // The props AddLabels adds are the ones not there before.
  std::set<vtkProp*> before;
  vtkPropCollection* props = this->Renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
  {
    before.insert(p);
  }
  if (style.Labels.Enabled)
  {
    this->LastLabels = cw::AddLabels(this->Renderer, shown, ids, style.Labels);
  }
  if (outline)
  {
    // Under the labels' props in the list, so a label stays readable over the ring.
    cw::AddOutlineOverlay(this->Renderer, shown, ids, style.Emphasis, &this->OutlinePixels);
  }
  props->InitTraversal();
  while (vtkProp* p = props->GetNextProp())
  {
    if (!before.count(p))
    {
      this->LabelProps.emplace_back(p);
    }
  }
  this->LabelLayoutMs = timer.nsecsElapsed() * 1e-6;
  ++this->LabelLayouts;
}

int qCwStudioWindow::pickAt(int x, int y, bool toggleSelection)
{
  qCwStudioController* c = this->Controller;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  if (!shown)
  {
    return -1;
  }
  // The ID render of the shown parts from the view's camera: the part that owns the pixel,
  // exactly as the occlusion code sees it (no tolerance, no hidden parts).
  this->storeCamera();
  const int* size = this->RenderWindow->GetSize();
  cw::RenderOptions o;
  o.Width = size[0];
  o.Height = size[1];
  o.Camera = c->camera();
  const cw::PartIdImage ids = cw::RenderPartIds(shown, o);
  if (x < 0 || y < 0 || x >= ids.Width || y >= ids.Height)
  {
    return -1;
  }
  const int id = ids.Ids[size_t(y) * ids.Width + x];
  if (id < 0)
  {
    return -1;
  }
  const int part = cw::FindPart(c->sourceModel(), cw::GetPartName(shown, id));
  // A Ctrl-click adds the part to the tree's selection or takes it out (several parts for a
  // part-in-whole query, the bevel), as a Ctrl-click in the tree does; not the Cut tool's
  // press, whose Ctrl means a free drag.
  if (part >= 0)
  {
    this->PartTree->selectPart(unsigned(part), toggleSelection);
  }
  this->statusBar()->showMessage(c->partName(part), 5000);
  emit this->partPicked(part);
  return part;
}

void qCwStudioWindow::viewRay(int x, int y, double origin[3], double direction[3])
{
  double near[4], far[4];
  this->Renderer->SetDisplayPoint(x, y, 0.0);
  this->Renderer->DisplayToWorld();
  this->Renderer->GetWorldPoint(near);
  this->Renderer->SetDisplayPoint(x, y, 1.0);
  this->Renderer->DisplayToWorld();
  this->Renderer->GetWorldPoint(far);
  double len = 0;
  for (int k = 0; k < 3; ++k)
  {
    near[k] /= near[3];
    far[k] /= far[3];
    origin[k] = near[k];
    direction[k] = far[k] - near[k];
    len += direction[k] * direction[k];
  }
  len = std::sqrt(len);
  for (int k = 0; k < 3 && len > 0; ++k)
  {
    direction[k] /= len;
  }
}

bool qCwStudioWindow::cutPress(int x, int y, int button, bool ctrl)
{
  this->CutPart = -1;
  const int part = this->pickAt(x, y);
  if (part < 0)
  {
    return false; // the background: the camera moves
  }
  this->CutPart = part;
  this->setInteracting(true); // the level of detail until the release
  if (this->CutEditor->hasConstraints())
  {
    // Constraints hold for the view they were computed for.
    this->storeCamera();
    const cw::CameraParameters &now = this->Controller->camera(),
                               &then = this->Exposer->constraintsCamera();
    if (now.Position != then.Position || now.FocalPoint != then.FocalPoint ||
      now.ViewUp != then.ViewUp)
    {
      this->CutEditor->setConstraints(nullptr);
      const int* size = this->RenderWindow->GetSize();
      this->Exposer->prepareConstraints(now, size[0], size[1]);
      this->statusBar()->showMessage(
        tr("The view moved: inset constraints are being computed for it again"), 8000);
    }
  }
  double o[3], d[3];
  this->viewRay(x, y, o, d);
  QString why;
  if (!this->CutEditor->begin(unsigned(part), Eigen::Vector3d(o[0], o[1], o[2]),
        Eigen::Vector3d(d[0], d[1], d[2]),
        button == 1 ? qCwStudioCutEditor::Gesture::Slide : qCwStudioCutEditor::Gesture::Resize,
        ctrl, &why))
  {
    this->statusBar()->showMessage(why, 8000);
  }
  return true; // a gesture on a part never moves the camera
}

void qCwStudioWindow::cutMove(int x, int y)
{
  if (!this->CutEditor->isDragging())
  {
    return;
  }
  double o[3], d[3];
  this->viewRay(x, y, o, d);
  this->CutEditor->move(Eigen::Vector3d(o[0], o[1], o[2]), Eigen::Vector3d(d[0], d[1], d[2]));
}

void qCwStudioWindow::cutRelease(int, int, bool click)
{
  const int part = this->CutPart;
  this->CutPart = -1;
  // Full resolution again; the edit (or the cancelled preview) redraws the scene.
  // Only a drag drew frames (a click or a refused press drew none).
  const bool full =
    this->Interacting && this->lodActive() && !click && this->CutEditor->isDragging();
  this->setInteracting(false);
  const int rebuilds = this->Rebuilds;
  if (click)
  {
    this->CutEditor->cancel();
    if (part >= 0)
    {
      this->toggleCut(unsigned(part), this->RenderWindow->GetInteractor()->GetShiftKey() != 0);
    }
  }
  else if (this->CutEditor->isDragging())
  {
    const cw::PartCut cut = this->CutEditor->currentCut();
    if (this->CutEditor->end() && cut.Open)
    {
      this->LastOpenCut[unsigned(part)] = cut;
    }
  }
  if (full && this->Rebuilds == rebuilds)
  {
    this->rebuildScene(); // nothing redrew it: the full meshes again
  }
}

bool qCwStudioWindow::toggleCut(unsigned int part, bool below)
{
  if (this->LayerMode->isChecked())
  {
    if (!this->CutEditor->hasConstraints())
    {
      this->statusBar()->showMessage(
        tr("Layer mode needs the inset constraints of this view (View > Inset constraints)"), 8000);
      return false;
    }
    return below ? this->ClickCuts->toggleLayersBelow(part)
                 : this->ClickCuts->toggleLayersAbove(part);
  }
  if (this->CutEditor->hasConstraints())
  {
    return this->ClickCuts->openOrClose(part); // as far as the inset constraints allow
  }
  const int step = this->CutEditor->stepOf(part);
  if (step < 0)
  {
    this->statusBar()->showMessage(
      tr("%1 has no cut step: add one (Pipeline dock) or Expose a target")
        .arg(this->Controller->partName(part)),
      8000);
    return false;
  }
  cw::PartCut cut = this->CutEditor->cutOf(part);
  if (cut.Open)
  {
    this->LastOpenCut[part] = cut;
    cut.Open = false;
  }
  else
  {
    const auto last = this->LastOpenCut.find(part);
    cut = last != this->LastOpenCut.end() ? last->second : cw::PartCut{ true, {}, 0.0, false };
    cut.Open = true;
  }
  qCwStudioDocument doc = this->Controller->document();
  qCwStudioCutEditor::writeCut(doc.Pipeline.Steps[size_t(step)], cut, false);
  return this->Controller->commitDocument(
    (cut.Open ? tr("Open cut of %1") : tr("Close cut of %1")).arg(this->Controller->partName(part)),
    doc);
}

bool qCwStudioWindow::setBevel(int degrees)
{
  this->storeCamera();
  const cw::CameraParameters& cam = this->Controller->camera();
  std::array<double, 3> view{ { cam.Position[0] - cam.FocalPoint[0],
    cam.Position[1] - cam.FocalPoint[1], cam.Position[2] - cam.FocalPoint[2] } };
  const double len = std::sqrt(view[0] * view[0] + view[1] * view[1] + view[2] * view[2]);
  for (double& x : view)
  {
    x /= len > 0 ? len : 1.0;
  }
  qCwStudioDocument doc = this->Controller->document();
  const std::vector<std::string> selected = this->selectedPartNames();
  const std::vector<int> steps = cw::BevelSteps(doc.Pipeline.Steps, selected);
  if (cw::SetBevel(doc.Pipeline.Steps, steps, degrees, view) == 0)
  {
    return false;
  }
  return this->Controller->commitDocument(selected.empty()
      ? tr("Bevel %1 degrees").arg(degrees)
      : tr("Bevel %1 degrees (%n selected cut(s))", nullptr, int(steps.size())).arg(degrees),
    doc);
}

std::vector<std::string> qCwStudioWindow::selectedPartNames() const
{
  std::vector<std::string> out;
  for (unsigned int i : this->PartTree->selectedParts())
  {
    if (i < this->Controller->partCount())
    {
      out.push_back(this->Controller->partName(i).toStdString());
    }
  }
  return out;
}

void qCwStudioWindow::refreshBevel()
{
  if (!this->BevelSlider || !this->BevelScope)
  {
    return;
  }
  const std::vector<std::string> selected = this->selectedPartNames();
  const auto& steps = this->Controller->pipeline().Steps;
  const std::vector<int> which = cw::BevelSteps(steps, selected);
  if (selected.empty())
  {
    this->BevelScope->setText(tr(" all cuts"));
  }
  else if (which.empty())
  {
    this->BevelScope->setText(tr(" no cut of the selected part(s)"));
  }
  else
  {
    this->BevelScope->setText(tr(" %n selected cut(s)", nullptr, int(which.size())));
  }
  this->BevelSlider->setEnabled(!which.empty() || selected.empty());
  if (!which.empty())
  {
    const cw::PipelineStep& s = steps[size_t(which.front())];
    const auto b = s.Parameters.find("bevel");
    QSignalBlocker block(this->BevelSlider);
    this->BevelSlider->setValue(b != s.Parameters.end() ? int(b->second.Number) : 0);
  }
}

bool qCwStudioWindow::exposeTargets()
{
  this->storeCamera();
  const int* size = this->RenderWindow->GetSize();
  if (!this->Exposer->start(this->Controller->camera(), size[0], size[1]))
  {
    return false;
  }
  this->ExposeButton->setEnabled(false);
  this->Progress->setRange(0, 0); // the solver reports no fractions: busy
  this->Progress->show();
  this->CancelButton->show();
  return true;
}

int qCwStudioWindow::selectedGroup() const
{
  return this->Controller->sourceModel() ? this->PartTree->currentGroup() : -1;
}

bool qCwStudioWindow::exposeSelectedGroup()
{
  qCwStudioController* c = this->Controller;
  const int node = this->selectedGroup();
  if (node < 0)
  {
    c->reportError(tr("Expose group"), tr("Select a group in the Parts tree first."));
    return false;
  }
  QStringList names;
  for (int i : cw::GroupParts(c->sourceModel(), node))
  {
    names << c->partName(static_cast<unsigned int>(i));
  }
  std::vector<std::string> now;
  for (const QString& n : names)
  {
    now.push_back(n.toStdString());
  }
  if (c->pipeline().View.Targets != now && !c->setTargets(names))
  {
    return false;
  }
  return this->exposeTargets();
}

bool qCwStudioWindow::writeStudyGuideTo(const QString& dir, int width, int height)
{
  qCwStudioController* c = this->Controller;
  std::vector<int> parts, groups;
  if (c->sourceModel())
  {
    for (const std::string& t : c->pipeline().View.Targets)
    {
      const int i = cw::FindPart(c->sourceModel(), t);
      if (i >= 0)
      {
        parts.push_back(i);
      }
    }
  }
  if (this->selectedGroup() >= 0)
  {
    groups.push_back(this->selectedGroup());
  }
  // On the GUI thread (its pictures are rendered offscreen as Export image's are), behind a
  // window-modal progress dialog; Cancel is seen between entries and stops the next Expose.
  QProgressDialog dialog(tr("Writing the study guide..."), tr("Cancel"), 0, 1, this);
  dialog.setObjectName("studyGuideProgress");
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(0);
  dialog.setValue(0);
  cw::CancelFlag cancel;
  connect(&dialog, &QProgressDialog::canceled, this, [&cancel]() { cancel.Cancel(); });
  QCoreApplication::processEvents();
  cwcli::GuideSummary summary;
  const bool ok = c->writeStudyGuide(
    dir, parts, groups, width, height, &cancel,
    [&dialog](int done, int count, const QString& what)
    {
      dialog.setMaximum(count);
      dialog.setValue(done);
      dialog.setLabelText(what);
      QCoreApplication::processEvents();
    },
    &summary);
  dialog.reset();
  if (ok)
  {
    this->statusBar()->showMessage(tr("Study guide: %1 entries (%2 made, %3 unchanged) in %4")
                                     .arg(summary.Entries)
                                     .arg(summary.Made)
                                     .arg(summary.Kept)
                                     .arg(QString::fromStdString(summary.Index)),
      10000);
  }
  return ok;
}

void qCwStudioWindow::applyControllerCamera()
{
  cw::ApplyCamera(this->Renderer, this->Controller->camera(), 0, 0);
  if (this->Opening)
  {
    // A new document: its sceneChanged follows and rebuilds (openFile makes sure one does).
    this->CameraRebuildPending = true;
    return;
  }
  this->rebuildScene();
}

std::vector<qCwStudioWindow::CachedActor> qCwStudioWindow::planActors(
  vtkPartitionedDataSetCollection* shown)
{
  const unsigned int n = cw::GetNumberOfParts(shown);
  std::vector<MeshKey> keys(n);
  std::set<MeshKey> next;
  for (unsigned int i = 0; i < n; ++i)
  {
    if (vtkPolyData* mesh = cw::GetPartMesh(shown, i))
    {
      keys[i] = MeshKey{ mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips() };
      next.insert(keys[i]);
    }
  }
  // The cached actors whose mesh leaves the scene, by part.
  std::map<std::string, CachedActor> spare;
  for (const auto& [key, entry] : this->ActorCache)
  {
    if (!next.count(key) && !entry.Part.empty())
    {
      spare.emplace(entry.Part, entry);
    }
  }
  std::vector<CachedActor> plan(n);
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(shown, i);
    if (!mesh)
    {
      continue;
    }
    const std::string name = cw::GetPartName(shown, i);
    const auto found = this->ActorCache.find(keys[i]);
    if (found != this->ActorCache.end())
    {
      plan[i] = found->second;
      plan[i].Part = name;
      continue;
    }
    const auto old = spare.find(name);
    if (old != spare.end())
    {
      // Its full-resolution mapper (the actor may draw its LOD copy's now) and the normals
      // filter MakePartActor put before it: only the filter's input changes.
      vtkActor* actor = old->second.Actor;
      const auto slot = this->LodSlots.find(actor);
      vtkMapper* full = slot != this->LodSlots.end() && slot->second.Full ? slot->second.Full.Get()
                                                                          : actor->GetMapper();
      auto* normals = vtkPolyDataNormals::SafeDownCast(full ? full->GetInputAlgorithm() : nullptr);
      if (normals)
      {
        normals->SetInputData(mesh);
        plan[i] = CachedActor{ mesh, actor, name };
        spare.erase(old);
        continue;
      }
    }
    plan[i] = CachedActor{ mesh, cw::MakePartActor(mesh), name };
  }
  return plan;
}

void qCwStudioWindow::rebuildScene()
{
  ++this->Rebuilds;
  this->CameraRebuildPending = false;
  qCwStudioController* c = this->Controller;
  std::vector<CachedActor> plan; // the plain style's actors, by part
  {
    // Off the renderer, but the cached part actors that the new scene draws again keep their
    // graphics resources (RemoveAllViewProps would release them: every rebuild, a drag frame
    // included, re-uploaded every mesh). Everything else releases them now.
    std::set<vtkProp*> reused;
    vtkPartitionedDataSetCollection* next = c->shownModel();
    const bool plain = next && !cw::PipelineStyle(c->pipeline().View, next).Illustrative;
    if (plain)
    {
      plan = this->planActors(next);
      for (const CachedActor& a : plan)
      {
        reused.insert(a.Actor);
      }
    }
    vtkPropCollection* props = this->Renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      // Illustrative actors the next scene may draw again: the cache's Sweep releases the rest.
      if (!reused.count(prop) && (plain || !this->IllustrationActors.Holds(prop)))
      {
        prop->ReleaseGraphicsResources(this->RenderWindow);
      }
      prop->RemoveConsumer(this->Renderer);
    }
    props->RemoveAllItems();
    this->Renderer->Modified();
  }
  // The illustrative pass stays while the style does (its buffers and shaders: a drag frame
  // made them all again); otherwise it goes with its resources.
  vtkSmartPointer<vtkCwIllustrationPass> keptPass;
  if (vtkRenderPass* pass = this->Renderer->GetPass())
  {
    vtkPartitionedDataSetCollection* next = c->shownModel();
    if (next && cw::PipelineStyle(c->pipeline().View, next).Illustrative)
    {
      keptPass = vtkCwIllustrationPass::SafeDownCast(pass);
    }
    if (!keptPass)
    {
      pass->ReleaseGraphicsResources(this->RenderWindow);
      this->Renderer->SetPass(nullptr);
    }
  }
  this->PartActors = 0;
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  if (!shown)
  {
    this->Style->DeferCameraRender = false;
    this->View->renderWindow()->Render();
    return;
  }
  const cw::IllustrationStyle style = cw::PipelineStyle(c->pipeline().View, shown);
  std::vector<std::pair<vtkActor*, vtkPolyData*>> drawn; // what the level of detail may swap
  // The same scene set-up as cw::RenderIllustration, so that the view and the headless render
  // of the same pipeline draw the same pixels.
  if (style.Illustrative)
  {
    // Actors kept by mesh: a drag frame splits and shades the dragged part's only.
    cw::AddIllustrationActors(this->Renderer, shown, style, &this->IllustrationActors);
    this->IllustrationActors.Sweep(this->RenderWindow);
    // Parts with cut faces are drawn in full while interacting (a copy's caps would fight
    // with the cut actor's); the dragged part is small already (re-cut from its copy).
    for (const auto& [key, e] : this->IllustrationActors.Entries)
    {
      if (!e.Cut)
      {
        drawn.emplace_back(e.Outer, e.Mesh);
      }
    }
    if (keptPass)
    {
      keptPass->SetStyle(style);
      keptPass->SetFeatureScale(cw::ModelFeatureScale(shown)); // as the headless render
    }
    else
    {
      cw::InstallIllustrationPass(this->Renderer, style, shown);
    }
  }
  else
  {
    this->IllustrationActors.Sweep(this->RenderWindow); // none drawn now
    // cw::AddModelActors, with the actors (and their normals) kept between rebuilds for the
    // meshes that did not change: hiding a part or recolouring one rebuilds nothing else.
    std::map<MeshKey, CachedActor> kept;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(shown) && i < plan.size(); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(shown, i);
      const CachedActor& entry = plan[i];
      if (!mesh || !entry.Actor)
      {
        continue;
      }
      const MeshKey key{ mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips() };
      double rgb[3];
      if (!cw::GetPartColor(shown, i, rgb))
      {
        const auto c = cw::PaletteColor(i);
        std::copy(c.begin(), c.end(), rgb);
      }
      entry.Actor->GetProperty()->SetColor(rgb);
      entry.Actor->GetProperty()->SetOpacity(1.0);
      this->Renderer->AddActor(entry.Actor);
      kept[key] = entry;
      drawn.emplace_back(entry.Actor, mesh);
    }
    this->ActorCache = std::move(kept);
  }
  {
    this->ShownTriangles = 0;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(shown); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(shown, i);
      this->ShownTriangles += mesh ? mesh->GetNumberOfCells() : 0;
    }
    if (!this->Interacting)
    {
      this->SourceTriangles = 0;
      vtkPartitionedDataSetCollection* source = c->sourceModel();
      for (unsigned int i = 0; source && i < cw::GetNumberOfParts(source); ++i)
      {
        vtkPolyData* mesh = cw::GetPartMesh(source, i);
        this->SourceTriangles += mesh ? mesh->GetNumberOfCells() : 0;
      }
      if (!this->LodRequestQueued)
      {
        // After the frame is drawn: the first frame of an open does not wait for the copies.
        this->LodRequestQueued = true;
        QTimer::singleShot(0, this, [this]() { this->requestLods(); });
      }
    }
    this->setLodActors(drawn);
    this->updateLod(false);
  }
  this->PartActors = this->Renderer->GetActors()->GetNumberOfItems();
  if (this->ShowMappings->isChecked() && c->rig())
  {
    vtkActorCollection* actors = this->Renderer->GetActors();
    actors->InitTraversal();
    while (vtkActor* a = actors->GetNextActor())
    {
      a->GetProperty()->SetOpacity(cw::RigOverlayStyle().ModelOpacity);
    }
    cw::AddRigActors(this->Renderer, *c->rig());
  }
  // New parts' normals on both cores (issue 7: half of opening the knee atlas), before the
  // bounds below and the render would compute them one after the other on this thread.
  cw::UpdatePartNormals(this->Renderer);
  this->SeeThrough = nullptr; // every actor's opacity was set above
  this->updateSeeThrough(false);
  this->storeCamera();
  this->resetClippingRange(shown);
  this->LabelProps.clear(); // removed with the other props above
  this->Style->DeferCameraRender = this->overlaysFollowCamera();
  this->relayoutLabels();
  this->View->renderWindow()->Render();
  this->View->update();
}

void qCwStudioWindow::updateSeeThrough(bool render)
{
  vtkActor* edited = nullptr;
  const int part = this->MappingEditor->part();
  if (this->MappingEditor->isActive() && part >= 0 &&
    unsigned(part) < this->Controller->partCount())
  {
    // The plain style's actor of the part (the illustrative style draws its own passes).
    const std::string name = this->Controller->partName(unsigned(part)).toStdString();
    for (const auto& [key, entry] : this->ActorCache)
    {
      if (entry.Part == name && this->Renderer->HasViewProp(entry.Actor))
      {
        edited = entry.Actor;
      }
    }
  }
  if (edited == this->SeeThrough)
  {
    return;
  }
  if (this->SeeThrough)
  {
    this->SeeThrough->GetProperty()->SetOpacity(this->SeeThroughWas);
  }
  this->SeeThrough = edited;
  if (edited)
  {
    this->SeeThroughWas = edited->GetProperty()->GetOpacity();
    edited->GetProperty()->SetOpacity(EditedPartOpacity);
  }
  if (render)
  {
    this->View->renderWindow()->Render();
    this->View->update();
  }
}

void qCwStudioWindow::resetClippingRange(vtkPartitionedDataSetCollection* shown)
{
  if (!this->Interacting || this->ShowMappings->isChecked())
  {
    this->Renderer->ResetCameraClippingRange();
    return;
  }
  // A gesture (a Cut-tool drag re-cuts a part every frame): the camera stands still, so the
  // range only has to hold the scene, and the meshes' own bounds (cached by VTK until a mesh
  // changes) say where it is, without asking every actor's mapper pipeline for its bounds
  // (ComputeVisiblePropBounds: 6 M instructions a frame on the knee atlas). The uncut parts
  // count too: a part whose cut closes during the drag grows back to its whole mesh.
  double all[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkPartitionedDataSetCollection* model : { shown, this->Controller->sourceModel() })
  {
    for (unsigned int i = 0; model && i < cw::GetNumberOfParts(model); ++i)
    {
      vtkPolyData* mesh = cw::GetPartMesh(model, i);
      if (!mesh || mesh->GetNumberOfPoints() == 0)
      {
        continue;
      }
      const double* b = mesh->GetBounds();
      for (int k = 0; k < 3; ++k)
      {
        all[2 * k] = std::min(all[2 * k], b[2 * k]);
        all[2 * k + 1] = std::max(all[2 * k + 1], b[2 * k + 1]);
      }
    }
  }
  if (all[0] > all[1])
  {
    this->Renderer->ResetCameraClippingRange();
    return;
  }
  this->Renderer->ResetCameraClippingRange(all);
}

vtkSmartPointer<vtkImageData> qCwStudioWindow::grabView()
{
  const QImage img = this->View->grabFramebuffer().convertToFormat(QImage::Format_RGB888);
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(img.width(), img.height(), 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < img.height(); ++y)
  {
    // VTK images start at the bottom row.
    std::memcpy(dst + size_t(y) * img.width() * 3, img.constScanLine(img.height() - 1 - y),
      size_t(img.width()) * 3);
  }
  return image;
}

bool qCwStudioWindow::savePipelineTo(const QString& path)
{
  this->storeCamera();
  const qreal r = this->View->devicePixelRatioF();
  return this->Controller->savePipeline(
    path, int(this->View->width() * r), int(this->View->height() * r));
}

bool qCwStudioWindow::exportImageTo(const QString& path)
{
  this->storeCamera();
  const qreal r = this->View->devicePixelRatioF();
  return this->Controller->exportImage(
    path, int(this->View->width() * r), int(this->View->height() * r));
}

bool qCwStudioWindow::openFile(const QString& path)
{
  // The controller announces a new document with cameraChanged, then sceneChanged: the
  // camera is applied at once and the scene rebuilt (and drawn) once, by sceneChanged — the
  // knee atlas's first frame was drawn twice (issue 7). A camera left without its rebuild
  // (an open that stopped between the two) gets it below.
  this->Opening = true;
  this->CameraRebuildPending = false;
  bool ok = false;
  if (QFileInfo(path).suffix().toLower() == "json")
  {
    QFile f(path);
    const QByteArray text = f.open(QIODevice::ReadOnly) ? f.read(1 << 20) : QByteArray();
    if (text.contains("\"@id\"") || text.contains("\"@type\""))
    {
      ok = this->Controller->openModel(path); // an Open Anatomy atlas (JSON-LD), issue 21
    }
    else if (text.contains("\"steps\"") || text.contains("\"source\""))
    {
      ok = this->Controller->loadPipeline(path);
    }
    else
    {
      ok = this->Controller->loadRig(path);
    }
  }
  else
  {
    ok = this->Controller->openModel(path);
  }
  this->Opening = false;
  if (this->CameraRebuildPending)
  {
    this->rebuildScene();
  }
  if (ok)
  {
    this->addRecentFile(QFileInfo(path).absoluteFilePath());
  }
  return ok;
}

void qCwStudioWindow::showError(const QString& title, const QString& message)
{
  this->statusBar()->showMessage(title + ": " + message, 15000);
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorDialog");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open(); // not exec(): never blocks the event loop
}

void qCwStudioWindow::showVtkError(const QString& message)
{
  this->showError(tr("VTK error"), message);
}

void qCwStudioWindow::onRigProgress(int done, int total)
{
  this->Progress->setRange(0, total);
  this->Progress->setValue(done);
  this->Progress->show();
  this->CancelButton->show();
  this->statusBar()->showMessage(tr("Rigging part %1 of %2...").arg(done + 1).arg(total));
}

void qCwStudioWindow::onRigFinished(bool)
{
  this->Progress->hide();
  this->CancelButton->hide();
}

QStringList qCwStudioWindow::recentFiles() const
{
  return QSettings().value("recentFiles").toStringList();
}

void qCwStudioWindow::addRecentFile(const QString& path)
{
  QStringList list = this->recentFiles();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > MaxRecent)
  {
    list.removeLast();
  }
  QSettings().setValue("recentFiles", list);
  this->refreshRecentMenu();
}

void qCwStudioWindow::refreshRecentMenu()
{
  this->RecentMenu->clear();
  for (const QString& path : this->recentFiles())
  {
    QAction* a = this->RecentMenu->addAction(QFileInfo(path).fileName());
    a->setToolTip(path);
    connect(a, &QAction::triggered, this, [this, path]() { this->openFile(path); });
  }
  this->RecentMenu->setEnabled(!this->RecentMenu->isEmpty());
}

void qCwStudioWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
  {
    event->acceptProposedAction();
  }
}

void qCwStudioWindow::dropEvent(QDropEvent* event)
{
  for (const QUrl& url : event->mimeData()->urls())
  {
    if (url.isLocalFile())
    {
      this->openFile(url.toLocalFile());
    }
  }
  event->acceptProposedAction();
}

void qCwStudioWindow::closeEvent(QCloseEvent* event)
{
  QSettings settings;
  settings.setValue("window/geometry", this->saveGeometry());
  settings.setValue("window/state", this->saveState());
  if (this->Controller->isRigging())
  {
    this->Controller->cancelAutoRig();
  }
  QMainWindow::closeEvent(event);
}

void qCwStudioWindow::setLodThreshold(int triangles)
{
  this->LodThreshold = std::max(1, triangles);
  QSettings().setValue("view/lodThreshold", this->LodThreshold);
  this->rebuildScene(); // the copies for the new targets are requested
}

bool qCwStudioWindow::lodActive() const
{
  return this->LodAction && this->LodAction->isChecked() &&
    this->ShownTriangles > this->LodThreshold;
}

vtkIdType qCwStudioWindow::lodTarget(vtkPolyData* mesh) const
{
  // The copies hold about half the threshold in all, each part its share of the model.
  const vtkIdType n = mesh ? mesh->GetNumberOfCells() : 0;
  const double share =
    0.5 * double(this->LodThreshold) / double(std::max<vtkIdType>(this->SourceTriangles, 1));
  const vtkIdType target = std::max<vtkIdType>(100, vtkIdType(double(n) * share));
  return n > 2 * target ? target : 0;
}

void qCwStudioWindow::setLodActors(const std::vector<std::pair<vtkActor*, vtkPolyData*>>& drawn)
{
  std::map<vtkActor*, LodSlot> next;
  for (const auto& [actor, mesh] : drawn)
  {
    auto found = this->LodSlots.find(actor);
    if (found != this->LodSlots.end() && found->second.Mesh == mesh)
    {
      next[actor] = found->second;
      this->LodSlots.erase(found);
      continue;
    }
    LodSlot slot;
    slot.Actor = actor;
    slot.Mesh = mesh;
    slot.Full = found != this->LodSlots.end() ? found->second.Full.Get() : actor->GetMapper();
    if (found != this->LodSlots.end())
    {
      if (found->second.LodMapper)
      {
        found->second.LodMapper->ReleaseGraphicsResources(this->RenderWindow);
      }
      this->LodSlots.erase(found);
    }
    next[actor] = slot;
  }
  // Actors no longer drawn: their full mapper back, both mappers' resources released.
  for (auto& [actor, slot] : this->LodSlots)
  {
    if (slot.Full && actor->GetMapper() != slot.Full)
    {
      actor->SetMapper(slot.Full);
    }
    for (vtkMapper* m : { slot.Full.Get(), slot.LodMapper.Get() })
    {
      if (m)
      {
        m->ReleaseGraphicsResources(this->RenderWindow);
      }
    }
  }
  this->LodSlots = std::move(next);
}

void qCwStudioWindow::updateLod(bool request)
{
  const bool active = this->lodActive();
  bool changed = false;
  for (auto& [actor, e] : this->LodSlots)
  {
    const vtkIdType target = active ? this->lodTarget(e.Mesh) : 0;
    vtkPolyData* lod = target > 0 ? this->Lod->copyOf(e.Mesh, target, request) : nullptr;
    if (lod != e.LodMesh)
    {
      if (e.LodMapper)
      {
        e.LodMapper->ReleaseGraphicsResources(this->RenderWindow);
      }
      e.LodMapper = nullptr;
      e.LodMesh = lod;
      if (lod)
      {
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(lod);
        mapper->ScalarVisibilityOff();
        e.LodMapper = mapper;
      }
    }
    vtkMapper* want = this->Interacting && e.LodMapper ? e.LodMapper.Get() : e.Full.Get();
    if (want && actor->GetMapper() != want)
    {
      actor->SetMapper(want);
      changed = true;
    }
  }
  if (changed)
  {
    this->Renderer->Modified();
  }
}

void qCwStudioWindow::finishLodCopies()
{
  this->requestLods();
  this->Lod->waitForIdle();
}

void qCwStudioWindow::requestLods()
{
  this->LodRequestQueued = false;
  if (this->Interacting || !this->lodActive())
  {
    return;
  }
  this->updateLod(true);
  // The uncut parts too: a Cut-tool drag re-cuts the dragged part's copy.
  vtkPartitionedDataSetCollection* source = this->Controller->sourceModel();
  for (unsigned int i = 0; source && i < cw::GetNumberOfParts(source); ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(source, i);
    const vtkIdType target = mesh ? this->lodTarget(mesh) : 0;
    if (target > 0)
    {
      this->Lod->request(mesh, target);
    }
  }
}

void qCwStudioWindow::setInteracting(bool on)
{
  if (this->Interacting == on)
  {
    return;
  }
  this->Interacting = on;
  this->updateLod(false);
}

long long qCwStudioWindow::drawnTriangles() const
{
  long long n = 0;
  vtkActorCollection* actors = this->Renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* a = actors->GetNextActor(it))
  {
    vtkMapper* m = a->GetMapper();
    if (m && a->GetVisibility())
    {
      m->Update();
      if (vtkDataSet* d = m->GetInputAsDataSet())
      {
        n += d->GetNumberOfCells();
      }
    }
  }
  return n;
}
