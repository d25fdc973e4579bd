// Reading a Model from any supported file, or from a directory of part files.
//
// Formats: glTF 2.0 (.gltf/.glb), OBJ, PLY, STL (ASCII and binary), OFF/COFF, legacy VTK,
// VTP, VRML 2.0 (.wrl), 3D Slicer scenes (.mrml), and a directory (one part per mesh file,
// named after the file, non-mesh files skipped with a warning).
#ifndef cwModelReader_h
#define cwModelReader_h

#include "cwInputError.h"
#include "cwModel.h"
#include "cwResourceLimits.h"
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

/// How ReadModel spreads its work (issue 7). A scene's (.mrml) or a folder's files are read,
/// and every part is validated (CleanPartMesh), on a small pool of std::threads, each file with
/// its own reader; results, warnings and errors are placed in file order, so the model is the
/// same whatever the thread count and an error names the file a serial read would have named.
struct CWIO_EXPORT ReadOptions
{
  /// Threads, the calling one included: 0 = the machine's cores (at most 4), 1 = serial.
  unsigned Threads = 0;
  /// Polled between files and parts (cw::CancelRequested, phase "reading"); null =
  /// GlobalCancel(). The readers themselves poll GlobalCancel() inside big files.
  const CancelFlag* Cancel = nullptr;
};
CWIO_EXPORT vtkSmartPointer<vtkPartitionedDataSetCollection> ReadModel(
  const std::string& path, Diagnostics* diag, const ReadOptions& options);

/// The raw parts of one file, before validation, dispatched on the extension. Used by
/// ReadModel and by directory and scene readers.
CWIO_EXPORT std::vector<RawPart> ReadRawParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadRawParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options);

/// True when the extension (lower-cased, with the dot) is a mesh format ReadModel reads.
CWIO_EXPORT bool IsMeshExtension(const std::string& ext);
/// Lower-cased extension of a path, with the dot (".glb"), or "".
CWIO_EXPORT std::string LowerExtension(const std::string& path);
/// Mesh extensions read, e.g. ".glb".
CWIO_EXPORT std::vector<std::string> MeshExtensions();

} // namespace cw

#endif
