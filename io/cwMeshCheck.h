// Validation every reader's output goes through before it becomes a Part.
//
// Readers may hand over any polygons with unchecked connectivity; this is the one place that
// makes a part safe for VTK filters and renderers: finite coordinates, indices in range,
// triangles only, no degenerate triangles.
#ifndef cwMeshCheck_h
#define cwMeshCheck_h

#include "cwInputError.h"
#include "cwio_export.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>

namespace cw
{

/// Checks and cleans one part's mesh.
///  - throws InputError when a point has a NaN/Inf coordinate or a cell refers to a point
///    index outside [0, number of points);
///  - triangulates polygons (and triangle strips) and drops vertices and lines (warning);
///  - removes degenerate triangles (a repeated vertex, or zero area) with a warning that
///    gives their count;
/// Returns nullptr, after a warning, when no triangle is left (an empty part).
/// Point data (normals, colours) is kept. A mesh that is clean already (triangles only, none
/// degenerate, no strips, no cell data) keeps its points and cell array (shared, not copied).
CWIO_EXPORT vtkSmartPointer<vtkPolyData> CleanPartMesh(
  vtkPolyData* mesh, const std::string& file, const std::string& part, Diagnostics& diag);

} // namespace cw

#endif
