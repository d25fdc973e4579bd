// The Cut tool's drag arithmetic (widgets/vtk/cwCutDrag.h, cwCutDragger.h; Li et al. 2007,
// section 7.1): the range a drag gives, open or closed, free or constrained (Ctrl), box or
// transverse tube cut; and from view rays: a drag of N pixels across a box seen through a
// parallel projection of known pixel size changes the range by N pixels in parameter units.
#include "cwCutDrag.h"
#include "cwCutDragger.h"

#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

namespace
{

cw::PartCut Closed()
{
  cw::PartCut c;
  c.Open = false;
  c.Range.U0 = c.Range.U1 = 0.5;
  c.Range.V0 = c.Range.V1 = 0.4;
  c.Range.W0 = 0.0;
  c.Range.W1 = 1.0;
  return c;
}

cw::PartCut Box(double u0, double u1, double v0, double v1)
{
  cw::PartCut c;
  c.Open = true;
  c.Range = { u0, u1, v0, v1, 0.0, 1.0 };
  return c;
}

const Eigen::Vector3d Lengths(10.0, 20.0, 5.0); // model units per unit u, v, w

} // namespace

TEST(CutDrag, ConstrainedDragFromAClosedCutOpensASlabAlongTheDraggedParameter)
{
  // Ctrl, w the depth, dragged straight up u from (0.5, 0.4) to u = 0.8: u spans the drag,
  // v the whole range (one parameter only), w through the part.
  for (const double to : { 0.8, 0.2 })
  {
    const cw::CutDrag d = cw::BeginCutDrag(
      Closed(), { 0.5, 0.4, 0.3 }, 2, Lengths, cw::CutGesture::Resize, true, false, false);
    const cw::PartCut c = cw::DragCut(d, { to, 0.4, 0.3 });
    ASSERT_TRUE(c.Open) << "to " << to;
    EXPECT_DOUBLE_EQ(c.Range.U0, std::min(0.5, to));
    EXPECT_DOUBLE_EQ(c.Range.U1, std::max(0.5, to));
    EXPECT_DOUBLE_EQ(c.Range.V0, 0.0);
    EXPECT_DOUBLE_EQ(c.Range.V1, 1.0);
    EXPECT_DOUBLE_EQ(c.Range.W0, 0.0);
    EXPECT_DOUBLE_EQ(c.Range.W1, 1.0);
  }
  // Dragged mostly along v (in model units: 0.1 of v is 2, 0.15 of u is 1.5): v spans it.
  const cw::CutDrag d = cw::BeginCutDrag(
    Closed(), { 0.5, 0.4, 0.3 }, 2, Lengths, cw::CutGesture::Resize, true, false, false);
  const cw::PartCut c = cw::DragCut(d, { 0.65, 0.3, 0.3 });
  ASSERT_TRUE(c.Open);
  EXPECT_DOUBLE_EQ(c.Range.V0, 0.3);
  EXPECT_DOUBLE_EQ(c.Range.V1, 0.4);
  EXPECT_DOUBLE_EQ(c.Range.U0, 0.0);
  EXPECT_DOUBLE_EQ(c.Range.U1, 1.0);
}

TEST(CutDrag, FreeDragFromAClosedCutOpensTheRectangleAtLeastASquare)
{
  const cw::CutDrag d = cw::BeginCutDrag(
    Closed(), { 0.5, 0.4, 0.3 }, 2, Lengths, cw::CutGesture::Resize, false, false, false);
  // Diagonal: the rectangle between the pressed point and the mouse; its u side (0.3 * 10 = 3
  // model units) is narrower than its v side (0.2 * 20 = 4), so u is widened about the pressed
  // 0.5 to 4 model units: [0.3, 0.7], joined to [0.5, 0.8].
  cw::PartCut c = cw::DragCut(d, { 0.8, 0.6, 0.3 });
  ASSERT_TRUE(c.Open);
  EXPECT_DOUBLE_EQ(c.Range.V0, 0.4);
  EXPECT_DOUBLE_EQ(c.Range.V1, 0.6);
  EXPECT_DOUBLE_EQ(c.Range.U0, 0.3);
  EXPECT_DOUBLE_EQ(c.Range.U1, 0.8);
  // Straight down u by 0.2 (2 model units): v widened about 0.4 to 2 model units (0.1).
  c = cw::DragCut(d, { 0.3, 0.4, 0.3 });
  ASSERT_TRUE(c.Open) << "a straight drag opens the cut too";
  EXPECT_DOUBLE_EQ(c.Range.U0, 0.3);
  EXPECT_DOUBLE_EQ(c.Range.U1, 0.5);
  EXPECT_NEAR(c.Range.V0, 0.35, 1e-12);
  EXPECT_NEAR(c.Range.V1, 0.45, 1e-12);
  EXPECT_NEAR((c.Range.V1 - c.Range.V0) * Lengths[1], (c.Range.U1 - c.Range.U0) * Lengths[0], 1e-9);
  // No motion: still closed.
  EXPECT_FALSE(cw::DragCut(d, { 0.5, 0.4, 0.9 }).Open) << "w is the depth: no screen motion";
}

