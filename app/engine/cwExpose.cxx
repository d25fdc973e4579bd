#include "cwExpose.h"

#include "cwCancelPoll.h"
#include "cwModel.h"
#include "cwModelFragments.h"
#include "cwParallelJobs.h"
#include "cwPartNames.h"
#include "cwVisibilityRenderer.h"

#include <Eigen/Geometry>

#include <vtkPolyData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

namespace cwcli
{
namespace
{
double Since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The measurement of one view: an A-buffer of meshes (the model's, when given) or ID renders.
std::unique_ptr<cw::VisibilityMeasurement> Measure(vtkPartitionedDataSetCollection* model,
  const cw::CameraParameters& camera, int width, int height, bool rendered,
  const std::vector<cw::RasterMesh>* meshes = nullptr, const cw::CancelFlag* cancel = nullptr)
{
  if (rendered)
  {
    return std::make_unique<cw::VisibilityRenderer>(model, camera, width, height);
  }
  cw::FragmentBufferParameters raster;
  raster.Width = width;
  raster.Height = height;
  raster.Cancel = cancel;
  return meshes
    ? std::make_unique<cw::FragmentVisibility>(*meshes, camera, raster)
    : std::make_unique<cw::FragmentVisibility>(cw::ModelRasterMeshes(model), camera, raster);
}

/// Renders made by a measurement: the GPU's count, or the graph's look-ups for fragments.
int RendersOf(const cw::VisibilityMeasurement& m, const cw::OcclusionGraph& g)
{
  const auto* r = dynamic_cast<const cw::VisibilityRenderer*>(&m);
  return r ? r->GetRenders() : g.Renders;
}

std::vector<int> AllParts(vtkPartitionedDataSetCollection* model)
{
  std::vector<int> all(cw::GetNumberOfParts(model));
  for (size_t i = 0; i < all.size(); ++i)
  {
    all[i] = static_cast<int>(i);
  }
  return all;
}

std::array<double, 6> Bounds(vtkPartitionedDataSetCollection* model)
{
  std::array<double, 6> b;
  model->GetBounds(b.data());
  return b;
}
} // namespace

double ContextKept(const std::vector<int>& uncutIds, const std::vector<int>& finalIds,
  const std::vector<int>& footprintIds, const std::vector<int>& targets)
{
  std::set<int> isTarget(targets.begin(), targets.end());
  std::set<int> covering;
  for (size_t k = 0; k < footprintIds.size() && k < uncutIds.size(); ++k)
  {
    if (footprintIds[k] >= 0 && uncutIds[k] >= 0 && !isTarget.count(uncutIds[k]))
    {
      covering.insert(uncutIds[k]);
    }
  }
  long before = 0, kept = 0;
  for (size_t k = 0; k < uncutIds.size() && k < finalIds.size(); ++k)
  {
    if (uncutIds[k] >= 0 && covering.count(uncutIds[k]))
    {
      ++before;
      kept += finalIds[k] == uncutIds[k];
    }
  }
  return before == 0 ? 1.0 : static_cast<double>(kept) / before;
}

ExposeSession::ExposeSession(
  vtkPartitionedDataSetCollection* model, const cw::Rig& rig, const ExposeOptions& options)
  : Model_(model)
  , Options(options)
{
  // One flag for every phase (the parts' own flags, when set, win).
  const cw::CancelFlag* cancel = this->Options.Cancel;
  for (const cw::CancelFlag** f :
    { &this->Options.Graph.Cancel, &this->Options.Inset.Cancel, &this->Options.CutModel.Cancel })
  {
    *f = *f ? *f : cancel;
  }
  std::map<std::string, const cw::RigPart*> byName;
  for (const auto& p : rig.Parts)
  {
    byName[p.Name] = &p;
  }
  const unsigned int n = cw::GetNumberOfParts(model);
  for (unsigned int i = 0; i < n; ++i)
  {
    cw::PollCancel(cancel, "expose"); // a window's rig curve, the volume fitted to the points
    this->Report("mapping " + cw::PartDisplayName(model, i), 0.05 * i / std::max(1u, n));
    auto it = byName.find(cw::GetPartName(model, i));
    this->Mappings_.push_back(it == byName.end() ? cw::PartMapping{}
        : it->second->HasWindow // a window on the part's surface (cwPartMapping.h)
        ? cw::PartMapping(*it->second, cw::CachedRigWindow(*it->second, cw::GetPartMesh(model, i)))
        : cw::PartMapping(*it->second));
    // The cutting volumes reach the whole part (cwPartMapping.h: poorly fitted tubes).
    if (vtkPolyData* mesh = cw::GetPartMesh(model, i))
    {
      std::vector<Eigen::Vector3d> points(static_cast<size_t>(mesh->GetNumberOfPoints()));
      for (vtkIdType k = 0; k < mesh->GetNumberOfPoints(); ++k)
      {
        mesh->GetPoint(k, points[k].data());
      }
      this->Mappings_.back().FitVolumeToPoints(points);
    }
  }
  if (this->Options.FromView)
  {
    ExposeView view;
    view.Name = this->Options.FromView->Name;
    view.Camera = this->Options.FromView->Camera;
    this->Views_.push_back(view);
  }
  else if (!rig.Views.empty())
  {
    this->FromRig = true;
    for (const auto& v : rig.Views)
    {
      ExposeView view;
      view.Name = v.Name;
      view.Camera = v.Camera;
      this->Views_.push_back(view);
    }
  }
  else
  {
    for (const auto& c : cw::CandidateViews(Bounds(model)))
    {
      ExposeView view;
      view.Name = c.Name;
      view.Camera = c.Camera;
      this->Views_.push_back(view);
    }
  }
}

ExposeSession::~ExposeSession() = default;

void ExposeSession::Report(const std::string& step, double fraction) const
{
  if (this->Options.Progress)
  {
    this->Options.Progress(step, fraction);
  }
}

const std::vector<ExposeView>& ExposeSession::Views()
{
  return this->Views_;
}

void ExposeSession::PrepareViews()
{
  if (this->ViewsPrepared)
  {
    return;
  }
  const cw::CancelFlag* cancel = this->Options.Cancel;
  cw::PollCancel(cancel, "expose");
  // The rays' caster (Prepare) is built here, where the session's polls have always built it.
  this->Caster = std::make_unique<cw::ModelRayCaster>(this->Model_);
  const int w = this->Options.Width, h = this->Options.Height;
  cw::PollCancel(cancel, "expose");
  if (!this->Options.RenderedMeasurement)
  {
    this->UncutMeshes = cw::ModelRasterMeshes(this->Model_);
  }
  for (size_t k = 0; k < this->Views_.size(); ++k)
  {
    ExposeView& v = this->Views_[k];
    cw::PollCancel(cancel, "expose");
    this->Report("occlusion graph of view " + v.Name + " (" + std::to_string(k + 1) + "/" +
        std::to_string(this->Views_.size()) + ")",
      0.05 + (ViewsPreparedFraction - 0.05) * k / this->Views_.size());
    auto t0 = std::chrono::steady_clock::now();
    std::shared_ptr<cw::VisibilityMeasurement> m = Measure(
      this->Model_, v.Camera, w, h, this->Options.RenderedMeasurement, &this->UncutMeshes, cancel);
    v.Graph = cw::ComputeOcclusionGraph(*m, this->Options.Graph);
    v.Graph.Renders = RendersOf(*m, v.Graph);
    v.UncutIds = m->Render(AllParts(this->Model_)).Ids;
    if (!this->Options.RenderedMeasurement)
    {
      v.Measurement = m; // a look-up: kept for a_v of any targets
    }
    v.GraphSeconds = Since(t0);
  }
  this->ViewsPrepared = true;
}

void ExposeSession::Prepare()
{
  if (this->Prepared)
  {
    return;
  }
  this->PrepareViews();
  const cw::CancelFlag* cancel = this->Options.Cancel;
  const int w = this->Options.Width, h = this->Options.Height;
  this->Report("view rays", ViewsPreparedFraction);
  // The view rays of every view on both cores: each view's cast reads the caster's triangles and
  // writes only its own rays (the measurements above run on their own thread pool).
  cw::RunJobs(this->Views_.size(), 0, cancel, "view rays",
    [&](std::size_t k)
    {
      ExposeView& v = this->Views_[k];
      const auto t0 = std::chrono::steady_clock::now();
      v.Rays = this->Caster->CastGrid(v.Camera, w, h, this->Options.RayStride, cancel);
      v.RaySeconds = Since(t0);
    });
  cw::PollCancel(cancel, "expose");
  std::vector<vtkPolyData*> parts;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(this->Model_); ++i)
  {
    parts.push_back(cw::GetPartMesh(this->Model_, i));
  }
  std::array<double, 6> b = Bounds(this->Model_);
  const double diagonal =
    std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) + std::pow(b[5] - b[4], 2));
  this->UncutTouching =
    cw::TouchingParts(parts, this->Options.CutModel.TouchFraction * diagonal, nullptr, cancel);
  this->Prepared = true;
}

