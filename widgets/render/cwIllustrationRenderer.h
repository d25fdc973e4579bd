// Illustrative renders of a Model (Li et al. 2007, sections 4.4, 5.4 and the end of 7.2): the
// scene (target emphasis, cut surfaces drawn flat in their own colour), the image-space pass
// (vtkCwIllustrationPass: edge shadows, edge shading, depth cueing), ID renders of the parts
// and labels with leader lines. The plain style is cw::RenderModel, untouched.
#ifndef cwIllustrationRenderer_h
#define cwIllustrationRenderer_h

#include "cwIllustrationMath.h"
#include "cwIllustrationStyle.h"
#include "cwLegibility.h"
#include "cwModelRenderer.h"
#include "cwrender_export.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

class vtkCwIllustrationPass;
class vtkProp;
class vtkRenderWindow;
class vtkRenderer;
class vtkWindow;

namespace cw
{

/// Name of the cell-data array that marks cut faces (caps) of a part: 1 = cut surface.
CWRENDER_EXPORT const char* CutSurfaceArrayName();

/// Adds one actor per part, and a second one for the part's cut faces when its polydata carry
/// "cut_surface" (tagged vtkCwIllustrationPass::CUT_SURFACE()). Non-targets are desaturated
/// and lightened when style.Emphasis is on and names targets; cut faces take
/// Emphasis.CutSurfaceColor, and are drawn flat (fully lit) when EdgeShading is on, so that
/// the pass shades them only near their creases. Throws std::invalid_argument for an unknown
/// target name.
/// Actors AddIllustrationActors made, kept between its calls by their part's mesh (its arrays
/// and their modification times), so a caller that rebuilds its scene often (the studio, at
/// every frame of a cut drag) splits and shades again only the meshes that changed; colours and
/// lighting are set again at every call.
class CWRENDER_EXPORT IllustrationActorCache
{
public:
  /// Drops (and releases the graphics resources in window of) the actors no call used since
  /// the last Sweep.
  void Sweep(vtkWindow* window);
  /// Whether prop is one of the cached actors.
  bool Holds(vtkProp* prop) const;
  size_t Size() const { return this->Entries.size(); }

