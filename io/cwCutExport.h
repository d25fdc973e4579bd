// The export of a cut model, shared by `cutaway cut --export DIR` and `cutaway expose --export
// DIR`: each part that remains as DIR/<part file>.vtp (cells "cut_surface" = 1 mark caps, when
// the mesh has them), DIR/parts.json = {"parts":{"<part name>":"<file>.vtp",...},
// "removed":["<part name>",...]} and, when given, the camera as DIR/camera.json (cwCamera.h).
// Every file is written atomically; parts.json last, so a folder with a parts.json is complete.
#ifndef cwCutExport_h
#define cwCutExport_h

#include "cwAtomicFile.h"
#include "cwCamera.h"
#include "cwio_export.h"

#include <vtkSmartPointer.h>

#include <string>
#include <utility>
#include <vector>

class vtkPolyData;

namespace cw
{

struct CWIO_EXPORT CutExport
{
  /// Part name and its (cut) surface, in model order.
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> Parts;
  /// Names of parts removed entirely (cut away, or cut loose and dropped).
  std::vector<std::string> Removed;
  bool HasCamera = false;
  CameraParameters Camera;
};

/// The parts.json text for an export whose part files are fileNames (same order as Parts).
CWIO_EXPORT std::string CutExportToJson(
  const CutExport& cut, const std::vector<std::string>& fileNames);

/// Writes the export into dir (created if missing). Part file names are the part names with
/// unsafe characters replaced and duplicates numbered. Throws WriteError.
CWIO_EXPORT void WriteCutExport(const CutExport& cut, const std::string& dir);

} // namespace cw

#endif