ViewSelection ExposeSession::SelectViews(const std::vector<int>& targets)
{
  this->PrepareViews();
  ViewSelection selection;
  const int w = this->Options.Width, h = this->Options.Height;
  const long window = static_cast<long>(w) * h;
  // View selection (5.2.2): a_v the union of the targets' footprints drawn alone.
  auto t0 = std::chrono::steady_clock::now();
  for (ExposeView& v : this->Views_)
  {
    std::shared_ptr<cw::VisibilityMeasurement> m = v.Measurement;
    if (!m)
    {
      m = Measure(this->Model_, v.Camera, w, h, true); // ID renders: not kept between calls
    }
    const long area = cw::TargetPixels(*m, targets);
    selection.Energies.push_back(cw::ComputeViewEnergy(v.Graph, targets, area, window));
  }
  // Beyond the paper: a view that shows the targets much smaller than the best one does (a
  // few pixels of a bolt seen end-on) cannot expose them legibly, whatever its occluders.
  long best = 0;
  for (const auto& e : selection.Energies)
  {
    best = std::max(best, e.TargetPixels);
  }
  for (auto& e : selection.Energies)
  {
    if (e.TargetPixels < this->Options.MinimumAreaFraction * best)
    {
      e.Energy = std::numeric_limits<double>::infinity();
    }
  }
  selection.Seconds = Since(t0);
  // The lowest-energy view first; when its cutaway leaves a target covered or cut loose from
  // its neighbours, the next ones (beyond the paper), keeping the first that succeeds.
  std::vector<int>& order = selection.Order;
  for (size_t v = 0; v < selection.Energies.size(); ++v)
  {
    if (std::isfinite(selection.Energies[v].Energy))
    {
      order.push_back(static_cast<int>(v));
    }
  }
  std::stable_sort(order.begin(), order.end(),
    [&](int a, int b) { return selection.Energies[a].Energy < selection.Energies[b].Energy; });
  return selection;
}

