// Screen and scene overlays the studio's painting tools share (the Modeling dock's scissors
// brush and stroke, the window sketcher's brush, strokes and window curve): a polyline as
// vtkPolyData and a coloured 2D line actor.
#ifndef cwStudioOverlays_h
#define cwStudioOverlays_h

#include <vtkActor2D.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

namespace cw
{

/// One line cell through points in order (closed: back to the first); fewer than two points
/// give no cell.
vtkSmartPointer<vtkPolyData> OverlayPolyline(
  const std::vector<std::array<double, 3>>& points, bool closed);

/// A 2D line actor (display coordinates) of this colour and width, drawing nothing yet.
vtkSmartPointer<vtkActor2D> MakeOverlay2D(double r, double g, double b, double width);

/// Sets a MakeOverlay2D actor's line to points (pixels, z = 0).
void SetOverlay2DLine(
  vtkActor2D* actor, const std::vector<std::array<double, 2>>& points, bool closed = false);

/// A circle of radius r pixels around centre, n points (the brush under the mouse).
std::vector<std::array<double, 2>> ScreenCircle(
  const std::array<double, 2>& centre, double r, int n = 48);

} // namespace cw

#endif
