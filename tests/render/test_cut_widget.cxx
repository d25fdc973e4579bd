// The Cut tool's widget pair (widgets/vtk: vtkCwCutWidget + vtkCwCutRepresentation; Li et
// al. 2007, section 7.1) driven by synthetic interactor events on an offscreen render window:
// a 10 x 20 x 5 box part with a box mapping, seen from above through a parallel projection of
// known pixel size. A middle-drag of N pixels slides its cut by N pixels in parameter units, a
// Ctrl-left-drag from a closed cut opens it, a click changes nothing and says so, and a press
// on the background is the camera's (the trackball style rotates it), not the widget's.
#include "cwDisplay.h"
#include "vtkCwCutRepresentation.h"
#include "vtkCwCutWidget.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCubeSource.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cstdio>

namespace
{

constexpr unsigned int BoxPart = 7;

class CutWidget : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(0, 10, 0, 20, 0, 5);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cube->GetOutputPort());
    triangles->Update();
    this->Mesh = triangles->GetOutput();
    cw::RigPart part;
    part.Name = "box";
    part.Type = cw::PartType::Box;
    part.HasFrame = true;
    part.Frame.ExtentMax = { { 10, 20, 5 } };
    this->Mapping = cw::PartMapping(part);

    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(this->Mesh);
    this->Actor->SetMapper(mapper);
    this->Renderer->AddActor(this->Actor);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(200, 200);
    this->Window->AddRenderer(this->Renderer);
    // From above, parallel: 2 x 12.5 model units over 200 pixels, 0.125 a pixel.
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(5, 10, 0);
    camera->SetPosition(5, 10, 50);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(12.5);
    this->Renderer->ResetCameraClippingRange(-10, 20, -10, 30, -10, 10);
    this->Interactor->SetRenderWindow(this->Window);
    this->Interactor->SetInteractorStyle(this->Style);
    this->Window->Render();

    this->Widget->SetInteractor(this->Interactor);
    this->Widget->SetDefaultRenderer(this->Renderer);
    vtkCwCutRepresentation* rep = this->Widget->GetCutRepresentation();
    rep->AddPartProp(this->Actor, BoxPart); // the default picker: the prop picker
    rep->TargetOf = [this](unsigned int p, cw::CutTarget* target)
    {
      if (p != BoxPart)
      {
        return false;
      }
      target->Mesh = this->Mesh;
      target->Mapping = this->Mapping;
      target->Cut = this->Cut;
      return true;
    };
    for (const unsigned long e : { vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent,
           vtkCommand::EndInteractionEvent })
    {
      this->Widget->AddObserver(e, this->Count);
    }
    this->Count->SetClientData(this);
    this->Count->SetCallback(
      [](vtkObject*, unsigned long e, void* self, void*)
      {
        auto* t = static_cast<CutWidget*>(self);
        (e == vtkCommand::StartInteractionEvent ? t->Starts
            : e == vtkCommand::InteractionEvent ? t->Moves
                                                : t->Ends)++;
      });
    this->Widget->On();
  }

  /// The display pixel of a model point on the top face.
  void Pixel(double x, double y, int& i, int& j)
  {
    this->Renderer->SetWorldPoint(x, y, 5.0, 1.0);
    this->Renderer->WorldToDisplay();
    const double* d = this->Renderer->GetDisplayPoint();
    i = int(std::lround(d[0]));
    j = int(std::lround(d[1]));
  }

  /// The model units a pixel along x, from the representation's view rays.
  double PixelSize()
  {
    Eigen::Vector3d a, b, d;
    vtkCwCutRepresentation* rep = this->Widget->GetCutRepresentation();
    EXPECT_TRUE(rep->ViewRay(0, 100, a, d));
    EXPECT_TRUE(rep->ViewRay(100, 100, b, d));
    EXPECT_NEAR(d.z(), -1.0, 1e-9) << "the rays look down -z";
    return (b - a).x() / 100.0;
  }

  void Event(unsigned long event, int x, int y, bool ctrl = false, bool shift = false)
  {
    this->Interactor->SetEventInformation(x, y, ctrl ? 1 : 0, shift ? 1 : 0);
    this->Interactor->InvokeEvent(event, nullptr);
  }

  /// Press at (x, y), four moves to (x + dx, y + dy), release there.
  void Drag(
    unsigned long press, unsigned long release, int x, int y, int dx, int dy, bool ctrl = false)
  {
    this->Event(press, x, y, ctrl);
    for (int k = 1; k <= 4; ++k)
    {
      this->Event(vtkCommand::MouseMoveEvent, x + dx * k / 4, y + dy * k / 4, ctrl);
    }
    this->Event(release, x + dx, y + dy, ctrl);
  }

  vtkSmartPointer<vtkPolyData> Mesh;
  cw::PartMapping Mapping;
  cw::PartCut Cut;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderWindowInteractor> Interactor;
  vtkNew<vtkInteractorStyleTrackballCamera> Style;
  vtkNew<vtkCwCutWidget> Widget;
  vtkNew<vtkCallbackCommand> Count;
  int Starts = 0, Moves = 0, Ends = 0;
};

