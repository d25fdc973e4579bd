// The automatic freeform bounding curve of a window cut from a view (Li et al. 2007, end of
// section 5.1: "first determining the regions of the surface that occlude underlying parts
// (with respect to the current viewpoint), and then computing a closed window boundary that
// completely encloses all of these occluding regions").
//
// The view's rays (cwViewRays.h, the pixels cw::RenderModel draws) find where the shell lies
// in front of another part: a pixel occludes when a crossing of the shell comes before a
// crossing of any other part. Those pixels are closed morphologically (gaps between rays, thin
// slits), their holes filled and dilated slightly; when the occluding regions stay apart, their
// convex hull in the image encloses them all. The boundary of that one region, traced in the
// image, is lifted onto the shell (each boundary pixel's first crossing of the shell) as the
// bounding curve. Here rather than in filters/cutting because it needs the ray caster, and
// filters/inset already depends on filters/cutting.
#ifndef cwAutomaticWindow_h
#define cwAutomaticWindow_h

#include "cwCamera.h"
#include "cwinset_export.h"

#include <vtkPartitionedDataSetCollection.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace cw
{

struct CWINSET_EXPORT AutomaticWindowParameters
{
  /// The image the view's rays go through (its aspect is the view's). Default 400 x 300;
  /// range [8, 4096] each.
  int Width = 400, Height = 300;
  /// A ray every Stride-th pixel. Default 2; range [1, 64].
  int Stride = 2;
  /// Morphological closing radius, in rays. Default 3; range [0, 64].
  int ClosingRadius = 3;
  /// Dilation of the closed region, in rays (the "slightly dilated" margin). Default 1;
  /// range [0, 64].
  int DilationRadius = 1;
  /// Points of the bounding curve (uniformly along the traced boundary). Default 96; range
  /// [8, 4096].
  int CurvePoints = 96;
};

struct CWINSET_EXPORT AutomaticWindowResult
{
  bool Ok = false;
  std::string Error; ///< why there is no curve (names the part)
  /// The closed bounding curve on the shell, in order.
  std::vector<Eigen::Vector3d> Curve;
  int ShellRays = 0;     ///< rays that cross the shell
  int OccludingRays = 0; ///< of those, rays where the shell is in front of another part
  int Regions = 0;       ///< occluding regions after closing (> 1: their hull was taken)
};

/// The bounding curve of the window that exposes, from camera, what part `shell` of model
/// hides. No curve (Ok false) when the part does not exist, nothing lies behind it in that view
/// or its boundary does not lie on the part.
CWINSET_EXPORT AutomaticWindowResult AutomaticWindowCurve(vtkPartitionedDataSetCollection* model,
  int shell, const CameraParameters& camera, const AutomaticWindowParameters& parameters = {});

} // namespace cw

#endif
