#include "cwSurfaceWindow.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <queue>
#include <unordered_map>

namespace cw
{
namespace
{
using Eigen::Vector3d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using PathTraits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<PathTraits>;
using FaceTraits = CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>;
using FaceTree = CGAL::AABB_tree<FaceTraits>;
using Segments = std::vector<Kernel::Segment_3>;
using SegmentPrimitive = CGAL::AABB_segment_primitive<Kernel, Segments::const_iterator>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, SegmentPrimitive>>;

Point P(const Vector3d& v)
{
  return Point(v.x(), v.y(), v.z());
}

Vector3d V(const Point& p)
{
  return Vector3d(p.x(), p.y(), p.z());
}

/// The closed polyline resampled so that no segment is longer than spacing.
std::vector<Vector3d> Densify(const std::vector<Vector3d>& curve, double spacing)
{
  std::vector<Vector3d> out;
  for (size_t i = 0; i < curve.size(); ++i)
  {
    const Vector3d &a = curve[i], &b = curve[(i + 1) % curve.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < n; ++k)
    {
      out.push_back(a + (b - a) * (double(k) / n));
    }
  }
  return out;
}

} // namespace

double SurfaceRegion::Area() const
{
  double a = 0.0;
  for (const auto& t : this->Triangles)
  {
    a += 0.5 *
      (this->Points[t[1]] - this->Points[t[0]])
        .cross(this->Points[t[2]] - this->Points[t[0]])
        .norm();
  }
  return a;
}

struct SurfaceWindow::Internal
{
  SurfaceWindowParameters Parameters;
  std::vector<Vector3d> Points, Normals; ///< the oriented, merged shell
  std::vector<std::array<int, 3>> Faces; ///< the window side's faces and those crossing it
  std::vector<double> S;                 ///< per point: signed distance (+ inside)
  double Max = 0.0, MeanEdge = 0.0;
  bool Valid = false;
  // What the geodesic field is made from, kept until it is made (MakeField): the sides, the
  // straight distances to the curve (signed: the field before the geodesics), the curve.
  std::vector<signed char> Side;
  signed char Inside = 1;
  std::vector<double> Straight;
  std::vector<Vector3d> Curve;
  std::vector<std::vector<int>> Neighbours;
  double Band = 0.0;
  std::once_flag FieldOnce;

  void MakeField();
  void Field()
  {
    std::call_once(this->FieldOnce, [this] { this->MakeField(); });
  }

  SurfaceRegion Region(double u)
  {
    this->Field();
    return this->RegionOf(u, this->S, this->Max);
  }

