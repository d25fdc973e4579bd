// Show and edit a part's mapping by hand (Li et al. 2007, section 6: "After examining the
// results of the automatic computation, the author decides which mappings he wants to edit").
// Rig > Edit mapping: the selected part's box frame is shown as a vtkBoxWidget2 (the oriented
// box, its handles) with the frame's three axes drawn from its centre (red, green, blue =
// axes[0..2]); moving, rotating or scaling the box and releasing writes the new frame (origin
// at the box centre, axes its orthonormal directions, extents +-half its sizes) into the rig as
// one undoable edit, after which the pipeline runs again (cuts re-cut with the new mapping).
// Undo, redo and loading a rig re-place the widget on the frame the rig has then.
//
// Not here yet: editing a curved tube's axis (its control points) and the overlay of a tube's
// frames; box parts and shells with a frame only.
#ifndef qCwStudioMappingEditor_h
#define qCwStudioMappingEditor_h

#include "cwRig.h"

#include <QObject>
#include <QString>

#include <vtkSmartPointer.h>

class qCwStudioController;
class vtkActor;
class vtkBoxWidget2;
class vtkCallbackCommand;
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
  /// Shows part's frame (false, and why, when its mapping has none: tubes, shells without one).
  bool setPart(int part, QString* why = nullptr);
  int part() const { return this->Part; }
  vtkBoxWidget2* boxWidget() { return this->Widget; }

  /// The frame of the box a transform makes of the unit cube [-0.5, 0.5]^3 (origin at its
  /// centre, extents +-half its sizes).
  static cw::RigBoxFrame FrameFromTransform(vtkTransform* box);
  /// The transform taking the unit cube [-0.5, 0.5]^3 onto the frame's box.
  static vtkSmartPointer<vtkTransform> FrameTransform(const cw::RigBoxFrame& frame);

  /// Writes the widget's box into the rig (one undo step); false when unchanged or refused.
  bool commitBox();

signals:
  void message(const QString& text);

private:
  void place();
  const cw::RigPart* rigPart() const;

  qCwStudioController* Controller;
  vtkRenderer* Renderer;
  vtkSmartPointer<vtkBoxWidget2> Widget;
  vtkSmartPointer<vtkCallbackCommand> Released;
  vtkSmartPointer<vtkActor> Axes;
  bool Active = false;
  int Part = -1;
  cw::RigBoxFrame Placed;
};

#endif
