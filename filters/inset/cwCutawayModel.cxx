#include "cwCutawayModel.h"

#include "cwCancelPoll.h"
#include "cwCappedCut.h"
#include "cwCut.h"
#include "cwInteractiveCut.h"
#include "cwModel.h"
#include "cwPartNames.h"
#include "cwRigModel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataAssembly.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <numeric>
#include <set>

namespace cw
{
namespace
{
/// A part's triangles in a CGAL AABB tree, for contacts between whole parts (issue 24: the
/// vertex sample it replaces, ~400 points a part, missed contacts between them).
struct ContactTree
{
  using K = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<K::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  explicit ContactTree(const TriangleMesh& mesh)
  {
    for (const auto& p : mesh.Points)
    {
      this->Points.emplace_back(p.x(), p.y(), p.z());
    }
    for (const auto& t : mesh.Triangles)
    {
      const K::Triangle_3 tri(this->Points[t[0]], this->Points[t[1]], this->Points[t[2]]);
      if (!tri.is_degenerate()) // CGAL's triangle predicates assume non-degenerate triangles
      {
        this->T.push_back(tri);
      }
    }
    this->AabbTree.insert(this->T.begin(), this->T.end());
    this->AabbTree.build();
  }

  /// Whether a point of this part inside region lies within tol of other's triangles.
  bool PointNear(const ContactTree& other, const CGAL::Bbox_3& region, double tol) const
  {
    if (other.T.empty())
    {
      return false;
    }
    std::vector<Tree::Primitive_id> near;
    for (const K::Point_3& p : this->Points)
    {
      if (!CGAL::do_overlap(p.bbox(), region))
      {
        continue;
      }
      const CGAL::Bbox_3 around(
        p.x() - tol, p.y() - tol, p.z() - tol, p.x() + tol, p.y() + tol, p.z() + tol);
      near.clear();
      other.AabbTree.all_intersected_primitives(around, std::back_inserter(near));
      for (const auto& id : near)
      {
        if (CGAL::squared_distance(p, *id) <= tol * tol)
        {
          return true;
        }
      }
    }
    return false;
  }

  /// Whether a triangle of this part inside region intersects other's triangles.
  bool Crosses(const ContactTree& other, const CGAL::Bbox_3& region) const
  {
    if (other.T.empty())
    {
      return false;
    }
    for (const K::Triangle_3& t : this->T)
    {
      if (CGAL::do_overlap(t.bbox(), region) && other.AabbTree.do_intersect(t))
      {
        return true;
      }
    }
    return false;
  }

