// Pipeline files: a source model, an ordered list of filter steps between it and the view, and
// the view itself (Li et al. 2007, section 6: the author prepares the model once; the studio's
// pipeline browser edits this file, and `cutaway pipeline run` renders it headless, so a
// regression render is the picture the studio shows).
//
// Version 1:
//   {"version":1,
//    "source":{"model":"<path>"},              relative paths are relative to the file's folder
//    "rig":"<path>",                            optional (steps that need mappings read it)
//    "steps":[{"type":"smooth", "enabled":true, "parts":["name", ...],   parts: optional, [] = all
//              "parameters":{"iterations":20, "feature_edge_smoothing":false,
//                            "normal":[0,0,1], "mode":"..."}}, ...],
//    "view":{"width":800, "height":600, "style":"plain|illustrative", "labels":false,
//            "hidden":["part name", ...], "colors":{"part name":[r,g,b], ...}, "targets":["part
//            name", ...], "camera":{<camera file fields, cwCamera.h>}}}
// Only the structure is checked here (io knows no filters); the filter registry of
// app/pipeline checks each step's type and parameters and names the bad one the same way
// ("steps[2].parameters.iterations").
#ifndef cwPipeline_h
#define cwPipeline_h

#include "cwCamera.h"
#include "cwInputError.h"
#include "cwio_export.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace cw
{

/// A parameter value as written in the file: a boolean, a number, a string or 3 numbers.
struct CWIO_EXPORT PipelineValue
{
  enum class Kind
  {
    Bool,
    Number,
    String,
    Vector
  };
  Kind Type = Kind::Number;
  bool Bool = false;
  double Number = 0.0;
  std::string String;
  std::array<double, 3> Vector{ { 0, 0, 0 } };

  static PipelineValue FromBool(bool b);
  static PipelineValue FromNumber(double x);
  static PipelineValue FromString(std::string s);
  static PipelineValue FromVector(const std::array<double, 3>& v);
  bool operator==(const PipelineValue& o) const;
  bool operator!=(const PipelineValue& o) const { return !(*this == o); }
};

struct CWIO_EXPORT PipelineStep
{
  std::string Type;               ///< a filter type of the registry ("smooth", "clip", ...)
  bool Enabled = true;            ///< disabled steps stay in the file and are skipped
  std::vector<std::string> Parts; ///< part names it applies to; empty = every part
  std::map<std::string, PipelineValue> Parameters; ///< absent ones take their default
  bool operator==(const PipelineStep& o) const;
};

struct CWIO_EXPORT PipelineView
{
  int Width = 800;             ///< pixels, 1..8192
  int Height = 600;            ///< pixels, 1..8192
  std::string Style = "plain"; ///< "plain" or "illustrative"
  bool Labels = false;
  std::vector<std::string> Hidden; ///< parts left out of the view
  /// Colours given in the view (RGB in [0, 1]) by part name, over the model's own.
  std::map<std::string, std::array<double, 3>> Colors;
  /// Target parts (Li 2007, 7.2): the illustrative style desaturates the others.
  std::vector<std::string> Targets;
  /// How the targets stand out (issue 18): "auto", "colour", "outline" or "none" (see
  /// cw::SetEmphasisFromName); a highlight colour for every target and one colour for the cut
  /// surfaces, RGB in [0, 1], when set.
  std::string Emphasis = "auto";
  std::optional<std::array<double, 3>> Highlight;
  std::optional<std::array<double, 3>> CutColor;
  std::optional<CameraParameters> Camera; ///< unset: the model's default camera
};

struct CWIO_EXPORT Pipeline
{
  static constexpr int CurrentVersion = 1;
  std::string Model; ///< as written (may be relative to the file's folder)
  std::string Rig;   ///< as written; empty = none
  std::vector<PipelineStep> Steps;
  PipelineView View;
};

/// Parses pipeline JSON; throws InputError(source, "", "<field>: problem") naming the bad field
/// ("steps[1].parameters.iterations: ..."). Fuzz-friendly: never crashes on any text.
CWIO_EXPORT Pipeline ParsePipeline(const std::string& json, const std::string& source);
/// Reads and parses a pipeline file; throws InputError.
CWIO_EXPORT Pipeline ReadPipeline(const std::string& path);
/// The JSON text (version 1, stable key order).
CWIO_EXPORT std::string PipelineToJson(const Pipeline& pipeline);
/// Atomic write; throws WriteError.
CWIO_EXPORT void WritePipeline(const Pipeline& pipeline, const std::string& path);
/// path resolved against the folder of the pipeline file (absolute paths unchanged).
CWIO_EXPORT std::string ResolvePipelinePath(
  const std::string& pipelineFile, const std::string& path);

} // namespace cw

#endif
