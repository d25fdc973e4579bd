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

/// A precision-recall curve averaged over queries whose relevant sets are given per query
/// (the part-in-whole experiment, section 8.2: relevant = the models holding a part of the
/// query part's class), not by one class per model.
struct CWSHAPESEARCH_EXPORT PrecisionRecallCurve
{
  std::vector<double> Recall;    ///< 0.05, 0.10, ..., 1.0
  std::vector<double> Precision; ///< interpolated precision at each recall, mean over queries
  std::size_t Queries = 0;       ///< queries with at least one relevant model

  /// Area under the curve: the mean of the 20 interpolated precisions (the step curve's
  /// area over recall 0..1, each level standing for the 0.05 below it).
  double Area() const;
  /// Interpolated precision at one of the 20 recall levels (nearest level).
  double At(double recall) const;
};

/// distances and relevance are Q x N, row-major (row = query). relevance: 1 relevant, 0 not,
/// -1 not ranked at all (the query itself). Queries with nothing relevant are left out. Ties
/// are broken by the same fixed pseudo-random order as EvaluateRetrieval.
CWSHAPESEARCH_EXPORT PrecisionRecallCurve EvaluateRankings(const std::vector<double>& distances,
  const std::vector<signed char>& relevance, std::size_t candidates);

} // namespace cw

#endif
