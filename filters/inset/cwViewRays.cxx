#include "cwViewRays.h"

#include "cwCancelPoll.h"
#include "cwModel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cw
{

struct ModelRayCaster::Internals
{
  std::vector<Eigen::Vector3d> Points;
  std::vector<std::array<int, 3>> Triangles;
  std::vector<int> PartOfTriangle;
  double Diagonal = 1.0;

  /// Casts the rays whose pixel index image is rayAt (-1 = no ray), testing only pixels
  /// x = x0 + k * step, y = y0 + k * step.
  void Cast(const CameraParameters& camera, int width, int height, const std::vector<int>& rayAt,
    int x0, int y0, int step, std::vector<ViewRay>& rays, const CancelFlag* cancel) const;
};

ModelRayCaster::ModelRayCaster(vtkPartitionedDataSetCollection* model)
  : I(new Internals)
{
  const unsigned int n = GetNumberOfParts(model);
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* part = GetPartMesh(model, i);
    if (!part || part->GetNumberOfCells() == 0)
    {
      continue;
    }
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(part);
    tri->PassLinesOff();
    tri->PassVertsOff();
    tri->Update();
    vtkPolyData* mesh = tri->GetOutput();
    const int offset = static_cast<int>(this->I->Points.size());
    for (vtkIdType k = 0; k < mesh->GetNumberOfPoints(); ++k)
    {
      double x[3];
      mesh->GetPoint(k, x);
      this->I->Points.emplace_back(x[0], x[1], x[2]);
    }
    vtkCellArray* polys = mesh->GetPolys();
    vtkIdType npts = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
    {
      if (npts == 3)
      {
        this->I->Triangles.push_back({ { offset + static_cast<int>(ids[0]),
          offset + static_cast<int>(ids[1]), offset + static_cast<int>(ids[2]) } });
        this->I->PartOfTriangle.push_back(static_cast<int>(i));
      }
    }
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : this->I->Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  this->I->Diagonal = this->I->Points.empty() ? 1.0 : std::max(1e-12, (hi - lo).norm());
}

ModelRayCaster::~ModelRayCaster() = default;

namespace
{
struct Frame
{
  Eigen::Vector3d Position, Forward, Right, Up;
  double Tan = 0.0;
};

Frame MakeFrame(const CameraParameters& c)
{
  Frame f;
  f.Position = { c.Position[0], c.Position[1], c.Position[2] };
  const Eigen::Vector3d focal(c.FocalPoint[0], c.FocalPoint[1], c.FocalPoint[2]);
  f.Forward = (focal - f.Position).normalized();
  const Eigen::Vector3d up(c.ViewUp[0], c.ViewUp[1], c.ViewUp[2]);
  f.Right = f.Forward.cross(up).normalized();
  f.Up = f.Right.cross(f.Forward);
  f.Tan = std::tan(0.5 * c.ViewAngle * M_PI / 180.0);
  return f;
}
} // namespace

void ModelRayCaster::Internals::Cast(const CameraParameters& camera, int width, int height,
  const std::vector<int>& rayAt, int x0, int y0, int step, std::vector<ViewRay>& rays,
  const CancelFlag* cancel) const
{
  // Every triangle projected onto the image; the rays of the pixels inside its projected box
  // tested exactly (Moller-Trumbore). The cost is the triangles plus the crossings, with no
  // spatial index: all rays leave the same eye point.
  const Frame f = MakeFrame(camera);
  const double aspect = static_cast<double>(width) / height;
  auto project = [&](const Eigen::Vector3d& p, double& px, double& py)
  {
    const Eigen::Vector3d d = p - f.Position;
    const double z = d.dot(f.Forward);
    if (z <= 1e-12)
    {
      return false;
    }
    px = (d.dot(f.Right) / (z * f.Tan * aspect) + 1.0) * 0.5 * width - 0.5;
    py = (d.dot(f.Up) / (z * f.Tan) + 1.0) * 0.5 * height - 0.5;
    return true;
  };
  for (size_t t = 0; t < this->Triangles.size(); ++t)
  {
    if (t % 4096 == 0)
    {
      PollCancel(cancel, "view rays");
    }
    const auto& tri = this->Triangles[t];
    const Eigen::Vector3d& a = this->Points[tri[0]];
    const Eigen::Vector3d& b = this->Points[tri[1]];
    const Eigen::Vector3d& c = this->Points[tri[2]];
    double xs[3], ys[3];
    bool front = project(a, xs[0], ys[0]) && project(b, xs[1], ys[1]) && project(c, xs[2], ys[2]);
    int xmin = 0, xmax = width - 1, ymin = 0, ymax = height - 1;
    if (front)
    {
      xmin = std::max(0, static_cast<int>(std::floor(std::min({ xs[0], xs[1], xs[2] }))));
      xmax = std::min(width - 1, static_cast<int>(std::ceil(std::max({ xs[0], xs[1], xs[2] }))));
      ymin = std::max(0, static_cast<int>(std::floor(std::min({ ys[0], ys[1], ys[2] }))));
      ymax = std::min(height - 1, static_cast<int>(std::ceil(std::max({ ys[0], ys[1], ys[2] }))));
    }
    // First tested pixel at or after the box's start on the x0 + k step lattice.
    auto first = [step](int lo, int origin)
    { return lo <= origin ? origin : origin + ((lo - origin + step - 1) / step) * step; };
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    for (int y = first(ymin, y0); y <= ymax; y += step)
    {
      for (int x = first(xmin, x0); x <= xmax; x += step)
      {
        const int r = rayAt[static_cast<size_t>(y) * width + x];
        if (r < 0)
        {
          continue;
        }
        ViewRay& ray = rays[r];
        const Eigen::Vector3d pv = ray.Direction.cross(e2);
        const double det = e1.dot(pv);
        if (std::abs(det) < 1e-300)
        {
          continue;
        }
        const double inv = 1.0 / det;
        const Eigen::Vector3d tv = ray.Origin - a;
        const double u = tv.dot(pv) * inv;
        if (u < 0.0 || u > 1.0)
        {
          continue;
        }
        const Eigen::Vector3d qv = tv.cross(e1);
        const double v = ray.Direction.dot(qv) * inv;
        if (v < 0.0 || u + v > 1.0)
        {
          continue;
        }
        const double dist = e2.dot(qv) * inv;
        if (dist <= 0.0)
        {
          continue;
        }
        RayHit h;
        h.Part = this->PartOfTriangle[t];
        h.T = dist;
        h.Point = ray.Origin + dist * ray.Direction;
        ray.Hits.push_back(h);
      }
    }
  }
  for (ViewRay& ray : rays)
  {
    std::sort(
      ray.Hits.begin(), ray.Hits.end(), [](const RayHit& p, const RayHit& q) { return p.T < q.T; });
  }
}

namespace
{
std::vector<ViewRay> MakeRays(const CameraParameters& camera, int width, int height,
  const std::vector<std::pair<int, int>>& pixels, std::vector<int>& rayAt)
{
  const Frame f = MakeFrame(camera);
  const double aspect = static_cast<double>(width) / height;
  std::vector<ViewRay> rays;
  rayAt.assign(static_cast<size_t>(width) * height, -1);
  for (const auto& px : pixels)
  {
    if (px.first < 0 || px.first >= width || px.second < 0 || px.second >= height)
    {
      continue;
    }
    ViewRay ray;
    ray.X = px.first;
    ray.Y = px.second;
    const double sx = (2.0 * (px.first + 0.5) / width - 1.0) * f.Tan * aspect;
    const double sy = (2.0 * (px.second + 0.5) / height - 1.0) * f.Tan;
    ray.Origin = f.Position;
    ray.Direction = (f.Forward + sx * f.Right + sy * f.Up).normalized();
    ray.SpreadPerDistance = 2.0 * f.Tan / height;
    rayAt[static_cast<size_t>(px.second) * width + px.first] = static_cast<int>(rays.size());
    rays.push_back(std::move(ray));
  }
  return rays;
}
} // namespace

std::vector<ViewRay> ModelRayCaster::CastPixels(const CameraParameters& camera, int width,
  int height, const std::vector<std::pair<int, int>>& pixels, const CancelFlag* cancel) const
{
  if (width <= 0 || height <= 0)
  {
    return {};
  }
  std::vector<int> rayAt;
  std::vector<ViewRay> rays = MakeRays(camera, width, height, pixels, rayAt);
  this->I->Cast(camera, width, height, rayAt, 0, 0, 1, rays, cancel);
  return rays;
}

std::vector<ViewRay> ModelRayCaster::CastGrid(
  const CameraParameters& camera, int width, int height, int stride, const CancelFlag* cancel) const
{
  stride = std::max(1, stride);
  if (width <= 0 || height <= 0)
  {
    return {};
  }
  std::vector<std::pair<int, int>> pixels;
  for (int y = stride / 2; y < height; y += stride)
  {
    for (int x = stride / 2; x < width; x += stride)
    {
      pixels.push_back({ x, y });
    }
  }
  std::vector<int> rayAt;
  std::vector<ViewRay> rays = MakeRays(camera, width, height, pixels, rayAt);
  this->I->Cast(camera, width, height, rayAt, stride / 2, stride / 2, stride, rays, cancel);
  for (ViewRay& r : rays)
  {
    r.SpreadPerDistance *= stride;
  }
  // Rays that miss the model carry nothing for the solver.
  rays.erase(
    std::remove_if(rays.begin(), rays.end(), [](const ViewRay& r) { return r.Hits.empty(); }),
    rays.end());
  return rays;
}

} // namespace cw
