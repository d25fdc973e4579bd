// The cuts of some parts animated from their current values to new ones (Li et al. 2007,
// section 7: cuts open and close smoothly): every frame interpolates each part's cut
// (cw::InterpolateCut, a tube wedge the short way round), re-cuts the parts on the interactive
// path and shows the result as the controller's preview; at the end a callback commits the
// edit. Used by Expose (qCwStudioExposer) and by the Cut tool's clicks (qCwStudioClickCuts).
#ifndef qCwStudioCutAnimation_h
#define qCwStudioCutAnimation_h

#include "cwPartMapping.h"

#include <QObject>

#include <functional>
#include <map>

class QVariantAnimation;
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
  void start(const std::map<unsigned int, cw::PartCut>& from,
    const std::map<unsigned int, cw::PartCut>& to, int ms, std::function<void()> done);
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
};

#endif
