// Cancellation polls of the long kernels (issue 11): a CancelFlag pointer travels in each
// kernel's parameters (null = the process-wide GlobalCancel(), the CLI's Ctrl-C), and the
// kernel polls it at a granularity of ~10 ms of work. Workers of a thread pool call
// CancelRequested (they must not throw) and the calling thread throws after the join; serial
// code calls PollCancel, which throws cw::Cancelled("WHAT cancelled").
//
// Every poll first calls the test hook, when one is set: tests cancel at the k-th poll of a
// phase from another thread (deterministically, without timers).
#ifndef cwCancelPoll_h
#define cwCancelPoll_h

#include "cwResourceLimits.h"

#include <functional>

namespace cw
{

/// flag, or GlobalCancel() when null.
inline const CancelFlag& CancelOf(const CancelFlag* flag)
{
  return flag ? *flag : GlobalCancel();
}

/// The hook sees the poll's phase name and the flag polled; it may block (a test hands over to
/// another thread there) and is called from the pool's worker threads too, so it must be
/// thread-safe. Set it only while no poll can run; an empty function removes it.
using CancelPollHook = std::function<void(const char* what, const CancelFlag& flag)>;
CWIO_EXPORT void SetCancelPollHook(CancelPollHook hook);

/// The hook (if any), then whether flag (null: GlobalCancel()) is set. Never throws.
CWIO_EXPORT bool CancelRequested(const CancelFlag* flag, const char* what);

/// Throws cw::Cancelled("WHAT cancelled") when CancelRequested(flag, what).
inline void PollCancel(const CancelFlag* flag, const char* what)
{
  if (CancelRequested(flag, what))
  {
    CancelFlag::Throw(what);
  }
}

} // namespace cw

#endif
