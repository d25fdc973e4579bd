// Rig files: the per-part mappings of a Model (Li et al. 2007, section 5.1 "Cutaway
// representation", and section 6 "Authoring workflow": every structure is categorised and
// instrumented with a mapping, then good views are saved). Cutting, occlusion and the studio
// read rigs; `cutaway rig` writes them.
//
// Version 2 (version 1 files, which have no windows, still read), all coordinates in model
// coordinates:
//   {"version":2, "model":"<model path>",
//    "parts":[{"name":"..", "type":"box|long_tube|short_tube|shell", "confidence":0..1,
//              "auto":true|false, <mapping>}, ...],
//    "views":[{"name":"..", "camera":{<camera file fields, see cwCamera.h>}}, ...]}
// with <mapping> by type:
//   box        "frame":{"origin":[3], "axes":[[3],[3],[3]], "extent_min":[3], "extent_max":[3]}
//              axes orthonormal and right-handed, axes[0] of largest variance; the part lies in
//              origin + sum_k t_k axes[k], t_k in [extent_min[k], extent_max[k]].
//   long_tube  "axis":{"points":[[3],...] (>= 2, ordered along the tube),
//                      "tangents", "normals", "binormals":[[3],...] (one unit vector each per
//                      point: the frame whose normal plane holds the (v, w) polar coordinates),
//                      "radii":[r,...] (optional: cross-section enclosing radius per point)}
//   short_tube "axis":{"origin":[3] (centre of the base), "direction":[3] (unit),
//                      "radius":r > 0, "length":h > 0}; the part spans origin + [0,h]*direction.
//   shell      an optional "frame" as for box (the principal frame, cut by boxes), and an optional
//              window mapping (section 5.1, "Window cutting volumes"; version 2):
//              "window":{"points":[[3],...] (the closed bounding curve on the surface, in order,
//                        >= 3 points; >= 4 with corners), "corners":[i0,i1,i2,i3] | "auto"
//                        (optional: a four-sided window, indices into points of the corners
//                        (u,v) = (0,0), (1,0), (1,1), (0,1) in order along the curve; absent:
//                        freeform), "direction":[3] (optional, nonzero: the window is lifted
//                        onto the shell along it, toward the side it is seen from, as for a
//                        curve found from a view), "offset":d >= 0 (optional: half thickness of
//                        the window volume, model units; 0 or absent: the mean edge length),
//                        "erosion":"auto" | "planar" | "surface" (optional: the region on the
//                        surface, freeform eroded along it and four-sided the grid's cells on
//                        it, unless its sheets fold over; in the curve's best-fit plane; on
//                        the surface; absent: planar, as rig files written before "auto"
//                        meant; written always)}.
//              A window part's cuts open the window (filters/cutting/cwRigWindow.h).
// Loading validates every field; an error names the field ("parts[3].axis.normals[2]").
#ifndef cwRig_h
#define cwRig_h

#include "cwCamera.h"
#include "cwInputError.h"
#include "cwWindowCurve.h"
#include "cwio_export.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

class vtkDataObject;

namespace cw
{

/// The four part categories of section 6 (rectangular parallelepiped, long narrow tube, short
/// radially symmetric tube, extended shell).
enum class PartType
{
  Box,
  LongTube,
  ShortTube,
  Shell
};

/// "box", "long_tube", "short_tube", "shell".
CWIO_EXPORT const char* PartTypeName(PartType type);
/// Inverse of PartTypeName; false when text names no type.
CWIO_EXPORT bool ParsePartType(const std::string& text, PartType& type);

using Vec3 = std::array<double, 3>;

/// Object-aligned box mapping (section 5.1, "Object-aligned box cutting volumes").
struct CWIO_EXPORT RigBoxFrame
{
  Vec3 Origin{ { 0, 0, 0 } };
  std::array<Vec3, 3> Axes{ { { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { 0, 0, 1 } } } };
  Vec3 ExtentMin{ { 0, 0, 0 } };
  Vec3 ExtentMax{ { 0, 0, 0 } };
};

/// Primary axis of a long tube with its frames (section 5.1, "Tubular cutting volumes").
struct CWIO_EXPORT RigTubeAxis
{
  std::vector<Vec3> Points;
  std::vector<Vec3> Tangents;
  std::vector<Vec3> Normals;
  std::vector<Vec3> Binormals;
  std::vector<double> Radii; ///< empty or one per point
};

/// Axis of radial symmetry of a short tube.
struct CWIO_EXPORT RigCylinderAxis
{
  Vec3 Origin{ { 0, 0, 0 } };
  Vec3 Direction{ { 0, 0, 1 } };
  double Radius = 1.0;
  double Length = 1.0;
};

/// A shell's window mapping (section 5.1, "Window cutting volumes"): its bounding curve
/// (freeform, or four-sided with corners), the direction it is lifted along, the volume's offset.
struct CWIO_EXPORT RigWindow
{
  WindowCurve Curve;
  Vec3 Direction{ { 0, 0, 0 } }; ///< zero: the normal of the curve's best-fit plane
  double Offset = 0.0;           ///< 0: the shell's mean edge length
  /// The window's region: on the surface (Surface, the paper's: freeform eroded along it,
  /// filters/cutting/cwSurfaceWindow.h; four-sided the grid's cells on it), in the curve's
  /// best-fit plane lifted along Direction (Planar), or on the surface unless its sheets fold
  /// over there (Auto, the default of new windows; filters/cutting/cwWindowCut.h). A rig file
  /// without "erosion" reads as Planar.
  enum ErosionMode
  {
    Auto,
    Planar,
    Surface
  };
  ErosionMode Erosion = Auto;
};

struct CWIO_EXPORT RigPart
{
  std::string Name;
  PartType Type = PartType::Box;
  double Confidence = 1.0; ///< in [0,1]; 1 for a type the user gave
  bool Auto = true;        ///< false when the user chose the type
  bool HasFrame = false;   ///< Frame is set (always for box, optional for shell)
  RigBoxFrame Frame;
  RigTubeAxis Tube;         ///< long_tube
  RigCylinderAxis Cylinder; ///< short_tube
  bool HasWindow = false;   ///< Window is set (shell only)
  RigWindow Window;
};

struct CWIO_EXPORT RigView
{
  std::string Name;
  CameraParameters Camera;
};

struct CWIO_EXPORT Rig
{
  static constexpr int CurrentVersion = 2; ///< written; 1 and 2 read
  std::string Model;
  std::vector<RigPart> Parts;
  std::vector<RigView> Views;
};

/// Parses rig JSON; throws InputError(source, part, problem) naming the bad field.
CWIO_EXPORT Rig ParseRig(const std::string& json, const std::string& source);
/// Reads and validates a rig file; throws InputError.
CWIO_EXPORT Rig ReadRig(const std::string& path);
/// The JSON text (the current version); does not validate.
CWIO_EXPORT std::string RigToJson(const Rig& rig);
/// Atomic write (cw::AtomicWriteBytes); throws WriteError.
CWIO_EXPORT void WriteRig(const Rig& rig, const std::string& path);

/// The rig a vtkCw filter runs with (the filters that take a model and its rig: the cut-model,
/// view-selection and expose filters): given (C++), else json (a rig file's text, parsed with
/// jsonSource naming it in errors), else the input's field-data string array "CutawayRig"
/// (vtkCwRigFilter's output 0). nullopt when there is none; throws InputError for bad JSON.
CWIO_EXPORT std::optional<Rig> FilterInputRig(vtkDataObject* input, const std::optional<Rig>& given,
  const std::string& json, const std::string& jsonSource);

} // namespace cw

#endif
