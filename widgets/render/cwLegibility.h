// What makes a cutaway legible at a glance (issue 18; Li et al. 2007, end of section 7.2 and
// Figures 15-16: "the system highlights the target structures by desaturating the other
// objects"), as VTK-free arithmetic: CIE L*a*b* colour differences, the choice of a target's
// emphasis colour against the context's colours, the measure of what a viewer sees (the
// target's contrast with the model around it and its size in the picture), the framing of the
// targets (zoom and re-centre) and the placement of a magnified detail callout.
//
// Images are row 0 at the bottom (VTK display order), pixels with x right and y up.
#ifndef cwLegibility_h
#define cwLegibility_h

#include "cwIllustrationMath.h"
#include "cwillustration_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

using Rgb = std::array<double, 3>; ///< sRGB, each in [0, 1]

/// CIE L*a*b* (D65 white), from sRGB with its transfer curve.
struct CWILLUSTRATION_EXPORT Lab
{
  double L = 0, A = 0, B = 0;
};
CWILLUSTRATION_EXPORT Lab RgbToLab(const Rgb& rgb);
/// CIE76: the Euclidean distance in L*a*b*.
CWILLUSTRATION_EXPORT double DeltaE76(const Lab& x, const Lab& y);
CWILLUSTRATION_EXPORT double DeltaE76(const Rgb& x, const Rgb& y);
/// C*ab, the chroma (0 for greys).
CWILLUSTRATION_EXPORT double Chroma(const Lab& c);

/// The highlight palette (documented in widgets/render/README.md): saturated, mid-light
/// colours that read on a light, desaturated context: vermilion, blue, green, magenta, orange,
/// teal, violet, crimson.
CWILLUSTRATION_EXPORT const std::vector<Rgb>& HighlightPalette();

/// A context colour de-emphasised: desaturated by `desaturation` in [0, 1] (towards its
/// luminance), then blended towards `paper` by `lighten` in [0, 1].
CWILLUSTRATION_EXPORT Rgb DeemphasiseColor(
  const Rgb& color, double desaturation, double lighten, const Rgb& paper);

/// A colour darkened: each channel times (1 - amount), amount in [0, 1].
CWILLUSTRATION_EXPORT Rgb DarkenColor(const Rgb& color, double amount);

/// "#rrggbb", "rrggbb", "r,g,b" (0-1 or 0-255) or a name of the palette and a few plain ones
/// (red, blue, green, magenta, orange, teal, violet, crimson, yellow, black, white, grey) ->
/// the colour; false when it cannot be read.
CWILLUSTRATION_EXPORT bool ParseColor(const std::string& text, Rgb& color);

struct CWILLUSTRATION_EXPORT EmphasisColorParameters
{
  /// A target keeps its own colour only when its chroma C*ab is at least this, (0, 150],
  /// default 35 (clearly coloured, not a tinted grey)...
  double MinimumChroma = 35.0;
  /// ...and its ΔE76 from every context colour (as drawn, de-emphasised) is at least this,
  /// default 45 (well above the 30 that issue 18 asks of the final picture, which shading
  /// and shadows lower).
  double MinimumContrast = 45.0;
};

/// The emphasis colour of each target: its own colour when it is saturated and far from the
/// context's colours; otherwise the palette colour whose smallest ΔE to the context colours
/// and to the targets' colours chosen before it is largest (so two targets differ too).
CWILLUSTRATION_EXPORT std::vector<Rgb> ChooseTargetColors(const std::vector<Rgb>& targets,
  const std::vector<Rgb>& context, const EmphasisColorParameters& parameters = {});

/// What a viewer sees of one target in a final picture.
struct CWILLUSTRATION_EXPORT TargetLegibility
{
  int Part = -1;
  long Pixels = 0;     ///< visible pixels of the target
  long RingPixels = 0; ///< model pixels (not a target) within the ring around it
  /// ΔE76 between the mean colour of the target's visible pixels and the mean colour of the
  /// model pixels in the ring (0 when either is empty).
  double Contrast = 0;
  /// The larger side of the target's screen bounding box over the picture's side (width
  /// over width, height over height, the larger of the two); 0 when hidden.
  double Extent = 0;
  double X0 = 0, Y0 = 0, X1 = 0, Y1 = 0; ///< the bounding box, pixels (X1, Y1 exclusive)
};

/// Measures each target in a picture against the ID render of the same camera (ids: part
/// index per pixel, -1 background): its visible pixels, those of every other part (not a
/// target) within `ringRadius` pixels (Euclidean) of them, and their colours in rgb
/// (Width * Height pixels of `components` bytes, the first three R, G, B; row 0 at the
/// bottom). Throws std::invalid_argument when the sizes disagree.
CWILLUSTRATION_EXPORT std::vector<TargetLegibility> MeasureTargetLegibility(
  const unsigned char* rgb, int components, const PartIdImage& ids, const std::vector<int>& targets,
  double ringRadius = 12.0);

