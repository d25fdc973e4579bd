/**
 * @class vtkCwViewSelectionFilter
 * @brief Ranks a model's views for exposing target parts (Li et al. 2007, section 5.2.2: view
 * selection by E_v = 2 o_v + (A_max - a_v) / A_max), as `cutaway expose` chooses its view.
 *
 * Input 0: the model (vtkPartitionedDataSetCollection, one partition per part, named as
 * cw::GetPartName reads them). The rig: SetRigJson (the rig file's text), else the input's
 * field-data string array "CutawayRig" (vtkCwRigFilter's output 0). The views are the rig's
 * saved views, or 14 candidate views around the model when it has none.
 *
 * Output 0: a vtkTable, one row per view, ranked: "rank" (1 = the view `cutaway expose` tries
 * first; 0 = never chosen: the targets unseen there, or shown in less than
 * MinimumAreaFraction of the best view's pixels), "view" (the view's index in the rig's or
 * the candidates' order), "name", "energy" (E_v; inf when never chosen), "mean_occluders"
 * (o_v), "target_pixels" (a_v), "window_pixels" (A_max), "position", "focal_point",
 * "view_up" (3 components each), "view_angle" (degrees), "targets_visible" (how many targets
 * the uncut model shows there) and per target "visible:NAME" (its pixels the uncut model
 * shows). Ranked rows first, by rank; then the others in view order.
 *
 * The work is cwcli::ExposeSession::SelectViews (cwExpose.h), the session `cutaway expose`
 * runs: one computation, this filter adapts it. Its inputs (targets, rig, size, area fraction,
 * rendered measurement, cancel flag, last error) are vtkCwExposeInputsAlgorithm's.
 *
 * Progress: UpdateProgress per view's occlusion graph, the text naming it. Cancel:
 * SetAbortExecute(1) from a progress observer is seen at the next step; the cancel flag
 * (SetCancelFlag; default cw::GlobalCancel(), the CLI's Ctrl-C) inside every phase. A
 * cancelled run ends with an empty output and a warning, GetCancelled() true and RequestData
 * returning 1 (an abort, not an error); call Modified() before running again. Errors (an empty
 * model, no targets, a target the model lacks, no rig, a rig of another model) are reported with
 * vtkErrorMacro and kept in GetLastError(); the output is then empty.
 */
#ifndef vtkCwViewSelectionFilter_h
#define vtkCwViewSelectionFilter_h

#include "cwexpose_export.h"
#include "vtkCwExposeInputsAlgorithm.h"

#include <vector>

#ifndef __VTK_WRAP__
#include "cwExpose.h"
#endif

class vtkTable;

class CWEXPOSE_EXPORT vtkCwViewSelectionFilter : public vtkCwExposeInputsAlgorithm
{
public:
  static vtkCwViewSelectionFilter* New();
  vtkTypeMacro(vtkCwViewSelectionFilter, vtkCwExposeInputsAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The ranked views. */
  vtkTable* GetOutput();
  vtkTable* GetOutput(int port);
  ///@}

#ifndef __VTK_WRAP__
  /** The last run's view selection (energies and order, in the session's view order). */
  const cwcli::ViewSelection& GetSelection() const
  {
    return this->Selection;
  }
  /** The last run's views (names, cameras, occlusion graphs). */
  const std::vector<cwcli::ExposeView>& GetViews() const
  {
    return this->Views;
  }
#endif

protected:
  vtkCwViewSelectionFilter();
  ~vtkCwViewSelectionFilter() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

#ifndef __VTK_WRAP__
  cwcli::ViewSelection Selection;
  std::vector<cwcli::ExposeView> Views;
#endif

private:
  vtkCwViewSelectionFilter(const vtkCwViewSelectionFilter&) = delete;
  void operator=(const vtkCwViewSelectionFilter&) = delete;
};

#endif
