// The Cut tool's drag arithmetic (app/studio/cwCutDrag.h; Li et al. 2007, section 7.1): the
// range a drag gives, open or closed, free or constrained (Ctrl), box or transverse tube cut.
#include "cwCutDrag.h"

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