ExposeResult ExposeSession::Expose(const std::vector<int>& targets)
{
  this->Prepare();
  ExposeResult result;
  result.Targets = targets;
  const ViewSelection selection = this->SelectViews(targets);
  result.Energies = selection.Energies;
  result.SelectSeconds = selection.Seconds;
  const std::vector<int>& order = selection.Order;
  if (order.empty())
  {
    return result;
  }
  ExposeResult first;
  for (size_t k = 0; k < order.size() && static_cast<int>(k) < this->Options.ViewsToTry; ++k)
  {
    cw::PollCancel(this->Options.Cancel, "expose");
    // Each view tried takes what is left after the preparation in equal shares of the views
    // that may be tried (most exposures succeed in the first).
    this->TryShare = { 0.5 + 0.5 * k / std::min<size_t>(order.size(), this->Options.ViewsToTry),
      0.5 / std::min<size_t>(order.size(), this->Options.ViewsToTry) };
    ExposeResult r = this->ExposeInView(targets, order[k], result);
    r.ViewsTried = static_cast<int>(k) + 1;
    bool ok = true;
    for (size_t j = 0; j < targets.size(); ++j)
    {
      ok = ok && r.Visibility[j] >= this->Options.VisibilityGoal && !r.TargetCutLoose[j];
    }
    if (ok)
    {
      return r;
    }
    if (k == 0)
    {
      first = std::move(r);
    }
  }
  first.ViewsTried = std::min<int>(static_cast<int>(order.size()), this->Options.ViewsToTry);
  return first;
}

