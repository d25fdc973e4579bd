/**
 * @class vtkCwInsetSolver
 * @brief The automatic cutaway of a model for a set of targets from one view (Li et al. 2007,
 * sections 5.3 and 7.2): solved cut parameters with inset constraints, applied exactly, with
 * the small components the cuts separated removed.
 *
 * Input 0: the model (vtkPartitionedDataSetCollection, one partition per part, named as in
 * the rig). Output 0: the cut model, same parts in the same order; parts cut away or cut loose
 * have empty meshes; cut parts carry the cell array "cut_surface" (1 on caps). The solved cuts
 * are in GetSolution() (GetSolution().Final; Initial is the start of the animation).
 *
 * Parameters (each re-executes when changed): the rig (SetRig), the view (SetCamera, image
 * size SetSize), the occlusion graph of that view (SetOcclusionGraph; without one there are no
 * inset constraints, the targets are still exposed), the targets by name (SetTargets).
 * The occlusion graph needs pictures, so it comes from outside (widgets/render,
 * cw::ComputeVisibilityGraph); the solver itself renders nothing.
 *
 * Wrapped languages (Python) give the rig and the camera as JSON (cwRig.h, cwCamera.h: the
 * files `cutaway rig` and `--camera` use; vtkCwRigFilter's "CutawayRig" field data holds the
 * former) or the camera as numbers (a vtkCamera's GetPosition(), ...), and the targets one
 * by one (AddTarget). The occlusion graph has no wrapped setter yet.
 */
#ifndef vtkCwInsetSolver_h
#define vtkCwInsetSolver_h

#include "cwCamera.h"
#include "cwCutawayModel.h"
#include "cwInsetSolver.h"
#include "cwOcclusionGraph.h"
#include "cwRig.h"
#include "cwinset_export.h"

#include <vtkPartitionedDataSetCollectionAlgorithm.h>

#include <string>
#include <vector>

class CWINSET_EXPORT vtkCwInsetSolver : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkCwInsetSolver* New();
  vtkTypeMacro(vtkCwInsetSolver, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The rig of the model (mappings by part name). Required. */
  void SetRig(const cw::Rig& rig);
  /** The view. Default: cw::CameraParameters{} (from +Z). */
  void SetCamera(const cw::CameraParameters& camera);
  /** The occlusion graph of the view; an empty graph (default) means no insets. */
  void SetOcclusionGraph(const cw::OcclusionGraph& graph);
  /** Target part names; at least one, each a part of the input. */
  void SetTargets(const std::vector<std::string>& targets);

  /**
   * The rig as rig JSON. Malformed JSON or a bad field is an error (vtkErrorMacro naming the
   * part and field) and returns false, the rig unchanged.
   */
  bool SetRigJson(const char* json);
  /** The view as camera JSON; an error (false, view unchanged) as SetRigJson. */
  bool SetCameraJson(const char* json);
  /** The view as a vtkCamera states it; view angle in degrees (vertical), in (0, 180). */
  void SetCamera(
    const double position[3], const double focalPoint[3], const double viewUp[3], double viewAngle);
  /** Adds one target part name. */
  void AddTarget(const char* name);
  void RemoveAllTargets();
  int GetNumberOfTargets() const { return static_cast<int>(this->Targets.size()); }

  ///@{
  /** Image size the rays are cast for, pixels. Default 512 x 512; range [1, 8192]. */
  vtkSetClampMacro(Width, int, 1, 8192);
  vtkGetMacro(Width, int);
  vtkSetClampMacro(Height, int, 1, 8192);
  vtkGetMacro(Height, int);
  ///@}
  ///@{
  /** A ray through every RayStride-th pixel. Default 4; range [1, 64]. */
  vtkSetClampMacro(RayStride, int, 1, 64);
  vtkGetMacro(RayStride, int);
  ///@}
  ///@{
  /** Inset amount, fraction of a part's largest cutting extent (section 5.3). Default 0.05;
   * range [0, 0.5]. */
  vtkSetClampMacro(InsetFraction, double, 0.0, 0.5);
  vtkGetMacro(InsetFraction, double);
  ///@}
  ///@{
  /** Cut-loose components below this fraction of the model's bounding-box volume are removed
   * (section 7.2). Default 0.1; range [0, 1]. */
  vtkSetClampMacro(LooseVolumeFraction, double, 0.0, 1.0);
  vtkGetMacro(LooseVolumeFraction, double);
  ///@}

  /** The solved cuts of the last run, per part in input order. */
  const cw::AutomaticCutaway& GetSolution() const { return this->Solution; }
  /** Which parts were cut, removed, cut loose in the last run. */
  const cw::CutawayModel& GetCutModel() const { return this->Result; }

protected:
  vtkCwInsetSolver();
  ~vtkCwInsetSolver() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  cw::Rig Rig;
  bool HasRig = false;
  cw::CameraParameters Camera;
  cw::OcclusionGraph Graph;
  std::vector<std::string> Targets;
  int Width = 512;
  int Height = 512;
  int RayStride = 4;
  double InsetFraction = 0.05;
  double LooseVolumeFraction = 0.1;
  cw::AutomaticCutaway Solution;
  cw::CutawayModel Result;

private:
  vtkCwInsetSolver(const vtkCwInsetSolver&) = delete;
  void operator=(const vtkCwInsetSolver&) = delete;
};

#endif
