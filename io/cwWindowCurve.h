// Window curve files: the bounding curve of a window cut on a shell (Li et al. 2007, section
// 5.1, "Window cutting volumes"), as `cutaway cut --window PART:CURVE.json` reads it:
//   {"points":[[x,y,z],...], "corners":[i0,i1,i2,i3]}
// points: the closed curve on the part's surface in model coordinates, in order (the last
// point joins the first; >= 3 points, >= 4 with corners). corners (optional): indices into
// points of the four-sided window's corners (u,v) = (0,0), (1,0), (1,1), (0,1), in order
// along the curve; present, the window is four-sided, absent it is freeform. "corners":"auto"
// makes a four-sided window whose corners are picked from the curve's best-fit rectangle.
#ifndef cwWindowCurve_h
#define cwWindowCurve_h

#include "cwInputError.h"
#include "cwio_export.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

struct CWIO_EXPORT WindowCurve
{
  std::vector<std::array<double, 3>> Points;
  bool FourSided = false;
  /// Corner indices (four-sided); all -1 when picked automatically.
  std::array<int, 4> Corners{ { -1, -1, -1, -1 } };
};

/// Parses window-curve JSON text; throws InputError naming source and the bad field.
CWIO_EXPORT WindowCurve ParseWindowCurve(const std::string& json, const std::string& source);
/// Reads a window-curve file; throws InputError.
CWIO_EXPORT WindowCurve ReadWindowCurve(const std::string& path);
CWIO_EXPORT std::string WindowCurveToJson(const WindowCurve& curve);
/// Atomic write; throws WriteError.
CWIO_EXPORT void WriteWindowCurve(const WindowCurve& curve, const std::string& path);

} // namespace cw

#endif
