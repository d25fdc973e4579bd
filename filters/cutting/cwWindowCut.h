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
// fields over that plane, as a window in a shell usually is. ShellWindowProjection is that
// plane and the region -> closed volume step, shared with the four-sided window
// (cwFourSidedWindow.h). VTK-free.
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
class SurfaceWindow; // cwSurfaceWindow.h

/// A shell seen along the normal of a bounding curve's best-fit plane: plane points lifted onto
/// the shell (first hit from the side the normal points to, which is the side the shell faces
/// along the curve), and a window boundary in that plane turned into the closed cutting volume
/// around the region R it encloses on the shell (R triangulated, lifted, offset to both sides
/// by the offset, sewn). Both window kinds build their volume here.
class CWCUTTING_EXPORT ShellWindowProjection
{
public:
  /// curve: the closed bounding curve on (or near) the shell, >= 3 points; invalid when the
  /// shell is empty or the curve encloses no area in its plane. direction: nonzero to see the
  /// shell along it (toward the viewer, e.g. for a curve found from a view) instead of along
  /// the normal of the curve's best-fit plane; the volume's sheets are then offset along it
  /// too (a prism along the view, walls seen edge-on, through a solid part when the offset
  /// exceeds its depth), not along the surface normals.
  ShellWindowProjection(const TriangleMesh& shell, const std::vector<Eigen::Vector3d>& curve,
    const Eigen::Vector3d& direction = Eigen::Vector3d::Zero());
  ~ShellWindowProjection();

  bool IsValid() const;
  /// The plane's normal (toward the side the shell faces) and in-plane axes, its origin (the
  /// curve's centroid).
  const Eigen::Vector3d& Normal() const;
  const Eigen::Vector3d& Center() const;
  /// The shell's mean edge length (the default offset).
  double MeanEdgeLength() const;
  /// Plane coordinates of a model point.
  Eigen::Vector2d Project(const Eigen::Vector3d& point) const;
  /// The shell point seen at plane coordinates q (the closest shell point when no ray hits).
  Eigen::Vector3d Lift(const Eigen::Vector2d& q) const;
  /// The closest point of the shell.
  Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& point) const;
  /// The cutting volume around the region enclosed by polygon (either orientation) in the
  /// plane; offset <= 0 takes the mean edge length. Invalid for a polygon of no area.
  CuttingVolume Volume(std::vector<Eigen::Vector2d> polygon, double offset) const;

private:
  struct Internal;
  std::unique_ptr<Internal> Impl;
};

/// Signed area of a closed polygon (positive counter-clockwise).
CWCUTTING_EXPORT double SignedArea(const std::vector<Eigen::Vector2d>& polygon);

struct CWCUTTING_EXPORT FreeformWindowParameters
{
  /// How the bounding curve is eroded and R triangulated: Surface, along the surface (the
  /// paper's; geodesic offsets, R on the shell's own triangles, sheets along the surface
  /// normals; cwSurfaceWindow.h), Planar, in the curve's best-fit plane lifted by rays (a
  /// height field over that plane only; a Direction makes the volume a prism along it), or
  /// Auto, per window: Planar where the surface window's sheets fold over (SurfaceSheetFold
  /// above FoldLimit: the offset exceeds the part's curvature radius under the window, as an
  /// offset through a solid part's depth does), or where the window is seen along a Direction
  /// and the part under it is no deeper than the offset along it (ThroughFraction at least
  /// ThroughLimit: a thin shell, which the prism along the view cuts through with walls along
  /// the view, opening what the curve outlines); Planar too where the curve makes no surface
  /// window (it does not separate the surface); else Surface (windows round a limb, a solid's
  /// skin at an even depth round its side).
  enum ErosionMode
  {
    Surface,
    Planar,
    Auto
  };
  /// Default Auto. The windows of solid parts cut through their depth (the knee sample's
  /// infrapatellar fat body, offset 30) are prisms along the view, which sheets along the
  /// surface normals cannot be: they fold over (filters/cutting/README.md, issue 24).
  ErosionMode Erosion = Auto;
  /// Auto: the largest share of the surface window's area whose sheets may fold over before
  /// the planar erosion is taken instead. Default 0.02; range [0, 1].
  double FoldLimit = 0.02;
  /// Auto with a Direction: the share of the window's area under which the part is no deeper
  /// than the offset along it from which the planar prism is taken. Default 0.9; range [0, 1]
  /// (above 1: never).
  double ThroughLimit = 0.9;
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
  /// The direction the window is lifted along, toward the side it is seen from (a view's
  /// direction toward the camera, for a curve found from that view); zero (default) takes the
  /// normal of the curve's best-fit plane. Model units, any length.
  Eigen::Vector3d Direction = Eigen::Vector3d::Zero();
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
  /// Area enclosed by the boundary in the curve's plane at u (0 when closed); surface mode:
  /// R's area projected along its mean normal.
  double PlanarArea(double u) const;
  /// R's area on the surface at u (planar mode: PlanarArea).
  double Area(double u) const;
  /// The surface erosion (Erosion == Surface, or Auto that chose it), else null.
  const SurfaceWindow* Surface() const;
  /// The erosion this window uses (Surface or Planar; Auto resolved).
  FreeformWindowParameters::ErosionMode Mode() const;
  /// Auto and Surface: the share of the surface window's area (u = 0) whose sheets fold over
  /// at the offset (cwSurfaceWindow.h SurfaceSheetFold); -1 when no surface window was made.
  double SurfaceFold() const;
  /// Auto with a Direction: the share of the surface window's area where the part is no
  /// deeper than the offset along it (ThroughFraction); -1 when not measured.
  double Through() const;
  /// The cutting volume at u (invalid when the window is closed or R misses the shell).
  CuttingVolume Volume(double u) const;

private:
  struct Internal;
  std::unique_ptr<Internal> Impl;
};

} // namespace cw

#endif