TEST(CutDrag, TransverseTubeCutOpensInUOnlyEvenLookingDownTheTube)
{
  cw::PartCut closed;
  closed.Open = false;
  closed.Range = { 0.5, 0.5, 0.5, 0.5, 0.5, 0.5 }; // a range left empty in every parameter
  for (const int depth : { 1, 2, 0 })
  {
    for (const bool ctrl : { false, true })
    {
      const cw::CutDrag d = cw::BeginCutDrag(
        closed, { 0.4, 0.9, 0.2 }, depth, Lengths, cw::CutGesture::Resize, ctrl, true, true);
      const cw::PartCut c = cw::DragCut(d, { 0.7, 0.1, 0.6 });
      ASSERT_TRUE(c.Open) << "depth " << depth << " ctrl " << ctrl;
      EXPECT_DOUBLE_EQ(c.Range.U0, 0.4);
      EXPECT_DOUBLE_EQ(c.Range.U1, 0.7);
      EXPECT_DOUBLE_EQ(c.Range.V0, 0.0);
      EXPECT_DOUBLE_EQ(c.Range.V1, 1.0);
      EXPECT_DOUBLE_EQ(c.Range.W0, 0.0);
      EXPECT_DOUBLE_EQ(c.Range.W1, 1.0);
    }
  }
}

TEST(CutDrag, OpenCutsResizeTheNearestFaceAndSlideKeepingWidths)
{
  // Pressed near u1 = 0.5: u1 snaps to the mouse; Ctrl keeps v.
  cw::CutDrag d = cw::BeginCutDrag(Box(0.0, 0.5, 0.2, 0.8), { 0.55, 0.5, 0.3 }, 2, Lengths,
    cw::CutGesture::Resize, true, false, false);
  EXPECT_EQ(d.FaceAxis, 0);
  EXPECT_EQ(d.FaceSide, 1);
  cw::PartCut c = cw::DragCut(d, { 0.8, 0.9, 0.3 });
  EXPECT_DOUBLE_EQ(c.Range.U1, 0.8);
  EXPECT_DOUBLE_EQ(c.Range.U0, 0.0);
  EXPECT_DOUBLE_EQ(c.Range.V1, 0.8);
  // Free: v grows to hold the point.
  d.Constrained = false;
  c = cw::DragCut(d, { 0.8, 0.9, 0.3 });
  EXPECT_DOUBLE_EQ(c.Range.V1, 0.9);
  // A face pushed past the other stops at it (an empty range: closed).
  c = cw::DragCut(d, { -0.2, 0.5, 0.3 });
  EXPECT_FALSE(c.Open);
  // Slide: both screen ranges move by the offset, widths kept, clamped inside [0, 1].
  d = cw::BeginCutDrag(Box(0.1, 0.5, 0.2, 0.6), { 0.3, 0.4, 0.3 }, 2, Lengths,
    cw::CutGesture::Slide, false, false, false);
  c = cw::DragCut(d, { 0.45, 0.5, 0.3 });
  EXPECT_NEAR(c.Range.U0, 0.25, 1e-12);
  EXPECT_NEAR(c.Range.U1, 0.65, 1e-12);
  EXPECT_NEAR(c.Range.V0, 0.3, 1e-12);
  EXPECT_NEAR(c.Range.V1, 0.7, 1e-12);
  c = cw::DragCut(d, { 1.3, 0.4, 0.3 });
  EXPECT_NEAR(c.Range.U1, 1.0, 1e-12);
  EXPECT_NEAR(c.Range.U1 - c.Range.U0, 0.4, 1e-12);
  // Slide of a closed cut: nothing to slide.
  d = cw::BeginCutDrag(
    Closed(), { 0.3, 0.4, 0.3 }, 2, Lengths, cw::CutGesture::Slide, false, false, false);
  EXPECT_FALSE(cw::DragCut(d, { 0.6, 0.7, 0.3 }).Open);
}

