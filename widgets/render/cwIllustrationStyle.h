// The parameters of the illustrative rendering conventions of Li et al. 2007, section 4.4
// (edge shadows, edge shading), section 5.4 (their implementation, real-time depth cueing,
// label layout) and the end of section 7.2 (targets emphasised by desaturating the rest).
// Plain structs, no VTK: the CLI, the studio and the tests fill them; vtkCwIllustrationPass and
// cw::AddIllustrationActors read them. Every effect has an on/off switch.
#ifndef cwIllustrationStyle_h
#define cwIllustrationStyle_h

#include "cwillustration_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// Edge shadows (5.4): the far side of a depth discontinuity is darkened by
/// gamma = s * (|D_img - d_img| / D_img)^t, s and t interpolated by the depth discrepancy.
struct CWILLUSTRATION_EXPORT EdgeShadowStyle
{
  bool Enabled = true;
  double ImageRadius = 10.0;    ///< D_img: pixels, (0, 16], default 10
  double DepthFraction = 0.005; ///< D_depth as a fraction of the model's mean bounding-box
                                ///< dimension, (0, 1], default 0.005 (0.5 %)
  double SMin = 0.6;            ///< darkening for large discrepancies, [0, 1], default 0.6
  double SMax = 0.9;            ///< darkening for small discrepancies, [SMin, 1], default 0.9
  double TMin = 1.0;            ///< falloff exponent for large discrepancies, > 0, default 1
  double TMax = 3.0;            ///< falloff exponent for small discrepancies, >= TMin, default 3
  /// Smallest depth jump that counts as a discontinuity, as a fraction of D_depth, [0, 1],
  /// default 0.2; keeps touching parts (cartilage on bone) free of shadows.
  double Threshold = 0.2;
};

/// Edge shading of cut surfaces (4.4, 5.4): a cut surface is drawn flat (fully lit) and shaded
/// diffusely, from the per-pixel normal buffer, only near its creases, fading with the image
/// distance from the crease. Needs parts whose polydata carry the cell array "cut_surface".
struct CWILLUSTRATION_EXPORT EdgeShadingStyle
{
  bool Enabled = true;
  double ImageRadius = 10.0; ///< width of the shaded band: pixels, (0, 16], default 10
  double Strength = 1.0;     ///< weight of the diffuse value at the crease, [0, 1], default 1
  double Ambient = 0.25;     ///< diffuse floor of a face turned away from the light, [0, 1]
  /// Light direction in view coordinates (x right, y up, z towards the viewer), normalised
  /// by the pass; default from the upper left, so faces facing the viewer still shade.
  std::array<double, 3> LightDirection{ { -0.5, 0.6, 0.62 } };
  double CreaseAngle = 30.0; ///< degrees between two cut faces that makes a crease, (0, 180)
};

/// Depth cueing (5.4): silhouette lines (depth buffer) and crease lines (normal buffer), and
/// dimming and desaturation proportional to the distance from the viewer.
struct CWILLUSTRATION_EXPORT DepthCueStyle
{
  bool Lines = true;
  double LineDarkness = 0.75; ///< 1 = black lines, [0, 1], default 0.75
  double CreaseAngle = 40.0;  ///< degrees between neighbouring normals for a crease line
  bool Fade = true;
  double Dimming = 0.45;     ///< fraction blended towards the background at the far end, [0, 1]
  double Desaturation = 0.6; ///< fraction of saturation removed at the far end, [0, 1]
};

