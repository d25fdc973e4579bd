// Shared pieces of the `cutaway` subcommands: exit codes, errors, loading with warnings.
// Each subcommand lives in its own cwCommand<Name>.cxx and registers itself in main.cxx.
#ifndef cwCli_h
#define cwCli_h

#include "cwInputError.h"
#include "cwModel.h"
#include "cwRequest.h" // UsageError, PartIdentifier, AddGroupParts (the engine's)

#include <CLI/CLI.hpp>

class vtkAlgorithm;

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace cwcli
{

/// Documented exit codes (README.md).
enum ExitCode
{
  ExitOk = 0,
  ExitUsage = 2,
  ExitBadInput = 3,
  ExitWriteFailed = 4,
  ExitNoDisplay = 5,
  ExitCancelled = 130 ///< SIGINT (Ctrl-C) stopped the command; nothing was written
};

/// A registered subcommand: its CLI11 app and what runs when it was chosen.
struct Command
{
  CLI::App* App = nullptr;
  std::function<int()> Run;
};

/// The model as a pipeline's source (issue 19): a vtkCwModelReader of path, followed under the
/// global --smooth (SmoothOnLoad()) by a vtkCwSmoothModelFilter (segmentation-derived parts
/// smoothed before any command uses them, so cuts are made from the smoothed surfaces), already
/// updated: connect its output port 0 to the next filter. Adds the read's warnings to diag and
/// prints them to stderr unless quiet. A failed or cancelled read rethrows the reader's
/// exception (cw::InputError: exit code 3; cw::Cancelled: 130), so messages and exit codes are
/// the reader's own.
vtkSmartPointer<vtkAlgorithm> OpenModel(
  const std::string& path, cw::Diagnostics& diag, bool quiet = false);

/// OpenModel's output model, for commands that do not run a pipeline.
vtkSmartPointer<vtkPartitionedDataSetCollection> LoadModel(
  const std::string& path, cw::Diagnostics& diag, bool quiet = false);

/// The global --smooth flag (main.cxx), read by LoadModel.
bool& SmoothOnLoad();

/// "800x600" -> {800, 600}; throws UsageError.
std::pair<int, int> ParseSize(const std::string& text);

/// Keeps VTK's error and warning messages of algorithm (and of its executive's echo) off
/// stderr: for a filter whose errors the command reads back (vtkCwRigFilter::GetLastError) and
/// reports as one line of its own.
void SilenceVtkMessages(vtkAlgorithm* algorithm);

/// For a --plot PNG (eval-align, eval-retrieval; drawn with vtkChartXY, which needs OpenGL),
/// checked before the work: "" (no plot) or a .png name, else a UsageError; then a display.
/// ExitOk, or ExitNoDisplay after saying why on stderr.
ExitCode PreparePlot(const std::string& plot);

/// Starts Xvfb when needed and selects llvmpipe; "" or the reason nothing can be rendered.
std::string PrepareRendering();

// One per subcommand file.
Command RegisterInfo(CLI::App& app);
Command RegisterRender(CLI::App& app);
Command RegisterConvert(CLI::App& app);
Command RegisterRig(CLI::App& app);
Command RegisterScissor(CLI::App& app);
Command RegisterIndex(CLI::App& app);
Command RegisterSearch(CLI::App& app);
Command RegisterEvalRetrieval(CLI::App& app);
Command RegisterAlign(CLI::App& app);
Command RegisterEvalAlign(CLI::App& app);
Command RegisterJoin(CLI::App& app);
Command RegisterCut(CLI::App& app);
Command RegisterPipeline(CLI::App& app);
Command RegisterExpose(CLI::App& app);
Command RegisterEvalExpose(CLI::App& app);
Command RegisterGuide(CLI::App& app);

} // namespace cwcli

#endif
