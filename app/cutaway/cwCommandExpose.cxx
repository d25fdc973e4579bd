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
#include "cwDocument.h"
#include "cwExpose.h"
#include "cwExposeFilterInputs.h" // ExposeInputError
#include "cwExposeReport.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwPartNames.h"
#include "cwPictureFlags.h"
#include "cwProgressLine.h"
#include "vtkCwExposeFilter.h"
#include "vtkCwRigFilter.h"

#include <nlohmann/json.hpp>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

namespace cwcli
{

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
      ExposeOptions options; // the filter's settings (vtkCwExposeFilter)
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
      // The pipeline's source, read here: the targets are looked up in the model first.
      // The engine's document (cwDocument.h) holds the model (its source: the reader) and rig.
      cw::Document doc;
      const vtkSmartPointer<vtkAlgorithm> source = OpenModel(a->Model, diag, false);
      doc.SetModelSource(source, a->Model);
      vtkPartitionedDataSetCollection* model = doc.GetModel();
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
      // The pipeline (issue 19): vtkCwModelReader (up to date already) -> vtkCwRigFilter
      // (without --rig) -> vtkCwExposeFilter, one Update, observed by the progress line.
      vtkNew<vtkCwRigFilter> rigging;
      vtkNew<vtkCwExposeFilter> expose;
      SilenceVtkMessages(expose); // its errors come back as one line (main.cxx)
      struct RigClock
      {
        std::chrono::steady_clock::time_point Start;
        double Seconds = 0.0;
      } rigClock;
      vtkNew<vtkCallbackCommand> timer;
      if (!a->Rig.empty())
      {
        const auto t0 = std::chrono::steady_clock::now();
        doc.LoadRig(a->Rig);
        doc.CheckRigParts();
        rigClock.Seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        expose->SetRig(doc.GetRig());
        expose->SetInputConnection(source->GetOutputPort());
      }
      else
      {
        rigging->SetInputConnection(source->GetOutputPort());
        rigging->SetModelName(a->Model.c_str());
        SilenceVtkMessages(rigging);
        // The rig's share of the progress line: a tenth.
        rigging->SetProgressShiftScale(0.0, 0.1);
        expose->SetProgressShiftScale(0.1, 0.9);
        progress.Observe(rigging);
        // The rigging's seconds, between its start and end.
        timer->SetClientData(&rigClock);
        timer->SetCallback(
          [](vtkObject*, unsigned long event, void* clock, void*)
          {
            auto* c = static_cast<RigClock*>(clock);
            if (event == vtkCommand::StartEvent)
            {
              c->Start = std::chrono::steady_clock::now();
            }
            else
            {
              c->Seconds =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - c->Start).count();
            }
          });
        rigging->AddObserver(vtkCommand::StartEvent, timer);
        rigging->AddObserver(vtkCommand::EndEvent, timer);
        expose->SetInputConnection(rigging->GetOutputPort(0));
      }
      progress.Observe(expose);
      expose->SetWidth(options.Width);
      expose->SetHeight(options.Height);
      expose->SetRayStride(options.RayStride);
      expose->SetInteractiveCuts(options.CutModel.Interactive);
      expose->SetRenderedMeasurement(options.RenderedMeasurement);
      for (const std::string& t : a->Targets)
      {
        expose->AddTarget(t.c_str());
      }
      expose->Update();
      if (a->Rig.empty() && *rigging->GetLastError())
      {
        if (rigging->GetCancelled())
        {
          throw cw::Cancelled(rigging->GetLastError());
        }
        throw cw::InputError(a->Model, "", rigging->GetLastError());
      }
      if (std::exception_ptr failure = expose->GetLastException())
      {
        try
        {
          std::rethrow_exception(failure);
        }
        catch (const ExposeInputError& e) // the CLI checked the rest: "no view shows the targets"
        {
          throw cw::InputError(a->Model, a->Targets.front(), e.what());
        }
      }
      const double rigSeconds = rigClock.Seconds;
      const ExposeResult& r = expose->GetResult();
      const double prepareSeconds = expose->GetPrepareSeconds();
      const ExposeView& view = expose->GetViews()[r.View];
      vtkPartitionedDataSetCollection* cutModel = expose->GetOutput();
      progress.Finish(); // before the warnings
      for (const std::string& e : r.Cut.Errors)
      {
        std::cerr << "cutaway: warning: exact cut failed: " << e << "\n";
      }

      progress.Report("drawing the picture");
      const auto t0 = std::chrono::steady_clock::now();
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
          cw::RenderIllustration(cutModel, ro, style, picture, &pictureCamera), a->Output);
      }
      if (!a->Export.empty())
      {
        cw::CutExport ex;
        for (unsigned int i = 0; i < cw::GetNumberOfParts(cutModel); ++i)
        {
          if (r.Cut.Removed[i])
          {
            ex.Removed.push_back(cw::GetPartName(cutModel, i));
          }
          else
          {
            ex.Parts.push_back({ cw::GetPartName(cutModel, i), cw::GetPartMesh(cutModel, i) });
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
      // The exposure as the filter reports it (cwExposeReport.h), with what the picture shows
      // of each target and the picture itself after the targets.
      const nlohmann::ordered_json exposure =
        ExposeJson(model, expose->GetViews(), expose->GetViewsFromRig(), r, a->Targets);
      for (const auto& [key, value] : exposure.items())
      {
        report[key] = value;
        if (key != "target_visibility")
        {
          continue;
        }
        for (size_t k = 0; k < targets.size() && k < picture.Targets.size(); ++k)
        {
          // What a viewer sees in the picture written (issue 18).
          nlohmann::ordered_json& t = report["target_visibility"][k];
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
      }
      double graphSeconds = 0, raySeconds = 0;
      for (const auto& v : expose->GetViews())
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
