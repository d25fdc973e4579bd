// GUI tests of the level of detail while interacting (issue 7; qCwStudioLod): the real main
// window under the private Xvfb, the knee sample (72k triangles) with the threshold set below
// it. A Cut-tool drag and a camera orbit with the level of detail draw the decimated copies
// (fewer triangles than the threshold) while the mouse moves, and end in exactly the picture and
// the document the same gestures give without it; the setting is remembered.
#include "cwDisplay.h"
#include "cwGuiTestFixture.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwTestUtil.h"
#include "qCwStudioCutEditor.h"
#include "qCwStudioLod.h"
#include "qCwStudioWindow.h"

#include <QAction>
#include <QApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QTest>
#include <QUndoStack>
#include <QWheelEvent>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkImageData.h>
#include <vtkMapper.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <unistd.h>

namespace
{

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/gui";
const char* TibiaName = "Model_96_tibia";
constexpr int Threshold = 20000;

/// Pixels (RGB) that differ at all.
long DifferentPixels(vtkImageData* a, vtkImageData* b)
{
  return cwtest::DifferentPixels(a, b, 0);
}

class StudioLod : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    // A rig of the tibia alone (a rig may cover some parts): fast, and all the drag needs.
    std::filesystem::create_directories(OutputDir);
    RigFile = OutputDir + "/knee-sample-lod.rig.json";
    auto knee = cw::ReadModel(Knee);
    const int tibia = cw::FindPart(knee, TibiaName);
    cw::RawPart p;
    p.Name = TibiaName;
    p.Mesh = cw::GetPartMesh(knee, unsigned(tibia));
    cw::WriteRig(cw::RigModel(cw::BuildModel({ p }), Knee), RigFile);
  }

  void SetUp() override { this->Open(); }

  void Open()
  {
    this->Window = std::make_unique<qCwStudioWindow>();
    this->Window->resize(900, 650);
    this->Window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(this->Window.get()));
    ASSERT_TRUE(this->Window->openFile(QString::fromStdString(Knee)));
    ASSERT_TRUE(this->Window->openFile(QString::fromStdString(RigFile)));
    QCoreApplication::processEvents();
  }

  void TearDown() override
  {
    if (this->Window)
    {
      this->Window->close();
      this->Window.reset();
    }
    QCoreApplication::processEvents();
  }

  void SetLod(bool on)
  {
    this->Window->lodAction()->setChecked(on);
    this->Window->setLodThreshold(Threshold);
    this->Window->finishLodCopies();
    QCoreApplication::processEvents();
  }

  /// A pixel of the drawn tibia near the middle of its drawn pixels (Qt coordinates).
  QPoint TibiaPixel()
  {
    qCwStudioController* c = this->Window->controller();
    const int* size = this->Window->renderWindow()->GetSize();
    cw::RenderOptions o;
    o.Width = size[0];
    o.Height = size[1];
    o.Camera = c->camera();
    const cw::PartIdImage ids = cw::RenderPartIds(c->shownModel(), o);
    const int tibia = cw::FindPart(c->shownModel(), TibiaName);
    std::vector<std::pair<int, int>> pixels;
    for (int y = 0; y < ids.Height; y += 2)
    {
      for (int x = 0; x < ids.Width; x += 2)
      {
        if (ids.At(x, y) == tibia)
        {
          pixels.emplace_back(x, y);
        }
      }
    }
    EXPECT_GT(pixels.size(), 50u);
    if (pixels.empty())
    {
      return QPoint();
    }
    const auto [x, y] = pixels[pixels.size() / 2];
    const qreal dpr = this->Window->view()->devicePixelRatioF();
    return QPoint(int(x / dpr), int((ids.Height - 1 - y) / dpr));
  }

  /// Press at a, four moves to a + delta, release; triangles drawn at the last move.
  long long Drag(QPoint a, QPoint delta, Qt::MouseButton button = Qt::LeftButton)
  {
    QWidget* view = this->Window->view();
    QTest::mousePress(view, button, Qt::NoModifier, a);
    long long drawn = -1;
    for (int k = 1; k <= 4; ++k)
    {
      cwtest::MoveMouse(view, a + delta * k / 4, button);
      EXPECT_TRUE(this->Window->isInteracting());
      drawn = this->Window->drawnTriangles();
    }
    qCwStudioCutEditor* editor = this->Window->cutEditor();
    QSignalSpy landed(editor, &qCwStudioCutEditor::exactLanded);
    QTest::mouseRelease(view, button, Qt::NoModifier, a + delta);
    QCoreApplication::processEvents();
    EXPECT_FALSE(this->Window->isInteracting());
    // The exact cut runs on a worker after the release: the still picture is the one it lands.
    while (editor->exactPending())
    {
      if (!landed.wait(60000))
      {
        ADD_FAILURE() << "the exact cut did not land";
        break;
      }
    }
    QCoreApplication::processEvents();
    return drawn;
  }

  /// The tibia's cut step, closed at u1 = 0.5 of the whole range.
  void CutTibia()
  {
    qCwStudioController* c = this->Window->controller();
    ASSERT_TRUE(c->addStep("cut", -1, { TibiaName })) << c->lastError().toStdString();
    ASSERT_TRUE(c->setStepParameter(0, "u1", cw::PipelineValue::FromNumber(0.5)));
    QCoreApplication::processEvents();
  }

  static std::string RigFile;
  std::unique_ptr<qCwStudioWindow> Window;
};

