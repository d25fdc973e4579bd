// `cutaway render MODEL -o OUT.png [--camera CAM.json] [--azimuth A] [--elevation E]
//  [--size WxH] [--save-camera CAM.json] [--style plain|illustrative] [--labels [NAME ...]]
//  [--targets NAME ...]`: an offscreen render, plain or illustrative (Li et al. 2007, 5.4),
//  optionally labelled, with the targets emphasized (the other parts desaturated, 7.2).
#include "cwCli.h"

#include "cwCamera.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwPictureFlags.h"

#include <iostream>
#include <memory>

namespace cwcli
{

Command RegisterRender(CLI::App& app)
{
  struct Args
  {
    std::string Model, Camera, SaveCamera, Output, Size = "800x600";
    double Azimuth = 0, Elevation = 0;
    std::vector<std::string> Targets;
    PictureArgs Picture;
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
  a->Picture.Style = "plain";
  AddPictureOptions(sub, a->Picture);
  sub->add_option("--targets", a->Targets,
    "Emphasize these parts (illustrative style): every other part is desaturated, the targets "
    "highlighted (--emphasis)");

  return { sub,
    [a]()
    {
      if (!a->Targets.empty() && a->Picture.Style != "illustrative")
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
