#include "cwWindowSketch.h"

#include "cwStrokeView.h"
#include "cwWindowCut.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <stdexcept>

namespace cw
{
namespace
{
using Eigen::Vector2d;
using Eigen::Vector3d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using PathTraits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<PathTraits>;
using AabbTraits = CGAL::AABB_traits<Kernel, CGAL::AABB_face_graph_triangle_primitive<Mesh>>;
using AabbTree = CGAL::AABB_tree<AabbTraits>;
using Location = ShortestPath::Face_location;

Vector3d ToEigen(const Kernel::Point_3& p)
{
  return Vector3d(p.x(), p.y(), p.z());
}

double Length(const std::vector<Vector3d>& path)
{
  double l = 0;
  for (size_t i = 1; i < path.size(); ++i)
  {
    l += (path[i] - path[i - 1]).norm();
  }
  return l;
}

/// A point on the surface: where it is and on which face.
struct SurfacePoint
{
  Vector3d Point;
  Location Where;
};

/// A projected piece with its end locations (for joining pieces by geodesics).
struct Piece
{
  std::vector<Vector3d> Points;
  Location Start, End;
};

/// The part as a CGAL surface mesh with its ray/closest-point tree and exact geodesics.
class SketchSurface
{
public:
  explicit SketchSurface(const TriangleMesh& input)
  {
    const TriangleMesh merged =
      MergeCoincidentPoints(input, 1e-9 * std::max(BoundingDiagonal(input.Points), 1e-300));
    std::vector<Kernel::Point_3> points;
    std::vector<std::vector<std::size_t>> faces;
    points.reserve(merged.Points.size());
    for (const Vector3d& p : merged.Points)
    {
      points.emplace_back(p.x(), p.y(), p.z());
    }
    for (const auto& t : merged.Triangles)
    {
      faces.push_back({ std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2]) });
    }
    namespace PMP = CGAL::Polygon_mesh_processing;
    PMP::orient_polygon_soup(points, faces);
    PMP::polygon_soup_to_polygon_mesh(points, faces, this->M);
    this->Diagonal = BoundingDiagonal(merged.Points);
    double edges = 0;
    for (const auto& t : merged.Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        edges += (merged.Points[t[k]] - merged.Points[t[(k + 1) % 3]]).norm();
      }
    }
    this->MeanEdge = merged.Triangles.empty() ? 0.0 : edges / (3.0 * merged.Triangles.size());
    if (this->M.number_of_faces() > 0)
    {
      this->Locator = std::make_unique<ShortestPath>(this->M);
      this->Locator->build_aabb_tree(this->Tree);
    }
  }

  bool Empty() const { return this->M.number_of_faces() == 0; }
  const Mesh& GetMesh() const { return this->M; }
  double GetDiagonal() const { return this->Diagonal; }

  /// The first hit of the ray (origin, direction), if any.
  bool Cast(const Vector3d& origin, const Vector3d& direction, SurfacePoint& hit) const
  {
    if (this->Empty())
    {
      return false;
    }
    const Kernel::Ray_3 ray(Kernel::Point_3(origin.x(), origin.y(), origin.z()),
      Kernel::Vector_3(direction.x(), direction.y(), direction.z()));
    const auto found = this->Tree.first_intersection(ray);
    if (!found)
    {
      return false;
    }
    Kernel::Point_3 p;
    if (const Kernel::Point_3* q = boost::get<Kernel::Point_3>(&found->first))
    {
      p = *q;
    }
    else if (const Kernel::Segment_3* s = boost::get<Kernel::Segment_3>(&found->first))
    {
      // The ray lies in the face's plane: its nearer end.
      p = CGAL::squared_distance(s->source(), ray.source()) <
          CGAL::squared_distance(s->target(), ray.source())
        ? s->source()
        : s->target();
    }
    else
    {
      return false;
    }
    hit.Where = this->Locator->locate(p, this->Tree);
    hit.Point = ToEigen(this->Locator->point(hit.Where.first, hit.Where.second));
    return true;
  }

  Location Locate(const Vector3d& p) const
  {
    return this->Locator->locate(Kernel::Point_3(p.x(), p.y(), p.z()), this->Tree);
  }

  std::vector<Mesh::Vertex_index> FaceVertices(Mesh::Face_index f) const
  {
    std::vector<Mesh::Vertex_index> out;
    for (Mesh::Vertex_index v : CGAL::vertices_around_face(this->M.halfedge(f), this->M))
    {
      out.push_back(v);
    }
    return out;
  }

  Vector3d VertexPoint(Mesh::Vertex_index v) const { return ToEigen(this->M.point(v)); }

  /// Points strictly between consecutive hits a and b on the surface (a, b excluded): none on
  /// one face, the shared edge's crossing of neighbouring faces, none (the chord) for faces
  /// meeting at a vertex or hits at most chord apart (on a fine mesh a pixel's step crosses
  /// several triangles, and an exact geodesic over the whole part per sample costs seconds).
  /// False when they are further apart: a jump (a fold, another layer) that the caller joins
  /// as separate pieces, by one geodesic.
  bool Join(const SurfacePoint& a, const SurfacePoint& b, double chord,
    std::vector<Vector3d>& between) const
  {
    between.clear();
    if (a.Where.first == b.Where.first)
    {
      return true;
    }
    const auto fa = this->FaceVertices(a.Where.first);
    const auto fb = this->FaceVertices(b.Where.first);
    std::vector<Mesh::Vertex_index> shared;
    for (auto v : fa)
    {
      if (std::find(fb.begin(), fb.end(), v) != fb.end())
      {
        shared.push_back(v);
      }
    }
    if (shared.size() == 1)
    {
      // Faces meeting at a vertex: the chord (samples are a pixel apart; a path through the
      // vertex strays from the stroke by up to a triangle).
      return true;
    }
    if (shared.size() == 2)
    {
      // The shortest path over the shared edge: |AX| + |XB| is convex along the edge.
      const Vector3d e0 = this->VertexPoint(shared[0]), e1 = this->VertexPoint(shared[1]);
      auto cost = [&](double t)
      {
        const Vector3d x = e0 + t * (e1 - e0);
        return (a.Point - x).norm() + (x - b.Point).norm();
      };
      double lo = 0, hi = 1;
      for (int k = 0; k < 60; ++k)
      {
        const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
        if (cost(m1) < cost(m2))
        {
          hi = m2;
        }
        else
        {
          lo = m1;
        }
      }
      between.push_back(e0 + 0.5 * (lo + hi) * (e1 - e0));
      return true;
    }
    return (a.Point - b.Point).norm() <= chord;
  }

  /// The exact geodesic from a to b, both ends included; false when none joins them.
  bool Geodesic(const Location& a, const Location& b, std::vector<Vector3d>& path) const
  {
    // On a corridor first: every surface path no longer than L stays in the ellipsoid
    // |PA| + |PB| <= L, so a path found on the faces reaching into it that is no longer than L
    // is the geodesic on the whole part; otherwise L doubles (the whole part at the end).
    const Vector3d pa = ToEigen(this->Locator->point(a.first, a.second));
    const Vector3d pb = ToEigen(this->Locator->point(b.first, b.second));
    double bound = 2.0 * (pa - pb).norm() + 4.0 * this->MeanEdge;
    for (int round = 0; round < 6 && bound < 2.0 * this->Diagonal; ++round, bound *= 2.0)
    {
      Mesh corridor;
      std::map<Mesh::Vertex_index, Mesh::Vertex_index> mapped;
      bool ok = true;
      for (Mesh::Face_index f : this->M.faces())
      {
        const auto vs = this->FaceVertices(f);
        double least = HUGE_VAL, size = 0;
        for (size_t k = 0; k < vs.size(); ++k)
        {
          const Vector3d p = this->VertexPoint(vs[k]);
          least = std::min(least, (p - pa).norm() + (p - pb).norm());
          size = std::max(size, (p - this->VertexPoint(vs[(k + 1) % vs.size()])).norm());
        }
        if (least - 2.0 * size > bound)
        {
          continue;
        }
        std::vector<Mesh::Vertex_index> face;
        for (Mesh::Vertex_index v : vs)
        {
          auto it = mapped.find(v);
          if (it == mapped.end())
          {
            it = mapped.emplace(v, corridor.add_vertex(this->M.point(v))).first;
          }
          face.push_back(it->second);
        }
        ok = ok && corridor.add_face(face) != Mesh::null_face();
      }
      if (!ok || corridor.number_of_faces() == 0)
      {
        break; // not a valid mesh: the whole part
      }
      ShortestPath local(corridor);
      AabbTree tree;
      local.build_aabb_tree(tree);
      const Location la = local.locate(Kernel::Point_3(pa.x(), pa.y(), pa.z()), tree);
      const Location lb = local.locate(Kernel::Point_3(pb.x(), pb.y(), pb.z()), tree);
      if (this->ShortestOn(corridor, la, lb, path) && Length(path) <= bound)
      {
        return true;
      }
    }
    return this->ShortestOn(this->M, a, b, path);
  }

  /// The exact geodesic on mesh from a to b, both ends included; false when none joins them.
  static bool ShortestOn(
    const Mesh& mesh, const Location& a, const Location& b, std::vector<Vector3d>& path)
  {
    path.clear();
    ShortestPath sp(mesh);
    sp.add_source_point(a);
    sp.build_sequence_tree();
    const auto distance = sp.shortest_distance_to_source_points(b.first, b.second);
    if (!(distance.first >= 0) || !std::isfinite(distance.first))
    {
      return false;
    }
    std::vector<Kernel::Point_3> points; // from b back to a
    sp.shortest_path_points_to_source_points(b.first, b.second, std::back_inserter(points));
    for (auto it = points.rbegin(); it != points.rend(); ++it)
    {
      path.push_back(ToEigen(*it));
    }
    return !path.empty();
  }

  /// The path from a to b hugging the silhouette of the surface seen from eye: a to the nearest
  /// point of the silhouette edge seen within nearPixels of it, along silhouette edges (between
  /// a face facing the eye and one facing away, or on the border) to the edge near b, to b. False
  /// when an end is not near the silhouette or no silhouette path joins them.
  bool SilhouettePath(const Vector3d& a, const Vector3d& b, const StrokeView& view,
    double nearPixels, std::vector<Vector3d>& path) const
  {
    path.clear();
    const Vector3d eye(view.GetStroke().Camera.Position[0], view.GetStroke().Camera.Position[1],
      view.GetStroke().Camera.Position[2]);
    std::map<Mesh::Face_index, bool> facing;
    for (Mesh::Face_index f : this->M.faces())
    {
      const auto vs = this->FaceVertices(f);
      const Vector3d p0 = this->VertexPoint(vs[0]), p1 = this->VertexPoint(vs[1]),
                     p2 = this->VertexPoint(vs[2]);
      const Vector3d n = (p1 - p0).cross(p2 - p0);
      facing[f] = n.dot(eye - (p0 + p1 + p2) / 3.0) > 0;
    }
    std::map<Mesh::Vertex_index, std::vector<std::pair<Mesh::Vertex_index, double>>> graph;
    for (Mesh::Edge_index e : this->M.edges())
    {
      const Mesh::Halfedge_index h = this->M.halfedge(e);
      const Mesh::Halfedge_index o = this->M.opposite(h);
      const bool contour =
        this->M.is_border(e) || facing[this->M.face(h)] != facing[this->M.face(o)];
      if (!contour)
      {
        continue;
      }
      const Mesh::Vertex_index u = this->M.source(h), v = this->M.target(h);
      const double l = (this->VertexPoint(u) - this->VertexPoint(v)).norm();
      graph[u].emplace_back(v, l);
      graph[v].emplace_back(u, l);
    }
    // The silhouette edge seen nearest an end (within nearPixels in view; of those, the one
    // nearest in space, so a hidden edge that projects nearby loses), and the point on it.
    struct Foot
    {
      Mesh::Vertex_index U, V;
      Vector3d Point;
    };
    auto nearest = [&](const Vector3d& p, Foot& foot)
    {
      const ProjectedPoint pp = view.Project({ { p.x(), p.y(), p.z() } });
      double bestDistance = HUGE_VAL;
      if (!pp.Valid)
      {
        return false;
      }
      for (const auto& [u, edges] : graph)
      {
        const Vector3d pu = this->VertexPoint(u);
        const ProjectedPoint su = view.Project({ { pu.x(), pu.y(), pu.z() } });
        for (const auto& [v, l] : edges)
        {
          const Vector3d pv = this->VertexPoint(v);
          const ProjectedPoint sv = view.Project({ { pv.x(), pv.y(), pv.z() } });
          if (!su.Valid || !sv.Valid)
          {
            continue;
          }
          const Vector2d a2(su.X, su.Y), b2(sv.X, sv.Y), p2(pp.X, pp.Y);
          const double len2 = (b2 - a2).squaredNorm();
          const double t = len2 > 0 ? std::clamp((p2 - a2).dot(b2 - a2) / len2, 0.0, 1.0) : 0.0;
          if ((a2 + t * (b2 - a2) - p2).norm() > nearPixels)
          {
            continue;
          }
          const Vector3d q = pu + t * (pv - pu);
          const double d = (q - p).norm();
          if (d < bestDistance)
          {
            bestDistance = d;
            foot = Foot{ u, v, q };
          }
        }
      }
      return std::isfinite(bestDistance);
    };
    Foot fa, fb;
    if (!nearest(a, fa) || !nearest(b, fb))
    {
      return false;
    }
    if ((fa.U == fb.U && fa.V == fb.V) || (fa.U == fb.V && fa.V == fb.U))
    {
      path = { a, fa.Point, fb.Point, b };
      return true;
    }
    // Dijkstra over the silhouette edges from both ends of a's edge.
    std::map<Mesh::Vertex_index, double> dist;
    std::map<Mesh::Vertex_index, Mesh::Vertex_index> previous;
    using Item = std::pair<double, Mesh::Vertex_index>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (Mesh::Vertex_index s : { fa.U, fa.V })
    {
      dist[s] = (this->VertexPoint(s) - fa.Point).norm();
      queue.emplace(dist[s], s);
    }
    while (!queue.empty())
    {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[v])
      {
        continue;
      }
      for (const auto& [w, l] : graph[v])
      {
        const auto it = dist.find(w);
        if (it == dist.end() || d + l < it->second)
        {
          dist[w] = d + l;
          previous[w] = v;
          queue.emplace(d + l, w);
        }
      }
    }
    Mesh::Vertex_index end = fb.U;
    double best = HUGE_VAL;
    for (Mesh::Vertex_index s : { fb.U, fb.V })
    {
      const auto it = dist.find(s);
      if (it != dist.end() && it->second + (this->VertexPoint(s) - fb.Point).norm() < best)
      {
        best = it->second + (this->VertexPoint(s) - fb.Point).norm();
        end = s;
      }
    }
    if (!std::isfinite(best))
    {
      return false;
    }
    std::vector<Vector3d> reversed{ b, fb.Point };
    for (Mesh::Vertex_index v = end;; v = previous[v])
    {
      reversed.push_back(this->VertexPoint(v));
      if (previous.find(v) == previous.end())
      {
        break;
      }
    }
    reversed.push_back(fa.Point);
    reversed.push_back(a);
    path.assign(reversed.rbegin(), reversed.rend());
    return true;
  }

