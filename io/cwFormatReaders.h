// Internal: one function per file format, each returning the file's raw parts (unvalidated;
// cwMeshCheck cleans them) and throwing InputError for unreadable or malformed files.
// Not installed; include only from io/ and the tests.
#ifndef cwFormatReaders_h
#define cwFormatReaders_h

#include "cwInputError.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwio_export.h"

#include <array>
#include <map>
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

/// An Open Anatomy atlasStructure.json (cwAtlasReader.cxx): one part per structure whose
/// surface file is there, in the file's order, named after the file (the stable identifier),
/// with the annotation as display name, the colour and the group path. Missing files are
/// warnings; malformed entries, missing members and group cycles are InputErrors naming them.
CWIO_EXPORT std::vector<RawPart> ReadAtlasParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options);
/// True for a file named atlasStructure.json (any case).
CWIO_EXPORT bool IsAtlasStructureFile(const std::string& path);
/// The folder's atlasStructure.json, or "".
CWIO_EXPORT std::string FindAtlasStructure(const std::string& folder);
/// "rgb(230,124,124)", "rgba(r,g,b,a)", "#e67c7c", "#rgb" -> [0,1]^3; false when malformed.
CWIO_EXPORT bool ParseAtlasColor(const std::string& text, std::array<double, 3>& rgb);

/// One row of a 3D Slicer colour table (.ctbl).
struct CWIO_EXPORT ColorTableEntry
{
  std::string Name;
  std::array<double, 3> Color{ { 0, 0, 0 } };
};
/// A .ctbl file: "label name r g b a" per line (0-255), '#' comments. Throws InputError
/// naming the file and the line of a malformed entry.
CWIO_EXPORT std::map<int, ColorTableEntry> ReadColorTable(const std::string& path);
/// The label of a Slicer model file's stem "Model_<label>_<name>", or -1.
CWIO_EXPORT int SlicerModelLabel(const std::string& stem);

/// The file's name without folder and extension ("Data/Model_9_fat.vtk" -> "Model_9_fat").
CWIO_EXPORT std::string PartNameFromPath(const std::string& path);

/// Reads a whole file into memory, throwing InputError when it cannot be opened or read.
/// maxBytes guards against reading devices or absurd files; 0 means the file size cap of
/// Limits() (cwResourceLimits.h), checked by size before anything is allocated. Reads in
/// chunks and stops with Cancelled when GlobalCancel() is set.
CWIO_EXPORT std::string ReadFileBytes(const std::string& path, size_t maxBytes = 0);

} // namespace cw

#endif
