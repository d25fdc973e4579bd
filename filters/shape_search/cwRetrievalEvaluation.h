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

} // namespace cw

#endif