private:
  Mesh M;
  AabbTree Tree;
  std::unique_ptr<ShortestPath> Locator;
  double Diagonal = 0;
  double MeanEdge = 0;
};

/// Consecutive hits further apart than this many samples' width (at their depth, seen face-on)
/// are a jump; 8 allows surfaces seen up to ~83 degrees from face-on.
constexpr double JoinSteps = 8.0;

/// Appends p unless it repeats the last point.
void Append(std::vector<Vector3d>& out, const Vector3d& p, double tolerance)
{
  if (out.empty() || (out.back() - p).norm() > tolerance)
  {
    out.push_back(p);
  }
}

/// The stroke's centreline resampled every spacing pixels (its own points kept).
std::vector<std::array<double, 2>> Resample(
  const std::vector<std::array<double, 2>>& points, double spacing)
{
  std::vector<std::array<double, 2>> out{ points.front() };
  for (size_t i = 1; i < points.size(); ++i)
  {
    const double dx = points[i][0] - points[i - 1][0], dy = points[i][1] - points[i - 1][1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(dx, dy) / spacing)));
    for (int k = 1; k <= n; ++k)
    {
      const double t = double(k) / n;
      out.push_back({ { points[i - 1][0] + t * dx, points[i - 1][1] + t * dy } });
    }
  }
  return out;
}

