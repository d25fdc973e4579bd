// Clicks of the Cut tool with the inset constraints on (Li et al. 2007, section 7.1: "The user
// can also expand or collapse cuts just by clicking on a structure. In one mode, the system
// smoothly opens or closes the cutting volume of the clicked structure as much as possible with
// respect to the inset constraints. In another mode, the system cuts away or closes entire
// layers of structures either above or below the clicked part in the occlusion graph.").
//
//  - openOrClose: a closed part opens to the widest cut the openings in front of it allow
//    (cw::WidestCut: inside them by its inset amount, through its depth); an open part closes to
//    the narrowest cut its cut children allow (cw::NarrowestCut: clear of their openings by
//    their inset amounts; closed when none is cut). The change is then propagated up and down
//    the occlusion graph (cw::PropagateInsets), so every inset still holds.
//  - toggleLayersAbove (layer mode, click): the layers above the clicked part (its ancestors
//    in the occlusion graph with surface in front of it along the view rays) open, each to the
//    tightest range holding that surface plus its inset amount (cw::EnclosingCut), grown from
//    its current cut, from the top layer down; when they clear it already, they close, from
//    the top down. Each change is propagated (cw::PropagateInsets), so the layers above an
//    opening grow to clear it by its inset (terraces) and a part below a closing layer closes
//    with it.
//  - toggleLayersBelow (layer mode, Shift-click): the parts below the clicked one in the
//    occlusion graph (its descendants) open, each as wide as the openings in front of it allow,
//    from the top down (so each terrace sits inside the one above); when one of them is open
//    already, they all close.
//  Both use the cut editor's constraints (qCwStudioCutEditor::constraints(): the inset problem
//  of the view they were computed for) and refuse without them. Each is one undo step; the cuts are
//  animated from their current values on the interactive path first (AnimationMs, 0: at once).
//  Hidden parts count as removed (they cover nothing).
#ifndef qCwStudioClickCuts_h
#define qCwStudioClickCuts_h

#include "cwInsetSolver.h"

#include <QObject>
#include <QString>

#include <map>
#include <memory>

class qCwStudioController;
class qCwStudioCutAnimation;
class qCwStudioCutEditor;

class qCwStudioClickCuts : public QObject
{
  Q_OBJECT
public:
  qCwStudioClickCuts(
    qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent = nullptr);

  /// The document's cuts as the solver sees them (hidden parts removed).
  cw::CutawayState state() const;
  /// The cuts a click on part would commit (part's and those propagation changes), without
  /// committing; empty when nothing would change. why: the reason when empty.
  std::map<unsigned int, cw::PartCut> openOrCloseCuts(unsigned int part, QString* why) const;
  std::map<unsigned int, cw::PartCut> layersBelowCuts(unsigned int part, QString* why) const;
  std::map<unsigned int, cw::PartCut> layersAboveCuts(unsigned int part, QString* why) const;

  /// Starts the click's animation (or commits at once); false (and why in the status via
  /// message) when nothing changes.
  bool openOrClose(unsigned int part);
  bool toggleLayersBelow(unsigned int part);
  bool toggleLayersAbove(unsigned int part);
  bool isAnimating() const;

  /// Animation length in milliseconds (0: the result at once). Default 250.
  int AnimationMs = 250;

signals:
  /// A status-bar line (why nothing changed, or what changed).
  void message(const QString& text);
  /// The click's edit was committed (true) or refused (false).
  void finished(bool ok);

private:
  bool start(const QString& text, const std::map<unsigned int, cw::PartCut>& cuts);
  bool apply();

  qCwStudioController* Controller;
  qCwStudioCutEditor* Editor;
  qCwStudioCutAnimation* Animation;
  QString Text;
  std::map<unsigned int, cw::PartCut> To;
};

#endif
