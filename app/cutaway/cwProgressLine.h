// The CLI's progress line (issue 19, item 5): long work shows what it is doing on stderr, one
// line rewritten in place ("cutaway rig: rigging Model_97_fibula  26%"), when stderr is a
// terminal and the work has taken more than about a second; `-q` / `--quiet` silences it, and a
// pipe or a file never gets it (so scripts and tests read stderr as before). The line is erased
// when the work ends, before any other output.
//
// It observes what the engine reports: a VTK algorithm's ProgressEvent (GetProgress and
// GetProgressText, as ParaView's progress bar reads them) or a kernel's progress callback.
// CUTAWAY_PROGRESS_AFTER=SECONDS changes the one-second delay and draws every report instead
// of at most ten a second (tests set it to 0 and read every step).
#ifndef cwProgressLine_h
#define cwProgressLine_h

#include <vtkWeakPointer.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;

namespace cwcli
{

/// The global -q / --quiet flag (main.cxx).
bool& Quiet();

class ProgressLine
{
public:
  /// command: the subcommand's name ("rig"), shown before the text.
  explicit ProgressLine(std::string command);
  ~ProgressLine(); ///< erases the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Shows algorithm's progress (ProgressEvent: its progress text and GetProgress()) until this
  /// line is destroyed; several algorithms (a pipeline's filters) may be observed at once.
  void Observe(vtkAlgorithm* algorithm);
  /// Shows text and a fraction in [0, 1] (a negative fraction: no percentage).
  void Report(const std::string& text, double fraction = -1.0);
  /// Erases the line; later reports show again.
  void Finish();
  /// Whether anything is shown at all (stderr a terminal, not --quiet).
  bool Enabled() const { return this->Active; }

private:
  std::string Command;
  bool Active = false;
  bool Shown = false;
  size_t Width = 0;
  double After = 1.0;
  bool Throttle = true;
  std::chrono::steady_clock::time_point Start, Last;
  /// The algorithms observed and their observers' tags (weak: one may go first).
  std::vector<std::pair<vtkWeakPointer<vtkAlgorithm>, unsigned long>> Observed;
};

} // namespace cwcli

#endif