/// Clean lines on scanned data (issue 18): the stair-step ridges that slice-wise segmentation
/// leaves on a marching-cubes surface are depth jumps and creases at the scale of the voxels,
/// not features. Within one part (one actor), a depth jump counts as a discontinuity (for lines
/// and edge shadows) only when it is larger than DepthFactor x the model's feature scale, and a
/// crease line is drawn only where the surface also bends by at least CreaseAngleFraction x
/// DepthCue.CreaseAngle over CreaseFactor x the feature scale on each side (in image space,
/// from the depth buffer). Silhouettes against the background and the boundaries between parts
/// keep the tests without scale. The feature scale is a length in model units measured on the
/// model's meshes (cw::FeatureScale, cw::ModelFeatureScale: about the voxel size of a
/// segmentation-derived surface, about the triangle size of any other); 0 (no model given to the
/// pass) = the tests without scale everywhere.
struct CWILLUSTRATION_EXPORT FeatureScaleStyle
{
  bool Enabled = true;
  double DepthFactor = 2.5;         ///< x feature scale, [0, 100], default 2.5
  double CreaseFactor = 3.0;        ///< x feature scale, [0, 100], default 3 (at most 12 pixels)
  double CreaseAngleFraction = 0.5; ///< of DepthCue.CreaseAngle, [0, 1], default 0.5
};

/// Target emphasis (7.2, Figures 15-16; issue 18): the context desaturated and lightened
/// towards a paper tone; each target in its own colour when that is saturated and clearly apart
/// from the context's, else in a highlight colour (cw::HighlightPalette, chosen per picture to
/// be far from the context's colours; cwLegibility.h); optionally an outline around the
/// targets. Cut surfaces in a darker tone of their own part, or one colour.
struct CWILLUSTRATION_EXPORT EmphasisStyle
{
  bool Enabled = true;
  std::vector<std::string> Targets; ///< part names; none = no part is desaturated
  double Desaturation = 0.85;       ///< of non-targets, [0, 1], default 0.85
  double Lighten = 0.45;            ///< non-targets blended towards Paper, [0, 1], default 0.45
  std::array<double, 3> Paper{ { 0.97, 0.95, 0.91 } }; ///< the paper tone, RGB in [0, 1]
  /// Highlight: Auto picks own colour or a palette colour per target; Own keeps the targets'
  /// colours as they are; Fixed draws every target in HighlightColor.
  enum class HighlightMode
  {
    Auto,
    Own,
    Fixed
  };
  HighlightMode Highlight = HighlightMode::Auto;
  std::array<double, 3> HighlightColor{ { 0.85, 0.20, 0.10 } }; ///< for Fixed
  /// An outline OutlineWidth pixels wide just outside the targets' visible pixels, in a dark
  /// tone of each target's colour (an illustrators' convention). Drawn on the final picture.
  bool Outline = false;
  double OutlineWidth = 2.0; ///< pixels, [0.5, 8]
  /// Targets are exempt from depth cueing's fade (they sit deep, where the fade is strongest).
  bool TargetsFade = false;
  bool ColorCutSurfaces = true;
  /// Cut surfaces: OwnTone draws them in their part's (drawn) colour darkened by
  /// CutSurfaceDarken; Fixed in CutSurfaceColor (Li's red of Fig. 15c-d: --cut-colour).
  enum class CutSurfaceMode
  {
    OwnTone,
    Fixed
  };
  CutSurfaceMode CutSurfaces = CutSurfaceMode::OwnTone;
  double CutSurfaceDarken = 0.22;                                ///< [0, 1], default 0.22
  std::array<double, 3> CutSurfaceColor{ { 0.93, 0.80, 0.72 } }; ///< RGB in [0, 1]
};

/// Framing (issue 18): the chosen view's camera re-centred and zoomed so that the targets span
/// at least MinimumTargetExtent of the picture's side with the cut region around them
/// (cw::FrameTargets), unless Mode is Model (the whole model, the camera as given).
struct CWILLUSTRATION_EXPORT FramingStyle
{
  enum class FramingMode
  {
    Targets,
    Model
  };
  FramingMode Mode = FramingMode::Model;
  double MinimumTargetExtent = 0.25; ///< (0, 1]
  double MaximumTargetExtent = 0.4;  ///< (0, 1]; the context keeps the rest
};

