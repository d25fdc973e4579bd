// A cutting volume as vtkPolyData, for vtkCwCutFilter's second input: the closed surface as
// triangles, and its convex cells (cwCuttingVolume.h) in field data, which the interactive
// cut clips against: "ConvexCellPlanes" (5 components per plane: nx, ny, nz, d, boundary
// flag) and "ConvexCellSizes" (planes per cell, in order).
#ifndef cwCuttingVolumeData_h
#define cwCuttingVolumeData_h

#include "cwCuttingVolume.h"
#include "cwcutting_export.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace cw
{

CWCUTTING_EXPORT vtkSmartPointer<vtkPolyData> CuttingVolumeToPolyData(const CuttingVolume& volume);

/// The mesh (triangulated) and the cells; a volume without the field arrays gets one cell
/// when its mesh is convex (ConvexCellOfMesh), none otherwise. Malformed arrays give no cells.
CWCUTTING_EXPORT CuttingVolume CuttingVolumeFromPolyData(vtkPolyData* data);

} // namespace cw

#endif
