#include "cwCut.h"

#include "cwResourceLimits.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <map>

namespace cw
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

/// Builds a CGAL mesh from a triangle soup, keeping the input orientation where the soup is a
/// valid polygon mesh (orienting it otherwise: non-manifold CAD seams). False when empty.
bool ToCgal(const TriangleMesh& in, Mesh& out)
{
  std::vector<Point> points;
  points.reserve(in.Points.size());
  for (const auto& p : in.Points)
  {
    points.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(in.Triangles.size());
  for (const auto& t : in.Triangles)
  {
    polygons.push_back({ static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
      static_cast<std::size_t>(t[2]) });
  }
  PMP::repair_polygon_soup(points, polygons);
  if (polygons.empty())
  {
    return false;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons))
  {
    PMP::orient_polygon_soup(points, polygons);
  }
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  return !out.is_empty();
}

Point Centroid(const Mesh& mesh, Mesh::Face_index f)
{
  double x = 0, y = 0, z = 0;
  int n = 0;
  for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
  {
    const Point& p = mesh.point(v);
    x += p.x();
    y += p.y();
    z += p.z();
    ++n;
  }
  return Point(x / n, y / n, z / n);
}

/// Appends the faces of mesh selected by keep (0: drop, 1: keep, -1: keep reversed), fanned
/// into triangles, merging vertices with identical coordinates through index.
template <typename Keep>
void Append(const Mesh& mesh, Keep keep, unsigned char flag,
  std::map<std::array<double, 3>, int>& index, CutResult& result)
{
  for (auto f : mesh.faces())
  {
    const int how = keep(f);
    if (how == 0)
    {
      continue;
    }
    const bool reverse = how < 0;
    std::vector<int> ids;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
    {
      const Point& p = mesh.point(v);
      const std::array<double, 3> key{ { p.x(), p.y(), p.z() } };
      auto it = index.find(key);
      if (it == index.end())
      {
        it = index.emplace(key, static_cast<int>(result.Mesh.Points.size())).first;
        result.Mesh.Points.emplace_back(p.x(), p.y(), p.z());
      }
      ids.push_back(it->second);
    }
    for (size_t j = 1; j + 1 < ids.size(); ++j)
    {
      std::array<int, 3> t{ { ids[0], ids[j], ids[j + 1] } };
      if (reverse)
      {
        std::swap(t[1], t[2]);
      }
      result.Mesh.Triangles.push_back(t);
      result.CutSurface.push_back(flag);
      result.NumberOfCapTriangles += flag;
    }
  }
}

} // namespace

double GeneralizedWindingNumber(const TriangleMesh& mesh, const Eigen::Vector3d& q)
{
  // Van Oosterom and Strackee's solid angle of each triangle.
  double total = 0.0;
  for (const auto& t : mesh.Triangles)
  {
    const Eigen::Vector3d a = mesh.Points[t[0]] - q;
    const Eigen::Vector3d b = mesh.Points[t[1]] - q;
    const Eigen::Vector3d c = mesh.Points[t[2]] - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * M_PI);
}

