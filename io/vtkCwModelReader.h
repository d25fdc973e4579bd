/**
 * @class vtkCwModelReader
 * @brief Reads a model (cw::ReadModel) as a pipeline source, so that a pipeline starts at the
 * file: reader -> vtkCwRigFilter -> vtkCwExposeFilter (issue 19, item 5).
 *
 * Output 0: the model (vtkPartitionedDataSetCollection, one triangle vtkPolyData per part,
 * named, coloured and grouped as cwModel.h describes), exactly what cw::ReadModel returns: every
 * format and folder ReadModel reads, validated once (cwMeshCheck.h), under the process-wide
 * resource caps (cw::Limits(): file size, triangles; CUTAWAY_MAX_*, the CLI's --max-*), read on
 * a small pool of threads (SetNumberOfThreads).
 *
 * Warnings (ReadModel's cw::Diagnostics: skipped files, removed degenerate triangles, ...):
 * GetWarnings(), and the output's field-data string array "CutawayReadWarnings" (present only
 * when there are warnings), one "FILE: part 'PART': PROBLEM" per value.
 *
 * Errors (no file name, a missing, unreadable or broken file, a cap exceeded, no part with
 * triangles): vtkErrorMacro with the message naming the file and the problem ("FILE: part
 * 'PART': PROBLEM"), kept in GetLastError(); the output is empty and RequestData returns 0.
 * Nothing is thrown past RequestData; from C++ GetLastException() gives the exception itself
 * (a cw::InputError, std::bad_alloc, ...), so a caller can rethrow it.
 *
 * Cancel: the cancel flag (SetCancelFlag; default cw::GlobalCancel(), the CLI's Ctrl-C) is
 * polled between files and parts and inside big files. A cancelled read ends as the other
 * vtkCw filters' do: an empty output, a warning, GetCancelled() true and RequestData returning 1
 * (an abort, not an error); call Modified() before reading again.
 *
 * Progress: 0 with the text "reading FILE" when it starts, 1 when done (ReadModel reports no
 * steps in between).
 */
#ifndef vtkCwModelReader_h
#define vtkCwModelReader_h

#include "cwio_export.h"

#include <vtkNew.h>
#include <vtkPartitionedDataSetCollectionAlgorithm.h>
#include <vtkStringArray.h>

#include <string>

#ifndef __VTK_WRAP__
#include "cwInputError.h"
#include "cwResourceLimits.h"
#include <exception>
#endif

class CWIO_EXPORT vtkCwModelReader : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkCwModelReader* New();
  vtkTypeMacro(vtkCwModelReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The model file or folder of part files (any format cw::ReadModel reads). Default "". */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Threads reading a scene's or a folder's files and validating the parts, the calling one
   * included (cw::ReadOptions::Threads): 0 (default) = the machine's cores, at most 4; 1 =
   * serial. Range [0, 64]. The model is the same whatever the count.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, 64);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** The last read's warnings, one per value (empty after an error). */
  vtkStringArray* GetWarnings() { return this->Warnings; }
  /** Whether the last read was cancelled. */
  vtkGetMacro(Cancelled, bool);
  /** The last read's error ("" when it succeeded). */
  const char* GetLastError() const { return this->LastError.c_str(); }

#ifndef __VTK_WRAP__
  /** The cancel flag polled while reading; null (default): cw::GlobalCancel(). */
  void SetCancelFlag(const cw::CancelFlag* flag)
  {
    if (this->Cancel != flag)
    {
      this->Cancel = flag;
      this->Modified();
    }
  }
  /** The last read's warnings as ReadModel gave them. */
  const cw::Diagnostics& GetDiagnostics() const
  {
    return this->ReadDiagnostics;
  }
  /** The exception of the last failed or cancelled read (null when it succeeded). */
  std::exception_ptr GetLastException() const
  {
    return this->LastException;
  }
#endif

protected:
  vtkCwModelReader();
  ~vtkCwModelReader() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int NumberOfThreads = 0;
  vtkNew<vtkStringArray> Warnings;
  bool Cancelled = false;
  std::string LastError;
#ifndef __VTK_WRAP__
  const cw::CancelFlag* Cancel = nullptr;
  cw::Diagnostics ReadDiagnostics;
  std::exception_ptr LastException;
#endif

private:
  vtkCwModelReader(const vtkCwModelReader&) = delete;
  void operator=(const vtkCwModelReader&) = delete;
};

#endif
