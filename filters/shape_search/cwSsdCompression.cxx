#include "cwSsdCompression.h"

#include "cwAtomicFile.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <thread>

namespace cw
{

namespace
{

template <typename F>
void ParallelFor(int count, int threads, F&& f)
{
  threads = std::max(1, std::min(threads, count));
  if (threads == 1)
  {
    for (int i = 0; i < count; ++i)
    {
      f(i);
    }
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
  {
    pool.emplace_back(
      [&, t]()
      {
        for (int i = t; i < count; i += threads)
        {
          f(i);
        }
      });
  }
  for (auto& th : pool)
  {
    th.join();
  }
}

constexpr char BasisMagic[8] = { 'C', 'W', 'S', 'S', 'D', 'B', 'A', 'S' };
constexpr std::uint32_t BasisVersion = 1;

} // namespace

SsdBasis TrainSsdBasis(const std::vector<const SsdDescriptor*>& sample, int dimensions, int threads)
{
  if (sample.empty())
  {
    throw std::invalid_argument("cannot train an SSD basis on no model");
  }
  const int n = sample[0]->GridSize;
  for (const auto* d : sample)
  {
    if (d->GridSize != n || d->E.size() != 8 * sample[0]->ComponentSize())
    {
      throw std::invalid_argument("SSD descriptors of different grid sizes");
    }
  }
  const Eigen::Index D = static_cast<Eigen::Index>(sample[0]->ComponentSize());
  const Eigen::Index M = static_cast<Eigen::Index>(sample.size());
  const int want = std::max(1, std::min<int>(dimensions, static_cast<int>(M)));
  SsdBasis basis;
  basis.GridSize = n;
  basis.TrainedModels = static_cast<int>(M);
  std::array<int, 8> kept{};
  ParallelFor(8, threads,
    [&](int c)
    {
      // Double precision throughout: the E vectors are highly correlated (the mean
      // dominates), so the small eigenvalues that the lower directions come from are lost
      // in a float Gram matrix, and U = X V / sqrt(lambda) amplifies what is lost.
      Eigen::MatrixXd X(D, M);
      for (Eigen::Index j = 0; j < M; ++j)
      {
        X.col(j) = Eigen::Map<const Eigen::VectorXf>(sample[j]->EComponent(c), D).cast<double>();
      }
      const Eigen::MatrixXd G = X.transpose() * X;
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
      const Eigen::VectorXd& lambda = eig.eigenvalues(); // ascending
      const double top = std::max(lambda[M - 1], 0.0);
      Eigen::MatrixXd V(M, want);
      int k = 0;
      for (; k < want; ++k)
      {
        const double l = lambda[M - 1 - k];
        if (!(l > 1e-10 * top) || !(l > 0.0))
        {
          break; // rank-deficient sample (identical or symmetric models)
        }
        V.col(k) = eig.eigenvectors().col(M - 1 - k) / std::sqrt(l);
      }
      basis.Axes[c] = (X * V.leftCols(k)).cast<float>();
      kept[c] = k;
    });
  // A component may be rank-deficient (a model symmetric about a plane has zero odd part);
  // pad with zero columns so every component has the same width.
  basis.Dimensions = *std::max_element(kept.begin(), kept.end());
  for (int c = 0; c < 8; ++c)
  {
    if (kept[c] < basis.Dimensions)
    {
      Eigen::MatrixXf padded = Eigen::MatrixXf::Zero(D, basis.Dimensions);
      padded.leftCols(kept[c]) = basis.Axes[c];
      basis.Axes[c] = std::move(padded);
    }
  }
  return basis;
}

void CompressSsd(const SsdBasis& basis, const SsdDescriptor& d, float* out)
{
  if (d.GridSize != basis.GridSize)
  {
    throw std::invalid_argument("SSD descriptor and basis of different grid sizes");
  }
  const Eigen::Index D = static_cast<Eigen::Index>(d.ComponentSize());
  const int k = basis.Dimensions;
  for (int c = 0; c < 8; ++c)
  {
    Eigen::Map<const Eigen::VectorXf> r(d.RComponent(c), D);
    Eigen::Map<const Eigen::VectorXf> e(d.EComponent(c), D);
    Eigen::Map<Eigen::VectorXf>(out + c * k, k) = basis.Axes[c].transpose() * r;
    Eigen::Map<Eigen::VectorXf>(out + (8 + c) * k, k) = basis.Axes[c].transpose() * e;
  }
}

std::vector<float> CompressSsd(const SsdBasis& basis, const SsdDescriptor& d)
{
  std::vector<float> out(basis.CompressedSize());
  CompressSsd(basis, d, out.data());
  return out;
}

std::array<double, 8> CompressedComponentDots(const float* a, const float* b, int k)
{
  std::array<double, 8> p{};
  for (int c = 0; c < 8; ++c)
  {
    const float* ar = a + c * k;
    const float* ae = a + (8 + c) * k;
    const float* br = b + c * k;
    const float* be = b + (8 + c) * k;
    float sum = 0.0f;
    for (int i = 0; i < k; ++i)
    {
      sum += ar[i] * be[i] + ae[i] * br[i];
    }
    p[c] = sum;
  }
  return p;
}

void CompressedSsdDistances(const float* query, const float* database, std::size_t count, int k,
  double* distances, int* flips, int threads)
{
  const std::size_t stride = static_cast<std::size_t>(16) * k;
  const int chunks = static_cast<int>(std::min<std::size_t>(count, 64));
  const std::size_t per = chunks > 0 ? (count + chunks - 1) / chunks : 0;
  ParallelFor(chunks, count >= 2048 ? threads : 1,
    [&](int chunk)
    {
      const std::size_t end = std::min(count, (chunk + 1) * per);
      for (std::size_t i = chunk * per; i < end; ++i)
      {
        const FlipDistance best =
          MinimumOverFlips(CompressedComponentDots(query, database + i * stride, k));
        distances[i] = best.Distance;
        if (flips)
        {
          flips[i] = best.Flip;
        }
      }
    });
}

void SaveSsdBasis(const SsdBasis& basis, const std::string& path)
{
  AtomicWrite(path,
    [&](const std::string& tmp)
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      const std::uint32_t header[4] = { BasisVersion, static_cast<std::uint32_t>(basis.GridSize),
        static_cast<std::uint32_t>(basis.Dimensions),
        static_cast<std::uint32_t>(basis.TrainedModels) };
      out.write(BasisMagic, sizeof BasisMagic);
      out.write(reinterpret_cast<const char*>(header), sizeof header);
      for (const auto& a : basis.Axes)
      {
        out.write(reinterpret_cast<const char*>(a.data()),
          static_cast<std::streamsize>(sizeof(float) * a.size()));
      }
      out.flush();
      return static_cast<bool>(out);
    });
}

SsdBasis LoadSsdBasis(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  char magic[8];
  std::uint32_t header[4];
  if (!in.read(magic, sizeof magic) || std::memcmp(magic, BasisMagic, sizeof magic) != 0 ||
    !in.read(reinterpret_cast<char*>(header), sizeof header))
  {
    throw std::runtime_error(path + ": not a Cutaway SSD basis file");
  }
  if (header[0] != BasisVersion || header[1] < 8 || header[1] > 256 || header[1] % 2 ||
    header[2] < 1 || header[2] > 4096)
  {
    throw std::runtime_error(path + ": unsupported SSD basis (version, grid or dimensions)");
  }
  SsdBasis basis;
  basis.GridSize = static_cast<int>(header[1]);
  basis.Dimensions = static_cast<int>(header[2]);
  basis.TrainedModels = static_cast<int>(header[3]);
  const Eigen::Index D =
    static_cast<Eigen::Index>(basis.GridSize / 2) * (basis.GridSize / 2) * (basis.GridSize / 2);
  for (auto& a : basis.Axes)
  {
    a.resize(D, basis.Dimensions);
    if (!in.read(reinterpret_cast<char*>(a.data()),
          static_cast<std::streamsize>(sizeof(float) * a.size())))
    {
      throw std::runtime_error(path + ": truncated SSD basis file");
    }
  }
  return basis;
}

} // namespace cw
