// Drawing a rig over its model, to check the mappings by eye (Li et al. 2007, section 6: every
// part is "instrumented with a mapping"; issue 3 asks to render the axes over the parts). The
// model is drawn semi-transparent and each part's mapping opaque inside it:
//   long_tube   the skeletal curve as a dark tube, with normal (red) and binormal (green)
//               glyphs at five points along it (the tangent is the curve itself);
//   short_tube  the cylinder axis (magenta tube) and the cylinder as a wireframe (two end
//               circles and four generators);
//   box         the oriented box as a grey wireframe and its axes[0..2] in red, green, blue,
//               from the box centre to its faces;
//   shell       nothing (no mapping yet; their principal-frame boxes only add clutter).
// Takes io's rig structs, so it needs cwio only (not the rigging filters).
#ifndef cwRigRenderer_h
#define cwRigRenderer_h

#include "cwModelRenderer.h"
#include "cwRig.h"
#include "cwrender_export.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

class vtkRenderer;

namespace cw
{

struct CWRENDER_EXPORT RigOverlayStyle
{
  /// Opacity of the model's parts under the overlay; default 0.35, range [0, 1]. Depth
  /// peeling is off, so overlapping translucent parts blend in drawing order.
  double ModelOpacity = 0.35;
  /// Length scale of the overlay in model units: tubes have radius 0.003 * Size, frame glyphs
  /// length 0.04 * Size. Default 0: the diagonal of the rig's mappings' bounding box.
  double Size = 0.0;
};

/// The length scale RigOverlayStyle::Size = 0 stands for: the bounding-box diagonal of every
/// mapping's points (box corners, curve points, cylinder ends); 1 for an empty rig.
CWRENDER_EXPORT double RigOverlaySize(const Rig& rig);

/// Adds the mappings of every part of the rig as opaque actors (see the file comment).
CWRENDER_EXPORT void AddRigActors(
  vtkRenderer* renderer, const Rig& rig, const RigOverlayStyle& style = {});

/// Renders the model at style.ModelOpacity with the rig over it, offscreen, like RenderModel
/// (same camera handling, size and background). EnsureDisplay() must have succeeded.
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> RenderRig(vtkPartitionedDataSetCollection* model,
  const Rig& rig, const RenderOptions& options, const RigOverlayStyle& style = {},
  CameraParameters* usedCamera = nullptr);

} // namespace cw

#endif
