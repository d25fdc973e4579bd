// Issue 7: `cutaway-studio` without a display. --help and --version answer (exit 0) and usage
// errors are exit 2, all before any GUI starts; opening a model with no display (DISPLAY unset,
// or naming a server that is not there) is a one-line reason and exit 5, the documented "no
// display" code, not Qt's abort ("could not connect to display", "no Qt platform plugin could
// be initialized", SIGABRT). --screenshot still works with DISPLAY unset (a private Xvfb).
#include "cwCliRun.h"

#include <filesystem>

namespace
{

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";

/// `cutaway-studio ARGS` with no display of any kind, and its settings in dir.
cwtest::CliResult RunStudio(
  const cwtest::TempDir& dir, const std::string& args, const std::string& env = "")
{
  return cwtest::RunCommand(
    "env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM XDG_CONFIG_HOME=" + dir.File("config") +
    " CUTAWAY_STUDIO_AUTOSAVE_DIR=" + dir.File("autosave") + " " + env + " " + CUTAWAY_STUDIO_EXE +
    " " + args);
}

/// Nothing of Qt's failed platform start.
void ExpectNoQtAbort(const cwtest::CliResult& r)
{
  EXPECT_EQ(r.Err.find("could not connect to display"), std::string::npos) << r.Err;
  EXPECT_EQ(r.Err.find("platform plugin"), std::string::npos) << r.Err;
  EXPECT_LT(r.Code, 128) << "killed by signal " << r.Code - 128;
}

} // namespace

TEST(CliStudio, HelpAndVersionWithoutDisplay)
{
  cwtest::TempDir dir;
  for (const char* flag : { "--help", "-h" })
  {
    const cwtest::CliResult r = RunStudio(dir, flag);
    EXPECT_EQ(r.Code, 0) << flag << ": " << r.Err;
    EXPECT_NE(r.Out.find("Usage:"), std::string::npos) << r.Out;
    EXPECT_NE(r.Out.find("[MODEL]"), std::string::npos) << r.Out;
    EXPECT_NE(r.Out.find("--screenshot <FILE>"), std::string::npos) << r.Out;
    EXPECT_NE(r.Out.find("5 no display"), std::string::npos) << r.Out;
    EXPECT_EQ(r.Out.find("-platform"), std::string::npos) << "Qt's options stay hidden";
    ExpectNoQtAbort(r);
  }
  for (const char* flag : { "--version", "-v" })
  {
    const cwtest::CliResult r = RunStudio(dir, flag);
    EXPECT_EQ(r.Code, 0) << flag << ": " << r.Err;
    EXPECT_EQ(r.Out, "cutaway-studio 0.1.0\n");
    ExpectNoQtAbort(r);
  }
}

TEST(CliStudio, ModelWithoutDisplayIsExit5)
{
  cwtest::TempDir dir;
  for (const std::string& args : { Knee, std::string() })
  {
    const cwtest::CliResult r = RunStudio(dir, args);
    EXPECT_EQ(r.Code, 5) << args << ": " << r.Err;
    EXPECT_EQ(r.Err.rfind("cutaway-studio: error: no display: DISPLAY is not set", 0), 0u) << r.Err;
    EXPECT_NE(r.Err.find("--screenshot"), std::string::npos) << "says what works headless";
    ExpectNoQtAbort(r);
  }
  // A DISPLAY naming no server (an ssh forward that is gone), and Qt's -display option.
  const cwtest::CliResult stale = RunStudio(dir, Knee, "DISPLAY=:4711");
  EXPECT_EQ(stale.Code, 5) << stale.Err;
  EXPECT_NE(stale.Err.find("cannot connect to the X display ':4711'"), std::string::npos)
    << stale.Err;
  ExpectNoQtAbort(stale);
  const cwtest::CliResult option = RunStudio(dir, "-display :4712 " + Knee);
  EXPECT_EQ(option.Code, 5) << option.Err;
  EXPECT_NE(option.Err.find("':4712' (-display)"), std::string::npos) << option.Err;
  ExpectNoQtAbort(option);
}

TEST(CliStudio, UsageErrorsAreExit2)
{
  cwtest::TempDir dir;
  const cwtest::CliResult bogus = RunStudio(dir, "--bogus " + Knee);
  EXPECT_EQ(bogus.Code, 2) << bogus.Err;
  EXPECT_NE(bogus.Err.find("Unknown option 'bogus'"), std::string::npos) << bogus.Err;
  const cwtest::CliResult two = RunStudio(dir, Knee + " " + Knee);
  EXPECT_EQ(two.Code, 2) << two.Err;
  EXPECT_NE(two.Err.find("one MODEL at most"), std::string::npos) << two.Err;
  const cwtest::CliResult noFile = RunStudio(dir, "--screenshot");
  EXPECT_EQ(noFile.Code, 2) << noFile.Err;
  EXPECT_NE(noFile.Err.find("screenshot"), std::string::npos) << noFile.Err;
  ExpectNoQtAbort(noFile);
}

TEST(CliStudio, ScreenshotWithoutDisplay)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("knee.png");
  const cwtest::CliResult r = RunStudio(dir, Knee + " --screenshot " + png);
  EXPECT_EQ(r.Code, 0) << r.Err;
  std::error_code ec;
  EXPECT_GT(std::filesystem::file_size(png, ec), 10000u) << r.Err;
  // A model that is not there: exit 3, naming it.
  const cwtest::CliResult missing =
    RunStudio(dir, dir.File("nothing.glb") + " --screenshot " + dir.File("x.png"));
  EXPECT_EQ(missing.Code, 3) << missing.Err;
  EXPECT_NE(missing.Err.find("nothing.glb"), std::string::npos) << missing.Err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("x.png")));
}
