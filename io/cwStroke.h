// Stroke files: one paint stroke of the intelligent scissors (Funkhouser et al. 2004, section
// 4.1), with the view it was drawn in:
//   {"camera":{...camera format, cwCamera.h...},"size":[w,h],"points":[[x,y],...],"radius":px}
// Points are in pixels of a w x h viewport, origin top-left, y down (a mouse's coordinates);
// radius is the stroke's half-width r in pixels, the uncertainty within which the cut may run.
#ifndef cwStroke_h
#define cwStroke_h

#include "cwCamera.h"
#include "cwInputError.h"
#include "cwio_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// A paint stroke as drawn: the camera and viewport at the time, the centreline and width.
struct CWIO_EXPORT Stroke
{
  CameraParameters Camera;
  int Width = 0;  ///< viewport width, pixels (> 0)
  int Height = 0; ///< viewport height, pixels (> 0)
  /// Centreline, pixels, origin top-left, y down; at least one point.
  std::vector<std::array<double, 2>> Points;
  double Radius = 10.0; ///< half-width r, pixels (> 0)
};

/// Parses stroke JSON text; throws InputError naming source and the bad field.
CWIO_EXPORT Stroke ParseStroke(const std::string& json, const std::string& source);
/// Reads a stroke file; throws InputError.
CWIO_EXPORT Stroke ReadStroke(const std::string& path);
CWIO_EXPORT std::string StrokeToJson(const Stroke& stroke);
/// Atomic write; throws WriteError.
CWIO_EXPORT void WriteStroke(const Stroke& stroke, const std::string& path);

} // namespace cw

#endif
