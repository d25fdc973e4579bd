// `cutaway rig MODEL -o RIG.json [--type PART=TYPE ...] [--frames frenet] [--json]
//  [--render AXES.png [--size WxH] [--camera CAM.json]]`: rigs every part (Li et al.
// 2007, section 6): automatic type with a confidence, unless --type gives it, and the mapping
// of that type (box frame, long-tube axis with frames, short-tube cylinder); writes the rig
// file atomically. Prints a table, or with --json a summary with the typing measures.
// --render also draws the mappings over the semi-transparent model, to check them by eye.
// --window PART:auto | PART:auto-four-sided | PART:CURVE.json attaches a window mapping to a
// part (typed a shell;
// Li et al. 2007, section 5.1, "Window cutting volumes"): its bounding curve found from the
// view (--camera, default the anterior view; cwAutomaticWindow.h), lifted along that view
// (auto-four-sided: split into four arcs at the points nearest its best-fit rectangle's
// corners, which the four-sided window's geodesic grid is checked on and the rig keeps), or
// read from a curve file (io/cwWindowCurve.h; four-sided when it has "corners"). The rig then
// cuts it like any mapping (`cutaway cut --cut PART:u0,u1[,v0,v1]`, pipeline cut steps).
// PART:sketch=STROKE.json draws the bounding curve on the surface (one closed stroke,
// io/cwStroke.h, projected from its own camera; cwWindowSketch.h), PART:sketch4=A.json,B.json a
// four-sided window from two strokes joined by geodesics or silhouette paths (Figure 11). Exit code
// 3 for a window whose curve cannot be found or read (naming the part).
#include "cwCli.h"
#include "cwResourceLimits.h"

#include "cwDocument.h"
#include "cwExpose.h"

#include "cwAutomaticWindow.h"
#include "cwCamera.h"
#include "cwFourSidedWindow.h"
#include "cwModelReader.h"
#include "cwProgressLine.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwRigRenderer.h"
#include "cwRigWindow.h"
#include "cwStroke.h"
#include "cwWindowCurve.h"
#include "cwWindowSketch.h"
#include "vtkCwRigFilter.h"

#include <nlohmann/json.hpp>

#include <vtkNew.h>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>

