#include "cwBevel.h"

#include "cwCut.h"
#include "cwInteractiveCut.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>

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

/// A convex volume (one cell, box cuts): its bevelled planes intersected.
CuttingVolume BevelConvex(
  const CuttingVolume& volume, const Vector3d& v, double angle, const Extent& extent)
{
  CuttingVolume out;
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
}

/// Several cells without a profile (window volumes): bevel cells united with the volume.
/// Invalid where the union fails; endsOnly where only the end faces could be bevelled.
CuttingVolume BevelByUnion(const CuttingVolume& volume, const Vector3d& v, double angle,
  const Extent& extent, bool& endsOnly)
{
  endsOnly = false;
  CuttingVolume out = volume;
  out.TriangleFaces.clear(); // the united mesh has other triangles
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
    // faces only, as without radial bevels (the caller is told).
    endsOnly = true;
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

/// The point nearest p on all the planes (n, d): the least move; planes that depend on the
/// others (the two radial sides of a half-turn wedge, one plane) count once.
Vector3d OnPlanes(const Vector3d& p, const std::vector<Vector4d>& planes)
{
  // At most 3 planes (a section's and two faces'): fixed-size storage, no allocation.
  using Matrix = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 3, 3>;
  using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
  Matrix a(planes.size(), 3);
  Vector r(planes.size());
  for (size_t i = 0; i < planes.size(); ++i)
  {
    a.row(i) = planes[i].head<3>().transpose();
    r(i) = planes[i].w() - planes[i].head<3>().dot(p);
  }
  Eigen::CompleteOrthogonalDecomposition<Matrix> solver;
  solver.setThreshold(1e-10);
  solver.compute(a);
  return p + solver.solve(r);
}

/// Face k of a convex outward plane (n, d) turned toward v by angle about its line farthest
/// from the viewer among points (the line {n . x = d, t . x = min t . p}); false where the face
/// is not seen nearly edge-on (|n . v| >= cos 30°).
bool TurnPlane(const Vector4d& plane, const std::vector<Vector3d>& points, const Vector3d& v,
  double angle, Vector4d& turned)
{
  const Vector3d n = plane.head<3>();
  const double along = n.dot(v);
  if (std::abs(along) >= std::cos(M_PI / 6) || points.empty())
  {
    return false;
  }
  const Vector3d t = (v - along * n).normalized();
  double lowest = t.dot(points[0]);
  for (const Vector3d& p : points)
  {
    lowest = std::min(lowest, t.dot(p));
  }
  const Vector3d m = std::cos(angle) * n - std::sin(angle) * t;
  turned = Vector4d(m.x(), m.y(), m.z(), m.dot(plane.w() * n + lowest * t));
  return true;
}

/// Pairs of the mesh's triangles that cross each other.
size_t SelfIntersections(const TriangleMesh& mesh)
{
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Epick::Point_3> soupPoints;
  for (const Vector3d& p : mesh.Points)
  {
    soupPoints.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<std::vector<std::size_t>> soup;
  for (const auto& t : mesh.Triangles)
  {
    soup.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
  }
  using Surface = CGAL::Surface_mesh<Epick::Point_3>;
  Surface check;
  PMP::polygon_soup_to_polygon_mesh(soupPoints, soup, check);
  std::vector<std::pair<Surface::Face_index, Surface::Face_index>> pairs;
  PMP::self_intersections(check, std::back_inserter(pairs));
  return pairs.size();
}

/// Why a bevelled volume is not a closed, outward, self-intersection-free solid containing
/// the unbevelled one; empty where it is.
std::string Unsound(const CuttingVolume& volume, const CuttingVolume& out)
{
  if (!out.IsValid() || !IsClosedAndOriented(out.Mesh))
  {
    return "is not closed";
  }
  if (SignedVolume(out.Mesh) < SignedVolume(volume.Mesh) * (1.0 - 1e-9))
  {
    return "is smaller than the unbevelled one (turned faces crossed)";
  }
  // Crossings the bevel made: where the unbevelled volume crosses itself already (a window's
  // sheets offset farther than the surface's radius of curvature fold; the exact cut's winding
  // numbers take it as before), the bevelled one may cross itself no more.
  const size_t crossings = SelfIntersections(out.Mesh);
  if (crossings > 0 && crossings > SelfIntersections(volume.Mesh))
  {
    return "intersects itself (turned faces crossed)";
  }
  return {};
}

/// Tube and wedge cuts (volumes with a profile): the bevelled volume built directly, the same
/// polygon extruded through the same sections with its vertices moved onto the turned faces:
///  - the end faces (section planes u0, u1), each one plane turned about the line of the whole
///    end face farthest from the viewer;
///  - a wedge's radial faces (v0, v1): per section the plane through the radial edge and the
///    axis' tangent (one plane for a straight axis), turned about the line of the face
///    farthest from the viewer over the whole axis;
///  - an annular wedge's inner radius face (and the outer one where w1 < 1), a curved face: its
///    facets turned as below, fully where seen edge-on, not where seen face-on (nothing
///    jumps from facet to facet); an inner vertex stops at a tenth of its radius.
// A vertex is the point nearest its place on its faces' planes and its section plane (or the
// turned end plane). The mesh keeps
// the unbevelled volume's connectivity, closed by construction; the cells are its slabs'
// convex pieces as before (ExtrudeProfile). False where the result is not a closed, outward,
// self-intersection-free solid containing the unbevelled one.
bool BevelProfile(const CuttingVolume& volume, const Vector3d& v, double angle, CuttingVolume& out,
  std::string& problem)
{
  using Kind = ExtrusionProfile::EdgeKind;
  const ExtrusionProfile& profile = volume.Profile;
  const int m = static_cast<int>(profile.Polygon.size());
  const int count = static_cast<int>(profile.Sections.size());
  const std::vector<Vector3d> original = ProfilePoints(profile);
  auto at = [&](int i, int j) -> const Vector3d& { return original[size_t(i) * m + (j % m)]; };
  double area = 0.0; // the polygon's orientation (counter-clockwise: outward is d x T)
  for (int j = 0; j < m; ++j)
  {
    const Eigen::Vector2d& a = profile.Polygon[j];
    const Eigen::Vector2d& b = profile.Polygon[(j + 1) % m];
    area += a.x() * b.y() - a.y() * b.x();
  }
  const double orientation = area >= 0.0 ? 1.0 : -1.0;
  // Outward plane of edge e at section i: through the edge, containing the tangent.
  auto edgePlane = [&](int i, int e)
  {
    const Vector3d& q0 = at(i, e);
    const Vector3d n =
      (orientation * (at(i, e + 1) - q0).cross(profile.Sections[i].Tangent)).normalized();
    return Vector4d(n.x(), n.y(), n.z(), n.dot(q0));
  };
  const auto kind = [&](int e) { return profile.Edges[(e + m) % m]; };

  // Radial faces: per section and edge the turned plane, or none.
  std::map<std::pair<int, int>, Vector4d> turned;
  for (int e = 0; e < m; ++e)
  {
    if (kind(e) != Kind::Radial)
    {
      continue;
    }
    for (int i = 0; i < count; ++i)
    {
      const Vector4d plane = edgePlane(i, e);
      // The face's points over the axis, with those of a radial side in the same plane (a
      // half-turn wedge's two sides are one face).
      std::vector<Vector3d> face;
      for (int f = 0; f < m; ++f)
      {
        const Vector4d other = edgePlane(i, f);
        if (kind(f) != Kind::Radial ||
          !((other - plane).head<3>().norm() < 1e-9 &&
            std::abs(other.w() - plane.w()) <= 1e-9 * (1.0 + std::abs(plane.w()))))
        {
          continue;
        }
        for (int s = 0; s < count; ++s)
        {
          face.push_back(at(s, f));
          face.push_back(at(s, f + 1));
        }
      }
      Vector4d rotated;
      if (TurnPlane(plane, face, v, angle, rotated))
      {
        turned[{ i, e }] = rotated;
      }
    }
  }

  // Curved faces (a wedge's inner radius face, its outer one where w1 < 1): each facet's plane
  // n . x = d becomes n . x - d = g tan(angle) (v . x - c), c the lowest v . x of the face and
  // g = 1 where the facet is within 10 degrees of edge-on, 0 where it is within 30 degrees of
  // facing the viewer or away (as the planar faces), smoothly between: edge-on facets turn by
  // the angle about the face's farthest line, neighbouring facets' planes differ little, so
  // their intersections (the vertices) stay near the turned smooth face.
  const double slope = std::tan(angle);
  const double full = std::sin(M_PI / 18), none = std::cos(M_PI / 6);
  for (const Kind arc : { Kind::InnerArc, Kind::OuterArc })
  {
    double lowest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < count; ++i)
    {
      for (int e = 0; e < m; ++e)
      {
        if (kind(e) == arc)
        {
          lowest = std::min({ lowest, v.dot(at(i, e)), v.dot(at(i, e + 1)) });
        }
      }
    }
    for (int i = 0; i < count; ++i)
    {
      for (int e = 0; e < m; ++e)
      {
        if (kind(e) != arc)
        {
          continue;
        }
        const Vector4d plane = edgePlane(i, e);
        const double x = std::abs(plane.head<3>().dot(v));
        const double f = std::clamp((none - x) / (none - full), 0.0, 1.0);
        const double g = f * f * (3.0 - 2.0 * f);
        if (g > 0.0)
        {
          Vector4d rotated = plane - g * slope * Vector4d(v.x(), v.y(), v.z(), lowest);
          turned[{ i, e }] = rotated / rotated.head<3>().norm();
        }
      }
    }
  }

  // The vertices on their faces, at their section planes or the given end planes.
  auto place = [&](int i, int j, const Vector4d& sectionPlane)
  {
    const Vector3d& p = at(i, j);
    std::vector<Vector4d> planes = { sectionPlane };
    const int e0 = (j - 1 + m) % m, e1 = j;
    Vector4d faces[2];
    for (int f = 0; f < 2; ++f)
    {
      const auto r = turned.find({ i, f == 0 ? e0 : e1 });
      faces[f] = r != turned.end() ? r->second : edgePlane(i, f == 0 ? e0 : e1);
    }
    if (kind(e0) == kind(e1) && (kind(e0) == Kind::InnerArc || kind(e0) == Kind::OuterArc))
    {
      // Between two facets of a curved face, nearly parallel: their planes' mean, the vertex
      // kept on its ray from the axis (the facets' planes differ by more than their offsets
      // where g varies; their intersection would slide along the face).
      const Vector4d mean = (faces[0] + faces[1]) / (faces[0] + faces[1]).head<3>().norm();
      const Vector3d n = (edgePlane(i, e0) + edgePlane(i, e1)).head<3>().normalized();
      const Vector3d w = n.cross(profile.Sections[i].Tangent).normalized();
      planes.push_back(mean);
      planes.emplace_back(w.x(), w.y(), w.z(), w.dot(p));
    }
    else
    {
      planes.push_back(faces[0]);
      planes.push_back(faces[1]);
    }
    Vector3d q = OnPlanes(p, planes);
    if (kind(e0) == Kind::InnerArc || kind(e1) == Kind::InnerArc)
    {
      // Where the turned inner face would reach the axis (steep bevels, far from the pivot),
      // the vertex stops at a tenth of its radius: the section stays a simple polygon.
      const ExtrusionProfile::Frame& c = profile.Sections[i];
      auto radial = [&](const Vector3d& y)
      {
        const Vector3d r = y - c.Point;
        return Vector3d(r - r.dot(c.Tangent) * c.Tangent);
      };
      const Vector3d r0 = radial(p), r1 = radial(q);
      if (r1.dot(r0) < 0.1 * r0.squaredNorm())
      {
        q = c.Point + 0.1 * r0;
        const Vector3d n = sectionPlane.head<3>();
        q += c.Tangent * ((sectionPlane.w() - n.dot(q)) / n.dot(c.Tangent));
      }
    }
    return q;
  };
  auto sectionPlane = [&](int i)
  {
    const ExtrusionProfile::Frame& c = profile.Sections[i];
    return Vector4d(c.Tangent.x(), c.Tangent.y(), c.Tangent.z(), c.Tangent.dot(c.Point));
  };
  std::vector<Vector3d> points(original.size());
  for (int i = 0; i < count; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      points[size_t(i) * m + j] = place(i, j, sectionPlane(i));
    }
  }
  // The end faces, turned about the farthest line of the end polygon as its sides left it.
  // Each end vertex goes along its side faces onto the turned end plane; where that folds the
  // volume (side lines that converge past the end: steep bevels seen along the axis), along
  // the axis' tangent instead (the end polygon then the section's, projected: simple).
  Vector4d ends[2];
  bool endTurned[2] = { false, false };
  for (int end = 0; end < 2; ++end)
  {
    const int i = end == 0 ? 0 : count - 1;
    const Vector4d plane = end == 0 ? Vector4d(-sectionPlane(0)) : sectionPlane(i);
    const std::vector<Vector3d> face(
      points.begin() + size_t(i) * m, points.begin() + size_t(i + 1) * m);
    endTurned[end] = TurnPlane(plane, face, v, angle, ends[end]);
  }
  const std::vector<Vector3d> sides = points;
  for (const bool alongAxis : { false, true })
  {
    if (alongAxis && !endTurned[0] && !endTurned[1])
    {
      break;
    }
    points = sides;
    for (int end = 0; end < 2; ++end)
    {
      const int i = end == 0 ? 0 : count - 1;
      const Vector3d& tangent = profile.Sections[i].Tangent;
      const Vector3d n = ends[end].head<3>();
      for (int j = 0; j < m && endTurned[end]; ++j)
      {
        Vector3d& q = points[size_t(i) * m + j];
        q = alongAxis ? Vector3d(q + tangent * ((ends[end].w() - n.dot(q)) / n.dot(tangent)))
                      : place(i, j, ends[end]);
      }
    }
    out = ExtrudeProfile(
      profile, points, endTurned[0] ? &ends[0] : nullptr, endTurned[1] ? &ends[1] : nullptr);
    problem = Unsound(volume, out);
    if (problem.empty())
    {
      return true;
    }
  }
  return false;
}

