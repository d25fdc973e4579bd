// The contextual dissimilarity measure of Jégou, Harzallah and Schmid (CVPR 2007) for shape
// search (issue 22 item 1): a model in a dense part of the database (many models close to it:
// a "hub", near every query) has its distances to a query scaled up, one in a sparse part
// scaled down, so that the nearest neighbours of a query are the models nearest it *for their
// neighbourhood*. Each model's neighbourhood radius r(i) is the mean of its distances to its k
// nearest models; a query's distance to model i is multiplied by sqrt(median r / r(i)), the
// one-step form of Jégou's update (alpha = 1/2: the geometric mean of the two models' factors,
// of which the query's own is the same for every candidate and so drops out of a ranking).
//
// The radii are taken from the light field (cwLightField.h), not from SSD: the light field
// needs no trained basis, so in eval-retrieval's held-out protocol the radii of the database
// models cannot carry the evaluated class through the basis, and on retrieval-dev they rank
// as well as radii of the combined distance (filters/shape_search/README.md has the figures).
// k = 10, Jégou's neighbourhood, chosen a priori; the README has the sweep showing that the
// figures hardly depend on it (k = 5 to 40). Computed by the index's finalization and stored
// ("neighbourhood-<G>.bin"); cutaway search scales by it unless --no-context.
//
// Hand-written: a mean of the k smallest distances and a square root, which no library offers
// as such (FAISS's kNN would serve for the SSD, but not for the light field's own distance).
#ifndef cwNeighbourhoodScale_h
#define cwNeighbourhoodScale_h

#include "cwshapesearch_export.h"

#include <cstddef>
#include <string>
#include <vector>

namespace cw
{

struct CWSHAPESEARCH_EXPORT NeighbourhoodParameters
{
  /// k: the neighbours whose mean distance is a model's radius, >= 1.
  int Neighbours = 10;
  /// At most this many models (evenly spaced in catalog order) are each model's possible
  /// neighbours: the radii cost count x min(count, Sample) light field distances (3.7 us
  /// each). Every model when count <= Sample (retrieval-dev's 380); beyond it a radius is
  /// the k-nearest mean within the sample, the same measure of local density at a coarser
  /// scale. >= Neighbours + 1.
  std::size_t Sample = 2048;
};

/// The mean of the k smallest finite values of row[0, size) other than index skip (skip >=
/// size: none); of all of them when fewer; 0 when there is none. k >= 1.
CWSHAPESEARCH_EXPORT double MeanOfNearest(
  const double* row, std::size_t size, std::size_t skip, int k);

/// Each model's neighbourhood radius by the light field: MeanOfNearest of its light field
/// distances to the sample models (NeighbourhoodParameters::Sample), itself left out. fields:
/// count x LightFieldSize floats (ShapeIndex::LightField's layout). Throws
/// std::invalid_argument for a fields size that is not count x LightFieldSize or bad
/// parameters.
CWSHAPESEARCH_EXPORT std::vector<float> LightFieldNeighbourhoodRadii(
  const std::vector<float>& fields, std::size_t count,
  const NeighbourhoodParameters& parameters = {}, int threads = 1);

/// The factor each model's distance to a query is multiplied by: sqrt(m / max(r(i), m / 1000))
/// with m the median of the finite radii, so 1 for a model of median density. All 1 when m is
/// 0 or there is no finite radius (a radius that is not finite: factor 1).
CWSHAPESEARCH_EXPORT std::vector<double> NeighbourhoodFactors(const std::vector<float>& radii);

/// The neighbourhood radii of an index ("neighbourhood-<G>.bin"): "CWNBHOOD", u32 version (1),
/// u32 count, u32 neighbours, u32 sample, count f32 (catalog order), u64 FNV-1a of everything
/// before it. Write is atomic (throws cw::WriteError); Read returns false for a missing,
/// truncated or corrupt file or one of another count.
CWSHAPESEARCH_EXPORT void WriteNeighbourhoodFile(const std::string& path,
  const std::vector<float>& radii, const NeighbourhoodParameters& parameters);
CWSHAPESEARCH_EXPORT bool ReadNeighbourhoodFile(const std::string& path, std::size_t count,
  std::vector<float>& radii, NeighbourhoodParameters* parameters = nullptr);

} // namespace cw

#endif