std::string StudioLod::RigFile;

} // namespace

TEST_F(StudioLod, CutDragWithLodEndsInThePictureOfTheDragWithout)
{
  qCwStudioController* c = this->Window->controller();
  this->CutTibia();
  this->SetLod(true);
  ASSERT_TRUE(this->Window->lodActive());
  const long long full = this->Window->drawnTriangles();
  ASSERT_GT(full, Threshold);
  this->Window->cutToolAction()->setChecked(true);
  const QPoint a = this->TibiaPixel();
  const QPoint delta(40, 30);
  const int undo = c->undoStack()->count();

  // With the level of detail: the copies (and the tibia re-cut from its copy) while moving.
  const long long drawn = this->Drag(a, delta);
  EXPECT_GT(drawn, 0);
  EXPECT_LT(drawn, Threshold);
  ASSERT_EQ(c->undoStack()->count(), undo + 1) << "the drag changed no cut";
  const auto withLod = this->Window->grabView();
  const auto stepsWithLod = c->pipeline().Steps;
  EXPECT_GT(this->Window->drawnTriangles(), Threshold); // the still scene: full resolution

  // The same gesture without it.
  c->undoStack()->undo();
  QCoreApplication::processEvents();
  this->SetLod(false);
  EXPECT_FALSE(this->Window->lodActive());
  const long long drawnFull = this->Drag(a, delta);
  EXPECT_GT(drawnFull, Threshold);
  ASSERT_EQ(c->undoStack()->count(), undo + 1);
  EXPECT_TRUE(c->pipeline().Steps == stepsWithLod);
  const auto without = this->Window->grabView();
  EXPECT_EQ(DifferentPixels(withLod, without), 0);
  std::filesystem::create_directories(OutputDir);
  EXPECT_TRUE(this->Window->grab().save(QString::fromStdString(OutputDir + "/40-lod-drag.png")));
}

TEST_F(StudioLod, CopiesHaveFewerTrianglesThanTheThreshold)
{
  this->SetLod(true);
  qCwStudioController* c = this->Window->controller();
  vtkPartitionedDataSetCollection* shown = c->shownModel();
  long long all = 0, copies = 0;
  int decimated = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(shown); ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(shown, i);
    all += mesh->GetNumberOfCells();
    // The copy the view made for this part (the target the window chose), if any.
    const vtkIdType target = this->Window->lodTarget(mesh);
    vtkPolyData* copy = target > 0 ? this->Window->lod()->copyOf(mesh, target, false) : nullptr;
    copies += copy ? copy->GetNumberOfCells() : mesh->GetNumberOfCells();
    if (copy)
    {
      ++decimated;
      EXPECT_LT(copy->GetNumberOfCells(), mesh->GetNumberOfCells()) << cw::GetPartName(shown, i);
      EXPECT_GT(copy->GetNumberOfCells(), 0) << cw::GetPartName(shown, i);
      EXPECT_TRUE(copy->GetPointData()->GetNormals()) << "the view's normals";
    }
  }
  EXPECT_GT(all, Threshold);
  EXPECT_EQ(decimated, int(cw::GetNumberOfParts(shown)));
  EXPECT_LT(copies, Threshold);
  this->Window->setInteracting(true);
  EXPECT_EQ(this->Window->drawnTriangles(), copies);
  this->Window->setInteracting(false);
  EXPECT_EQ(this->Window->drawnTriangles(), all);

  // The worker's function on its own: about the target, never more than the mesh.
  vtkPolyData* tibia = cw::GetPartMesh(c->sourceModel(), unsigned(cw::FindPart(shown, TibiaName)));
  const auto small = cw::DecimateForLod(tibia, 1000);
  EXPECT_LE(small->GetNumberOfCells(), 1250);
  EXPECT_GE(small->GetNumberOfCells(), 300);
  EXPECT_EQ(cw::DecimateForLod(tibia, 1000000)->GetNumberOfCells(), tibia->GetNumberOfCells());
}