namespace cwcli
{
namespace
{
cw::RigWindow::ErosionMode Erosion(const std::string& name)
{
  return name == "surface" ? cw::RigWindow::Surface
    : name == "planar"     ? cw::RigWindow::Planar
                           : cw::RigWindow::Auto;
}
} // namespace

Command RegisterRig(CLI::App& app)
{
  struct Args
  {
    std::string Model, Out, Render, Size = "800x600", Camera;
    std::vector<std::string> Types, Windows;
    double WindowOffset = 0.0;
    std::string WindowErosion = "auto";
    bool Json = false;
    std::string Views; // "auto": propose views (issue 5)
    bool GpuMeasurement = false;
    std::string Frames = "rotation-minimizing";
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub =
    app.add_subcommand("rig", "Type every part and compute its mapping; write a rig file");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("-o,--output", a->Out, "Rig file to write (JSON)")->required();
  sub->add_option("--type", a->Types,
    "PART=TYPE: give a part's type (box, long_tube, short_tube, shell) instead of the "
    "automatic one; repeatable");
  sub->add_option("--window", a->Windows,
    "PART:auto, PART:auto-four-sided or PART:CURVE.json: give a part a window mapping (it "
    "becomes a shell), its bounding curve found from the view (--camera, default anterior; "
    "auto-four-sided: split at four corners), sketched (PART:sketch=STROKE.json: a closed "
    "stroke; PART:sketch4=A.json,B.json: two strokes, four-sided) or read from a file; "
    "repeatable");
  sub
    ->add_option("--window-offset", a->WindowOffset,
      "Half thickness of the window volumes, model units (0: the part's mean edge length)")
    ->capture_default_str();
  sub
    ->add_option("--window-erosion", a->WindowErosion,
      "Freeform windows: surface (the paper's: eroded along the surface, sheets along its "
      "normals; windows round limbs), planar (eroded in the curve's best-fit plane, lifted along "
      "the view: a height field over that plane; a prism along the view through solid parts) or "
      "auto (surface unless its sheets fold over at the offset, then planar; written to the rig "
      "as such and decided when the window is cut)")
    ->check(CLI::IsMember({ "auto", "surface", "planar" }))
    ->capture_default_str();
  sub
    ->add_option("--frames", a->Frames,
      "Long tubes' axis frames: rotation-minimizing (parallel transport, no flip at an "
      "inflection) or frenet (normal towards the centre of curvature where the axis bends)")
    ->check(CLI::IsMember({ "rotation-minimizing", "frenet" }))
    ->capture_default_str();
  sub->add_flag("--json", a->Json, "Print a JSON summary instead of a table");
  sub->add_option(
    "--render", a->Render, "Also render the mappings over the semi-transparent model to this PNG");
  sub->add_option("--size", a->Size, "--render image size WxH")->capture_default_str();
  sub->add_option(
    "--camera", a->Camera, "--render and --window auto camera JSON file (default: anterior view)");
  sub->add_option("--views", a->Views,
    "auto: add proposed views (canonical and sphere views, the best 6 by occlusion)");
  sub->add_flag("--gpu-measurement", a->GpuMeasurement,
    "--views auto: measure occlusion by ID renders on the GPU instead of by software "
    "rasterization");

  return { sub,
    [a]()
    {
      cw::RigModelOptions options;
      options.Parts.Curve.Frames =
        a->Frames == "frenet" ? cw::FrameMode::Frenet : cw::FrameMode::RotationMinimizing;
      for (const std::string& t : a->Types)
      {
        const size_t eq = t.rfind('=');
        cw::PartType type;
        if (eq == std::string::npos || eq == 0)
        {
          throw UsageError("--type must be PART=TYPE, not '" + t + "'");
        }
        if (!cw::ParsePartType(t.substr(eq + 1), type))
        {
          throw UsageError("--type " + t + ": type must be box, long_tube, short_tube or shell");
        }
        options.Types[t.substr(0, eq)] = type;
      }
      cw::RenderOptions render;
      if (!a->Render.empty())
      {
        std::tie(render.Width, render.Height) = ParseSize(a->Size);
        if (cw::LowerExtension(a->Render) != ".png")
        {
          throw UsageError("--render must name a .png file, not '" + a->Render + "'");
        }
        if (!a->Camera.empty())
        {
          render.Camera = cw::ReadCamera(a->Camera);
        }
      }
      else if (!a->Camera.empty() && a->Windows.empty())
      {
        throw UsageError("--camera needs --render or --window");
      }
      if (!(a->WindowOffset >= 0.0 && std::isfinite(a->WindowOffset)))
      {
        throw UsageError("--window-offset must be a length >= 0");
      }
      std::vector<std::pair<std::string, std::string>> windows; // part, "auto" or curve file
      for (const std::string& w : a->Windows)
      {
        const size_t colon = w.rfind(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == w.size())
        {
          throw UsageError(
            "--window must be PART:auto, PART:auto-four-sided, PART:sketch=STROKE.json, "
            "PART:sketch4=A.json,B.json or PART:CURVE.json, not '" +
            w + "'");
        }
        windows.emplace_back(w.substr(0, colon), w.substr(colon + 1));
        const auto given = options.Types.find(windows.back().first);
        if (given != options.Types.end() && given->second != cw::PartType::Shell)
        {
          throw UsageError("--window " + w + ": a window is a shell's mapping, but --type makes '" +
            given->first + "' a " + cw::PartTypeName(given->second));
        }
        options.Types[windows.back().first] = cw::PartType::Shell;
      }
      cw::Diagnostics diag;
      // The pipeline (issue 19): vtkCwModelReader (read here, so that the options are checked
      // against the model's parts before any rigging) -> vtkCwRigFilter.
      // The engine's document (cwDocument.h) holds the model and, once made, the rig it saves.
      cw::Document doc;
      const vtkSmartPointer<vtkAlgorithm> source = OpenModel(a->Model, diag, a->Json);
      doc.SetModelSource(source, a->Model);
      vtkPartitionedDataSetCollection* model = doc.GetModel();
      for (const auto& entry : options.Types)
      {
        if (cw::FindPart(model, entry.first) < 0)
        {
          throw UsageError("--type: the model has no part named '" + entry.first +
            "' (`cutaway info " + a->Model + "` lists the parts)");
        }
      }
      for (const auto& w : windows)
      {
        if (cw::FindPart(model, w.first) < 0)
        {
          throw UsageError("--window: the model has no part named '" + w.first +
            "' (`cutaway info " + a->Model + "` lists the parts)");
        }
      }
      if (!a->Views.empty() && a->Views != "auto")
      {
        throw UsageError("--views must be auto, not '" + a->Views + "'");
      }
      // Before rigging, so that no display means no outputs at all.
      if (!a->Render.empty() || (!a->Views.empty() && a->GpuMeasurement))
      {
        const std::string why = PrepareRendering();
        if (!why.empty())
        {
          std::cerr << "cutaway: error: " << why << "\n";
          return static_cast<int>(ExitNoDisplay);
        }
      }
      // The rigging filter (vtkCwRigFilter), observed by the progress line.
      vtkNew<vtkCwRigFilter> rigging;
      rigging->SetInputConnection(source->GetOutputPort());
      SilenceVtkMessages(rigging); // its error comes back as one line below
      rigging->SetModelName(a->Model.c_str());
      rigging->SetFrameMode(
        a->Frames == "frenet" ? vtkCwRigFilter::FRENET : vtkCwRigFilter::ROTATION_MINIMIZING);
      for (const auto& [part, type] : options.Types)
      {
        rigging->SetPartType(part.c_str(), cw::PartTypeName(type));
      }
      {
        ProgressLine progress("rig");
        progress.Observe(rigging);
        rigging->Update();
      }
      if (rigging->GetCancelled())
      {
        cw::CancelFlag::Throw("rigging");
      }
      if (*rigging->GetLastError())
      {
        throw cw::InputError(a->Model, "", rigging->GetLastError());
      }
      cw::Rig rig = rigging->GetRig();
      const std::vector<cw::PartRigging>& details = rigging->GetPartRigging();
      if (!windows.empty())
      {
        const cw::CameraParameters camera =
          a->Camera.empty() ? cw::DefaultCamera(model) : cw::ReadCamera(a->Camera);
        for (const auto& [name, curve] : windows)
        {
          auto part = std::find_if(rig.Parts.begin(), rig.Parts.end(),
            [&name = name](const cw::RigPart& p) { return p.Name == name; });
          if (part == rig.Parts.end())
          {
            throw cw::InputError(a->Model, name, "--window: part '" + name + "' was not rigged");
          }
          part->HasWindow = true;
          part->Window = cw::RigWindow{};
          part->Window.Offset = a->WindowOffset;
          part->Window.Erosion = Erosion(a->WindowErosion);
          if (curve == "auto" || curve == "auto-four-sided")
          {
            const cw::AutomaticWindowResult found =
              cw::AutomaticWindowCurve(model, cw::FindPart(model, name), camera);
            if (!found.Ok)
            {
              throw cw::InputError(a->Model, name, "--window auto: " + found.Error);
            }
            for (const Eigen::Vector3d& p : found.Curve)
            {
              part->Window.Curve.Points.push_back({ { p[0], p[1], p[2] } });
            }
            if (curve == "auto-four-sided")
            {
              // Split into four arcs at the curve points nearest the corners of its best-fit
              // rectangle (cwFourSidedWindow.h's automatic corners), fixed here.
              part->Window.Curve.FourSided = true;
              cw::FourSidedWindowParameters parameters;
              parameters.Offset = a->WindowOffset;
              const cw::FourSidedWindow window(
                cw::ToTriangleMesh(
                  cw::GetPartMesh(model, static_cast<unsigned int>(cw::FindPart(model, name)))),
                found.Curve, cw::AutomaticCorners, parameters);
              if (!window.IsValid())
              {
                throw cw::InputError(
                  a->Model, name, "--window auto-four-sided: four-sided window: " + window.Error());
              }
              part->Window.Curve.Corners = window.Corners();
            }
            // Lifted along the view it was found in, as `cutaway cut --window PART:auto` does
            // (stored for auto-four-sided too: the view it was found in).
            for (int k = 0; k < 3; ++k)
            {
              part->Window.Direction[k] = camera.Position[k] - camera.FocalPoint[k];
            }
          }
          else if (curve.rfind("sketch=", 0) == 0 || curve.rfind("sketch4=", 0) == 0)
          {
            // Sketched on the surface (cwWindowSketch.h): one closed stroke, or two strokes
            // whose ends are joined (four-sided), each drawn in its own camera and viewport.
            const bool four = curve.rfind("sketch4=", 0) == 0;
            const std::string list = curve.substr(four ? 8 : 7);
            std::vector<std::string> files;
            for (size_t begin = 0;;)
            {
              const size_t comma = list.find(',', begin);
              files.push_back(list.substr(begin, comma - begin));
              if (comma == std::string::npos)
              {
                break;
              }
              begin = comma + 1;
            }
            if (files.size() != (four ? 2u : 1u) ||
              std::any_of(
                files.begin(), files.end(), [](const std::string& f) { return f.empty(); }))
            {
              throw UsageError("--window " + name + ":" + curve +
                ": sketch= takes one stroke file, sketch4= two (A.json,B.json)");
            }
            std::vector<cw::Stroke> strokes;
            for (const std::string& f : files)
            {
              try
              {
                strokes.push_back(cw::ReadStroke(f));
              }
              catch (const cw::InputError& e)
              {
                throw cw::InputError(e.File(), name, "--window sketch: " + e.Problem());
              }
            }
            const cw::TriangleMesh mesh = cw::ToTriangleMesh(
              cw::GetPartMesh(model, static_cast<unsigned int>(cw::FindPart(model, name))));
            cw::WindowSketchParameters parameters;
            parameters.Offset = a->WindowOffset;
            const cw::WindowSketchResult sketched = four
              ? cw::SketchFourSidedWindow(mesh, strokes[0], strokes[1], parameters)
              : cw::SketchFreeformWindow(mesh, strokes[0], parameters);
            if (!sketched.Ok)
            {
              throw cw::InputError(list, name, "--window sketch: " + sketched.Error);
            }
            part->Window = sketched.Window;
            part->Window.Erosion = Erosion(a->WindowErosion);
            // The window must build on the part (four-sided: its geodesic grid), as for
            // auto-four-sided.
            const cw::RigWindowCut check(*part, mesh);
            if (!check.IsValid())
            {
              throw cw::InputError(list, name, "--window sketch: " + check.Error());
            }
          }
          else
          {
            part->Window.Curve = cw::ReadWindowCurve(curve);
          }
        }
      }
      if (a->Views == "auto")
      {
        const auto proposed = ProposeViews(model, 6, 256, 256, a->GpuMeasurement);
        rig.Views.insert(rig.Views.end(), proposed.begin(), proposed.end());
      }
      cw::CheckCancelled("rig"); // Ctrl-C during the last part: write nothing
      doc.SetRig(rig);
      doc.SaveRig(a->Out);
      if (!a->Render.empty())
      {
        cw::WritePng(cw::RenderRig(model, rig, render), a->Render);
      }

      if (a->Json)
      {
        nlohmann::ordered_json out;
        out["model"] = a->Model;
        out["rig"] = a->Out;
        if (!a->Render.empty())
        {
          out["render"] = a->Render;
        }
        out["parts"] = nlohmann::ordered_json::array();
        for (size_t i = 0; i < rig.Parts.size(); ++i)
        {
          const auto& d = details[i];
          const auto& m = d.Measures;
          nlohmann::ordered_json p;
          p["name"] = rig.Parts[i].Name;
          p["type"] = cw::PartTypeName(rig.Parts[i].Type);
          p["confidence"] = rig.Parts[i].Confidence;
          p["auto"] = rig.Parts[i].Auto;
          if (rig.Parts[i].HasWindow)
          {
            p["window"] = rig.Parts[i].Window.Curve.FourSided ? "four_sided" : "freeform";
          }
          p["automatic_type"] = cw::PartTypeName(d.Typing.Type);
          nlohmann::ordered_json prob;
          for (int k = 0; k < 4; ++k)
          {
            prob[cw::PartTypeName(static_cast<cw::PartType>(k))] = d.Typing.Probabilities[k];
          }
          p["probabilities"] = prob;
          p["measures"] = { { "thickness", m.Thickness },
            { "cross_section_aspect", m.CrossSectionAspect }, { "slenderness", m.Slenderness },
            { "curve_closure", m.CurveClosure }, { "curve_planarity", m.CurvePlanarity },
            { "cylinder_residual", m.CylinderResidual },
            { "cylinder_side_fraction", m.CylinderSideFraction },
            { "cylinder_coverage", m.CylinderCoverage }, { "solidity", m.Solidity },
            { "cylinder_aspect", m.CylinderAspect }, { "elongation", m.Elongation },
            { "flatness", m.Flatness }, { "box_faces", m.BoxFaces } };
          out["parts"].push_back(p);
        }
        out["warnings"] = diag.Warnings;
        std::cout << out.dump(2) << "\n";
      }
      else
      {
        std::cout << std::left << std::setw(44) << "part" << std::setw(12) << "type" << std::right
                  << std::setw(11) << "confidence"
                  << "  source\n";
        for (const auto& p : rig.Parts)
        {
          char conf[16];
          std::snprintf(conf, sizeof conf, "%.2f", p.Confidence);
          std::cout << std::left << std::setw(44) << p.Name << std::setw(12)
                    << cw::PartTypeName(p.Type) << std::right << std::setw(11) << conf << "  "
                    << (p.Auto ? "auto" : "user")
                    << (p.HasWindow
                           ? (p.Window.Curve.FourSided ? ", four-sided window" : ", window")
                           : "")
                    << "\n";
        }
        std::cout << rig.Parts.size() << " parts rigged, written to " << a->Out << "\n";
        if (!a->Render.empty())
        {
          std::cout << "mappings rendered to " << a->Render << "\n";
        }
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
