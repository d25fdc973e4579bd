// The filters a pipeline (io/cwPipeline.h) may put between a model and the view, each with the
// descriptions of its parameters (name, type, default, range, help). The studio's properties
// panel is generated from these descriptions and `cutaway pipeline run` validates against
// them, so both accept exactly the same files. No Qt here: app/studio and app/cutaway share it.
//
// A step runs on every part it names (all parts when it names none), one VTK filter instance
// per part, in the order of the file; disabled steps are skipped. Project filters that fit as
// surface-to-surface filters are here (the exact cut, vtkCwCutFilter, which needs the rig's
// mappings); common VTK ones (clean, decimate, smooth, normals, clip, triangulate) beside them.
#ifndef cwFilterRegistry_h
#define cwFilterRegistry_h

#include "cwCuttingVolume.h"
#include "cwModel.h"
#include "cwPipeline.h"
#include "cwRig.h"
#include "cwpipeline_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cw
{

struct CWPIPELINE_EXPORT ParameterDescription
{
  enum class Kind
  {
    Bool,
    Int,
    Double,
    Vector, ///< 3 numbers (a point or a direction, model coordinates)
    Choice  ///< one of Choices
  };
  std::string Name; ///< the JSON key ("iterations")
  Kind Type = Kind::Double;
  PipelineValue Default;
  double Min = 0.0; ///< Int and Double: valid range, inclusive
  double Max = 0.0;
  std::vector<std::string> Choices;
  std::string Help; ///< one sentence, with the unit
};

using ParameterValues = std::map<std::string, PipelineValue>;

struct CWPIPELINE_EXPORT FilterDescription
{
  std::string Type;     ///< the JSON "type" ("smooth")
  std::string Label;    ///< for menus ("Smooth (windowed sinc)")
  std::string VtkClass; ///< the filter it runs ("vtkWindowedSincPolyDataFilter")
  std::string Help;
  std::vector<ParameterDescription> Parameters;
  bool NeedsRig = false; ///< needs the pipeline's rig (the part's mapping)
  /// Runs the filter on one part's mesh (mapping: the part's rig entry, or null). Throws
  /// std::runtime_error with a sentence when the filter fails.
  std::function<vtkSmartPointer<vtkPolyData>(
    vtkPolyData* mesh, const ParameterValues& values, const RigPart* mapping)>
    Run;

  const ParameterDescription* FindParameter(const std::string& name) const;
};

/// Every filter, in menu order.
CWPIPELINE_EXPORT const std::vector<FilterDescription>& FilterRegistry();
/// The filter of this type, or null.
CWPIPELINE_EXPORT const FilterDescription* FindFilter(const std::string& type);

/// The step's parameters checked against the description and completed with defaults. Throws
/// InputError(source, "", "pipeline: <field>.parameters.<name>: problem") for an unknown
/// name, a wrong type or a value out of range; field is e.g. "steps[2]".
CWPIPELINE_EXPORT ParameterValues ResolveParameters(const FilterDescription& filter,
  const PipelineStep& step, const std::string& field, const std::string& source);

/// Checks every step (known type, parameters, a rig when one needs it) and, with a model,
/// that every part a step or the view names exists. Throws InputError naming the field.
CWPIPELINE_EXPORT void ValidatePipeline(const Pipeline& pipeline, const std::string& source,
  vtkPartitionedDataSetCollection* model = nullptr);

/// A new Model: the enabled steps applied in order to the parts they name (the others are
/// shared unchanged); names, colours and groups kept. rig: the mappings, needed by steps with
/// NeedsRig. Throws InputError naming the step and the part when a filter fails.
/// runner (optional): asked first for each part a step runs on; a non-null mesh replaces the
/// filter's run (the studio serves cut steps from a cache of its cuts this way).
using StepRunner = std::function<vtkSmartPointer<vtkPolyData>(const FilterDescription& filter,
  const ParameterValues& values, const std::string& part, vtkPolyData* mesh,
  const RigPart* mapping)>;
CWPIPELINE_EXPORT vtkSmartPointer<vtkPartitionedDataSetCollection> RunPipeline(
  vtkPartitionedDataSetCollection* model, const Pipeline& pipeline, const Rig* rig,
  const std::string& source, const StepRunner& runner = {});

/// The cutting volume of a "cut" step's parameters (volume, u0..w1, phase, bevel; missing ones
/// take their defaults) for a part's mapping: a thin adapter of cw::PartCuttingVolume
/// (filters/cutting/cwPartCuttingVolume.h, the path `cutaway cut` and Expose use), tube
/// volumes fitted to mesh's points. closed (optional) is set when the range is empty:
/// then the volume is invalid and the step leaves the part whole. mesh: the part's surface,
/// needed for a window (a shell's window mapping, built on it and cached:
/// filters/cutting/cwRigWindow.h). Throws std::runtime_error with a sentence for a reversed
/// range or a volume the mapping cannot make.
CWPIPELINE_EXPORT CuttingVolume CutStepVolume(const ParameterValues& values, const RigPart& mapping,
  bool* closed = nullptr, vtkPolyData* mesh = nullptr);

/// Writes a cut into a "cut" step's parameters (u0..w1, each clamped to [0, 1]; a closed cut,
/// open false, as the empty u range at the middle of range); mapping: volume "mapping" and the
/// phase too (the inset solver's volumes: how the studio's Expose saves a cutaway as steps).
CWPIPELINE_EXPORT void WriteCutStep(
  PipelineStep& step, const ParameterRange& range, double phase, bool open, bool mapping);

/// What the view shows of a model: the parts not in view.Hidden, with view.Colors over their
/// own colours (names unknown to the model are ignored); parts without a colour get the palette
/// colour of their index in model (cw::PaletteColor), so hiding a part recolours no other.
/// Points and cells are shared, not copied.
CWPIPELINE_EXPORT vtkSmartPointer<vtkPartitionedDataSetCollection> ShownModel(
  vtkPartitionedDataSetCollection* model, const PipelineView& view);

/// A whole pipeline file, headless: reads the model (and rig), runs the steps, hides the
/// view's hidden parts. Paths in the file are resolved against its folder.
struct CWPIPELINE_EXPORT PipelineResult
{
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model; ///< after the steps, all parts
  vtkSmartPointer<vtkPartitionedDataSetCollection> Shown; ///< ShownModel(Model, view)
  Diagnostics Warnings;
};
CWPIPELINE_EXPORT PipelineResult EvaluatePipeline(
  const Pipeline& pipeline, const std::string& file);

} // namespace cw

#endif
