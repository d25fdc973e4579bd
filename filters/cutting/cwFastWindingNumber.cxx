#include "cwFastWindingNumber.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cw
{

namespace
{
constexpr int LeafSize = 8;
}

FastWindingNumber::FastWindingNumber(const TriangleMesh& mesh)
  : Triangles(mesh)
{
  const int n = static_cast<int>(mesh.Triangles.size());
  this->Order.resize(n);
  std::iota(this->Order.begin(), this->Order.end(), 0);
  std::vector<Eigen::Vector3d> centroids(n);
  for (int i = 0; i < n; ++i)
  {
    const auto& t = mesh.Triangles[i];
    centroids[i] = (mesh.Points[t[0]] + mesh.Points[t[1]] + mesh.Points[t[2]]) / 3.0;
  }
  if (n > 0)
  {
    this->Nodes.reserve(2 * n / LeafSize + 2);
    this->Build(0, n, centroids);
  }
}

int FastWindingNumber::Build(int begin, int end, std::vector<Eigen::Vector3d>& centroids)
{
  const int id = static_cast<int>(this->Nodes.size());
  this->Nodes.emplace_back();
  Node node;
  node.Lo = Eigen::Vector3d::Constant(HUGE_VAL);
  node.Hi = Eigen::Vector3d::Constant(-HUGE_VAL);
  node.Center.setZero();
  node.AreaNormal.setZero();
  Eigen::Vector3d cLo = node.Lo, cHi = node.Hi;
  double area = 0.0;
  for (int i = begin; i < end; ++i)
  {
    const auto& t = this->Triangles.Triangles[this->Order[i]];
    const Eigen::Vector3d& a = this->Triangles.Points[t[0]];
    const Eigen::Vector3d& b = this->Triangles.Points[t[1]];
    const Eigen::Vector3d& c = this->Triangles.Points[t[2]];
    const Eigen::Vector3d an = 0.5 * (b - a).cross(c - a);
    const double ai = an.norm();
    node.AreaNormal += an;
    node.Center += ai * centroids[this->Order[i]];
    area += ai;
    for (const Eigen::Vector3d* p : { &a, &b, &c })
    {
      node.Lo = node.Lo.cwiseMin(*p);
      node.Hi = node.Hi.cwiseMax(*p);
    }
    cLo = cLo.cwiseMin(centroids[this->Order[i]]);
    cHi = cHi.cwiseMax(centroids[this->Order[i]]);
  }
  node.Center = area > 0.0 ? Eigen::Vector3d(node.Center / area) : 0.5 * (node.Lo + node.Hi);
  for (int i = begin; i < end; ++i)
  {
    const auto& t = this->Triangles.Triangles[this->Order[i]];
    for (int k = 0; k < 3; ++k)
    {
      node.Radius = std::max(node.Radius, (this->Triangles.Points[t[k]] - node.Center).norm());
    }
  }
  node.Begin = begin;
  node.End = end;
  if (end - begin > LeafSize)
  {
    int axis = 0;
    (cHi - cLo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(this->Order.begin() + begin, this->Order.begin() + mid,
      this->Order.begin() + end,
      [&](int x, int y) { return centroids[x][axis] < centroids[y][axis]; });
    node.Left = this->Build(begin, mid, centroids);
    node.Right = this->Build(mid, end, centroids);
  }
  this->Nodes[id] = node;
  return id;
}

double FastWindingNumber::Exact(int triangle, const Eigen::Vector3d& q) const
{
  // Van Oosterom and Strackee's solid angle, as cw::GeneralizedWindingNumber.
  const auto& t = this->Triangles.Triangles[triangle];
  const Eigen::Vector3d a = this->Triangles.Points[t[0]] - q;
  const Eigen::Vector3d b = this->Triangles.Points[t[1]] - q;
  const Eigen::Vector3d c = this->Triangles.Points[t[2]] - q;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(numerator, denominator);
}

double FastWindingNumber::operator()(const Eigen::Vector3d& q) const
{
  if (this->Nodes.empty())
  {
    return 0.0;
  }
  double total = 0.0;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    const Eigen::Vector3d d = node.Center - q;
    const double distance = d.norm();
    if (distance > this->Accuracy * node.Radius)
    {
      total += d.dot(node.AreaNormal) / (distance * distance * distance);
    }
    else if (node.Left < 0)
    {
      for (int i = node.Begin; i < node.End; ++i)
      {
        total += this->Exact(this->Order[i], q);
      }
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
  return total / (4.0 * M_PI);
}

void FastWindingNumber::Overlapping(
  const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const
{
  if (this->Nodes.empty())
  {
    return;
  }
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[stack[--top]];
    if ((node.Lo.array() > hi.array()).any() || (node.Hi.array() < lo.array()).any())
    {
      continue;
    }
    if (node.Left < 0)
    {
      for (int i = node.Begin; i < node.End; ++i)
      {
        const int id = this->Order[i];
        const auto& t = this->Triangles.Triangles[id];
        Eigen::Vector3d tLo = this->Triangles.Points[t[0]], tHi = tLo;
        for (int k = 1; k < 3; ++k)
        {
          tLo = tLo.cwiseMin(this->Triangles.Points[t[k]]);
          tHi = tHi.cwiseMax(this->Triangles.Points[t[k]]);
        }
        if (!((tLo.array() > hi.array()).any() || (tHi.array() < lo.array()).any()))
        {
          out.push_back(id);
        }
      }
    }
    else
    {
      stack[top++] = node.Left;
      stack[top++] = node.Right;
    }
  }
}

} // namespace cw
