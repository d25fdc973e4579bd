// Live labels in Cutaway Studio (issue 6: "real-time on every camera change"): during a drag
// (mouse events through the view's interactor, under the private Xvfb) the labels are laid out
// again at every camera move, for the camera of that moment: anchors on visible pixels of
// their parts, no overlapping labels, no crossing leaders, >= 20 labels (32 spheres, each a part).
// The targets' outline (issue 18) follows the camera the same way.
#include "cwDisplay.h"
#include "cwGuiTestFixture.h"
#include "cwIllustrationMath.h"
#include "cwIllustrationRenderer.h"
#include "cwLegibility.h"
#include "cwModel.h"
#include "cwModelWriter.h"
#include "cwPipelineView.h"
#include "cwTestUtil.h"
#include "qCwStudioWindow.h"

#include <QApplication>
#include <QDockWidget>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTest>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSphereSource.h>

#include <filesystem>
#include <iostream>

#include <unistd.h>

namespace
{

/// The label layout invariants for the camera the controller holds now.
void ExpectValidLayout(qCwStudioWindow& w, size_t atLeast)
{
  const cw::LabelReport& r = w.labelReport();
  qCwStudioController* c = w.controller();
  cw::RenderOptions o;
  o.Width = w.view()->width() * w.view()->devicePixelRatio();
  o.Height = w.view()->height() * w.view()->devicePixelRatio();
  o.Camera = c->camera();
  const cw::PartIdImage ids = cw::RenderPartIds(c->shownModel(), o);
  size_t placed = 0;
  for (size_t i = 0; i < r.Placements.size(); ++i)
  {
    if (!r.Placements[i].Placed)
    {
      continue;
    }
    ++placed;
    // The anchor is on a visible pixel of its part, seen from the camera of this moment.
    const int x = static_cast<int>(r.Anchors[i].X), y = static_cast<int>(r.Anchors[i].Y);
    ASSERT_TRUE(x >= 0 && y >= 0 && x < ids.Width && y < ids.Height);
    EXPECT_EQ(ids.At(x, y), r.Parts[i]) << r.Texts[i];
    for (size_t j = i + 1; j < r.Placements.size(); ++j)
    {
      const cw::LabelPlacement &a = r.Placements[i], &b = r.Placements[j];
      if (!b.Placed)
      {
        continue;
      }
      EXPECT_FALSE(cw::LabelsOverlap(a, b)) << r.Texts[i] << " / " << r.Texts[j];
      EXPECT_FALSE(cw::SegmentsCross(r.Anchors[i].X, r.Anchors[i].Y, a.LeaderX, a.LeaderY,
        r.Anchors[j].X, r.Anchors[j].Y, b.LeaderX, b.LeaderY))
        << r.Texts[i] << " / " << r.Texts[j];
    }
  }
  EXPECT_GE(placed, atLeast);
}

/// 32 spheres in an 8 x 4 grid, each its own named part: 32 labels to place.
std::string SphereGrid(const cwtest::TempDir& tmp)
{
  std::vector<cw::RawPart> parts;
  for (int i = 0; i < 32; ++i)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(3.0 * (i % 8), 3.0 * (i / 8), 0.3 * (i % 3));
    sphere->SetRadius(1.0 + 0.05 * (i % 5));
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    sphere->Update();
    cw::RawPart p;
    p.Name = "Model_" + std::to_string(i) + "_sphere_number_" + std::to_string(i);
    p.Mesh = sphere->GetOutput();
    parts.push_back(p);
  }
  const std::string path = tmp.File("spheres.glb");
  cw::WriteModel(cw::BuildModel(parts), path);
  return path;
}

/// Shows the studio at width x height with its docks closed (the view gets the whole window,
/// whatever docks other work adds) and opens the model.
void ShowWithModel(qCwStudioWindow& w, int width, int height, const std::string& model)
{
  w.resize(width, height);
  for (QDockWidget* dock : w.findChildren<QDockWidget*>())
  {
    dock->hide();
  }
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(w.openFile(QString::fromStdString(model)))
    << w.controller()->lastError().toStdString();
}

} // namespace

TEST(StudioLiveLabels, LabelsFollowTheCameraDuringADrag)
{
  cwtest::TempDir tmp;
  const std::string model = SphereGrid(tmp);
  qCwStudioWindow w;
  ASSERT_NO_FATAL_FAILURE(ShowWithModel(w, 1100, 700, model));
  ASSERT_TRUE(w.controller()->setLabels(true));
  QCoreApplication::processEvents();
  ExpectValidLayout(w, 20);
  const cw::LabelReport first = w.labelReport();
  const int layouts = w.labelLayouts();

  // A drag: press, three moves, release, through the view's interactor.
  vtkRenderWindowInteractor* iren = w.renderWindow()->GetInteractor();
  const int cx = w.view()->width() / 2, cy = w.view()->height() / 2;
  iren->SetEventInformation(cx, cy);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  double idMs = 0, layoutMs = 0;
  for (int i = 1; i <= 3; ++i)
  {
    iren->SetEventInformation(cx + 40 * i, cy + 10 * i);
    iren->InvokeEvent(vtkCommand::MouseMoveEvent);
    // Laid out again at this move, for this camera, before the button is released.
    EXPECT_EQ(w.labelLayouts(), layouts + i);
    ExpectValidLayout(w, 20);
    idMs += w.labelIdRenderMs();
    layoutMs += w.labelLayoutMs();
  }
  // The camera turned, and the labels moved with it.
  double moved = 0;
  const cw::LabelReport& now = w.labelReport();
  for (size_t i = 0; i < std::min(now.Anchors.size(), first.Anchors.size()); ++i)
  {
    moved = std::max(moved,
      std::abs(now.Anchors[i].X - first.Anchors[i].X) +
        std::abs(now.Anchors[i].Y - first.Anchors[i].Y));
  }
  EXPECT_GT(moved, 5.0);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  ExpectValidLayout(w, 20);
  size_t placed = 0;
  for (const auto& p : w.labelReport().Placements)
  {
    placed += p.Placed ? 1 : 0;
  }
  std::cout << "live labels: " << placed << " placed of " << w.labelReport().Parts.size() << " at "
            << w.view()->width() << "x" << w.view()->height() << ": ID render " << idMs / 3
            << " ms, layout " << layoutMs / 3 << " ms per camera move\n";
  // Off: the labels go at the next move.
  ASSERT_TRUE(w.controller()->setLabels(false));
  QCoreApplication::processEvents();
  EXPECT_TRUE(w.labelReport().Placements.empty());
}

