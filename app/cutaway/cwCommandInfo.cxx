// `cutaway info MODEL [--json]`: per part name, points, triangles, closed, bounds; totals.
#include "cwCli.h"
#include "cwResourceLimits.h"

#include "cwMeshInfo.h"
#include "cwPartNames.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace cwcli
{

Command RegisterInfo(CLI::App& app)
{
  struct Args
  {
    std::string Model;
    bool Json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("info", "Parts of a model: points, triangles, closed, bounds");
  sub->add_option("MODEL", args->Model, "Model file or folder of part files")->required();
  sub->add_flag("--json", args->Json, "Print JSON instead of a table");

  return { sub,
    [args]()
    {
      cw::Diagnostics diag;
      auto model = LoadModel(args->Model, diag, args->Json);
      nlohmann::json out;
      out["model"] = args->Model;
      out["parts"] = nlohmann::json::array();
      std::ostringstream table;
      table << std::left << std::setw(44) << "part" << std::right << std::setw(10) << "points"
            << std::setw(11) << "triangles" << std::setw(8) << "closed"
            << "  bounds\n";
      vtkIdType triangles = 0, points = 0;
      int closed = 0;
      for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
      {
        cw::CheckCancelled("info"); // before each part's closedness test; nothing printed yet
        vtkPolyData* mesh = cw::GetPartMesh(model, i);
        double b[6];
        mesh->GetBounds(b);
        const bool isClosed = cw::IsClosedSurface(mesh);
        nlohmann::json part;
        part["name"] = cw::GetPartName(model, i);
        part["display_name"] = cw::PartDisplayName(model, i);
        part["points"] = mesh->GetNumberOfPoints();
        part["triangles"] = mesh->GetNumberOfPolys();
        part["closed"] = isClosed;
        part["bounds"] = { b[0], b[1], b[2], b[3], b[4], b[5] };
        double rgb[3];
        if (cw::GetPartColor(model, i, rgb))
        {
          part["color"] = { rgb[0], rgb[1], rgb[2] };
        }
        const auto groups = cw::GetPartGroups(model, i);
        if (!groups.empty())
        {
          part["groups"] = groups;
        }
        out["parts"].push_back(part);
        triangles += mesh->GetNumberOfPolys();
        points += mesh->GetNumberOfPoints();
        closed += isClosed ? 1 : 0;
        char bounds[160];
        std::snprintf(bounds, sizeof bounds, "[%.4g, %.4g] x [%.4g, %.4g] x [%.4g, %.4g]", b[0],
          b[1], b[2], b[3], b[4], b[5]);
        table << std::left << std::setw(44) << cw::GetPartName(model, i) << std::right
              << std::setw(10) << mesh->GetNumberOfPoints() << std::setw(11)
              << mesh->GetNumberOfPolys() << std::setw(8) << (isClosed ? "yes" : "no") << "  "
              << bounds << "\n";
      }
      out["triangles"] = triangles;
      out["points"] = points;
      out["closed_parts"] = closed;
      out["warnings"] = diag.Warnings;
      if (args->Json)
      {
        std::cout << out.dump(2) << "\n";
      }
      else
      {
        std::cout << table.str() << cw::GetNumberOfParts(model) << " parts (" << closed
                  << " closed), " << points << " points, " << triangles << " triangles\n";
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
