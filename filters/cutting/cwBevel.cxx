#include "cwBevel.h"

#include "cwInteractiveCut.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace cw
{
namespace
{
using Eigen::Vector3d;
using Eigen::Vector4d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Extent
{
  Vector3d Center;
  double Size;
};

Extent VolumeExtent(const TriangleMesh& mesh)
{
  Vector3d lo = mesh.Points[0], hi = lo;
  for (const Vector3d& p : mesh.Points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return { 0.5 * (lo + hi), 4.0 * (hi - lo).norm() + 1.0 };
}

/// The rotated plane of face k of cell, or false when the face is not bevelled.
bool Bevel(const ConvexCell& cell, size_t k, const Vector3d& v, double angle, const Extent& extent,
  Vector4d& rotated)
{
  const Vector3d n = cell.Planes[k].head<3>();
  const double along = n.dot(v);
  if (std::abs(along) >= std::cos(M_PI / 6))
  {
    return false;
  }
  const Vector3d t = (v - along * n).normalized();
  const std::vector<Vector3d> face = ConvexCellFace(cell, k, extent.Center, extent.Size);
  if (face.size() < 3)
  {
    return false;
  }
  Vector3d pivot = face[0];
  for (const Vector3d& p : face)
  {
    if (p.dot(v) < pivot.dot(v))
    {
      pivot = p;
    }
  }
  const Vector3d m = (std::cos(angle) * n - std::sin(angle) * t).normalized();
  rotated = Vector4d(m.x(), m.y(), m.z(), m.dot(pivot));
  return true;
}

/// The closed mesh of a convex cell: the hull of its faces' corners.
TriangleMesh CellMesh(const ConvexCell& cell, const Extent& extent)
{
  // Each corner is computed once per face that meets there, with rounding differences of a few
  // ulps: merged, or the hull keeps near-duplicates as zero-area triangles (CGAL's debug
  // preconditions then refuse the volume in the exact cut).
  const double tolerance = 1e-9 * std::max(extent.Size, 1e-300);
  std::vector<Vector3d> corners;
  for (size_t k = 0; k < cell.Planes.size(); ++k)
  {
    for (const Vector3d& p : ConvexCellFace(cell, k, extent.Center, extent.Size))
    {
      const bool known = std::any_of(corners.begin(), corners.end(),
        [&](const Vector3d& q) { return (q - p).norm() <= tolerance; });
      if (!known)
      {
        corners.push_back(p);
      }
    }
  }
  return ConvexHull(corners);
}

bool ToMesh(const TriangleMesh& in, Mesh& out)
{
  std::vector<Kernel::Point_3> points;
  for (const Vector3d& p : in.Points)
  {
    points.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : in.Triangles)
  {
    polygons.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    return false;
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  return CGAL::is_closed(out);
}

TriangleMesh FromMesh(const Mesh& mesh)
{
  TriangleMesh out;
  std::vector<int> id(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), -1);
  for (auto v : mesh.vertices())
  {
    id[v] = static_cast<int>(out.Points.size());
    const auto& p = mesh.point(v);
    out.Points.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : mesh.faces())
  {
    std::vector<int> ids;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      ids.push_back(id[v]);
    }
    for (size_t j = 1; j + 1 < ids.size(); ++j)
    {
      out.Triangles.push_back({ { ids[0], ids[j], ids[j + 1] } });
    }
  }
  return out;
}

} // namespace

CuttingVolume BevelCuttingVolume(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees)
{
  const double angle = std::clamp(degrees, 0.0, 60.0) * M_PI / 180.0;
  if (!(angle > 0.0) || !(view.norm() > 0.0) || volume.Cells.empty() || !volume.IsValid())
  {
    return volume;
  }
  const Vector3d v = view.normalized();
  const Extent extent = VolumeExtent(volume.Mesh);
  CuttingVolume out;
  if (volume.Cells.size() == 1)
  {
    ConvexCell cell = volume.Cells[0];
    for (size_t k = 0; k < cell.Planes.size(); ++k)
    {
      Vector4d rotated;
      if (cell.Boundary[k] && Bevel(volume.Cells[0], k, v, angle, extent, rotated))
      {
        cell.Planes[k] = rotated;
      }
    }
    out.Mesh = CellMesh(cell, extent);
    out.Cells.push_back(std::move(cell));
    return out;
  }

  // Several cells: bevel cells on the end section planes (planes 0 and 1 of a section cell:
  // the bottom of the first cells, the top of the last ones; see cwCuttingVolume.cxx).
  out = volume;
  std::vector<ConvexCell> bevels;
  for (const ConvexCell& cell : volume.Cells)
  {
    for (size_t k = 0; k < 2 && k < cell.Planes.size(); ++k)
    {
      Vector4d rotated;
      if (!cell.Boundary[k] || !Bevel(cell, k, v, angle, extent, rotated))
      {
        continue;
      }
      ConvexCell bevel;
      bevel.Planes.push_back(-cell.Planes[k]); // outside the original face...
      bevel.Boundary.push_back(0);
      bevel.Planes.push_back(rotated); // ... inside the rotated one
      bevel.Boundary.push_back(1);
      for (size_t j = 2; j < cell.Planes.size(); ++j) // within the cell's sides
      {
        bevel.Planes.push_back(cell.Planes[j]);
        bevel.Boundary.push_back(cell.Boundary[j]);
      }
      bevels.push_back(std::move(bevel));
    }
  }
  if (bevels.empty())
  {
    return volume;
  }
  try
  {
    Mesh united;
    if (!ToMesh(volume.Mesh, united))
    {
      return CuttingVolume();
    }
    for (const ConvexCell& bevel : bevels)
    {
      const TriangleMesh wedge = CellMesh(bevel, extent);
      Mesh piece;
      if (wedge.Triangles.empty() || !ToMesh(wedge, piece))
      {
        continue; // a sliver: nothing to add
      }
      Mesh result;
      if (!PMP::corefine_and_compute_union(united, piece, result))
      {
        return CuttingVolume();
      }
      united = std::move(result);
    }
    PMP::triangulate_faces(united);
    out.Mesh = FromMesh(united);
  }
  catch (const std::exception&)
  {
    return CuttingVolume();
  }
  out.Cells.insert(out.Cells.end(), bevels.begin(), bevels.end());
  return out;
}

} // namespace cw
