/**
 * @class vtkCwSsdDescriptor
 * @brief The SSD shape descriptor of a surface (Funkhouser et al. 2004, sections 5 and 7.2).
 *
 * The VTK adaptor of the cw::ComputeSsdDescriptor kernel (cwSsdDescriptor.h). Input: a
 * vtkPolyData surface (its polygons). Output: a vtkTable with two float columns, "R" (the
 * rasterized, feature-weighted surface) and "E" (its squared Euclidean distance transform),
 * each 8 axial-flip components of (GridSize/2)^3 values, unit L2 norm; the table's field data
 * holds "SsdNormalization" (the 4x4 model-to-grid matrix, row-major). GetDescriptor() returns
 * the same numbers as a cw::SsdDescriptor for cw::SsdDistance and compression.
 *
 * Part-in-whole queries: cells whose value in the cell array SelectionArrayName is non-zero
 * are the selected faces, rasterized with Weight instead of 1.
 *
 * Ranking (a search by example): ComputeDistance() of two output tables is the SSD distance
 * minimized over axial flips, the number cw::SsdDistance gives; 0 for a model and itself.
 */
#ifndef vtkCwSsdDescriptor_h
#define vtkCwSsdDescriptor_h

#include "cwSsdDescriptor.h"
#include "cwshapesearch_export.h"

#include <vtkTableAlgorithm.h>

class vtkTable;

#include <string>

class CWSHAPESEARCH_EXPORT vtkCwSsdDescriptor : public vtkTableAlgorithm
{
public:
  static vtkCwSsdDescriptor* New();
  vtkTypeMacro(vtkCwSsdDescriptor, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Voxels per side of the grid. Default 64; even, 8..256 (odd values are rejected).
  vtkSetClampMacro(GridSize, int, 8, 256);
  vtkGetMacro(GridSize, int);
  ///@}

  ///@{
  /// Value of R on selected faces. Default 10; 1..1e6.
  vtkSetClampMacro(Weight, double, 1.0, 1.0e6);
  vtkGetMacro(Weight, double);
  ///@}

  ///@{
  /// Twice the RMS radius of the surface after scaling, in voxels. Default 32; 1..GridSize.
  vtkSetClampMacro(TwiceRmsRadius, double, 1.0, 256.0);
  vtkGetMacro(TwiceRmsRadius, double);
  ///@}

  ///@{
  /// Cell array marking the selected faces (non-zero = selected). Default "Selected"; an
  /// absent array selects nothing.
  vtkSetStdStringFromCharMacro(SelectionArrayName);
  vtkGetCharFromStdStringMacro(SelectionArrayName);
  ///@}

  /// The descriptor of the last update (GridSize 0 before the first, or for empty input).
  const cw::SsdDescriptor& GetDescriptor() const { return this->Descriptor; }

  /**
   * The SSD distance between two descriptors given as this filter's output tables (copies of
   * them, from filters with the same GridSize), minimized over the 8 axial flips. A table
   * without float columns "R" and "E" of one grid's size, or two of different grids, is an
   * error (vtkErrorMacro) and gives -1.
   */
  double ComputeDistance(vtkTable* a, vtkTable* b);

protected:
  vtkCwSsdDescriptor();
  ~vtkCwSsdDescriptor() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int GridSize = 64;
  double Weight = 10.0;
  double TwiceRmsRadius = 32.0;
  std::string SelectionArrayName = "Selected";
  cw::SsdDescriptor Descriptor;

private:
  vtkCwSsdDescriptor(const vtkCwSsdDescriptor&) = delete;
  void operator=(const vtkCwSsdDescriptor&) = delete;
};

#endif
