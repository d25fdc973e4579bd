/**
 * @class vtkCwRigFilter
 * @brief Rigs a model (Li et al. 2007, section 6: "the system automatically constructs the
 * appropriate mapping for every part in the dataset"): a box on PCA axes, a tube along a
 * skeletal curve or a short tube by cylinder fit per part, typed automatically unless the user
 * chose the type.
 *
 * Input 0: the model (vtkPartitionedDataSetCollection, one partition per part, named as
 * cw::GetPartName reads them). Output 0: the same model (shallow copy) with the rig as JSON
 * (cw::RigToJson, the format `cutaway rig` writes) in the field-data string array "CutawayRig".
 * Output 1: a vtkTable, one row per part: "name", "type", "confidence", "auto",
 * "automatic_type" and the automatic typing's probabilities "p_box", "p_long_tube",
 * "p_short_tube", "p_shell".
 *
 * Input with SetInputDataObject or SetInputConnection.
 *
 * Progress: UpdateProgress after each part, the progress text naming the next part
 * ("rigging NAME"; "rigging" before the first). Cancel: SetAbortExecute(1) from a progress
 * observer, or the cancel flag (SetCancelFlag; default cw::GlobalCancel(), the CLI's Ctrl-C), is
 * seen between parts; the run then ends as the other vtkCw filters' cancelled runs do: empty
 * outputs, a warning, GetCancelled() true and RequestData returning 1 (an abort, not an
 * executive error); call Modified() before running again. Errors (a type given for a part the
 * model lacks, a bad type name) are reported with vtkErrorMacro, named, and kept in
 * GetLastError(); the outputs are then empty and RequestData returns 0.
 *
 * The work is done by cw::RigModel (cwRigModel.h); this filter converts and reports.
 */
#ifndef vtkCwRigFilter_h
#define vtkCwRigFilter_h

#include "cwPartRigging.h"
#include "cwResourceLimits.h"
#include "cwRig.h"
#include "cwrigging_export.h"

#include <vtkPartitionedDataSetCollectionAlgorithm.h>

#include <exception>
#include <map>
#include <string>
#include <vector>

class CWRIGGING_EXPORT vtkCwRigFilter : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkCwRigFilter* New();
  vtkTypeMacro(vtkCwRigFilter, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The model's name, stored as the rig's "model" (usually its file). Default "". */
  vtkSetStdStringFromCharMacro(ModelName);
  vtkGetCharFromStdStringMacro(ModelName);
  ///@}

  /**
   * The user's type for a part (section 6's override): "box", "long_tube", "short_tube" or
   * "shell". The part is then not typed automatically. An unknown type name is an error at the
   * next Update.
   */
  void SetPartType(const char* part, const char* type);
  /** Forgets every SetPartType. */
  void RemoveAllPartTypes();

  enum FrameModes
  {
    FRENET = 0,              ///< Frenet where bent, parallel transport where straight
    ROTATION_MINIMIZING = 1, ///< parallel transport along the whole curve
  };
  ///@{
  /** Frames of the long tubes' skeletal curves. Default ROTATION_MINIMIZING. */
  vtkSetClampMacro(FrameMode, int, FRENET, ROTATION_MINIMIZING);
  vtkGetMacro(FrameMode, int);
  ///@}

  ///@{
  /** Points sampled on each part's convex hull. Default 1024; range [16, 1000000]. */
  vtkSetClampMacro(NumberOfSamples, int, 16, 1000000);
  vtkGetMacro(NumberOfSamples, int);
  ///@}

  /** The cancel flag polled between parts; null (default): cw::GlobalCancel(). */
  void SetCancelFlag(const cw::CancelFlag* flag) { this->Cancel = flag; }

  /** The rig of the last run. */
  const cw::Rig& GetRig() const { return this->Rig; }
  /** The full per-part results of the last run (measures, curves), in part order. */
  const std::vector<cw::PartRigging>& GetPartRigging() const { return this->Details; }
  /** Whether the last run was cancelled. */
  vtkGetMacro(Cancelled, bool);
  /** The last run's error ("" when it succeeded). */
  const char* GetLastError() const { return this->LastError.c_str(); }
#ifndef __VTK_WRAP__
  /** What the last run threw (null when it succeeded), for callers that keep its type. */
  std::exception_ptr GetLastException() const
  {
    return this->LastException;
  }
#endif

protected:
  vtkCwRigFilter();
  ~vtkCwRigFilter() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ModelName;
  std::map<std::string, std::string> PartTypes;
  int FrameMode = ROTATION_MINIMIZING;
  int NumberOfSamples = 1024;
  const cw::CancelFlag* Cancel = nullptr;
  cw::Rig Rig;
  std::vector<cw::PartRigging> Details;
  bool Cancelled = false;
  std::string LastError;
  std::exception_ptr LastException;

private:
  vtkCwRigFilter(const vtkCwRigFilter&) = delete;
  void operator=(const vtkCwRigFilter&) = delete;
};

#endif