TEST_F(StudioLod, OrbitWithLodEndsInTheFullPicture)
{
  this->SetLod(true);
  QWidget* view = this->Window->view();
  const QPoint centre(view->width() / 2, view->height() / 2);
  const auto start = this->Window->controller()->camera();
  EXPECT_LT(this->Drag(centre, QPoint(60, 20)), Threshold);
  const auto moved = this->Window->controller()->camera();
  EXPECT_NE(moved.Position, start.Position) << "the orbit moved the camera";
  const auto withLod = this->Window->grabView();
  // The same camera drawn with the level of detail off: the very same picture.
  this->SetLod(false);
  this->Window->rebuildSceneNow();
  EXPECT_EQ(this->Window->controller()->camera().Position, moved.Position);
  EXPECT_EQ(DifferentPixels(withLod, this->Window->grabView()), 0);
  // A wheel step draws one frame, in full.
  this->SetLod(true);
  cwtest::MoveMouse(view, centre, Qt::NoButton);
  QWheelEvent wheel(QPointF(centre), QPointF(view->mapToGlobal(centre)), QPoint(), QPoint(0, 120),
    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  EXPECT_FALSE(this->Window->isInteracting());
  EXPECT_GT(this->Window->drawnTriangles(), Threshold);
}

TEST_F(StudioLod, IllustrativeDragRebuildsOnlyTheDraggedPartsActors)
{
  qCwStudioController* c = this->Window->controller();
  this->CutTibia();
  ASSERT_TRUE(c->setIllustrative(true));
  this->SetLod(false);
  QCoreApplication::processEvents();
  auto actors = [this]()
  {
    std::set<vtkActor*> out;
    vtkActorCollection* all = this->Window->renderer()->GetActors();
    vtkCollectionSimpleIterator it;
    all->InitTraversal(it);
    while (vtkActor* a = all->GetNextActor(it))
    {
      out.insert(a);
    }
    return out;
  };
  const std::set<vtkActor*> still = actors();
  this->Window->cutToolAction()->setChecked(true);
  QWidget* view = this->Window->view();
  const QPoint a = this->TibiaPixel();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, a);
  int changed = 0;
  for (int k = 1; k <= 3; ++k)
  {
    cwtest::MoveMouse(view, a + QPoint(12 * k, 9 * k), Qt::LeftButton);
    const std::set<vtkActor*> now = actors();
    EXPECT_EQ(now.size(), still.size());
    // The tibia's outer and cut actors only.
    long fresh = 0;
    for (vtkActor* x : now)
    {
      fresh += still.count(x) == 0;
    }
    EXPECT_LE(fresh, 2) << "move " << k;
    changed += fresh > 0;
  }
  EXPECT_GT(changed, 0) << "no move re-cut the tibia";
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, a + QPoint(36, 27));
  QCoreApplication::processEvents();
}