  struct Entry
  {
    vtkSmartPointer<vtkPolyData> Mesh; ///< keeps the arrays (and so the key) alive
    vtkSmartPointer<vtkActor> Outer, Cut;
    bool Used = false;
  };
  using Key = std::tuple<void*, void*, void*, void*, vtkMTimeType>;
  std::map<Key, Entry> Entries;
};

/// The colour each part is drawn in under an emphasis style: the context de-emphasised
/// (desaturated, towards the paper tone), each target its own colour or a highlight colour
/// (cw::ChooseTargetColors), as EmphasisStyle says. Throws std::invalid_argument for an
/// unknown target name.
CWRENDER_EXPORT std::vector<std::array<double, 3>> EmphasisColors(
  vtkPartitionedDataSetCollection* model, const EmphasisStyle& emphasis);

CWRENDER_EXPORT void AddIllustrationActors(vtkRenderer* renderer,
  vtkPartitionedDataSetCollection* model, const IllustrationStyle& style,
  IllustrationActorCache* cache = nullptr);

/// cw::FeatureScale of the model's surfaces (cut faces left out: they are the cut's, not the
/// segmentation's), from at most about 100 000 of its cells (every k-th, so the same answer
/// every time): the length below which vtkCwIllustrationPass ignores discontinuities within a
/// part (IllustrationStyle::FeatureScale). Model units; 0 for a model without polygons. About
/// 50 ms on a 2-million-triangle atlas (a loaded machine); the last model's answer is kept (keyed
/// by the model and its MTime: call Modified() on the model after changing its meshes in place).
CWRENDER_EXPORT double ModelFeatureScale(vtkPartitionedDataSetCollection* model);

/// Makes the renderer draw through a vtkCwIllustrationPass over the standard render steps
/// (camera, lights, opaque, translucent, volumes, overlay). Returns the pass. With a model, the
/// pass's feature scale is ModelFeatureScale(model) (measure it once per model and call
/// vtkCwIllustrationPass::SetFeatureScale where the scene changes often); without, 0.
CWRENDER_EXPORT vtkSmartPointer<vtkCwIllustrationPass> InstallIllustrationPass(
  vtkRenderer* renderer, const IllustrationStyle& style,
  vtkPartitionedDataSetCollection* model = nullptr);

/// Applies the camera of options (or the model's default camera), then azimuth and elevation.
CWRENDER_EXPORT CameraParameters ApplyRenderCamera(
  vtkRenderer* renderer, vtkPartitionedDataSetCollection* model, const RenderOptions& options);

/// The ID render: each part drawn in a flat colour encoding its index, read back as a
/// per-pixel part index image (-1 = background). parts: the indices to draw, empty = all;
/// the others are left out (they do not occlude). Same camera and size rules as RenderModel.
/// EnsureDisplay() must have succeeded.
CWRENDER_EXPORT PartIdImage RenderPartIds(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, const std::vector<int>& parts = {});

/// RenderPartIds that keeps its offscreen window and actors between calls (made again only
/// for another model, a modified one or other parts): no GL context or shader set-up per call,
/// for labels laid out again at every camera move. EnsureDisplay() must have succeeded.
///
/// Given a host window, it renders there instead of in a window of its own: its renderer joins
/// the host's and is the only one drawn during an ID render (the others' Draw flags are put
/// back after it). For a picture that needs an ID render of its own camera: one GL context
/// and X window less per picture (issue 18: ~0.1 s of an expose's output). The host must
/// outlive this object's renders; its Finalize releases this renderer's GL resources too.
class CWRENDER_EXPORT PartIdRenderer
{
public:
  PartIdRenderer();
  explicit PartIdRenderer(vtkRenderWindow* host);
  ~PartIdRenderer();
  PartIdRenderer(const PartIdRenderer&) = delete;
  PartIdRenderer& operator=(const PartIdRenderer&) = delete;
  PartIdImage Render(vtkPartitionedDataSetCollection* model, const RenderOptions& options,
    const std::vector<int>& parts = {});

private:
  struct Internals;
  std::unique_ptr<Internals> Impl;
};

/// What AddLabels did.
struct CWRENDER_EXPORT LabelReport
{
  std::vector<int> Parts;         ///< part index per label asked for
  std::vector<std::string> Texts; ///< readable names
  std::vector<LabelAnchor> Anchors;
  std::vector<LabelPlacement> Placements; ///< Placed = false: hidden part or no room
};

/// Lays out labels for the parts named in style.Parts (empty = every part with visible pixels
/// in ids) and adds them to the renderer as overlay props: a vtkTextActor per label, leader
/// lines and anchor dots through a vtkPolyDataMapper2D. The renderer must belong to a render
/// window (for the text's size). Throws std::invalid_argument for an unknown name.
CWRENDER_EXPORT LabelReport AddLabels(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model,
  const PartIdImage& ids, const LabelStyle& style);

/// The targets' outline (style.Emphasis.Outline) over a live view, as RenderIllustration
/// draws it on a picture: the same pixels (OutlineCoverage of the ID render `ids`) in the same
/// ink (a dark tone of each target's drawn colour), as an RGBA texture on a 2D quad the size of
/// `ids`, added to the renderer as an overlay. Null (nothing added) when the emphasis draws no
/// outline or no target is visible. Made again for each camera, as labels are. pixels, when
/// given, receives the number of pixels the ring covers (DrawOutline's count).
CWRENDER_EXPORT vtkSmartPointer<vtkProp> AddOutlineOverlay(vtkRenderer* renderer,
  vtkPartitionedDataSetCollection* model, const PartIdImage& ids, const EmphasisStyle& emphasis,
  long* pixels = nullptr);

/// What RenderIllustration did beyond the picture (issue 18).
struct CWRENDER_EXPORT IllustrationReport
{
  LabelReport Labels;
  /// Per target (style.Emphasis.Targets, in order): what a viewer sees of it in the final
  /// picture, measured against the ID render of the same camera (before any callout is drawn).
  std::vector<TargetLegibility> Targets;
  double FramingZoom = 1.0; ///< the framing's zoom (1 = the camera as given)
  long OutlinePixels = 0;
  std::vector<CalloutPlacement> Callouts; ///< the callouts drawn
  std::vector<int> CalloutTargets;        ///< the target of each callout
};

/// Renders the model offscreen in a style: style.Illustrative = false with labels off is
/// exactly RenderModel. Labels (style.Labels.Enabled) are laid out on an ID render from the
/// same camera; with Labels.FitView the camera zooms out first when the label columns would
/// not fit beside the silhouette (usedCamera is then the zoomed camera). EnsureDisplay() must
/// have succeeded.
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> RenderIllustration(
  vtkPartitionedDataSetCollection* model, const RenderOptions& options,
  const IllustrationStyle& style, CameraParameters* usedCamera = nullptr,
  LabelReport* labels = nullptr);

/// The same, with everything it did in report. In order: with style.Framing.Mode Targets
/// (and targets), the camera re-centred and zoomed on the targets and the cut region around
/// them (cw::FrameTargets; label columns kept free when that leaves half the picture); labels
/// (the emphasized ones first, never over a target); the outline around the targets
/// (Emphasis.Outline); the targets measured (contrast, extent); a magnified callout for each
/// target smaller than Callouts.MaximumExtent.
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> RenderIllustration(
  vtkPartitionedDataSetCollection* model, const RenderOptions& options,
  const IllustrationStyle& style, IllustrationReport& report,
  CameraParameters* usedCamera = nullptr);

} // namespace cw

#endif
