// The vtkCw algorithms' one rule for a RequestData that threw (issue 19): vtkCwModelReader,
// vtkCwRigFilter, vtkCwCutModelFilter, vtkCwViewSelectionFilter and vtkCwExposeFilter end a
// run that threw with FailRun inside their catch block (nothing is thrown past RequestData), and
// start each run's progress with their own text (ResetProgressTextAtStart).
#ifndef cwAlgorithmRun_h
#define cwAlgorithmRun_h

#include "cwio_export.h"

#include <exception>
#include <functional>
#include <initializer_list>
#include <string>

class vtkAlgorithm;
class vtkDataObject;

namespace cw
{

/// Call inside a catch block of algorithm's RequestData. The exception in flight is kept in
/// lastException and every output is emptied (Initialize). A cw::Cancelled is an abort:
/// cancelled = true, its message in lastError and a warning; returns 1 (VTK's convention: an
/// empty output, no executive error). Anything else is an error: lastError = describe(e)
/// (default e.what(); "unknown error" for a non-std exception), vtkErrorMacro with it (an
/// ErrorEvent on algorithm); returns 0.
CWIO_EXPORT int FailRun(vtkAlgorithm* algorithm, std::initializer_list<vtkDataObject*> outputs,
  bool& cancelled, std::string& lastError, std::exception_ptr& lastException,
  const std::function<std::string(const std::exception&)>& describe = {});

/// Sets algorithm's progress text to text now and again at the start of every run (an observer
/// of its StartEvent, which the executive fires before its first ProgressEvent of the run), so
/// that the first ProgressEvent of a run never shows the text the last run ended with
/// ("rigged", "exposed"). Call once, in the constructor.
CWIO_EXPORT void ResetProgressTextAtStart(vtkAlgorithm* algorithm, const std::string& text);

/// Keeps algorithm's (and its executive's echo of its) VTK error and warning messages off the
/// output window: for callers that read its error back (GetLastError, GetLastException) and
/// report it their own way.
CWIO_EXPORT void SilenceMessages(vtkAlgorithm* algorithm);

} // namespace cw

#endif
