// `cutaway expose MODEL [--rig RIG.json] (--target NAME | --target-group NAME) ... [-o OUT.png]
//  [--export DIR] [--json REPORT.json] [--size WxH] [--style plain|illustrative]
//  [--labels [NAME ...]]`: the automatic cutaway of Li et al. 2007, section 7.2, exposing the
// targets: view chosen by E_v among the rig's views (candidate views when it has none), cuts
// solved with inset constraints, applied exactly, cut-loose components removed, non-targets
// desaturated (illustrative style). Without --rig the model is rigged first. The report
// (--json) gives the chosen view, E_v of every view, each part's cut, each target's
// visibility ratio, the occlusion graph and timings.
#include "cwCli.h"

#include "cwAtomicFile.h"
#include "cwCutExport.h"
#include "cwExpose.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwPartNames.h"
#include "cwPictureFlags.h"
#include "cwProgressLine.h"
#include "cwRigModel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

namespace cwcli
{
namespace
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
} // namespace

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

Command RegisterExpose(CLI::App& app)
{
  struct Args
  {
    std::string Model, Rig, Output, Export, Json, Size = "800x600";
    std::vector<std::string> Targets, TargetGroups;
    PictureArgs Picture;
    int RayStride = 4;
    bool InteractiveCuts = false, GpuMeasurement = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "expose", "Automatic cutaway exposing target parts (view selection, inset cuts)");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("--rig", a->Rig, "Rig file (default: rig the model first)");
  sub->add_option(
    "--target", a->Targets, "Part to expose (identifier or display name, any case); repeatable");
  sub->add_option("--target-group", a->TargetGroups,
    "Expose every part of this group (nested groups included); repeatable");
  sub->add_option("-o,--output", a->Output, "Output PNG");
  sub->add_option("--export", a->Export, "Write the cut parts (VTP), parts.json, camera.json here");
  sub->add_option("--json", a->Json, "Write the report (JSON) here");
  sub->add_option("--size", a->Size, "Image size WxH (also of the occlusion renders)")
    ->capture_default_str();
  sub->add_option("--ray-stride", a->RayStride, "A view ray every N pixels for the solver")
    ->capture_default_str()
    ->check(CLI::Range(1, 64));
  sub->add_flag("--interactive-cuts", a->InteractiveCuts,
    "Cut on the interactive path (convex clipping, capped) instead of the exact CGAL one");
  sub->add_flag("--gpu-measurement", a->GpuMeasurement,
    "Occlusion graphs and verification by ID renders on the GPU instead of by software "
    "rasterization");
  AddExposePictureOptions(sub, a->Picture); // framed, labelled, callouts (issue 18)

  return { sub,
    [a]()
    {
      const auto start = std::chrono::steady_clock::now();
      ExposeOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      options.RayStride = a->RayStride;
      options.CutModel.Interactive = a->InteractiveCuts;
      options.RenderedMeasurement = a->GpuMeasurement;
      if (!a->Output.empty() && cw::LowerExtension(a->Output) != ".png")
      {
        throw UsageError("-o must name a .png file, not '" + a->Output + "'");
      }
      if (a->Targets.empty() && a->TargetGroups.empty())
      {
        throw UsageError("give a part to expose: --target NAME or --target-group NAME");
      }
      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag, false);
      for (std::string& t : a->Targets)
      {
        t = PartIdentifier(model, t, "--target");
      }
      AddGroupParts(model, a->Model, a->TargetGroups, a->Targets);
      std::vector<int> targets;
      for (const std::string& t : a->Targets)
      {
        const int k = cw::FindPart(model, t);
        if (k < 0)
        {
          throw cw::InputError(a->Model, t,
            "no part of that name to expose (`cutaway info " + a->Model + "` lists the parts)");
        }
        targets.push_back(k);
      }
      const cw::IllustrationStyle style = MakePictureStyle(a->Picture, model, a->Model, a->Targets);
      const std::string why = PrepareRendering();
      if (!why.empty())
      {
        std::cerr << "cutaway: error: " << why << "\n";
        return static_cast<int>(ExitNoDisplay);
      }
      ProgressLine progress("expose"); // on a terminal only (cwProgressLine.h)
      auto t0 = std::chrono::steady_clock::now();
      cw::Rig rig;
      if (!a->Rig.empty())
      {
        rig = cw::ReadRig(a->Rig);
        for (const auto& p : rig.Parts)
        {
          if (cw::FindPart(model, p.Name) < 0)
          {
            throw cw::InputError(
              a->Rig, p.Name, "the rig names a part the model " + a->Model + " does not have");
          }
        }
      }
      else
      {
        cw::RigModelOptions rigging;
        rigging.Progress = [&](unsigned int done, unsigned int count)
        {
          progress.Report(done < count ? "rigging " + cw::PartDisplayName(model, done) : "rigged",
            0.1 * done / std::max(1u, count));
        };
        rig = cw::RigModel(model, a->Model, rigging);
      }
      const double rigSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      const double rigShare = a->Rig.empty() ? 0.1 : 0.0; // of the progress line
      options.Progress = [&](const std::string& step, double fraction)
      { progress.Report(step, fraction < 0.0 ? -1.0 : rigShare + (1.0 - rigShare) * fraction); };
      ExposeSession session(model, rig, options);
      t0 = std::chrono::steady_clock::now();
      session.Prepare();
      const double prepareSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const ExposeResult r = session.Expose(targets);
      if (r.View < 0)
      {
        throw cw::InputError(a->Model, a->Targets.front(), "no view shows the targets");
      }
      const ExposeView& view = session.Views()[r.View];
      progress.Finish(); // before the warnings
      for (const std::string& e : r.Cut.Errors)
      {
        std::cerr << "cutaway: warning: exact cut failed: " << e << "\n";
      }

      progress.Report("drawing the picture");
      t0 = std::chrono::steady_clock::now();
      // The picture's camera: the chosen view's, framed on the targets (style.Framing).
      cw::CameraParameters pictureCamera = view.Camera;
      cw::IllustrationReport picture;
      if (!a->Output.empty())
      {
        cw::RenderOptions ro;
        ro.Width = options.Width;
        ro.Height = options.Height;
        ro.Camera = view.Camera;
        cw::WritePng(
          cw::RenderIllustration(r.Cut.Model, ro, style, picture, &pictureCamera), a->Output);
      }
      if (!a->Export.empty())
      {
        cw::CutExport ex;
        for (unsigned int i = 0; i < cw::GetNumberOfParts(r.Cut.Model); ++i)
        {
          if (r.Cut.Removed[i])
          {
            ex.Removed.push_back(cw::GetPartName(r.Cut.Model, i));
          }
          else
          {
            ex.Parts.push_back(
              { cw::GetPartName(r.Cut.Model, i), cw::GetPartMesh(r.Cut.Model, i) });
          }
        }
        ex.HasCamera = true;
        ex.Camera = pictureCamera;
        cw::WriteCutExport(ex, a->Export);
      }
      const double outputSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      nlohmann::ordered_json report;
      report["model"] = a->Model;
      report["rig"] = a->Rig.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(a->Rig);
      report["targets"] = a->Targets;
      report["view"] = { { "name", view.Name }, { "camera", CameraJson(view.Camera) },
        { "from_rig", session.ViewsFromRig() } };
      report["views"] = nlohmann::ordered_json::array();
      for (size_t v = 0; v < session.Views().size(); ++v)
      {
        const auto& e = r.Energies[v];
        report["views"].push_back({ { "name", session.Views()[v].Name },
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
      for (size_t k = 0; k < targets.size(); ++k)
      {
        nlohmann::ordered_json t = { { "name", a->Targets[k] }, { "visibility", r.Visibility[k] },
          { "pixels", r.TargetPixels[k] },
          { "cut_loose", static_cast<bool>(r.TargetCutLoose[k]) } };
        if (k < picture.Targets.size())
        {
          // What a viewer sees in the picture written (issue 18).
          t["contrast"] = picture.Targets[k].Contrast;
          t["extent"] = picture.Targets[k].Extent;
          t["callout"] = std::find(picture.CalloutTargets.begin(), picture.CalloutTargets.end(),
                           targets[k]) != picture.CalloutTargets.end();
          bool labelled = false;
          for (size_t l = 0; l < picture.Labels.Parts.size(); ++l)
          {
            labelled = labelled ||
              (picture.Labels.Parts[l] == targets[k] && picture.Labels.Placements[l].Placed);
          }
          t["labelled"] = labelled;
        }
        report["target_visibility"].push_back(t);
      }
      if (!a->Output.empty())
      {
        report["picture"] = { { "camera", CameraJson(pictureCamera) },
          { "framing_zoom", picture.FramingZoom },
          { "labels",
            static_cast<int>(
              std::count_if(picture.Labels.Placements.begin(), picture.Labels.Placements.end(),
                [](const cw::LabelPlacement& p) { return p.Placed; })) },
          { "callouts", static_cast<int>(picture.Callouts.size()) } };
      }
      report["covered_by"] = nlohmann::ordered_json::array();
      for (const auto& c : r.CoveredBy)
      {
        report["covered_by"].push_back(
          { { "part", c.first >= 0 ? cw::GetPartName(model, c.first) : "" },
            { "pixels", c.second } });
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
      double graphSeconds = 0, raySeconds = 0;
      for (const auto& v : session.Views())
      {
        graphSeconds += v.GraphSeconds;
        raySeconds += v.RaySeconds;
      }
      report["timings"] = { { "rig_s", rigSeconds }, { "occlusion_graphs_s", graphSeconds },
        { "view_rays_s", raySeconds }, { "prepare_s", prepareSeconds },
        { "view_selection_s", r.SelectSeconds }, { "solve_s", r.SolveSeconds },
        { "cut_s", r.CutSeconds }, { "verify_s", r.VerifySeconds }, { "output_s", outputSeconds },
        { "total_s",
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() } };
      report["warnings"] = diag.Warnings;
      if (!a->Json.empty())
      {
        cw::AtomicWriteBytes(a->Json, report.dump(2) + "\n");
      }
      progress.Finish();
      std::cout << "view " << view.Name << "\n";
      for (size_t k = 0; k < targets.size(); ++k)
      {
        std::cout << a->Targets[k] << ": visibility " << r.Visibility[k]
                  << (r.TargetCutLoose[k] ? " (cut loose)" : "") << "\n";
      }
      if (!a->Output.empty())
      {
        std::cout << a->Output << "\n";
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
