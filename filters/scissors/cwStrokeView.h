// The view a scissors stroke was drawn in (Funkhouser et al. 2004, section 4.1): projection of
// mesh points to the stroke's pixels, a software depth buffer for "visible when drawn", and
// distances to the stroke's centreline.
//
// The projection is VTK's vtkCamera perspective (vertical view angle, aspect = width/height,
// window centre 0, no shear) written out, so the kernel needs no VTK and matches what the
// renderer showed. Pixels: origin top-left, y down, pixel (i, j) covers [i, i+1) x [j, j+1).
//
// Visibility is measured with a small z-buffer rasterizer instead of an OpenGL ID render: it
// is deterministic across drivers, needs no display (filters/ links no rendering module),
// and at the stroke's viewport size a 100k-triangle mesh rasterizes in a few milliseconds.
#ifndef cwStrokeView_h
#define cwStrokeView_h

#include "cwStroke.h"
#include "cwscissors_export.h"

#include <array>
#include <vector>

namespace cw
{

/// A world point seen from the stroke's camera.
struct ProjectedPoint
{
  double X = 0;       ///< pixels, origin left
  double Y = 0;       ///< pixels, origin top, y down
  double Depth = 0;   ///< distance along the viewing direction, world units (> 0 in front)
  bool Valid = false; ///< false for points at or behind the eye
};

/// The camera and viewport of one stroke, and its centreline in pixels.
class CWSCISSORS_EXPORT StrokeView
{
public:
  /// Throws std::invalid_argument for an empty viewport, no points, or a radius <= 0.
  explicit StrokeView(const Stroke& stroke);

  ProjectedPoint Project(const std::array<double, 3>& p) const;
  /// The view ray through pixel (x, y) (same pixel convention as Project, its inverse): the eye
  /// and the unit direction away from it. Window sketching (filters/cutting/cwWindowSketch.h)
  /// casts these onto a part.
  void Ray(
    double x, double y, std::array<double, 3>& origin, std::array<double, 3>& direction) const;
  /// Unit vector from p towards the eye (the paper's V for c_dot).
  std::array<double, 3> ToEye(const std::array<double, 3>& p) const;
  /// Distance in pixels from (x, y) to the centreline polyline.
  double DistanceToCentreline(double x, double y) const;
  /// +1 / -1: which side of the centreline (x, y) lies on, measured against the nearest
  /// segment's line (so the ends extend straight). 0 on the line.
  int SideOfCentreline(double x, double y) const;

  const Stroke& GetStroke() const { return this->S; }
  /// Pixel bounds of the centreline grown by the radius: xmin, xmax, ymin, ymax.
  const std::array<double, 4>& GetCorridorBounds() const { return this->Bounds; }

private:
  Stroke S;
  std::array<double, 3> Eye{}, Right{}, Up{}, Back{};
  double TanHalf = 0, Aspect = 1, NearDepth = 0;
  std::array<double, 4> Bounds{};
};

/// A software z-buffer of triangles at the stroke's viewport (nearest depth per pixel centre,
/// perspective-correct).
class CWSCISSORS_EXPORT DepthBuffer
{
public:
  DepthBuffer(int width, int height);
  /// Rasterizes every triangle whose three corners are Valid; both windings, or with
  /// cullBackFaces only those facing the eye (exact for closed, outward-oriented meshes,
  /// whose back faces are always hidden, and half the work).
  void Rasterize(const std::vector<ProjectedPoint>& points,
    const std::vector<std::array<int, 3>>& triangles, bool cullBackFaces = false);
  /// Nearest depth at pixel (i, j); +inf where nothing was drawn or outside the viewport.
  double At(int i, int j) const;
  /// True when p is in the viewport and no surface lies more than tolerance (world units) in
  /// front of it: p is no farther than the farthest surface drawn in the 3x3 pixels around it
  /// (lenient, since a vertex sits on pixel borders). Empty pixels do not count, so a point
  /// just behind a silhouette is hidden.
  bool Visible(const ProjectedPoint& p, double tolerance) const;
  /// As above for mesh vertex `vertex` of `triangles` (the list given to Rasterize), and also
  /// true when one of the 3x3 pixels shows one of its own triangles: a vertex on its own
  /// silhouette, where the surface beside it lies well in front of it.
  bool Visible(const ProjectedPoint& p, double tolerance, int vertex,
    const std::vector<std::array<int, 3>>& triangles) const;

private:
  int W, H;
  std::vector<float> InverseDepth; // 0 = empty; larger = nearer
  std::vector<int> Item;           // the nearest triangle per pixel; -1 = empty
};

} // namespace cw

#endif