  /// R at erosion u * max of the field S (0 <= S < max inside).
  SurfaceRegion RegionOf(double u, const std::vector<double>& field, double max) const
  {
    SurfaceRegion r;
    if (!this->Valid || !(u < 1.0))
    {
      return r;
    }
    const double e = std::max(0.0, u) * max;
    // Values within delta of the level move to delta from it, on their own side (the region
    // neither grows nor shrinks on average), so that no contour point falls near a vertex: R
    // has no slivers along its rim, which a bevel's moved rim would fold (Bevel.
    // WindowsBevelFromObliqueViews: at 0.02 mean edges it crossed itself from 30 degrees).
    const double delta = 0.15 * this->MeanEdge;
    auto value = [&](int v)
    {
      const double s = field[v];
      return std::abs(s - e) < delta ? (s < e ? e - delta : e + delta) : s;
    };
    std::unordered_map<int, int> pointOf;
    std::map<std::pair<int, int>, int> edgePoint;
    auto vertex = [&](int v)
    {
      auto it = pointOf.find(v);
      if (it != pointOf.end())
      {
        return it->second;
      }
      const int id = static_cast<int>(r.Points.size());
      r.Points.push_back(this->Points[v]);
      r.Normals.push_back(this->Normals[v]);
      pointOf[v] = id;
      return id;
    };
    auto crossing = [&](int in, int out)
    {
      const auto key = std::make_pair(std::min(in, out), std::max(in, out));
      auto it = edgePoint.find(key);
      if (it != edgePoint.end())
      {
        return it->second;
      }
      const double si = value(in), so = value(out);
      const double t = (si - e) / (si - so); // from the inside point
      const int id = static_cast<int>(r.Points.size());
      r.Points.push_back((1 - t) * this->Points[in] + t * this->Points[out]);
      Vector3d n = (1 - t) * this->Normals[in] + t * this->Normals[out];
      r.Normals.push_back(n.norm() > 0 ? Vector3d(n.normalized()) : this->Normals[in]);
      edgePoint[key] = id;
      return id;
    };
    for (const auto& f : this->Faces)
    {
      bool in[3];
      int count = 0;
      for (int k = 0; k < 3; ++k)
      {
        in[k] = value(f[k]) > e;
        count += in[k];
      }
      if (count == 0)
      {
        continue;
      }
      if (count == 3)
      {
        r.Triangles.push_back({ { vertex(f[0]), vertex(f[1]), vertex(f[2]) } });
        continue;
      }
      // Rotate so that the odd one out is first: (lone, next, next-next) keeps orientation.
      int lone = 0;
      for (int k = 0; k < 3; ++k)
      {
        if ((count == 1) == in[k])
        {
          lone = k;
        }
      }
      const int a = f[lone], b = f[(lone + 1) % 3], c = f[(lone + 2) % 3];
      if (count == 1) // a inside
      {
        r.Triangles.push_back({ { vertex(a), crossing(a, b), crossing(a, c) } });
      }
      else // a outside, b and c inside
      {
        const int pab = crossing(b, a), pca = crossing(c, a);
        r.Triangles.push_back({ { pab, vertex(b), vertex(c) } });
        r.Triangles.push_back({ { pab, vertex(c), pca } });
      }
    }
    // Rim loops: the directed boundary edges chained.
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : r.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        ++directed[{ t[k], t[(k + 1) % 3] }];
      }
    }
    std::multimap<int, int> next;
    for (const auto& [edge, uses] : directed)
    {
      if (!directed.count({ edge.second, edge.first }))
      {
        next.emplace(edge.first, edge.second);
      }
    }
    while (!next.empty())
    {
      std::vector<int> loop;
      auto it = next.begin();
      const int start = it->first;
      int at = start;
      while (it != next.end())
      {
        loop.push_back(at);
        const int to = it->second;
        next.erase(it);
        at = to;
        if (at == start)
        {
          break;
        }
        it = next.find(at);
      }
      if (loop.size() >= 3)
      {
        r.Rims.push_back(std::move(loop));
      }
    }
    return r;
  }
};

