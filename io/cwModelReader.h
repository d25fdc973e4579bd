// Reading a Model from any supported file, or from a directory of part files.
//
// Formats: glTF 2.0 (.gltf/.glb), OBJ, PLY, STL (ASCII and binary), OFF/COFF, legacy VTK,
// VTP, VRML 2.0 (.wrl), 3D Slicer scenes (.mrml), and a directory (one part per mesh file,
// named after the file, non-mesh files skipped with a warning).
#ifndef cwModelReader_h
#define cwModelReader_h

#include "cwInputError.h"
#include "cwModel.h"
#include "cwio_export.h"

#include <string>
#include <vector>

namespace cw
{

/// Reads a whole model. Throws InputError (file, part, problem) when the file cannot be read
/// or holds invalid geometry, or when no part with triangles is left. Non-fatal findings go to
/// diag when given.
CWIO_EXPORT vtkSmartPointer<vtkPartitionedDataSetCollection> ReadModel(
  const std::string& path, Diagnostics* diag = nullptr);

/// The raw parts of one file, before validation, dispatched on the extension. Used by
/// ReadModel and by directory and scene readers.
CWIO_EXPORT std::vector<RawPart> ReadRawParts(const std::string& path, Diagnostics& diag);

/// True when the extension (lower-cased, with the dot) is a mesh format ReadModel reads.
CWIO_EXPORT bool IsMeshExtension(const std::string& ext);
/// Lower-cased extension of a path, with the dot (".glb"), or "".
CWIO_EXPORT std::string LowerExtension(const std::string& path);
/// Mesh extensions read, e.g. ".glb".
CWIO_EXPORT std::vector<std::string> MeshExtensions();

} // namespace cw

#endif
