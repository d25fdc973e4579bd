/**
 * @class vtkCwExposeInputsAlgorithm
 * @brief What vtkCwViewSelectionFilter and vtkCwExposeFilter share: a model in (input 0, a
 * vtkPartitionedDataSetCollection), the rig, the target parts, the measurement's size and
 * options, the cancel flag and the last run's outcome (cancelled, error), read and checked
 * once (cwExposeFilterInputs.h) before the expose session (cwExpose.h) runs.
 *
 * The rig: SetRig (C++) wins; else SetRigJson (the rig file's text); else the input's
 * field-data string array "CutawayRig" (vtkCwRigFilter's output 0). The targets are part
 * names (vtkCompositeDataSet::NAME()); none is an error.
 *
 * Subclasses declare their output port's type (FillOutputPortInformation) and implement
 * RequestData, starting it with ResetRun() and ending a throw in it with FailRun() (the
 * vtkCw filters' rule, io/cwAlgorithmRun.h: a cancel is an empty output, a warning,
 * GetCancelled() and 1; an error an empty output, vtkErrorMacro, GetLastError() and 0).
 */
#ifndef vtkCwExposeInputsAlgorithm_h
#define vtkCwExposeInputsAlgorithm_h

#include "cwexpose_export.h"

#include <vtkAlgorithm.h>

#include <string>
#include <vector>

#ifndef __VTK_WRAP__
#include "cwExpose.h"
#include "cwExposeFilterInputs.h"
#include <exception>
#include <initializer_list>
#include <optional>
#endif

class vtkDataObject;
class vtkStringArray;

class CWEXPOSE_EXPORT vtkCwExposeInputsAlgorithm : public vtkAlgorithm
{
public:
  vtkTypeMacro(vtkCwExposeInputsAlgorithm, vtkAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The model, as a data object (SetInputConnection for a pipeline). */
  void SetInputData(vtkDataObject* model) { this->SetInputDataObject(0, model); }

  ///@{
  /** The parts to expose, by name (vtkCompositeDataSet::NAME()). None by default: an error. */
  void AddTarget(const char* name);
  void RemoveAllTargets();
  /** Replaces the targets by the array's values. */
  void SetTargets(vtkStringArray* names);
  int GetNumberOfTargets() const { return static_cast<int>(this->Targets.size()); }
  const char* GetTarget(int i) const;
  ///@}

  ///@{
  /**
   * The rig as JSON (the text of a rig file, cw::RigToJson). Default "": the input's field-data
   * array "CutawayRig" (vtkCwRigFilter's output).
   */
  vtkSetStdStringFromCharMacro(RigJson);
  vtkGetCharFromStdStringMacro(RigJson);
  ///@}

  ///@{
  /**
   * Pixels of the occlusion measurement (and, for the expose filter, of the view rays and the
   * verification image). Default 512 x 512 (`cutaway expose` passes --size); range [1, 100000].
   */
  vtkSetClampMacro(Width, int, 1, 100000);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 100000);
  vtkGetMacro(Height, int);
  ///@}

  ///@{
  /**
   * Views showing the targets in less than this fraction of the best view's pixels are never
   * chosen (beyond the paper). Default 0.2; range [0, 1].
   */
  vtkSetClampMacro(MinimumAreaFraction, double, 0.0, 1.0);
  vtkGetMacro(MinimumAreaFraction, double);
  ///@}

  ///@{
  /**
   * Measure by ID renders on the GPU instead of one software rasterization per view
   * (cwFragmentBuffer.h). Default off. It needs an X display: with none answering, RequestData
   * starts a private Xvfb (cw::EnsureDisplay), or fails naming why (no crash).
   */
  vtkSetMacro(RenderedMeasurement, bool);
  vtkGetMacro(RenderedMeasurement, bool);
  vtkBooleanMacro(RenderedMeasurement, bool);
  ///@}

  /** Whether the last run was cancelled. */
  vtkGetMacro(Cancelled, bool);
  /** The last run's error ("" when it succeeded). */
  const char* GetLastError() const { return this->LastError.c_str(); }

  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out) override;

#ifndef __VTK_WRAP__
  /** The rig (C++): wins over SetRigJson and the input's field data until ClearRig(). */
  void SetRig(const cw::Rig& rig);
  void ClearRig();
  /** The cancel flag polled in every phase; null (default): cw::GlobalCancel(). */
  void SetCancelFlag(const cw::CancelFlag* flag)
  {
    this->Cancel = flag;
  }
  /** What the last run threw (null when it succeeded), for callers that keep its type. */
  std::exception_ptr GetLastException() const
  {
    return this->LastException;
  }
#endif

protected:
  vtkCwExposeInputsAlgorithm();
  ~vtkCwExposeInputsAlgorithm() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  virtual int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) = 0;

#ifndef __VTK_WRAP__
  /** Clears the last run's outcome (call first in RequestData). */
  void ResetRun();
  /**
   * The rig and the target indices, checked against the model, and the display when
   * RenderedMeasurement needs one; throws ExposeInputError (cw::InputError for bad rig JSON).
   */
  cwcli::ExposeInputs ReadInputs(vtkPartitionedDataSetCollection* model) const;
  /** The session's options this class holds: size, area fraction, measurement, cancel flag. */
  cwcli::ExposeOptions InputOptions() const;
  /**
   * Inside a catch: keeps the exception, reports it (warning for a cancel, error otherwise),
   * empties the outputs; returns what RequestData returns (1 for a cancel, 0 for an error).
   */
  int FailRun(std::initializer_list<vtkDataObject*> outputs);
#endif

  std::vector<std::string> Targets;
  std::string RigJson;
  int Width = 512;
  int Height = 512;
  double MinimumAreaFraction = 0.2;
  bool RenderedMeasurement = false;
  bool Cancelled = false;
  std::string LastError;
#ifndef __VTK_WRAP__
  std::optional<cw::Rig> GivenRig;
  const cw::CancelFlag* Cancel = nullptr;
  std::exception_ptr LastException;
#endif

private:
  vtkCwExposeInputsAlgorithm(const vtkCwExposeInputsAlgorithm&) = delete;
  void operator=(const vtkCwExposeInputsAlgorithm&) = delete;
};

#endif