SurfaceWindow::SurfaceWindow(const TriangleMesh& shell, const std::vector<Vector3d>& curveIn,
  const SurfaceWindowParameters& parameters)
  : Impl(std::make_unique<Internal>())
{
  Internal& d = *this->Impl;
  d.Parameters = parameters;
  if (shell.Triangles.empty() || curveIn.size() < 3 ||
    !std::all_of(curveIn.begin(), curveIn.end(), [](const Vector3d& p) { return p.allFinite(); }))
  {
    return;
  }
  // The shell merged and consistently oriented (CGAL), as the geodesics need it.
  const TriangleMesh merged =
    MergeCoincidentPoints(shell, 1e-9 * std::max(BoundingDiagonal(shell.Points), 1e-300));
  std::vector<Point> soupPoints;
  std::vector<std::vector<std::size_t>> soup;
  for (const Vector3d& p : merged.Points)
  {
    soupPoints.push_back(P(p));
  }
  for (const auto& t : merged.Triangles)
  {
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
    {
      soup.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
    }
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  PMP::orient_polygon_soup(soupPoints, soup); // may split non-manifold points
  const int np = static_cast<int>(soupPoints.size());
  d.Points.resize(np);
  for (int i = 0; i < np; ++i)
  {
    d.Points[i] = V(soupPoints[i]);
  }
  std::vector<std::array<int, 3>> faces;
  double edges = 0.0;
  d.Normals.assign(np, Vector3d::Zero());
  std::vector<double> faceArea;
  std::vector<Vector3d> faceNormal;
  for (const auto& f : soup)
  {
    const std::array<int, 3> t = { { int(f[0]), int(f[1]), int(f[2]) } };
    const Vector3d n = (d.Points[t[1]] - d.Points[t[0]]).cross(d.Points[t[2]] - d.Points[t[0]]);
    faces.push_back(t);
    faceArea.push_back(0.5 * n.norm());
    faceNormal.push_back(n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::Zero());
    for (int k = 0; k < 3; ++k)
    {
      d.Normals[t[k]] += n;
      edges += (d.Points[t[k]] - d.Points[t[(k + 1) % 3]]).norm();
    }
  }
  if (faces.empty())
  {
    return;
  }
  d.MeanEdge = edges / (3.0 * faces.size());
  for (Vector3d& n : d.Normals)
  {
    n = n.norm() > 0 ? Vector3d(n.normalized()) : Vector3d::UnitZ();
  }

  // The curve, densified, as segments for closest points.
  const std::vector<Vector3d> curve = Densify(curveIn, 0.5 * d.MeanEdge);
  Segments segments;
  for (size_t i = 0; i < curve.size(); ++i)
  {
    const Vector3d &a = curve[i], &b = curve[(i + 1) % curve.size()];
    if ((b - a).norm() > 0)
    {
      segments.emplace_back(P(a), P(b));
    }
  }
  if (segments.size() < 3)
  {
    return;
  }
  SegmentTree curveTree(segments.begin(), segments.end());
  curveTree.accelerate_distance_queries();

  // Sides near the curve: the vertices of the faces the curve's samples lie on (each
  // sample's closest face) and of the faces round those, so that no edge crossing the curve
  // has an unlabelled end. Not by distance alone: a shell's other sheet, a thickness away,
  // would be labelled from this sheet's curve with its own (opposite) normals.
  std::vector<std::vector<int>> neighbours(np);
  std::vector<std::vector<int>> facesOf(np);
  for (size_t f = 0; f < faces.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      neighbours[faces[f][k]].push_back(faces[f][(k + 1) % 3]);
      neighbours[faces[f][(k + 1) % 3]].push_back(faces[f][k]);
      facesOf[faces[f][k]].push_back(static_cast<int>(f));
    }
  }
  std::vector<double> euclid(np, HUGE_VAL);
  std::vector<signed char> side(np, 0);
  const double band = 2.0 * d.MeanEdge;
  for (int v = 0; v < np; ++v)
  {
    const auto hit = curveTree.closest_point_and_primitive(P(d.Points[v]));
    euclid[v] = std::sqrt(CGAL::squared_distance(hit.first, P(d.Points[v])));
  }
  std::vector<char> nearCurve(np, 0);
  {
    std::vector<Kernel::Triangle_3> triangles;
    for (const auto& f : faces)
    {
      triangles.emplace_back(P(d.Points[f[0]]), P(d.Points[f[1]]), P(d.Points[f[2]]));
    }
    using TrianglePrimitive =
      CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>;
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, TrianglePrimitive>> shellTree(
      triangles.begin(), triangles.end());
    shellTree.accelerate_distance_queries();
    for (const Vector3d& c : curve)
    {
      const auto hit = shellTree.closest_point_and_primitive(P(c));
      if (CGAL::squared_distance(hit.first, P(c)) > band * band)
      {
        continue; // this stretch of the curve is not on the surface
      }
      const auto& f = faces[std::size_t(hit.second - triangles.begin())];
      for (int v : f)
      {
        for (int g : facesOf[v])
        {
          for (int w : faces[g])
          {
            nearCurve[w] = 1;
          }
        }
      }
    }
  }
  std::queue<int> flood;
  for (int v = 0; v < np; ++v)
  {
    if (!nearCurve[v])
    {
      continue;
    }
    const auto hit = curveTree.closest_point_and_primitive(P(d.Points[v]));
    const Kernel::Segment_3& seg = *hit.second;
    const Vector3d t = (V(seg.target()) - V(seg.source())).normalized();
    const double s = (d.Points[v] - V(hit.first)).dot(t.cross(d.Normals[v]));
    side[v] = s >= 0 ? 1 : -1;
    flood.push(v);
  }
  if (flood.empty())
  {
    return;
  }
  while (!flood.empty())
  {
    const int v = flood.front();
    flood.pop();
    for (int w : neighbours[v])
    {
      if (side[w] == 0)
      {
        side[w] = side[v];
        flood.push(w);
      }
    }
  }
  // Pieces of the surface the flood did not reach (a part broken into components, as atlas
  // meshes are): the side of the nearest labelled point.
  std::vector<int> unlabelled;
  for (int v = 0; v < np; ++v)
  {
    if (side[v] == 0 && !neighbours[v].empty())
    {
      unlabelled.push_back(v);
    }
  }
  if (!unlabelled.empty())
  {
    std::vector<Point> labelled;
    std::map<std::array<double, 3>, signed char> sideAt;
    for (int v = 0; v < np; ++v)
    {
      if (side[v] != 0)
      {
        labelled.push_back(P(d.Points[v]));
        sideAt[{ { d.Points[v].x(), d.Points[v].y(), d.Points[v].z() } }] = side[v];
      }
    }
    using SearchTraits = CGAL::Search_traits_3<Kernel>;
    using Search = CGAL::Orthogonal_k_neighbor_search<SearchTraits>;
    const Search::Tree tree(labelled.begin(), labelled.end());
    for (int v : unlabelled)
    {
      const Search search(tree, P(d.Points[v]), 1);
      const Point q = search.begin()->first; // a copy: the iterator's pair is a temporary
      const auto found = sideAt.find({ { q.x(), q.y(), q.z() } });
      side[v] = found != sideAt.end() ? found->second : 1;
    }
  }
  // The window's side: facing Direction, or the smaller.
  double area[2] = { 0, 0 }, facing[2] = { 0, 0 };
  const Vector3d dir =
    parameters.Direction.norm() > 0 ? parameters.Direction.normalized() : Vector3d::Zero();
  for (size_t f = 0; f < faces.size(); ++f)
  {
    const int votes = side[faces[f][0]] + side[faces[f][1]] + side[faces[f][2]];
    if (votes == 0)
    {
      continue;
    }
    const int k = votes > 0 ? 0 : 1;
    area[k] += faceArea[f];
    facing[k] += faceArea[f] * faceNormal[f].dot(dir);
  }
  if (!(area[0] > 0) || !(area[1] > 0))
  {
    return; // the curve does not separate the surface (or was not near it)
  }
  const signed char inside =
    dir.norm() > 0 ? (facing[0] >= facing[1] ? 1 : -1) : (area[0] <= area[1] ? 1 : -1);

  // The window's faces (inside, and those crossing the curve) and the field before the
  // geodesics: the straight distance to the curve, signed by side. Enough for the opening R at
  // u = 0 (Opening), which is all that the auto mode's choice looks at; the geodesic field, most
  // of the cost (650 ms of a 137k-triangle atlas muscle), is made when first needed.
  for (const auto& f : faces)
  {
    if (side[f[0]] == inside || side[f[1]] == inside || side[f[2]] == inside)
    {
      d.Faces.push_back(f);
    }
  }
  d.Straight.assign(np, 0.0);
  double straightMax = 0.0;
  for (int v = 0; v < np; ++v)
  {
    d.Straight[v] = side[v] == inside ? euclid[v] : -euclid[v];
    straightMax = std::max(straightMax, d.Straight[v]);
  }
  d.Side = std::move(side);
  d.Inside = inside;
  d.Curve = curve;
  d.Neighbours = std::move(neighbours);
  d.Band = band;
  d.Valid = straightMax > 0.0;
  d.Valid = d.Valid && !d.RegionOf(0.0, d.Straight, straightMax).Empty();
}

