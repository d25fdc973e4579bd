// Cancelling an Expose from another thread in each of its phases (issue 11): the fragment
// rasterization, the occlusion graph, the view rays, the contacts, the inset solve, the cut and
// the controller's own per-view / per-round polls. The cancel lands at the k-th poll of a phase
// (a poll hook hands over to the cancelling thread and waits for it), never by a timer. Each
// cancelled run must throw cw::Cancelled naming the phase at that very poll or within one poll
// per worker thread, leave the model untouched, and the same session must then give exactly
// the uncancelled result. A null flag is cw::GlobalCancel(), the CLI's Ctrl-C (exit 130).
#include "cwCancelPoll.h"
#include "cwExpose.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwRigModel.h"

#include <gtest/gtest.h>

#include <vtkPolyData.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace
{

// The unoptimized ASan + UBSan stage cancels at the middle poll of each phase only, on smaller
// images: the same checks in a few seconds there.
#ifdef NDEBUG
constexpr bool Full = true;
constexpr int Pixels = 160;
#else
constexpr bool Full = false;
constexpr int Pixels = 96;
#endif

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
const std::string Camera =
  std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json";
const std::string Target = "Model_83_femoral_cartilage";

/// Sum of every point coordinate weighted by its index, and the cell count, of every part.
double Checksum(vtkPartitionedDataSetCollection* model)
{
  double sum = 0.0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    vtkPolyData* m = cw::GetPartMesh(model, i);
    if (!m)
    {
      continue;
    }
    sum += 1e3 * m->GetNumberOfCells();
    for (vtkIdType k = 0; k < m->GetNumberOfPoints(); ++k)
    {
      double p[3];
      m->GetPoint(k, p);
      sum += (p[0] + 2.0 * p[1] + 3.0 * p[2]) * static_cast<double>(k % 97 + 1);
    }
  }
  return sum;
}

class ExposeCancel : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    vtkSmartPointer<vtkPartitionedDataSetCollection> model = cw::ReadModel(Knee);
    Model = model;
    Model->Register(nullptr);
    Rig = new cw::Rig(cw::RigModel(Model, "knee-sample"));
    Rig->Views.push_back({ "anterolateral", cw::ReadCamera(Camera) });
    TargetIndex = cw::FindPart(Model, Target);
  }
  static void TearDownTestSuite()
  {
    delete Rig;
    Model->UnRegister(nullptr);
  }
  void TearDown() override { cw::SetCancelPollHook({}); }

  static cwcli::ExposeOptions Options(const cw::CancelFlag* flag)
  {
    cwcli::ExposeOptions o;
    o.Width = o.Height = Pixels;   // small: the phases, not the quality, are under test
    o.CutModel.Interactive = true; // the exact cut's own cancel is tested in test_cutting
    o.Cancel = flag;
    return o;
  }

  static vtkPartitionedDataSetCollection* Model;
  static cw::Rig* Rig;
  static int TargetIndex;
};
vtkPartitionedDataSetCollection* ExposeCancel::Model = nullptr;
cw::Rig* ExposeCancel::Rig = nullptr;
int ExposeCancel::TargetIndex = -1;

/// Cancels flag from this (the test's) thread when the worker reaches poll k of phase.
struct Canceller
{
  std::string Phase;
  int K = 1;
  std::atomic<int> Seen{ 0 }, PollsAfter{ 0 };
  std::atomic<bool> Done{ false };
  std::mutex M;
  std::condition_variable Cv;
  bool Reached = false, Cancelled = false;
  std::chrono::steady_clock::time_point CancelledAt;

  void Install()
  {
    cw::SetCancelPollHook(
      [this](const char* what, const cw::CancelFlag& flag)
      {
        if (this->Done.load())
        {
          ++this->PollsAfter;
          return;
        }
        if (this->Phase != what || ++this->Seen != this->K)
        {
          return;
        }
        std::unique_lock<std::mutex> lock(this->M);
        this->Reached = true;
        this->Cv.notify_all();
        this->Cv.wait(lock, [this]() { return this->Cancelled; });
        this->Done = true;
        (void)flag;
      });
  }
  /// Waits for the worker's k-th poll, then sets flag (from this thread) and releases it.
  bool CancelWhenReached(cw::CancelFlag& flag, std::thread& worker)
  {
    std::unique_lock<std::mutex> lock(this->M);
    const bool reached =
      this->Cv.wait_for(lock, std::chrono::seconds(60), [this]() { return this->Reached; });
    this->CancelledAt = std::chrono::steady_clock::now();
    flag.Cancel();
    this->Cancelled = true;
    this->Cv.notify_all();
    lock.unlock();
    worker.join();
    return reached;
  }
};

