// Cancelling the modeling aligner (cw::AlignOptimal, issue 11) from another thread: a poll
// hook hands over to the test's thread at the k-th poll (the first, the middle and the last:
// the grids, a refinement step of 6 rotations, an ICP iteration), which sets the flag. The
// aligner must throw cw::Cancelled("align cancelled") at that poll, and the same call
// uncancelled gives the uncancelled result (the aligner keeps no state). A null flag is
// cw::GlobalCancel(), the CLI's Ctrl-C.
#include "cwAlignmentTestShapes.h"
#include "cwCancelPoll.h"
#include "cwOptimalAlignment.h"
#include "cwSo3Correlation.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace
{

cw::AlignmentParameters Parameters(const cw::CancelFlag* flag)
{
  cw::AlignmentParameters p; // the unit test's small grid (test_alignment.cxx)
  p.GridSize = 32;
  p.Bandwidth = 8;
  p.Candidates = 4;
  p.IcpSamples = 1000;
  p.Cancel = flag;
  return p;
}

struct Shapes
{
  cw::SurfaceMesh Source = cwtest::BumpyIcosphere(3);
  cw::SurfaceMesh Target = cwtest::Transformed(
    Source, { cw::EulerZyzMatrix(0.7, 1.1, -2.3), 1.3, { 0.5, -1.0, 2.0 }, false });
};

/// Runs AlignOptimal in a worker; at its k-th "align" poll this thread sets flag.
std::string CancelAt(int k, cw::CancelFlag& flag, const Shapes& s, int* pollsAfter)
{
  std::mutex m;
  std::condition_variable cv;
  bool reached = false, cancelled = false;
  std::atomic<int> seen(0), after(0);
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag&)
    {
      if (std::string(what) != "align")
      {
        return;
      }
      if (++seen != k)
      {
        after += seen > k;
        return;
      }
      std::unique_lock<std::mutex> lock(m);
      reached = true;
      cv.notify_all();
      cv.wait(lock, [&]() { return cancelled; });
    });
  std::string error = "finished";
  std::thread worker(
    [&]()
    {
      try
      {
        cw::AlignOptimal(
          s.Source, s.Target, Parameters(&flag == &cw::GlobalCancel() ? nullptr : &flag));
      }
      catch (const cw::Cancelled& e)
      {
        error = e.what();
      }
    });
  {
    std::unique_lock<std::mutex> lock(m);
    cv.wait_for(lock, std::chrono::seconds(60), [&]() { return reached; });
    flag.Cancel();
    cancelled = true;
    cv.notify_all();
  }
  worker.join();
  cw::SetCancelPollHook({});
  *pollsAfter = after;
  return error;
}

TEST(AlignCancel, CancelsAtTheKthPollAndAlignsTheSameAfterwards)
{
  const Shapes s;
  std::atomic<int> polls(0);
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag&) { polls += std::string(what) == "align"; });
  cw::CancelFlag unused;
  const cw::AlignmentResult reference = cw::AlignOptimal(s.Source, s.Target, Parameters(&unused));
  cw::SetCancelPollHook({});
  // Grids, harmonics, correlations, refinement steps and ICP iterations: dozens of polls.
  ASSERT_GT(polls.load(), 20);
  std::printf("%d polls in an uncancelled alignment\n", polls.load());
  for (int k : { 1, (polls.load() + 1) / 2, polls.load() })
  {
    SCOPED_TRACE("poll " + std::to_string(k) + " of " + std::to_string(polls.load()));
    cw::CancelFlag flag;
    int after = -1;
    EXPECT_EQ(CancelAt(k, flag, s, &after), "align cancelled");
    EXPECT_EQ(after, 0) << "thrown at the poll that saw the flag";
  }
  const cw::AlignmentResult again = cw::AlignOptimal(s.Source, s.Target, Parameters(&unused));
  EXPECT_EQ(again.Matrix, reference.Matrix);
  EXPECT_EQ(again.Distance, reference.Distance);
}

TEST(AlignCancel, NullFlagIsTheGlobalCancelOfCtrlC)
{
  const Shapes s;
  int after = -1;
  EXPECT_EQ(CancelAt(5, cw::GlobalCancel(), s, &after), "align cancelled");
  cw::GlobalCancel().Reset();
}

} // namespace
