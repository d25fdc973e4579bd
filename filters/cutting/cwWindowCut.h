// Freeform window cuts on shells (Li et al. 2007, section 5.1, "Window cutting volumes"): a
// closed bounding curve on the shell is eroded toward its centroid by u (moved inward along
// the curve normal, then smoothed so it does not self-intersect), precomputed at uniformly
// spaced u and interpolated between; the region R inside the eroded curve is triangulated,
// duplicated, offset to both sides of the surface by the offset (default: the shell's mean
// edge length) and sewn into a closed cutting volume. u = 0 opens the whole window, u -> 1
// closes it.
//
// The erosion and the triangulation of R are done in the curve's best-fit plane (the shell
// seen along the plane's normal), and lifted back onto the shell by casting rays along that
// normal (first hit from the side the normal points to): windows on patches that are height
// fields over that plane, as a window in a shell usually is. The four-sided window (geodesic
// grids) and the automatic bounding curve from a view are not implemented. VTK-free.
#ifndef cwWindowCut_h
#define cwWindowCut_h

#include "cwCuttingVolume.h"
#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace cw
{

struct CWCUTTING_EXPORT FreeformWindowParameters
{
  /// Precomputed erosion levels, uniformly spaced in u. Default 16; range [2, 256].
  int Levels = 16;
  /// Points the bounding curve is resampled to (uniformly by arc length). Default 128;
  /// range [8, 4096].
  int CurvePoints = 128;
  /// Laplacian smoothing passes after each erosion step. Default 2; range [0, 20].
  int SmoothingIterations = 2;
  /// Half thickness of the window volume on each side of the shell (model units); 0 (default)
  /// takes the shell's mean edge length. Must exceed half the shell's thickness to cut through.
  double Offset = 0.0;
};

class CWCUTTING_EXPORT FreeformWindow
{
public:
  /// curve: the closed bounding curve on (or near) the shell, in order, >= 3 points.
  FreeformWindow(const TriangleMesh& shell, const std::vector<Eigen::Vector3d>& curve,
    const FreeformWindowParameters& parameters = {});
  ~FreeformWindow();

  bool IsValid() const;
  /// The window's boundary on the shell at u in [0, 1] (empty when closed).
  std::vector<Eigen::Vector3d> Boundary(double u) const;
  /// Area enclosed by the boundary in the curve's plane at u (0 when closed).
  double PlanarArea(double u) const;
  /// The cutting volume at u (invalid when the window is closed or R misses the shell).
  CuttingVolume Volume(double u) const;

private:
  struct Internal;
  std::unique_ptr<Internal> Impl;
};

} // namespace cw

#endif