  std::vector<K::Point_3> Points;
  Triangles T;
  Tree AabbTree;
};

vtkSmartPointer<vtkPolyData> ToPolyData(const CutResult& r)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (const auto& p : r.Mesh.Points)
  {
    pts->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : r.Mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  out->SetPoints(pts);
  out->SetPolys(polys);
  vtkNew<vtkUnsignedCharArray> cut;
  cut->SetName("cut_surface");
  cut->SetNumberOfTuples(static_cast<vtkIdType>(r.CutSurface.size()));
  for (size_t k = 0; k < r.CutSurface.size(); ++k)
  {
    cut->SetValue(static_cast<vtkIdType>(k), r.CutSurface[k]);
  }
  out->GetCellData()->AddArray(cut);
  return out;
}

int Find(std::vector<int>& parent, int i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

std::vector<int> Components(
  int n, const std::vector<char>& present, const std::vector<std::pair<int, int>>& edges)
{
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& e : edges)
  {
    if (present[e.first] && present[e.second])
    {
      parent[Find(parent, e.first)] = Find(parent, e.second);
    }
  }
  std::vector<int> label(n, -1);
  for (int i = 0; i < n; ++i)
  {
    if (present[i])
    {
      label[i] = Find(parent, i);
    }
  }
  return label;
}
} // namespace

std::vector<std::pair<int, int>> TouchingParts(const std::vector<vtkPolyData*>& parts,
  double tolerance, const std::vector<std::pair<int, int>>* onlyPairsWith, const CancelFlag* cancel)
{
  const int n = static_cast<int>(parts.size());
  std::vector<std::array<double, 6>> box(n);
  std::vector<char> ok(n, 0);
  for (int i = 0; i < n; ++i)
  {
    if (parts[i] && parts[i]->GetNumberOfCells() > 0 && parts[i]->GetNumberOfPoints() > 0)
    {
      parts[i]->GetBounds(box[i].data());
      ok[i] = 1;
    }
  }
  std::vector<std::pair<int, int>> candidates;
  if (onlyPairsWith)
  {
    candidates = *onlyPairsWith;
  }
  else
  {
    for (int i = 0; i < n; ++i)
    {
      for (int j = i + 1; j < n; ++j)
      {
        candidates.push_back({ i, j });
      }
    }
  }
  const double tol = std::max(0.0, tolerance);
  std::map<int, std::unique_ptr<ContactTree>> trees;
  auto tree = [&](int i) -> const ContactTree&
  {
    auto& t = trees[i];
    if (!t)
    {
      t = std::make_unique<ContactTree>(ToTriangleMesh(parts[i]));
    }
    return *t;
  };
  std::vector<std::pair<int, int>> out;
  for (auto e : candidates)
  {
    int i = std::min(e.first, e.second), j = std::max(e.first, e.second);
    if (i == j || !ok[i] || !ok[j])
    {
      continue;
    }
    // Where both boxes (grown by the tolerance) overlap: contacts can only be there.
    CGAL::Bbox_3 region;
    bool overlap = true;
    double lo[3], hi[3];
    for (int k = 0; k < 3 && overlap; ++k)
    {
      lo[k] = std::max(box[i][2 * k], box[j][2 * k]) - tol;
      hi[k] = std::min(box[i][2 * k + 1], box[j][2 * k + 1]) + tol;
      overlap = lo[k] <= hi[k];
    }
    if (!overlap)
    {
      continue;
    }
    region = CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
    PollCancel(cancel, "contacts"); // two AABB trees' queries per pair
    // Every point of each part against the other's triangles, and the triangles of the first
    // against the second's (surfaces crossing with no point near the other). Still missed:
    // two edges passing within the tolerance with no point of either near the other surface.
    const ContactTree& a = tree(i);
    const ContactTree& b = tree(j);
    if (a.PointNear(b, region, tol) || b.PointNear(a, region, tol) || a.Crosses(b, region))
    {
      out.push_back({ i, j });
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

CutawayModel ApplyCutaway(vtkPartitionedDataSetCollection* model,
  const std::vector<PartMapping>& mappings, const CutawayState& state,
  const std::vector<int>& protectedParts, const CutawayModelParameters& parameters,
  const std::vector<std::pair<int, int>>* uncutTouching)
{
  const int n = static_cast<int>(GetNumberOfParts(model));
  CutawayModel out;
  out.Cut.assign(n, 0);
  out.Removed.assign(n, 0);
  out.CutLoose.assign(n, 0);
  std::set<int> keep(protectedParts.begin(), protectedParts.end());

  auto t0 = std::chrono::steady_clock::now();
  std::vector<vtkSmartPointer<vtkPolyData>> meshes(n);
  for (int i = 0; i < n; ++i)
  {
    PollCancel(parameters.Cancel, "cut"); // the exact cut polls inside too
    vtkPolyData* mesh = GetPartMesh(model, i);
    meshes[i] = mesh;
    if (i >= static_cast<int>(state.Cuts.size()) || keep.count(i))
    {
      continue;
    }
    const PartCut& c = state.Cuts[i];
    if (c.Removed)
    {
      meshes[i] = vtkSmartPointer<vtkPolyData>::New();
      out.Removed[i] = 1;
      continue;
    }
    if (!c.Open || !mesh)
    {
      continue;
    }
    const CuttingVolume volume = mappings[i].Volume(c);
    if (!volume.IsValid())
    {
      // Left whole it would cover the targets: removed instead, and said so.
      out.Errors.push_back(GetPartName(model, i) + ": no cutting volume for its range");
      meshes[i] = vtkSmartPointer<vtkPolyData>::New();
      out.Removed[i] = 1;
      continue;
    }
    const TriangleMesh part = ToTriangleMesh(mesh);
    CutParameters exact;
    exact.Cancel = parameters.Cancel;
    // Corefinement refuses self-intersecting parts (common in CAD exports and atlases): the
    // interactive cut stands in, capped, as in `cutaway cut` and pipeline cut steps
    // (cwCappedCut.h), so no opening is left uncapped.
    std::string fallback;
    CutResult r = parameters.Interactive ? CutPartInteractive(part, volume)
                                         : CutPartCapped(part, volume, exact, &fallback);
    if (!r.Ok)
    {
      // Left whole it would cover the targets: removed instead, and said so.
      out.Errors.push_back(GetPartName(model, i) + ": " + r.Error + "; removed");
      meshes[i] = vtkSmartPointer<vtkPolyData>::New();
      out.Removed[i] = 1;
      continue;
    }
    if (!fallback.empty())
    {
      out.Errors.push_back(
        GetPartName(model, i) + ": " + fallback + "; cut on the interactive path instead");
    }
    out.Cut[i] = 1;
    meshes[i] = ToPolyData(r);
    if (r.Mesh.Triangles.empty())
    {
      out.Removed[i] = 1;
    }
  }
  auto t1 = std::chrono::steady_clock::now();
  out.CutSeconds = std::chrono::duration<double>(t1 - t0).count();

  // Components of touching parts, before and after the cuts.
  double bounds[6];
  model->GetBounds(bounds);
  const double dx = bounds[1] - bounds[0], dy = bounds[3] - bounds[2], dz = bounds[5] - bounds[4];
  const double diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double tol = parameters.TouchFraction * diagonal;
  std::vector<vtkPolyData*> before(n), after(n);
  std::vector<char> present(n, 1), presentAfter(n, 0);
  for (int i = 0; i < n; ++i)
  {
    before[i] = GetPartMesh(model, i);
    after[i] = meshes[i];
    present[i] = before[i] && before[i]->GetNumberOfCells() > 0;
    presentAfter[i] = present[i] && !out.Removed[i] && meshes[i]->GetNumberOfCells() > 0;
  }
  std::vector<std::pair<int, int>> touching0 =
    uncutTouching ? *uncutTouching : TouchingParts(before, tol, nullptr, parameters.Cancel);
  // Only pairs with a cut part can have changed.
  std::vector<std::pair<int, int>> recheck, touching1;
  for (const auto& e : touching0)
  {
    if (!presentAfter[e.first] || !presentAfter[e.second])
    {
      continue;
    }
    if (out.Cut[e.first] || out.Cut[e.second])
    {
      recheck.push_back(e);
    }
    else
    {
      touching1.push_back(e);
    }
  }
  for (const auto& e : TouchingParts(after, tol, &recheck, parameters.Cancel))
  {
    touching1.push_back(e);
  }
  const std::vector<int> comp0 = Components(n, present, touching0);
  const std::vector<int> comp1 = Components(n, presentAfter, touching1);
  std::map<int, std::vector<int>> members1;
  for (int i = 0; i < n; ++i)
  {
    if (comp1[i] >= 0)
    {
      members1[comp1[i]].push_back(i);
    }
  }
  std::map<int, int> size0;
  for (int i = 0; i < n; ++i)
  {
    if (comp0[i] >= 0)
    {
      ++size0[comp0[i]];
    }
  }
  const double modelVolume = std::max(1e-300, dx * dy * dz);
  for (const auto& m : members1)
  {
    // Separated by the cuts: its uncut component had more (present) parts.
    const int c0 = comp0[m.second.front()];
    int stillThere = 0;
    for (int i = 0; i < n; ++i)
    {
      stillThere += comp0[i] == c0 && presentAfter[i];
    }
    const bool separated = static_cast<int>(m.second.size()) < stillThere;
    if (!separated)
    {
      continue;
    }
    double b[6] = { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
    for (int i : m.second)
    {
      double pb[6];
      meshes[i]->GetBounds(pb);
      for (int k = 0; k < 3; ++k)
      {
        b[2 * k] = std::min(b[2 * k], pb[2 * k]);
        b[2 * k + 1] = std::max(b[2 * k + 1], pb[2 * k + 1]);
      }
    }
    const double volume = (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4]);
    if (volume >= parameters.LooseVolumeFraction * modelVolume)
    {
      continue;
    }
    for (int i : m.second)
    {
      out.CutLoose[i] = 1;
      if (!keep.count(i))
      {
        out.Removed[i] = 1;
        meshes[i] = vtkSmartPointer<vtkPolyData>::New();
      }
    }
  }
  out.ComponentSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();

  // The cut model: same parts, names and assembly; removed parts empty.
  std::vector<RawPart> raw;
  for (int i = 0; i < n; ++i)
  {
    RawPart p;
    p.Name = GetPartName(model, i);
    // A copy: BuildModel writes the colour into the mesh's field data.
    p.Mesh = vtkSmartPointer<vtkPolyData>::New();
    if (meshes[i])
    {
      p.Mesh->ShallowCopy(meshes[i]);
    }
    double color[3];
    if (GetPartColor(model, i, color))
    {
      p.HasColor = true;
      p.Color = { { color[0], color[1], color[2] } };
    }
    p.Groups = GetPartGroups(model, i);
    p.DisplayName = GetStoredDisplayName(model, i);
    raw.push_back(p);
  }
  out.Model = BuildModel(raw);
  return out;
}

} // namespace cw
