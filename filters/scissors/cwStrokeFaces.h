// Faces under a paint stroke (Funkhouser et al. 2004, section 7.2 and Fig. 2 (b)): the user
// paints over the faces that a part-in-whole query should weight. A face is under the stroke
// when its projection (the filled triangle) comes within the radius r of the stroke's
// centreline and its centroid is not hidden by any of the meshes (one software depth buffer
// of all of them, as the scissors' "visible when drawn", cwStrokeView.h), so the back faces
// of closed meshes are out whatever their orientation. VTK-free; the studio's face brush.
#ifndef cwStrokeFaces_h
#define cwStrokeFaces_h

#include "cwscissors_export.h"

#include "cwScissorGraph.h"
#include "cwStroke.h"

#include <cstdint>
#include <vector>

namespace cw
{

/// Per mesh, one flag per triangle: 1 where the triangle lies under the stroke. The meshes
/// occlude each other (one depth buffer). tolerance: how far (world units) a centroid may lie
/// behind the nearest surface and still count as visible; < 0: half the mean edge length.
/// Throws std::invalid_argument for an invalid stroke (cw::StrokeView).
CWSCISSORS_EXPORT std::vector<std::vector<std::uint8_t>> FacesUnderStroke(
  const std::vector<IndexedMesh>& meshes, const Stroke& stroke, double tolerance = -1.0);

} // namespace cw

#endif