TEST(CutDrag, TubeVOffsetsWrapTheShortWayRound)
{
  cw::PartCut wedge = Box(0.0, 1.0, 0.1, 0.3);
  const cw::CutDrag d = cw::BeginCutDrag(
    wedge, { 0.5, 0.05, 0.5 }, 2, Lengths, cw::CutGesture::Slide, false, false, true);
  // From v = 0.05 to v = 0.95 is -0.1 the short way: the range slides down to [0, 0.2].
  const cw::PartCut c = cw::DragCut(d, { 0.5, 0.95, 0.5 });
  EXPECT_NEAR(c.Range.V0, 0.0, 1e-12);
  EXPECT_NEAR(c.Range.V1, 0.2, 1e-12);
}

namespace
{

/// A 10 x 20 x 5 box from the origin, its box mapping (u = x / 10, v = y / 20, w = z / 5), seen
/// from above through a parallel projection of Pixel model units a pixel: pixel (i, j) is the
/// ray down -z through (i * Pixel, j * Pixel).
struct BoxView
{
  static constexpr double Pixel = 0.05;
  cw::CutTarget Target;

  explicit BoxView(const cw::PartCut& cut)
  {
    vtkNew<vtkCubeSource> cube;
    cube->SetBounds(0, 10, 0, 20, 0, 5);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(cube->GetOutputPort());
    triangles->Update();
    cw::RigPart part;
    part.Name = "box";
    part.Type = cw::PartType::Box;
    part.HasFrame = true;
    part.Frame.ExtentMax = { { 10, 20, 5 } };
    this->Target.Mesh = triangles->GetOutput();
    this->Target.Mapping = cw::PartMapping(part);
    this->Target.Cut = cut;
  }
  static Eigen::Vector3d Origin(double i, double j) { return { i * Pixel, j * Pixel, 100.0 }; }
  static Eigen::Vector3d Down() { return { 0.0, 0.0, -1.0 }; }
};

} // namespace

TEST(CutDragger, SlideByNPixelsMovesTheRangeByNPixelsInParameterUnits)
{
  // Pressed at x = 5, y = 10 (pixel 100, 200): u 0.5, v 0.5 on the top face (w = 1, the depth).
  BoxView view(Box(0.2, 0.6, 0.3, 0.7));
  cw::CutDragger drag;
  ASSERT_TRUE(drag.Begin(
    view.Target, BoxView::Origin(100, 200), BoxView::Down(), cw::CutGesture::Slide, false));
  EXPECT_EQ(drag.Drag().DepthAxis, 2) << "looking down z: w is the depth";
  EXPECT_NEAR(drag.PressedPoint().z(), 5.0, 1e-9);
  for (const int n : { 10, 40, -30 })
  {
    // n pixels along x: n * 0.05 model units, n * 0.005 of u; v stays.
    const cw::PartCut c = drag.Move(BoxView::Origin(100 + n, 200), BoxView::Down());
    EXPECT_NEAR(c.Range.U0, 0.2 + n * 0.005, 1e-9) << n;
    EXPECT_NEAR(c.Range.U1, 0.6 + n * 0.005, 1e-9) << n;
    EXPECT_NEAR(c.Range.V0, 0.3, 1e-9) << n;
    EXPECT_NEAR(c.Range.V1, 0.7, 1e-9) << n;
    EXPECT_DOUBLE_EQ(c.Range.W0, 0.0);
    EXPECT_DOUBLE_EQ(c.Range.W1, 1.0);
  }
  // n pixels along y: n * 0.05 / 20 of v.
  const cw::PartCut c = drag.Move(BoxView::Origin(100, 200 + 80), BoxView::Down());
  EXPECT_NEAR(c.Range.V0, 0.3 + 80 * 0.0025, 1e-9);
  EXPECT_NEAR(c.Range.V1, 0.7 + 80 * 0.0025, 1e-9);
  EXPECT_NEAR(c.Range.U0, 0.2, 1e-9);
}

