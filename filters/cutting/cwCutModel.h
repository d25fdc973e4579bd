// Cuts applied to a whole model (Li et al. 2007, section 5.1): each cut names a part and a
// range in its rig mapping; the part's cutting volume (cw::PartCuttingVolume: box for box
// parts and framed shells, the window for shells with a window mapping, transverse or wedge
// for long and short tubes, fitted to the part) is made and subtracted with caps (exactly,
// else on the interactive path: cwCappedCut.h). Used by `cutaway cut` and, later, the studio's
// controller; the rendering stays in widgets/render.
#ifndef cwCutModel_h
#define cwCutModel_h

#include "cwCuttingVolume.h"
#include "cwPartCuttingVolume.h" // cw::CutModelError, the volumes
#include "cwRig.h"
#include "cwcutting_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace cw
{

/// One requested cut (a `--cut PART:RANGE`): a part and a range. Ranges keep their defaults
/// (0, 1) on the axes not given. Not the inset solver's cw::PartCut (one name per type in a
/// program: the two were an ODR violation).
struct CWCUTTING_EXPORT CutRequest
{
  std::string Part;
  ParameterRange Range;
  /// The range gave v and w too (a tube's wedge instead of a transverse cut).
  bool HasVW = false;
  /// A cutting volume made elsewhere (a window cut, cwWindowCut.h / cwFourSidedWindow.h):
  /// used as is (bevelled like the others), Range ignored, no rig mapping needed.
  std::shared_ptr<const CuttingVolume> Volume;
};

struct CWCUTTING_EXPORT CutModelOptions
{
  /// The interactive path (convex clipping) instead of the exact one (CGAL corefinement).
  bool Interactive = false;
  /// Bevel (section 7.1): faces of each cutting volume rotated toward the viewer by this
  /// angle. Degrees; default 0; range [0, 60]. Needs ViewDirection.
  double BevelDegrees = 0.0;
  /// Unit vector from the model toward the camera (for the bevel).
  Eigen::Vector3d ViewDirection = Eigen::Vector3d::UnitZ();
  /// Seconds an exact cut of one part may take before the part is cut on the interactive
  /// path instead (with a warning). Default 30; 0 for no limit.
  double ExactTimeLimit = 30.0;
  BoxCutParameters Box;
  TubeCutParameters Tube;
  /// Told before each cut ("cutting PART", the part's display name) and as its vtkCwCutFilter
  /// reports, with the fraction of the cuts done in [0, 1] (1 at the end), on the calling
  /// thread (the CLI's progress line). Empty (default): nothing is told.
  std::function<void(const std::string& step, double fraction)> Progress;
};

struct CWCUTTING_EXPORT CutModelResult
{
  /// The model with the cut parts replaced by their cut surfaces (cells "cut_surface", and
  /// vtkCwCutFilter's cell "Normals" as a plain array, not the active normals: VTK 9.1's
  /// composite mapper leaves such a block out among parts with point normals); the other parts
  /// shared with the input.
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  std::vector<std::string> CutParts; ///< parts that were cut, model order
  std::vector<std::string> Removed;  ///< parts with nothing left, model order
  /// Exact cuts that could not be made (self-intersecting part, time limit) and were made
  /// on the interactive path instead, and bevels that could not be built as asked, one line
  /// each.
  std::vector<std::string> Warnings;
};

/// The volume request of cut on a part with mapping rigPart (cw::PartCuttingVolume's input): the
/// range, a tube's wedge when the cut gives v and w, the options' box, tube and bevel, a given
/// window volume. What CutModel cuts with, and cw::Document::CutVolume shows.
CWCUTTING_EXPORT PartVolumeRequest CutVolumeRequest(
  const RigPart& rigPart, const CutRequest& cut, const CutModelOptions& options);

/// Applies the cuts (several on one part apply in turn). Throws CutModelError for a part the
/// model or the rig lacks, a range with no volume, or a cut that fails on both paths (naming
/// the part).
CWCUTTING_EXPORT CutModelResult CutModel(vtkPartitionedDataSetCollection* model, const Rig& rig,
  const std::vector<CutRequest>& cuts, const CutModelOptions& options = {});

} // namespace cw

#endif
