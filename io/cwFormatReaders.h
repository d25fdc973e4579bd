// Internal: one function per file format, each returning the file's raw parts (unvalidated;
// cwMeshCheck cleans them) and throwing InputError for unreadable or malformed files.
// Not installed; include only from io/ and the tests.
#ifndef cwFormatReaders_h
#define cwFormatReaders_h

#include "cwInputError.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwio_export.h"

#include <string>
#include <vector>

namespace cw
{

CWIO_EXPORT std::vector<RawPart> ReadGltfParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadObjParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadOffParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadVrmlParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadStlParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadPlyParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadLegacyVtkParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadVtpParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadMrmlParts(const std::string& path, Diagnostics& diag);
CWIO_EXPORT std::vector<RawPart> ReadDirectoryParts(const std::string& path, Diagnostics& diag);
/// The scene's model files and the folder's files read on options.Threads threads (in order).
CWIO_EXPORT std::vector<RawPart> ReadMrmlParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options);
CWIO_EXPORT std::vector<RawPart> ReadDirectoryParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options);

/// The file's name without folder and extension ("Data/Model_9_fat.vtk" -> "Model_9_fat").
CWIO_EXPORT std::string PartNameFromPath(const std::string& path);

/// Reads a whole file into memory, throwing InputError when it cannot be opened or read.
/// maxBytes guards against reading devices or absurd files; 0 means the file size cap of
/// Limits() (cwResourceLimits.h), checked by size before anything is allocated. Reads in
/// chunks and stops with Cancelled when GlobalCancel() is set.
CWIO_EXPORT std::string ReadFileBytes(const std::string& path, size_t maxBytes = 0);

} // namespace cw

#endif