void SurfaceWindow::Internal::MakeField()
{
  Internal& d = *this;
  if (!d.Valid)
  {
    return;
  }
  namespace PMP = CGAL::Polygon_mesh_processing;
  const int np = static_cast<int>(d.Points.size());
  const std::vector<signed char>& side = d.Side;
  const signed char inside = d.Inside;
  const std::vector<Vector3d>& curve = d.Curve;
  const std::vector<std::vector<int>>& neighbours = d.Neighbours;
  const double band = d.Band;
  std::vector<double> euclid(np);
  for (int v = 0; v < np; ++v)
  {
    euclid[v] = std::abs(d.Straight[v]);
  }
  const std::vector<std::array<int, 3>>& domain = d.Faces;
  // The inside (and the faces crossing the curve) as a CGAL mesh for exact geodesics from the
  // curve's samples.
  std::vector<int> local(np, -1), global;
  std::vector<Point> domainPoints;
  std::vector<std::vector<std::size_t>> domainFaces;
  for (const auto& f : domain)
  {
    std::vector<std::size_t> ids;
    for (int v : f)
    {
      if (local[v] < 0)
      {
        local[v] = static_cast<int>(global.size());
        global.push_back(v);
        domainPoints.push_back(P(d.Points[v]));
      }
      ids.push_back(std::size_t(local[v]));
    }
    domainFaces.push_back(ids);
  }
  PMP::orient_polygon_soup(domainPoints, domainFaces); // already oriented: only splits pinches
  while (global.size() < domainPoints.size())
  {
    // A point split off a pinch: the same shell point (found by its coordinates' first use).
    const Vector3d q = V(domainPoints[global.size()]);
    int same = 0;
    for (size_t i = 0; i < global.size(); ++i)
    {
      if (d.Points[global[i]] == q)
      {
        same = global[i];
        break;
      }
    }
    global.push_back(same);
  }
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(domainPoints, domainFaces, mesh);
  d.S.assign(np, 0.0);
  for (int v = 0; v < np; ++v)
  {
    d.S[v] = side[v] == inside ? euclid[v] : -euclid[v];
  }
  if (mesh.number_of_faces() > 0)
  {
    ShortestPath geodesics(mesh);
    FaceTree tree;
    geodesics.build_aabb_tree(tree);
    std::vector<ShortestPath::Face_location> sources;
    for (const Vector3d& c : curve)
    {
      sources.push_back(geodesics.locate(P(c), tree));
    }
    geodesics.add_source_points(sources.begin(), sources.end());
    for (auto v : mesh.vertices())
    {
      const int g = global[std::size_t(v)];
      if (side[g] != inside)
      {
        continue;
      }
      double geodesic = geodesics.shortest_distance_to_source_points(v).first;
      if (!(geodesic >= 0.0) || !std::isfinite(geodesic))
      {
        geodesic = euclid[g]; // a piece apart from the curve's: no surface path reaches it
      }
      // Near the curve the polyline's own distance (between its samples) is the better one.
      d.S[g] = euclid[g] < band ? std::min(geodesic, euclid[g]) : geodesic;
    }
  }
  // The erosion that closes the window, before smoothing: the geodesic inradius (smoothing
  // lowers the ridge where the fronts meet, so the window closes a little before u = 1).
  d.Max = 0.0;
  for (int v = 0; v < np; ++v)
  {
    if (side[v] == inside)
    {
      d.Max = std::max(d.Max, d.S[v]);
    }
  }
  // Smoothing away from the curve: rounds the contours where the fronts meet.
  for (int pass = 0; pass < std::clamp(d.Parameters.SmoothingIterations, 0, 50); ++pass)
  {
    std::vector<double> next = d.S;
    for (int v = 0; v < np; ++v)
    {
      if (side[v] != inside || d.S[v] <= band || neighbours[v].empty())
      {
        continue;
      }
      double mean = 0.0;
      for (int w : neighbours[v])
      {
        mean += d.S[w];
      }
      next[v] = 0.5 * d.S[v] + 0.5 * mean / neighbours[v].size();
    }
    d.S.swap(next);
  }
  d.Max = std::max(d.Max, 0.0);
}

