// The expose session's result as JSON (issue 19): what `cutaway expose --json` reports about the
// view, the views' energies, the parts' cuts, the targets' visibility and the occlusion graph,
// and what vtkCwExposeFilter puts in its output's field data ("CutawayExpose"). One writer, so
// that the CLI's report and the filter's output say the same thing in the same words.
#ifndef cwExposeReport_h
#define cwExposeReport_h

#include "cwExpose.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace cwcli
{

/// {"open","removed"[,"u","v","w","phase"]} of one part's cut.
nlohmann::ordered_json CutJson(const cw::PartCut& cut);
/// The camera file's fields (cwCamera.h).
nlohmann::ordered_json CameraJson(const cw::CameraParameters& camera);
/// {"layers":[[names]],"edges":[{"occluder","occluded","pixels"}]}.
nlohmann::ordered_json GraphJson(
  vtkPartitionedDataSetCollection* model, const cw::OcclusionGraph& graph);

/// The report of one exposure, in this order: "view" (name, camera, from_rig), "views" (E_v,
/// o_v, a_v, A_max, chosen), "parts" (layer, final and initial cut, removed, cut_loose),
/// "target_visibility" (name, visibility, pixels, cut_loose), "covered_by", "removed_whole",
/// "context_kept", "repair_rounds", "views_tried", "occlusion_graph". model: the uncut model;
/// views: the session's; targetNames: as the caller names result.Targets. result.View >= 0.
nlohmann::ordered_json ExposeJson(vtkPartitionedDataSetCollection* model,
  const std::vector<ExposeView>& views, bool viewsFromRig, const ExposeResult& result,
  const std::vector<std::string>& targetNames);

} // namespace cwcli

#endif
