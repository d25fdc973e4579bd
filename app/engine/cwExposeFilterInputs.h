// What vtkCwViewSelectionFilter and vtkCwExposeFilter read before they run the expose session
// (cwExpose.h): the rig (given, as JSON, or from the input's "CutawayRig" field data that
// vtkCwRigFilter writes) and the targets (part names), checked against the model. Internal to
// the engine's filters; the errors are the filters' error messages (ExposeInputError: what a
// caller that checked its own inputs may still meet, e.g. no view shows the targets).
#ifndef cwExposeFilterInputs_h
#define cwExposeFilterInputs_h

#include "cwExpose.h"
#include "cwRig.h"

#include <vtkPartitionedDataSetCollection.h>

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

class vtkAlgorithm;

namespace cwcli
{

/// A problem with a filter's inputs, said so that the user can fix it.
class ExposeInputError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

struct ExposeInputs
{
  cw::Rig Rig;
  std::vector<int> Targets; ///< part indices, in the order the names were given
};

/// The rig: given (C++), else rigJson (source names it in errors), else the model's field-data
/// string array "CutawayRig". Every part the rig names must be in the model; every target must
/// be a part's name; the model must have parts. Throws ExposeInputError (cw::InputError for
/// malformed rig JSON).
ExposeInputs ReadExposeInputs(vtkPartitionedDataSetCollection* model,
  const std::optional<cw::Rig>& given, const std::string& rigJson,
  const std::vector<std::string>& targets);

/// The rendered measurement (ExposeOptions::RenderedMeasurement) draws ID renders, so it needs
/// an X server: cw::EnsureDisplay (DISPLAY when it answers, else a private Xvfb). Throws
/// ExposeInputError saying why there is none; without this check VTK's first render window
/// aborts the process (the Python interpreter with it). The fragment path needs no display.
void RequireDisplay();

/// Progress of a session run inside algorithm: the step as the progress text and the fraction
/// (scaled by 1/scale, clamped; a step of unknown share keeps the last fraction, so that
/// ProgressEvent stays monotone) through UpdateProgress; an abort (SetAbortExecute from an
/// observer) throws cw::Cancelled("WHAT cancelled") there.
std::function<void(const std::string&, double)> AlgorithmProgress(
  vtkAlgorithm* algorithm, const char* what, double scale = 1.0);

} // namespace cwcli

#endif