SurfaceWindow::~SurfaceWindow() = default;

bool SurfaceWindow::IsValid() const
{
  return this->Impl->Valid;
}

double SurfaceWindow::MaximumErosion() const
{
  this->Impl->Field();
  return this->Impl->Max;
}

SurfaceRegion SurfaceWindow::Opening() const
{
  const Internal& d = *this->Impl;
  double max = 0.0;
  for (const double s : d.Straight)
  {
    max = std::max(max, s);
  }
  return d.RegionOf(0.0, d.Straight, max);
}

void SurfaceWindow::MakeField() const
{
  this->Impl->Field();
}

double SurfaceWindow::MeanEdgeLength() const
{
  return this->Impl->MeanEdge;
}

double SurfaceWindow::Offset() const
{
  const Internal& d = *this->Impl;
  return d.Parameters.Offset > 0.0 ? d.Parameters.Offset : d.MeanEdge;
}

SurfaceRegion SurfaceWindow::Region(double u) const
{
  return this->Impl->Region(u);
}

double SurfaceWindow::Area(double u) const
{
  return this->Impl->Region(u).Area();
}

std::vector<Vector3d> SurfaceWindow::Boundary(double u) const
{
  const SurfaceRegion r = this->Impl->Region(u);
  std::vector<Vector3d> out;
  const std::vector<int>* longest = nullptr;
  for (const auto& loop : r.Rims)
  {
    if (!longest || loop.size() > longest->size())
    {
      longest = &loop;
    }
  }
  if (longest)
  {
    for (int i : *longest)
    {
      out.push_back(r.Points[i]);
    }
  }
  return out;
}