ExposeResult ExposeSession::ExposeInView(
  const std::vector<int>& targets, int viewIndex, const ExposeResult& selection)
{
  ExposeResult result = selection;
  result.View = viewIndex;
  const int w = this->Options.Width, h = this->Options.Height;
  auto t0 = std::chrono::steady_clock::now();
  const ExposeView& view = this->Views_[viewIndex];

  cw::InsetProblem problem;
  problem.Mappings = this->Mappings_;
  problem.Graph = view.Graph;
  problem.Rays = view.Rays;
  problem.Parameters = this->Options.Inset;

  const cw::CancelFlag* cancel = this->Options.Cancel;
  const std::vector<int> footprint = Measure(
    this->Model_, view.Camera, w, h, this->Options.RenderedMeasurement, &this->UncutMeshes, cancel)
                                       ->Render(targets)
                                       .Ids;
  result.TargetPixels.assign(targets.size(), 0);
  for (int id : footprint)
  {
    for (size_t k = 0; k < targets.size(); ++k)
    {
      result.TargetPixels[k] += id == targets[k];
    }
  }

  // Parts whose mapping cannot clear the targets (a cut that leaves covering geometry after
  // the repair rounds: a wide part on a thin tube axis, a clipped CAD part) are removed whole
  // in a last round, and reported as removed.
  std::set<int> forced;
  for (int round = 0;; ++round)
  {
    cw::PollCancel(cancel, "expose");
    // Rounds share the view's part of the work: the first half to the first round's cut.
    const double roundStart =
      this->TryShare.first + this->TryShare.second * (round == 0 ? 0.0 : 1.0 - 0.5 / round);
    const std::string in = " in view " + view.Name +
      (round == 0 ? std::string() : " (repair round " + std::to_string(round) + ")");
    this->Report("solving the cuts" + in, roundStart);
    t0 = std::chrono::steady_clock::now();
    if (round <= this->Options.RepairRounds)
    {
      result.Solution = cw::SolveAutomaticCutaway(problem, targets);
    }
    for (int q : forced)
    {
      result.Solution.Final.Cuts[q].Removed = true;
    }
    result.SolveSeconds += Since(t0);
    this->Report("cutting" + in, -1.0);
    t0 = std::chrono::steady_clock::now();
    result.Cut = cw::ApplyCutaway(this->Model_, this->Mappings_, result.Solution.Final, targets,
      this->Options.CutModel, &this->UncutTouching);
    result.CutSeconds += Since(t0);

    // Verification (issue 5): the exact cut model rendered, each target's visibility ratio.
    this->Report("checking what shows" + in, -1.0);
    t0 = std::chrono::steady_clock::now();
    cw::PollCancel(cancel, "expose");
    result.FinalIds = Measure(
      result.Cut.Model, view.Camera, w, h, this->Options.RenderedMeasurement, nullptr, cancel)
                        ->Render(AllParts(result.Cut.Model))
                        .Ids;
    result.Visibility.assign(targets.size(), 0.0);
    std::vector<std::pair<int, int>> covered;
    for (size_t k = 0; k < footprint.size(); ++k)
    {
      const int t = footprint[k];
      if (t < 0)
      {
        continue;
      }
      for (size_t j = 0; j < targets.size(); ++j)
      {
        if (targets[j] == t && result.FinalIds[k] == t)
        {
          result.Visibility[j] += 1.0;
        }
      }
      if (result.FinalIds[k] != t &&
        std::find(targets.begin(), targets.end(), result.FinalIds[k]) == targets.end())
      {
        covered.push_back({ static_cast<int>(k % w), static_cast<int>(k / w) });
      }
    }
    std::map<int, long> coveredBy;
    for (const auto& px : covered)
    {
      ++coveredBy[result.FinalIds[static_cast<size_t>(px.second) * w + px.first]];
    }
    result.CoveredBy.assign(coveredBy.begin(), coveredBy.end());
    bool allClear = true;
    for (size_t j = 0; j < targets.size(); ++j)
    {
      result.Visibility[j] =
        result.TargetPixels[j] > 0 ? result.Visibility[j] / result.TargetPixels[j] : 0.0;
      allClear = allClear && result.Visibility[j] >= this->Options.VisibilityGoal;
    }
    result.VerifySeconds += Since(t0);
    if (allClear || covered.empty() || round > this->Options.RepairRounds)
    {
      break;
    }
    if (round == this->Options.RepairRounds)
    {
      for (const auto& c : result.CoveredBy)
      {
        if (c.first >= 0)
        {
          forced.insert(c.first);
        }
      }
      result.RemovedWhole.assign(forced.begin(), forced.end());
      continue;
    }
    // Repair: rays through the covered pixels themselves join the problem, and it is solved
    // again (what covers a target there is then cut).
    t0 = std::chrono::steady_clock::now();
    std::vector<cw::ViewRay> extra = this->Caster->CastPixels(view.Camera, w, h, covered, cancel);
    problem.Rays.insert(problem.Rays.end(), std::make_move_iterator(extra.begin()),
      std::make_move_iterator(extra.end()));
    result.SolveSeconds += Since(t0);
    ++result.RepairRoundsUsed;
  }
  result.TargetCutLoose.assign(targets.size(), 0);
  for (size_t j = 0; j < targets.size(); ++j)
  {
    result.TargetCutLoose[j] = result.Cut.CutLoose[targets[j]];
  }
  result.ContextKept = ContextKept(view.UncutIds, result.FinalIds, footprint, targets);
  return result;
}

