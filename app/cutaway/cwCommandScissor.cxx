// `cutaway scissor MESH --stroke STROKE.json [--stroke OVERDRAW.json ...] [--laser]
// [--part NAME] -o OUTDIR [--json]`: intelligent scissors (Funkhouser et al. 2004, section
// 4). The first stroke proposes the least-cost closed cut, each further stroke over-draws it
// (4.3); with --laser every stroke cuts through everything under it. Writes OUTDIR/part-<i>.vtp
// (i = 0 for the largest part) and prints a summary, or with --json
// {"loop":[[x,y,z],...],"parts":[{"triangles":n,"area":a}],"seconds":t,...}.
#include "cwCli.h"

#include "cwIntelligentScissors.h"
#include "cwModelWriter.h"
#include "cwStroke.h"
#include "vtkCwScissorCut.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

namespace cwcli
{
Command RegisterScissor(CLI::App& app)
{
  struct Args
  {
    std::string Mesh, Out, Part;
    std::vector<std::string> Strokes;
    bool Laser = false, Json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "scissor", "Cut a mesh into parts along the least-cost seam through a paint stroke");
  sub->add_option("MESH", a->Mesh, "Mesh file (or a model; then --part names the part)")
    ->required();
  sub
    ->add_option("--stroke", a->Strokes,
      "Stroke file (JSON: camera, size, points in pixels, radius); the first is the cut, "
      "the others over-draw it; repeatable")
    ->required();
  sub->add_option("-o,--output", a->Out, "Folder for part-<i>.vtp")->required();
  sub->add_option("--part", a->Part, "Part of the model to cut (required for several parts)");
  sub->add_flag("--laser", a->Laser, "Cut through everything under each stroke");
  sub->add_flag("--json", a->Json, "Print a JSON summary");

  return { sub,
    [a]()
    {
      std::vector<cw::Stroke> strokes;
      for (const auto& s : a->Strokes)
      {
        strokes.push_back(cw::ReadStroke(s));
      }
      cw::Diagnostics diag;
      auto model = LoadModel(a->Mesh, diag, a->Json);
      int part = 0;
      if (!a->Part.empty())
      {
        part = cw::FindPart(model, a->Part);
        if (part < 0)
        {
          throw UsageError("--part: " + a->Mesh + " has no part named '" + a->Part +
            "' (`cutaway info " + a->Mesh + "` lists the parts)");
        }
      }
      else if (cw::GetNumberOfParts(model) != 1)
      {
        throw UsageError(a->Mesh + " has " + std::to_string(cw::GetNumberOfParts(model)) +
          " parts; name the one to cut with --part");
      }
      const cw::IndexedMesh mesh = vtkCwScissorCut::ToIndexedMesh(cw::GetPartMesh(model, part));

      const auto start = std::chrono::steady_clock::now();
      std::unique_ptr<cw::IntelligentScissors> scissors;
      try
      {
        scissors = std::make_unique<cw::IntelligentScissors>(mesh, cw::ScissorParameters{});
      }
      catch (const std::invalid_argument& e)
      {
        throw cw::InputError(a->Mesh, cw::GetPartName(model, part), e.what());
      }
      for (size_t i = 0; i < strokes.size(); ++i)
      {
        try
        {
          if (a->Laser)
          {
            scissors->Laser(strokes[i]);
          }
          else if (i == 0)
          {
            scissors->Cut(strokes[i]);
          }
          else
          {
            scissors->OverDraw(strokes[i]);
          }
        }
        catch (const std::invalid_argument& e)
        {
          throw cw::InputError(a->Strokes[i], "", e.what());
        }
      }
      const cw::ScissorResult result = scissors->Split();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      std::error_code ec;
      std::filesystem::create_directories(a->Out, ec);
      if (ec)
      {
        throw cw::WriteError(a->Out + ": cannot create the folder: " + ec.message());
      }
      for (int i = 0; i < result.NumberOfParts; ++i)
      {
        cw::WritePartMesh(vtkCwScissorCut::PartMesh(mesh, result.TriangleParts, i),
          (std::filesystem::path(a->Out) / ("part-" + std::to_string(i) + ".vtp")).string());
      }

      if (!a->Json)
      {
        for (const auto& w : result.Warnings)
        {
          std::cerr << "cutaway: warning: " << w << "\n";
        }
      }
      if (a->Json)
      {
        nlohmann::ordered_json out;
        out["loop"] = result.Contours.empty() ? nlohmann::ordered_json::array()
                                              : nlohmann::ordered_json(result.Contours[0]);
        out["parts"] = nlohmann::ordered_json::array();
        for (int i = 0; i < result.NumberOfParts; ++i)
        {
          out["parts"].push_back(
            { { "triangles", result.PartTriangles[i] }, { "area", result.PartAreas[i] } });
        }
        out["seconds"] = seconds;
        out["cost"] = result.Cost;
        out["contours"] = result.Contours;
        out["warnings"] = result.Warnings;
        std::cout << out.dump(2) << "\n";
      }
      else
      {
        std::cout << result.NumberOfParts << " parts written to " << a->Out << " (cut of "
                  << (result.Contours.empty() ? 0 : result.Contours[0].size()) << " points, "
                  << seconds << " s)\n";
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