std::vector<Piece> Project(const SketchSurface& surface, const Stroke& stroke,
  const WindowSketchParameters& parameters, int& samples, int& hits)
{
  const StrokeView view(stroke);
  const double spacing = std::clamp(parameters.SampleSpacing, 1e-3, 100.0);
  const auto pixels = Resample(stroke.Points, spacing);
  const double tolerance = 1e-12 * std::max(surface.GetDiagonal(), 1e-300);
  samples = static_cast<int>(pixels.size());
  hits = 0;
  // Model units per pixel at unit depth (the vertical view angle over the viewport's height).
  const double footprint =
    2.0 * std::tan(0.5 * stroke.Camera.ViewAngle * M_PI / 180.0) / std::max(1, stroke.Height);
  std::vector<Piece> pieces;
  bool inPiece = false;
  SurfacePoint last;
  std::vector<Vector3d> between;
  for (const auto& px : pixels)
  {
    std::array<double, 3> o, d;
    view.Ray(px[0], px[1], o, d);
    SurfacePoint hit;
    if (!surface.Cast(Vector3d(o[0], o[1], o[2]), Vector3d(d[0], d[1], d[2]), hit))
    {
      inPiece = false;
      continue;
    }
    ++hits;
    // A jump (further than JoinSteps samples' width on the surface seen face-on) starts a new
    // piece, as a miss does; the pieces are joined by geodesics.
    const ProjectedPoint seen = view.Project({ { hit.Point.x(), hit.Point.y(), hit.Point.z() } });
    const double chord = JoinSteps * spacing * seen.Depth * footprint;
    if (inPiece && !surface.Join(last, hit, chord, between))
    {
      inPiece = false;
    }
    if (!inPiece)
    {
      pieces.emplace_back();
      pieces.back().Start = hit.Where;
      inPiece = true;
    }
    else
    {
      for (const Vector3d& p : between)
      {
        Append(pieces.back().Points, p, tolerance);
      }
    }
    Append(pieces.back().Points, hit.Point, tolerance);
    pieces.back().End = hit.Where;
    last = hit;
  }
  return pieces;
}

