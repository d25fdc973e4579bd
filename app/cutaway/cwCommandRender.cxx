// `cutaway render MODEL -o OUT.png [--camera CAM.json] [--azimuth A] [--elevation E]
//  [--size WxH] [--save-camera CAM.json] [--style plain|illustrative] [--labels [NAME ...]]
//  [--targets NAME ...]`: an offscreen render, plain or illustrative (Li et al. 2007, 5.4),
//  optionally labelled, with the targets emphasized (the other parts desaturated, 7.2).
#include "cwCli.h"

#include "cwCamera.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"

#include <iostream>
#include <memory>

namespace cwcli
{

Command RegisterRender(CLI::App& app)
{
  struct Args
  {
    std::string Model, Camera, SaveCamera, Output, Size = "800x600", Style = "plain";
    double Azimuth = 0, Elevation = 0;
    std::vector<std::string> Labels, Targets;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("render", "Render a model offscreen to a PNG");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("-o,--output", a->Output, "Output PNG")->required();
  sub->add_option("--camera", a->Camera, "Camera JSON file");
  sub->add_option("--azimuth", a->Azimuth, "Degrees about the view-up axis")->capture_default_str();
  sub->add_option("--elevation", a->Elevation, "Degrees up")->capture_default_str();
  sub->add_option("--size", a->Size, "Image size WxH")->capture_default_str();
  sub->add_option("--save-camera", a->SaveCamera, "Write the camera used as JSON");
  sub->add_option("--style", a->Style, "plain | illustrative (edge shadows, depth cueing)")
    ->capture_default_str();
  CLI::Option* labels = sub->add_option(
    "--labels", a->Labels, "Label these parts (by name; none given = every visible part)");
  labels->expected(0, -1);
  sub->add_option("--targets", a->Targets,
    "Emphasize these parts (illustrative style): every other part is desaturated");

  return { sub,
    [a, labels]()
    {
      cw::IllustrationStyle style;
      if (!cw::StyleFromName(a->Style, style))
      {
        throw UsageError("--style must be plain or illustrative, not '" + a->Style + "'");
      }
      style.Labels.Enabled = labels->count() > 0;
      // A bare --labels (label every part) reaches here as one empty name.
      for (const std::string& name : a->Labels)
      {
        if (!name.empty())
        {
          style.Labels.Parts.push_back(name);
        }
      }
      style.Emphasis.Targets = a->Targets;
      if (!a->Targets.empty() && !style.Illustrative)
      {
        throw UsageError("--targets needs --style illustrative");
      }
      cw::RenderOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      if (cw::LowerExtension(a->Output) != ".png")
      {
        throw UsageError("-o must name a .png file, not '" + a->Output + "'");
      }
      if (!a->Camera.empty())
      {
        options.Camera = cw::ReadCamera(a->Camera);
      }
      options.Azimuth = a->Azimuth;
      options.Elevation = a->Elevation;
      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag);
      for (std::string& name : style.Labels.Parts)
      {
        name = PartIdentifier(model, name, "--labels");
      }
      for (std::string& name : a->Targets)
      {
        name = PartIdentifier(model, name, "--targets");
      }
      style.Emphasis.Targets = a->Targets;
      for (const std::string& name : style.Labels.Parts)
      {
        if (cw::FindPart(model, name) < 0)
        {
          throw UsageError("--labels: no part named '" + name + "' in " + a->Model);
        }
      }
      for (const std::string& name : a->Targets)
      {
        if (cw::FindPart(model, name) < 0)
        {
          throw UsageError("--targets: no part named '" + name + "' in " + a->Model);
        }
      }
      const std::string why = PrepareRendering();
      if (!why.empty())
      {
        std::cerr << "cutaway: error: " << why << "\n";
        return static_cast<int>(ExitNoDisplay);
      }
      cw::CameraParameters used;
      auto image = cw::RenderIllustration(model, options, style, &used);
      cw::WritePng(image, a->Output);
      if (!a->SaveCamera.empty())
      {
        cw::WriteCamera(used, a->SaveCamera);
      }
      std::cout << a->Output << "\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