TEST(StudioLiveLabels, TargetOutlineIsLiveAndDrawsThePicturesPixels)
{
  // Issue 18: "auto" and "outline" emphasis outline the targets in the studio's live view as
  // `cutaway expose` does on its pictures: the same pixels (cw::OutlineCoverage of an ID
  // render of the view's camera) in the same ink, laid out again at every camera move.
  cwtest::TempDir tmp;
  const std::string model = SphereGrid(tmp);
  qCwStudioWindow w;
  ASSERT_NO_FATAL_FAILURE(ShowWithModel(w, 900, 600, model));
  qCwStudioController* c = w.controller();
  const std::string target = "Model_13_sphere_number_13";
  ASSERT_TRUE(c->setTargets({ QString::fromStdString(target) }));
  ASSERT_TRUE(c->setEmphasis("colour"));
  QCoreApplication::processEvents();
  EXPECT_EQ(w.outlinePixels(), 0);
  const vtkSmartPointer<vtkImageData> plain = w.grabView();
  ASSERT_TRUE(c->setEmphasis("auto"));
  QCoreApplication::processEvents();
  EXPECT_GT(w.outlinePixels(), 100);
  const vtkSmartPointer<vtkImageData> outlined = w.grabView();

  vtkPartitionedDataSetCollection* shown = c->shownModel();
  cw::RenderOptions o;
  o.Width = w.view()->width() * w.view()->devicePixelRatio();
  o.Height = w.view()->height() * w.view()->devicePixelRatio();
  o.Camera = c->camera();
  const cw::PartIdImage ids = cw::RenderPartIds(shown, o);
  int dims[3];
  outlined->GetDimensions(dims);
  ASSERT_EQ(dims[0], ids.Width);
  ASSERT_EQ(dims[1], ids.Height);
  const int t = cw::FindPart(shown, target);
  ASSERT_GE(t, 0);
  const cw::EmphasisStyle emphasis = cw::PipelineStyle(c->pipeline().View, shown).Emphasis;
  const cw::Rgb ink = cw::DarkenColor(cw::EmphasisColors(shown, emphasis)[t], 0.55);
  const std::vector<float> ring = cw::OutlineCoverage(ids, { t }, emphasis.OutlineWidth);
  ASSERT_EQ(ring.size(), ids.Ids.size());
  const auto* a = static_cast<const unsigned char*>(outlined->GetScalarPointer());
  const auto* b = static_cast<const unsigned char*>(plain->GetScalarPointer());
  const int nc = outlined->GetNumberOfScalarComponents();
  long full = 0, inked = 0, away = 0, same = 0;
  for (size_t k = 0; k < ring.size(); ++k)
  {
    if (ring[k] >= 1.0f)
    {
      ++full;
      bool near = true;
      for (int ch = 0; ch < 3; ++ch)
      {
        near = near && std::abs(a[k * nc + ch] - 255.0 * ink[ch]) <= 24;
      }
      inked += near ? 1 : 0;
    }
    else if (ring[k] <= 0.0f)
    {
      ++away;
      bool equal = true;
      for (int ch = 0; ch < 3; ++ch)
      {
        equal = equal && std::abs(int(a[k * nc + ch]) - int(b[k * nc + ch])) <= 2;
      }
      same += equal ? 1 : 0;
    }
  }
  // Where the ring is full, the view shows its ink; elsewhere the picture is the one without.
  ASSERT_GT(full, 100);
  EXPECT_GE(inked, 0.95 * full) << inked << " of " << full << " ring pixels in the ink";
  EXPECT_GE(same, 0.995 * away) << same << " of " << away << " other pixels unchanged";

  // A drag: the outline is laid out again at every move, labels off.
  ASSERT_FALSE(c->pipeline().View.Labels);
  const int layouts = w.labelLayouts();
  vtkRenderWindowInteractor* iren = w.renderWindow()->GetInteractor();
  const int cx = w.view()->width() / 2, cy = w.view()->height() / 2;
  iren->SetEventInformation(cx, cy);
  iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  iren->SetEventInformation(cx + 60, cy + 20);
  iren->InvokeEvent(vtkCommand::MouseMoveEvent);
  EXPECT_EQ(w.labelLayouts(), layouts + 1);
  EXPECT_GT(w.outlinePixels(), 100);
  iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
  // None: no outline.
  ASSERT_TRUE(c->setEmphasis("none"));
  QCoreApplication::processEvents();
  EXPECT_EQ(w.outlinePixels(), 0);
}

CW_GUI_TEST_MAIN("test_studio_labels", "StudioLabelsTest", "gui-labels", false)
