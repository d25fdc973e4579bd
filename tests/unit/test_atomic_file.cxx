// Crash-safe saves (issue 11, item 4): a write that fails part-way — a full disk simulated by
// the test hook, or a real kernel refusal through RLIMIT_FSIZE — leaves the old file
// byte-identical, no temporary file behind, and an error naming the file and the reason.
#include "cwAtomicFile.h"
#include "cwPipeline.h"
#include "cwTestUtil.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>

#include <sys/resource.h>

namespace
{

int FilesIn(const std::filesystem::path& dir)
{
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    (void)e;
    ++n;
  }
  return n;
}

std::string ErrorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const cw::WriteError& e)
  {
    return e.what();
  }
  return std::string();
}

/// Clears the hook whatever happens.
struct FaultGuard
{
  FaultGuard(int error, const std::string& part) { cw::SetWriteFaultForTesting(error, part); }
  ~FaultGuard() { cw::SetWriteFaultForTesting(0); }
};

} // namespace

TEST(AtomicFile, SimulatedFullDiskKeepsTheOldFileAndSaysWhy)
{
  cwtest::TempDir dir;
  const std::string path = dir.File("pipeline.json");
  const std::string old = std::string(3000, 'o');
  cw::AtomicWriteBytes(path, old);
  {
    FaultGuard fault(ENOSPC, "pipeline.json");
    const std::string why = ErrorOf([&]() { cw::AtomicWriteBytes(path, std::string(5000, 'n')); });
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_NE(why.find(std::strerror(ENOSPC)), std::string::npos) << why;
    // The same through the library's own writers.
    cw::Pipeline p;
    p.Model = "/nowhere/model.glb";
    EXPECT_THROW(cw::WritePipeline(p, path), cw::WriteError);
    // Writes elsewhere go through.
    EXPECT_NO_THROW(cw::AtomicWriteBytes(dir.File("other.json"), "x"));
  }
  EXPECT_EQ(cwtest::ReadText(path), old);
  EXPECT_EQ(FilesIn(dir.Path), 2); // no temporary file left
  // Cleared: the write goes through.
  cw::AtomicWriteBytes(path, "new");
  EXPECT_EQ(cwtest::ReadText(path), "new");
}

TEST(AtomicFile, KernelRefusalKeepsTheOldFile)
{
  // RLIMIT_FSIZE: the kernel refuses to grow a file past the limit (EFBIG; SIGXFSZ ignored),
  // a real failure part-way through write(2), as a full disk gives.
  cwtest::TempDir dir;
  const std::string path = dir.File("rig.json");
  const std::string old = std::string(1000, 'o');
  cw::AtomicWriteBytes(path, old);
  rlimit saved;
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string why = ErrorOf([&]() { cw::AtomicWriteBytes(path, std::string(20000, 'n')); });
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previous);
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find(std::strerror(EFBIG)), std::string::npos) << why;
  EXPECT_EQ(cwtest::ReadText(path), old);
  EXPECT_EQ(FilesIn(dir.Path), 1);
}
