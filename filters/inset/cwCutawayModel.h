// The cut model of a solved cutaway (Li et al. 2007, end of section 7.2): every open cut
// applied exactly (cw::CutPartCapped: corefinement, else the interactive cut; capped, cells
// "cut_surface" = 1), then the model partitioned
// into connected components of touching parts, and the small components that the cuts
// separated from the rest (bounding-box volume below a fraction of the whole model's, 10% by
// default) removed. Components that were already apart in the uncut model are left alone.
#ifndef cwCutawayModel_h
#define cwCutawayModel_h

#include "cwInsetSolver.h"
#include "cwResourceLimits.h"
#include "cwinset_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace cw
{

struct CWINSET_EXPORT CutawayModelParameters
{
  /// Parts closer than this fraction of the model's bounding diagonal touch. Default 0.005;
  /// range [0, 0.1].
  double TouchFraction = 0.005;
  /// A component cut loose is removed below this fraction of the model's bounding-box
  /// volume. Default 0.1 (the paper's); range [0, 1].
  double LooseVolumeFraction = 0.1;
  /// Cut on the interactive path (cw::CutPartInteractive: convex-cell clipping with capped
  /// openings, the picture of the exact path up to tessellation) instead of the exact one
  /// (CGAL corefinement). Default false (exports want the exact cut); the evaluation of
  /// atlas-sized models uses it because exact cuts of 100k-triangle parts take minutes.
  bool Interactive = false;
  /// Polled by the exact cuts, mid-cut (cw::CutParameters::Cancel): when set, ApplyCutaway
  /// throws cw::Cancelled. Null (default): cw::GlobalCancel().
  const CancelFlag* Cancel = nullptr;
};

/// Touching parts of a model (pairs i < j), from part meshes (nullptr = absent). cancel:
/// polled per pair whose boxes overlap (throws cw::Cancelled); null: cw::GlobalCancel().
CWINSET_EXPORT std::vector<std::pair<int, int>> TouchingParts(
  const std::vector<vtkPolyData*>& parts, double tolerance,
  const std::vector<std::pair<int, int>>* onlyPairsWith = nullptr,
  const CancelFlag* cancel = nullptr);

struct CWINSET_EXPORT CutawayModel
{
  /// The model with every cut applied; removed parts have empty meshes.
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  std::vector<char> Cut;      ///< per part: an open cut was applied
  std::vector<char> Removed;  ///< per part: cut away whole, removed by its cut, or cut loose
  std::vector<char> CutLoose; ///< per part: in a small component the cuts separated
  /// Parts whose exact cut failed, with why ("NAME: why; ..."). A part corefinement refuses
  /// (self-intersecting) is cut on the interactive path instead, capped (cwCappedCut.h, as
  /// `cutaway cut` does); a part with no cutting volume, or that neither path can cut, is
  /// removed.
  std::vector<std::string> Errors;
  double CutSeconds = 0.0;
  double ComponentSeconds = 0.0;
};

/// Applies state to model. protectedParts (targets) are never removed; they are still marked
/// CutLoose when their component is. uncutTouching: the uncut model's touching pairs, when the
/// caller has them (computed when null).
CWINSET_EXPORT CutawayModel ApplyCutaway(vtkPartitionedDataSetCollection* model,
  const std::vector<PartMapping>& mappings, const CutawayState& state,
  const std::vector<int>& protectedParts, const CutawayModelParameters& parameters = {},
  const std::vector<std::pair<int, int>>* uncutTouching = nullptr);

} // namespace cw

#endif
