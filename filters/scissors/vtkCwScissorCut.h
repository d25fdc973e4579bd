/**
 * @class vtkCwScissorCut
 * @brief Intelligent scissors (Funkhouser et al. 2004, section 4): splits a triangle mesh into
 * parts along the least-cost closed cut through a paint stroke, refined by over-draw strokes,
 * or, in laser mode, through everything under the strokes.
 *
 * Input 0: a vtkPolyData surface (polygons and triangle strips are triangulated; vertices and
 * lines are ignored). The stroke is a parameter: SetStroke() (the first stroke) and
 * AddOverDrawStroke(), each a cw::Stroke (io/cwStroke.h: camera, viewport size, centreline in
 * pixels with origin top-left, radius in pixels); the setters call Modified(). From Python
 * (or any wrapped language) the same strokes are given as stroke JSON, the format of
 * `cutaway scissors --stroke` files (cwStroke.h): SetStrokeJson(), AddOverDrawStrokeJson().
 *
 * Output 0: the input geometry with a cell array "part" (int): the part of each cell, 0 for
 * the largest part, -1 for vertices, lines and cells without area. Output 1: the cut as
 * polylines (one closed polyline for scissors; the chains of the laser cuts).
 *
 * An empty input gives empty outputs. A missing stroke, a stroke whose ends do not lie on the
 * visible mesh, or a mesh with no closed contour through the stroke is an error
 * (vtkErrorMacro, RequestData returns 0). The work is done by cw::IntelligentScissors
 * (cwIntelligentScissors.h, where the edge cost and the search are described).
 */
#ifndef vtkCwScissorCut_h
#define vtkCwScissorCut_h

#include "cwScissorGraph.h"
#include "cwStroke.h"
#include "cwscissors_export.h"

