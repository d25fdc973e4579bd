#include "cwExposeReport.h"

#include "cwModel.h"

#include <cmath>

namespace cwcli
{

nlohmann::ordered_json CutJson(const cw::PartCut& c)
{
  nlohmann::ordered_json j;
  j["open"] = c.Open && !c.Removed;
  j["removed"] = c.Removed;
  if (c.Open && !c.Removed)
  {
    j["u"] = { c.Range.U0, c.Range.U1 };
    j["v"] = { c.Range.V0, c.Range.V1 };
    j["w"] = { c.Range.W0, c.Range.W1 };
    j["phase"] = c.Phase;
  }
  return j;
}

nlohmann::ordered_json CameraJson(const cw::CameraParameters& c)
{
  return nlohmann::ordered_json::parse(cw::CameraToJson(c));
}

nlohmann::ordered_json GraphJson(
  vtkPartitionedDataSetCollection* model, const cw::OcclusionGraph& g)
{
  nlohmann::ordered_json j;
  j["layers"] = nlohmann::ordered_json::array();
  for (const auto& layer : g.Layers)
  {
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (int p : layer)
    {
      names.push_back(cw::GetPartName(model, p));
    }
    j["layers"].push_back(names);
  }
  j["edges"] = nlohmann::ordered_json::array();
  for (const auto& e : g.Edges)
  {
    j["edges"].push_back({ { "occluder", cw::GetPartName(model, e.Occluder) },
      { "occluded", cw::GetPartName(model, e.Occluded) }, { "pixels", e.Pixels } });
  }
  return j;
}

nlohmann::ordered_json ExposeJson(vtkPartitionedDataSetCollection* model,
  const std::vector<ExposeView>& views, bool viewsFromRig, const ExposeResult& r,
  const std::vector<std::string>& targetNames)
{
  const ExposeView& view = views[r.View];
  nlohmann::ordered_json report;
  report["view"] = { { "name", view.Name }, { "camera", CameraJson(view.Camera) },
    { "from_rig", viewsFromRig } };
  report["views"] = nlohmann::ordered_json::array();
  for (size_t v = 0; v < views.size(); ++v)
  {
    const auto& e = r.Energies[v];
    report["views"].push_back({ { "name", views[v].Name },
      { "energy",
        std::isfinite(e.Energy) ? nlohmann::ordered_json(e.Energy) : nlohmann::ordered_json() },
      { "mean_occluders", e.MeanOccluders }, { "target_pixels", e.TargetPixels },
      { "window_pixels", e.WindowPixels }, { "chosen", static_cast<int>(v) == r.View } });
  }
  report["parts"] = nlohmann::ordered_json::array();
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    nlohmann::ordered_json p;
    p["name"] = cw::GetPartName(model, i);
    p["layer"] = view.Graph.Layer[i];
    p["cut"] = CutJson(r.Solution.Final.Cuts[i]);
    p["initial"] = CutJson(r.Solution.Initial.Cuts[i]);
    p["removed"] = static_cast<bool>(r.Cut.Removed[i]);
    p["cut_loose"] = static_cast<bool>(r.Cut.CutLoose[i]);
    report["parts"].push_back(p);
  }
  report["target_visibility"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < r.Targets.size(); ++k)
  {
    report["target_visibility"].push_back(
      { { "name", k < targetNames.size() ? targetNames[k] : cw::GetPartName(model, r.Targets[k]) },
        { "visibility", r.Visibility[k] }, { "pixels", r.TargetPixels[k] },
        { "cut_loose", static_cast<bool>(r.TargetCutLoose[k]) } });
  }
  report["covered_by"] = nlohmann::ordered_json::array();
  for (const auto& c : r.CoveredBy)
  {
    report["covered_by"].push_back(
      { { "part", c.first >= 0 ? cw::GetPartName(model, c.first) : "" }, { "pixels", c.second } });
  }
  report["removed_whole"] = nlohmann::ordered_json::array();
  for (int q : r.RemovedWhole)
  {
    report["removed_whole"].push_back(cw::GetPartName(model, q));
  }
  report["context_kept"] = r.ContextKept;
  report["repair_rounds"] = r.RepairRoundsUsed;
  report["views_tried"] = r.ViewsTried;
  report["occlusion_graph"] = GraphJson(model, view.Graph);
  return report;
}

} // namespace cwcli
