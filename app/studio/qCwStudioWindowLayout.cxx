// How qCwStudioWindow is laid out: its menus and the Tools toolbar (File, Edit, View, Rig; the
// Cut tool, the inset constraints, layer mode, Expose from, the bevel slider) and its docks
// (Parts, Pipeline, Views, Targets: the widgets of widgets/qt), with their objectNames (the GUI
// tests and the saved window state find them by name), their sizes (the GUI tests depend on
// the view's width) and what each one triggers. The rest of the window is in
// qCwStudioWindow.cxx.
#include "qCwStudioWindow.h"

#include "cwFilterRegistry.h"
#include "cwModelRenderer.h"
#include "qCwPartTreeWidget.h"
#include "qCwPipelineBrowserWidget.h"
#include "qCwRecentFiles.h"
#include "qCwSavedViewsWidget.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioCutTool.h"
#include "qCwStudioExposer.h"
#include "qCwStudioMappingEditor.h"
#include "qCwStudioWindowSketcher.h"
#include "qCwTargetListWidget.h"

#include <QAction>
#include <QActionGroup>
#include <QColorDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>

namespace
{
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
  QMenu* recent = file->addMenu(tr("Open &recent"));
  recent->setObjectName("menuRecent");
  this->Recent = new qCwRecentFiles(recent, this);
  connect(this->Recent, &qCwRecentFiles::openRequested, this, &qCwStudioWindow::openFile);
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
  connect(this->ShowMappings, &QAction::toggled, this,
    [this](bool on)
    {
      this->Scene->setShowMappings(on);
      this->rebuildScene();
    });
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
  this->Scene->setLodEnabled(this->LodAction->isChecked());
  this->LodAction->setToolTip(tr("Above the threshold, camera and cut drags draw decimated "
                                 "copies of the parts; the full meshes on release"));
  connect(this->LodAction, &QAction::toggled, this,
    [this](bool on)
    {
      QSettings().setValue("view/lod", on);
      this->Scene->setLodEnabled(on);
      this->rebuildScene(); // the copies are requested (the uncut parts' too)
    });
  connect(add(view, "actionLodThreshold", tr("Level of detail &threshold...")), &QAction::triggered,
    this,
    [this]()
    {
      bool ok = false;
      const int t = QInputDialog::getInt(this, tr("Level of detail"),
        tr("Draw decimated copies while interacting above this many triangles:"),
        this->Scene->lodThreshold(), 1000, 100000000, 10000, &ok);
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
      this->Cuts->setEnabled(on);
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
  auto* views = new qCwSavedViewsWidget(this);
  this->Views = views;
  connect(views, &qCwSavedViewsWidget::saveViewRequested, this,
    [this, c, views](const QString& name)
    {
      this->storeCamera();
      if (c->saveView(name))
      {
        views->clearName();
      }
    });
  connect(views, &qCwSavedViewsWidget::viewActivated, c, &qCwStudioController::showView);
  auto* viewDock = new QDockWidget(tr("Views"), this);
  viewDock->setObjectName("dockViews");
  viewDock->setWidget(views);
  this->addDockWidget(Qt::LeftDockWidgetArea, viewDock);
  // Targets (section 7.2): the parts to expose, found by a filter box; checked = target.
  auto* targets = new qCwTargetListWidget(this);
  this->Targets = targets;
  connect(targets, &qCwTargetListWidget::exposeRequested, this, &qCwStudioWindow::exposeTargets);
  connect(targets, &qCwTargetListWidget::targetsChanged, c, &qCwStudioController::setTargets);
  auto* targetDock = new QDockWidget(tr("Targets"), this);
  targetDock->setObjectName("dockTargets");
  targetDock->setWidget(targets);
  this->addDockWidget(Qt::RightDockWidgetArea, targetDock);
  this->tabifyDockWidget(pipeDock, targetDock);
  pipeDock->raise();

  this->resizeDocks({ parts, pipeDock }, { 380, 340 }, Qt::Horizontal);
  this->resizeDocks({ parts, viewDock }, { 560, 200 }, Qt::Vertical);
}
