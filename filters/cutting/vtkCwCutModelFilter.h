/**
 * @class vtkCwCutModelFilter
 * @brief Cuts a whole model by ranges of its parts' rig mappings (Li et al. 2007, section 5.1),
 * as `cutaway cut` does: model + rig + cuts -> the cut model. The work is cw::CutModel
 * (cwCutModel.h): each cut's volume from cw::PartCuttingVolume (the one path every front end
 * builds cutting volumes through), subtracted with caps (exactly, else on the interactive path
 * with a warning).
 *
 * Input 0: the model (vtkPartitionedDataSetCollection, one partition per part, named as
 * cw::GetPartName reads them). The rig: SetRig (C++) wins; else SetRigJson (the rig file's
 * text); else the input's field-data string array "CutawayRig" (vtkCwRigFilter's output 0, so
 * a pipeline is reader -> vtkCwRigFilter -> vtkCwCutModelFilter).
 *
 * The cuts: AddCut(part, u0, u1[, v0, v1, w0, w1]) (normalized ranges; four or six numbers
 * make a tube's wedge instead of a transverse cut), or from C++ SetCuts (cw::CutRequest, a
 * window's volume included). Several cuts on one part apply in turn.
 *
 * Output 0: the cut model, the same parts (names, colours, display names, groups) in the same
 * order, each cut part replaced by its cut mesh (caps: cell array "cut_surface" = 1; its cell
 * array "Normals" is not the active normals, see cw::CutModelResult::Model) and each
 * part with nothing left by an empty mesh; its field data keeps the input's arrays and adds the
 * string array "CutawayCut": {"cut":[parts cut],"removed":[parts with nothing left],
 * "warnings":[...]}.
 *
 * Progress: "cutting PART" before each cut, its vtkCwCutFilter's progress within its share.
 * Cancel: SetAbortExecute(1) from a progress observer (seen at the next progress step), or
 * cw::GlobalCancel() (the CLI's Ctrl-C) in the exact cuts. The vtkCw filters' rule
 * (io/cwAlgorithmRun.h): a cancelled run gives an empty output, a warning, GetCancelled() and
 * returns 1; an error (a part the model or rig lacks, a range with no volume, no rig, bad rig
 * JSON, a cut that fails on both paths) an empty output, vtkErrorMacro, GetLastError() (and the
 * cw::CutModelError naming the part in GetLastException()) and 0.
 */
#ifndef vtkCwCutModelFilter_h
#define vtkCwCutModelFilter_h

#include "cwcutting_export.h"

#include <vtkPartitionedDataSetCollectionAlgorithm.h>

#include <string>
#include <vector>

#ifndef __VTK_WRAP__
#include "cwCutModel.h"
#include <exception>
#include <optional>
#endif

class CWCUTTING_EXPORT vtkCwCutModelFilter : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkCwCutModelFilter* New();
  vtkTypeMacro(vtkCwCutModelFilter, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A cut of part (its name) over [u0, u1] of its mapping (box parts: the whole v and w;
   * tubes: a transverse cut), or the (u, v, w) range (tubes: a wedge). Each bound in [0, 1],
   * lower < upper; a bad range is an error at the next Update.
   */
  void AddCut(const char* part, double u0, double u1);
  void AddCut(const char* part, double u0, double u1, double v0, double v1);
  void AddCut(const char* part, double u0, double u1, double v0, double v1, double w0, double w1);
  void RemoveAllCuts();
  int GetNumberOfCuts() const { return static_cast<int>(this->Cuts.size()); }
  ///@}

  ///@{
  /** The rig as JSON (a rig file's text). Default "": the input's "CutawayRig" field data. */
  vtkSetStdStringFromCharMacro(RigJson);
  vtkGetCharFromStdStringMacro(RigJson);
  ///@}

  ///@{
  /** The interactive path (convex clipping, capped) instead of the exact one. Default off. */
  vtkSetMacro(Interactive, bool);
  vtkGetMacro(Interactive, bool);
  vtkBooleanMacro(Interactive, bool);
  ///@}

  ///@{
  /** Bevel (section 7.1), degrees: faces turned toward ViewDirection. Default 0; [0, 60]. */
  vtkSetClampMacro(BevelDegrees, double, 0.0, 60.0);
  vtkGetMacro(BevelDegrees, double);
  ///@}

  ///@{
  /** From the model toward the camera (the bevel's; any length but 0). Default +z. */
  vtkSetVector3Macro(ViewDirection, double);
  vtkGetVector3Macro(ViewDirection, double);
  ///@}

  ///@{
  /**
   * Seconds an exact cut of one part may take before the part is cut on the interactive path
   * instead (with a warning). Default 30; 0: no limit.
   */
  vtkSetClampMacro(ExactTimeLimit, double, 0.0, 1e9);
  vtkGetMacro(ExactTimeLimit, double);
  ///@}

  /** Whether the last run was cancelled. */
  vtkGetMacro(Cancelled, bool);
  /** The last run's error ("" when it succeeded). */
  const char* GetLastError() const { return this->LastError.c_str(); }

#ifndef __VTK_WRAP__
  /** The cuts (C++), window volumes included; replaces AddCut's. */
  void SetCuts(const std::vector<cw::CutRequest>& cuts);
  const std::vector<cw::CutRequest>& GetCuts() const
  {
    return this->Cuts;
  }
  /** The rig (C++): wins over SetRigJson and the input's field data until ClearRig(). */
  void SetRig(const cw::Rig& rig);
  void ClearRig();
  /** The last run's result: parts cut, removed, warnings (the model is the output). */
  const cw::CutModelResult& GetResult() const
  {
    return this->Result;
  }
  /** What the last run threw (null when it succeeded): a cw::CutModelError names the part. */
  std::exception_ptr GetLastException() const
  {
    return this->LastException;
  }
#endif

protected:
  vtkCwCutModelFilter();
  ~vtkCwCutModelFilter() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string RigJson;
  bool Interactive = false;
  double BevelDegrees = 0.0;
  double ViewDirection[3] = { 0.0, 0.0, 1.0 };
  double ExactTimeLimit = 30.0;
  bool Cancelled = false;
  std::string LastError;
#ifndef __VTK_WRAP__
  std::vector<cw::CutRequest> Cuts;
  std::optional<cw::Rig> GivenRig;
  cw::CutModelResult Result;
  std::exception_ptr LastException;
#endif

private:
  vtkCwCutModelFilter(const vtkCwCutModelFilter&) = delete;
  void operator=(const vtkCwCutModelFilter&) = delete;
};

#endif
