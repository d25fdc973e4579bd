#include "cwFaissSearch.h"

#include "cwSsdCompression.h"
#include "cwSsdDescriptor.h"

#include <faiss/IndexFlat.h>
#include <faiss/IndexIVFPQ.h>
#include <faiss/impl/FaissException.h>
#include <faiss/index_io.h>
#include <faiss/utils/distances.h>

#include <omp.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace cw
{

namespace
{

/// The first count results by (distance, index), in that order.
std::vector<ShapeSearchResult> FirstByDistance(
  std::vector<ShapeSearchResult> out, std::size_t count)
{
  const auto nearer = [](const ShapeSearchResult& a, const ShapeSearchResult& b)
  { return a.Distance < b.Distance || (a.Distance == b.Distance && a.Index < b.Index); };
  const std::size_t keep = std::min(count, out.size());
  std::partial_sort(
    out.begin(), out.begin() + static_cast<std::ptrdiff_t>(keep), out.end(), nearer);
  out.resize(keep);
  return out;
}

// The 8 per-flip top-k lists (scores -d_s, ids, -1 for none) -> the first `count` models by
// their minimum distance over the flips, ties by index.
std::vector<ShapeSearchResult> MergeFlips(const std::vector<float>& scores,
  const std::vector<faiss::Index::idx_t>& ids, std::size_t k, std::size_t count,
  std::size_t firstIndex)
{
  std::unordered_map<faiss::Index::idx_t, ShapeSearchResult> best;
  best.reserve(8 * k);
  for (int s = 0; s < 8; ++s)
  {
    for (std::size_t j = 0; j < k; ++j)
    {
      const faiss::Index::idx_t id = ids[s * k + j];
      if (id < 0)
      {
        continue;
      }
      const double d = -static_cast<double>(scores[s * k + j]);
      auto [it, fresh] = best.try_emplace(id, ShapeSearchResult{ firstIndex + id, d, s });
      if (!fresh && d < it->second.Distance)
      {
        it->second.Distance = d;
        it->second.Flip = s;
      }
    }
  }
  std::vector<ShapeSearchResult> out;
  out.reserve(best.size());
  for (const auto& [id, r] : best)
  {
    out.push_back(r);
  }
  return FirstByDistance(std::move(out), count);
}

} // namespace

std::vector<float> FlipFoldedQueries(const float* query, int k)
{
  const std::size_t stride = 16 * static_cast<std::size_t>(k);
  std::vector<float> x(8 * stride);
  for (int s = 0; s < 8; ++s)
  {
    float* xs = x.data() + s * stride;
    for (int c = 0; c < 8; ++c)
    {
      const float sign = -static_cast<float>(FlipSign(c, s));
      const float* qr = query + c * k;
      const float* qe = query + (8 + c) * k;
      for (int i = 0; i < k; ++i)
      {
        xs[c * k + i] = sign * qe[i];       // meets the model's R block c
        xs[(8 + c) * k + i] = sign * qr[i]; // meets the model's E block c
      }
    }
  }
  return x;
}

std::vector<ShapeSearchResult> FaissFlatTopK(const float* query, const float* database,
  std::size_t rows, int dimensions, std::size_t count, std::size_t firstIndex, int threads)
{
  const std::size_t k = std::min(count, rows);
  if (k == 0)
  {
    return {};
  }
  const std::vector<float> x = FlipFoldedQueries(query, dimensions);
  std::vector<float> scores(8 * k);
  std::vector<faiss::Index::idx_t> ids(8 * k);
  omp_set_num_threads(std::max(1, threads));
  faiss::knn_inner_product(x.data(), database, 16 * static_cast<std::size_t>(dimensions), 8, rows,
    k, scores.data(), ids.data());
  return MergeFlips(scores, ids, k, count, firstIndex);
}

CompressedSearch FaissFlatSearch(const ShapeIndex& index, int threads)
{
  return [&index, threads](const float* query, std::size_t count)
  {
    return FaissFlatTopK(query, index.CompressedMatrix().data(), index.RowEnd() - index.RowBegin(),
      index.Dimensions(), count, index.RowBegin(), threads);
  };
}

FaissIvfPq::FaissIvfPq(
  const float* database, std::size_t rows, int dimensions, const IvfPqParameters& p)
{
  const std::size_t d = 16 * static_cast<std::size_t>(dimensions);
  const int m = p.SubQuantizers > 0 ? p.SubQuantizers : 2 * dimensions;
  const std::size_t sample = std::min(rows, std::max<std::size_t>(1, p.TrainingSample));
  // FAISS's own minimums: 39 training vectors a list, and one a code of the 8-bit
  // sub-quantizers (256), or its k-means refuses.
  const std::size_t needed =
    std::max<std::size_t>(256, 39 * static_cast<std::size_t>(std::max(1, p.Lists)));
  if (p.Lists < 1 || sample < needed)
  {
    throw std::invalid_argument("IVF-PQ of " + std::to_string(p.Lists) + " lists needs at least " +
      std::to_string(needed) + " training vectors (39 a list, 256 for the 8-bit codes), have " +
      std::to_string(sample));
  }
  if (m < 1 || d % static_cast<std::size_t>(m) != 0)
  {
    throw std::invalid_argument("IVF-PQ: " + std::to_string(m) +
      " sub-quantizers do not divide the " + std::to_string(d) + " floats of a descriptor");
  }
  omp_set_num_threads(std::max(1, p.Threads));
  auto* quantizer = new faiss::IndexFlatIP(static_cast<faiss::Index::idx_t>(d));
  auto ivf = std::make_unique<faiss::IndexIVFPQ>(
    quantizer, d, static_cast<std::size_t>(p.Lists), m, 8, faiss::METRIC_INNER_PRODUCT);
  ivf->own_fields = true;
  ivf->nprobe = static_cast<std::size_t>(std::max(1, std::min(p.Probes, p.Lists)));
  std::vector<float> train(sample * d);
  for (std::size_t j = 0; j < sample; ++j)
  {
    const std::size_t i = sample == rows ? j : j * rows / sample;
    std::copy_n(database + i * d, d, train.data() + j * d);
  }
  try
  {
    ivf->train(static_cast<faiss::Index::idx_t>(sample), train.data());
    train = {};
    const std::size_t batch = 65536;
    for (std::size_t i = 0; i < rows; i += batch)
    {
      ivf->add(static_cast<faiss::Index::idx_t>(std::min(batch, rows - i)), database + i * d);
    }
  }
  catch (const faiss::FaissException& e)
  {
    throw std::invalid_argument(std::string("IVF-PQ: ") + e.what());
  }
  this->Index_ = std::move(ivf);
}

FaissIvfPq::FaissIvfPq(const std::string& path)
{
  try
  {
    this->Index_.reset(faiss::read_index(path.c_str()));
  }
  catch (const faiss::FaissException& e)
  {
    throw std::runtime_error(path + ": not a FAISS index: " + e.what());
  }
  if (!dynamic_cast<faiss::IndexIVFPQ*>(this->Index_.get()) || this->Index_->d % 16 != 0)
  {
    throw std::runtime_error(path + ": not an IVF-PQ of compressed SSD descriptors");
  }
}

FaissIvfPq::~FaissIvfPq() = default;
FaissIvfPq::FaissIvfPq(FaissIvfPq&&) noexcept = default;
FaissIvfPq& FaissIvfPq::operator=(FaissIvfPq&&) noexcept = default;

void FaissIvfPq::Save(const std::string& path) const
{
  const std::string tmp = path + ".tmp";
  try
  {
    faiss::write_index(this->Index_.get(), tmp.c_str());
  }
  catch (const faiss::FaissException& e)
  {
    throw std::runtime_error(path + ": cannot write: " + e.what());
  }
  std::filesystem::rename(tmp, path);
}

std::size_t FaissIvfPq::Size() const
{
  return static_cast<std::size_t>(this->Index_->ntotal);
}

int FaissIvfPq::Dimensions() const
{
  return static_cast<int>(this->Index_->d / 16);
}

std::vector<ShapeSearchResult> FaissIvfPq::Search(const float* query, std::size_t count, int probes,
  int threads, const float* rows, int refine) const
{
  const bool refined = rows && refine > 1;
  const std::size_t k =
    std::min(refined ? count * static_cast<std::size_t>(refine) : count, this->Size());
  if (k == 0)
  {
    return {};
  }
  const std::vector<float> x = FlipFoldedQueries(query, this->Dimensions());
  std::vector<float> scores(8 * k);
  std::vector<faiss::Index::idx_t> ids(8 * k);
  faiss::SearchParametersIVF params;
  params.nprobe = static_cast<std::size_t>(std::max(1, probes));
  omp_set_num_threads(std::max(1, threads));
  this->Index_->search(
    8, x.data(), static_cast<faiss::Index::idx_t>(k), scores.data(), ids.data(), &params);
  if (!refined)
  {
    return MergeFlips(scores, ids, k, count, 0);
  }
  std::vector<faiss::Index::idx_t> candidates;
  candidates.reserve(ids.size());
  for (const auto id : ids)
  {
    if (id >= 0)
    {
      candidates.push_back(id);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  const int dimensions = this->Dimensions();
  const std::size_t stride = 16 * static_cast<std::size_t>(dimensions);
  std::vector<ShapeSearchResult> out(candidates.size());
  for (std::size_t j = 0; j < candidates.size(); ++j)
  {
    const auto i = static_cast<std::size_t>(candidates[j]);
    double d;
    int flip;
    CompressedSsdDistances(query, rows + i * stride, 1, dimensions, &d, &flip, 1);
    out[j] = { i, d, flip };
  }
  return FirstByDistance(std::move(out), count);
}

std::string FaissIvfPqPath(const ShapeIndex& index)
{
  const std::string stem = std::filesystem::path(index.DescriptorFile()).stem().string();
  return (std::filesystem::path(index.Database()) / ("ivfpq-" + stem + ".faiss")).string();
}

void BuildFaissIvfPq(const ShapeIndex& index, const IvfPqParameters& p)
{
  if (index.RowBegin() != 0 || index.RowEnd() != index.Size())
  {
    throw std::invalid_argument("an IVF-PQ is built from the whole index, not a shard");
  }
  FaissIvfPq(index.CompressedMatrix().data(), index.Size(), index.Dimensions(), p)
    .Save(FaissIvfPqPath(index));
}

CompressedSearch FaissIvfPqSearch(const ShapeIndex& index, int probes, int threads, int refine)
{
  if (refine < 1)
  {
    throw std::invalid_argument("IVF-PQ refinement: " + std::to_string(refine) +
      " candidates per result (1 for none, or more)");
  }
  if (index.RowBegin() != 0 || index.RowEnd() != index.Size())
  {
    throw std::invalid_argument("an IVF-PQ searches the whole index, not a shard");
  }
  const std::string path = FaissIvfPqPath(index);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
  {
    throw std::runtime_error(index.Database() + ": no FAISS IVF-PQ index for " +
      index.DescriptorFile() + " (" + std::filesystem::path(path).filename().string() +
      "): build it with `cutaway index DIR -o " + index.Database() + " --ivfpq LISTS`");
  }
  auto ivf = std::make_shared<FaissIvfPq>(path);
  if (ivf->Size() != index.Size() || ivf->Dimensions() != index.Dimensions())
  {
    throw std::runtime_error(path + ": holds " + std::to_string(ivf->Size()) + " vectors of " +
      std::to_string(ivf->Dimensions()) + " dimensions, the index " + std::to_string(index.Size()) +
      " of " + std::to_string(index.Dimensions()) +
      ": rebuild it with `cutaway index ... --ivfpq LISTS`");
  }
  const float* rows = index.CompressedMatrix().data();
  return [ivf, probes, threads, rows, refine](const float* query, std::size_t count)
  { return ivf->Search(query, count, probes, threads, rows, refine); };
}

} // namespace cw