/// Area the closed curve encloses in its best-fit plane, and its length.
double PlanarArea(const std::vector<Vector3d>& curve, double& perimeter)
{
  perimeter = Length(curve) + (curve.size() > 1 ? (curve.back() - curve.front()).norm() : 0.0);
  if (curve.size() < 3)
  {
    return 0;
  }
  Vector3d mean = Vector3d::Zero();
  for (const Vector3d& p : curve)
  {
    mean += p;
  }
  mean /= double(curve.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : curve)
  {
    c += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(c);
  const Vector3d e1 = eig.eigenvectors().col(2), e2 = eig.eigenvectors().col(1);
  std::vector<Vector2d> q;
  for (const Vector3d& p : curve)
  {
    q.emplace_back((p - mean).dot(e1), (p - mean).dot(e2));
  }
  return std::abs(SignedArea(q));
}

void FillWindow(WindowSketchResult& result, const std::vector<Vector3d>& curve,
  const Stroke& stroke, double offset)
{
  result.Window.Curve.Points.clear();
  for (const Vector3d& p : curve)
  {
    result.Window.Curve.Points.push_back({ { p.x(), p.y(), p.z() } });
  }
  for (int k = 0; k < 3; ++k)
  {
    result.Window.Direction[k] = stroke.Camera.Position[k] - stroke.Camera.FocalPoint[k];
  }
  result.Window.Offset = std::max(0.0, offset);
}

/// The stroke's pieces joined in order by geodesics into one open path; false (with the
/// reason) when nothing lands or a piece cannot be reached from the one before.
bool ProjectOpen(const SketchSurface& surface, const Stroke& stroke,
  const WindowSketchParameters& parameters, const char* which, Piece& out, std::string& error)
{
  int samples = 0, hits = 0;
  const std::vector<Piece> pieces = Project(surface, stroke, parameters, samples, hits);
  if (pieces.empty())
  {
    error = std::string(which) + "misses the part (none of its " + std::to_string(samples) +
      " rays hits it)";
    return false;
  }
  const double tolerance = 1e-12 * std::max(surface.GetDiagonal(), 1e-300);
  out = pieces[0];
  std::vector<Vector3d> path;
  for (size_t i = 1; i < pieces.size(); ++i)
  {
    if (!surface.Geodesic(out.End, pieces[i].Start, path))
    {
      error =
        std::string(which) + "lands on separate pieces of the part that no surface path joins";
      return false;
    }
    for (const Vector3d& p : path)
    {
      Append(out.Points, p, tolerance);
    }
    for (const Vector3d& p : pieces[i].Points)
    {
      Append(out.Points, p, tolerance);
    }
    out.End = pieces[i].End;
  }
  return true;
}

} // namespace

