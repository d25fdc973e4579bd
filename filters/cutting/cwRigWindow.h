// Window mappings of the rig (io/cwRig.h, a shell's "window"; Li et al. 2007, section 5.1,
// "Window cutting volumes"): the window built on the part's surface, and the cutting volume of
// a normalized parameter range, so that `cutaway cut --cut PART:RANGE`, pipeline `cut` steps
// and the studio cut window parts as they cut boxes and tubes.
//
// The range's meaning:
//   freeform window   the window eroded by u = U0 + (1 - U1): [0, 1] opens the whole window,
//                     [u, 1] the window eroded by u, [0, 1 - u] the same, an empty range
//                     closes it (the erosion is how much of [0, 1] the range leaves out);
//   four-sided window the rectangle [U0, U1] x [V0, V1] of its geodesic grid.
// W is ignored. Building a four-sided window computes its geodesic grid (seconds on a large
// part); CachedRigWindow keeps recent windows keyed by the surface's contents and the mapping,
// so a drag or a rerun of a pipeline reuses them.
#ifndef cwRigWindow_h
#define cwRigWindow_h

#include "cwCuttingVolume.h"
#include "cwRig.h"
#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

class vtkPolyData;

namespace cw
{

class FourSidedWindow;
class FreeformWindow;

class CWCUTTING_EXPORT RigWindowCut
{
public:
  /// part: a shell with a window mapping (HasWindow); shell: the part's surface.
  RigWindowCut(const RigPart& part, const TriangleMesh& shell);
  ~RigWindowCut();

  bool IsValid() const;
  /// Why the window could not be made (names the part), empty when valid.
  const std::string& Error() const;
  bool IsFourSided() const;
  /// The freeform erosion of a range, U0 + (1 - U1) clamped to [0, 1] (1: closed).
  static double Erosion(const ParameterRange& range);
  /// The window's boundary on the shell for a range (empty when it is closed).
  std::vector<Eigen::Vector3d> Boundary(const ParameterRange& range) const;
  /// The cutting volume for a range (invalid when the window is closed or misses the shell).
  CuttingVolume Volume(const ParameterRange& range) const;

  const FreeformWindow* Freeform() const;
  const FourSidedWindow* FourSided() const;

private:
  std::unique_ptr<FreeformWindow> FreeformImpl;
  std::unique_ptr<FourSidedWindow> FourSidedImpl;
  std::string ErrorText;
};

/// The window of part's mapping on mesh (its triangles), from a cache of the last few windows
/// made (keyed by the mesh's points and triangles and the mapping's window; thread safe). Never
/// null; check IsValid.
CWCUTTING_EXPORT std::shared_ptr<const RigWindowCut> CachedRigWindow(
  const RigPart& part, vtkPolyData* mesh);

} // namespace cw

#endif
