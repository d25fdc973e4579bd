// The controller of automatic cutaways (Li et al. 2007, section 7.2), shared by `cutaway
// expose`, `cutaway eval-expose` and `cutaway rig --views auto`: per view the occlusion graph
// (one software rasterization into an A-buffer, filters/occlusion; or ID renders,
// widgets/render) and the view rays (filters/inset), view selection by E_v, the inset solver,
// the cut (exact, or interactive) with cut-loose components removed, and a verification image
// that measures each target's visibility ratio and repairs the cuts where a target is still
// covered. Views, graphs, rays and the uncut model's contacts are computed once per session,
// so exposing many targets (the evaluation) pays for them once.
#ifndef cwExpose_h
#define cwExpose_h

#include "cwCamera.h"
#include "cwCutawayModel.h"
#include "cwFragmentBuffer.h"
#include "cwInsetSolver.h"
#include "cwOcclusionGraph.h"
#include "cwRig.h"
#include "cwViewRays.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace cwcli
{

struct ExposeOptions
{
  int Width = 512, Height = 512; ///< pixels of the graph renders, rays and verification
  int RayStride = 4;             ///< a view ray every RayStride pixels
  /// Verification renders that may add rays and re-solve; then one more that removes the
  /// parts still covering a target.
  int RepairRounds = 2;
  double VisibilityGoal = 0.9; ///< a target counts as exposed at this visibility ratio
  /// Views tried in order of energy until one exposes every target without cutting it loose.
  int ViewsToTry = 3;
  /// Views where the targets cover less than this fraction of their pixels in the best view
  /// are not chosen (beyond the paper: a few pixels cannot show a target).
  double MinimumAreaFraction = 0.2;
  /// How the occlusion graphs, footprints and verification images are measured: false (the
  /// default) from one software rasterization per view into an A-buffer of per-part nearest
  /// fragments (cwFragmentBuffer.h); true by ID renders on the GPU (cwVisibilityRenderer.h,
  /// one render per visibility layer). Both give the same layers and edges up to a few
  /// pixels of rasterization difference; the fragments are 7-17x faster than llvmpipe here.
  bool RenderedMeasurement = false;
  /// Polled in every phase (issue 11): per part of the setup, per view and per repair round
  /// here, and inside the fragment rasterization, the occlusion graph, the view rays, the
  /// inset solve and the exact cuts (each at ~10 ms of work); when set, the session throws
  /// cw::Cancelled and the model is unchanged. Null (default): cw::GlobalCancel() (the CLI's
  /// Ctrl-C). The session also hands it to Graph, Inset and CutModel where theirs is null.
  const cw::CancelFlag* Cancel = nullptr;
  /// The view to expose from, when given (the studio's "Expose from this view"): the session
  /// then has this one view and considers neither the rig's views nor candidate views. Unset
  /// (default): view selection (section 5.3) among the rig's saved views, else candidate views.
  std::optional<cw::RigView> FromView;
  /// Told what the session is doing (issue 19, item 5): the step ("occlusion graph of view
  /// sphere-02 (3/14)", "cutting in view anterior: Model_95_femur") and the fraction of the
  /// session's work done, or -1 where the step's share is not known. Called on the calling
  /// thread, between steps; optional. The CLI's progress line shows it.
  std::function<void(const std::string& step, double fraction)> Progress;
  cw::OcclusionGraphParameters Graph;
  cw::InsetParameters Inset;
  cw::CutawayModelParameters CutModel;
};

struct ExposeView
{
  std::string Name;
  cw::CameraParameters Camera;
  cw::OcclusionGraph Graph;
  std::vector<cw::ViewRay> Rays;
  std::vector<int> UncutIds; ///< ID render of the whole uncut model
  /// The fragment buffer of the uncut model (software measurement only): a_v of any targets.
  std::shared_ptr<cw::VisibilityMeasurement> Measurement;
  double GraphSeconds = 0.0, RaySeconds = 0.0;
};

/// View selection (section 5.2.2) for some targets: E_v of every view and the order in which
/// Expose tries them.
struct ViewSelection
{
  /// Per view (in the order of ExposeSession::Views()). A view that shows the targets in less
  /// than ExposeOptions::MinimumAreaFraction of the best view's pixels, or not at all, has an
  /// infinite energy: it is never chosen.
  std::vector<cw::ViewEnergy> Energies;
  std::vector<int> Order; ///< the views of finite energy, lowest first (ties: session order)
  double Seconds = 0.0;
};

/// The session's progress fraction when every view's occlusion graph is measured (the mapping
/// takes [0, 0.05], the graphs [0.05, 0.45], the rays and contacts up to 0.5, the views tried
/// the rest): what a view selection alone reaches.
constexpr double ViewsPreparedFraction = 0.45;

struct ExposeResult
{
  std::vector<int> Targets;
  std::vector<cw::ViewEnergy> Energies; ///< per view
  int View = -1;                        ///< chosen
  int ViewsTried = 0; ///< in order of energy (the chosen one the last, unless none succeeded)
  cw::AutomaticCutaway Solution;
  cw::CutawayModel Cut;
  std::vector<double> Visibility;   ///< per target, final visibility ratio
  std::vector<long> TargetPixels;   ///< per target, pixels drawn alone
  std::vector<char> TargetCutLoose; ///< per target
  double ContextKept = 1.0;         ///< see ContextKept()
  int RepairRoundsUsed = 0;
  double SolveSeconds = 0.0, CutSeconds = 0.0, VerifySeconds = 0.0, SelectSeconds = 0.0;
  std::vector<int> FinalIds; ///< ID render of the cut model from the chosen view
  /// Parts still covering the targets' footprint in the final image: (part, pixels).
  std::vector<std::pair<int, long>> CoveredBy;
  /// Parts removed whole in the last round because their cuts could not clear the targets.
  std::vector<int> RemovedWhole;
};

class ExposeSession
{
public:
  /// views: options.FromView alone when set, else the rig's saved views, or (when it has none)
  /// candidate views. EnsureDisplay() must have succeeded.
  ExposeSession(
    vtkPartitionedDataSetCollection* model, const cw::Rig& rig, const ExposeOptions& options);
  ~ExposeSession();

  const std::vector<ExposeView>& Views();
  /// Occlusion graphs of every view (computed on first use): all that view selection needs.
  /// Cancelled (throws cw::Cancelled): the next call starts again.
  void PrepareViews();
  /// PrepareViews(), then the view rays of every view and the uncut model's contacts (computed
  /// on first use). Cancelled (throws cw::Cancelled): the session stays unprepared, and the
  /// next call starts again.
  void Prepare();
  /// View selection for targets (part indices): E_v of every view and the order Expose tries
  /// them in (calls PrepareViews()). vtkCwViewSelectionFilter reports it. Throws cw::Cancelled.
  ViewSelection SelectViews(const std::vector<int>& targets);
  /// The cutaway exposing targets (part indices). Throws cw::Cancelled (see
  /// ExposeOptions::Cancel).
  ExposeResult Expose(const std::vector<int>& targets);
  const std::vector<cw::PartMapping>& Mappings() const { return this->Mappings_; }
  vtkPartitionedDataSetCollection* Model() const { return this->Model_; }
  bool ViewsFromRig() const { return this->FromRig; }

private:
  ExposeResult ExposeInView(
    const std::vector<int>& targets, int viewIndex, const ExposeResult& selection);
  void Report(const std::string& step, double fraction) const;
  /// The share of the work of the view being tried: (start, length) as fractions of the whole.
  std::pair<double, double> TryShare{ 0.5, 0.5 };
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model_;
  ExposeOptions Options;
  std::vector<cw::PartMapping> Mappings_;
  std::vector<ExposeView> Views_;
  bool ViewsPrepared = false, Prepared = false, FromRig = false;
  std::unique_ptr<cw::ModelRayCaster> Caster;
  std::vector<std::pair<int, int>> UncutTouching;
  std::vector<cw::RasterMesh> UncutMeshes; ///< the model's triangles, for the fragment measurement
};

/// "Context kept" of an exposure (issue 5): of the parts other than the targets that the
/// uncut render shows on the targets' footprint, the share of their uncut pixels that the cut
/// render still shows as the same part. 1 when nothing covers the targets.
double ContextKept(const std::vector<int>& uncutIds, const std::vector<int>& finalIds,
  const std::vector<int>& footprintIds, const std::vector<int>& targets);

/// Candidate views kept for a rig (`cutaway rig --views auto`): the best count by the
/// target-free score (cw::GenericViewScore), at least 30 degrees apart. rendered: measure on the
/// GPU instead of by fragments (see ExposeOptions::RenderedMeasurement).
std::vector<cw::RigView> ProposeViews(
  vtkPartitionedDataSetCollection* model, int count, int width, int height, bool rendered = false);

} // namespace cwcli

#endif
