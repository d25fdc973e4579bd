// The part-in-whole retrieval experiment of Funkhouser et al. 2004, section 8.2 (Figure 13):
// every whole model queries the others once per labelled part it holds, with that part's
// faces weighted (w = 10, section 7.2) and unweighted (the whole-object descriptor); a model
// is relevant when it holds a part of the query part's class; precision-recall is averaged
// over the queries. The descriptor and distance are section 5's SSD (exact grids, the 8 axial
// flips), so a query model's one unweighted grid serves all its selections (WeightSsdGrid).
//
// The paper had 116 chairs of one collection, each a whole with its labelled parts
// (ModelWholes: one whole per model; parts of a model without groups are its connected
// components, ConnectedComponents). The wholes can also be sub-assemblies of a few big
// multi-part models (RegionWholes: each model, its halves, quarters and eighths; or
// ClassSubsetWholes), with their parts labelled by shape kind in a data file
// (ReadPartInWholeSpec).
#ifndef cwPartInWhole_h
#define cwPartInWhole_h

#include "cwRetrievalEvaluation.h"
#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cw
{

/// A multi-part model: each part a surface and a class (-1: unlabelled; its surface is in
/// every whole holding it, but it is never a query and makes no model relevant).
struct CWSHAPESEARCH_EXPORT PartInWholeSource
{
  std::string Name;
  std::vector<std::string> PartNames;
  std::vector<SurfaceMesh> Parts; ///< Selected is ignored
  std::vector<int> PartClasses;
  /// Names of the low and high side of each axis, for RegionWholes' names ("x-", "x+" when
  /// empty).
  std::array<std::array<std::string, 2>, 3> AxisNames;
};

/// A whole model of the experiment: some parts of one source.
struct CWSHAPESEARCH_EXPORT PartInWholeModel
{
  std::string Name;
  std::size_t Source = 0;
  std::vector<std::size_t> Parts; ///< indices into the source's parts, ascending
};

/// The paper's wholes (section 8.2): every source is one whole model holding all its parts
/// (named as the source).
CWSHAPESEARCH_EXPORT std::vector<PartInWholeModel> ModelWholes(
  const std::vector<PartInWholeSource>& sources);

/// Connected components of a surface after merging points of identical coordinates (two
/// triangles sharing a merged point are connected). Deterministic order, a function of the
/// triangle order alone: component 0 holds triangle 0, component k + 1 the first triangle in
/// no earlier component. Each component has its own points, in the order its triangles first
/// use them; Selected is carried per triangle when the input has it. Triangles with an index
/// past Points throw std::invalid_argument.
CWSHAPESEARCH_EXPORT std::vector<SurfaceMesh> ConnectedComponents(const SurfaceMesh& mesh);

/// The source itself, its halves along each axis, its quarters in each pair of axes and its
/// eighths (27 regions), about the middle of the source's bounding box; a part belongs to the
/// region holding its area-weighted centroid. Regions with fewer than minParts parts, and
/// regions with the same parts as an earlier one, are dropped. Axes are the source's own
/// coordinate axes (a knee atlas in RAS: lateral/medial, anterior/posterior, up/down).
CWSHAPESEARCH_EXPORT std::vector<PartInWholeModel> RegionWholes(
  const PartInWholeSource& source, std::size_t sourceIndex, std::size_t minParts = 2);

/// Wholes at the paper's premise that a kind of part sits at the same place in every whole
/// (section 7.4): count copies of the whole source, each keeping every labelled class or
/// dropping all its parts with probability 1/2 (a fixed hash of seed, copy and class), its
/// unlabelled parts always kept. Copies with fewer than minParts parts or keeping every
/// class, and repeats, are dropped. Named "SOURCE #k -CLASS -CLASS ..." (the dropped ones).
CWSHAPESEARCH_EXPORT std::vector<PartInWholeModel> ClassSubsetWholes(
  const PartInWholeSource& source, std::size_t sourceIndex,
  const std::vector<std::string>& classNames, std::size_t count = 24, std::uint64_t seed = 1,
  std::size_t minParts = 2);

struct CWSHAPESEARCH_EXPORT PartInWholeOptions
{
  /// Grid, normalization and the query weight (Weight, default 10 as section 7.2).
  SsdParameters Ssd;
  /// Threads for the descriptors and the distances. Default 1; >= 1.
  int Threads = 1;
};

struct CWSHAPESEARCH_EXPORT PartInWholeQuery
{
  std::size_t Whole = 0;    ///< the query model
  std::size_t Part = 0;     ///< the selected part (index into the source's parts)
  int Class = -1;           ///< its class
  std::size_t Relevant = 0; ///< other wholes holding a part of the class
};

struct CWSHAPESEARCH_EXPORT PartInWholeResult
{
  /// Every (whole, labelled part) pair, also those with no relevant model (they are left out
  /// of the curves).
  std::vector<PartInWholeQuery> Queries;
  /// Queries x wholes SSD distances (a query's own whole: 0 unweighted; left out of ranking).
  std::vector<double> Weighted, Unweighted;
  PrecisionRecallCurve WeightedCurve, UnweightedCurve;
  /// Per whole: seconds to normalize, rasterize and distance-transform it (its descriptor).
  std::vector<double> DescriptorSeconds;
  /// Per whole: boundary voxels of the unweighted grid.
  std::vector<std::size_t> BoundaryVoxels;
  /// Per query: voxels of the selected part (weighted w; the rest of the whole's boundary 1).
  std::vector<std::size_t> SelectedVoxels;
};

/// Runs the experiment. Throws std::invalid_argument when the wholes name a source or part
/// that does not exist, a whole is empty, or a whole has no area (naming the whole).
CWSHAPESEARCH_EXPORT PartInWholeResult EvaluatePartInWhole(
  const std::vector<PartInWholeSource>& sources, const std::vector<PartInWholeModel>& wholes,
  const PartInWholeOptions& options = {});

/// The experiment's data file (JSON, see filters/shape_search/README.md): the classes with a
/// line of justification each, and per source its model file and its parts' classes.
struct CWSHAPESEARCH_EXPORT PartInWholeSpec
{
  std::vector<std::string> Classes;
  std::vector<std::string> Justifications;
  std::vector<PartInWholeSource> Sources;
  /// Per source: the mesh parts of the model file that no entry labels (kept unlabelled).
  std::vector<std::vector<std::string>> Unlabelled;
};

/// Reads the data file and the models it names (relative model paths are relative to the
/// data file's folder), grouping the models' mesh parts into labelled parts; a source with
/// "split": "components" is cut into its connected components (ConnectedComponents of all
/// its meshes in order) and its entries name them by index ("components": [0, "2-5"]).
/// Throws std::runtime_error naming the file, the source and the problem: unreadable JSON, a
/// missing model, an unknown class, a name or pattern matching no part, a component index out
/// of range, a part labelled twice, a source name listed twice.
CWSHAPESEARCH_EXPORT PartInWholeSpec ReadPartInWholeSpec(const std::string& path);

} // namespace cw

#endif
