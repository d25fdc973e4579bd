// The cuts of some parts animated from their current values to new ones (Li et al. 2007,
// section 7: cuts open and close smoothly): every frame interpolates each part's cut
// (cw::InterpolateCut, a tube wedge the short way round), re-cuts the parts on the interactive
// path and shows the result as the controller's preview; at the end a callback commits the
// edit. Used by Expose (qCwStudioExposer) and by the Cut tool's clicks (qCwStudioClickCuts).
// Expose's view selection moves the camera too: over the same frames the camera goes from
// where it is to the chosen view (vtkCameraInterpolator: position, focal point, view up, view
// angle; a swing wider than 30 degrees goes round the focal point through a middle key, so
// the camera orbits instead of cutting through the model), ending exactly on that view.
#ifndef qCwStudioCutAnimation_h
#define qCwStudioCutAnimation_h

#include "cwCamera.h"
#include "cwPartMapping.h"

#include <QObject>

#include <vtkSmartPointer.h>

#include <functional>
#include <map>
#include <optional>

class QVariantAnimation;
class vtkCameraInterpolator;
class qCwStudioController;
class qCwStudioCutEditor;

class qCwStudioCutAnimation : public QObject
{
  Q_OBJECT
public:
  qCwStudioCutAnimation(
    qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent = nullptr);

  /// Animates each part of to from its cut in from (a part missing from from starts closed)
  /// over ms milliseconds (eased in and out), then calls done; ms <= 0 calls done at once.
  /// A running animation is stopped first (its done is not called).
  /// camera, when given, is where the camera goes over the same frames (from the
  /// controller's camera at the start); it is there, exactly, before done is called.
  void start(const std::map<unsigned int, cw::PartCut>& from,
    const std::map<unsigned int, cw::PartCut>& to, int ms, std::function<void()> done,
    const std::optional<cw::CameraParameters>& camera = std::nullopt);
  bool isRunning() const { return this->Running; }
  /// Stops; done is not called and the preview stays (the caller ends it or commits).
  void stop();
  /// Stops and calls done now.
  void finishNow();

private:
  void frame(double t);

  qCwStudioController* Controller;
  qCwStudioCutEditor* Editor;
  QVariantAnimation* Animation = nullptr;
  bool Running = false;
  std::map<unsigned int, cw::PartCut> From, To;
  std::function<void()> Done;
  std::optional<cw::CameraParameters> CameraTo;
  vtkSmartPointer<vtkCameraInterpolator> CameraPath; ///< null: the camera stays
  bool CameraAtEnd = false;                          ///< the last frame showed CameraTo
};

#endif
