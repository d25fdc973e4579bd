/**
 * @class vtkCwExposeFilter
 * @brief The automatic cutaway of target parts (Li et al. 2007, section 7.2), as
 * `cutaway expose` makes it: view selection by E_v among the rig's views (candidate views when
 * it has none) or a given camera, the inset cuts solved on view rays, applied (exactly, or on
 * the interactive path), cut-loose components removed, and a verification image that repairs
 * the cuts while a target is still covered.
 *
 * Input 0: the model (vtkPartitionedDataSetCollection, one partition per part, named as
 * cw::GetPartName reads them). The rig: SetRigJson (the rig file's text), else the input's
 * field-data string array "CutawayRig" (vtkCwRigFilter's output 0, so a pipeline is
 * model -> vtkCwRigFilter -> vtkCwExposeFilter).
 *
 * Output 0: the cut model, the same parts (names, colours, display names, groups) in the same
 * order, each cut part replaced by its cut mesh (caps marked in the cell array "cut_surface")
 * and each removed part by an empty mesh; its field data keeps the input's arrays and adds the
 * string array "CutawayExpose": the exposure as JSON (cwExposeReport.h, what `cutaway expose
 * --json` reports of it): "view" (name, camera), "views" (E_v, o_v, a_v, chosen), "parts"
 * (layer, final and initial cut: open, removed, u/v/w ranges, phase; removed, cut_loose),
 * "target_visibility", "covered_by", "removed_whole", "context_kept", "repair_rounds",
 * "views_tried", "occlusion_graph".
 *
 * The work is cwcli::ExposeSession (cwExpose.h); this filter converts, reports and checks. The
 * inputs it shares with vtkCwViewSelectionFilter (targets, rig, size, area fraction, rendered
 * measurement, cancel flag, last error) are vtkCwExposeInputsAlgorithm's.
 *
 * Progress: UpdateProgress per step of the session (mapping, each view's occlusion graph, view
 * rays, and per view tried and repair round: solving, cutting, checking), the progress text
 * naming it (ExposeOptions::Progress). Cancel: SetAbortExecute(1) from a progress observer is
 * seen at the next step; the cancel flag (SetCancelFlag; default cw::GlobalCancel(), the CLI's
 * Ctrl-C) inside every phase, exact cuts included. A cancelled run ends with an empty output
 * and a warning, GetCancelled() true and RequestData returning 1 (an abort, not an error: no
 * executive error); call Modified() before running again. Errors (an empty model, no targets, a
 * target the model lacks, no rig, a rig of another model, no view that shows the targets) are
 * reported with vtkErrorMacro and kept in GetLastError(); the output is then empty.
 */
#ifndef vtkCwExposeFilter_h
#define vtkCwExposeFilter_h

#include "cwexpose_export.h"
#include "vtkCwExposeInputsAlgorithm.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#ifndef __VTK_WRAP__
#include "cwCamera.h"
#include "cwExpose.h"
#include <memory>
#include <optional>
#endif

class vtkCamera;
class vtkPartitionedDataSetCollection;

class CWEXPOSE_EXPORT vtkCwExposeFilter : public vtkCwExposeInputsAlgorithm
{
public:
  static vtkCwExposeFilter* New();
  vtkTypeMacro(vtkCwExposeFilter, vtkCwExposeInputsAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The cut model. */
  vtkPartitionedDataSetCollection* GetOutput();
  vtkPartitionedDataSetCollection* GetOutput(int port);
  ///@}

  ///@{
  /**
   * The view to expose from (the studio's "Expose from this view"): its position, focal point,
   * view-up and view angle. Default null: view selection among the rig's views, else 14
   * candidate views. The filter reads the camera when it runs (its MTime counts); from C++,
   * SetCameraParameters gives the numbers themselves. Either replaces the other; null clears both.
   */
  void SetCamera(vtkCamera* camera);
  vtkCamera* GetCamera();
  ///@}

  ///@{
  /** The given camera's view name in the report. Default "camera". */
  vtkSetStdStringFromCharMacro(CameraName);
  vtkGetCharFromStdStringMacro(CameraName);
  ///@}

  ///@{
  /** A view ray every RayStride pixels for the solver. Default 4; range [1, 64]. */
  vtkSetClampMacro(RayStride, int, 1, 64);
  vtkGetMacro(RayStride, int);
  ///@}

  ///@{
  /** A target counts as exposed at this visibility ratio. Default 0.9; range [0, 1]. */
  vtkSetClampMacro(VisibilityGoal, double, 0.0, 1.0);
  vtkGetMacro(VisibilityGoal, double);
  ///@}

  ///@{
  /**
   * Views tried in order of energy until one exposes every target without cutting it loose.
   * Default 3; range [1, 1000].
   */
  vtkSetClampMacro(ViewsToTry, int, 1, 1000);
  vtkGetMacro(ViewsToTry, int);
  ///@}

  ///@{
  /** Verification rounds that add rays and re-solve. Default 2; range [0, 100]. */
  vtkSetClampMacro(RepairRounds, int, 0, 100);
  vtkGetMacro(RepairRounds, int);
  ///@}

  ///@{
  /**
   * Cut on the interactive path (convex clipping, capped) instead of the exact CGAL one:
   * minutes faster on atlas-sized parts. Default off.
   */
  vtkSetMacro(InteractiveCuts, bool);
  vtkGetMacro(InteractiveCuts, bool);
  vtkBooleanMacro(InteractiveCuts, bool);
  ///@}

  /** The last run's exposure as JSON (the output's "CutawayExpose"); "" after a failure. */
  const char* GetExposeJson() const { return this->ExposeJson.c_str(); }

  vtkMTimeType GetMTime() override;

#ifndef __VTK_WRAP__
  /**
   * The view to expose from, as numbers (C++): kept bit for bit (a vtkCamera normalizes the
   * view-up), so a caller's camera comes back as it gave it. Replaces SetCamera's camera.
   */
  void SetCameraParameters(const cw::CameraParameters& camera);
  /** The last run's result (part indices of the input). */
  const cwcli::ExposeResult& GetResult() const
  {
    return this->Result;
  }
  /** The last run's views (names, cameras, occlusion graphs, timings). */
  const std::vector<cwcli::ExposeView>& GetViews() const;
  /** Whether the last run's views were the rig's saved views. */
  bool GetViewsFromRig() const
  {
    return this->ViewsFromRig;
  }
  /** Seconds the last run spent preparing (graphs, rays, contacts). */
  double GetPrepareSeconds() const
  {
    return this->PrepareSeconds;
  }
#endif

protected:
  vtkCwExposeFilter();
  ~vtkCwExposeFilter() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkSmartPointer<vtkCamera> Camera;
  std::string CameraName = "camera";
  int RayStride = 4;
  double VisibilityGoal = 0.9;
  int ViewsToTry = 3;
  int RepairRounds = 2;
  bool InteractiveCuts = false;
  std::string ExposeJson;
#ifndef __VTK_WRAP__
  std::optional<cw::CameraParameters> GivenCamera;
  cwcli::ExposeResult Result;
  std::unique_ptr<cwcli::ExposeSession> Session; ///< the last run's, for its views
  bool ViewsFromRig = false;
  double PrepareSeconds = 0.0;
#endif

private:
  vtkCwExposeFilter(const vtkCwExposeFilter&) = delete;
  void operator=(const vtkCwExposeFilter&) = delete;
};

#endif
