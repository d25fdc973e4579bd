// Plots of evaluation curves (issues 9 and 23): precision-recall (Funkhouser et al. 2004,
// Fig. 13) and the cumulative rotation-error share of alignments (Fig. 14), drawn with VTK's
// vtkChartXY offscreen (needs a display: cw::EnsureDisplay, cwDisplay.h).
#ifndef cwChartPlot_h
#define cwChartPlot_h

#include "cwrender_export.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// One curve of a plot, X and Y in [0, 1] (as many of each).
struct CWRENDER_EXPORT PlotCurve
{
  std::string Name;
  std::array<unsigned char, 3> Color{ { 0, 0, 0 } };
  std::vector<double> X, Y;
};

/// Titles and the tick labels at 0, 0.5 and 1 of a plot of curves in [0, 1]^2; grid lines every
/// 0.1.
struct CWRENDER_EXPORT PlotAxes
{
  std::string XTitle = "Recall", YTitle = "Precision";
  std::array<std::string, 3> XTicks{ { "0", "0.5", "1" } }, YTicks{ { "0", "0.5", "1" } };
  bool LegendAtBottom = false; ///< bottom right (rising curves) instead of top right
};

/// The curves on [0, 1]^2 with axes, titles, grid and a legend: an RGB image of width x height
/// (at least 200 x 150). Throws std::runtime_error when a curve's X and Y differ in length or
/// leave [0, 1].
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> RenderCurvePlot(
  const std::vector<PlotCurve>& curves, const PlotAxes& axes, int width = 640, int height = 480);

} // namespace cw

#endif
