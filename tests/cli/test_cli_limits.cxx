// The CLI's resource caps and Ctrl-C (issue 11, item 3): a model over --max-triangles or
// --max-file-size is one line naming the file and the cap, exit 3; a malformed cap is exit 2;
// SIGINT during `cutaway rig` on a big generated model exits 130 and writes no rig file.
#include "cwCliRun.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace
{

using cwtest::RunCutaway;

std::string KneeSample()
{
  return std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
}

size_t Lines(const std::string& s)
{
  size_t n = 0;
  for (char c : s)
  {
    n += c == '\n';
  }
  return n;
}

/// An OBJ of `parts` separate UV spheres of rings x segments quads (2 triangles each).
void WriteSpheres(const std::string& path, int parts, int rings, int segments)
{
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  long long base = 1;
  for (int p = 0; p < parts; ++p)
  {
    std::fprintf(f, "o sphere_%d\n", p);
    for (int i = 0; i <= rings; ++i)
    {
      const double t = M_PI * i / rings;
      for (int j = 0; j < segments; ++j)
      {
        const double u = 2 * M_PI * j / segments;
        std::fprintf(f, "v %.6f %.6f %.6f\n", 3.0 * p + std::sin(t) * std::cos(u),
          std::sin(t) * std::sin(u), std::cos(t));
      }
    }
    for (int i = 0; i < rings; ++i)
    {
      for (int j = 0; j < segments; ++j)
      {
        const long long a = base + i * segments + j, b = base + i * segments + (j + 1) % segments;
        const long long c = a + segments, d = b + segments;
        std::fprintf(f, "f %lld %lld %lld\nf %lld %lld %lld\n", a, c, b, b, c, d);
      }
    }
    base += static_cast<long long>(rings + 1) * segments;
  }
  std::fclose(f);
}

} // namespace

TEST(CliLimits, TriangleCapIsOneLineAndExit3)
{
  const auto r = RunCutaway("info " + KneeSample() + " --max-triangles 50000");
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_EQ(Lines(r.Err), 1u) << r.Err;
  EXPECT_NE(r.Err.find("knee-sample.mrml"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("triangle cap of 50000"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("71994"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("--max-triangles"), std::string::npos) << r.Err;
}

TEST(CliLimits, FileSizeCapBeforeTheSubcommandToo)
{
  const auto r = RunCutaway("--max-file-size 1K info " + KneeSample());
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_EQ(Lines(r.Err), 1u) << r.Err;
  EXPECT_NE(r.Err.find(".vtp: file is"), std::string::npos) << r.Err;
  EXPECT_NE(r.Err.find("file size cap of 1.0 KiB"), std::string::npos) << r.Err;
}

TEST(CliLimits, EnvironmentCapAndMalformedCaps)
{
  auto r = RunCutaway("info " + KneeSample());
  EXPECT_EQ(r.Code, 0) << r.Err; // the defaults let the bundled sample through
  const std::string env = "CUTAWAY_MAX_TRIANGLES=100 ";
  {
    // RunCutaway pastes the executable first; an env prefix needs the shell's `env`.
    cwtest::TempDir dir;
    const std::string err = dir.File("err.txt");
    const int status = std::system(
      ("env " + env + CUTAWAY_EXE + " info " + KneeSample() + " >/dev/null 2>" + err).c_str());
    EXPECT_EQ(WEXITSTATUS(status), 3);
    EXPECT_NE(cwtest::ReadText(err).find("triangle cap of 100;"), std::string::npos);
  }
  r = RunCutaway("info " + KneeSample() + " --max-triangles lots");
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_NE(r.Err.find("--max-triangles"), std::string::npos) << r.Err;
}

TEST(CliLimits, SigintStopsRigWithExit130AndNoOutput)
{
  cwtest::TempDir dir;
  const std::string model = dir.File("spheres.obj");
  WriteSpheres(model, 40, 100, 200); // 40 parts of 40k triangles: seconds of rigging
  const std::string out = dir.File("spheres.rig.json");
  // The signal must land after main() installed its handler: a run that was still starting
  // (killed by the signal itself, under a slow sanitizer build) is retried with a longer wait.
  int status = 0;
  double ms = 0;
  for (int delay = 1500; delay <= 6000; delay *= 2)
  {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
      std::freopen("/dev/null", "w", stdout);
      std::freopen(dir.File("err.txt").c_str(), "w", stderr);
      ::execl(CUTAWAY_EXE, CUTAWAY_EXE, "rig", model.c_str(), "-o", out.c_str(), (char*)nullptr);
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    const auto sent = std::chrono::steady_clock::now();
    ::kill(pid, SIGINT);
    ::waitpid(pid, &status, 0);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count();
    if (!WIFSIGNALED(status))
    {
      break;
    }
  }
  RecordProperty("ms_from_sigint_to_exit", std::to_string(ms));
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 130) << cwtest::ReadText(dir.File("err.txt"));
  EXPECT_NE(cwtest::ReadText(dir.File("err.txt")).find("cancelled"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliLimits, ImageCapIsAUsageError)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("r.png");
  const auto r =
    RunCutaway("render " + KneeSample() + " --size 3000x2000 --max-image 1000 -o " + png);
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_NE(r.Err.find("3000x2000 is over the image cap of 1000"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(CliLimits, GridCapReachesTheAlignmentOptions)
{
  // The default alignment grid (64) over a cap of 32: refused with the cap named, exit 3.
  const auto r = RunCutaway("align " + KneeSample() + " " + KneeSample() + " --max-grid 32");
  EXPECT_EQ(r.Code, 3) << r.Err;
  EXPECT_NE(
    r.Err.find("alignment grid size 64 is over the voxel grid cap of 32"), std::string::npos)
    << r.Err;
}