TEST_F(StudioLod, PlainDragKeepsEveryActorAndSwapsTheDraggedPartsMesh)
{
  // A plain-style drag frame re-cuts the tibia: its actor (mapper, shaders, buffers) stays and
  // only its normals filter's input changes; no other actor is made again.
  this->CutTibia();
  this->SetLod(true);
  QCoreApplication::processEvents();
  auto actors = [this]()
  {
    std::map<vtkActor*, vtkDataObject*> out; // actor, its full mapper's input mesh
    vtkActorCollection* all = this->Window->renderer()->GetActors();
    vtkCollectionSimpleIterator it;
    all->InitTraversal(it);
    while (vtkActor* a = all->GetNextActor(it))
    {
      vtkAlgorithm* normals = a->GetMapper()->GetInputAlgorithm();
      out[a] = normals && normals->GetNumberOfInputPorts() > 0 ? normals->GetInputDataObject(0, 0)
                                                               : nullptr;
    }
    return out;
  };
  this->Window->cutToolAction()->setChecked(true);
  QWidget* view = this->Window->view();
  const QPoint a = this->TibiaPixel();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, a);
  QCoreApplication::processEvents();
  const auto still = actors();
  int swapped = 0;
  for (int k = 1; k <= 3; ++k)
  {
    QTest::mouseMove(view, a + QPoint(12 * k, 9 * k));
    const auto now = actors();
    ASSERT_EQ(now.size(), still.size());
    int inputs = 0;
    for (const auto& [actor, input] : now)
    {
      ASSERT_TRUE(still.count(actor)) << "a new actor on move " << k;
      inputs += still.at(actor) != input;
    }
    EXPECT_LE(inputs, 1) << "move " << k << ": only the tibia's mesh changes";
    swapped += inputs;
  }
  EXPECT_GT(swapped, 0) << "no move re-cut the tibia";
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, a + QPoint(36, 27));
  QCoreApplication::processEvents();
}

TEST_F(StudioLod, CutDragRendersOncePerMove)
{
  // Every drag move emits sceneChanged after the window drew the frame; a slot that renders
  // again unconditionally (the Modeling dock's overlays in session 4, the window sketcher's in
  // session 5) doubles the frame time. At most one frame a move, and the drag draws.
  this->CutTibia();
  this->SetLod(true);
  QCoreApplication::processEvents();
  int renders = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&renders);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  this->Window->cutToolAction()->setChecked(true);
  QWidget* view = this->Window->view();
  const QPoint a = this->TibiaPixel();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, a);
  QCoreApplication::processEvents();
  this->Window->renderWindow()->AddObserver(vtkCommand::EndEvent, count);
  int total = 0;
  for (int k = 1; k <= 4; ++k)
  {
    const int before = renders;
    cwtest::MoveMouse(view, a + QPoint(12 * k, 9 * k), Qt::LeftButton);
    EXPECT_LE(renders - before, 1) << "move " << k;
    total += renders - before;
  }
  EXPECT_GT(total, 0) << "no move drew";
  this->Window->renderWindow()->RemoveObserver(count);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, a + QPoint(48, 36));
  QCoreApplication::processEvents();
}

TEST_F(StudioLod, LabelledOrbitRendersOncePerMove)
{
  qCwStudioController* c = this->Window->controller();
  ASSERT_TRUE(c->setLabels(true));
  QCoreApplication::processEvents();
  int renders = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&renders);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  this->Window->renderWindow()->AddObserver(vtkCommand::EndEvent, count);
  QWidget* view = this->Window->view();
  const QPoint centre(view->width() / 2, view->height() / 2);
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, centre);
  QCoreApplication::processEvents();
  const int renders0 = renders, layouts0 = this->Window->labelLayouts();
  for (int k = 1; k <= 4; ++k)
  {
    cwtest::MoveMouse(view, centre + QPoint(15 * k, 5 * k), Qt::LeftButton);
    QCoreApplication::processEvents(); // a render outside paintGL may only ask for a repaint
  }
  // Each move the view handled: one label layout and one frame (it was two frames: the
  // style's, then the one with the new labels).
  const int layouts = this->Window->labelLayouts() - layouts0;
  EXPECT_GT(layouts, 0);
  EXPECT_EQ(renders - renders0, layouts);
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, centre + QPoint(45, 15));
  QCoreApplication::processEvents();
  this->Window->renderWindow()->RemoveObserver(count);
}

TEST_F(StudioLod, SettingIsRemembered)
{
  this->Window->lodAction()->setChecked(false);
  this->Window->setLodThreshold(123456);
  this->Window->close();
  this->Window.reset();
  this->Open();
  EXPECT_FALSE(this->Window->lodAction()->isChecked());
  EXPECT_EQ(this->Window->lodThreshold(), 123456);
  this->Window->lodAction()->setChecked(true);
  this->Window->close();
  this->Window.reset();
  this->Open();
  EXPECT_TRUE(this->Window->lodAction()->isChecked());
  EXPECT_FALSE(this->Window->lodActive()); // 72k triangles, under 123,456
}

CW_GUI_TEST_MAIN("test_studio_lod", "StudioLodGuiTest", "gui-lod")
