// Show and edit a part's mapping by hand (Li et al. 2007, section 6: "After examining the
// results of the automatic computation, the author decides which mappings he wants to edit").
// Rig > Edit mapping: the selected part's box frame is shown as a vtkBoxWidget2 (the oriented
// box, its handles) with the frame's three axes drawn from its centre (red, green, blue =
// axes[0..2]); moving, rotating or scaling the box and releasing writes the new frame (origin
// at the box centre, axes its orthonormal directions, extents +-half its sizes) into the rig as
// one undoable edit, after which the pipeline runs again (cuts re-cut with the new mapping).
// A long tube's axis is shown as its polyline with each point's frame (normal green, binormal
// blue) and a vtkSplineWidget2 whose handles sit on up to 7 of its points, evenly spaced by
// arc length (both ends included); dragging a handle and releasing moves the axis points
// between it and its neighbouring handles by the handle's move, blended linearly in arc length,
// then rebuilds the tube mapping from the new axis: frames by cw::ComputeCurveFrames (the
// auto-rig's defaults), radii from the part's vertices (each the largest distance from the
// axis of the vertices nearest that axis point; the old radius where none is). One undo step.
// Undo, redo and loading a rig re-place the widgets on the mapping the rig has then.
// Axis points are added and removed in the long-tube editor: Ctrl-click on the axis line
// inserts a point there (on the segment, its radius interpolated) that becomes a handle;
// Ctrl-click on a handle removes its axis point (an axis keeps two). Frames rebuilt by
// cw::ComputeCurveFrames, one undo step each.
// A short tube's axis (its fitted cylinder) is a vtkLineWidget2 from the cylinder's base
// (Origin) to its other end (Origin + Length * Direction) with a radius handle (vtkHandleWidget)
// on the cylinder's side half way along; the cylinder's two end rings are drawn. Releasing an
// end handle (or the segment, which moves both) writes the new axis (origin, direction,
// length) into the rig; releasing the radius handle writes its distance from the axis as the
// radius. One undo step each, the pipeline re-cut; a handle that did not move keeps its value
// exactly.
#ifndef qCwStudioMappingEditor_h
#define qCwStudioMappingEditor_h

#include "cwRig.h"

#include <QObject>
#include <QString>

#include <array>
#include <map>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class qCwStudioController;
class vtkActor;
class vtkBoxWidget2;
class vtkPolyData;
class vtkSplineWidget2;
class vtkCallbackCommand;
class vtkHandleWidget;
class vtkLineWidget2;
class vtkRenderer;
class vtkRenderWindowInteractor;
class vtkTransform;

class qCwStudioMappingEditor : public QObject
{
  Q_OBJECT
public:
  qCwStudioMappingEditor(qCwStudioController* controller, vtkRenderWindowInteractor* interactor,
    vtkRenderer* renderer, QObject* parent = nullptr);
  ~qCwStudioMappingEditor() override;

  /// On: the widget follows setPart(); off: hidden.
  void setActive(bool on);
  bool isActive() const { return this->Active; }
  /// Shows part's frame or tube axis (false, and why, when its mapping has neither).
  bool setPart(int part, QString* why = nullptr);
  int part() const { return this->Part; }
  vtkBoxWidget2* boxWidget();
  vtkSplineWidget2* axisWidget();
  /// Axis points are added and removed in the long-tube editor: Ctrl-click on the axis line
  // inserts a point there (on the segment, its radius interpolated) that becomes a handle;
  // Ctrl-click on a handle removes its axis point (an axis keeps two). Frames rebuilt by
  // cw::ComputeCurveFrames, one undo step each.
  // A short tube's axis segment (end handles) and its radius handle.
  vtkLineWidget2* cylinderWidget();
  vtkHandleWidget* radiusWidget();
  /// Axis points under the axis widget's handles (handle i sits on point AxisHandles()[i]).
  const std::vector<int>& axisHandles() const { return this->Handles; }

