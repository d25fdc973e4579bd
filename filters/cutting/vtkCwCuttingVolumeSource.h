/**
 * @class vtkCwCuttingVolumeSource
 * @brief The closed cutting volume of a part's rig mapping for a parameter range (Li et al.
 * 2007, section 5.1), as a VTK source: cw::PartCuttingVolume (cwPartCuttingVolume.h), the one
 * path `cutaway cut`, pipeline cut steps, the studio and Expose build volumes with.
 *
 * Input 0 (optional): the part's surface, a vtkPolyData; a shell's window is built on it and
 * a tube's volume is fitted to its points (FitToPart). Output: the volume as
 * cw::CuttingVolumeToPolyData makes it (closed, outward triangles; the convex cells in field
 * data), ready for vtkCwCutFilter::SetCuttingVolumeConnection:
 *
 *   volume->SetInputConnection(part->GetOutputPort());
 *   cut->SetInputConnection(part->GetOutputPort());
 *   cut->SetCuttingVolumeConnection(volume->GetOutputPort());
 *
 * A closed range (empty on an axis, or a freeform window eroded shut) gives an empty output
 * and GetClosed() true: the cut leaves the part whole. A range or kind the mapping cannot make
 * (the message names the part), and a bevel that cannot be built as asked, are errors.
 */
#ifndef vtkCwCuttingVolumeSource_h
#define vtkCwCuttingVolumeSource_h

#include "cwRig.h" // cw::RigPart
#include "cwcutting_export.h"

#include <vtkPolyDataAlgorithm.h>

class CWCUTTING_EXPORT vtkCwCuttingVolumeSource : public vtkPolyDataAlgorithm
{
public:
  static vtkCwCuttingVolumeSource* New();
  vtkTypeMacro(vtkCwCuttingVolumeSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The part's rig mapping (a copy is kept; setting it re-executes). None by default: running
   * without one is an error.
   */
  void SetMapping(const cw::RigPart& mapping);
  const cw::RigPart& GetMapping() const { return this->Part; }
  bool HasMapping() const { return this->MappingSet; }
  /**
   * The mapping of the part named `part` in a rig given as rig JSON (cwRig.h; what
   * vtkCwRigFilter leaves in its "CutawayRig" field data), for wrapped languages. Malformed
   * JSON, or a part the rig lacks (the message names it and the rig's parts), is an error
   * (vtkErrorMacro) and returns false, the mapping unchanged. An empty (or null) rig forgets
   * the mapping, as a new source has none (ParaView sets a text property's empty default so).
   */
  bool SetMappingFromRigJson(const char* rigJson, const char* part);

  ///@{
  /**
   * The normalized range (u0, u1, v0, v1, w0, w1), each lower bound at most its upper one.
   * Default (0, 1, 0, 1, 0, 1); range [0, 1] each.
   */
  vtkSetVector6Macro(Range, double);
  vtkGetVector6Macro(Range, double);
  ///@}

  ///@{
  /** Tubes, wedge and mapping volumes: v of the range's v = 0, in turns. Default 0; [0, 1]. */
  vtkSetClampMacro(Phase, double, 0.0, 1.0);
  vtkGetMacro(Phase, double);
  ///@}

  /** The volume's kind (cw::CuttingVolumeKind, same order). */
  enum VolumeKinds
  {
    Auto = 0,
    Window,
    Mapping,
    Box,
    Transverse,
    Wedge
  };
  ///@{
  /**
   * Auto (default): the window for shells with a window mapping, box for boxes and framed
   * shells, transverse for tubes; Window, Mapping (the inset solver's), Box, Transverse,
   * Wedge: cwPartCuttingVolume.h.
   */
  vtkSetClampMacro(VolumeKind, int, Auto, Wedge);
  vtkGetMacro(VolumeKind, int);
  void SetVolumeKindToAuto() { this->SetVolumeKind(Auto); }
  void SetVolumeKindToWindow() { this->SetVolumeKind(Window); }
  void SetVolumeKindToMapping() { this->SetVolumeKind(Mapping); }
  void SetVolumeKindToBox() { this->SetVolumeKind(Box); }
  void SetVolumeKindToTransverse() { this->SetVolumeKind(Transverse); }
  void SetVolumeKindToWedge() { this->SetVolumeKind(Wedge); }
  ///@}

  ///@{
  /**
   * Tube volumes widened to reach every point of the input surface (cw::FitTubeCut), as
   * Expose does. Default on.
   */
  vtkSetMacro(FitToPart, vtkTypeBool);
  vtkGetMacro(FitToPart, vtkTypeBool);
  vtkBooleanMacro(FitToPart, vtkTypeBool);
  ///@}

  ///@{
  /** Bevel angle toward BevelView, degrees. Default 0 (none); range [0, 60]. */
  vtkSetClampMacro(BevelDegrees, double, 0.0, 60.0);
  vtkGetMacro(BevelDegrees, double);
  ///@}

  ///@{
  /** Direction from the model toward the camera, for the bevel. Default (0, 0, 1). */
  vtkSetVector3Macro(BevelView, double);
  vtkGetVector3Macro(BevelView, double);
  ///@}

  /** The last run's range was closed (the output is empty). */
  bool GetClosed() const { return this->Closed; }

protected:
  vtkCwCuttingVolumeSource();
  ~vtkCwCuttingVolumeSource() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  cw::RigPart Part;
  bool MappingSet = false;
  double Range[6] = { 0.0, 1.0, 0.0, 1.0, 0.0, 1.0 };
  double Phase = 0.0;
  int VolumeKind = Auto;
  vtkTypeBool FitToPart = 1;
  double BevelDegrees = 0.0;
  double BevelView[3] = { 0.0, 0.0, 1.0 };
  bool Closed = false;

private:
  vtkCwCuttingVolumeSource(const vtkCwCuttingVolumeSource&) = delete;
  void operator=(const vtkCwCuttingVolumeSource&) = delete;
};

#endif
