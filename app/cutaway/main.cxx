// `cutaway`: the command-line front end. Each subcommand (cwCommand<Name>.cxx) is a thin
// layer over io/, filters/ and widgets/render/, so a picture made headless is the picture
// the studio shows.
//
// Exit codes: 0 ok; 2 bad usage; 3 bad or unreadable input (one line on stderr naming the
// file, the part and the problem); 4 an output could not be written; 5 nothing could be
// rendered (no display, Xvfb missing); 130 cancelled (Ctrl-C / SIGINT: the command stops
// at its next check, writes no partial output, and says "cancelled").
//
// Resource caps (io/cwResourceLimits.h): --max-file-size SIZE, --max-triangles N, --max-grid N,
// --max-image N, or the CUTAWAY_MAX_* environment variables; an input over a cap is exit 3.
// --smooth: segmentation-derived parts smoothed on load (cw::SmoothModel), before any cut.
// -q / --quiet: no progress line (cwProgressLine.h; only ever on a terminal).
#include "cwAtomicFile.h"
#include "cwCli.h"
#include "cwProgressLine.h"
#include "cwResourceLimits.h"

#include <vtkLogger.h>

#include <csignal>
#include <iostream>

namespace
{
void OnSigint(int)
{
  cw::GlobalCancel().Cancel();  // lock-free atomic store: async-signal-safe
  std::signal(SIGINT, SIG_DFL); // a second Ctrl-C kills at once
}
} // namespace

int main(int argc, char** argv)
{
  using namespace cwcli;
  // Readers capture VTK's messages and report them as one line naming the file; VTK's own
  // logger would print them a second time.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  // Picture-sized buffers made and dropped in loops reuse memory instead of faulting it in.
  cw::KeepFreedMemoryForReuse(std::size_t(1) << 30);

  CLI::App app{ "Cutaway: interactive cutaway illustrations of multi-part models.\n"
                "Exit codes: 0 ok, 2 bad usage, 3 bad input, 4 write failed, 5 no display,\n"
                "130 cancelled (Ctrl-C)." };
  app.require_subcommand(1);
  app.fallthrough(); // the global options below may follow the subcommand
  std::string maxFileSize, maxTriangles, maxGrid, maxImage;
  app.add_option("--max-file-size", maxFileSize,
    "Cap on an input file's size, e.g. 512M, 2G (default 2G; env CUTAWAY_MAX_FILE_SIZE)");
  app.add_option("--max-triangles", maxTriangles,
    "Cap on a model's triangles (default 50000000; env CUTAWAY_MAX_TRIANGLES)");
  app.add_option("--max-grid", maxGrid,
    "Cap on voxels per side of SSD/alignment grids (default 256; env CUTAWAY_MAX_GRID)");
  app.add_option("--max-image", maxImage,
    "Cap on pixels per side of rendered images (default 8192; env CUTAWAY_MAX_IMAGE)");
  app.add_flag("--smooth", SmoothOnLoad(),
    "Smooth segmentation-derived parts on load (windowed sinc, as 3D Slicer's model maker), "
    "before any cut");
  app.add_flag("-q,--quiet", Quiet(),
    "No progress line on stderr (shown only on a terminal, for work over about a second)");
  app.set_version_flag("--version", "cutaway " CUTAWAY_VERSION);
  const std::vector<Command> commands = { RegisterInfo(app), RegisterRender(app),
    RegisterConvert(app), RegisterRig(app), RegisterScissor(app), RegisterIndex(app),
    RegisterSearch(app), RegisterEvalRetrieval(app), RegisterAlign(app), RegisterEvalAlign(app),
    RegisterJoin(app), RegisterCut(app), RegisterPipeline(app), RegisterExpose(app),
    RegisterEvalExpose(app), RegisterGuide(app) };

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e) == 0 ? ExitOk : ExitUsage;
  }
  try
  {
    cw::ResourceLimits& limits = cw::Limits(); // the CUTAWAY_MAX_* variables
    auto set = [](const std::string& flag, const std::string& text, uint64_t& value)
    {
      if (!text.empty())
      {
        try
        {
          value = cw::ParseSize(text);
        }
        catch (const std::invalid_argument& e)
        {
          throw UsageError(flag + ": " + e.what());
        }
      }
    };
    set("--max-file-size", maxFileSize, limits.MaxFileBytes);
    set("--max-triangles", maxTriangles, limits.MaxTriangles);
    set("--max-grid", maxGrid, limits.MaxGridSize);
    set("--max-image", maxImage, limits.MaxImageSize);
  }
  catch (const std::exception& e)
  {
    std::cerr << "cutaway: usage error: " << e.what() << "\n";
    return ExitUsage;
  }
  std::signal(SIGINT, OnSigint);

  try
  {
    for (const auto& c : commands)
    {
      if (c.App->parsed())
      {
        return c.Run();
      }
    }
  }
  catch (const cw::Cancelled& e)
  {
    std::cerr << "cutaway: " << e.what() << "\n";
    return ExitCancelled;
  }
  catch (const UsageError& e)
  {
    std::cerr << "cutaway: usage error: " << e.what() << "\n";
    return ExitUsage;
  }
  catch (const cw::InputError& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitBadInput;
  }
  catch (const cw::WriteError& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitWriteFailed;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "cutaway: error: out of memory\n";
    return ExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitBadInput;
  }
  return ExitUsage;
}
