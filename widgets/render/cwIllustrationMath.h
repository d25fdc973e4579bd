// The VTK-free arithmetic of illustrative rendering (Li et al. 2007, section 5.4): the edge
// shadow falloff, label anchors on an ID render, and the two-column label
// layout of Ali et al. 2005 (labels left and right of the illustration, stacked so that leader
// lines do not cross, pulled towards the silhouette). Unit-tested without a display; the GLSL
// in vtkCwIllustrationPass implements the same falloff.
//
// Image coordinates here are pixels with x to the right and y up, row 0 at the bottom, as VTK
// display coordinates are.
#ifndef cwIllustrationMath_h
#define cwIllustrationMath_h

#include "cwIllustrationStyle.h"
#include "cwillustration_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// The edge-shadow darkening gamma of section 5.4 for a far-side pixel at image distance dImg
/// (pixels) from the near-side discontinuity pixel, with depth discrepancy dDepth (model
/// units): alpha = clamp(dDepth / depthRange, 0, 1), s = (1 - alpha) sMax + alpha sMin,
/// t = (1 - alpha) tMax + alpha tMin, gamma = s ((imageRadius - clamp(dImg)) / imageRadius)^t.
/// The pixel's colour is multiplied by (1 - gamma): gamma = s at the edge, 0 at imageRadius.
/// (The paper writes s = (1 - alpha) s_max - alpha s_min, a sign slip: s must stay in
/// [s_min, s_max], which its text says.)
CWILLUSTRATION_EXPORT double EdgeShadowGamma(double dImg, double dDepth, double imageRadius,
  double depthRange, double sMin, double sMax, double tMin, double tMax);
/// The same with the parameters of a style; depthRange = style.DepthFraction * modelSize.
CWILLUSTRATION_EXPORT double EdgeShadowGamma(
  double dImg, double dDepth, const EdgeShadowStyle& style, double modelSize);

/// The feature scale of a surface (issue 18, clean lines on scanned data), model units, from
/// its edges (edge vectors b - a, in any order and sign): per axis the 95th percentile of the
/// edges' |component| along it, and the largest of the three. A marching-cubes surface of a
/// label map with voxel spacing (sx, sy, sz) has every edge inside one voxel, its components
/// up to the spacing, so the scale is about max(s): the stair-step height of the coarsest axis
/// (the slice spacing of a slice-wise segmentation); smoothing or decimating the surface keeps
/// its triangles about that size. The percentile keeps a few long edges (a cap, a seam) from
/// deciding. Only such uniformly triangulated surfaces have stair steps to hide: when the
/// edge lengths' 95th percentile exceeds MaxEdgeSpread x their median (a CAD tessellation:
/// long slivers across flat faces beside fine strips on fillets), the scale is 0 and every
/// discontinuity keeps its line. A decimated surface's triangles outgrow its voxels, and so
/// would the scale: with modelSize > 0 (the model's mean bounding-box dimension) it is at most
/// MaxScaleFraction x modelSize, so that a same-part discontinuity of a few percent of the
/// model always draws. 0 for no edges; non-finite components are skipped.
constexpr double MaxEdgeSpread = 4.0;
constexpr double MaxScaleFraction = 0.01;
CWILLUSTRATION_EXPORT double FeatureScale(
  const std::vector<std::array<float, 3>>& edges, double modelSize = 0.0);

/// A per-pixel part index image: Ids[y * Width + x], -1 for background, row 0 at the bottom.
struct CWILLUSTRATION_EXPORT PartIdImage
{
  int Width = 0;
  int Height = 0;
  std::vector<int> Ids;
  int At(int x, int y) const { return Ids[static_cast<size_t>(y) * Width + x]; }
  /// Visible pixels of each part index in [0, numberOfParts).
  std::vector<long> CountPixels(int numberOfParts) const;
};