/// Window cuts (volumes with WindowSheets): the bevelled volume built directly. The rim's
/// side faces (the quads sewn between the two sheets) turn toward the viewer: each rim column
/// (a point of R's boundary offset to either side, near copy N toward the viewer, far copy F)
/// turns by the angle about F in the plane of the column and the rim's outward direction o
/// (the mean outward normal of the column's two quads, perpendicular to the column; along the
/// surface): N moves along o by tan(angle) (t . (N - F)), t the view's part perpendicular to o,
/// as a planar face turned about its farthest line. The amount is scaled by how edge-on the
/// rim is there: fully where |o . v| <= cos 40°, smoothly to nothing at cos 30° (the planar
/// faces' limit), so nothing jumps along the rim. The mesh keeps its connectivity, closed by
/// construction; the cells are the prisms per triangle of R rebuilt on the moved points (as
/// cwWindowCut.cxx builds them). False where the mesh is not the sheets' layout or the result
/// is not a closed, outward, self-intersection-free solid containing the unbevelled one.
bool BevelWindow(const CuttingVolume& volume, const Vector3d& v, double angle, CuttingVolume& out,
  std::string& problem)
{
  const WindowSheets& sheets = volume.Sheets;
  const int np = sheets.Points;
  const std::vector<Vector3d>& points = volume.Mesh.Points;
  if (points.size() != size_t(2) * size_t(np))
  {
    problem = "does not have the window's two sheets";
    return false;
  }
  // Outward normals of the rim quads, from the outward mesh: the triangles joining the sheets,
  // keyed by their two columns.
  auto column = [np](int id) { return id < np ? id : id - np; };
  auto key = [](int a, int b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
  std::map<std::pair<int, int>, Vector3d> quads;
  for (const auto& t : volume.Mesh.Triangles)
  {
    const int tops = (t[0] < np) + (t[1] < np) + (t[2] < np);
    if (tops == 0 || tops == 3)
    {
      continue; // a sheet's triangle
    }
    int c[3] = { column(t[0]), column(t[1]), column(t[2]) };
    std::sort(c, c + 3);
    const int other = c[0] == c[1] ? c[2] : c[0];
    const Vector3d n = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    quads.emplace(key(c[1], other), Vector3d::Zero()).first->second += n;
  }
  const std::vector<int>& rim = sheets.Rim;
  const int r = static_cast<int>(rim.size());
  std::vector<Vector3d> normal(r);
  for (int k = 0; k < r; ++k)
  {
    const auto q = quads.find(key(rim[k], rim[(k + 1) % r]));
    if (rim[k] < 0 || rim[k] >= np || q == quads.end())
    {
      problem = "does not have the window's rim";
      return false;
    }
    normal[k] = q->second.norm() > 0 ? Vector3d(q->second.normalized()) : Vector3d::Zero();
  }
  const double slope = std::tan(angle);
  const double full = std::cos(40.0 * M_PI / 180.0), none = std::cos(M_PI / 6);
  // The walls' outward directions smoothed along the rim (a few [1 2 1] passes), so that a
  // noisy rim's moved copy does not cross itself where neighbouring normals disagree.
  for (int pass = 0; pass < 3; ++pass)
  {
    std::vector<Vector3d> smoothed(r);
    for (int k = 0; k < r; ++k)
    {
      smoothed[k] = normal[(k - 1 + r) % r] + 2.0 * normal[k] + normal[(k + 1) % r];
    }
    normal.swap(smoothed);
  }
  out = volume;
  out.TriangleFaces.clear(); // the cells are made again below
  std::vector<Vector3d>& moved = out.Mesh.Points;
  auto nearId = [&](int i) { return v.dot(points[i]) >= v.dot(points[np + i]) ? i : np + i; };
  std::vector<Vector3d> shift(r, Vector3d::Zero());
  std::vector<char> onRim(np, 0);
  for (int k = 0; k < r; ++k)
  {
    const int top = rim[k], bottom = np + rim[k];
    onRim[top] = 1;
    const bool topNear = nearId(top) == top;
    const Vector3d& near = points[topNear ? top : bottom];
    const Vector3d& far = points[topNear ? bottom : top];
    const Vector3d e = near - far;
    if (!(e.norm() > 0))
    {
      continue;
    }
    const Vector3d u = e.normalized();
    Vector3d o = normal[(k - 1 + r) % r] + normal[k];
    o -= o.dot(u) * u;
    if (!(o.norm() > 1e-12))
    {
      continue;
    }
    o.normalize();
    const double x = std::abs(o.dot(v));
    const double f = std::clamp((none - x) / (none - full), 0.0, 1.0);
    const double g = f * f * (3.0 - 2.0 * f);
    const Vector3d across = v - o.dot(v) * o; // |across| >= sin 30° where g > 0
    if (g > 0.0 && across.norm() > 0)
    {
      shift[k] = g * slope * (across.dot(e) / across.norm()) * o;
      moved[topNear ? top : bottom] += shift[k];
    }
  }
  // The near sheet's inner points follow (inverse squared distance to the rim's points), so
  // that its triangles along the rim stretch evenly instead of folding where the rim moves
  // farther than they are wide.
  for (int i = 0; i < np; ++i)
  {
    if (onRim[i])
    {
      continue;
    }
    double weights = 0.0;
    Vector3d sum = Vector3d::Zero();
    for (int k = 0; k < r; ++k)
    {
      const double w = 1.0 / std::max((points[i] - points[rim[k]]).squaredNorm(), 1e-300);
      weights += w;
      sum += w * shift[k];
    }
    // Along the surface only: the component along the point's own column dropped (the rim's
    // shifts do not cancel along the columns on a curved shell, and would pull the sheet in).
    Vector3d shifted = sum / weights;
    const Vector3d column = points[i] - points[np + i];
    if (column.norm() > 0)
    {
      shifted -= shifted.dot(column.normalized()) * column.normalized();
    }
    moved[nearId(i)] += shifted;
  }
  // The cells: a prism per triangle of R (top sheet), side planes through their quads' corners
  // (Newell normal) in a canonical order, so neighbours share them exactly; rim sides on the
  // boundary.
  std::set<std::pair<int, int>> rimEdges;
  for (int k = 0; k < r; ++k)
  {
    rimEdges.insert(key(rim[k], rim[(k + 1) % r]));
  }
  out.Cells.clear();
  for (const auto& t : out.Mesh.Triangles)
  {
    if (!(t[0] < np && t[1] < np && t[2] < np))
    {
      continue;
    }
    Vector3d center = Vector3d::Zero();
    for (int id : t)
    {
      center += (moved[id] + moved[np + id]) / 6.0;
    }
    ConvexCell cell;
    auto add = [&](Vector3d n, const Vector3d& through, bool boundary)
    {
      if (!(n.norm() > 0))
      {
        return;
      }
      n.normalize();
      Vector4d plane(n.x(), n.y(), n.z(), n.dot(through));
      if (n.dot(center) - plane.w() > 0.0)
      {
        plane = -plane;
      }
      cell.Planes.push_back(plane);
      cell.Boundary.push_back(boundary);
    };
    add((moved[t[1]] - moved[t[0]]).cross(moved[t[2]] - moved[t[0]]), moved[t[0]], true);
    add((moved[np + t[1]] - moved[np + t[0]]).cross(moved[np + t[2]] - moved[np + t[0]]),
      moved[np + t[0]], true);
    for (int j = 0; j < 3; ++j)
    {
      const auto edge = key(t[j], t[(j + 1) % 3]);
      const Vector3d q[4] = { moved[edge.first], moved[edge.second], moved[np + edge.second],
        moved[np + edge.first] };
      Vector3d n = Vector3d::Zero(), centroid = Vector3d::Zero();
      for (int i = 0; i < 4; ++i)
      {
        n += q[i].cross(q[(i + 1) % 4]);
        centroid += 0.25 * q[i];
      }
      add(n, centroid, rimEdges.count(edge) > 0);
    }
    if (cell.Planes.size() >= 4)
    {
      out.Cells.push_back(std::move(cell));
    }
  }
  problem = Unsound(volume, out);
  return problem.empty();
}

} // namespace

