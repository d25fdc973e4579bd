/**
 * @class vtkCwCutFilter
 * @brief The cut of one part (Li et al. 2007, section 5.1): part minus cutting volume, with
 * the cut surface capped.
 *
 * Input 0: the part, a vtkPolyData surface (polygons and/or strips; may be open, as CAD and
 * atlas parts usually are). Input 1 (SetCuttingVolumeConnection): the cutting volume, a
 * closed, outward-oriented vtkPolyData (e.g. a cw::CuttingVolume). Output: the remaining
 * part surface followed by the cap faces, triangles, with cell arrays "cut_surface"
 * (unsigned char: 1 on caps, 0 elsewhere; what the illustrative renderer shades) and
 * "Normals" (unit, outward from the remaining solid). An empty part gives an empty output;
 * a missing or open cutting volume, or self-intersecting input, is an error.
 *
 * How "inside" is decided for open parts: see cwCut.h (generalized winding number of the
 * part's triangles at each cap face's centroid, |w| > WindingThreshold).
 *
 * Two paths (SetMethod): Exact, CGAL corefinement (cwCut.h), for export; Interactive, the
 * part clipped by the volume's convex cells and capped by constrained triangulations of their
 * faces (cwInteractiveCut.h), fast enough to drag a cut (section 7.1). Both give the same
 * picture up to tessellation. The interactive path needs the volume's convex cells in field
 * data (cw::CuttingVolumeToPolyData) or a convex volume; it keeps the part's winding-number
 * hierarchy between runs while the part (pointer and MTime) is unchanged. A third method,
 * ExactElseInteractive, cuts exactly and, when corefinement refuses the part (self-
 * intersecting) or gives up (TimeLimit), on the interactive path instead, capped
 * (cwCappedCut.h); GetFallback() then says why (cw::CutModel and pipeline cut steps warn
 * with it).
 */
#ifndef vtkCwCutFilter_h
#define vtkCwCutFilter_h

#include "cwResourceLimits.h" // cw::CancelFlag, cw::Cancelled
#include "cwcutting_export.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>
#include <string>

namespace cw
{
class InteractiveCutter;
}

class CWCUTTING_EXPORT vtkCwCutFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkCwCutFilter* New();
  vtkTypeMacro(vtkCwCutFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The cutting volume (input port 1). */
  void SetCuttingVolumeConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetCuttingVolumeData(vtkDataObject* volume) { this->SetInputData(1, volume); }

  ///@{
  /**
   * A cutting-volume face becomes a cap where |generalized winding number| of the part at its
   * centroid exceeds this. Dimensionless; default 0.5; range [0.01, 0.99].
   */
  vtkSetClampMacro(WindingThreshold, double, 0.01, 0.99);
  vtkGetMacro(WindingThreshold, double);
  ///@}

  ///@{
  /**
   * Exact path: seconds the corefinement may run before the filter gives up with an error;
   * 0 (default) for no limit. Range [0, inf). GetAbortExecute() is honoured inside it too.
   */
  vtkSetClampMacro(TimeLimit, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TimeLimit, double);
  ///@}

  ///@{
  /**
   * Exact path: the cancel flag polled during the cut (null, the default: cw::GlobalCancel()).
   * When it is set mid-cut the filter stops with an error and GetCancelled() is true; the
   * caller throws cw::Cancelled (cw::CutModel and the pipeline's cut step do).
   */
  void SetCancelFlag(const cw::CancelFlag* flag) { this->CancelFlag = flag; }
  bool GetCancelled() const { return this->Cancelled; }
  ///@}

  enum Methods
  {
    Exact = 0,
    Interactive = 1,
    ExactElseInteractive = 2
  };
  ///@{
  /**
   * Exact (CGAL corefinement; closed parts give closed results), Interactive (convex
   * clipping; for dragging) or ExactElseInteractive (exact, the interactive cut standing in
   * where corefinement refuses the part or gives up; needs the volume's convex cells).
   * Default Exact.
   */
  vtkSetClampMacro(Method, int, Exact, ExactElseInteractive);
  vtkGetMacro(Method, int);
  void SetMethodToExact() { this->SetMethod(Exact); }
  void SetMethodToInteractive() { this->SetMethod(Interactive); }
  void SetMethodToExactElseInteractive() { this->SetMethod(ExactElseInteractive); }
  ///@}

  /**
   * ExactElseInteractive: why the last run's exact cut was not made and the interactive one
   * stood in; empty when the exact cut was made (or another method ran).
   */
  const std::string& GetFallback() const { return this->Fallback; }

protected:
  vtkCwCutFilter();
  ~vtkCwCutFilter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double WindingThreshold = 0.5;
  int Method = Exact;
  double TimeLimit = 0.0;
  const cw::CancelFlag* CancelFlag = nullptr;
  bool Cancelled = false;
  std::string Fallback;

private:
  std::unique_ptr<cw::InteractiveCutter> Cutter; ///< for CutterPart at CutterTime
  const void* CutterPart = nullptr;
  vtkMTimeType CutterTime = 0;

  vtkCwCutFilter(const vtkCwCutFilter&) = delete;
  void operator=(const vtkCwCutFilter&) = delete;
};

#endif
