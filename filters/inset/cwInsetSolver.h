// Inset constraints and the automatic cutaway (Li et al. 2007, sections 5.3, 7.1 and 7.2),
// solved on rays instead of by re-rendering: for pixels of the chosen view, the hits of the
// view ray with every part, in depth order (RayHits, from cw::CastRays or a test). VTK-free.
//
//  - "The tightest cutting parameter ranges enclosing a region" of a part P: the parameter
//    bounding range of P's surface hits (and samples of P's interior between them) that lie
//    in front of that region along the rays, plus a margin of one ray spacing.
//  - Inset constraint on an edge Q -> P (Q occludes P): where P is cut, Q's cut contains Q's
//    points in front of P's cut grown by P's inset amount. Read downwards, P's cut lies inside
//    the part of P that Q's cut uncovers, shifted inwards by P's inset amount (the paper's
//    wording); read upwards, Q's cut is expanded enough to reveal a rim of P that wide. So the
//    cuts form terraces: each inner cut smaller by at least its inset amount.
//  - Automatic cutaway (7.2): parts above a target fully open and the targets with their
//    descendants closed (the start of the animation); then, deepest first, each non-target part
//    closed as far as possible without occluding any target and subject to the insets.
//  - Propagation (7.1): after a manipulated cut, up through its ancestors (grow to keep the
//    insets clear) and down through its descendants (shrink inside the openings).
#ifndef cwInsetSolver_h
#define cwInsetSolver_h

#include "cwOcclusionGraph.h"
#include "cwPartMapping.h"
#include "cwinset_export.h"

#include <Eigen/Core>

#include <vector>

namespace cw
{

struct CWINSET_EXPORT RayHit
{
  int Part = -1;
  double T = 0.0; ///< distance from the ray's origin, model units
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();
};

/// One view ray through a pixel, with every surface crossing sorted by T.
struct CWINSET_EXPORT ViewRay
{
  int X = 0, Y = 0; ///< pixel
  Eigen::Vector3d Origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d Direction = Eigen::Vector3d::UnitZ(); ///< unit
  /// Model-space distance between neighbouring rays per unit T (0 for parallel rays, whose
  /// spacing is Spacing alone).
  double SpreadPerDistance = 0.0;
  double Spacing = 0.0; ///< model-space distance between neighbouring rays at T = 0
  std::vector<RayHit> Hits;
  double SpacingAt(double t) const { return this->Spacing + this->SpreadPerDistance * t; }
};

struct CWINSET_EXPORT InsetParameters
{
  /// Inset amount as a fraction of the largest dimension of a part's cutting-volume extents
  /// (section 5.3). Dimensionless; default 0.05 (the paper's); range [0, 0.5].
  double InsetFraction = 0.05;
  /// Extra margin around collected points, in ray spacings. Default 1.5; range [0, 10].
  double MarginRays = 1.5;
  /// Samples of a part's interior between consecutive crossings of a ray (so that a wedge,
  /// which is not convex, contains the whole chord). Default 3; range [0, 32].
  int InteriorSamples = 3;
  /// Polled every 256 rays and per part of SolveAutomaticCutaway; when set, it throws
  /// cw::Cancelled("inset solve cancelled"). Null (default): cw::GlobalCancel().
  const CancelFlag* Cancel = nullptr;
};

/// The cut of every part for one view.
struct CWINSET_EXPORT CutawayState
{
  std::vector<PartCut> Cuts;
};

/// Everything the solver needs for one view.
struct CWINSET_EXPORT InsetProblem
{
  std::vector<PartMapping> Mappings; ///< per part
  OcclusionGraph Graph;
  std::vector<ViewRay> Rays;
  InsetParameters Parameters;
};

struct CWINSET_EXPORT AutomaticCutaway
{
  CutawayState Initial; ///< ancestors open fully, targets and descendants closed
  CutawayState Final;   ///< after closing from the leaves up
};

/// Section 7.2. extraRequired (optional, per part): model points that part's cut must also
/// contain (the repair step of a verification render).
CWINSET_EXPORT AutomaticCutaway SolveAutomaticCutaway(const InsetProblem& problem,
  const std::vector<int>& targets,
  const std::vector<std::vector<Eigen::Vector3d>>* extraRequired = nullptr);

/// Section 7.1: the cut of part is set to cut, then the insets are enforced up and down the
/// graph from it. Returns the number of cuts changed besides part.
CWINSET_EXPORT int PropagateInsets(
  const InsetProblem& problem, CutawayState& state, int part, const PartCut& cut);

/// Section 7.1, "opens ... the cutting volume of the clicked structure as much as possible with
/// respect to the inset constraints": the widest cut of part whose copy grown by part's inset
/// amount holds none of part's crossings covered by a part in front of it (a part with points
/// outside its cut there), so every edge into part keeps its inset. Nothing covering it: the
/// whole range. A box cut runs through the whole part along the depth (the frame axis most
/// aligned with the rays); across the screen it starts from the range enclosing part's region
/// seen through the openings and, while a covered crossing is inside the grown copy, moves the
/// side whose smallest move excludes one and keeps the most seen crossings (greedy: wide, not
/// proven widest). A tube's wedge shrinks evenly by multiples of the inset instead. Closed when
/// nothing of part is seen or its mapping cannot cut.
CWINSET_EXPORT PartCut WidestCut(const InsetProblem& problem, const CutawayState& state, int part);

/// Section 7.1, closing "as much as possible": the narrowest cut of part its cut children
/// allow (the tightest range holding part's points in front of each child's opening grown by
/// the child's inset amount, as the automatic cutaway closes a part); closed when no child is
/// cut.
CWINSET_EXPORT PartCut NarrowestCut(
  const InsetProblem& problem, const CutawayState& state, int part);

/// Violations of the inset constraints (none when all hold), in model units: for every edge
/// Q -> P with P cut, the points of Q in front of P's cut grown by P's inset amount must lie
/// inside Q's cut, so that P's cut sits inside Q's opening shifted inwards by P's inset amount
/// (read downwards) and Q's opening clears P's cut by that much (read upwards). Amount: the
/// worst shortfall. tolerance: model-unit slack ignored.
struct CWINSET_EXPORT InsetViolation
{
  int Occluder = -1, Occluded = -1;
  double Amount = 0.0;
};
CWINSET_EXPORT std::vector<InsetViolation> CheckInsetConstraints(
  const InsetProblem& problem, const CutawayState& state, double tolerance = 1e-9);

/// Rays that hit a target and, before it, a part that is not removed and whose cut does not
/// contain that hit: the target is occluded there. Empty when the targets are clear.
CWINSET_EXPORT std::vector<int> OccludedTargetRays(
  const InsetProblem& problem, const CutawayState& state, const std::vector<int>& targets);

/// The tightest range of part enclosing points (with margins in parameter units); Open =
/// false when points is empty.
CWINSET_EXPORT PartCut EnclosingCut(const PartMapping& mapping,
  const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& margin);

} // namespace cw

#endif
