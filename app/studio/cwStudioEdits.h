// Edits of the studio's document that need no Qt (Li et al. 2007, sections 5.1 and 6), so they
// have unit tests without a display (tests/unit/test_studio_edits.cxx); qCwStudioController
// and qCwStudioWindow call them and commit the result as one undo step.
#ifndef cwStudioEdits_h
#define cwStudioEdits_h

#include "cwPipeline.h"
#include "cwRig.h"

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// The cut steps the bevel slider sets (section 5.1, bevelled cuts): with no part selected,
/// every "cut" step; else the cut steps that cut a selected part (those naming one, and those
/// naming none, which cut every part). Indices into steps, in order.
std::vector<int> BevelSteps(
  const std::vector<PipelineStep>& steps, const std::vector<std::string>& selected);

/// Sets "bevel" (degrees) and "bevel_view" (unit vector toward the viewer) on the steps listed.
/// Returns how many it changed.
int SetBevel(std::vector<PipelineStep>& steps, const std::vector<int>& which, double degrees,
  const std::array<double, 3>& view);

/// A part re-typed (section 6): the new type's mapping as rigged, with the mappings of the old
/// record that still apply to the new type kept (the user's work: a sketched window, a hand-
/// edited axis or frame), and what could not be kept listed.
struct RetypedPart
{
  RigPart Part;
  std::vector<std::string> Kept;    ///< e.g. "its sketched window"
  std::vector<std::string> Dropped; ///< e.g. "its window (only a shell has one)"
};

/// old: the part's current record; rigged: the part rigged afresh with the new type. What
/// applies: a window to a shell; a frame to a box or a shell; a long tube's axis to a long
/// tube; a short tube's cylinder to a short tube. The type, confidence and Auto come from
/// rigged; each kept mapping replaces rigged's. A mapping of old that the new type has no use
/// for is listed in Dropped.
RetypedPart RetypePart(const RigPart& old, const RigPart& rigged);

} // namespace cw

#endif