BevelResult BevelCuttingVolumeWithStatus(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees)
{
  BevelResult result;
  result.Volume = volume;
  const double angle = std::clamp(degrees, 0.0, 60.0) * M_PI / 180.0;
  if (!(angle > 0.0) || !(view.norm() > 0.0) || volume.Cells.empty() || !volume.IsValid())
  {
    return result;
  }
  const Vector3d v = view.normalized();
  const Extent extent = VolumeExtent(volume.Mesh);
  if (!volume.Profile.Empty())
  {
    CuttingVolume out;
    std::string problem;
    if (BevelProfile(volume, v, angle, out, problem))
    {
      result.Volume = std::move(out);
    }
    else
    {
      result.Complete = false;
      result.Problem = "the volume bevelled by " + std::to_string(int(std::lround(degrees))) +
        " degrees " + problem + "; cut without bevel (lower the bevel)";
    }
    return result;
  }
  if (!volume.Sheets.Empty())
  {
    CuttingVolume out;
    std::string problem;
    if (BevelWindow(volume, v, angle, out, problem))
    {
      result.Volume = std::move(out);
    }
    else
    {
      result.Complete = false;
      result.Problem = "the window volume bevelled by " +
        std::to_string(int(std::lround(degrees))) + " degrees " + problem +
        "; cut without bevel (lower the bevel)";
    }
    return result;
  }
  if (volume.Cells.size() == 1)
  {
    result.Volume = BevelConvex(volume, v, angle, extent);
    return result;
  }
  bool endsOnly = false;
  CuttingVolume out = BevelByUnion(volume, v, angle, extent, endsOnly);
  if (!out.IsValid())
  {
    result.Complete = false;
    result.Problem = "the bevel cells' union is not a closed manifold; cut without bevel";
    return result;
  }
  if (endsOnly)
  {
    result.Complete = false;
    result.Problem = "only the end faces could be bevelled (the union with the side bevels "
                     "is not a closed manifold)";
  }
  result.Volume = std::move(out);
  return result;
}

CuttingVolume BevelCuttingVolume(
  const CuttingVolume& volume, const Eigen::Vector3d& view, double degrees)
{
  return BevelCuttingVolumeWithStatus(volume, view, degrees).Volume;
}

} // namespace cw
