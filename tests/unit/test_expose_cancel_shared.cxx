// The cancel granularity of Expose on a real model (issue 11, label shared): the 115-part
// 2CylinderEngine, rigged, exposed from its candidate views at 512 x 512 with exact cuts. A
// hook records every poll; the longest stretch of work before a poll, per phase, is the
// worst-case latency of a Cancel there (printed and recorded as test properties; no timed
// assertions). Then a cancel from another thread at the middle poll of the exact cuts.
#include "cwCancelPoll.h"
#include "cwExpose.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwRigModel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace
{

const std::string Engine =
  std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

using Clock = std::chrono::steady_clock;

TEST(ExposeCancelEngine, EveryPhasePollsOftenAndACancelMidCutReturns)
{
  if (!std::filesystem::exists(Engine))
  {
    GTEST_SKIP() << Engine << " is absent (Debian's assimp-testmodels)";
  }
  vtkSmartPointer<vtkPartitionedDataSetCollection> model = cw::ReadModel(Engine);
  const cw::Rig rig = cw::RigModel(model, "engine");

  std::mutex m;
  std::map<std::string, double> longest; // ms of work before a poll, per phase
  std::map<std::string, int> polls;
  std::map<std::string, std::string> longestAfter; // the poll before the longest stretch
  std::string previous = "start";
  Clock::time_point last = Clock::now();
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag&)
    {
      std::lock_guard<std::mutex> lock(m);
      const Clock::time_point now = Clock::now();
      double& l = longest[what];
      const double ms = std::chrono::duration<double, std::milli>(now - last).count();
      if (ms > l)
      {
        l = ms;
        longestAfter[what] = previous;
      }
      ++polls[what];
      last = now;
      previous = what;
    });
  cw::CancelFlag flag;
  cwcli::ExposeOptions options;
  options.Cancel = &flag;
  int target = -1;
  cwcli::ExposeResult reference;
  {
    cwcli::ExposeSession session(model, rig, options);
    session.Prepare();
    const cw::OcclusionGraph& g = session.Views().at(0).Graph;
    size_t most = 0;
    for (int p = 0; p < g.NumberOfParts(); ++p)
    {
      const size_t a = g.Ancestors(p).size();
      if (a > most && g.AlonePixels[p] >= 2000) // deep and large enough to see
      {
        most = a;
        target = p;
      }
    }
    ASSERT_GE(target, 0);
    last = Clock::now();
    reference = session.Expose({ target });
  }
  cw::SetCancelPollHook({});
  ASSERT_GE(reference.View, 0);
  for (const auto& [phase, ms] : longest)
  {
    std::printf("%-16s %6d polls, longest work before a poll %8.2f ms (after a %s poll)\n",
      phase.c_str(), polls[phase], ms, longestAfter[phase].c_str());
    ::testing::Test::RecordProperty("longest_ms_" + phase, std::to_string(ms));
  }
  for (const char* phase :
    { "expose", "fragments", "occlusion graph", "view rays", "contacts", "inset solve", "cut" })
  {
    EXPECT_GT(polls[phase], 0) << phase;
  }

  // Cancel from this thread at the middle poll of the cuts ("cut" per part; CutPart polls
  // the same flag inside the corefinement).
  const int k = (polls["cut"] + 1) / 2;
  int seen = 0;
  bool reached = false, cancelled = false;
  std::condition_variable cv;
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag&)
    {
      if (std::string(what) != "cut")
      {
        return;
      }
      std::unique_lock<std::mutex> lock(m);
      if (++seen != k)
      {
        return;
      }
      reached = true;
      cv.notify_all();
      cv.wait(lock, [&]() { return cancelled; });
    });
  std::string error;
  Clock::time_point thrown;
  std::thread worker(
    [&]()
    {
      try
      {
        cwcli::ExposeSession(model, rig, options).Expose({ target });
      }
      catch (const cw::Cancelled& e)
      {
        thrown = Clock::now();
        error = e.what();
      }
    });
  Clock::time_point cancelledAt;
  {
    std::unique_lock<std::mutex> lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::minutes(5), [&]() { return reached; }));
    cancelledAt = Clock::now();
    flag.Cancel();
    cancelled = true;
    cv.notify_all();
  }
  worker.join();
  cw::SetCancelPollHook({});
  EXPECT_EQ(error, "cut cancelled");
  std::printf("cancel at cut poll %d: thrown %.2f ms later\n", k,
    std::chrono::duration<double, std::milli>(thrown - cancelledAt).count());
}

} // namespace
