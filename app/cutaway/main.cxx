// `cutaway`: the command-line front end. Each subcommand is a thin layer over io/ and
// widgets/render/ (and, as they land, the filters), so a picture made headless is the picture
// the studio shows.
//
// Exit codes: 0 ok; 2 bad usage; 3 bad or unreadable input (one line on stderr naming the
// file, the part and the problem); 4 an output could not be written; 5 nothing could be
// rendered (no display, Xvfb missing).
#include "cwCamera.h"
#include "cwDisplay.h"
#include "cwMeshInfo.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwModelWriter.h"

#include <vtkLogger.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>

namespace
{

enum ExitCode
{
  ExitOk = 0,
  ExitUsage = 2,
  ExitBadInput = 3,
  ExitWriteFailed = 4,
  ExitNoDisplay = 5
};

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

void PrintWarnings(const cw::Diagnostics& diag)
{
  for (const auto& w : diag.Warnings)
  {
    std::cerr << "cutaway: warning: " << w << "\n";
  }
}

vtkSmartPointer<vtkPartitionedDataSetCollection> Load(
  const std::string& path, cw::Diagnostics& diag, bool quiet)
{
  auto model = cw::ReadModel(path, &diag);
  if (!quiet)
  {
    PrintWarnings(diag);
  }
  return model;
}

int RunInfo(const std::string& path, bool json)
{
  cw::Diagnostics diag;
  auto model = Load(path, diag, json);
  nlohmann::json out;
  out["model"] = path;
  out["parts"] = nlohmann::json::array();
  std::ostringstream table;
  table << std::left << std::setw(44) << "part" << std::right << std::setw(10) << "points"
        << std::setw(11) << "triangles" << std::setw(8) << "closed" << "  bounds\n";
  vtkIdType triangles = 0, points = 0;
  int closed = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(model, i);
    double b[6];
    mesh->GetBounds(b);
    const bool isClosed = cw::IsClosedSurface(mesh);
    nlohmann::json part;
    part["name"] = cw::GetPartName(model, i);
    part["points"] = mesh->GetNumberOfPoints();
    part["triangles"] = mesh->GetNumberOfPolys();
    part["closed"] = isClosed;
    part["bounds"] = { b[0], b[1], b[2], b[3], b[4], b[5] };
    double rgb[3];
    if (cw::GetPartColor(model, i, rgb))
    {
      part["color"] = { rgb[0], rgb[1], rgb[2] };
    }
    auto groups = cw::GetPartGroups(model, i);
    if (!groups.empty())
    {
      part["groups"] = groups;
    }
    out["parts"].push_back(part);
    triangles += mesh->GetNumberOfPolys();
    points += mesh->GetNumberOfPoints();
    closed += isClosed ? 1 : 0;
    char bounds[160];
    std::snprintf(bounds, sizeof bounds, "[%.4g, %.4g] x [%.4g, %.4g] x [%.4g, %.4g]", b[0], b[1],
      b[2], b[3], b[4], b[5]);
    table << std::left << std::setw(44) << cw::GetPartName(model, i) << std::right
          << std::setw(10) << mesh->GetNumberOfPoints() << std::setw(11)
          << mesh->GetNumberOfPolys() << std::setw(8) << (isClosed ? "yes" : "no") << "  "
          << bounds << "\n";
  }
  out["triangles"] = triangles;
  out["points"] = points;
  out["closed_parts"] = closed;
  out["warnings"] = diag.Warnings;
  if (json)
  {
    std::cout << out.dump(2) << "\n";
  }
  else
  {
    std::cout << table.str() << cw::GetNumberOfParts(model) << " parts (" << closed
              << " closed), " << points << " points, " << triangles << " triangles\n";
  }
  return ExitOk;
}

std::pair<int, int> ParseSize(const std::string& text)
{
  std::smatch m;
  static const std::regex re("^([0-9]{1,5})[xX]([0-9]{1,5})$");
  if (!std::regex_match(text, m, re))
  {
    throw UsageError("--size must be WIDTHxHEIGHT, e.g. 800x600, not '" + text + "'");
  }
  int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < 1 || h < 1 || w > 8192 || h > 8192)
  {
    throw UsageError("--size must be between 1x1 and 8192x8192");
  }
  return { w, h };
}

struct RenderArgs
{
  std::string Model, Camera, SaveCamera, Output, Size = "800x600";
  double Azimuth = 0, Elevation = 0;
};

