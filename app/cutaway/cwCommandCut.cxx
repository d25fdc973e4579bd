// `cutaway cut MODEL --rig RIG.json --cut PART:u0,u1[,v0,v1,w0,w1] ... [--bevel DEG]
//  [--export DIR] [-o OUT.png] [--style plain|illustrative] [--labels [NAME ...]]
//  [--camera CAM.json] [--azimuth A] [--elevation E] [--size WxH] [--exact|--interactive]`:
// cuts parts by ranges of their rig mappings (Li et al. 2007, section 5.1: box parts by a
// (u, v, w) box; long and short tubes transversely by a u range, or by a (u, angle, radius)
// wedge when six numbers are given; shells with a frame by a box), caps the cuts, and renders
// the result (cut surfaces in their own colour in the illustrative style, the default) and/or
// exports each remaining part as a VTP with parts.json (io/cwCutExport.h). --bevel turns the
// cutting volumes' side faces toward the camera (section 7.1). Exact cuts by default (CGAL
// corefinement); --interactive uses the fast path a drag uses.
// Exit codes: 2 for a malformed --cut or range, 3 for a part the model or the rig lacks.
#include "cwCli.h"

#include "cwCamera.h"
#include "cwCutExport.h"
#include "cwCutModel.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwRig.h"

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
    throw UsageError("--cut must be PART:u0,u1[,v0,v1,w0,w1], not '" + text + "'");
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
  if (values.size() != 2 && values.size() != 6)
  {
    throw UsageError("--cut " + text + ": give 2 numbers (u0,u1) or 6 (u0,u1,v0,v1,w0,w1)");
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
  if (values.size() == 6)
  {
    cut.HasVW = true;
    cut.Range.V0 = values[2];
    cut.Range.V1 = values[3];
    cut.Range.W0 = values[4];
    cut.Range.W1 = values[5];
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
    std::string Model, Rig, Export, Output, Camera, Size = "800x600", Style = "illustrative";
    std::vector<std::string> Cuts, Labels;
    double Bevel = 0.0, Azimuth = 0.0, Elevation = 0.0;
    bool Exact = false, Interactive = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "cut", "Cut parts by ranges of their rig mappings, with caps; render and/or export");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("--rig", a->Rig, "Rig file of the model (cutaway rig)")->required();
  sub
    ->add_option("--cut", a->Cuts,
      "PART:u0,u1[,v0,v1,w0,w1]: a range of the part's mapping in [0,1] to cut away "
      "(box: u,v,w box; tube: u range, or u, angle, radius wedge with six); repeatable")
    ->required();
  sub
    ->add_option("--bevel", a->Bevel,
      "Bevel angle in degrees, 0..60 (faces turned toward "
      "the camera)")
    ->capture_default_str();
  sub->add_option("--export", a->Export, "Write each remaining part as a VTP and parts.json here");
  sub->add_option("-o,--output", a->Output, "Render the cut model to this PNG");
  sub->add_option("--style", a->Style, "plain | illustrative (cut surfaces coloured)")
    ->capture_default_str();
  CLI::Option* labels = sub->add_option(
    "--labels", a->Labels, "Label these parts (by name; none given = every visible part)");
  labels->expected(0, -1);
  sub->add_option("--camera", a->Camera, "Camera JSON file (default: anterior view)");
  sub->add_option("--azimuth", a->Azimuth, "Degrees about the view-up axis")->capture_default_str();
  sub->add_option("--elevation", a->Elevation, "Degrees up")->capture_default_str();
  sub->add_option("--size", a->Size, "Image size WxH")->capture_default_str();
  CLI::Option* exact = sub->add_flag("--exact", a->Exact, "Exact cut (CGAL corefinement; default)");
  sub->add_flag("--interactive", a->Interactive, "Fast cut (convex clipping), as when dragging")
    ->excludes(exact);

  return { sub,
    [a, labels]()
    {
      if (a->Output.empty() && a->Export.empty())
      {
        throw UsageError("nothing to write: give -o OUT.png and/or --export DIR");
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
      cw::IllustrationStyle style;
      if (!cw::StyleFromName(a->Style, style))
      {
        throw UsageError("--style must be plain or illustrative, not '" + a->Style + "'");
      }
      style.Labels.Enabled = labels->count() > 0;
      for (const std::string& name : a->Labels)
      {
        if (!name.empty())
        {
          style.Labels.Parts.push_back(name);
        }
      }
      cw::RenderOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      if (!a->Output.empty() && cw::LowerExtension(a->Output) != ".png")
      {
        throw UsageError("-o must name a .png file, not '" + a->Output + "'");
      }
      options.Azimuth = a->Azimuth;
      options.Elevation = a->Elevation;

      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag);
      const cw::Rig rig = cw::ReadRig(a->Rig);
      for (const std::string& name : style.Labels.Parts)
      {
        if (cw::FindPart(model, name) < 0)
        {
          throw UsageError("--labels: no part named '" + name + "' in " + a->Model);
        }
      }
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
      cw::CutModelResult result;
      try
      {
        result = cw::CutModel(model, rig, cuts, cutOptions);
      }
      catch (const cw::CutModelError& e)
      {
        throw cw::InputError(a->Rig, e.Part, e.what());
      }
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
        cw::WritePng(cw::RenderIllustration(result.Model, options, style), a->Output);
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
