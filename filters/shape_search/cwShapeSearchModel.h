// From a Model (io/cwModel.h) to what shape search needs (Funkhouser et al. 2004, sections 5
// and 7.3): the triangle surface with the faces a part-in-whole query selects, and the text
// keywords of a model (file, folder and part names).
#ifndef cwShapeSearchModel_h
#define cwShapeSearchModel_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <vtkPartitionedDataSetCollection.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

namespace cw
{

/// All parts' triangles as one surface (polygons fan-triangulated). Faces of the parts named
/// in selectedParts, and faces whose index (counted over all parts' triangles, in part
/// order) is in selectedFaces, are selected. Throws std::invalid_argument naming an unknown
/// part or a face index out of range.
CWSHAPESEARCH_EXPORT SurfaceMesh SurfaceFromModel(vtkPartitionedDataSetCollection* model,
  const std::vector<std::string>& selectedParts = {},
  const std::vector<std::int64_t>& selectedFaces = {});

/// One polydata's polygons as a surface; cells with a non-zero value in the cell array
/// selectionArray (when given and present) are selected.
CWSHAPESEARCH_EXPORT SurfaceMesh SurfaceFromPolyData(
  vtkPolyData* mesh, const char* selectionArray = nullptr);

/// Lower-case words of a text: split at anything not a letter or digit and at camelCase
/// and letter/digit boundaries ("ChairLeg_02.obj" -> chair, leg, 02, obj).
CWSHAPESEARCH_EXPORT std::vector<std::string> KeywordTokens(const std::string& text);

/// Keywords of a model: the words of its folder names and file stem (relative path) and of
/// its part and group names, unique, sorted.
CWSHAPESEARCH_EXPORT std::vector<std::string> ModelKeywords(
  const std::string& relativePath, vtkPartitionedDataSetCollection* model);

} // namespace cw

#endif
