#include "cwBevel.h"

#include "cwInteractiveCut.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <map>

namespace cw
{
namespace
{
using Eigen::Vector3d;
using Eigen::Vector4d;
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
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
    out.Points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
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

  // Several cells (tube and wedge cuts).
  out = volume;
  std::vector<ConvexCell> bevels;
  std::vector<TriangleMesh> pieces;                     // the meshes to unite with the volume
  std::map<std::pair<size_t, size_t>, Vector4d> turned; // (cell, plane): its turned plane

  // Radial faces of wedges (Boundary 2), one per slab and side, seen nearly edge-on. The faces
  // of one plane (all slabs of a side on a straight axis; both sides of a half-turn wedge) are
  // one face of the volume: they turn about the same line, the one of their union farthest
  // from the viewer, so the bevel is one plane and not a saw-tooth when the view has a
  // component along the axis. A bent axis gives each slab its own plane and line.
  struct Radial
  {
    size_t Cell, Plane;
    Vector3d N, T;
    double D;
    std::vector<Vector3d> Face;
  };
  std::vector<Radial> radial;
  for (size_t c = 0; c < volume.Cells.size(); ++c)
  {
    const ConvexCell& cell = volume.Cells[c];
    for (size_t k = 2; k < cell.Planes.size(); ++k)
    {
      const Vector3d n = cell.Planes[k].head<3>();
      const double along = n.dot(v);
      if (cell.Boundary[k] != 2 || std::abs(along) >= std::cos(M_PI / 6))
      {
        continue;
      }
      std::vector<Vector3d> face = ConvexCellFace(cell, k, extent.Center, extent.Size);
      if (face.size() >= 3)
      {
        radial.push_back(
          { c, k, n, (v - along * n).normalized(), cell.Planes[k].w(), std::move(face) });
      }
    }
  }
  const double tolerance = 1e-9 * extent.Size;
  std::vector<int> group(radial.size(), -1);
  for (size_t i = 0; i < radial.size(); ++i)
  {
    if (group[i] >= 0)
    {
      continue;
    }
    group[i] = static_cast<int>(i);
    double lowest = radial[i].T.dot(radial[i].Face[0]);
    std::vector<size_t> members;
    for (size_t j = i; j < radial.size(); ++j)
    {
      if (j == i ||
        (group[j] < 0 && (radial[j].N - radial[i].N).norm() < 1e-9 &&
          std::abs(radial[j].D - radial[i].D) <= tolerance))
      {
        group[j] = static_cast<int>(i);
        members.push_back(j);
        for (const Vector3d& p : radial[j].Face)
        {
          lowest = std::min(lowest, radial[i].T.dot(p));
        }
      }
    }
    double cellsVolume = 0.0;
    std::vector<TriangleMesh> cellMeshes;
    for (size_t j : members)
    {
      const Radial& r = radial[j];
      const ConvexCell& cell = volume.Cells[r.Cell];
      // The plane through the line {n . x = d, t . x = lowest} turned by the angle.
      const Vector3d m = std::cos(angle) * r.N - std::sin(angle) * r.T;
      ConvexCell bevel;
      bevel.Planes.push_back(-cell.Planes[r.Plane]); // outside the radial face...
      bevel.Boundary.push_back(0);
      bevel.Planes.emplace_back(m.x(), m.y(), m.z(), m.dot(r.D * r.N + lowest * r.T));
      bevel.Boundary.push_back(1); // ... inside the turned one
      turned[{ r.Cell, r.Plane }] = bevel.Planes.back();
      for (size_t k = 0; k < 2; ++k) // between the slab's section planes
      {
        bevel.Planes.push_back(cell.Planes[k]);
        bevel.Boundary.push_back(1); // where a neighbouring bevel cell covers it, no cap forms
      }
      // Over the face: bounded across its other edges (outer radius, inner radius or axis) by
      // the planes through them perpendicular to the face.
      Vector3d centroid = Vector3d::Zero();
      for (const Vector3d& p : r.Face)
      {
        centroid += p / double(r.Face.size());
      }
      for (size_t e = 0; e < r.Face.size(); ++e)
      {
        const Vector3d& a = r.Face[e];
        const Vector3d& b = r.Face[(e + 1) % r.Face.size()];
        bool section = false;
        for (size_t k = 0; k < 2; ++k)
        {
          const Vector4d& s = cell.Planes[k];
          section = section ||
            (std::abs(s.head<3>().dot(a) - s.w()) <= tolerance &&
              std::abs(s.head<3>().dot(b) - s.w()) <= tolerance);
        }
        if (section || (b - a).norm() <= tolerance)
        {
          continue;
        }
        // An outer or inner radius face of the cell (Boundary 1) on that edge bounds it, its
        // plane shared with the volume's face (no sliver between two nearly equal planes);
        // across the axis or a piece's inner side, the plane perpendicular to the face.
        bool arc = false;
        for (size_t k = 2; k < cell.Planes.size() && !arc; ++k)
        {
          const Vector4d& s = cell.Planes[k];
          if (k != r.Plane && cell.Boundary[k] == 1 &&
            std::abs(s.head<3>().dot(a) - s.w()) <= tolerance &&
            std::abs(s.head<3>().dot(b) - s.w()) <= tolerance)
          {
            bevel.Planes.push_back(s);
            arc = true;
          }
        }
        if (!arc)
        {
          Vector3d q = (b - a).cross(r.N).normalized();
          if (q.dot(centroid - a) > 0.0)
          {
            q = -q;
          }
          bevel.Planes.emplace_back(q.x(), q.y(), q.z(), q.dot(a));
        }
        bevel.Boundary.push_back(1);
      }
      cellMeshes.push_back(CellMesh(bevel, extent));
      cellsVolume += SignedVolume(cellMeshes.back());
      bevels.push_back(std::move(bevel));
    }
    // The cells of one planar face make one convex prism on a straight axis: its planes are
    // the cells' planes less those two neighbours share (opposite planes), without repeats; one
    // mesh and one union instead of one per slab (the hull of all their corners would keep
    // nearly collinear points as slivers). Where the prism is not their union (a bent axis:
    // the volumes differ), each cell is united on its own.
    const size_t first = bevels.size() - members.size();
    auto same = [&](const Vector4d& p, const Vector4d& q)
    { return (p.head<3>() - q.head<3>()).norm() < 1e-9 && std::abs(p.w() - q.w()) <= tolerance; };
    ConvexCell prism;
    for (size_t j = first; j < bevels.size(); ++j)
    {
      for (const Vector4d& p : bevels[j].Planes)
      {
        bool drop = std::any_of(
          prism.Planes.begin(), prism.Planes.end(), [&](const Vector4d& q) { return same(p, q); });
        for (size_t i = first; i < bevels.size() && !drop; ++i)
        {
          drop = std::any_of(bevels[i].Planes.begin(), bevels[i].Planes.end(),
            [&](const Vector4d& q) { return same(p, -q); });
        }
        if (!drop)
        {
          prism.Planes.push_back(p);
          prism.Boundary.push_back(1);
        }
      }
    }
    const TriangleMesh merged = CellMesh(prism, extent);
    if (!merged.Triangles.empty() &&
      std::abs(SignedVolume(merged) - cellsVolume) <= 1e-6 * std::max(cellsVolume, 1e-300))
    {
      pieces.push_back(merged);
    }
    else
    {
      pieces.insert(pieces.end(), cellMeshes.begin(), cellMeshes.end());
    }
  }

