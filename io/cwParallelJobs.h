// A small pool of std::threads for independent jobs (issue 7: the knee atlas's 47 files read,
// its parts validated and their normals computed on both cores). Used by the scene and folder
// readers, ReadModel's validation and the renderers' per-part preprocessing.
//
// RunJobs(n, threads, cancel, what, job) calls job(i) once for each i in [0, n) on up to
// `threads` threads, the calling thread one of them (so threads == 1 is a plain loop on the
// caller). Each job writes only its own slot of the caller's result vectors, so the results are
// in job order whatever thread ran them. A job that throws is kept; jobs after it (by index)
// that have not started are skipped, earlier ones still run, and after the join the lowest
// index's exception is rethrown: the error a serial loop would have thrown, naming the same file.
// Between jobs every thread polls `cancel` (null: GlobalCancel()) with cw::CancelRequested
// (phase `what`); a set flag stops the pool and Cancelled("WHAT cancelled") is thrown after the
// join.
#ifndef cwParallelJobs_h
#define cwParallelJobs_h

#include "cwCancelPoll.h"
#include "cwio_export.h"

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

namespace cw
{

/// Makes VTK's lazily built global state (the object-factory registry) before worker threads
/// create VTK objects. VTK 9.1 builds the registry on the first vtkObject::New without a lock:
/// two threads making their first VTK objects at once each build one and one is lost (80
/// bytes, LeakSanitizer's report in CI's sanitizer stage; a data race besides). Code that
/// starts threads which make VTK objects calls this first, on the starting thread. Cheap after
/// the first call.
CWIO_EXPORT void PrepareVtkForThreads();

/// The threads used for `jobs` jobs when asked for `requested` (0: the machine's cores, at most
/// 4: reading is memory- and parse-bound, more threads only add peak memory).
inline unsigned JobThreads(unsigned requested, std::size_t jobs)
{
  unsigned t = requested;
  if (t == 0)
  {
    t = std::min(4u, std::max(1u, std::thread::hardware_concurrency()));
  }
  return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(t, jobs)));
}

inline void RunJobs(std::size_t n, unsigned threads, const CancelFlag* cancel, const char* what,
  const std::function<void(std::size_t)>& job)
{
  if (n == 0)
  {
    return;
  }
  threads = JobThreads(threads, n);
  if (threads > 1)
  {
    PrepareVtkForThreads();
  }
  std::atomic<std::size_t> next{ 0 };
  std::atomic<bool> stop{ false };
  std::mutex m;
  std::size_t failedAt = std::numeric_limits<std::size_t>::max(); // guarded by m
  std::exception_ptr failure;                                     // guarded by m
  std::atomic<std::size_t> lowestFailure{ std::numeric_limits<std::size_t>::max() };
  auto work = [&]()
  {
    for (;;)
    {
      if (stop.load(std::memory_order_relaxed) || CancelRequested(cancel, what))
      {
        stop.store(true, std::memory_order_relaxed);
        return;
      }
      const std::size_t i = next.fetch_add(1);
      if (i >= n || i > lowestFailure.load())
      {
        return;
      }
      try
      {
        job(i);
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(m);
        if (i < failedAt)
        {
          failedAt = i;
          failure = std::current_exception();
          lowestFailure.store(i);
        }
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  try
  {
    for (unsigned t = 1; t < threads; ++t)
    {
      pool.emplace_back(work);
    }
  }
  catch (...)
  {
    // No thread to be had (resource exhaustion): the caller's thread does the rest alone.
  }
  work();
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (stop.load())
  {
    CancelFlag::Throw(what);
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

} // namespace cw

#endif
