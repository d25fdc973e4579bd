#include "cwHeldOutRetrieval.h"

#include "cwAxisPermutation.h"
#include "cwSsdCompression.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>

namespace cw
{

namespace
{

template <typename F>
void ParallelFor(std::size_t count, int threads, F&& f)
{
  const std::size_t t = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
  if (t == 1)
  {
    for (std::size_t i = 0; i < count; ++i)
    {
      f(i);
    }
    return;
  }
  std::vector<std::thread> pool;
  for (std::size_t k = 0; k < t; ++k)
  {
    pool.emplace_back(
      [&, k]()
      {
        for (std::size_t i = k; i < count; i += t)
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

} // namespace

HeldOutDistances ComputeHeldOutSsdDistances(const std::vector<const SsdDescriptor*>& models,
  const std::vector<int>& classes, const HeldOutOptions& o)
{
  const std::size_t N = models.size();
  if (classes.size() != N)
  {
    throw std::invalid_argument("held-out retrieval: " + std::to_string(N) + " models but " +
      std::to_string(classes.size()) + " class ids");
  }
  if (o.Folds == 1 || o.Folds < 0 || o.Dimensions < 1 || o.Dimensions > 1000 ||
    o.TrainingSample < 1 || o.Threads < 1)
  {
    throw std::invalid_argument("held-out retrieval: folds must be 0 (leave one class out) or "
                                ">= 2, dimensions 1..1000, training sample and threads >= 1");
  }
  std::set<int> ids;
  for (int c : classes)
  {
    if (c >= 0)
    {
      ids.insert(c);
    }
  }
  if (ids.empty())
  {
    throw std::invalid_argument("held-out retrieval: no model has a class");
  }
  const int grid = models[0]->GridSize;
  const std::size_t D = models[0]->ComponentSize();
  for (const auto* m : models)
  {
    if (!m || m->GridSize != grid || m->R.size() != 8 * D || m->E.size() != 8 * D)
    {
      throw std::invalid_argument("held-out retrieval: descriptors of different grid sizes "
                                  "(or without their R or E components)");
    }
  }

  // Folds: class ids in order, dealt round-robin.
  const std::size_t K = o.Folds == 0 ? ids.size() : std::min<std::size_t>(o.Folds, ids.size());
  HeldOutDistances out;
  out.Folds.resize(K);
  std::vector<int> foldOf(N, -1);
  {
    std::size_t j = 0;
    for (int id : ids)
    {
      out.Folds[j % K].Classes.push_back(id);
      for (std::size_t i = 0; i < N; ++i)
      {
        if (classes[i] == id)
        {
          foldOf[i] = static_cast<int>(j % K);
        }
      }
      ++j;
    }
  }
  for (std::size_t f = 0; f < K; ++f)
  {
    auto& fold = out.Folds[f];
    std::vector<std::size_t> rest;
    for (std::size_t i = 0; i < N; ++i)
    {
      (foldOf[i] == static_cast<int>(f) ? fold.Evaluated : rest).push_back(i);
    }
    if (rest.empty())
    {
      throw std::invalid_argument("held-out retrieval: fold " + std::to_string(f) +
        " holds every model, so nothing is left to train its basis on (use more classes or "
        "more folds)");
    }
    // Evenly spaced, as the index samples its training models.
    const std::size_t M =
      std::min<std::size_t>(rest.size(), static_cast<std::size_t>(o.TrainingSample));
    for (std::size_t j = 0; j < M; ++j)
    {
      fold.Training.push_back(rest[M == rest.size() ? j : j * rest.size() / M]);
    }
  }

  // Axis permutations each model allows; permutation p is searched when any model allows it.
  if (!o.AxisVariances.empty() && o.AxisVariances.size() != N)
  {
    throw std::invalid_argument("held-out retrieval: axis variances for " +
      std::to_string(o.AxisVariances.size()) + " of " + std::to_string(N) + " models");
  }
  if (!o.AxisVariances.empty() && !(o.DegenerateRatio > 0.0 && o.DegenerateRatio <= 1.0))
  {
    throw std::invalid_argument("held-out retrieval: the degenerate ratio must be in (0, 1]");
  }
  std::vector<unsigned> allowed(N, 1u);
  unsigned searched = 1u;
  for (std::size_t i = 0; i < o.AxisVariances.size(); ++i)
  {
    allowed[i] = NearDegeneratePermutations(o.AxisVariances[i], o.DegenerateRatio);
    searched |= allowed[i];
  }
  const auto& permutations = AxisPermutations();

  // Dot products of every pair, per component, in double (see TrainSsdBasis); for the
  // permutations, of every model's E with every model's permuted R and E.
  const auto n = static_cast<Eigen::Index>(N);
  const auto d = static_cast<Eigen::Index>(D);
  std::array<Eigen::MatrixXd, 8> EE, ER; // EE(i, j) = <E_i, E_j>, ER(i, j) = <E_i, R_j>
  std::array<std::array<Eigen::MatrixXd, 8>, 6> EEP, ERP; // <E_i, P E_j>, <E_i, P R_j>
  ParallelFor(8, o.Threads,
    [&](std::size_t c)
    {
      Eigen::MatrixXd XE(d, n), XR(d, n);
      for (Eigen::Index j = 0; j < n; ++j)
      {
        XE.col(j) = Eigen::Map<const Eigen::VectorXf>(models[j]->EComponent(static_cast<int>(c)), d)
                      .cast<double>();
        XR.col(j) = Eigen::Map<const Eigen::VectorXf>(models[j]->RComponent(static_cast<int>(c)), d)
                      .cast<double>();
      }
      EE[c] = XE.transpose() * XE;
      ER[c] = XE.transpose() * XR;
      Eigen::VectorXf block(d);
      for (std::size_t p = 1; p < permutations.size(); ++p)
      {
        if (!(searched & (1u << p)))
        {
          continue;
        }
        int source = 0; // the component that permutation p turns into component c
        while (PermutedComponent(source, permutations[p]) != static_cast<int>(c))
        {
          ++source;
        }
        for (Eigen::Index j = 0; j < n; ++j)
        {
          PermuteOctantBlock(
            models[j]->EComponent(source), grid / 2, permutations[p], block.data());
          XR.col(j) = block.cast<double>(); // XR is done with: it holds P E, then P R
        }
        EEP[p][c] = XE.transpose() * XR;
        for (Eigen::Index j = 0; j < n; ++j)
        {
          PermuteOctantBlock(
            models[j]->RComponent(source), grid / 2, permutations[p], block.data());
          XR.col(j) = block.cast<double>();
        }
        ERP[p][c] = XE.transpose() * XR;
      }
    });

  out.Distances.assign(N * N, std::numeric_limits<double>::infinity());
  if (!o.AxisVariances.empty())
  {
    out.PermutedDistances.assign(N * N, std::numeric_limits<double>::infinity());
  }
  ParallelFor(K, o.Threads,
    [&](std::size_t f)
    {
      auto& fold = out.Folds[f];
      const std::vector<Eigen::Index> T(fold.Training.begin(), fold.Training.end());
      const auto M = static_cast<Eigen::Index>(T.size());
      const int want = std::max(1, std::min<int>(o.Dimensions, static_cast<int>(M)));
      std::array<Eigen::MatrixXd, 8> PR, PE; // k_c x N: every model in this fold's basis
      std::array<Eigen::MatrixXd, 8> A;      // L^(-1/2) V^T per component
      int width = 0;
      for (int c = 0; c < 8; ++c)
      {
        const Eigen::MatrixXd G = EE[c](T, T);
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
        const Eigen::VectorXd& lambda = eig.eigenvalues(); // ascending
        const double top = std::max(lambda[M - 1], 0.0);
        A[c].resize(want, M);
        int k = 0;
        for (; k < want; ++k)
        {
          const double l = lambda[M - 1 - k];
          if (!(l > 1e-10 * top) || !(l > 0.0))
          {
            break; // rank-deficient (as TrainSsdBasis)
          }
          A[c].row(k) = eig.eigenvectors().col(M - 1 - k).transpose() / std::sqrt(l);
        }
        A[c].conservativeResize(k, M);
        PE[c] = A[c] * EE[c](T, Eigen::all);
        PR[c] = A[c] * ER[c](T, Eigen::all);
        width = std::max(width, k);
      }
      fold.Dimensions = width;
      // Compressed rows in CompressSsd's layout, zero-padded to the widest component.
      const std::size_t stride = 16 * static_cast<std::size_t>(width);
      std::vector<float> rows(N * stride, 0.0f);
      for (std::size_t y = 0; y < N; ++y)
      {
        float* row = rows.data() + y * stride;
        for (int c = 0; c < 8; ++c)
        {
          for (Eigen::Index i = 0; i < PR[c].rows(); ++i)
          {
            row[c * width + i] = static_cast<float>(PR[c](i, static_cast<Eigen::Index>(y)));
            row[(8 + c) * width + i] = static_cast<float>(PE[c](i, static_cast<Eigen::Index>(y)));
          }
        }
      }
      for (std::size_t q : fold.Evaluated)
      {
        CompressedSsdDistances(rows.data() + q * stride, rows.data(), N, width,
          out.Distances.data() + q * N, nullptr, 1);
      }
      // The queries with their axes permuted, in the same basis, against the same rows.
      if (o.AxisVariances.empty())
      {
        return;
      }
      for (std::size_t q : fold.Evaluated)
      {
        std::copy_n(out.Distances.data() + q * N, N, out.PermutedDistances.data() + q * N);
      }
      const std::vector<Eigen::Index> Q(fold.Evaluated.begin(), fold.Evaluated.end());
      std::vector<float> permuted(stride, 0.0f);
      std::vector<double> row(N);
      for (std::size_t p = 1; p < permutations.size(); ++p)
      {
        if (!(searched & (1u << p)) || Q.empty())
        {
          continue;
        }
        std::array<Eigen::MatrixXd, 8> QR, QE; // k_c x |Q|
        for (int c = 0; c < 8; ++c)
        {
          QE[c] = A[c] * EEP[p][c](T, Q);
          QR[c] = A[c] * ERP[p][c](T, Q);
        }
        for (std::size_t j = 0; j < Q.size(); ++j)
        {
          const std::size_t q = fold.Evaluated[j];
          const auto col = static_cast<Eigen::Index>(j);
          for (int c = 0; c < 8; ++c)
          {
            for (Eigen::Index i = 0; i < QR[c].rows(); ++i)
            {
              permuted[c * width + i] = static_cast<float>(QR[c](i, col));
              permuted[(8 + c) * width + i] = static_cast<float>(QE[c](i, col));
            }
          }
          CompressedSsdDistances(permuted.data(), rows.data(), N, width, row.data(), nullptr, 1);
          double* best = out.PermutedDistances.data() + q * N;
          for (std::size_t t = 0; t < N; ++t)
          {
            if (((allowed[q] | allowed[t]) >> p) & 1u)
            {
              best[t] = std::min(best[t], row[t]);
            }
          }
        }
      }
    });
  return out;
}

} // namespace cw
