/**
 * @class vtkCwOptimalAligner
 * @brief Places a part onto a target: the transform minimizing the sum of squared distances
 * between the two surfaces (Funkhouser et al. 2004, section 6.1), or the PCA baseline.
 *
 * The VTK adaptor of cw::AlignOptimal / cw::AlignPca (cwOptimalAlignment.h). Input port 0: the
 * source surface (vtkPolyData, its polygons); input port 1 (SetTargetConnection /
 * SetTargetData): the target surface. Output: a copy of the source with its points mapped onto
 * the target (polygon order reversed when the transform mirrors), and field data
 * "AlignmentMatrix" (16 doubles, row-major 4 x 4 source-to-target), "AlignmentDistance" (the
 * SSD distance at the result), "AlignmentMirror" (0 or 1). The same numbers come from
 * GetMatrix(), GetDistance(), GetMirror() and GetResult().
 *
 * Progress: 0.1 once the surfaces are converted, then the kernel's stages
 * (cw::AlignmentParameters::Progress: rasterizing, harmonics, correlations, each candidate's
 * refinement, the surface ICP) in the remaining 0.9, the progress text naming the stage.
 */
#ifndef vtkCwOptimalAligner_h
#define vtkCwOptimalAligner_h

#include "cwOptimalAlignment.h"
#include "cwalignment_export.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <array>

class vtkMatrix4x4;

class CWALIGNMENT_EXPORT vtkCwOptimalAligner : public vtkPolyDataAlgorithm
{
public:
  static vtkCwOptimalAligner* New();
  vtkTypeMacro(vtkCwOptimalAligner, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    SSD = 0, ///< SO(3) correlation of the SSD functions + refinement (section 6.1)
    PCA = 1  ///< principal axes with heaviest-side flips (the section 8.3 baseline)
  };

  ///@{
  /// How the rotation is found. Default SSD.
  vtkSetClampMacro(Method, int, SSD, PCA);
  vtkGetMacro(Method, int);
  void SetMethodToSSD() { this->SetMethod(SSD); }
  void SetMethodToPCA() { this->SetMethod(PCA); }
  ///@}

  ///@{
  /// Voxels per side of the SSD grids. Default 64; even, 16..256 (odd sizes are rejected).
  vtkSetClampMacro(GridSize, int, 16, 256);
  vtkGetMacro(GridSize, int);
  ///@}

  ///@{
  /// SO(3) bandwidth (harmonic degrees < B, a (2B)^3 rotation grid). Default 16; 4..32.
  vtkSetClampMacro(Bandwidth, int, 4, 32);
  vtkGetMacro(Bandwidth, int);
  ///@}

  ///@{
  /// Consider mirrored sources. Default on.
  vtkSetMacro(AllowMirror, bool);
  vtkGetMacro(AllowMirror, bool);
  vtkBooleanMacro(AllowMirror, bool);
  ///@}

  ///@{
  /// SSD: take the rotation of an affine ICP fit (a stretched class member), not of the best
  /// rigid fit (cw::AlignmentParameters::Anisotropic). Default on.
  vtkSetMacro(Anisotropic, bool);
  vtkGetMacro(Anisotropic, bool);
  vtkBooleanMacro(Anisotropic, bool);
  ///@}

  /// The target surface (input port 1).
  void SetTargetConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetTargetData(vtkDataObject* target) { this->SetInputData(1, target); }

  /// Results of the last update (identity, distance 0 before the first or for empty input).
  const cw::AlignmentResult& GetResult() const { return this->Result; }
  /// The row-major 4 x 4 source-to-target matrix (16 numbers; a tuple in Python).
  const double* GetMatrix() const VTK_SIZEHINT(16) { return this->Result.Matrix.data(); }
  /// The same matrix into a vtkMatrix4x4 (for vtkTransform, vtkTransformPolyDataFilter).
  void GetMatrix(vtkMatrix4x4* matrix) const;
  double GetDistance() const { return this->Result.Distance; }
  bool GetMirror() const { return this->Result.Mirror; }

  /// A copy of mesh with its points mapped by the row-major 4 x 4 matrix (double precision),
  /// polygon order reversed when the matrix mirrors, normals dropped (they no longer apply).
  static vtkSmartPointer<vtkPolyData> TransformPolyData(
    vtkPolyData* mesh, const std::array<double, 16>& matrix);

protected:
  vtkCwOptimalAligner();
  ~vtkCwOptimalAligner() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = SSD;
  int GridSize = 64;
  int Bandwidth = 16;
  bool AllowMirror = true;
  bool Anisotropic = true;
  cw::AlignmentResult Result;

private:
  vtkCwOptimalAligner(const vtkCwOptimalAligner&) = delete;
  void operator=(const vtkCwOptimalAligner&) = delete;
};

#endif
