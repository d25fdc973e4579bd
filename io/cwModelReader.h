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

#include <cstddef>
#include <functional>
#include <mutex>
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
  /// Told how far the read is (issue 19: the studio's open dialog): after each file of a
  /// folder, scene or atlas is read (fraction ReadFilesShare * files done / files, what = the
  /// file's path) and after each part is validated (the rest up to 1, what = the part's
  /// name). Called from the pool's threads, one call at a time (under a lock), fractions
  /// rising. Empty (default): nothing is told.
  std::function<void(double fraction, const std::string& what)> Progress;
};
/// The share of the progress fraction the file reads take (the rest is validation).
inline constexpr double ReadFilesShare = 0.7;

/// Tells ReadOptions::Progress of the jobs of one phase of a read (n jobs covering the
/// fractions from..to) as the pool's threads finish them: one call at a time, rising.
class ReadProgressCounter
{
public:
  ReadProgressCounter(const ReadOptions& options, std::size_t n, double from, double to)
    : Progress(options.Progress)
    , N(n)
    , From(from)
    , To(to)
  {
  }
  void Done(const std::string& what)
  {
    if (!this->Progress || this->N == 0)
    {
      return;
    }
    std::lock_guard<std::mutex> lock(this->Mutex);
    ++this->Count;
    this->Progress(
      this->From + (this->To - this->From) * double(this->Count) / double(this->N), what);
  }

private:
  const std::function<void(double, const std::string&)>& Progress;
  std::size_t N, Count = 0;
  double From, To;
  std::mutex Mutex;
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
