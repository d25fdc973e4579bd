// `cutaway cut MODEL --rig RIG.json --cut PART:u0,u1[,v0,v1,w0,w1] ... [--bevel DEG]
//  [--export DIR] [-o OUT.png] [--style plain|illustrative] [--labels [NAME ...]]
//  [--camera CAM.json] [--azimuth A] [--elevation E] [--size WxH] [--exact|--interactive]`:
// cuts parts by ranges of their rig mappings (Li et al. 2007, section 5.1: box parts by a
// (u, v, w) box; long and short tubes transversely by a u range, or by a (u, angle, radius)
// wedge when four or six numbers are given; shells with a window mapping by their window:
// freeform eroded by u0 + 1 - u1, four-sided the (u, v) rectangle; other shells with a frame
// by a box), caps the cuts, and renders
// the result (cut surfaces in their own colour in the illustrative style, the default) and/or
// exports each remaining part as a VTP with parts.json (io/cwCutExport.h). --bevel turns the
// cutting volumes' side faces toward the camera (section 7.1). Exact cuts by default (CGAL
// corefinement); --interactive uses the fast path a drag uses.
// --window PART:auto[:u] | PART:CURVE.json[:u | :u0,u1,v0,v1] cuts a window in a shell part
// (section 5.1, "Window cutting volumes"): freeform from a bounding curve found from the
// command's view (cwAutomaticWindow.h) or read from a curve file (io/cwWindowCurve.h), eroded
// by u (default 0, the whole window); four-sided when the file has "corners", the rectangle
// [u0,u1] x [v0,v1] of its geodesic grid (default the whole window; one number u shrinks it to
// [u/2, 1 - u/2]^2). --window-offset sets how far the window volume reaches to each side of the
// surface (default the part's mean edge length; a solid part needs its thickness).
// The command adapts the engine's document (cw::Document): reader -> vtkCwCutModelFilter.
// Exit codes: 2 for a malformed --cut, --window or range, 3 for a part the model or the rig
// lacks, a curve file that cannot be read, or a window that cannot be made (naming the part).
#include "cwCli.h"
#include "cwPictureFlags.h"
#include "cwProgressLine.h"

#include "cwAutomaticWindow.h"
#include "cwCamera.h"
#include "cwCutExport.h"
#include "cwCutModel.h"
#include "cwDocument.h"
#include "cwFourSidedWindow.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwWindowCurve.h"
#include "cwWindowCut.h"

#include <vtkCamera.h>
#include <vtkNew.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