ProjectedStroke ProjectStrokeOntoPart(
  const TriangleMesh& mesh, const Stroke& stroke, const WindowSketchParameters& parameters)
{
  const SketchSurface surface(mesh);
  ProjectedStroke out;
  for (Piece& p : Project(surface, stroke, parameters, out.Samples, out.Hits))
  {
    out.Pieces.push_back(std::move(p.Points));
  }
  return out;
}

WindowSketchResult SketchFreeformWindow(
  const TriangleMesh& mesh, const Stroke& stroke, const WindowSketchParameters& parameters)
{
  WindowSketchResult result;
  try
  {
    const SketchSurface surface(mesh);
    Piece path;
    if (!ProjectOpen(surface, stroke, parameters, "the stroke ", path, result.Error))
    {
      return result;
    }
    // Closed by the surface path from its end back to its start.
    std::vector<Vector3d> closing;
    const double tolerance = 1e-12 * std::max(surface.GetDiagonal(), 1e-300);
    if (!surface.Geodesic(path.End, path.Start, closing))
    {
      result.Error = "no surface path closes the stroke's curve on the part";
      return result;
    }
    for (size_t i = 1; i + 1 < closing.size(); ++i)
    {
      Append(path.Points, closing[i], tolerance);
    }
    while (path.Points.size() > 1 && (path.Points.back() - path.Points.front()).norm() <= tolerance)
    {
      path.Points.pop_back();
    }
    double perimeter = 0;
    const double area = PlanarArea(path.Points, perimeter);
    if (path.Points.size() < 3 || !(area > 1e-3 * perimeter * perimeter))
    {
      result.Error = "the stroke's curve on the part encloses nothing (draw a loop around the "
                     "window)";
      return result;
    }
    FillWindow(result, path.Points, stroke, parameters.Offset);
    result.Ok = true;
  }
  catch (const std::exception& e)
  {
    result.Error = std::string("the stroke cannot be projected: ") + e.what();
  }
  return result;
}

