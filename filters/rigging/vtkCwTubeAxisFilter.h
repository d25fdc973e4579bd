/**
 * @class vtkCwTubeAxisFilter
 * @brief Primary axis of a long, narrow part: its Verroust-Lazarus skeletal curve with a
 * frame per vertex (Li et al. 2007, section 5.1, "Tubular cutting volumes").
 *
 * Input: a vtkPolyData surface (polygons and/or strips; several connected components are
 * joined, see cwSkeletalCurve.h). Output: one polyline, ordered from the extremal point, with
 * point-data arrays "Tangent", "Normal", "Binormal" (unit 3-vectors) and "Radius" (largest
 * distance of the level-set cluster's vertices from the curve point), and field data
 * "GeodesicExtent", "MeanRadius" (one value each). An empty input gives an empty output; an
 * input whose curve has fewer than two points is an error.
 *
 * The work is done by the VTK-free kernel cw::ExtractSkeletalCurve; this filter converts,
 * validates and reports errors.
 */
#ifndef vtkCwTubeAxisFilter_h
#define vtkCwTubeAxisFilter_h

#include "cwrigging_export.h"

#include <vtkPolyDataAlgorithm.h>

class CWRIGGING_EXPORT vtkCwTubeAxisFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkCwTubeAxisFilter* New();
  vtkTypeMacro(vtkCwTubeAxisFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FrameModes
  {
    FRENET = 0,              ///< Frenet where bent, parallel transport where straight
    ROTATION_MINIMIZING = 1, ///< parallel transport along the whole curve
  };

  ///@{
  /**
   * Number of level-set intervals of geodesic distance; 0 chooses it from the part (geodesic
   * extent / estimated tube radius, clamped to [8, 64]). Default 0; range [0, 4096]
   * (1 counts as 2).
   */
  vtkSetClampMacro(NumberOfIntervals, int, 0, 4096);
  vtkGetMacro(NumberOfIntervals, int);
  ///@}

  ///@{
  /** Laplacian smoothing passes over the curve, end points fixed. Default 3; range [0, 1000]. */
  vtkSetClampMacro(SmoothingIterations, int, 0, 1000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Curvature times curve length below which the curve counts as straight at a vertex, where
   * the frame is transported instead of Frenet. Dimensionless; default 0.5; range [0, 1e6].
   */
  vtkSetClampMacro(CurvatureThreshold, double, 0.0, 1e6);
  vtkGetMacro(CurvatureThreshold, double);
  ///@}

  ///@{
  /** How frames are chosen. Default ROTATION_MINIMIZING (Frenet normals flip at inflections). */
  vtkSetClampMacro(FrameMode, int, FRENET, ROTATION_MINIMIZING);
  vtkGetMacro(FrameMode, int);
  void SetFrameModeToFrenet() { this->SetFrameMode(FRENET); }
  void SetFrameModeToRotationMinimizing() { this->SetFrameMode(ROTATION_MINIMIZING); }
  ///@}

  ///@{
  /**
   * Points closer than this fraction of the bounding-box diagonal are merged before the
   * geodesic graph is built. Default 1e-7; range [0, 1e-2].
   */
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1e-2);
  vtkGetMacro(MergeTolerance, double);
  ///@}

protected:
  vtkCwTubeAxisFilter() = default;
  ~vtkCwTubeAxisFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfIntervals = 0;
  int SmoothingIterations = 3;
  double CurvatureThreshold = 0.5;
  int FrameMode = ROTATION_MINIMIZING;
  double MergeTolerance = 1e-7;

private:
  vtkCwTubeAxisFilter(const vtkCwTubeAxisFilter&) = delete;
  void operator=(const vtkCwTubeAxisFilter&) = delete;
};

#endif