/// A screen rectangle in pixels (X1, Y1 exclusive); empty when X1 <= X0 or Y1 <= Y0.
struct CWILLUSTRATION_EXPORT ScreenRect
{
  double X0 = 0, Y0 = 0, X1 = 0, Y1 = 0;
  bool Empty() const { return !(this->X1 > this->X0 && this->Y1 > this->Y0); }
  double Width() const { return this->Empty() ? 0.0 : this->X1 - this->X0; }
  double Height() const { return this->Empty() ? 0.0 : this->Y1 - this->Y0; }
  ScreenRect United(const ScreenRect& o) const;
};

/// The visible pixels of the given parts in ids, as a rectangle (empty when none shows).
CWILLUSTRATION_EXPORT ScreenRect PartsScreenRect(
  const PartIdImage& ids, const std::vector<int>& parts);

struct CWILLUSTRATION_EXPORT FramingParameters
{
  /// The targets' extent (larger side over the picture's side) the framing reaches at least,
  /// (0, 1], default 0.25 (issue 18 asks for a fifth; a little more keeps it after rounding).
  double MinimumTargetExtent = 0.25;
  /// The targets' extent the framing does not go beyond when zooming to the cut region,
  /// default 0.4: the context around them stays in the picture.
  double MaximumTargetExtent = 0.4;
  double Margin = 0.06; ///< kept free at each border, fraction of the side, [0, 0.4)
  double MaximumZoom = 16.0;
};

/// How to move the camera: pan so that picture point (CenterX, CenterY) comes to the centre,
/// then zoom by Zoom (>= 1; vtkCamera::Zoom) about it.
struct CWILLUSTRATION_EXPORT Framing
{
  double CenterX = 0, CenterY = 0;
  double Zoom = 1.0;
  bool Changed() const { return this->Zoom > 1.0 + 1e-9; }
};

/// Frames the targets with the region that was cut around them, in a width x height picture:
/// the targets and the cut region fitted with the margin when the targets then reach
/// MinimumTargetExtent (at most MaximumTargetExtent); otherwise zoomed until the targets reach
/// MinimumTargetExtent, centred on them as near the cut region's centre as keeps them in
/// frame. `available` (may be empty: the whole picture) is where the framed content goes
/// (leaving room for label columns). Never zooms out; no change when the targets are hidden or
/// already large enough and nothing would be gained.
CWILLUSTRATION_EXPORT Framing FrameTargets(const ScreenRect& targets, const ScreenRect& cutRegion,
  int width, int height, const ScreenRect& available = {},
  const FramingParameters& parameters = {});

/// A circular detail callout: the inset's centre and radius, and the spot it magnifies.
struct CWILLUSTRATION_EXPORT CalloutPlacement
{
  bool Placed = false;
  double CenterX = 0, CenterY = 0, Radius = 0; ///< the inset, pixels
  double SpotX = 0, SpotY = 0, SpotRadius = 0; ///< the circle drawn around the target
};

/// Places a callout of radius `radiusFraction` of the picture's smaller side in the corner
/// farthest from the spot whose disc covers the fewest model pixels (ids >= 0) and none of the
/// target's; not placed when no corner leaves the target's rectangle free.
CWILLUSTRATION_EXPORT CalloutPlacement PlaceCallout(const PartIdImage& ids,
  const ScreenRect& target, double radiusFraction = 0.2, double margin = 8.0);

/// Pastes a square inset image (side 2 * Radius, same layout as picture) into the picture as a
/// disc at the callout, with a ring around it, a ring around the spot and a leader line
/// between them, all in `ink`. picture and inset: 3 or 4 bytes a pixel, row 0 at the bottom.
CWILLUSTRATION_EXPORT void DrawCallout(unsigned char* picture, int width, int height,
  int components, const unsigned char* inset, int insetSide, int insetComponents,
  const CalloutPlacement& callout, const Rgb& ink, double lineWidth = 2.0);

/// Draws an outline `width` pixels wide around the visible pixels of the given parts, on the
/// pixels just outside them (ids other than those parts, background included), in `ink`
/// blended by coverage (anti-aliased by the distance). Returns the pixels drawn.
CWILLUSTRATION_EXPORT long DrawOutline(unsigned char* picture, int components,
  const PartIdImage& ids, const std::vector<int>& parts, const Rgb& ink, double width = 2.0);

/// DrawOutline's ink coverage per pixel (0..1, row-major as ids), without a picture: for an
/// overlay drawn over a live view (the studio's outline, RGBA with this as alpha). Empty when
/// none of the parts has a visible pixel.
CWILLUSTRATION_EXPORT std::vector<float> OutlineCoverage(
  const PartIdImage& ids, const std::vector<int>& parts, double width = 2.0);

} // namespace cw

#endif
