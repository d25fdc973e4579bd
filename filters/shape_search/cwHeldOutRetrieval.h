// The honest retrieval protocol for the compressed SSD descriptor (issue 22, item 1;
// Funkhouser et al. 2004, section 7.2 compresses with a PCA basis of the database). An index's
// basis is trained on the models it holds, so evaluating that index with its own models as
// queries lets every query's own distance transform span the subspace it is compressed in
// (its compressed self-match is all but exact, and its class-mates helped choose the axes). Here
// each query is compressed, with every model it is compared against, in a basis trained
// WITHOUT its class: leave one class out (a fold per class), or k-fold by class.
//
// One Gram matrix, many bases. The basis of a training set T is U = X_T V L^(-1/2), from the
// eigenpairs (V, L) of the Gram matrix X_T^T X_T of T's E components (cwSsdCompression.h).
// A model y then compresses to U^T E_y = L^(-1/2) V^T (X_T^T E_y) and U^T R_y likewise,
// which need only the dot products of T's E components with E_y and R_y. So the dot products
// of every pair of models (per component: <E_i, E_j> and <E_i, R_j>) are computed once, and
// each fold's basis and compressed vectors come from sub-blocks of them: exactly what
// TrainSsdBasis + CompressSsd give for T (in double precision), at the cost of one
// training rather than one per fold.
//
// Axis permutations (optional, HeldOutOptions::AxisVariances): a query's permuted
// descriptors are compressed in its fold's basis the same way, from the dot products of
// every model's E with every model's permuted R and E (5 more such products per
// component), and compared with the unpermuted database rows.
#ifndef cwHeldOutRetrieval_h
#define cwHeldOutRetrieval_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <array>
#include <cstddef>
#include <vector>

namespace cw
{

struct CWSHAPESEARCH_EXPORT HeldOutOptions
{
  /// 0 (default): leave one class out, a fold per class. K >= 2: k-fold by class, the
  /// classes (in id order) dealt round-robin into K folds.
  int Folds = 0;
  /// Eigenvectors per component, as the index's (ShapeIndexOptions::Dimensions). Default
  /// 100; 1..1000 (at most the training set's size).
  int Dimensions = 100;
  /// Models a fold's basis is trained on at most, evenly spaced over its training set, as
  /// the index trains (ShapeIndexOptions::PcaSample). Default 512; >= 1.
  int TrainingSample = 512;
  int Threads = 1; ///< >= 1
  /// Axis permutations (cwAxisPermutation.h): the principal variances of every model
  /// (BoundaryAxisVariances of its grid); query q is then also compared with model t with
  /// its axes permuted, by every permutation NearDegeneratePermutations(.., DegenerateRatio)
  /// allows for q or for t (HeldOutDistances::PermutedDistances). Empty (default): the 8
  /// axial flips only.
  std::vector<std::array<double, 3>> AxisVariances;
  double DegenerateRatio = 0.9; ///< (0, 1]; 1: only exactly equal variances
};

struct CWSHAPESEARCH_EXPORT HeldOutFold
{
  std::vector<int> Classes;           ///< the class ids held out
  std::vector<std::size_t> Evaluated; ///< the models of those classes: this fold's queries
  std::vector<std::size_t> Training;  ///< the models its basis was trained on (no Evaluated)
  int Dimensions = 0;                 ///< eigenvectors kept (max over components)
};

struct CWSHAPESEARCH_EXPORT HeldOutDistances
{
  /// N x N, row-major: row q holds the compressed distances (minimum over the 8 flips) from
  /// query q to every model, all compressed in the basis of q's fold. Rows of models in no
  /// fold (class < 0) are +infinity; EvaluateRetrieval leaves such models out.
  std::vector<double> Distances;
  /// With HeldOutOptions::AxisVariances: the same, minimized also over the axis
  /// permutations allowed for each pair; empty otherwise.
  std::vector<double> PermutedDistances;
  std::vector<HeldOutFold> Folds;
};

/// models: the component descriptors (R and E) of the whole database; classes[i] the class
/// of model i (< 0: unlabelled: never a query, always available for training).
/// Throws std::invalid_argument on mismatched sizes, mixed grids, no labelled model, bad
/// options or a fold that leaves nothing to train on.
CWSHAPESEARCH_EXPORT HeldOutDistances ComputeHeldOutSsdDistances(
  const std::vector<const SsdDescriptor*>& models, const std::vector<int>& classes,
  const HeldOutOptions& options = {});

} // namespace cw

#endif
