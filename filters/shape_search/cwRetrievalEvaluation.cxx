#include "cwRetrievalEvaluation.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace cw
{

RetrievalScores EvaluateRetrieval(
  const std::vector<double>& distances, const std::vector<int>& classes)
{
  const std::size_t N = classes.size();
  if (distances.size() != N * N)
  {
    throw std::invalid_argument("the distance matrix must be N x N for N labelled models");
  }
  std::map<int, std::size_t> classSize;
  for (int c : classes)
  {
    if (c >= 0)
    {
      ++classSize[c];
    }
  }
  RetrievalScores s;
  const int levels = 20;
  for (int l = 1; l <= levels; ++l)
  {
    s.Recall.push_back(static_cast<double>(l) / levels);
  }
  s.Precision.assign(levels, 0.0);
  std::vector<std::uint64_t> tie(N);
  for (std::size_t i = 0; i < N; ++i)
  {
    tie[i] = (i + 1) * 0x9E3779B97F4A7C15ull;
  }
  std::vector<std::size_t> order;
  for (std::size_t q = 0; q < N; ++q)
  {
    if (classes[q] < 0 || classSize[classes[q]] < 2)
    {
      continue;
    }
    const std::size_t relevant = classSize[classes[q]] - 1;
    order.clear();
    for (std::size_t i = 0; i < N; ++i)
    {
      if (i != q && classes[i] >= 0)
      {
        order.push_back(i);
      }
    }
    const double* row = distances.data() + q * N;
    std::sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b)
      { return row[a] < row[b] || (row[a] == row[b] && tie[a] < tie[b]); });
    std::size_t hits = 0, firstTier = 0, secondTier = 0;
    double dcg = 0.0;
    std::vector<double> precisionAtHit;
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      if (classes[order[k]] != classes[q])
      {
        continue;
      }
      ++hits;
      dcg += k == 0 ? 1.0 : 1.0 / std::log2(static_cast<double>(k + 1));
      firstTier += k < relevant ? 1 : 0;
      secondTier += k < 2 * relevant ? 1 : 0;
      precisionAtHit.push_back(static_cast<double>(hits) / (k + 1));
    }
    double ideal = 1.0;
    for (std::size_t k = 2; k <= relevant; ++k)
    {
      ideal += 1.0 / std::log2(static_cast<double>(k));
    }
    s.NearestNeighbor += !order.empty() && classes[order[0]] == classes[q] ? 1.0 : 0.0;
    s.FirstTier += static_cast<double>(firstTier) / relevant;
    s.SecondTier += static_cast<double>(secondTier) / relevant;
    s.Dcg += dcg / ideal;
    // Interpolated precision: the best precision at any recall >= r.
    for (int l = 0; l < levels; ++l)
    {
      const std::size_t need = static_cast<std::size_t>(std::ceil(s.Recall[l] * relevant - 1e-9));
      double best = 0.0;
      for (std::size_t h = std::max<std::size_t>(need, 1); h <= precisionAtHit.size(); ++h)
      {
        best = std::max(best, precisionAtHit[h - 1]);
      }
      s.Precision[l] += best;
    }
    ++s.Queries;
  }
  if (s.Queries > 0)
  {
    const double n = static_cast<double>(s.Queries);
    s.NearestNeighbor /= n;
    s.FirstTier /= n;
    s.SecondTier /= n;
    s.Dcg /= n;
    for (double& p : s.Precision)
    {
      p /= n;
    }
  }
  return s;
}

double PrecisionRecallCurve::Area() const
{
  double sum = 0.0;
  for (double p : this->Precision)
  {
    sum += p;
  }
  return this->Precision.empty() ? 0.0 : sum / static_cast<double>(this->Precision.size());
}

double PrecisionRecallCurve::At(double recall) const
{
  std::size_t best = 0;
  for (std::size_t l = 0; l < this->Recall.size(); ++l)
  {
    if (std::abs(this->Recall[l] - recall) < std::abs(this->Recall[best] - recall))
    {
      best = l;
    }
  }
  return this->Precision.empty() ? 0.0 : this->Precision[best];
}

PrecisionRecallCurve EvaluateRankings(const std::vector<double>& distances,
  const std::vector<signed char>& relevance, std::size_t candidates)
{
  if (candidates == 0 || distances.size() % candidates != 0 || relevance.size() != distances.size())
  {
    throw std::invalid_argument(
      "distances and relevance must both be queries x candidates, row-major");
  }
  const std::size_t Q = distances.size() / candidates;
  PrecisionRecallCurve curve;
  const int levels = 20;
  for (int l = 1; l <= levels; ++l)
  {
    curve.Recall.push_back(static_cast<double>(l) / levels);
  }
  curve.Precision.assign(levels, 0.0);
  std::vector<std::uint64_t> tie(candidates);
  for (std::size_t i = 0; i < candidates; ++i)
  {
    tie[i] = (i + 1) * 0x9E3779B97F4A7C15ull;
  }
  std::vector<std::size_t> order;
  std::vector<double> precisionAtHit;
  for (std::size_t q = 0; q < Q; ++q)
  {
    const double* row = distances.data() + q * candidates;
    const signed char* rel = relevance.data() + q * candidates;
    order.clear();
    std::size_t relevant = 0;
    for (std::size_t i = 0; i < candidates; ++i)
    {
      if (rel[i] >= 0)
      {
        order.push_back(i);
        relevant += rel[i] > 0 ? 1 : 0;
      }
    }
    if (relevant == 0)
    {
      continue;
    }
    std::sort(order.begin(), order.end(),
      [&](std::size_t a, std::size_t b)
      { return row[a] < row[b] || (row[a] == row[b] && tie[a] < tie[b]); });
    precisionAtHit.clear();
    std::size_t hits = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
    {
      if (rel[order[k]] > 0)
      {
        ++hits;
        precisionAtHit.push_back(static_cast<double>(hits) / static_cast<double>(k + 1));
      }
    }
    // Interpolated precision: the best precision at any recall >= r.
    for (int l = 0; l < levels; ++l)
    {
      const std::size_t need =
        static_cast<std::size_t>(std::ceil(curve.Recall[l] * relevant - 1e-9));
      double best = 0.0;
      for (std::size_t h = std::max<std::size_t>(need, 1); h <= precisionAtHit.size(); ++h)
      {
        best = std::max(best, precisionAtHit[h - 1]);
      }
      curve.Precision[l] += best;
    }
    ++curve.Queries;
  }
  if (curve.Queries > 0)
  {
    for (double& p : curve.Precision)
    {
      p /= static_cast<double>(curve.Queries);
    }
  }
  return curve;
}

} // namespace cw
