// Camera files, used everywhere a view is given or saved:
//   {"position":[x,y,z],"focal_point":[x,y,z],"view_up":[x,y,z],"view_angle":deg}
// view_angle is the vertical view angle in degrees (VTK's), default 30.
#ifndef cwCamera_h
#define cwCamera_h

#include "cwInputError.h"
#include "cwio_export.h"

#include <array>
#include <string>

namespace cw
{

struct CWIO_EXPORT CameraParameters
{
  std::array<double, 3> Position{ { 0, 0, 1 } };
  std::array<double, 3> FocalPoint{ { 0, 0, 0 } };
  std::array<double, 3> ViewUp{ { 0, 1, 0 } };
  double ViewAngle = 30.0;
};

/// Parses camera JSON text; throws InputError naming source and the bad field.
CWIO_EXPORT CameraParameters ParseCamera(const std::string& json, const std::string& source);
/// Reads a camera file; throws InputError.
CWIO_EXPORT CameraParameters ReadCamera(const std::string& path);
CWIO_EXPORT std::string CameraToJson(const CameraParameters& camera);
/// Atomic write; throws WriteError.
CWIO_EXPORT void WriteCamera(const CameraParameters& camera, const std::string& path);

} // namespace cw

#endif
