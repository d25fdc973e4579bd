// The CLI's progress line (issue 19, item 5; app/cutaway/cwProgressLine.h) as a user sees it:
// on a terminal (a pseudo-terminal here) `cutaway rig` of a small generated model shows one line
// rewritten in place that names the part being rigged with a percentage, and erases it at the end;
// -q silences it; a pipe never gets it, so scripts read stderr as before.
#include "cwCliRun.h"
#include "cwModel.h"
#include "cwModelWriter.h"
#include "cwTestUtil.h"

#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <pty.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

namespace
{

/// A small model (a ball inside an open-topped box of three slabs, a rod beside them), so that
/// rigging and exposing it take a moment even unoptimized under the sanitizers: the line's
/// behaviour, not the work, is under test.
std::string SmallModel(const cwtest::TempDir& dir)
{
  std::vector<cw::RawPart> parts;
  auto add = [&parts](const std::string& name, vtkPolyDataAlgorithm* source)
  {
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(source->GetOutputPort());
    triangles->Update();
    cw::RawPart p;
    p.Name = name;
    p.Mesh = triangles->GetOutput();
    parts.push_back(p);
  };
  vtkNew<vtkSphereSource> ball;
  ball->SetRadius(1.0);
  add("ball", ball);
  const double slabs[3][6] = { { -2, 2, -2, 2, -2.2, -1.8 }, { -2.2, -1.8, -2, 2, -2, 2 },
    { 1.8, 2.2, -2, 2, -2, 2 } };
  for (int k = 0; k < 3; ++k)
  {
    vtkNew<vtkCubeSource> slab;
    slab->SetBounds(slabs[k]);
    add("slab" + std::to_string(k), slab);
  }
  vtkNew<vtkCylinderSource> rod;
  rod->SetRadius(0.3);
  rod->SetHeight(6.0);
  rod->SetCenter(4, 0, 0);
  rod->SetResolution(24);
  add("rod", rod);
  const std::string path = dir.File("small.glb");
  cw::WriteModel(cw::BuildModel(parts), path);
  return path;
}

struct TerminalRun
{
  int Code = -1;
  std::string Terminal; ///< what the command wrote to its terminal (stderr)
};

// Runs cutaway with stderr on a raw pseudo-terminal (no newline translation) and stdout into
// outFile, the progress delay at 0 s.
TerminalRun RunOnTerminal(const std::vector<std::string>& args, const std::string& outFile)
{
  TerminalRun run;
  struct termios raw;
  cfmakeraw(&raw);
  int master = -1;
  const pid_t pid = forkpty(&master, nullptr, &raw, nullptr);
  if (pid < 0)
  {
    return run;
  }
  if (pid == 0)
  {
    const int out = ::open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, STDOUT_FILENO);
    ::setenv("CUTAWAY_PROGRESS_AFTER", "0", 1);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(CUTAWAY_EXE));
    for (const std::string& a : args)
    {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    ::execv(CUTAWAY_EXE, argv.data());
    ::_exit(127);
  }
  char buffer[4096];
  for (;;)
  {
    const ssize_t n = ::read(master, buffer, sizeof(buffer));
    if (n > 0)
    {
      run.Terminal.append(buffer, static_cast<size_t>(n));
    }
    else if (n < 0 && errno == EINTR)
    {
      continue;
    }
    else
    {
      break; // EIO: the child closed the terminal
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(master);
  run.Code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

} // namespace

TEST(CliProgress, RigShowsOneLineNamingThePartAndErasesIt)
{
  cwtest::TempDir dir;
  const std::string model = SmallModel(dir);
  const TerminalRun run =
    RunOnTerminal({ "rig", model, "-o", dir.File("rig.json") }, dir.File("out.txt"));
  ASSERT_EQ(run.Code, 0) << run.Terminal;
  const std::string& t = run.Terminal;
  EXPECT_NE(t.find("\rcutaway rig: rigging "), std::string::npos) << t;
  EXPECT_NE(t.find("100%"), std::string::npos) << t;
  EXPECT_EQ(t.find('\n'), std::string::npos) << "the line is rewritten in place: " << t;
  // It ends erased: the last segment between carriage returns is blank.
  ASSERT_GE(t.size(), 2u);
  ASSERT_EQ(t.back(), '\r');
  const size_t previous = t.rfind('\r', t.size() - 2);
  ASSERT_NE(previous, std::string::npos);
  const std::string last = t.substr(previous + 1, t.size() - previous - 2);
  EXPECT_FALSE(last.empty());
  EXPECT_EQ(last.find_first_not_of(' '), std::string::npos) << "'" << last << "'";
  // The table still went to stdout.
  EXPECT_NE(cwtest::ReadText(dir.File("out.txt")).find("parts rigged"), std::string::npos);
}

TEST(CliProgress, QuietOrAPipeGetsNoProgressLine)
{
  cwtest::TempDir dir;
  const std::string model = SmallModel(dir);
  const TerminalRun quiet =
    RunOnTerminal({ "-q", "rig", model, "-o", dir.File("rig.json") }, dir.File("out.txt"));
  ASSERT_EQ(quiet.Code, 0) << quiet.Terminal;
  EXPECT_EQ(quiet.Terminal.find("cutaway rig:"), std::string::npos) << quiet.Terminal;
  const auto piped = cwtest::RunCommand("env CUTAWAY_PROGRESS_AFTER=0 " + std::string(CUTAWAY_EXE) +
    " rig " + model + " -o " + dir.File("rig2.json"));
  ASSERT_EQ(piped.Code, 0) << piped.Err;
  EXPECT_EQ(piped.Err.find('\r'), std::string::npos) << piped.Err;
  EXPECT_EQ(cwtest::ReadText(dir.File("rig.json")), cwtest::ReadText(dir.File("rig2.json")));
}

TEST(CliProgress, ExposeNamesItsStepsTheViewsAndThenClears)
{
  cwtest::TempDir dir;
  const std::string model = SmallModel(dir);
  const TerminalRun run = RunOnTerminal(
    { "expose", model, "--target", "ball", "--size", "256x256", "-o", dir.File("e.png") },
    dir.File("out.txt"));
  ASSERT_EQ(run.Code, 0) << run.Terminal;
  const std::string& t = run.Terminal;
  EXPECT_NE(t.find("cutaway expose: rigging "), std::string::npos) << t;
  EXPECT_NE(t.find("cutaway expose: occlusion graph of view "), std::string::npos) << t;
  EXPECT_NE(t.find("/14)"), std::string::npos) << "14 candidate views, counted: " << t;
  ASSERT_EQ(t.back(), '\r') << "erased before the summary";
  const std::string out = cwtest::ReadText(dir.File("out.txt"));
  EXPECT_EQ(out.rfind("view ", 0), 0u) << out;
}

namespace
{
/// Whether the terminal output ends erased: its last segment between carriage returns blank.
bool EndsErased(const std::string& t)
{
  if (t.size() < 2 || t.back() != '\r')
  {
    return false;
  }
  const size_t previous = t.rfind('\r', t.size() - 2);
  if (previous == std::string::npos)
  {
    return false;
  }
  const std::string last = t.substr(previous + 1, t.size() - previous - 2);
  return !last.empty() && last.find_first_not_of(' ') == std::string::npos;
}
} // namespace

TEST(CliProgress, CutNamesEachPartItCutsAndErasesTheLine)
{
  cwtest::TempDir dir;
  const std::string model = SmallModel(dir);
  const std::string rig = dir.File("rig.json");
  const auto rigged = cwtest::RunCutaway("rig " + model + " -o " + rig);
  ASSERT_EQ(rigged.Code, 0) << rigged.Err;
  const TerminalRun run = RunOnTerminal({ "cut", model, "--rig", rig, "--cut", "slab0:0,0.5",
                                          "--cut", "rod:0.2,0.6", "--export", dir.File("cut") },
    dir.File("out.txt"));
  ASSERT_EQ(run.Code, 0) << run.Terminal;
  const std::string& t = run.Terminal;
  EXPECT_NE(t.find("\rcutaway cut: cutting slab0"), std::string::npos) << t;
  EXPECT_NE(t.find("\rcutaway cut: cutting rod"), std::string::npos) << t;
  EXPECT_NE(t.find(" 50%"), std::string::npos) << "one of two cuts done: " << t;
  EXPECT_NE(t.find("100%"), std::string::npos) << t;
  EXPECT_EQ(t.find('\n'), std::string::npos) << "the line is rewritten in place: " << t;
  EXPECT_TRUE(EndsErased(t)) << t;
  const std::string out = cwtest::ReadText(dir.File("out.txt"));
  EXPECT_NE(out.find("cut slab0"), std::string::npos) << out;
  EXPECT_NE(out.find("cut rod"), std::string::npos) << out;
  // -q: no line, the same cut.
  const TerminalRun quiet = RunOnTerminal(
    { "-q", "cut", model, "--rig", rig, "--cut", "slab0:0,0.5", "--export", dir.File("cut2") },
    dir.File("out2.txt"));
  ASSERT_EQ(quiet.Code, 0) << quiet.Terminal;
  EXPECT_EQ(quiet.Terminal.find("cutaway cut:"), std::string::npos) << quiet.Terminal;
}

TEST(CliProgress, AlignNamesItsStagesAndErasesTheLine)
{
  cwtest::TempDir dir;
  const std::string model = SmallModel(dir);
  const TerminalRun run = RunOnTerminal(
    { "align", model, "--box", "0,0,0,4,4,4", "--bandwidth", "4", "--json" }, dir.File("out.txt"));
  ASSERT_EQ(run.Code, 0) << run.Terminal;
  const std::string& t = run.Terminal;
  for (const char* step :
    { "\rcutaway align: rasterizing the source", "\rcutaway align: correlating rotations",
      "\rcutaway align: refining rotation 1/", "\rcutaway align: surface ICP" })
  {
    EXPECT_NE(t.find(step), std::string::npos) << step << " in " << t;
  }
  EXPECT_NE(t.find("100%"), std::string::npos) << t;
  EXPECT_EQ(t.find('\n'), std::string::npos) << "the line is rewritten in place: " << t;
  EXPECT_TRUE(EndsErased(t)) << t;
  // The JSON report still went to stdout, whole.
  const std::string out = cwtest::ReadText(dir.File("out.txt"));
  EXPECT_EQ(out.rfind("{", 0), 0u) << out;
  EXPECT_NE(out.find("\"matrix\""), std::string::npos) << out;
}