#include <vtkPolyDataAlgorithm.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class CWSCISSORS_EXPORT vtkCwScissorCut : public vtkPolyDataAlgorithm
{
public:
  static vtkCwScissorCut* New();
  vtkTypeMacro(vtkCwScissorCut, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    SCISSORS = 0, ///< least-cost closed contour through the first stroke, over-draw refined
    LASER = 1,    ///< cut through every surface under every stroke
  };

  ///@{
  /** The first stroke (required). Replaces the previous one; over-draw strokes stay. */
  void SetStroke(const cw::Stroke& stroke);
  const cw::Stroke& GetStroke() const { return this->Stroke; }
  bool HasStroke() const { return this->StrokeSet; }
  /**
   * The first stroke as stroke JSON (cwStroke.h). Malformed JSON or a bad field is an error
   * (vtkErrorMacro naming the field) and returns false, the stroke unchanged. Empty (or null)
   * forgets the stroke, as a new filter has none (ParaView sets a text property's empty
   * default so).
   */
  bool SetStrokeJson(const char* json);
  ///@}

  ///@{
  /** Over-draw strokes (section 4.3), applied in order after the first stroke. */
  void AddOverDrawStroke(const cw::Stroke& stroke);
  /** An over-draw stroke as stroke JSON; an error (false, nothing added) as SetStrokeJson. */
  bool AddOverDrawStrokeJson(const char* json);
  void RemoveAllOverDrawStrokes();
  int GetNumberOfOverDrawStrokes() const { return static_cast<int>(this->OverDraw.size()); }
  ///@}

  ///@{
  /** Scissors or laser. Default SCISSORS. */
  vtkSetClampMacro(Mode, int, SCISSORS, LASER);
  vtkGetMacro(Mode, int);
  void SetModeToScissors() { this->SetMode(SCISSORS); }
  void SetModeToLaser() { this->SetMode(LASER); }
  ///@}

  ///@{
  /** Exponent alpha of the dihedral-angle term c_ang. Default 1; range [0, 10]. */
  vtkSetClampMacro(Alpha, double, 0.0, 10.0);
  vtkGetMacro(Alpha, double);
  ///@}

  ///@{
  /** Exponent beta of the distance-to-centreline term c_dist. Default 1; range [0, 10]. */
  vtkSetClampMacro(Beta, double, 0.0, 10.0);
  vtkGetMacro(Beta, double);
  ///@}

  ///@{
  /** Exponent gamma of the visibility term c_vis. Default 1; range [0, 10]. */
  vtkSetClampMacro(Gamma, double, 0.0, 10.0);
  vtkGetMacro(Gamma, double);
  ///@}

  ///@{
  /** Exponent delta of the facing term c_dot. Default 1; range [0, 10]. */
  vtkSetClampMacro(Delta, double, 0.0, 10.0);
  vtkGetMacro(Delta, double);
  ///@}

  ///@{
  /** c_vis of edges hidden when the stroke was drawn. Default 0.5 (paper); range [0.01, 1]. */
  vtkSetClampMacro(InvisibleFactor, double, 0.01, 1.0);
  vtkGetMacro(InvisibleFactor, double);
  ///@}

  ///@{
  /** c_dist on the stroke's centreline (1 at its border). Default 0.5; range [0.01, 1]. */
  vtkSetClampMacro(CentreFactor, double, 0.01, 1.0);
  vtkGetMacro(CentreFactor, double);
  ///@}

  ///@{
  /** Floor of c_ang and c_dot, so no edge is free. Default 0.05; range [0.001, 1]. */
  vtkSetClampMacro(MinimumFactor, double, 0.001, 1.0);
  vtkGetMacro(MinimumFactor, double);
  ///@}

  ///@{
  /**
   * Points closer than this fraction of the bounding-box diagonal are merged before the
   * search (real meshes duplicate vertices). Default 1e-7; range [0, 1e-2].
   */
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1e-2);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /**
   * Depth tolerance of the visibility test, in mean edge lengths. Default 0.5; range
   * [0, 100].
   */
  vtkSetClampMacro(DepthTolerance, double, 0.0, 100.0);
  vtkGetMacro(DepthTolerance, double);
  ///@}

  ///@{
  /** Worker threads of the search; 0: one per hardware thread. Default 0; range [0, 256]. */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** Results of the last execution. */
  int GetNumberOfParts() const { return this->NumberOfParts; }
  double GetContourCost() const { return this->ContourCost; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  int GetNumberOfWarnings() const { return static_cast<int>(this->Warnings.size()); }
  /** Warning i of the last execution, "" out of range. */
  const char* GetWarning(int i) const;

  vtkPolyData* GetContourOutput();

  /** The polygons and triangle strips of a surface as the kernel's indexed triangles (fans;
   * strips unrolled with alternating orientation), points kept as they are. */
  static cw::IndexedMesh ToIndexedMesh(vtkPolyData* mesh);
  /** The triangles labelled `part` (a ScissorResult's TriangleParts), points compacted. */
  static vtkSmartPointer<vtkPolyData> PartMesh(
    const cw::IndexedMesh& mesh, const std::vector<int>& labels, int part);

protected:
  vtkCwScissorCut();
  ~vtkCwScissorCut() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  cw::Stroke Stroke;
  bool StrokeSet = false;
  std::vector<cw::Stroke> OverDraw;
  int Mode = SCISSORS;
  double Alpha = 1.0;
  double Beta = 1.0;
  double Gamma = 1.0;
  double Delta = 1.0;
  double InvisibleFactor = 0.5;
  double CentreFactor = 0.5;
  double MinimumFactor = 0.05;
  double MergeTolerance = 1e-7;
  double DepthTolerance = 0.5;
  int NumberOfThreads = 0;

  int NumberOfParts = 0;
  double ContourCost = 0;
  std::vector<std::string> Warnings;

private:
  vtkCwScissorCut(const vtkCwScissorCut&) = delete;
  void operator=(const vtkCwScissorCut&) = delete;
};

#endif
