/**
 * @class vtkCwJoinParts
 * @brief Stitches two parts along an open boundary contour of each into one watertight
 * surface (Funkhouser et al. 2004, section 6.2).
 *
 * The VTK adaptor of cw::JoinParts (cwJoinParts.h). Input port 0: part A; input port 1
 * (SetPartBConnection / SetPartBData): part B; both vtkPolyData with polygons (fan-
 * triangulated; exactly coincident points are merged first, so a file's split vertices do not
 * read as boundaries). Output: A's triangles, B's (reversed when B faced the other way), the
 * fillet triangles, with the cell array "JoinOrigin" (0 A, 1 B, 2 fillet).
 */
#ifndef vtkCwJoinParts_h
#define vtkCwJoinParts_h

#include "cwJoinParts.h"
#include "cwattach_export.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

class CWATTACH_EXPORT vtkCwJoinParts : public vtkPolyDataAlgorithm
{
public:
  static vtkCwJoinParts* New();
  vtkTypeMacro(vtkCwJoinParts, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Part B (input port 1).
  void SetPartBConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetPartBData(vtkDataObject* part) { this->SetInputData(1, part); }

  ///@{
  /// Boundary loop of A / B to join, or -1 (default): the pair with the closest vertices.
  vtkSetClampMacro(LoopA, int, -1, VTK_INT_MAX);
  vtkGetMacro(LoopA, int);
  vtkSetClampMacro(LoopB, int, -1, VTK_INT_MAX);
  vtkGetMacro(LoopB, int);
  ///@}

  ///@{
  /// Blend vertices within this distance of the seam (model units). Default 0 (off); >= 0.
  vtkSetClampMacro(SmoothingDistance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SmoothingDistance, double);
  ///@}

  ///@{
  /// Weight of the neighbours' average per blending step. Default 0.5; [0, 1].
  vtkSetClampMacro(SmoothingWeight, double, 0.0, 1.0);
  vtkGetMacro(SmoothingWeight, double);
  ///@}

  ///@{
  /// Blending iterations. Default 10; 0..10000.
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  /// The polygons of a surface as indexed triangles (fan-triangulated, exactly coincident
  /// points merged), and back.
  static cw::IndexedMesh ToTriangleMesh(vtkPolyData* mesh);
  static vtkSmartPointer<vtkPolyData> ToPolyData(const cw::JoinResult& result);

  /// Fillet size, orientation flip, closest pair of the last update.
  const cw::JoinResult& GetResult() const { return this->Result; }

protected:
  vtkCwJoinParts();
  ~vtkCwJoinParts() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int LoopA = -1;
  int LoopB = -1;
  double SmoothingDistance = 0.0;
  double SmoothingWeight = 0.5;
  int SmoothingIterations = 10;
  cw::JoinResult Result;

private:
  vtkCwJoinParts(const vtkCwJoinParts&) = delete;
  void operator=(const vtkCwJoinParts&) = delete;
};

#endif