TEST_F(CutWidget, MiddleDragOfNPixelsSlidesTheCutByNPixelsInParameterUnits)
{
  this->Cut.Open = true;
  this->Cut.Range = { 0.2, 0.6, 0.3, 0.7, 0.0, 1.0 };
  const double s = this->PixelSize();
  EXPECT_NEAR(s, 0.125, 0.002) << "2 x 12.5 units over 200 pixels";
  int i = 0, j = 0;
  this->Pixel(5.0, 10.0, i, j);
  const double* before = this->Renderer->GetActiveCamera()->GetPosition();
  const double z = before[2];
  this->Drag(vtkCommand::MiddleButtonPressEvent, vtkCommand::MiddleButtonReleaseEvent, i, j, 24, 0);
  EXPECT_EQ(this->Starts, 1);
  EXPECT_EQ(this->Moves, 4);
  EXPECT_EQ(this->Ends, 1);
  vtkCwCutRepresentation* rep = this->Widget->GetCutRepresentation();
  EXPECT_EQ(rep->GetPart(), int(BoxPart));
  EXPECT_EQ(rep->GetGesture(), cw::CutGesture::Slide);
  EXPECT_FALSE(this->Widget->GetClick());
  // 24 pixels along x: 24 s model units, 24 s / 10 of u.
  const cw::PartCut& c = rep->GetCut();
  ASSERT_TRUE(c.Open);
  EXPECT_NEAR(c.Range.U0, 0.2 + 24 * s / 10.0, 1e-9);
  EXPECT_NEAR(c.Range.U1, 0.6 + 24 * s / 10.0, 1e-9);
  EXPECT_NEAR(c.Range.V0, 0.3, 1e-9);
  EXPECT_NEAR(c.Range.V1, 0.7, 1e-9);
  EXPECT_DOUBLE_EQ(this->Renderer->GetActiveCamera()->GetPosition()[2], z)
    << "a gesture on the part does not move the camera";
  EXPECT_EQ(this->Widget->GetWidgetState(), vtkCwCutWidget::Start);
}

TEST_F(CutWidget, CtrlLeftDragFromAClosedCutOpensItAndAClickChangesNothing)
{
  this->Cut.Open = false;
  this->Cut.Range = { 0.5, 0.5, 0.4, 0.4, 0.0, 1.0 };
  const double s = this->PixelSize();
  int i = 0, j = 0;
  this->Pixel(3.0, 10.0, i, j);
  Eigen::Vector3d o, d;
  vtkCwCutRepresentation* rep = this->Widget->GetCutRepresentation();
  ASSERT_TRUE(rep->ViewRay(i, j, o, d));
  const double u = o.x() / 10.0; // the pressed pixel's u
  this->Drag(
    vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent, i, j, 20, 0, true);
  EXPECT_EQ(this->Starts, 1);
  EXPECT_EQ(this->Ends, 1);
  EXPECT_TRUE(rep->GetConstrained());
  EXPECT_EQ(rep->GetGesture(), cw::CutGesture::Resize);
  const cw::PartCut c = rep->GetCut();
  ASSERT_TRUE(c.Open) << "a Ctrl-drag from a closed cut opens it (issue 24 item 5)";
  EXPECT_NEAR(c.Range.U0, u, 1e-9);
  EXPECT_NEAR(c.Range.U1, u + 20 * s / 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.Range.V0, 0.0) << "Ctrl: one parameter, a slab across v";
  EXPECT_DOUBLE_EQ(c.Range.V1, 1.0);

  // A press and release where it went down (a move of 2 pixels is still a click).
  this->Event(vtkCommand::LeftButtonPressEvent, i, j);
  this->Event(vtkCommand::MouseMoveEvent, i + 1, j + 1);
  this->Event(vtkCommand::LeftButtonReleaseEvent, i + 1, j + 1, false, true);
  EXPECT_EQ(this->Starts, 2);
  EXPECT_EQ(this->Moves, 4) << "no move of a click";
  EXPECT_EQ(this->Ends, 2);
  EXPECT_TRUE(this->Widget->GetClick());
  EXPECT_TRUE(this->Widget->GetBelow()) << "Shift at the release";
  EXPECT_FALSE(rep->GetCut().Open) << "the click's cut is the document's, unchanged";
}

TEST_F(CutWidget, APressOnTheBackgroundIsTheCamerasNotTheWidgets)
{
  this->Cut.Open = true;
  this->Cut.Range = { 0.2, 0.6, 0.3, 0.7, 0.0, 1.0 };
  int i = 0, j = 0;
  this->Pixel(-4.0, 10.0, i, j); // left of the box
  double before[3];
  this->Renderer->GetActiveCamera()->GetPosition(before);
  this->Drag(vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent, i, j, 0, 40);
  EXPECT_EQ(this->Starts, 0);
  EXPECT_EQ(this->Ends, 0);
  EXPECT_EQ(this->Widget->GetCutRepresentation()->GetPart(), -1);
  const double* after = this->Renderer->GetActiveCamera()->GetPosition();
  const double moved = std::abs(after[0] - before[0]) + std::abs(after[1] - before[1]) +
    std::abs(after[2] - before[2]);
  EXPECT_GT(moved, 1.0) << "the trackball rotated the camera";
  // Off, the widget takes nothing: a press on the part moves the camera too.
  this->Widget->Off();
  this->Pixel(5.0, 10.0, i, j);
  this->Renderer->GetActiveCamera()->GetPosition(before);
  this->Drag(vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent, i, j, 40, 0);
  EXPECT_EQ(this->Starts, 0);
  after = this->Renderer->GetActiveCamera()->GetPosition();
  EXPECT_GT(std::abs(after[0] - before[0]) + std::abs(after[2] - before[2]), 1.0);
}

} // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_cut_widget: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
