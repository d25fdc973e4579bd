// Writing a Model: .glb for a whole model (part names, colours, hierarchy as nodes), .obj for
// a whole model (one "o" group per part), and VTP/PLY/STL/OBJ per part. Every write is atomic.
#ifndef cwModelWriter_h
#define cwModelWriter_h

#include "cwAtomicFile.h"
#include "cwModel.h"
#include "cwio_export.h"

#include <string>
#include <vector>

namespace cw
{

/// Writes the model to path, format from the extension:
///  .glb — whole model; .obj — whole model, one group per part;
///  .vtp/.ply/.stl — a model of exactly one part (WriteError otherwise);
///  a directory (a path ending in '/' or an existing folder) — one file per part, named
///  after the part, in partFormat (".vtp" by default), and an Open Anatomy
///  atlasStructure.json holding the display names, colours and groups; the folder reads back
///  as the same model (identifiers, display names, colours, groups, part order).
/// Throws WriteError.
CWIO_EXPORT void WriteModel(vtkPartitionedDataSetCollection* model, const std::string& path,
  const std::string& partFormat = ".vtp");

/// An Open Anatomy atlasStructure.json at path for the model, whose part i is in the file
/// partFiles[i] (relative to the JSON's folder): display names, colours, groups (issue 21).
/// Throws WriteError.
CWIO_EXPORT void WriteAtlasStructure(vtkPartitionedDataSetCollection* model,
  const std::string& path, const std::vector<std::string>& partFiles);

/// One part's mesh as .vtp, .ply, .stl or .obj (from the extension), atomically.
CWIO_EXPORT void WritePartMesh(vtkPolyData* mesh, const std::string& path);

/// The whole model as binary glTF 2.0 (one node and mesh per part, names kept, colours as
/// materials, groups as parent nodes). Throws WriteError.
CWIO_EXPORT void WriteGlb(vtkPartitionedDataSetCollection* model, const std::string& path);

/// The whole model as Wavefront OBJ, one "o <part name>" per part. Throws WriteError.
CWIO_EXPORT void WriteObj(vtkPartitionedDataSetCollection* model, const std::string& path);

/// A file name stem for a part: the name with characters unsafe in file names replaced by '_'
/// ("", "." and ".." get a leading '_').
CWIO_EXPORT std::string PartFileStem(const std::string& part);

/// True when the extension (".glb", ...) is one WriteModel can write.
CWIO_EXPORT bool IsWritableExtension(const std::string& ext);

} // namespace cw

#endif
