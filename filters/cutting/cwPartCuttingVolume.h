// The cutting volume of a part's rig mapping for a parameter range (Li et al. 2007, section
// 5.1): the one place every front end builds it (`cutaway cut` through cw::CutModel, pipeline
// cut steps and the studio through cw::CutStepVolume, Expose and the inset solver through
// cw::PartMapping::Volume; vtkCwCuttingVolumeSource is its VTK source). The volume's kind (box,
// window, transverse, wedge, the solver's "mapping") is picked here from the part's mapping,
// a tube's volume is fitted to the part's points (FitTubeCut), and a bevel is applied, so the
// same rig and range give the same volume in every front end.
#ifndef cwPartCuttingVolume_h
#define cwPartCuttingVolume_h

#include "cwCuttingVolume.h"
#include "cwRig.h"
#include "cwRigWindow.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

class vtkPolyData;

namespace cw
{

/// A part's cut could not be made: no such part, no rig entry, no mapping for the cut. Part
/// names the part (callers put it in their message: cw::InputError).
struct CWCUTTING_EXPORT CutModelError : std::runtime_error
{
  CutModelError(std::string part, const std::string& problem)
    : std::runtime_error(problem)
    , Part(std::move(part))
  {
  }
  std::string Part;
};

/// Which cutting volume a range opens (the pipeline's "volume" parameter).
enum class CuttingVolumeKind
{
  Auto,       ///< the window for shells with a window mapping, box for boxes and framed
              ///< shells, transverse for tubes
  Window,     ///< the shell's window (freeform: eroded by U0 + 1 - U1; four-sided: the (U, V)
              ///< rectangle), cwRigWindow.h
  Mapping,    ///< the inset solver's volumes (cwPartMapping.h): boxes, wedges about a tube's
              ///< axis turned by the phase (a full v turn: round, W0 = 0); windows as Window
  Box,        ///< the box frame's (u, v, w) box
  Transverse, ///< a tube's transverse cut over [U0, U1]
  Wedge       ///< a tube's (u, v, w) wedge, turned by the phase
};

/// "auto", "window", "mapping", "box", "transverse", "wedge".
CWCUTTING_EXPORT const char* CuttingVolumeKindName(CuttingVolumeKind kind);
/// Inverse of CuttingVolumeKindName; false when text names no kind.
CWCUTTING_EXPORT bool ParseCuttingVolumeKind(const std::string& text, CuttingVolumeKind& kind);

struct CWCUTTING_EXPORT PartVolumeRequest
{
  ParameterRange Range; ///< normalized (u, v, w) range; each lower bound <= its upper one
  CuttingVolumeKind Kind = CuttingVolumeKind::Auto;
  /// Tubes, Wedge and Mapping: v of the range's v = 0, in turns. Default 0; range [0, 1).
  double Phase = 0.0;
  BoxCutParameters Box;
  /// Sections, scales and end margin of tube volumes (Radius 0: the axis' largest radius;
  /// a short tube's is its cylinder's). The fit below only ever widens them.
  TubeCutParameters Tube;
  /// Tube volumes widened to reach every point of the part's surface (FitTubeCut: end margin
  /// and outer radius / rectangle half side from the part's extent), as Expose does. Needs the
  /// surface. Default true.
  bool FitToPart = true;
  /// Bevel (section 7.1): faces rotated toward ViewDirection by this angle. Degrees; default
  /// 0 (none); range [0, 60].
  double BevelDegrees = 0.0;
  /// Unit vector from the model toward the camera (for the bevel).
  Eigen::Vector3d ViewDirection = Eigen::Vector3d::UnitZ();
  /// The part's window when the caller already has it (cw::PartMapping); null: made from the
  /// surface with CachedRigWindow.
  std::shared_ptr<const RigWindowCut> Window;
  /// A cutting volume made elsewhere (a window sketched for `cutaway cut --window`): used as
  /// is (bevelled like the others); Kind, Range and the mapping are then not used.
  std::shared_ptr<const CuttingVolume> Given;
};

/// How far a tube's cutting volume must reach for every one of points to lie inside it: the
/// end extension (fraction of the axis' arc length) and the outer radius (multiple of radius,
/// the tube's largest), each 5% beyond the farthest point and never below the given minima
/// (cw::PartMapping::FitVolumeToPoints; a part poorly fitted as a tube has points past the
/// axis' ends or outside 1.5 radii, which the default volume misses). Clamped to [0, 1] and
/// [1, 100]. The minima unchanged for an axis of fewer than 2 points or no length.
struct CWCUTTING_EXPORT TubeCutFit
{
  double EndMargin = 0.05;
  double OuterRadiusScale = 1.5;
};
CWCUTTING_EXPORT TubeCutFit FitTubeCut(const RigTubeAxis& axis, double radius,
  const std::vector<Eigen::Vector3d>& points, const TubeCutFit& minimum = {});

/// The points of a surface (for FitTubeCut).
CWCUTTING_EXPORT std::vector<Eigen::Vector3d> SurfacePoints(vtkPolyData* surface);

/// The tube axis a part's tube cuts follow (a short tube's cylinder as a two-point axis).
CWCUTTING_EXPORT RigTubeAxis PartTubeAxis(const RigPart& part);

/// The closed cutting volume of part's mapping for request. surface: the part's surface
/// (needed by windows, unless request.Window is set, and by the tube fit; may be null
/// otherwise). closed (optional): set when the range is empty on an axis (or erodes a freeform
/// window shut), and the result is then invalid with no error; null: such a range is an
/// error. warnings (optional): a bevel that could not be built as asked adds a line naming
/// the part (null: that is an error). Throws CutModelError (Part: the part's name) for a
/// reversed range, a kind the mapping cannot make or a range with no volume.
CWCUTTING_EXPORT CuttingVolume PartCuttingVolume(const RigPart& part,
  const PartVolumeRequest& request, vtkPolyData* surface = nullptr, bool* closed = nullptr,
  std::vector<std::string>* warnings = nullptr);

} // namespace cw

#endif
