/**
 * @class vtkCwCutRepresentation
 * @brief The geometry and arithmetic of a cut drag (Li et al. 2007, section 7.1) for
 * vtkCwCutWidget: which part is under the cursor, and the cut a drag gives it.
 *
 * ComputeInteractionState picks the part under a display pixel (PickPart, by default a
 * vtkPropPicker over the props given by AddPartProp): Outside (the background: the widget lets
 * the event through, the camera moves) or OnPart. StartWidgetInteraction asks TargetOf for the
 * part's mesh, mapping and cut and starts a cw::CutDragger on the view ray of the press
 * (OnCut), or stays OnPart when the part has no cut to drag or the ray misses its mesh;
 * WidgetInteraction follows the view ray under the cursor (GetCut). The drag arithmetic is
 * Qt-free (cwCutDragger.h, cwCutDrag.h) and unit-tested there.
 *
 * It draws nothing: what shows a drag is the dragged part re-cut by the application (the
 * studio re-cuts it at every InteractionEvent), as today's Cut tool has no handles to
 * highlight. Picking and view rays use the renderer set by the widget (SetRenderer).
 */
#ifndef vtkCwCutRepresentation_h
#define vtkCwCutRepresentation_h

#include "cwCutDragger.h"
#include "cwvtkwidgets_export.h"

#include <vtkWidgetRepresentation.h>

#include <functional>
#include <map>

class vtkProp;
class vtkPropPicker;

class CWVTKWIDGETS_EXPORT vtkCwCutRepresentation : public vtkWidgetRepresentation
{
public:
  static vtkCwCutRepresentation* New();
  vtkTypeMacro(vtkCwCutRepresentation, vtkWidgetRepresentation);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InteractionStateType
  {
    Outside = 0, ///< no part under the cursor
    OnPart,      ///< a part, with no cut to drag (no cut step, the ray missed its mesh)
    OnCut        ///< a part whose cut the drag changes
  };

  /// The part under the display pixel (x, y), or -1. Unset: the prop picker over the props of
  /// AddPartProp (a prop not added is no part).
  std::function<int(int x, int y)> PickPart;
  /// The cut a press on part drags (its mesh, mapping and cut now); false: none to drag.
  std::function<bool(unsigned int part, cw::CutTarget* target)> TargetOf;

  /// The default picker's parts: prop is part number part.
  void AddPartProp(vtkProp* prop, unsigned int part);
  void RemoveAllPartProps();

  /// The gesture of the next press (the widget sets it from the button and Ctrl).
  void SetGesture(cw::CutGesture gesture, bool constrained);
  cw::CutGesture GetGesture() const { return this->Gesture; }
  bool GetConstrained() const { return this->Constrained; }

  int ComputeInteractionState(int X, int Y, int modify = 0) override;
  void StartWidgetInteraction(double eventPos[2]) override;
  void WidgetInteraction(double eventPos[2]) override;
  void EndWidgetInteraction(double eventPos[2]) override;
  void BuildRepresentation() override {}

  /// The part of the last ComputeInteractionState, or -1.
  int GetPart() const { return this->Part; }
  /// A drag runs (OnCut between StartWidgetInteraction and EndWidgetInteraction).
  bool IsDragging() const { return this->Dragger.IsDragging(); }
  /// The last press found the part's cut (TargetOf) but its ray missed the part's mesh.
  bool GetMissed() const { return this->Missed; }
  /// The cut as the drag has it now; after the release, the last one.
  const cw::PartCut& GetCut() const { return this->Dragger.Current(); }
  const cw::CutDragger& GetDragger() const { return this->Dragger; }

  /// The view ray through the display point (x, y) of the renderer: origin on the near plane,
  /// unit direction; false without a renderer.
  bool ViewRay(double x, double y, Eigen::Vector3d& origin, Eigen::Vector3d& direction) const;

protected:
  vtkCwCutRepresentation();
  ~vtkCwCutRepresentation() override;

private:
  cw::CutGesture Gesture = cw::CutGesture::Resize;
  bool Constrained = false;
  int Part = -1;
  bool Missed = false;
  cw::CutDragger Dragger;
  vtkSmartPointer<vtkPropPicker> Picker;
  std::map<vtkProp*, unsigned int> PartProps;

  vtkCwCutRepresentation(const vtkCwCutRepresentation&) = delete;
  void operator=(const vtkCwCutRepresentation&) = delete;
};

#endif
