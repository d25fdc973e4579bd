// Resource limits: the one place that holds the caps on what a user's input may make the
// program allocate (file size, triangles per model, voxel grid size, render image size), and
// the process-wide cancellation flag that every long operation polls.
//
// Readers check the caps BEFORE they allocate: file sizes by stat before reading, triangle
// counts from headers (PLY element counts, the binary STL count, glTF accessor counts, OFF
// header counts) or as they grow (OBJ, ASCII STL). A value over a cap is an InputError that
// names the file, the cap, the value and how to raise it (the CLI maps it to exit code 3).
//
// Defaults let real data through (knee atlas 2.13M triangles, engine 121k): 2 GiB files, 50M
// triangles, 256 voxels per grid side (also the kernels' own maximum), 8192 pixels per image side
// (the renderer's own maximum). They are read once from the environment (CUTAWAY_MAX_FILE_SIZE,
// CUTAWAY_MAX_TRIANGLES, CUTAWAY_MAX_GRID, CUTAWAY_MAX_IMAGE) and the cutaway CLI's global flags
// (--max-file-size, --max-triangles,
// --max-grid, --max-image) override them. Set them before starting work, not while readers run.
#ifndef cwResourceLimits_h
#define cwResourceLimits_h

#include "cwio_export.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace cw
{

struct CWIO_EXPORT ResourceLimits
{
  uint64_t MaxFileBytes = uint64_t(2) << 30; ///< bytes of one input file
  uint64_t MaxTriangles = 50000000;          ///< triangles of one model (all parts together)
  uint64_t MaxGridSize = 256;                ///< voxels per side of a descriptor/alignment grid
  uint64_t MaxImageSize = 8192;              ///< pixels per side of a rendered image

  /// The defaults, overridden by those CUTAWAY_MAX_* variables that are set. A malformed
  /// variable throws std::invalid_argument naming it.
  static ResourceLimits FromEnvironment();
};

/// The process-wide limits (FromEnvironment() on first use).
CWIO_EXPORT ResourceLimits& Limits();

/// "123", "64K", "512M", "2G", "1T" (powers of 1024; "k"/"m"/"g"/"t" alike, optional "B"/"iB").
/// Throws std::invalid_argument for anything else.
CWIO_EXPORT uint64_t ParseSize(const std::string& text);
/// "1.5 GiB", "512 MiB", "900 bytes".
CWIO_EXPORT std::string FormatSize(uint64_t bytes);

/// Throws InputError(file, "", "...") when bytes > Limits().MaxFileBytes.
CWIO_EXPORT void CheckFileSize(const std::string& file, uint64_t bytes);
/// Throws InputError(file, part, "...") when triangles > Limits().MaxTriangles. Readers call
/// it with the count a header announces, or with the running count as it grows.
CWIO_EXPORT void CheckTriangles(
  const std::string& file, uint64_t triangles, const std::string& part = std::string());
/// Throws std::invalid_argument naming the option when size > Limits().MaxGridSize.
CWIO_EXPORT void CheckGridSize(const std::string& what, uint64_t size);
/// Throws std::invalid_argument naming the option when a side > Limits().MaxImageSize.
CWIO_EXPORT void CheckImageSize(uint64_t width, uint64_t height);

/// A long operation that stopped because cancellation was requested. The CLI maps it to
/// exit code 130 and writes no output.
class CWIO_EXPORT Cancelled : public std::runtime_error
{
public:
  explicit Cancelled(const std::string& what);
};

/// A cancellation token: set from any thread (or a signal handler: it is a lock-free atomic),
/// polled by the kernels between steps.
class CWIO_EXPORT CancelFlag
{
public:
  void Cancel() { this->Flag.store(true, std::memory_order_relaxed); }
  void Reset() { this->Flag.store(false, std::memory_order_relaxed); }
  bool IsCancelled() const { return this->Flag.load(std::memory_order_relaxed); }
  /// Throws Cancelled("WHAT cancelled") when set.
  void Check(const char* what) const
  {
    if (this->IsCancelled())
    {
      Throw(what);
    }
  }
  void Check(const std::string& what) const { this->Check(what.c_str()); }

  [[noreturn]] static void Throw(const char* what);

private:
  std::atomic<bool> Flag{ false };
};

/// The process-wide flag that the CLI's SIGINT handler sets and that the readers, rigging,
/// shape indexing, scissors and the cut poll.
CWIO_EXPORT CancelFlag& GlobalCancel();

/// Process-wide allocator policy for programs that make and drop picture-sized buffers in
/// loops (the occlusion graphs' ID images: 2.8 MB each at 1000x700, one per layer per view).
/// glibc gives memory at the heap's top back to the kernel once a little over twice the last
/// large block is free there, and maps large blocks by themselves, so each new image faults its
/// pages in again: 15% of an expose's CPU on the knee sample (perf), 0.2 s of its 0.65 s of
/// occlusion graphs. This keeps up to `keepBytes` of freed memory for reuse and takes blocks
/// under 32 MB from the heap. Call once at the start of main (the CLI: 1 GiB, it is short-lived;
/// the studio: less, it runs for hours). Does nothing where the C library has no mallopt.
CWIO_EXPORT void KeepFreedMemoryForReuse(std::size_t keepBytes);
/// GlobalCancel().Check(what).
inline void CheckCancelled(const char* what)
{
  GlobalCancel().Check(what);
}
inline void CheckCancelled(const std::string& what)
{
  GlobalCancel().Check(what);
}

} // namespace cw

#endif
