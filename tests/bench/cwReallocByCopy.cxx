// realloc() for the leak check's soak (`./dev leakcheck`, tests/leak/README.md), linked into
// soak_studio only.
//
// Why: heaptrack 1.4 (Debian 12) books a realloc() after the real one returns (its preload's
// realloc calls the C library's, then records "free old, malloc new"), while it books a free()
// before the real free. When a realloc moves a block, the old block is back in the heap before
// it is booked as freed; another thread's malloc() can get that address and be booked first, so
// the analysis sees two live allocations at one address and reports the first (the realloc's
// old block) as leaked. Every few runs of the soak, a few hundred bytes to a few KB "leaked"
// from vtkAOSDataArrayTemplate::ReallocateTuples on a worker thread (the level of detail's
// vtkQuadricClustering, the exact cut), never with the array object that owns them; on CI's
// machine it happened in three runs of three. heaptrack upstream later closed this race by
// running the realloc under its lock (heaptrack_realloc_locked); Debian 12 has not got it.
//
// With CUTAWAY_REALLOC_BY_COPY=1 in the environment, realloc() here is malloc + copy + free: a
// malloc is booked while its block is held and a free before its block is released, so no
// address can be booked twice. A definition in the executable comes before LD_PRELOAD's in the
// dynamic linker's search order, so VTK's, Qt's and Mesa's calls come here; malloc and free
// below are heaptrack's. Without the variable it forwards to the next realloc (heaptrack's or
// the C library's). Not under the sanitizers, which own the allocator.
#if defined(__SANITIZE_ADDRESS__)
#define CW_HAVE_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CW_HAVE_SANITIZER 1
#endif
#endif

#ifndef CW_HAVE_SANITIZER
#include <atomic>
#include <cstdlib>
#include <cstring>

#include <dlfcn.h>
#include <malloc.h>

namespace
{
using ReallocFunction = void* (*)(void*, size_t);

// 0 not read yet, 1 forward, 2 by copy. getenv allocates nothing, so it is safe here.
std::atomic<int> Mode{ 0 };
std::atomic<ReallocFunction> NextRealloc{ nullptr };

bool ByCopy()
{
  int mode = Mode.load(std::memory_order_relaxed);
  if (mode == 0)
  {
    const char* value = std::getenv("CUTAWAY_REALLOC_BY_COPY");
    mode = (value && value[0] == '1') ? 2 : 1;
    Mode.store(mode, std::memory_order_relaxed);
  }
  return mode == 2;
}
}

extern "C" void* realloc(void* block, size_t size) noexcept
{
  if (!ByCopy())
  {
    ReallocFunction next = NextRealloc.load(std::memory_order_acquire);
    if (!next)
    {
      next = reinterpret_cast<ReallocFunction>(dlsym(RTLD_NEXT, "realloc"));
      NextRealloc.store(next, std::memory_order_release);
    }
    return next(block, size);
  }
  if (!block)
  {
    return std::malloc(size);
  }
  if (size == 0) // glibc's realloc(p, 0) frees p and returns a null pointer
  {
    std::free(block);
    return nullptr;
  }
  const size_t held = malloc_usable_size(block);
  if (size <= held)
  {
    return block; // fits where it is: nothing moves, nothing to book
  }
  void* moved = std::malloc(size);
  if (!moved)
  {
    return nullptr; // the old block stays valid, as realloc promises
  }
  std::memcpy(moved, block, held);
  std::free(block);
  return moved;
}
#endif