namespace cwcli
{

namespace
{

/// "PART:u0,u1[,v0,v1,w0,w1]"; throws UsageError.
cw::CutRequest ParseCut(const std::string& text)
{
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size())
  {
    throw UsageError("--cut must be PART:u0,u1[,v0,v1[,w0,w1]], not '" + text + "'");
  }
  cw::CutRequest cut;
  cut.Part = text.substr(0, colon);
  std::vector<double> values;
  std::stringstream list(text.substr(colon + 1));
  std::string item;
  while (std::getline(list, item, ','))
  {
    size_t used = 0;
    double value = 0.0;
    try
    {
      value = std::stod(item, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
    {
      throw UsageError("--cut " + text + ": '" + item + "' is not a number");
    }
    values.push_back(value);
  }
  if (values.size() != 2 && values.size() != 4 && values.size() != 6)
  {
    throw UsageError(
      "--cut " + text + ": give 2 numbers (u0,u1), 4 (u0,u1,v0,v1) or 6 (u0,u1,v0,v1,w0,w1)");
  }
  for (size_t k = 0; k < values.size(); k += 2)
  {
    const char* axis = k == 0 ? "u" : (k == 2 ? "v" : "w");
    if (!(values[k] >= 0.0 && values[k + 1] <= 1.0 && values[k] < values[k + 1]))
    {
      throw UsageError(
        "--cut " + text + ": the " + axis + " range must satisfy 0 <= lower < upper <= 1");
    }
  }
  cut.Range.U0 = values[0];
  cut.Range.U1 = values[1];
  if (values.size() >= 4)
  {
    cut.HasVW = true;
    cut.Range.V0 = values[2];
    cut.Range.V1 = values[3];
  }
  if (values.size() == 6)
  {
    cut.Range.W0 = values[4];
    cut.Range.W1 = values[5];
  }
  return cut;
}

/// "a,b,..." as numbers in [0, 1]; false when an item is not a number.
bool ParseUnitNumbers(const std::string& text, std::vector<double>& values)
{
  values.clear();
  std::stringstream list(text);
  std::string item;
  while (std::getline(list, item, ','))
  {
    size_t used = 0;
    try
    {
      values.push_back(std::stod(item, &used));
    }
    catch (const std::exception&)
    {
      return false;
    }
    if (used != item.size() || !std::isfinite(values.back()))
    {
      return false;
    }
  }
  return !values.empty();
}

/// One --window: the part, "auto" or a curve file, and its numbers (none: the whole window).
struct WindowRequest
{
  std::string Part, Curve;
  std::vector<double> Values;
};

/// "PART:auto[:u]" or "PART:CURVE.json[:NUMBERS]"; throws UsageError.
WindowRequest ParseWindow(const std::string& text)
{
  const std::string form = "--window must be PART:auto[:u] or PART:CURVE.json[:u | :u0,u1,v0,v1]";
  WindowRequest w;
  std::string rest = text;
  size_t colon = rest.rfind(':');
  if (colon != std::string::npos && colon > 0 && ParseUnitNumbers(rest.substr(colon + 1), w.Values))
  {
    rest = rest.substr(0, colon);
  }
  else
  {
    w.Values.clear();
  }
  colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == rest.size())
  {
    throw UsageError(form + ", not '" + text + "'");
  }
  w.Part = rest.substr(0, colon);
  w.Curve = rest.substr(colon + 1);
  for (double v : w.Values)
  {
    if (!(v >= 0.0 && v <= 1.0))
    {
      throw UsageError("--window " + text + ": numbers must lie in [0, 1]");
    }
  }
  if (w.Values.size() != 0 && w.Values.size() != 1 && w.Values.size() != 4)
  {
    throw UsageError(form + ": give one number (u) or four (u0,u1,v0,v1), not '" + text + "'");
  }
  if (w.Values.size() == 4 && !(w.Values[0] < w.Values[1] && w.Values[2] < w.Values[3]))
  {
    throw UsageError("--window " + text + ": the ranges must satisfy u0 < u1 and v0 < v1");
  }
  if (w.Values.size() == 1 && !(w.Values[0] < 1.0))
  {
    throw UsageError("--window " + text + ": u = 1 closes the window; give u < 1");
  }
  return w;
}

/// The window's cutting volume on the model's part; throws InputError naming the part and
/// the curve file (or the model, for an automatic curve).
cw::CutRequest WindowCut(vtkPartitionedDataSetCollection* model, const std::string& modelPath,
  const WindowRequest& w, const cw::CameraParameters& camera, int width, int height, double offset,
  cw::FreeformWindowParameters::ErosionMode erosion)
{
  const int index = cw::FindPart(model, w.Part);
  if (index < 0)
  {
    throw cw::InputError(
      modelPath, w.Part, "--window: the model has no part named '" + w.Part + "'");
  }
  const cw::TriangleMesh shell = cw::ToTriangleMesh(cw::GetPartMesh(model, index));
  std::vector<Eigen::Vector3d> curve;
  cw::WindowCurve file;
  const bool automatic = w.Curve == "auto";
  const std::string source = automatic ? modelPath : w.Curve;
  if (automatic)
  {
    cw::AutomaticWindowParameters parameters;
    parameters.Width = width;
    parameters.Height = height;
    parameters.Stride = std::max(1, std::max(width, height) / 256);
    const cw::AutomaticWindowResult found =
      cw::AutomaticWindowCurve(model, index, camera, parameters);
    if (!found.Ok)
    {
      throw cw::InputError(source, w.Part, "--window auto: " + found.Error);
    }
    curve = found.Curve;
  }
  else
  {
    file = cw::ReadWindowCurve(w.Curve);
    for (const auto& p : file.Points)
    {
      curve.emplace_back(p[0], p[1], p[2]);
    }
  }
  if (shell.Triangles.empty())
  {
    throw cw::InputError(source, w.Part, "--window: part '" + w.Part + "' has no triangles");
  }
  cw::CutRequest cut;
  cut.Part = w.Part;
  if (file.FourSided)
  {
    cw::FourSidedWindowParameters parameters;
    parameters.Offset = offset;
    parameters.Region = erosion == cw::FreeformWindowParameters::Surface
      ? cw::FourSidedWindowParameters::Surface
      : erosion == cw::FreeformWindowParameters::Planar ? cw::FourSidedWindowParameters::Planar
                                                        : cw::FourSidedWindowParameters::Auto;
    const cw::FourSidedWindow window(shell, curve, file.Corners, parameters);
    if (!window.IsValid())
    {
      throw cw::InputError(source, w.Part, "--window: four-sided window: " + window.Error());
    }
    cw::ParameterRange range;
    if (w.Values.size() == 1)
    {
      range.U0 = range.V0 = 0.5 * w.Values[0];
      range.U1 = range.V1 = 1.0 - 0.5 * w.Values[0];
    }
    else if (w.Values.size() == 4)
    {
      range.U0 = w.Values[0];
      range.U1 = w.Values[1];
      range.V0 = w.Values[2];
      range.V1 = w.Values[3];
    }
    cut.Volume = std::make_shared<cw::CuttingVolume>(window.Volume(range));
  }
  else
  {
    if (w.Values.size() == 4)
    {
      throw UsageError("--window " + w.Part + ":" + w.Curve +
        ": a freeform window takes one number (u); four are for a curve file with corners");
    }
    cw::FreeformWindowParameters parameters;
    parameters.Offset = offset;
    parameters.Erosion = erosion;
    if (automatic) // lifted along the view it was found in
    {
      parameters.Direction = Eigen::Vector3d(camera.Position[0] - camera.FocalPoint[0],
        camera.Position[1] - camera.FocalPoint[1], camera.Position[2] - camera.FocalPoint[2]);
    }
    const cw::FreeformWindow window(shell, curve, parameters);
    if (!window.IsValid())
    {
      throw cw::InputError(
        source, w.Part, "--window: the bounding curve encloses no area on part '" + w.Part + "'");
    }
    cut.Volume =
      std::make_shared<cw::CuttingVolume>(window.Volume(w.Values.empty() ? 0.0 : w.Values[0]));
  }
  if (!cut.Volume->IsValid())
  {
    throw cw::InputError(source, w.Part,
      "--window: the window misses part '" + w.Part + "' (its region lies off the surface)");
  }
  return cut;
}

/// The camera after azimuth and elevation, as cw::ApplyCamera sets it up.
cw::CameraParameters TurnedCamera(const cw::CameraParameters& c, double azimuth, double elevation)
{
  vtkNew<vtkCamera> camera;
  camera->SetPosition(c.Position.data());
  camera->SetFocalPoint(c.FocalPoint.data());
  camera->SetViewUp(c.ViewUp.data());
  camera->SetViewAngle(c.ViewAngle);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  cw::CameraParameters out = c;
  camera->GetPosition(out.Position.data());
  camera->GetFocalPoint(out.FocalPoint.data());
  camera->GetViewUp(out.ViewUp.data());
  return out;
}

} // namespace

Command RegisterCut(CLI::App& app)
{
  struct Args
  {
    std::string Model, Rig, Export, Output, Camera, Size = "800x600";
    std::vector<std::string> Cuts, Windows, Targets;
    PictureArgs Picture;
    double Bevel = 0.0, Azimuth = 0.0, Elevation = 0.0, WindowOffset = 0.0;
    std::string WindowErosion = "auto";
    bool Exact = false, Interactive = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "cut", "Cut parts by ranges of their rig mappings, with caps; render and/or export");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("--rig", a->Rig, "Rig file of the model (cutaway rig)")->required();
  sub->add_option("--cut", a->Cuts,
    "PART:u0,u1[,v0,v1[,w0,w1]]: a range of the part's mapping in [0,1] to cut away "
    "(box: u,v,w box; tube: u range, or u, angle, radius wedge; shell with a rig window: "
    "freeform eroded by u0+1-u1, four-sided the u,v rectangle); repeatable");
  sub->add_option("--window", a->Windows,
    "PART:auto[:u] or PART:CURVE.json[:u | :u0,u1,v0,v1]: a window cut in a shell part, its "
    "bounding curve found from the view (auto) or read from a file; repeatable");
  sub
    ->add_option("--window-offset", a->WindowOffset,
      "How far window volumes reach to each side of the surface, model units (0: the part's "
      "mean edge length)")
    ->capture_default_str();
  sub
    ->add_option("--window-erosion", a->WindowErosion,
      "--window freeform windows: surface (the paper's: eroded along the surface, sheets along "
      "its normals), planar (eroded in the curve's best-fit plane, lifted along the view) or "
      "auto (surface unless its sheets fold over at the offset, then planar)")
    ->check(CLI::IsMember({ "auto", "surface", "planar" }))
    ->capture_default_str();
  sub
    ->add_option("--bevel", a->Bevel,
      "Bevel angle in degrees, 0..60 (faces turned toward "
      "the camera)")
    ->capture_default_str();
  sub->add_option("--export", a->Export, "Write each remaining part as a VTP and parts.json here");
  sub->add_option("-o,--output", a->Output, "Render the cut model to this PNG");
  AddPictureOptions(sub, a->Picture);
  sub->add_option("--targets", a->Targets,
    "Emphasize these parts in the picture (illustrative style): the others desaturated");
  sub->add_option("--camera", a->Camera, "Camera JSON file (default: anterior view)");
  sub->add_option("--azimuth", a->Azimuth, "Degrees about the view-up axis")->capture_default_str();
  sub->add_option("--elevation", a->Elevation, "Degrees up")->capture_default_str();
  sub->add_option("--size", a->Size, "Image size WxH")->capture_default_str();
  CLI::Option* exact = sub->add_flag("--exact", a->Exact, "Exact cut (CGAL corefinement; default)");
  sub->add_flag("--interactive", a->Interactive, "Fast cut (convex clipping), as when dragging")
    ->excludes(exact);

  return { sub,
    [a]()
    {
      if (a->Output.empty() && a->Export.empty())
      {
        throw UsageError("nothing to write: give -o OUT.png and/or --export DIR");
      }
      if (a->Cuts.empty() && a->Windows.empty())
      {
        throw UsageError("nothing to cut: give --cut PART:RANGE and/or --window PART:CURVE");
      }
      if (!(a->WindowOffset >= 0.0 && std::isfinite(a->WindowOffset)))
      {
        throw UsageError("--window-offset must be a length >= 0");
      }
      std::vector<WindowRequest> windows;
      for (const std::string& text : a->Windows)
      {
        windows.push_back(ParseWindow(text));
      }
      if (!(a->Bevel >= 0.0 && a->Bevel <= 60.0))
      {
        throw UsageError("--bevel must be between 0 and 60 degrees");
      }
      std::vector<cw::CutRequest> cuts;
      for (const std::string& text : a->Cuts)
      {
        cuts.push_back(ParseCut(text));
      }
      if (!a->Targets.empty() && a->Picture.Style != "illustrative")
      {
        throw UsageError("--targets needs --style illustrative");
      }
      cw::RenderOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      if (!a->Output.empty() && cw::LowerExtension(a->Output) != ".png")
      {
        throw UsageError("-o must name a .png file, not '" + a->Output + "'");
      }
      options.Azimuth = a->Azimuth;
      options.Elevation = a->Elevation;

      // The engine's document (app/engine/cwDocument.h): the model as the reader's pipeline
      // (reader -> [smoother]), the rig, the cuts; cut by reader -> vtkCwCutModelFilter.
      cw::Diagnostics diag;
      cw::Document doc;
      doc.SetModelSource(OpenModel(a->Model, diag), a->Model);
      vtkPartitionedDataSetCollection* model = doc.GetModel();
      doc.LoadRig(a->Rig);
      for (cw::CutRequest& cut : cuts)
      {
        cut.Part = PartIdentifier(model, cut.Part, "--cut");
      }
      for (WindowRequest& w : windows)
      {
        w.Part = PartIdentifier(model, w.Part, "--window");
      }
      for (std::string& name : a->Targets)
      {
        name = PartIdentifier(model, name, "--targets");
      }
      for (const std::string& name : a->Targets)
      {
        if (cw::FindPart(model, name) < 0)
        {
          throw UsageError("--targets: no part named '" + name + "' in " + a->Model);
        }
      }
      const cw::IllustrationStyle style = MakePictureStyle(a->Picture, model, a->Model, a->Targets);
      const cw::CameraParameters camera =
        a->Camera.empty() ? cw::DefaultCamera(model) : cw::ReadCamera(a->Camera);
      options.Camera = camera;
      const cw::CameraParameters turned = TurnedCamera(camera, a->Azimuth, a->Elevation);

      cw::CutModelOptions cutOptions;
      cutOptions.Interactive = a->Interactive;
      cutOptions.BevelDegrees = a->Bevel;
      cutOptions.ViewDirection = Eigen::Vector3d(turned.Position[0] - turned.FocalPoint[0],
        turned.Position[1] - turned.FocalPoint[1], turned.Position[2] - turned.FocalPoint[2]);
      if (!a->Output.empty())
      {
        const std::string why = PrepareRendering();
        if (!why.empty())
        {
          std::cerr << "cutaway: error: " << why << "\n";
          return static_cast<int>(ExitNoDisplay);
        }
      }
      ProgressLine progress("cut"); // on a terminal only (cwProgressLine.h)
      for (const WindowRequest& w : windows)
      {
        progress.Report("finding the window of " + w.Part);
        cuts.push_back(
          WindowCut(model, a->Model, w, turned, options.Width, options.Height, a->WindowOffset,
            a->WindowErosion == "surface"    ? cw::FreeformWindowParameters::Surface
              : a->WindowErosion == "planar" ? cw::FreeformWindowParameters::Planar
                                             : cw::FreeformWindowParameters::Auto));
      }
      cutOptions.Progress = [&progress](const std::string& step, double fraction)
      { progress.Report(step, fraction); };
      doc.SetCuts(cuts);
      cw::CutModelResult result;
      try
      {
        result = doc.Cut(cutOptions);
      }
      catch (const cw::CutModelError& e)
      {
        throw cw::InputError(a->Rig, e.Part, e.what());
      }
      cutOptions.Progress = nullptr;
      progress.Finish(); // before the warnings
      for (const std::string& warning : result.Warnings)
      {
        std::cerr << "cutaway: warning: " << warning << "\n";
      }

      if (!a->Export.empty())
      {
        cw::CutExport out;
        for (unsigned int i = 0; i < cw::GetNumberOfParts(result.Model); ++i)
        {
          const std::string name = cw::GetPartName(result.Model, i);
          if (std::find(result.Removed.begin(), result.Removed.end(), name) == result.Removed.end())
          {
            out.Parts.emplace_back(name, cw::GetPartMesh(result.Model, i));
          }
        }
        out.Removed = result.Removed;
        out.HasCamera = true;
        out.Camera = turned;
        cw::WriteCutExport(out, a->Export);
      }
      if (!a->Output.empty())
      {
        progress.Report("drawing the picture");
        cw::WritePng(cw::RenderIllustration(result.Model, options, style), a->Output);
        progress.Finish();
      }
      for (const std::string& name : result.CutParts)
      {
        const bool removed =
          std::find(result.Removed.begin(), result.Removed.end(), name) != result.Removed.end();
        std::cout << (removed ? "removed " : "cut ") << name << "\n";
      }
      if (!a->Export.empty())
      {
        std::cout << a->Export << "\n";
      }
      if (!a->Output.empty())
      {
        std::cout << a->Output << "\n";
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
