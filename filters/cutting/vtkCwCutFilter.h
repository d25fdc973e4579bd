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
 * part's triangles at each cap face's centroid, |w| > WindingThreshold). This is the exact
 * path (CGAL corefinement), for export; the interactive path (section 7.1 dragging, <= 30 ms)
 * is not implemented yet.
 */
#ifndef vtkCwCutFilter_h
#define vtkCwCutFilter_h

#include "cwcutting_export.h"

#include <vtkPolyDataAlgorithm.h>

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

protected:
  vtkCwCutFilter();
  ~vtkCwCutFilter() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double WindingThreshold = 0.5;

private:
  vtkCwCutFilter(const vtkCwCutFilter&) = delete;
  void operator=(const vtkCwCutFilter&) = delete;
};

#endif
