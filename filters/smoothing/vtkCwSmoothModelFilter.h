/**
 * @class vtkCwSmoothModelFilter
 * @brief Smooths a model's segmentation-derived parts (cw::SmoothModel, issue 18) as a pipeline
 * step: the CLI's --smooth between the reader and the rest (vtkCwModelReader -> this ->
 * vtkCwRigFilter ...).
 *
 * Input 0 / output 0: the model (vtkPartitionedDataSetCollection). The output has the input's
 * parts, names, groups and field data; each smoothed part gets new points (the input is left as
 * it is), the others are shared with the input.
 *
 * GetSmoothed() / GetSkipped(): parts smoothed / left alone by the last run (cw::SmoothReport).
 * An empty input gives an empty output.
 */
#ifndef vtkCwSmoothModelFilter_h
#define vtkCwSmoothModelFilter_h

#include "cwsmoothing_export.h"

#include <vtkPartitionedDataSetCollectionAlgorithm.h>

class CWSMOOTHING_EXPORT vtkCwSmoothModelFilter : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkCwSmoothModelFilter* New();
  vtkTypeMacro(vtkCwSmoothModelFilter, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Windowed-sinc iterations (cw::SmoothParameters::Iterations). Default 20; range [1, 500]. */
  vtkSetClampMacro(Iterations, int, 1, 500);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /** Pass band on normalized coordinates; smaller smooths more. Default 0.01; range (0, 2]. */
  vtkSetClampMacro(PassBand, double, 1e-6, 2.0);
  vtkGetMacro(PassBand, double);
  ///@}

  ///@{
  /** Also smooth parts that are not uniformly triangulated (CAD tessellations). Default off. */
  vtkSetMacro(AllParts, bool);
  vtkGetMacro(AllParts, bool);
  vtkBooleanMacro(AllParts, bool);
  ///@}

  /** Parts smoothed by the last run. */
  vtkGetMacro(Smoothed, int);
  /** Parts left alone by the last run (no polygons, or not uniformly triangulated). */
  vtkGetMacro(Skipped, int);

protected:
  vtkCwSmoothModelFilter();
  ~vtkCwSmoothModelFilter() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Iterations = 20;
  double PassBand = 0.01;
  bool AllParts = false;
  int Smoothed = 0;
  int Skipped = 0;

private:
  vtkCwSmoothModelFilter(const vtkCwSmoothModelFilter&) = delete;
  void operator=(const vtkCwSmoothModelFilter&) = delete;
};

#endif
