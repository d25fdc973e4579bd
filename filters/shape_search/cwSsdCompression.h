// Compression of SSD descriptors (Funkhouser et al. 2004, section 7.2): each of the 8
// axial-flip components is projected onto the top eigenvectors (default 100) of the
// database's covariance, giving 2 x 8 x 100 = 1600 numbers per model, and distances at all
// 8 flips are computed from the compressed vectors.
//
// Which covariance. d(A, B) is made of dot products <R_A, E_B> and <E_A, R_B>. If U spans
// the E components of the database (U U^T E_B ~ E_B), then <R_A, E_B> ~ <U^T R_A, U^T E_B>
// whatever R_A is: the error is only the part of E_B outside the subspace, which is small
// because distance transforms are smooth. So both R and E are projected onto the eigenvectors
// of the E components' second-moment matrix (about zero, not the mean: dot products, not
// variances, must survive, and the mean is itself the top direction). The R grids, being
// spiky, would need far more than 100 dimensions of their own. Query and database vectors
// then have the same form; a query projected this way misses only what is orthogonal to all
// database distance transforms, as the paper argues.
//
// Training uses the Gram ("snapshot") form: for M sample models and D = (n/2)^3 voxels per
// component, eigenvectors of X X^T (D x D) come from those of X^T X (M x M), so training
// costs O(D M^2) per component rather than O(D^3).
#ifndef cwSsdCompression_h
#define cwSsdCompression_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// The per-component subspaces of a database.
struct CWSHAPESEARCH_EXPORT SsdBasis
{
  int GridSize = 0;
  int Dimensions = 0;    ///< eigenvectors kept per component (<= requested, <= rank)
  int TrainedModels = 0; ///< size of the training sample
  /// Per component: ComponentSize() x Dimensions, orthonormal columns.
  std::array<Eigen::MatrixXf, 8> Axes;

  /// Numbers per compressed descriptor: 2 * 8 * Dimensions.
  int CompressedSize() const { return 16 * this->Dimensions; }
};

/// Trains the basis on a sample of descriptors (only their E components are read).
/// dimensions: eigenvectors per component, default 100, 1..M. threads: >= 1.
/// Throws std::invalid_argument on an empty sample or mixed grid sizes.
CWSHAPESEARCH_EXPORT SsdBasis TrainSsdBasis(
  const std::vector<const SsdDescriptor*>& sample, int dimensions = 100, int threads = 1);

/// The compressed descriptor: [U_c^T R_c for c = 0..7][U_c^T E_c for c = 0..7], each block
/// Dimensions long. out must hold CompressedSize() floats.
CWSHAPESEARCH_EXPORT void CompressSsd(const SsdBasis& basis, const SsdDescriptor& d, float* out);
CWSHAPESEARCH_EXPORT std::vector<float> CompressSsd(const SsdBasis& basis, const SsdDescriptor& d);

/// The 8 component terms p_c of two compressed descriptors (see ComponentDots).
CWSHAPESEARCH_EXPORT std::array<double, 8> CompressedComponentDots(
  const float* a, const float* b, int dimensions);

/// Distances (minimized over the 8 flips) from one compressed query to count compressed
/// descriptors stored one after another; distances and flips (may be null) receive count
/// values. threads >= 1.
CWSHAPESEARCH_EXPORT void CompressedSsdDistances(const float* query, const float* database,
  std::size_t count, int dimensions, double* distances, int* flips = nullptr, int threads = 1);

/// Binary basis file (see README.md). Save writes atomically and throws cw::WriteError;
/// Load throws std::runtime_error naming the file and the problem.
CWSHAPESEARCH_EXPORT void SaveSsdBasis(const SsdBasis& basis, const std::string& path);
CWSHAPESEARCH_EXPORT SsdBasis LoadSsdBasis(const std::string& path);

} // namespace cw

#endif
