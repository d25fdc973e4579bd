// Retrieval scores as the Princeton Shape Benchmark defines them (Shilane et al. 2004):
// nearest neighbour, first tier, second tier, (normalized) discounted cumulative gain and the
// precision-recall curve, for `cutaway eval-retrieval`, which compares the SSD descriptor
// (Funkhouser et al. 2004, section 5) with the D2 baseline.
#ifndef cwRetrievalEvaluation_h
#define cwRetrievalEvaluation_h

#include "cwshapesearch_export.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cw
{

struct CWSHAPESEARCH_EXPORT RetrievalScores
{
  double NearestNeighbor = 0.0;  ///< fraction of queries whose closest match is in their class
  double FirstTier = 0.0;        ///< mean recall within the top |C| - 1
  double SecondTier = 0.0;       ///< mean recall within the top 2 (|C| - 1)
  double Dcg = 0.0;              ///< mean DCG divided by the ideal DCG
  std::vector<double> Recall;    ///< 0.05, 0.10, ..., 1.0
  std::vector<double> Precision; ///< interpolated precision at each recall, mean over queries
  std::size_t Queries = 0;       ///< models of classes with at least 2 members
};

/// Every labelled model queries all the others. distances is N x N, row-major (row = query;
/// the diagonal is ignored); classes[i] < 0 leaves model i out entirely. Ties are broken by
/// a fixed pseudo-random order, not by index (neighbouring indices often share a class).
CWSHAPESEARCH_EXPORT RetrievalScores EvaluateRetrieval(
  const std::vector<double>& distances, const std::vector<int>& classes);

struct CWSHAPESEARCH_EXPORT PlotCurve
{
  std::string Name;
  std::array<unsigned char, 3> Color{ { 0, 0, 0 } };
  std::vector<double> X, Y; ///< in [0, 1]
};

/// Titles and the tick labels at 0, 0.5 and 1 of a plot of curves in [0, 1]^2.
struct CWSHAPESEARCH_EXPORT PlotAxes
{
  std::string XTitle = "RECALL", YTitle = "PRECISION";
  std::array<std::string, 3> XTicks{ { "0", "0.5", "1" } }, YTicks{ { "0", "0.5", "1" } };
  bool LegendAtBottom = false; ///< bottom right (rising curves) instead of top right
};

/// A plot drawn by hand (axes, grid at 0.1, curves, a legend in a built-in 5x7 pixel font:
/// A-Z, 0-9 and . - ( ) % = , < / +): RGB bytes, width * height * 3, row 0 at the bottom
/// (as vtkImageData).
CWSHAPESEARCH_EXPORT std::vector<unsigned char> DrawCurvePlot(
  const std::vector<PlotCurve>& curves, const PlotAxes& axes, int width = 640, int height = 480);

/// DrawCurvePlot with recall and precision axes.
CWSHAPESEARCH_EXPORT std::vector<unsigned char> DrawPrecisionRecallPlot(
  const std::vector<PlotCurve>& curves, int width = 640, int height = 480);

} // namespace cw

#endif