int RunRender(const RenderArgs& a)
{
  cw::RenderOptions options;
  std::tie(options.Width, options.Height) = ParseSize(a.Size);
  if (cw::LowerExtension(a.Output) != ".png")
  {
    throw UsageError("-o must name a .png file, not '" + a.Output + "'");
  }
  if (!a.Camera.empty())
  {
    options.Camera = cw::ReadCamera(a.Camera);
  }
  options.Azimuth = a.Azimuth;
  options.Elevation = a.Elevation;
  cw::Diagnostics diag;
  auto model = Load(a.Model, diag, false);

  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::cerr << "cutaway: error: " << why << "\n";
    return ExitNoDisplay;
  }
  cw::UseSoftwareRendering();
  cw::CameraParameters used;
  auto image = cw::RenderModel(model, options, &used);
  cw::WritePng(image, a.Output);
  if (!a.SaveCamera.empty())
  {
    cw::WriteCamera(used, a.SaveCamera);
  }
  std::cout << a.Output << "\n";
  return ExitOk;
}

int RunConvert(const std::string& in, const std::string& out, const std::string& partFormat)
{
  const bool dir = !out.empty() && out.back() == '/';
  const std::string ext = cw::LowerExtension(out);
  if (!dir && !cw::IsWritableExtension(ext))
  {
    throw UsageError("-o must end in .glb, .obj, .vtp, .ply or .stl, or name a folder ending "
                     "in '/', not '" + out + "'");
  }
  std::string fmt = partFormat.empty() || partFormat[0] == '.' ? partFormat : "." + partFormat;
  if (fmt != ".vtp" && fmt != ".ply" && fmt != ".stl" && fmt != ".obj")
  {
    throw UsageError("--part-format must be vtp, ply, stl or obj");
  }
  cw::Diagnostics diag;
  auto model = Load(in, diag, false);
  if (!dir && (ext == ".vtp" || ext == ".ply" || ext == ".stl") && cw::GetNumberOfParts(model) != 1)
  {
    throw UsageError("a " + ext + " file holds one part but " + in + " has " +
      std::to_string(cw::GetNumberOfParts(model)) +
      "; write .glb or .obj, or a folder (-o DIR/ --part-format " + ext.substr(1) + ")");
  }
  cw::WriteModel(model, out, fmt);
  std::cout << out << "\n";
  return ExitOk;
}

} // namespace

int main(int argc, char** argv)
{
  // Readers capture VTK's messages and report them as one line naming the file; VTK's own
  // logger would print them a second time.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  CLI::App app{ "Cutaway: interactive cutaway illustrations of multi-part models.\n"
                "Exit codes: 0 ok, 2 bad usage, 3 bad input, 4 write failed, 5 no display." };
  app.require_subcommand(1);
  app.set_version_flag("--version", "cutaway 0.1.0");

  std::string infoModel;
  bool infoJson = false;
  auto* info = app.add_subcommand("info", "Parts of a model: points, triangles, closed, bounds");
  info->add_option("MODEL", infoModel, "Model file or folder of part files")->required();
  info->add_flag("--json", infoJson, "Print JSON instead of a table");

  RenderArgs r;
  auto* render = app.add_subcommand("render", "Render a model offscreen to a PNG");
  render->add_option("MODEL", r.Model, "Model file or folder of part files")->required();
  render->add_option("-o,--output", r.Output, "Output PNG")->required();
  render->add_option("--camera", r.Camera, "Camera JSON file");
  render->add_option("--azimuth", r.Azimuth, "Degrees about the view-up axis")->capture_default_str();
  render->add_option("--elevation", r.Elevation, "Degrees up")->capture_default_str();
  render->add_option("--size", r.Size, "Image size WxH")->capture_default_str();
  render->add_option("--save-camera", r.SaveCamera, "Write the camera used as JSON");

  std::string convIn, convOut, partFormat = "vtp";
  auto* convert = app.add_subcommand("convert", "Convert a model; the format comes from -o");
  convert->add_option("MODEL", convIn, "Model file or folder of part files")->required();
  convert->add_option("-o,--output", convOut,
    "Output: .glb or .obj (whole model), .vtp/.ply/.stl (one part), or DIR/ (one file per part)")
    ->required();
  convert->add_option("--part-format", partFormat, "Format of per-part files in DIR/")
    ->capture_default_str();

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    const int code = app.exit(e);
    return code == 0 ? ExitOk : ExitUsage;
  }

  try
  {
    if (*info)
    {
      return RunInfo(infoModel, infoJson);
    }
    if (*render)
    {
      return RunRender(r);
    }
    if (*convert)
    {
      return RunConvert(convIn, convOut, partFormat);
    }
  }
  catch (const UsageError& e)
  {
    std::cerr << "cutaway: usage error: " << e.what() << "\n";
    return ExitUsage;
  }
  catch (const cw::InputError& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitBadInput;
  }
  catch (const cw::WriteError& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitWriteFailed;
  }
  catch (const std::bad_alloc&)
  {
    std::cerr << "cutaway: error: out of memory\n";
    return ExitBadInput;
  }
  catch (const std::exception& e)
  {
    std::cerr << "cutaway: error: " << e.what() << "\n";
    return ExitBadInput;
  }
  return ExitUsage;
}
