// A part's mapping seen from the inset solver (Li et al. 2007, sections 5.1 and 5.3): model
// points to normalized (u, v, w) parameters, the inset amount in parameter units, and the
// cutting volume of a cut. Boxes and shells (their principal frame) cut with object-aligned
// boxes; long and short tubes with wedges along their axis, v being periodic: a cut stores a
// phase (the angle where its v range starts) so that a range across v = 0 is one wedge.
// Shells with a freeform window mapping (io/cwRig.h "window", cwRigWindow.h) cut with their
// window: u is the window's radial parameter, 0 at the point the erosion closes on and 1 on
// the bounding curve (1 + distance beyond it, outside: never in a cut), so the cut [0, U1] is
// the window eroded by 1 - U1 (cwRigWindow.h's U0 + 1 - U1); v and w are constant (1/2). The
// solver keeps U0 = 0 for windows (EnclosingCut), so its ranges are windows. Shells with a
// four-sided window (cwFourSidedWindow.h) cut with the window's own (u, v): a point seen in the
// window's plane gets the (u, v) of the grid cell it falls in (the grid inverted, bilinearly in
// each of its 32 x 32 cells), outside the window (u, v) past [0, 1] by its distance to the
// window's edge (never in a cut); w is the height above the shell across the volume's
// thickness (1/2 on the shell). A cut is the rectangle [U0, U1] x [V0, V1], box-like, through
// the whole depth (W = [0, 1]). VTK-free.
#ifndef cwPartMapping_h
#define cwPartMapping_h

#include "cwCuttingVolume.h"
#include "cwRig.h"
#include "cwRigWindow.h"
#include "cwinset_export.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace cw
{

/// The cut of one part: closed (no cut), or a range in its parameter space.
struct CWINSET_EXPORT PartCut
{
  bool Open = false;    ///< false: the part is whole
  ParameterRange Range; ///< when Open, in [0, 1]^3
  double Phase = 0.0;   ///< tubes: v of the range's v = 0, in turns [0, 1)
  bool Removed = false; ///< the part is dropped whole (cut loose, or it cannot be cut)
};

/// Linear interpolation of two cuts for animation (section 7.2); t in [0, 1], clamped; t = 0
/// and 1 give the two cuts. A closed cut is the empty range at the other's centre, so opening
/// grows from the middle. A tube's angular range (v, from its phase) wraps around: between
/// two phases the wedge turns the short way round, each end moving continuously (the result
/// is then phase = the start of the range, V = [0, width]).
CWINSET_EXPORT PartCut InterpolateCut(const PartCut& from, const PartCut& to, double t);

class CWINSET_EXPORT PartMapping
{
public:
  PartMapping() = default;
  explicit PartMapping(const RigPart& part);
  /// A shell's window mapping on its surface (CachedRigWindow(part, mesh)): a freeform or a
  /// four-sided window cuts as described above; an invalid window falls back to
  /// PartMapping(part) (the shell's frame, when it has one).
  PartMapping(const RigPart& part, std::shared_ptr<const RigWindowCut> window);

  /// False for a shell without a frame or a degenerate mapping: the part cannot be cut.
  bool IsCuttable() const { return this->Cuttable; }
  bool IsTube() const { return this->Tube; }
  /// A freeform window: u radial (0 at its centre, 1 on the bounding curve), cuts [0, U1].
  bool IsWindow() const { return this->Window != nullptr; }
  /// A four-sided window: (u, v) the window's, box-like, w through the shell's thickness.
  bool IsFourSidedWindow() const { return this->Grid != nullptr; }
  /// Normalized parameters of a model point; u, w clamped to [0, 1], v in [0, 1) measured
  /// from phase.
  Eigen::Vector3d ToParameters(const Eigen::Vector3d& p, double phase = 0.0) const;
  /// Lengths in model units of the three parameter axes (box: extents; tube: arc length, a
  /// full turn at the largest radius, the largest radius).
  const Eigen::Vector3d& AxisLengths() const { return this->Lengths; }
  /// The inset amount of section 5.3 in parameter units per axis: fraction of the largest
  /// dimension of the maximum extents, divided by each axis' length.
  Eigen::Vector3d InsetAmount(double fraction = 0.05) const;
  /// The inset amount in model units: fraction of the largest dimension of the maximum
  /// extents.
  double InsetDistance(double fraction = 0.05) const;
  /// model-unit distance d in parameter units per axis.
  Eigen::Vector3d ToParameterDistance(double d) const;
  /// Whether a model point lies in the cut (its parameters inside the range).
  bool Contains(const PartCut& cut, const Eigen::Vector3d& p) const;
  /// The model-space cutting volume of an open cut (section 5.1), made by cw::PartCuttingVolume
  /// (kind "mapping", this mapping's window, the fit below); invalid when closed or when the
  /// range has no volume.
  CuttingVolume Volume(const PartCut& cut) const;
  /// Beyond the paper: widens a tube's cutting volumes so that they reach every one of the
  /// part's points. A part poorly fitted as a tube has points past the axis' ends or outside
  /// 1.5 largest radii; ToParameters clamps them onto the range's ends (u = 0 or 1, w = 1), so
  /// the solver counts them as cut, but the default volume (TubeCutParameters: EndMargin 0.05,
  /// OuterRadiusScale 1.5) misses them, and they went on covering the targets. Each is raised
  /// to what the farthest point needs, with a 5% margin. No effect on boxes.
  void FitVolumeToPoints(const std::vector<Eigen::Vector3d>& points);
  /// The volume's end extension (fraction of the axis length) and outer radius (multiple of
  /// the largest radius) for tubes.
  double GetEndMargin() const { return this->EndMargin; }
  double GetOuterRadiusScale() const { return this->OuterRadiusScale; }

private:
  bool Cuttable = false;
  bool Tube = false;
  /// The window's boundaries at uniformly spaced erosions (level k: erosion k / (levels - 1),
  /// the last ones empty once closed), in its plane; the plane's origin, axes.
  std::shared_ptr<const RigWindowCut> Window;
  std::vector<std::vector<Eigen::Vector2d>> Levels;
  Eigen::Vector3d PlaneOrigin = Eigen::Vector3d::Zero(), PlaneE1 = Eigen::Vector3d::UnitX(),
                  PlaneE2 = Eigen::Vector3d::UnitY();
  double WindowRadius = 1.0; ///< sqrt(area / pi) of the whole window in its plane
  double WindowParameter(const Eigen::Vector3d& p) const;
  /// A four-sided window's grid in its plane (cwPartMapping.cxx), and its (u, v, w).
  struct FourSidedGrid;
  std::shared_ptr<const FourSidedGrid> Grid;
  std::shared_ptr<const RigWindowCut> FourSided;
  Eigen::Vector3d FourSidedParameters(const Eigen::Vector3d& p) const;
  /// The part's mapping for cw::PartCuttingVolume (HasWindow only when a window was made).
  RigPart Part;
  RigBoxFrame Frame;
  RigTubeAxis Axis;
  std::vector<double> ArcLength; ///< cumulative, per axis point
  double Radius = 0.0;
  double EndMargin = 0.05, OuterRadiusScale = 1.5;
  Eigen::Vector3d Lengths = Eigen::Vector3d::Ones();
};

} // namespace cw

#endif
