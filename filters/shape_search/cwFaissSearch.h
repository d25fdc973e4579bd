// FAISS (Debian's libfaiss-dev) for the compressed stage of shape search at scale (issue 22
// item 3; Funkhouser et al. 2004, section 5 and 7.2: the compressed descriptors are searched,
// the distance minimized over the 8 axial flips).
//
// The flips are folded into the query, not the database: the compressed distance at flip s is
// an inner product, d_s(q, b) = sum_c chi_c(s) (<qR_c, bE_c> + <qE_c, bR_c>) = -<x_s, b>, with
// x_s the query's E and R blocks swapped, block c signed -chi_c(s) (FlipFoldedQueries). So
// FAISS holds each model's compressed vector once, as `cutaway index` stored it, and is asked
// 8 maximum-inner-product queries; a model's distance is the minimum over its 8 scores. This
// is exact: a model among the first k by its minimum is among the first k of the query of its
// own best flip (every model ahead of it there is ahead of it overall), so the union of the 8
// top-k lists holds the true top k. The other folding, 8 flipped copies of every model,
// would need 8x the memory (51 GB at 1M models of 1600 floats) for the same arithmetic.
//
// Engines (CompressedSearch, cwShapeIndex.h):
// - FaissFlatSearch: exact; faiss::knn_inner_product, the search of faiss::IndexFlatIP, run
//   over the rows the ShapeIndex already holds (no copy). Same ids and order as the scan,
//   distances equal to float rounding.
// - FaissIvfPq: faiss::IndexIVFPQ (inner product, coarse quantizer IndexFlatIP), trained on
//   a sample of the rows and written beside the descriptor file (FaissIvfPqPath), approximate.
#ifndef cwFaissSearch_h
#define cwFaissSearch_h

#include "cwShapeIndex.h"
#include "cwshapesearchfaiss_export.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace faiss
{
struct Index;
}

namespace cw
{

/// The 8 maximum-inner-product queries of one compressed query (16 dimensions floats): row s
/// is x_s with <x_s, b> = -d_s(query, b) for every compressed descriptor b.
CWSHAPESEARCHFAISS_EXPORT std::vector<float> FlipFoldedQueries(const float* query, int dimensions);

/// Exact top `count` over `rows` compressed descriptors (16 dimensions floats each, the first
/// of them model `firstIndex`) by the compressed distance, min over the 8 flips, ties by index:
/// faiss::knn_inner_product of the 8 folded queries. threads: OpenMP threads FAISS may use.
CWSHAPESEARCHFAISS_EXPORT std::vector<ShapeSearchResult> FaissFlatTopK(const float* query,
  const float* database, std::size_t rows, int dimensions, std::size_t count,
  std::size_t firstIndex = 0, int threads = 1);

/// FaissFlatTopK over the rows the index holds (a shard's too).
CWSHAPESEARCHFAISS_EXPORT CompressedSearch FaissFlatSearch(
  const ShapeIndex& index, int threads = 1);

struct CWSHAPESEARCHFAISS_EXPORT IvfPqParameters
{
  /// Inverted lists (coarse centroids). Default 1024 (about sqrt of 1M models); >= 1, at
  /// most the training sample / 39 (FAISS's own minimum of 39 points per centroid); the
  /// sample must also hold 256 vectors (the 8-bit codes' centroids).
  int Lists = 1024;
  /// Product-quantizer sub-vectors; 0: 2 Dimensions (8 floats each, a byte per sub-vector:
  /// 200 bytes a model at 100 dimensions, vs 6400 flat). Must divide 16 Dimensions.
  int SubQuantizers = 0;
  /// Vectors the quantizers are trained on (evenly spaced rows). Default 65536.
  std::size_t TrainingSample = 65536;
  /// Lists visited per folded query. Default 32; 1..Lists.
  int Probes = 32;
  int Threads = 1;
};

/// An IVF-PQ over compressed descriptors (faiss::IndexIVFPQ, METRIC_INNER_PRODUCT).
class CWSHAPESEARCHFAISS_EXPORT FaissIvfPq
{
public:
  /// Trains on an evenly spaced sample of the rows and adds them all (model i = row i).
  /// Throws std::invalid_argument for parameters that do not fit the rows.
  FaissIvfPq(const float* database, std::size_t rows, int dimensions, const IvfPqParameters& p);
  /// Reads a file Save wrote; throws std::runtime_error naming it.
  explicit FaissIvfPq(const std::string& path);
  ~FaissIvfPq();
  FaissIvfPq(FaissIvfPq&&) noexcept;
  FaissIvfPq& operator=(FaissIvfPq&&) noexcept;

  void Save(const std::string& path) const;
  std::size_t Size() const;
  int Dimensions() const;
  /// The approximate top `count`; Distance is the PQ estimate of the compressed distance.
  /// Refined (rows: the Size() compressed descriptors it was built from, model i = row i;
  /// refine > 1): each folded query asks refine x count candidates, and their union is
  /// re-scored by the exact compressed distance (CompressedSsdDistances: min over the 8 flips,
  /// as the scan scores it), the first `count` by (distance, index) returned with exact
  /// distances. This is what FAISS's IndexRefineFlat does, over the rows the ShapeIndex already
  /// holds instead of the second copy of every vector IndexRefineFlat would store (and save).
  std::vector<ShapeSearchResult> Search(const float* query, std::size_t count, int probes,
    int threads = 1, const float* rows = nullptr, int refine = 1) const;

private:
  std::unique_ptr<faiss::Index> Index_;
};

/// DB/ivfpq-<descriptor file stem>.faiss: tied to one descriptor file; `cutaway index`
/// removes it when it writes a new one.
CWSHAPESEARCHFAISS_EXPORT std::string FaissIvfPqPath(const ShapeIndex& index);

/// Builds and saves the index's IVF-PQ (a whole index, not a shard). Throws.
CWSHAPESEARCHFAISS_EXPORT void BuildFaissIvfPq(const ShapeIndex& index, const IvfPqParameters& p);

/// Candidates per result the faiss-ivfpq engine re-scores exactly by default (FaissIvfPq::
/// Search's refine; filters/shape_search/README.md has the recall it buys).
constexpr int DefaultIvfPqRefine = 16;

/// The saved IVF-PQ as an engine, refined over the index's rows (refine 1: the PQ estimates
/// alone). Throws std::runtime_error naming the database when it has none for its current
/// descriptor file, or one of another size ("build it with `cutaway index DIR -o DB
/// --ivfpq`"), std::invalid_argument for refine < 1 or an index opened as a shard.
CWSHAPESEARCHFAISS_EXPORT CompressedSearch FaissIvfPqSearch(
  const ShapeIndex& index, int probes, int threads = 1, int refine = DefaultIvfPqRefine);

} // namespace cw

#endif
