// Local refinement of an alignment by ICP (Besl and McKay 1992) in its point-to-plane form
// (Chen and Medioni 1992), symmetric and trimmed: the last step of the optimal alignment of
// Funkhouser et al. 2004, section 6.1, after the global SO(3) search has put the surfaces
// within the basin of the true rotation. It takes the voxel result (a few tenths of a degree
// at 64^3) to the accuracy of the surfaces themselves. VTK-free (CGAL's k-d tree).
#ifndef cwSurfaceIcp_h
#define cwSurfaceIcp_h

#include "cwalignment_export.h"

#include "cwSsdDescriptor.h"

#include <array>

namespace cw
{
class CancelFlag; // cwResourceLimits.h

struct CWALIGNMENT_EXPORT IcpParameters
{
  /// Area-uniform samples drawn on each surface (fixed seed). Default 4000; >= 100.
  int Samples = 4000;
  /// Iterations at most. Default 40.
  int Iterations = 40;
  /// Pairs farther apart than this many times the median pair distance are dropped (parts
  /// of one surface missing from the other). Default 2.5.
  double Trim = 2.5;
  /// false (default): scale stays fixed (Horn's mean-variance scale), rotation and translation
  /// move. true: a general affine map moves (the point-to-plane residual is then exactly
  /// linear: 12 unknowns, damped), its stretch kept within MaxAnisotropy; for a source that is
  /// a stretched version of the target (members of one class differ so), whose best rigid
  /// fit is turned to make up for the stretch.
  bool Affine = false;
  /// Affine only: each principal stretch of the map stays within [s / x, s x] of their
  /// geometric mean s. Default 1.6; >= 1.
  double MaxAnisotropy = 1.6;
  /// Polled per iteration; when set, RefineByIcp throws cw::Cancelled("align cancelled").
  /// Null (default): cw::GlobalCancel() (the CLI's Ctrl-C).
  const CancelFlag* Cancel = nullptr;
};

/// Refines the row-major 4 x 4 source-to-target similarity m (its scale and handedness kept;
/// with Affine, a general affine map of m's handedness). Returns the refined matrix; m
/// unchanged when a surface has no area.
CWALIGNMENT_EXPORT std::array<double, 16> RefineByIcp(const SurfaceMesh& source,
  const SurfaceMesh& target, const std::array<double, 16>& m, const IcpParameters& parameters = {});

} // namespace cw

#endif
