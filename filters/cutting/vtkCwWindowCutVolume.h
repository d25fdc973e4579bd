/**
 * @class vtkCwWindowCutVolume
 * @brief The window cutting volume of a shell (Li et al. 2007, section 5.1). Freeform mode
 * (default): the region inside a bounding curve on the shell, eroded toward its centroid by U,
 * thickened to both sides of the shell into a closed volume (cwWindowCut.h). Four-sided mode:
 * the curve split at four corners, a precomputed grid of geodesic paths between opposing
 * segments, and the rectangle [U0, U1] x [V0, V1] mapped through it to the window boundary
 * (cwFourSidedWindow.h), thickened the same way.
 *
 * Input 0: the shell, vtkPolyData. Input 1 (SetBoundingCurveConnection): the closed bounding
 * curve, vtkPolyData whose points are the curve in order (a polyline's points). Output: the
 * cutting volume as vtkCwCutFilter's port 1 wants it (closed triangles, convex cells in field
 * data: cw::CuttingVolumeToPolyData); empty when the window is closed (U = 1, or an empty
 * rectangle). The erosion levels and the geodesic grid are kept while the shell, the curve and
 * the parameters they depend on (Offset, Levels, Direction, Region; Offset, Paths, Corners,
 * Region) are unchanged, so dragging U or the rectangle is cheap.
 */
#ifndef vtkCwWindowCutVolume_h
#define vtkCwWindowCutVolume_h

#include "cwcutting_export.h"

#include <vtkPolyDataAlgorithm.h>

class vtkPolyData;

#include <memory>

namespace cw
{
class FourSidedWindow;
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

  enum Modes
  {
    FREEFORM = 0,
    FOUR_SIDED = 1
  };
  ///@{
  /** Window kind: FREEFORM (default) or FOUR_SIDED. */
  vtkSetClampMacro(Mode, int, FREEFORM, FOUR_SIDED);
  vtkGetMacro(Mode, int);
  void SetModeToFreeform() { this->SetMode(FREEFORM); }
  void SetModeToFourSided() { this->SetMode(FOUR_SIDED); }
  ///@}

  ///@{
  /** Freeform erosion parameter: 0 the whole window, 1 closed. Default 0; range [0, 1]. */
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
  /**
   * Freeform window: the direction the window is lifted onto the shell along, toward the side
   * it is seen from (for a curve found from a view, the view's direction toward the camera);
   * the volume's sheets are offset along it too. (0, 0, 0) (default) takes the normal of the
   * curve's best-fit plane. Model axes, any length.
   */
  vtkSetVector3Macro(Direction, double);
  vtkGetVector3Macro(Direction, double);
  ///@}
  enum Regions
  {
    AUTO = 0,
    SURFACE = 1,
    PLANAR = 2
  };
  ///@{
  /**
   * Where the window's region is made: SURFACE, on the shell (freeform eroded along it,
   * four-sided the grid's cells on it; sheets along the surface normals, the paper's); PLANAR,
   * in the curve's best-fit plane lifted along Direction (sheets along Direction when it is
   * set: a prism along the view); AUTO (default), SURFACE unless its sheets fold over at the
   * offset (cwWindowCut.h), then PLANAR.
   */
  vtkSetClampMacro(Region, int, AUTO, PLANAR);
  vtkGetMacro(Region, int);
  void SetRegionToAuto() { this->SetRegion(AUTO); }
  void SetRegionToSurface() { this->SetRegion(SURFACE); }
  void SetRegionToPlanar() { this->SetRegion(PLANAR); }
  ///@}
  ///@{
  /** Precomputed erosion levels (freeform). Default 16; range [2, 256]. */
  vtkSetClampMacro(Levels, int, 2, 256);
  vtkGetMacro(Levels, int);
  ///@}
  ///@{
  /**
   * Four-sided window rectangle [U0, U1] x [V0, V1]: (0, 1, 0, 1) (default) the whole window,
   * an empty rectangle (U1 <= U0 or V1 <= V0) closes it. Each in [0, 1].
   */
  vtkSetClampMacro(U0, double, 0.0, 1.0);
  vtkGetMacro(U0, double);
  vtkSetClampMacro(U1, double, 0.0, 1.0);
  vtkGetMacro(U1, double);
  vtkSetClampMacro(V0, double, 0.0, 1.0);
  vtkGetMacro(V0, double);
  vtkSetClampMacro(V1, double, 0.0, 1.0);
  vtkGetMacro(V1, double);
  ///@}
  ///@{
  /**
   * Four-sided window corners: indices of the curve's points at (u, v) = (0, 0), (1, 0),
   * (1, 1), (0, 1), in cyclic order along the curve; all -1 (default) picks the points nearest
   * the corners of the curve's best-fit rectangle.
   */
  vtkSetVector4Macro(Corners, int);
  vtkGetVector4Macro(Corners, int);
  ///@}
  ///@{
  /** Four-sided window: geodesic paths of the grid per direction. Default 16; range [2, 256]. */
  vtkSetClampMacro(Paths, int, 2, 256);
  vtkGetMacro(Paths, int);
  ///@}

protected:
  vtkCwWindowCutVolume();
  ~vtkCwWindowCutVolume() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestFourSided(
    vtkPolyData* shell, vtkPolyData* curve, vtkMTimeType time, vtkPolyData* output);

  int Mode = FREEFORM;
  double U = 0.0;
  double Offset = 0.0;
  int Levels = 16;
  double Direction[3] = { 0.0, 0.0, 0.0 };
  double U0 = 0.0, U1 = 1.0, V0 = 0.0, V1 = 1.0;
  int Corners[4] = { -1, -1, -1, -1 };
  int Paths = 16;
  int Region = AUTO;

private:
  std::unique_ptr<cw::FreeformWindow> Window;
  vtkMTimeType WindowTime = 0; ///< max of the inputs' MTimes when Window was built
  double WindowOffset = -1.0;
  int WindowLevels = 0;
  double WindowDirection[3] = { 0.0, 0.0, 0.0 };
  int WindowRegion = -1;
  std::unique_ptr<cw::FourSidedWindow> FourSided;
  vtkMTimeType FourSidedTime = 0;
  double FourSidedOffset = -1.0;
  int FourSidedPaths = 0;
  int FourSidedCorners[4] = { 0, 0, 0, 0 };
  int FourSidedRegion = -1;

  vtkCwWindowCutVolume(const vtkCwWindowCutVolume&) = delete;
  void operator=(const vtkCwWindowCutVolume&) = delete;
};

#endif