/// A magnified detail callout (a circular inset with a leader to the spot) for each target
/// whose extent in the final picture stays below MaximumExtent (framed on the targets: below
/// 0.8 of the framing's minimum, which the bounded zoom could not reach).
struct CWILLUSTRATION_EXPORT CalloutStyle
{
  bool Enabled = false;
  double MaximumExtent = 0.05;    ///< targets smaller than this get a callout, (0, 1)
  double RadiusFraction = 0.2;    ///< inset radius over the picture's smaller side, (0, 0.5)
  double InsetTargetExtent = 0.5; ///< the target's share of the inset's diameter, (0, 1]
};

/// Labels (5.4, after Ali et al. 2005): two columns left and right, leaders that never cross.
struct CWILLUSTRATION_EXPORT LabelStyle
{
  bool Enabled = false;
  std::vector<std::string> Parts; ///< names to label; empty = every visible part
  /// Names drawn first and emphasized (bold, EmphasizedFontSize): the targets.
  std::vector<std::string> Emphasized;
  int EmphasizedFontSize = 15; ///< points, [6, 72]
  /// With Parts empty: at most this many labels besides the emphasized ones (largest visible
  /// parts first), 0 = no limit.
  int MaximumContextLabels = 0;
  /// A paper-coloured box behind each label (opacity in [0, 1], 0 = none): labels stay legible
  /// over the model when the framing leaves no room beside it.
  double BackgroundOpacity = 0.0;
  int FontSize = 12;    ///< points, [6, 72]
  double Margin = 6.0;  ///< pixels from the image border
  double Gap = 12.0;    ///< pixels between a label and the silhouette
  double Spacing = 2.0; ///< pixels between stacked labels
  /// Zoom the camera out (at most to 0.4x) when the columns would not fit beside the
  /// silhouette; the saved camera is the zoomed one.
  bool FitView = true;
  std::array<double, 3> TextColor{ { 0.1, 0.1, 0.1 } };
  std::array<double, 3> LeaderColor{ { 0.15, 0.15, 0.15 } };
};

struct CWILLUSTRATION_EXPORT IllustrationStyle
{
  /// false: the plain renderer (cw::RenderModel), every effect below ignored.
  bool Illustrative = true;
  EdgeShadowStyle EdgeShadows;
  EdgeShadingStyle EdgeShading;
  DepthCueStyle DepthCue;
  EmphasisStyle Emphasis;
  FramingStyle Framing;
  CalloutStyle Callouts;
  LabelStyle Labels;
  FeatureScaleStyle FeatureScale;
  /// FXAA (vtkOpenGLFXAAFilter) on the final picture, before labels are drawn; off by default
  /// (the image baselines are aliased pictures). Deterministic: the same picture every time.
  bool Antialias = false;
};

/// The plain style: no pass, no effect.
CWILLUSTRATION_EXPORT IllustrationStyle PlainStyle();
/// Every effect on, with the paper's defaults (labels stay off: they need names to show).
CWILLUSTRATION_EXPORT IllustrationStyle IllustrativeStyle();
/// Illustrative, every effect off: the pass runs but must leave the picture as plain draws it.
CWILLUSTRATION_EXPORT IllustrationStyle NoEffectsStyle();

/// The emphasis modes by name, as the CLI's --emphasis and a pipeline view's "emphasis" spell
/// them: "auto" (own colour when it reads, else a highlight colour; an outline), "colour" (the
/// colour, no outline), "outline" (own colours and the outline), "none" (no emphasis). False
/// for any other name (emphasis unchanged).
CWILLUSTRATION_EXPORT bool SetEmphasisFromName(const std::string& name, EmphasisStyle& emphasis);

/// "plain" | "illustrative" -> the style; false for any other name.
CWILLUSTRATION_EXPORT bool StyleFromName(const std::string& name, IllustrationStyle& style);

} // namespace cw

#endif
