// Edits of the studio's document that need no Qt (Li et al. 2007, section 5.1), so they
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

} // namespace cw

#endif
