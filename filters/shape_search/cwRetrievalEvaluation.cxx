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

namespace
{

// 5x7 glyphs, one byte per row (low 5 bits, bit 4 = leftmost), for the plot's few words.
const std::map<char, std::array<unsigned char, 7>>& Font()
{
  static const std::map<char, std::array<unsigned char, 7>> font = {
    { 'A', { { 0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11 } } },
    { 'B', { { 0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E } } },
    { 'C', { { 0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E } } },
    { 'D', { { 0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E } } },
    { 'E', { { 0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F } } },
    { 'F', { { 0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10 } } },
    { 'G', { { 0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F } } },
    { 'H', { { 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11 } } },
    { 'I', { { 0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E } } },
    { 'J', { { 0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C } } },
    { 'K', { { 0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11 } } },
    { 'L', { { 0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F } } },
    { 'M', { { 0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11 } } },
    { 'N', { { 0x11, 0x19, 0x15, 0x13, 0x11, 0x11, 0x11 } } },
    { 'O', { { 0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E } } },
    { 'P', { { 0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10 } } },
    { 'Q', { { 0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D } } },
    { 'R', { { 0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11 } } },
    { 'S', { { 0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E } } },
    { 'T', { { 0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04 } } },
    { 'U', { { 0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E } } },
    { 'V', { { 0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04 } } },
    { 'W', { { 0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A } } },
    { 'X', { { 0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11 } } },
    { 'Y', { { 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04 } } },
    { 'Z', { { 0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F } } },
    { '0', { { 0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E } } },
    { '1', { { 0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E } } },
    { '2', { { 0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F } } },
    { '3', { { 0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E } } },
    { '4', { { 0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02 } } },
    { '5', { { 0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E } } },
    { '6', { { 0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E } } },
    { '7', { { 0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08 } } },
    { '8', { { 0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E } } },
    { '9', { { 0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C } } },
    { '.', { { 0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C } } },
    { '-', { { 0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00 } } },
    { '(', { { 0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02 } } },
    { ')', { { 0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08 } } },
    { '%', { { 0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03 } } },
    { '=', { { 0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00 } } },
    { ',', { { 0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08 } } },
    { '<', { { 0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02 } } },
    { '/', { { 0x01, 0x01, 0x02, 0x04, 0x08, 0x10, 0x10 } } },
    { '+', { { 0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00 } } },
  };
  return font;
}

struct Canvas
{
  int W, H;
  std::vector<unsigned char> Rgb;
  void Set(int x, int y, const std::array<unsigned char, 3>& c)
  {
    if (x >= 0 && y >= 0 && x < this->W && y < this->H)
    {
      std::copy(
        c.begin(), c.end(), this->Rgb.begin() + 3 * (static_cast<std::size_t>(y) * this->W + x));
    }
  }
  void Line(
    double x0, double y0, double x1, double y1, const std::array<unsigned char, 3>& c, int thick)
  {
    const int steps = static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
    for (int i = 0; i <= steps; ++i)
    {
      const double t = static_cast<double>(i) / steps;
      const int x = static_cast<int>(std::lround(x0 + t * (x1 - x0)));
      const int y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
      for (int dx = -(thick / 2); dx <= thick / 2; ++dx)
      {
        for (int dy = -(thick / 2); dy <= thick / 2; ++dy)
        {
          this->Set(x + dx, y + dy, c);
        }
      }
    }
  }
  // Text with its top-left corner at (x, y) (y counts up from the bottom), scale s.
  void Text(int x, int y, const std::string& text, const std::array<unsigned char, 3>& c, int s)
  {
    for (char ch : text)
    {
      const auto it = Font().find(static_cast<char>(std::toupper(static_cast<unsigned char>(ch))));
      if (it != Font().end())
      {
        for (int r = 0; r < 7; ++r)
        {
          for (int b = 0; b < 5; ++b)
          {
            if (it->second[r] & (0x10 >> b))
            {
              for (int i = 0; i < s; ++i)
              {
                for (int j = 0; j < s; ++j)
                {
                  this->Set(x + b * s + i, y - r * s - j, c);
                }
              }
            }
          }
        }
      }
      x += 6 * s;
    }
  }
};

} // namespace

std::vector<unsigned char> DrawPrecisionRecallPlot(
  const std::vector<PlotCurve>& curves, int width, int height)
{
  return DrawCurvePlot(curves, PlotAxes{}, width, height);
}

std::vector<unsigned char> DrawCurvePlot(
  const std::vector<PlotCurve>& curves, const PlotAxes& axes, int width, int height)
{
  width = std::max(200, width);
  height = std::max(150, height);
  Canvas c{ width, height,
    std::vector<unsigned char>(static_cast<std::size_t>(width) * height * 3, 255) };
  const int left = 60, right = 20, bottom = 50, top = 20;
  const double pw = width - left - right, ph = height - bottom - top;
  auto X = [&](double v) { return left + v * pw; };
  auto Y = [&](double v) { return bottom + v * ph; };
  auto textWidth = [](const std::string& t, int s) { return static_cast<int>(t.size()) * 6 * s; };
  const std::array<unsigned char, 3> grid{ { 225, 225, 225 } }, black{ { 0, 0, 0 } };
  for (int i = 1; i <= 10; ++i)
  {
    c.Line(X(i / 10.0), Y(0), X(i / 10.0), Y(1), grid, 1);
    c.Line(X(0), Y(i / 10.0), X(1), Y(i / 10.0), grid, 1);
  }
  c.Line(X(0), Y(0), X(1), Y(0), black, 1);
  c.Line(X(0), Y(0), X(0), Y(1), black, 1);
  for (int k = 0; k < 3; ++k)
  {
    const std::string& xt = axes.XTicks[k];
    const std::string& yt = axes.YTicks[k];
    c.Text(static_cast<int>(X(0.5 * k)) - textWidth(xt, 1) / 2, bottom - 6, xt, black, 1);
    c.Text(left - 6 - textWidth(yt, 1), static_cast<int>(Y(0.5 * k)) + 3, yt, black, 1);
  }
  c.Text(static_cast<int>(X(0.5)) - textWidth(axes.XTitle, 2) / 2, 24, axes.XTitle, black, 2);
  // Vertical axis title, written letter by letter.
  const int n = static_cast<int>(axes.YTitle.size());
  for (int i = 0; i < n; ++i)
  {
    c.Text(8, static_cast<int>(Y(0.5)) + 6 * n - 12 * i, std::string(1, axes.YTitle[i]), black, 1);
  }
  int legendY = axes.LegendAtBottom ? static_cast<int>(Y(0)) + 24 * static_cast<int>(curves.size())
                                    : static_cast<int>(Y(1)) - 6;
  int legendWidth = 0;
  for (const auto& curve : curves)
  {
    legendWidth = std::max(legendWidth, textWidth(curve.Name, 2));
  }
  for (const auto& curve : curves)
  {
    for (std::size_t i = 0; i + 1 < curve.X.size() && i + 1 < curve.Y.size(); ++i)
    {
      c.Line(X(curve.X[i]), Y(curve.Y[i]), X(curve.X[i + 1]), Y(curve.Y[i + 1]), curve.Color, 3);
    }
    const int lx = static_cast<int>(X(1)) - std::max(110, legendWidth + 48);
    c.Line(lx, legendY - 7, lx + 30, legendY - 7, curve.Color, 3);
    c.Text(lx + 38, legendY, curve.Name, black, 2);
    legendY -= 24;
  }
  return c.Rgb;
}

} // namespace cw