std::vector<cw::RigView> ProposeViews(
  vtkPartitionedDataSetCollection* model, int count, int width, int height, bool rendered)
{
  struct Scored
  {
    cw::CandidateView View;
    double Score;
  };
  std::vector<Scored> scored;
  const std::vector<int> all = AllParts(model);
  const std::vector<cw::RasterMesh> meshes =
    rendered ? std::vector<cw::RasterMesh>{} : cw::ModelRasterMeshes(model);
  for (const auto& c : cw::CandidateViews(Bounds(model), 14))
  {
    cw::PollCancel(nullptr, "views"); // the CLI's Ctrl-C; the measurement polls it too
    auto m = Measure(model, c.Camera, width, height, rendered, &meshes);
    const cw::OcclusionGraph g = cw::ComputeOcclusionGraph(*m);
    long covered = 0;
    for (int id : m->Render(all).Ids)
    {
      covered += id >= 0;
    }
    scored.push_back({ c, cw::GenericViewScore(g, covered, static_cast<long>(width) * height) });
  }
  std::stable_sort(scored.begin(), scored.end(),
    [](const Scored& a, const Scored& b) { return a.Score < b.Score; });
  std::vector<cw::RigView> out;
  std::vector<Eigen::Vector3d> directions;
  for (const Scored& s : scored)
  {
    if (static_cast<int>(out.size()) >= count)
    {
      break;
    }
    const auto& c = s.View.Camera;
    const Eigen::Vector3d d = (Eigen::Vector3d(c.Position[0], c.Position[1], c.Position[2]) -
      Eigen::Vector3d(c.FocalPoint[0], c.FocalPoint[1], c.FocalPoint[2]))
                                .normalized();
    bool apart = true;
    for (const auto& e : directions)
    {
      apart = apart && d.dot(e) < std::cos(30.0 * M_PI / 180.0);
    }
    if (!apart)
    {
      continue;
    }
    directions.push_back(d);
    out.push_back({ "auto-" + s.View.Name, s.View.Camera });
  }
  return out;
}

} // namespace cwcli