CuttingVolume SurfaceWindow::Volume(double u) const
{
  const SurfaceRegion r = this->Impl->Region(u);
  if (r.Empty())
  {
    return {};
  }
  return SewWindowVolume(r.Points, r.Normals, r.Triangles, r.Rims, this->Offset());
}

double ThroughFraction(
  const TriangleMesh& shell, const SurfaceRegion& r, const Vector3d& direction, double depth)
{
  if (r.Triangles.empty() || !(direction.norm() > 0) || shell.Triangles.empty())
  {
    return 0.0;
  }
  std::vector<Kernel::Triangle_3> triangles;
  double edges = 0.0;
  for (const auto& t : shell.Triangles)
  {
    triangles.emplace_back(P(shell.Points[t[0]]), P(shell.Points[t[1]]), P(shell.Points[t[2]]));
    edges += (shell.Points[t[1]] - shell.Points[t[0]]).norm();
  }
  using TrianglePrimitive =
    CGAL::AABB_triangle_primitive<Kernel, std::vector<Kernel::Triangle_3>::const_iterator>;
  const CGAL::AABB_tree<CGAL::AABB_traits<Kernel, TrianglePrimitive>> tree(
    triangles.begin(), triangles.end());
  const Vector3d d = direction.normalized();
  const double start = 1e-3 * edges / shell.Triangles.size(); // off the region's own triangle
  const size_t stride = std::max<size_t>(1, r.Triangles.size() / 1024);
  double total = 0.0, through = 0.0;
  for (size_t k = 0; k < r.Triangles.size(); k += stride)
  {
    const auto& t = r.Triangles[k];
    const Vector3d &a = r.Points[t[0]], &b = r.Points[t[1]], &c = r.Points[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const Vector3d origin = (a + b + c) / 3.0 - start * d;
    const Kernel::Ray_3 ray(P(origin), Kernel::Direction_3(-d.x(), -d.y(), -d.z()));
    const auto hit = tree.first_intersection(ray);
    double t0 = HUGE_VAL;
    if (hit)
    {
      if (const Point* p = boost::get<Point>(&hit->first))
      {
        t0 = (V(*p) - origin).norm();
      }
      else
      {
        t0 = 0.0; // along a triangle: the part is no deeper there
      }
    }
    total += area;
    through += !hit || t0 + start <= depth ? area : 0.0;
  }
  return total > 0.0 ? through / total : 0.0;
}

double SurfaceSheetFold(const SurfaceRegion& r, double offset)
{
  double total = 0.0, folded = 0.0;
  for (const auto& t : r.Triangles)
  {
    const Vector3d &a = r.Points[t[0]], &b = r.Points[t[1]], &c = r.Points[t[2]];
    const Vector3d n = (b - a).cross(c - a);
    const double area = 0.5 * n.norm();
    total += area;
    for (const double s : { offset, -offset })
    {
      const Vector3d a1 = a + s * r.Normals[t[0]], b1 = b + s * r.Normals[t[1]],
                     c1 = c + s * r.Normals[t[2]];
      if (!((b1 - a1).cross(c1 - a1).dot(n) > 0.0))
      {
        folded += area;
        break;
      }
    }
  }
  return total > 0.0 ? folded / total : 0.0;
}

CuttingVolume SewWindowVolume(const std::vector<Vector3d>& points,
  const std::vector<Vector3d>& normals, const std::vector<std::array<int, 3>>& patch,
  const std::vector<std::vector<int>>& rims, double offset)
{
  CuttingVolume volume;
  if (patch.empty() || points.size() != normals.size())
  {
    return volume;
  }
  const int np = static_cast<int>(points.size());
  TriangleMesh& mesh = volume.Mesh;
  for (int i = 0; i < np; ++i)
  {
    mesh.Points.push_back(points[i] + offset * normals[i]); // top: i
  }
  for (int i = 0; i < np; ++i)
  {
    mesh.Points.push_back(points[i] - offset * normals[i]); // bottom: np + i
  }
  for (const auto& t : patch)
  {
    mesh.Triangles.push_back(t);
    mesh.Triangles.push_back({ { np + t[0], np + t[2], np + t[1] } });
  }
  std::map<std::pair<int, int>, int> rimTriangles; // rim edge (a, b) -> its first triangle
  for (const auto& rim : rims)
  {
    for (size_t i = 0; i < rim.size(); ++i)
    {
      const int a = rim[i], b = rim[(i + 1) % rim.size()];
      if (a == b)
      {
        continue;
      }
      rimTriangles[{ std::min(a, b), std::max(a, b) }] = static_cast<int>(mesh.Triangles.size());
      mesh.Triangles.push_back({ { np + a, np + b, b } });
      mesh.Triangles.push_back({ { np + a, b, a } });
    }
  }
  if (SignedVolume(mesh) < 0.0)
  {
    for (auto& t : mesh.Triangles)
    {
      std::swap(t[1], t[2]);
    }
  }
  if (rims.size() == 1) // for the bevel (cwBevel.h): top i, bottom np + i, the rim
  {
    volume.Sheets.Points = np;
    for (size_t i = 0; i < rims[0].size(); ++i)
    {
      if (rims[0][i] != rims[0][(i + 1) % rims[0].size()])
      {
        volume.Sheets.Rim.push_back(rims[0][i]);
      }
    }
  }
  // Cells: a prism per triangle of R; side planes from their edge's corners in a canonical
  // order, so neighbours share them exactly; rim sides on the volume's boundary. Each face of
  // a cell on the boundary is known by the triangles of Mesh on it (top 2k and bottom 2k + 1
  // for R's triangle k, the rim's quads), so that the interactive cut classifies the faces
  // the part does not cross once per region of the solid's surface.
  std::vector<std::array<int, 2>> triangleFaces(mesh.Triangles.size(), { { -1, -1 } });
  for (size_t k = 0; k < patch.size(); ++k)
  {
    const int* ids = patch[k].data();
    Vector3d center = Vector3d::Zero();
    for (int j = 0; j < 3; ++j)
    {
      center += points[ids[j]] / 3.0;
    }
    ConvexCell cell;
    std::vector<std::pair<int, int>> faces; // (first triangle of Mesh on it, count), by plane
    auto add = [&](Vector3d n, const Vector3d& through, bool boundary, int triangle, int count)
    {
      if (!(n.norm() > 0))
      {
        return;
      }
      faces.emplace_back(triangle, count);
      n.normalize();
      Eigen::Vector4d plane(n.x(), n.y(), n.z(), n.dot(through));
      if (n.dot(center) - plane.w() > 0.0)
      {
        plane = -plane;
      }
      cell.Planes.push_back(plane);
      cell.Boundary.push_back(boundary);
    };
    const Vector3d* top[3] = { &mesh.Points[ids[0]], &mesh.Points[ids[1]], &mesh.Points[ids[2]] };
    const Vector3d* bottom[3] = { &mesh.Points[np + ids[0]], &mesh.Points[np + ids[1]],
      &mesh.Points[np + ids[2]] };
    add((*top[1] - *top[0]).cross(*top[2] - *top[0]), *top[0], true, 2 * int(k), 1);
    add((*bottom[1] - *bottom[0]).cross(*bottom[2] - *bottom[0]), *bottom[0], true, 2 * int(k) + 1,
      1);
    for (int e = 0; e < 3; ++e)
    {
      const int a = std::min(ids[e], ids[(e + 1) % 3]), b = std::max(ids[e], ids[(e + 1) % 3]);
      const Vector3d q[4] = { mesh.Points[a], mesh.Points[b], mesh.Points[np + b],
        mesh.Points[np + a] };
      Vector3d normal = Vector3d::Zero(), centroid = Vector3d::Zero();
      for (int j = 0; j < 4; ++j)
      {
        normal += q[j].cross(q[(j + 1) % 4]);
        centroid += 0.25 * q[j];
      }
      const auto quad = rimTriangles.find({ a, b });
      const bool onRim = quad != rimTriangles.end();
      add(normal, centroid, onRim, onRim ? quad->second : -1, 2);
    }
    if (cell.Planes.size() >= 4) // degenerate prisms (zero-area sides) bound nothing
    {
      const int c = static_cast<int>(volume.Cells.size());
      for (size_t j = 0; j < faces.size(); ++j)
      {
        for (int t = faces[j].first; t >= 0 && t < faces[j].first + faces[j].second; ++t)
        {
          triangleFaces[size_t(t)] = { { c, static_cast<int>(j) } };
        }
      }
      volume.Cells.push_back(std::move(cell));
    }
  }
  volume.TriangleFaces = std::move(triangleFaces);
  return volume;
}

} // namespace cw