TEST_F(ExposeCancel, EveryPhasePollsAndCancelsAtTheKthPoll)
{
  ASSERT_GE(TargetIndex, 0);
  const double before = Checksum(Model);

  // The uncancelled run: the polls of each phase, and the result to compare with.
  std::mutex m;
  std::map<std::string, int> polls;
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag&)
    {
      std::lock_guard<std::mutex> lock(m);
      ++polls[what];
    });
  cw::CancelFlag unused;
  const cwcli::ExposeResult reference =
    cwcli::ExposeSession(Model, *Rig, Options(&unused)).Expose({ TargetIndex });
  cw::SetCancelPollHook({});
  ASSERT_GE(reference.View, 0);
  for (const char* phase :
    { "expose", "fragments", "occlusion graph", "view rays", "contacts", "inset solve", "cut" })
  {
    EXPECT_GT(polls[phase], 0) << phase << " is never polled";
  }

  for (const auto& [phase, count] : polls)
  {
    // The middle and (Release) the last poll, the verification's for the fragments.
    std::vector<int> ks = { (count + 1) / 2 };
    if (Full && count > ks[0])
    {
      ks.push_back(count);
    }
    for (int k : ks)
    {
      SCOPED_TRACE(phase + " poll " + std::to_string(k) + " of " + std::to_string(count));
      cw::CancelFlag flag;
      std::unique_ptr<cwcli::ExposeSession> session; // made in the worker: its setup polls
      Canceller c;
      c.Phase = phase;
      c.K = k;
      c.Install();
      std::string error;
      bool finished = false;
      std::chrono::steady_clock::time_point thrown;
      std::thread worker(
        [&]()
        {
          try
          {
            session = std::make_unique<cwcli::ExposeSession>(Model, *Rig, Options(&flag));
            session->Expose({ TargetIndex });
            finished = true;
          }
          catch (const cw::Cancelled& e)
          {
            thrown = std::chrono::steady_clock::now();
            error = e.what();
          }
        });
      ASSERT_TRUE(c.CancelWhenReached(flag, worker));
      cw::SetCancelPollHook({});
      EXPECT_FALSE(finished);
      EXPECT_EQ(error, phase + " cancelled");
      // Prompt: at most one more poll per rasterization worker after the cancelling one.
      EXPECT_LE(c.PollsAfter.load(), static_cast<int>(std::thread::hardware_concurrency()) + 1);
      if (!finished)
      {
        std::printf("%s poll %d/%d: thrown %.2f ms after Cancel()\n", phase.c_str(), k, count,
          std::chrono::duration<double, std::milli>(thrown - c.CancelledAt).count());
      }
      EXPECT_EQ(Checksum(Model), before) << "the model changed";
      // Nothing half-done is kept: the same session, uncancelled, gives the reference result.
      if (k < count && session)
      {
        flag.Reset();
        const cwcli::ExposeResult again = session->Expose({ TargetIndex });
        EXPECT_EQ(again.View, reference.View);
        EXPECT_EQ(again.Visibility, reference.Visibility);
        EXPECT_EQ(again.Cut.Removed, reference.Cut.Removed);
        ASSERT_EQ(again.Solution.Final.Cuts.size(), reference.Solution.Final.Cuts.size());
        for (size_t i = 0; i < again.Solution.Final.Cuts.size(); ++i)
        {
          EXPECT_EQ(again.Solution.Final.Cuts[i].Open, reference.Solution.Final.Cuts[i].Open);
          const cw::ParameterRange &a = again.Solution.Final.Cuts[i].Range,
                                   &b = reference.Solution.Final.Cuts[i].Range;
          EXPECT_EQ(std::vector<double>({ a.U0, a.U1, a.V0, a.V1, a.W0, a.W1 }),
            std::vector<double>({ b.U0, b.U1, b.V0, b.V1, b.W0, b.W1 }))
            << "part " << i;
          EXPECT_EQ(again.Solution.Final.Cuts[i].Removed, reference.Solution.Final.Cuts[i].Removed);
        }
      }
    }
  }
}

TEST_F(ExposeCancel, NullFlagIsTheGlobalCancelOfCtrlC)
{
  cwcli::ExposeSession session(Model, *Rig, Options(nullptr));
  Canceller c;
  c.Phase = "occlusion graph";
  c.Install();
  std::string error;
  std::thread worker(
    [&]()
    {
      try
      {
        session.Expose({ TargetIndex });
      }
      catch (const cw::Cancelled& e)
      {
        error = e.what();
      }
    });
  ASSERT_TRUE(c.CancelWhenReached(cw::GlobalCancel(), worker));
  cw::GlobalCancel().Reset();
  EXPECT_EQ(error, "occlusion graph cancelled");
}

TEST_F(ExposeCancel, PrepareCancelledStaysUnpreparedAndPreparesAgain)
{
  cw::CancelFlag flag;
  cwcli::ExposeSession session(Model, *Rig, Options(&flag));
  Canceller c;
  c.Phase = "view rays";
  c.Install();
  bool threw = false;
  std::thread worker(
    [&]()
    {
      try
      {
        session.Prepare();
      }
      catch (const cw::Cancelled&)
      {
        threw = true;
      }
    });
  ASSERT_TRUE(c.CancelWhenReached(flag, worker));
  cw::SetCancelPollHook({});
  EXPECT_TRUE(threw);
  flag.Reset();
  session.Prepare();
  ASSERT_FALSE(session.Views().empty());
  EXPECT_FALSE(session.Views()[0].Rays.empty());
  EXPECT_FALSE(session.Views()[0].Graph.Layers.empty());
}

} // namespace
