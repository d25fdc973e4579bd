// Visibility layers, the occlusion graph and view selection (Li et al. 2007, sections 5.2.1
// and 5.2.2), plus candidate views for rigs that saved none (beyond the paper).
//
// The kernel needs pictures but draws none: it takes the measurement as an interface
// (VisibilityMeasurement: "draw these parts from this view, give me the part index per
// pixel"), which widgets/render implements with one flat ID render per call and unit tests
// implement with an exact fake. VTK-free.
#ifndef cwOcclusionGraph_h
#define cwOcclusionGraph_h

#include "cwCamera.h"
#include "cwocclusion_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{
class CancelFlag; // cwResourceLimits.h

/// Part index per pixel (-1 = background), row-major from the bottom-left (VTK's order).
struct CWOCCLUSION_EXPORT PartIndexImage
{
  int Width = 0;
  int Height = 0;
  std::vector<int> Ids;
  /// Pixels showing each part index in [0, numberOfParts).
  std::vector<long> CountPixels(int numberOfParts) const;
};

/// What the occlusion graph measures, from one fixed view of a model with NumberOfParts()
/// parts.
class CWOCCLUSION_EXPORT VisibilityMeasurement
{
public:
  virtual ~VisibilityMeasurement() = default;
  virtual int NumberOfParts() const = 0;
  /// The parts listed drawn alone (the others leave no trace and occlude nothing).
  virtual PartIndexImage Render(const std::vector<int>& parts) = 0;
  /// Pixels of each part when drawn alone (its "maximum unoccluded screen space"). The default
  /// draws one part per Render call; implementations may batch parts that cannot overlap.
  virtual std::vector<long> AlonePixelCounts();
};

struct CWOCCLUSION_EXPORT OcclusionGraphParameters
{
  /// A part joins the current visibility layer when its visibility ratio (visible pixels over
  /// its pixels drawn alone) exceeds this. Dimensionless; default 0.9 (the paper's); range
  /// (0, 1].
  double VisibilityThreshold = 0.9;
  /// An occluder of P covers more than this fraction of P's visible pixels. Dimensionless;
  /// default 0.2 (the paper's); range [0, 1).
  double OccluderFraction = 0.2;
  /// Polled before each layer's render and every few parts of the edge pass; when set,
  /// ComputeOcclusionGraph throws cw::Cancelled("occlusion graph cancelled"). Null (default):
  /// cw::GlobalCancel() (the CLI's Ctrl-C).
  const CancelFlag* Cancel = nullptr;
};

/// Directed edge: Occluder lies in a shallower layer and directly occludes Occluded.
struct CWOCCLUSION_EXPORT OcclusionEdge
{
  int Occluder = -1;
  int Occluded = -1;
  long Pixels = 0; ///< pixels of Occluded's visible area the occluder covers directly
};

/// The occlusion graph of one view (section 5.2.1). Layer 0 is nearest the viewer. Parts that
/// cover no pixel from this view belong to no layer (Layer = -1) and have no edges.
struct CWOCCLUSION_EXPORT OcclusionGraph
{
  std::vector<std::vector<int>> Layers; ///< part indices per layer, ascending
  std::vector<int> Layer;               ///< per part, its layer or -1
  std::vector<long> AlonePixels;        ///< per part, pixels drawn alone
  std::vector<long> VisiblePixels;      ///< per part, visible pixels in its layer's render
  std::vector<double> VisibilityRatio;  ///< per part, VisiblePixels / AlonePixels (0 if none)
  std::vector<OcclusionEdge> Edges;
  int Renders = 0; ///< measurement calls made (Render, and the alone counts)

  int NumberOfParts() const { return static_cast<int>(this->Layer.size()); }
  /// Direct occluders of part (edge sources), ascending.
  std::vector<int> Parents(int part) const;
  /// Parts part directly occludes, ascending.
  std::vector<int> Children(int part) const;
  /// Every part above part (the upward traversal of section 5.2.2), ascending, part excluded.
  std::vector<int> Ancestors(int part) const;
  /// Every part below part, ascending, part excluded.
  std::vector<int> Descendants(int part) const;
  /// Parts deepest first (reverse topological order: every child before its parents); parts in
  /// no layer last.
  std::vector<int> DeepestFirst() const;
};

/// Visibility layers by repeated rendering, then occluder edges. An occluder of P at a pixel
/// is the part shown there by the render of the nearest shallower layer whose parts cover
/// that pixel in front of P (stepping from P's layer towards the viewer); it becomes an edge
/// when it covers more than OccluderFraction of P's visible pixels. Edges flow from
/// shallower to deeper layers, so the graph is a DAG.
CWOCCLUSION_EXPORT OcclusionGraph ComputeOcclusionGraph(
  VisibilityMeasurement& measurement, const OcclusionGraphParameters& parameters = {});

/// Section 5.2.2 for one view: o_v the mean number of parts above the targets, a_v the
/// targets' pixels drawn together alone, E_v = 2 o_v + (A_max - a_v) / A_max.
struct CWOCCLUSION_EXPORT ViewEnergy
{
  double MeanOccluders = 0.0; ///< o_v
  long TargetPixels = 0;      ///< a_v
  long WindowPixels = 0;      ///< A_max
  double Energy = 0.0;        ///< E_v
};

/// a_v of section 5.2.2: the pixels the targets cover drawn together alone (the area of the
/// union of their screen footprints, not the sum of their alone areas, which counts pixels
/// where targets overlap twice). Targets outside [0, NumberOfParts()) are ignored; none: 0.
CWOCCLUSION_EXPORT long TargetPixels(
  VisibilityMeasurement& measurement, const std::vector<int>& targets);

/// targetPixels: a_v (from measurement.Render(targets)); windowPixels: A_max (> 0).
CWOCCLUSION_EXPORT ViewEnergy ComputeViewEnergy(const OcclusionGraph& graph,
  const std::vector<int>& targets, long targetPixels, long windowPixels);

/// Index of the lowest energy (first one on ties); -1 for none.
CWOCCLUSION_EXPORT int SelectView(const std::vector<ViewEnergy>& energies);

/// Candidate views for a model without saved views (beyond the paper): the six canonical
/// views along +-X, +-Y, +-Z (anterior, posterior, left, right, superior, inferior for RAS
/// anatomy) and sampled more views on a Fibonacci sphere, all looking at the centre of the
/// bounds from a distance that frames the bounding sphere with the view angle. Names say which
/// ("anterior", ..., "sphere-07").
struct CWOCCLUSION_EXPORT CandidateView
{
  std::string Name;
  CameraParameters Camera;
};
CWOCCLUSION_EXPORT std::vector<CandidateView> CandidateViews(
  const std::array<double, 6>& bounds, int sphereSamples = 8, double viewAngle = 30.0);

/// A target-free score of a view for keeping the best candidates: the mean over parts of the
/// number of parts above each (o_v with every part as a target) plus the uncovered share of
/// the window by the whole model, i.e. E_v with every part a target. Lower is better.
CWOCCLUSION_EXPORT double GenericViewScore(
  const OcclusionGraph& graph, long modelPixels, long windowPixels);

} // namespace cw

#endif
