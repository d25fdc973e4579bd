// Crash-safe saves: write to a temporary file beside the target, then rename over it, so a
// reader never sees a half-written file and a failed save leaves the old file intact.
#ifndef cwAtomicFile_h
#define cwAtomicFile_h

#include "cwio_export.h"

#include <functional>
#include <stdexcept>
#include <string>

namespace cw
{

/// A file that could not be written (no space, no permission, bad folder, ...).
class CWIO_EXPORT WriteError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Calls write(tmpPath) to fill a temporary file in path's folder, then renames it to path.
/// write returns false (or throws) on failure; the temporary file is then removed and
/// WriteError is thrown. The target is never left partially written.
CWIO_EXPORT void AtomicWrite(
  const std::string& path, const std::function<bool(const std::string& tmpPath)>& write);

/// AtomicWrite of an in-memory buffer: POSIX write(2) calls, fsync(2) before the rename, and
/// the system's reason in the error ("path: cannot write: No space left on device").
CWIO_EXPORT void AtomicWriteBytes(const std::string& path, const std::string& bytes);

/// Test hook: simulate a failing device. While set, every atomic write whose target path
/// contains pathPart fails as the kernel would with errno error (ENOSPC: disk full) — after
/// half of the bytes reached the temporary file, which is then removed as on a real failure.
/// error 0 clears the hook. Thread-safe; for tests only.
CWIO_EXPORT void SetWriteFaultForTesting(int error, const std::string& pathPart = std::string());

} // namespace cw

#endif
