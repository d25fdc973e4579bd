// Per-part statistics reported by `cutaway info`: counts, bounds, and whether the part is a
// closed surface (watertight once coincident points are merged).
#ifndef cwMeshInfo_h
#define cwMeshInfo_h

#include "cwio_export.h"

#include <vtkPolyData.h>

namespace cw
{

/// True when, after merging points with identical coordinates, every edge of every triangle
/// is shared by exactly two triangles (a closed 2-manifold-with-respect-to-edges surface).
/// CAD exports duplicate vertices along sharp edges, so merging first is essential.
CWIO_EXPORT bool IsClosedSurface(vtkPolyData* mesh);

} // namespace cw

#endif