  // Bevel cells on the end section planes (planes 0 and 1 of a section cell: the bottom of the
  // first cells, the top of the last ones; see cwCuttingVolume.cxx), within the cell's sides.
  // With widen, a turned radial side takes its plane's place where it only widens the end bevel
  // (the corner between the two bevels filled); where it would cut into it (a view along the
  // axis turns it about a corner at this end), the plane stays.
  auto endBevels = [&](
                     bool widen, std::vector<ConvexCell>& cells, std::vector<TriangleMesh>& meshes)
  {
    for (size_t c = 0; c < volume.Cells.size(); ++c)
    {
      const ConvexCell& cell = volume.Cells[c];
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
          bevel.Boundary.push_back(cell.Boundary[j] ? 1 : 0);
        }
        for (size_t j = 2; j < cell.Planes.size() && widen; ++j)
        {
          const auto side = turned.find({ c, j });
          if (side == turned.end())
          {
            continue;
          }
          bool widens = true;
          for (size_t f = 0; f < bevel.Planes.size() && widens; ++f)
          {
            for (const Vector3d& p : ConvexCellFace(bevel, f, extent.Center, extent.Size))
            {
              widens = widens && side->second.head<3>().dot(p) - side->second.w() <= tolerance;
            }
          }
          if (widens)
          {
            bevel.Planes[j] = side->second;
          }
        }
        meshes.push_back(CellMesh(bevel, extent));
        cells.push_back(std::move(bevel));
      }
    }
  };

  // The union of the volume and the pieces (CGAL corefinement, exact constructions); false
  // where CGAL cannot make it a closed manifold.
  auto unite = [&](const std::vector<TriangleMesh>& list, TriangleMesh& mesh)
  {
    try
    {
      Mesh united;
      if (!ToMesh(volume.Mesh, united))
      {
        return false;
      }
      for (const TriangleMesh& wedge : list)
      {
        Mesh piece;
        if (wedge.Triangles.empty() || !ToMesh(wedge, piece))
        {
          continue; // a sliver: nothing to add
        }
        Mesh result;
        if (!PMP::corefine_and_compute_union(united, piece, result))
        {
          return false;
        }
        united = std::move(result);
      }
      PMP::triangulate_faces(united);
      mesh = FromMesh(united);
      // Rounded to doubles, exact points very close together can merge and triangles
      // collapse: the exact cut (cwCut.cxx) repairs the soup and needs it closed still.
      using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
      std::vector<Point> points;
      for (const Vector3d& p : mesh.Points)
      {
        points.emplace_back(p.x(), p.y(), p.z());
      }
      std::vector<std::vector<std::size_t>> polygons;
      for (const auto& t : mesh.Triangles)
      {
        polygons.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
      }
      PMP::repair_polygon_soup(points, polygons);
      if (polygons.empty() || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
      {
        return false;
      }
      CGAL::Surface_mesh<Point> repaired;
      PMP::polygon_soup_to_polygon_mesh(points, polygons, repaired);
      return CGAL::is_closed(repaired);
    }
    catch (const std::exception&)
    {
      return false;
    }
  };

  std::vector<ConvexCell> ends;
  endBevels(true, ends, pieces);
  bevels.insert(bevels.end(), ends.begin(), ends.end());
  if (bevels.empty())
  {
    return volume;
  }
  if (!unite(pieces, out.Mesh))
  {
    if (turned.empty())
    {
      return CuttingVolume();
    }
    // Radial and end bevels meeting along the zero-thickness edges of their turned planes (a
    // view with a component along the axis) can leave CGAL's union non-manifold: then the end
    // faces only, as without radial bevels.
    bevels.clear();
    pieces.clear();
    endBevels(false, bevels, pieces);
    if (bevels.empty())
    {
      return volume;
    }
    if (!unite(pieces, out.Mesh))
    {
      return CuttingVolume();
    }
  }
  out.Cells.insert(out.Cells.end(), bevels.begin(), bevels.end());
  return out;
}

} // namespace cw
