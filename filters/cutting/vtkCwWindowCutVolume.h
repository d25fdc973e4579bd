/**
 * @class vtkCwWindowCutVolume
 * @brief The freeform window cutting volume of a shell (Li et al. 2007, section 5.1): the
 * region inside a bounding curve on the shell, eroded toward its centroid by U, thickened to
 * both sides of the shell into a closed volume (cwWindowCut.h).
 *
 * Input 0: the shell, vtkPolyData. Input 1 (SetBoundingCurveConnection): the closed bounding
 * curve, vtkPolyData whose points are the curve in order (a polyline's points). Output: the
 * cutting volume as vtkCwCutFilter's port 1 wants it (closed triangles, convex cells in field
 * data: cw::CuttingVolumeToPolyData); empty when the window is closed (U = 1). The erosion
 * levels are kept while the shell and the curve are unchanged, so dragging U is cheap. The
 * four-sided (geodesic) window and the automatic curve from a view are not implemented.
 */
#ifndef vtkCwWindowCutVolume_h
#define vtkCwWindowCutVolume_h

#include "cwcutting_export.h"

#include <vtkPolyDataAlgorithm.h>

#include <memory>

namespace cw
{
class FreeformWindow;
}

class CWCUTTING_EXPORT vtkCwWindowCutVolume : public vtkPolyDataAlgorithm
{
public:
  static vtkCwWindowCutVolume* New();
  vtkTypeMacro(vtkCwWindowCutVolume, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetBoundingCurveConnection(vtkAlgorithmOutput* output)
  {
    this->SetInputConnection(1, output);
  }
  void SetBoundingCurveData(vtkDataObject* curve) { this->SetInputData(1, curve); }

  ///@{
  /** Erosion parameter: 0 the whole window, 1 closed. Default 0; range [0, 1]. */
  vtkSetClampMacro(U, double, 0.0, 1.0);
  vtkGetMacro(U, double);
  ///@}
  ///@{
  /**
   * Half thickness of the volume on each side of the shell, model units; 0 (default) takes
   * the shell's mean edge length. Range [0, inf).
   */
  vtkSetClampMacro(Offset, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Offset, double);
  ///@}
  ///@{
  /** Precomputed erosion levels. Default 16; range [2, 256]. */
  vtkSetClampMacro(Levels, int, 2, 256);
  vtkGetMacro(Levels, int);
  ///@}

protected:
  vtkCwWindowCutVolume();
  ~vtkCwWindowCutVolume() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double U = 0.0;
  double Offset = 0.0;
  int Levels = 16;

private:
  std::unique_ptr<cw::FreeformWindow> Window;
  vtkMTimeType WindowTime = 0; ///< max of the inputs' MTimes when Window was built
  double WindowOffset = -1.0;
  int WindowLevels = 0;

  vtkCwWindowCutVolume(const vtkCwWindowCutVolume&) = delete;
  void operator=(const vtkCwWindowCutVolume&) = delete;
};

#endif