  /// The frame of the box a transform makes of the unit cube [-0.5, 0.5]^3 (origin at its
  /// centre, extents +-half its sizes).
  static cw::RigBoxFrame FrameFromTransform(vtkTransform* box);
  /// The transform taking the unit cube [-0.5, 0.5]^3 onto the frame's box.
  static vtkSmartPointer<vtkTransform> FrameTransform(const cw::RigBoxFrame& frame);

  /// Writes the widget's box into the rig (one undo step); false when unchanged or refused.
  bool commitBox();
  /// Writes the axis widget's handles into the rig (one undo step); false when unchanged.
  bool commitAxis();
  /// Writes the cylinder widgets' axis and radius into the rig (one undo step); false when
  /// unchanged, degenerate (both ends at one point) or refused.
  bool commitCylinder();

  /// The cylinder from `base` to `end` (direction and length from them) with radius `radius`.
  static cw::RigCylinderAxis CylinderBetween(
    const std::array<double, 3>& base, const std::array<double, 3>& end, double radius);

  /// Inserts an axis point on segment `segment` (between points segment and segment + 1) at
  /// fraction t in (0, 1), a handle from then on; one undo step. False when not a long tube,
  /// out of range, or refused.
  bool insertAxisPoint(int segment, double t);
  /// Removes axis point `point` (the axis keeps at least two); one undo step.
  bool removeAxisPoint(int point);
  /// A Ctrl-click at VTK display pixel (x, y): on a handle removes its point, on the axis line
  /// inserts one; true when it did either (the press is then the editor's).
  bool ctrlClick(int x, int y);

  /// The axis with a point inserted on a segment / removed, frames rebuilt (radii interpolated
  /// / dropped; the other points and radii unchanged).
  static cw::RigTubeAxis InsertedAxisPoint(const cw::RigTubeAxis& axis, int segment, double t);
  static cw::RigTubeAxis RemovedAxisPoint(const cw::RigTubeAxis& axis, int point);

  /// The handles' points: up to max of the axis' points, evenly spaced by arc length, ends
  /// included.
  static std::vector<int> HandlePoints(const cw::RigTubeAxis& axis, int max = 7);
  /// The axis with the handle points moved to `moved` (one per handle) and the points between
  /// blended in arc length; frames recomputed; radii from mesh (null: kept).
  static cw::RigTubeAxis MovedAxis(const cw::RigTubeAxis& axis, const std::vector<int>& handles,
    const std::vector<std::array<double, 3>>& moved, vtkPolyData* mesh);

signals:
  void message(const QString& text);

private:
  void place();
  const cw::RigPart* rigPart() const;
  bool commitTube(const cw::RigTubeAxis& axis, const QString& text);
  bool pinned(const cw::Vec3& point) const;

  qCwStudioController* Controller;
  vtkRenderer* Renderer;
  vtkSmartPointer<vtkBoxWidget2> Widget;
  vtkSmartPointer<vtkSplineWidget2> Spline;
  vtkSmartPointer<vtkCallbackCommand> Released, AxisReleased, CtrlPress;
  vtkRenderWindowInteractor* Interactor = nullptr;
  /// Per part: positions of axis points the user inserted (and where their handles were
  /// moved), which stay handles while an axis point is there (through undo and redo too).
  std::map<std::string, std::vector<cw::Vec3>> Pinned;
  std::vector<int> Handles;
  cw::RigTubeAxis PlacedAxis;
  vtkSmartPointer<vtkLineWidget2> Segment;
  vtkSmartPointer<vtkHandleWidget> RadiusHandle;
  vtkSmartPointer<vtkCallbackCommand> CylinderReleased;
  cw::RigCylinderAxis PlacedCylinder;
  std::array<double, 3> PlacedRadiusHandle{ { 0, 0, 0 } };
  vtkSmartPointer<vtkActor> Axes;
  bool Active = false;
  int Part = -1;
  cw::RigBoxFrame Placed;
};

#endif