bool IsClosedAndOriented(const TriangleMesh& mesh)
{
  // Directed edges as sorted 64-bit keys (a std::map over all edges was ~10x slower on a
  // 100k-triangle part): a repeated key is an edge traversed twice the same way; every edge
  // needs its reverse.
  auto key = [](int a, int b)
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
      static_cast<std::uint32_t>(b);
  };
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * mesh.Triangles.size());
  for (const auto& t : mesh.Triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.push_back(key(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(directed.begin(), directed.end());
  if (std::adjacent_find(directed.begin(), directed.end()) != directed.end())
  {
    return false;
  }
  for (const std::uint64_t e : directed)
  {
    const std::uint64_t reverse = (e << 32) | (e >> 32);
    if (!std::binary_search(directed.begin(), directed.end(), reverse))
    {
      return false;
    }
  }
  return !mesh.Triangles.empty();
}

namespace
{
/// Merges points closer than about tolerance (grid snapping) and drops the triangles that
/// become degenerate: corefinement puts a part vertex that lies on the volume's surface and
/// the volume vertex made there at coordinates equal only up to rounding.
void Weld(CutResult& result, double tolerance)
{
  if (!(tolerance > 0.0))
  {
    return;
  }
  std::map<std::array<long long, 3>, int> cells;
  std::vector<int> to(result.Mesh.Points.size());
  std::vector<Eigen::Vector3d> points;
  for (size_t i = 0; i < result.Mesh.Points.size(); ++i)
  {
    const Eigen::Vector3d& p = result.Mesh.Points[i];
    const std::array<long long, 3> key{ { std::llround(p.x() / tolerance),
      std::llround(p.y() / tolerance), std::llround(p.z() / tolerance) } };
    auto it = cells.emplace(key, static_cast<int>(points.size())).first;
    if (it->second == static_cast<int>(points.size()))
    {
      points.push_back(p);
    }
    to[i] = it->second;
  }
  TriangleMesh mesh;
  mesh.Points = std::move(points);
  std::vector<unsigned char> flags;
  int caps = 0;
  for (size_t i = 0; i < result.Mesh.Triangles.size(); ++i)
  {
    const auto& t = result.Mesh.Triangles[i];
    const std::array<int, 3> u{ { to[t[0]], to[t[1]], to[t[2]] } };
    if (u[0] == u[1] || u[1] == u[2] || u[0] == u[2])
    {
      continue;
    }
    mesh.Triangles.push_back(u);
    flags.push_back(result.CutSurface[i]);
    caps += result.CutSurface[i];
  }
  result.Mesh = std::move(mesh);
  result.CutSurface = std::move(flags);
  result.NumberOfCapTriangles = caps;
}

/// Thrown from the corefinement visitor to abandon a cut.
struct Abandoned
{
  std::string Why;
};

/// Corefinement visitor that abandons the cut past a time limit or when asked to.
struct Watchdog : PMP::Corefinement::Default_visitor<Mesh>
{
  const CutParameters* Parameters = nullptr;
  const CancelFlag* Cancel = nullptr;
  std::chrono::steady_clock::time_point Start = std::chrono::steady_clock::now();

  void Check() const
  {
    // Cancelled is not caught by CutWith: it leaves CutPart as it is thrown.
    this->Cancel->Check("cut");
    if (this->Parameters->Abort && this->Parameters->Abort())
    {
      throw Abandoned{ "aborted" };
    }
    if (this->Parameters->TimeLimit > 0.0 &&
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count() >
        this->Parameters->TimeLimit)
    {
      throw Abandoned{ "the exact cut ran past its time limit of " +
        std::to_string(this->Parameters->TimeLimit) + " s" };
    }
  }
  void progress_filtering_intersections(double) const { this->Check(); }
  void triangulating_faces_step() const { this->Check(); }
  void edge_face_intersections_step() const { this->Check(); }
  void intersection_of_coplanar_faces_step() const { this->Check(); }
  void build_output_step() const { this->Check(); }
};

/// The cut; capsPerRegion classifies volume faces once per region when the part is closed.
CutResult CutWith(const TriangleMesh& part, const TriangleMesh& volume,
  const CutParameters& parameters, bool capsPerRegion)
{
  CutResult result;
  if (part.Triangles.empty())
  {
    result.Ok = true;
    return result;
  }
  try
  {
    Mesh tmPart, tmVolume;
    if (!ToCgal(part, tmPart))
    {
      result.Ok = true; // only degenerate triangles: nothing to cut
      return result;
    }
    if (!ToCgal(volume, tmVolume) || !CGAL::is_closed(tmVolume))
    {
      result.Error = "the cutting volume is empty or not closed";
      return result;
    }
    // The intersection polyline splits both surfaces into regions that lie wholly on one
    // side of the other surface: classify each region once, not each face.
    const bool partClosed = capsPerRegion && CGAL::is_closed(tmPart);
    auto partCut = tmPart.add_property_map<Mesh::Edge_index, bool>("e:cw_cut", false).first;
    auto volumeCut = tmVolume.add_property_map<Mesh::Edge_index, bool>("e:cw_cut", false).first;
    Watchdog watchdog;
    watchdog.Parameters = &parameters;
    watchdog.Cancel = parameters.Cancel ? parameters.Cancel : &GlobalCancel();
    PMP::corefine(tmPart, tmVolume,
      CGAL::parameters::throw_on_self_intersection(true).edge_is_constrained_map(partCut).visitor(
        watchdog),
      CGAL::parameters::throw_on_self_intersection(true).edge_is_constrained_map(volumeCut));
    auto partRegion = tmPart.add_property_map<Mesh::Face_index, std::size_t>("f:cw_region").first;
    auto volumeRegion =
      tmVolume.add_property_map<Mesh::Face_index, std::size_t>("f:cw_region").first;
    const std::size_t partRegions = PMP::connected_components(
      tmPart, partRegion, CGAL::parameters::edge_is_constrained_map(partCut));
    const std::size_t volumeRegions = PMP::connected_components(
      tmVolume, volumeRegion, CGAL::parameters::edge_is_constrained_map(volumeCut));

    // Part regions: exact for any part, since the volume is closed. A face on the volume's
    // boundary (coplanar) says nothing; the region's next face decides; all on it: kept.
    std::vector<signed char> partKeep(partRegions, -1);
    const CGAL::Side_of_triangle_mesh<Mesh, Kernel> insideVolume(tmVolume);
    std::map<std::array<double, 3>, int> index;
    Append(
      tmPart,
      [&](Mesh::Face_index f)
      {
        signed char& keep = partKeep[partRegion[f]];
        if (keep < 0)
        {
          const CGAL::Bounded_side side = insideVolume(Centroid(tmPart, f));
          if (side == CGAL::ON_BOUNDARY)
          {
            return 1;
          }
          keep = side == CGAL::ON_UNBOUNDED_SIDE ? 1 : 0;
        }
        return static_cast<int>(keep);
      },
      0, index, result);
    // Volume regions: one winding number per region where the part is closed (w is then 0 or
    // +-1 over the whole region); per face where it is open, because a region can pass from
    // inside to outside through a hole or crack of the part without crossing it. Caps face
    // the way the part does: reversed volume faces for an outward part (w > 0), the volume's
    // own orientation for an inside-out one.
    std::vector<signed char> volumeKeep(volumeRegions, 2);
    std::size_t classified = 0;
    Append(
      tmVolume,
      [&](Mesh::Face_index f)
      {
        signed char* keep = partClosed ? &volumeKeep[volumeRegion[f]] : nullptr;
        if (keep && *keep != 2)
        {
          return static_cast<int>(*keep);
        }
        if (++classified % 256 == 0)
        {
          watchdog.Cancel->Check("cut");
        }
        const Point c = Centroid(tmVolume, f);
        const double w = GeneralizedWindingNumber(part, Eigen::Vector3d(c.x(), c.y(), c.z()));
        const int how = std::abs(w) > parameters.WindingThreshold ? (w > 0 ? -1 : 1) : 0;
        if (keep)
        {
          *keep = static_cast<signed char>(how);
        }
        return how;
      },
      1, index, result);
    result.Ok = true;
  }
  catch (const Cancelled&)
  {
    throw;
  }
  catch (const Abandoned& a)
  {
    result = CutResult();
    result.Error = a.Why;
  }
  catch (const std::exception& e)
  {
    result = CutResult();
    result.Error = std::string("the part or the cutting volume self-intersects (") + e.what() +
      "); repair the part or use a different cut";
  }
  catch (...)
  {
    result = CutResult();
    result.Error = "the cut failed in CGAL corefinement";
  }
  return result;
}
} // namespace

CutResult CutPart(
  const TriangleMesh& part, const TriangleMesh& volume, const CutParameters& parameters)
{
  const CancelFlag& cancel = parameters.Cancel ? *parameters.Cancel : GlobalCancel();
  cancel.Check("cut"); // and from the corefinement visitor, mid-cut
  const double tolerance = 1e-10 * BoundingDiagonal(part.Points);
  CutResult result = CutWith(part, volume, parameters, true);
  Weld(result, tolerance);
  // Where the intersection only grazes the part (a cut plane through a ring of its vertices)
  // a region can hold faces on both sides; a closed part must give a closed result, so then
  // the caps are classified face by face.
  if (result.Ok && result.NumberOfCapTriangles > 0 && IsClosedAndOriented(part) &&
    !IsClosedAndOriented(result.Mesh))
  {
    result = CutWith(part, volume, parameters, false);
    Weld(result, tolerance);
  }
  return result;
}

} // namespace cw
