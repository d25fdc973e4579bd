// A part minus a cutting volume, capped, whatever the part (Li et al. 2007, section 5.1): the
// exact cut (cw::CutPart, CGAL corefinement) when corefinement accepts the part (or each of
// its connected components), else the interactive cut (cw::InteractiveCutter: convex cells clipped,
// caps by winding numbers, no manifold input needed; the same picture up to tessellation).
// Corefinement refuses self-intersecting parts (22 of the knee atlas's 47) and gives up past its
// time limit; the one place `cutaway cut`, pipeline cut steps (both through vtkCwCutFilter's
// ExactElseInteractive method) and Expose (cw::ApplyCutaway) fall back, so no front end leaves
// an uncapped hole.
#ifndef cwCappedCut_h
#define cwCappedCut_h

#include "cwCut.h"
#include "cwCuttingVolume.h"
#include "cwcutting_export.h"

#include <string>

namespace cw
{

class InteractiveCutter;

/// part minus volume (volume.Cells needed for the fallback; the cutting-volume kernels set
/// them). When corefinement refuses the whole part, a part of several connected components
/// that are closed wherever the volume's box meets them (closed shells overlapping one
/// another, appended as one part) has them cut exactly (in groups whose boxes do not overlap),
/// so each stays closed, and only components that are refused themselves go the interactive
/// way; a part with an open component there is cut on the interactive path whole (its exact
/// cut would be slow and has no closedness to keep). fallback (optional): set to why part or all of
/// the cut was made on the interactive path (empty when the cut is exact throughout).
/// parameters.Cancel set mid-cut throws cw::Cancelled (no fallback); a cut abandoned through
/// parameters.Abort is returned as is (not Ok). Not Ok only when both paths fail (Error says
/// both). cutter: an InteractiveCutter of part to reuse (null: one is made when needed).
CWCUTTING_EXPORT CutResult CutPartCapped(const TriangleMesh& part, const CuttingVolume& volume,
  const CutParameters& parameters = {}, std::string* fallback = nullptr,
  const InteractiveCutter* cutter = nullptr);

} // namespace cw

#endif