TEST(CutDragger, ResizeSnapsTheNearestFaceToThePixelAndClampsToTheUnitRange)
{
  // Pressed at u 0.55 (x 5.5, pixel 110), nearest the u1 = 0.6 face (0.5 model units; v's
  // faces are 4 away): it follows the mouse's u.
  BoxView view(Box(0.2, 0.6, 0.3, 0.7));
  cw::CutDragger drag;
  ASSERT_TRUE(drag.Begin(
    view.Target, BoxView::Origin(110, 200), BoxView::Down(), cw::CutGesture::Resize, true));
  EXPECT_EQ(drag.Drag().FaceAxis, 0);
  EXPECT_EQ(drag.Drag().FaceSide, 1);
  cw::PartCut c = drag.Move(BoxView::Origin(110 + 30, 200), BoxView::Down());
  EXPECT_NEAR(c.Range.U1, 0.55 + 30 * 0.005, 1e-9);
  EXPECT_NEAR(c.Range.U0, 0.2, 1e-9);
  EXPECT_TRUE(c.Open);
  // Past the box (x 15: the ray misses, the point at the pressed depth): u clamped to 1.
  c = drag.Move(BoxView::Origin(300, 200), BoxView::Down());
  EXPECT_DOUBLE_EQ(c.Range.U1, 1.0);
  // Down past the other face: the range empties at u0 (closed), never below 0.
  c = drag.Move(BoxView::Origin(-100, 200), BoxView::Down());
  EXPECT_DOUBLE_EQ(c.Range.U1, 0.2);
  EXPECT_FALSE(c.Open);
  // A slide far off keeps the width inside [0, 1].
  BoxView slid(Box(0.2, 0.6, 0.3, 0.7));
  ASSERT_TRUE(drag.Begin(
    slid.Target, BoxView::Origin(100, 200), BoxView::Down(), cw::CutGesture::Slide, false));
  c = drag.Move(BoxView::Origin(1000, -1000), BoxView::Down());
  EXPECT_DOUBLE_EQ(c.Range.U1, 1.0);
  EXPECT_NEAR(c.Range.U0, 0.6, 1e-12);
  EXPECT_DOUBLE_EQ(c.Range.V0, 0.0);
  EXPECT_NEAR(c.Range.V1, 0.4, 1e-12);
}

TEST(CutDragger, CtrlDragFromAClosedCutOpensIt)
{
  // Issue 24 item 5: a press-drag from a closed cut opens it, Ctrl included. Pressed at u 0.3
  // (pixel 60), v 0.5, dragged 60 pixels (3 model units, 0.3 of u) along x: Ctrl, a slab u
  // [0.3, 0.6] across the whole v; free, the square: v widened about 0.5 by 1.5 / 20.
  for (const bool ctrl : { true, false })
  {
    BoxView view(Closed());
    cw::CutDragger drag;
    ASSERT_TRUE(drag.Begin(
      view.Target, BoxView::Origin(60, 200), BoxView::Down(), cw::CutGesture::Resize, ctrl));
    EXPECT_FALSE(drag.Current().Open) << "closed until it moves";
    const cw::PartCut c = drag.Move(BoxView::Origin(120, 200), BoxView::Down());
    ASSERT_TRUE(c.Open) << (ctrl ? "Ctrl" : "free");
    EXPECT_NEAR(c.Range.U0, 0.3, 1e-9);
    EXPECT_NEAR(c.Range.U1, 0.6, 1e-9);
    EXPECT_NEAR(c.Range.V0, ctrl ? 0.0 : 0.5 - 0.075, 1e-9);
    EXPECT_NEAR(c.Range.V1, ctrl ? 1.0 : 0.5 + 0.075, 1e-9);
    EXPECT_DOUBLE_EQ(c.Range.W0, 0.0);
    EXPECT_DOUBLE_EQ(c.Range.W1, 1.0);
  }
}

TEST(CutDragger, ThePressMissingThePartStartsNoDragAndTheDepthFollowsTheView)
{
  BoxView view(Box(0.2, 0.6, 0.3, 0.7));
  cw::CutDragger drag;
  EXPECT_FALSE(drag.Begin(
    view.Target, BoxView::Origin(-20, 200), BoxView::Down(), cw::CutGesture::Resize, false));
  EXPECT_FALSE(drag.IsDragging());
  cw::CutTarget empty = view.Target;
  empty.Mesh = vtkSmartPointer<vtkPolyData>::New();
  EXPECT_FALSE(
    drag.Begin(empty, BoxView::Origin(100, 200), BoxView::Down(), cw::CutGesture::Resize, false));
  // Seen along -x (from x = 100): u is the depth, a drag along y changes v.
  ASSERT_TRUE(drag.Begin(
    view.Target, { 100.0, 10.0, 2.5 }, { -1.0, 0.0, 0.0 }, cw::CutGesture::Slide, false));
  EXPECT_EQ(drag.Drag().DepthAxis, 0);
  const cw::PartCut c = drag.Move({ 100.0, 12.0, 2.5 }, { -1.0, 0.0, 0.0 });
  EXPECT_NEAR(c.Range.V0, 0.3 + 0.1, 1e-9);
  EXPECT_NEAR(c.Range.U0, 0.2, 1e-9) << "the depth is left alone";
  drag.End();
  EXPECT_FALSE(drag.IsDragging());
  EXPECT_NEAR(drag.Current().Range.V0, 0.4, 1e-9) << "the last cut stays";
}
