// `cutaway`: the command-line front end. Each subcommand (cwCommand<Name>.cxx) is a thin
// layer over io/, filters/ and widgets/render/, so a picture made headless is the picture
// the studio shows.
//
// Exit codes: 0 ok; 2 bad usage; 3 bad or unreadable input (one line on stderr naming the
// file, the part and the problem); 4 an output could not be written; 5 nothing could be
// rendered (no display, Xvfb missing).
#include "cwAtomicFile.h"
#include "cwCli.h"

#include <vtkLogger.h>

#include <iostream>

int main(int argc, char** argv)
{
  using namespace cwcli;
  // Readers capture VTK's messages and report them as one line naming the file; VTK's own
  // logger would print them a second time.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);

  CLI::App app{ "Cutaway: interactive cutaway illustrations of multi-part models.\n"
                "Exit codes: 0 ok, 2 bad usage, 3 bad input, 4 write failed, 5 no display." };
  app.require_subcommand(1);
  app.set_version_flag("--version", "cutaway 0.1.0");
  const std::vector<Command> commands = { RegisterInfo(app), RegisterRender(app),
    RegisterConvert(app), RegisterRig(app), RegisterScissor(app), RegisterIndex(app),
    RegisterSearch(app), RegisterEvalRetrieval(app), RegisterExpose(app), RegisterEvalExpose(app) };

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
    for (const auto& c : commands)
    {
      if (c.App->parsed())
      {
        return c.Run();
      }
    }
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