/// Where a label's leader line starts: the visible pixel of the part farthest from the part's
/// visible outline (chamfer distance), so the anchor sits well inside what can be seen.
struct CWILLUSTRATION_EXPORT LabelAnchor
{
  int Part = -1;
  double X = 0, Y = 0;    ///< pixel centre
  double Depth = 0;       ///< chamfer distance to the outline, pixels
  long VisiblePixels = 0; ///< 0: the part is hidden and has no anchor
};

/// One anchor per requested part index, in the order asked (VisiblePixels = 0 if hidden).
CWILLUSTRATION_EXPORT std::vector<LabelAnchor> ChooseLabelAnchors(
  const PartIdImage& ids, const std::vector<int>& parts);

/// Per image row, the leftmost and rightmost covered pixel (-1 where the row is empty).
struct CWILLUSTRATION_EXPORT SilhouetteProfile
{
  std::vector<int> MinX, MaxX;
  bool Empty() const;
};
CWILLUSTRATION_EXPORT SilhouetteProfile ComputeSilhouetteProfile(const PartIdImage& ids);

struct CWILLUSTRATION_EXPORT LabelRequest
{
  double AnchorX = 0, AnchorY = 0; ///< pixels
  double Width = 0, Height = 0;    ///< of the text box, pixels
  /// The column: -1 the layout's choice (by anchor x), 0 the left one, 1 the right one (a
  /// caller moves a label whose leader would cross what it must not).
  int Side = -1;
};

struct CWILLUSTRATION_EXPORT LabelLayoutParameters
{
  double ImageWidth = 800, ImageHeight = 600; ///< pixels
  double Margin = 6;                          ///< from the image border, pixels
  double Gap = 12;    ///< between the silhouette and a label's inner edge, pixels
  double Spacing = 2; ///< between stacked labels, pixels
};

struct CWILLUSTRATION_EXPORT LabelPlacement
{
  bool Placed = false; ///< false when the columns were full (requests are in priority order)
  bool Left = false;   ///< column
  double X = 0, Y = 0; ///< lower-left corner of the text box
  double Width = 0, Height = 0;
  double LeaderX = 0, LeaderY = 0; ///< where the leader meets the label (its inner edge)
};

/// Ali et al. 2005's flush layout, as Li et al. use it: requests split into a left and a
/// right column by anchor x (balanced when one column is full), each column stacked without
/// overlap as close as possible to the anchors' heights (isotonic least squares), each slot
/// pulled horizontally towards the silhouette (profile may be null: the anchors' extent is
/// used), then labels exchanged between slots while two leaders cross (each exchange shortens
/// the total leader length, so it ends, with no crossing left). Boxes never overlap.
CWILLUSTRATION_EXPORT std::vector<LabelPlacement> LayoutLabels(
  const std::vector<LabelRequest>& requests, const SilhouetteProfile* profile,
  const LabelLayoutParameters& parameters);

/// Where a placed label's leader ends when drawn from the anchor (ax, ay): the label's edge
/// nearest the anchor (its inner edge in a column; above or below it when the anchor is under
/// the label's width; the layout's leader point when the anchor is under the label).
CWILLUSTRATION_EXPORT std::array<double, 2> LeaderEnd(
  const LabelPlacement& placement, double ax, double ay);

/// Pixels of the given parts that the segment (ax, ay)-(bx, by) passes over (sampled once per
/// pixel of its length, the end points included).
CWILLUSTRATION_EXPORT int SegmentPixelsOnParts(const PartIdImage& ids,
  const std::vector<int>& parts, double ax, double ay, double bx, double by);

/// True when segments ab and cd cross at a point interior to both (touching ends or collinear
/// overlaps are not crossings).
CWILLUSTRATION_EXPORT bool SegmentsCross(
  double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy);

/// True when two placed label boxes overlap with positive area.
CWILLUSTRATION_EXPORT bool LabelsOverlap(const LabelPlacement& a, const LabelPlacement& b);

} // namespace cw

#endif