WindowSketchResult SketchFourSidedWindow(const TriangleMesh& mesh, const Stroke& first,
  const Stroke& second, const WindowSketchParameters& parameters)
{
  WindowSketchResult result;
  try
  {
    const SketchSurface surface(mesh);
    Piece a, b;
    if (!ProjectOpen(surface, first, parameters, "the first stroke ", a, result.Error) ||
      !ProjectOpen(surface, second, parameters, "the second stroke ", b, result.Error))
    {
      return result;
    }
    const double tolerance = 1e-12 * std::max(surface.GetDiagonal(), 1e-300);
    auto same = [&](const Vector3d& p, const Vector3d& q) { return (p - q).norm() <= tolerance; };
    if (a.Points.size() < 2 || b.Points.size() < 2 || same(a.Points.front(), a.Points.back()) ||
      same(b.Points.front(), b.Points.back()))
    {
      result.Error = "a stroke lands on the part at a single point (draw two strokes across the "
                     "window's extent)";
      return result;
    }
    // The end of the first stroke joins the nearer end of the second.
    const double straight =
      (a.Points.back() - b.Points.front()).norm() + (b.Points.back() - a.Points.front()).norm();
    const double crossed =
      (a.Points.back() - b.Points.back()).norm() + (b.Points.front() - a.Points.front()).norm();
    if (crossed < straight)
    {
      std::reverse(b.Points.begin(), b.Points.end());
      std::swap(b.Start, b.End);
    }
    const StrokeView view(first);
    const double nearPixels =
      parameters.SilhouettePixels > 0 ? parameters.SilhouettePixels : std::max(first.Radius, 3.0);
    auto connect =
      [&](const Vector3d& p, const Location& lp, const Vector3d& q, const Location& lq, int k)
    {
      std::vector<Vector3d> geodesic, silhouette;
      if (!surface.Geodesic(lp, lq, geodesic))
      {
        return false;
      }
      result.Connections[k] = SketchConnection::Geodesic;
      result.ConnectionPaths[k] = geodesic;
      if (surface.SilhouettePath(p, q, view, nearPixels, silhouette) &&
        Length(silhouette) <= SilhouettePathLengthRatio * Length(geodesic))
      {
        result.Connections[k] = SketchConnection::Silhouette;
        result.ConnectionPaths[k] = silhouette;
      }
      return true;
    };
    if (!connect(a.Points.back(), a.End, b.Points.front(), b.Start, 0) ||
      !connect(b.Points.back(), b.End, a.Points.front(), a.Start, 1))
    {
      result.Error = "the two strokes land on pieces of the part that no surface path joins";
      return result;
    }
    // The closed curve a, connection 0, b, connection 1 and its four corners.
    std::vector<Vector3d> curve;
    std::array<int, 4> corners{};
    auto add = [&](const std::vector<Vector3d>& points, bool interiorOnly)
    {
      for (size_t i = interiorOnly ? 1 : 0; i < points.size() - (interiorOnly ? 1 : 0); ++i)
      {
        Append(curve, points[i], tolerance);
      }
    };
    corners[0] = 0;
    add(a.Points, false);
    corners[1] = static_cast<int>(curve.size()) - 1;
    add(result.ConnectionPaths[0], true);
    const size_t before = curve.size();
    add(b.Points, false);
    corners[2] = static_cast<int>(before); // b's first point (appended unless it repeats)
    if (curve.size() == before || !same(curve[before], b.Points.front()))
    {
      corners[2] = static_cast<int>(before) - 1;
    }
    corners[3] = static_cast<int>(curve.size()) - 1;
    add(result.ConnectionPaths[1], true);
    while (curve.size() > 1 && same(curve.back(), curve.front()))
    {
      curve.pop_back();
    }
    const std::set<int> distinct(corners.begin(), corners.end());
    double perimeter = 0;
    const double area = PlanarArea(curve, perimeter);
    if (distinct.size() != 4 || corners[3] >= static_cast<int>(curve.size()) ||
      !(area > 1e-3 * perimeter * perimeter))
    {
      result.Error = "the two strokes' curve on the part encloses nothing (draw two strokes "
                     "across the window, apart)";
      return result;
    }
    FillWindow(result, curve, first, parameters.Offset);
    result.Window.Curve.FourSided = true;
    result.Window.Curve.Corners = corners;
    result.Ok = true;
  }
  catch (const std::exception& e)
  {
    result.Error = std::string("the strokes cannot be projected: ") + e.what();
  }
  return result;
}

} // namespace cw
