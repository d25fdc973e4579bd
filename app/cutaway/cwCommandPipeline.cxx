// `cutaway pipeline run FILE.json [-o OUT.png] [--size WxH] [--export DIR]`: runs a pipeline
// file (a model, filter steps, a view; io/cwPipeline.h) headless and renders its view offscreen
// — the regression render of what the studio's pipeline browser shows — and/or exports the
// view's parts as `cutaway cut --export` does (io/cwCutExport.h: hidden and emptied parts
// listed as removed). `cutaway pipeline filters [--json]` lists
// the filters a step may name, with their parameters.
#include "cwCli.h"

#include "cwCutExport.h"
#include "cwFilterRegistry.h"
#include "cwModelReader.h"
#include "cwPipelineView.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <set>

namespace cwcli
{
namespace
{

nlohmann::ordered_json ValueJson(const cw::PipelineValue& v)
{
  using K = cw::PipelineValue::Kind;
  switch (v.Type)
  {
    case K::Bool:
      return v.Bool;
    case K::String:
      return v.String;
    case K::Vector:
      return { v.Vector[0], v.Vector[1], v.Vector[2] };
    default:
      return v.Number;
  }
}

const char* KindJson(cw::ParameterDescription::Kind k)
{
  using K = cw::ParameterDescription::Kind;
  switch (k)
  {
    case K::Bool:
      return "bool";
    case K::Int:
      return "int";
    case K::Double:
      return "double";
    case K::Vector:
      return "vector3";
    default:
      return "choice";
  }
}

} // namespace

Command RegisterPipeline(CLI::App& app)
{
  struct Args
  {
    std::string File, Output, Size, Export;
    bool Json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("pipeline", "Run pipeline files (model, filters, view)");
  sub->require_subcommand(1);
  CLI::App* run = sub->add_subcommand("run", "Run a pipeline file headless and render its view");
  run->add_option("FILE", a->File, "Pipeline JSON file")->required();
  run->add_option("-o,--output", a->Output, "Output PNG");
  run->add_option("--size", a->Size, "Image size WxH (default: the file's view size)");
  run->add_option("--export", a->Export,
    "Write each shown part as a VTP and parts.json here (as `cutaway cut --export`)");
  CLI::App* filters = sub->add_subcommand("filters", "List the filters a step may name");
  filters->add_flag("--json", a->Json, "As JSON, with every parameter description");

  return { sub,
    [a, run, filters]()
    {
      if (filters->parsed())
      {
        nlohmann::ordered_json out = nlohmann::ordered_json::array();
        for (const cw::FilterDescription& f : cw::FilterRegistry())
        {
          if (!a->Json)
          {
            std::cout << f.Type << "  (" << f.VtkClass << ")  " << f.Help << "\n";
            for (const auto& p : f.Parameters)
            {
              std::cout << "    " << p.Name << " [" << KindJson(p.Type) << "] " << p.Help << "\n";
            }
            continue;
          }
          nlohmann::ordered_json jf;
          jf["type"] = f.Type;
          jf["label"] = f.Label;
          jf["vtk_class"] = f.VtkClass;
          jf["help"] = f.Help;
          jf["needs_rig"] = f.NeedsRig;
          jf["parameters"] = nlohmann::ordered_json::array();
          for (const auto& p : f.Parameters)
          {
            nlohmann::ordered_json jp;
            jp["name"] = p.Name;
            jp["type"] = KindJson(p.Type);
            jp["default"] = ValueJson(p.Default);
            if (p.Type == cw::ParameterDescription::Kind::Int ||
              p.Type == cw::ParameterDescription::Kind::Double)
            {
              jp["range"] = { p.Min, p.Max };
            }
            if (!p.Choices.empty())
            {
              jp["choices"] = p.Choices;
            }
            jp["help"] = p.Help;
            jf["parameters"].push_back(jp);
          }
          out.push_back(jf);
        }
        if (a->Json)
        {
          std::cout << out.dump(2) << "\n";
        }
        return static_cast<int>(ExitOk);
      }
      (void)run;
      if (a->Output.empty() && a->Export.empty())
      {
        throw UsageError("nothing to write: give -o OUT.png and/or --export DIR");
      }
      if (!a->Output.empty() && cw::LowerExtension(a->Output) != ".png")
      {
        throw UsageError("-o must name a .png file, not '" + a->Output + "'");
      }
      cw::Pipeline pipeline = cw::ReadPipeline(a->File);
      if (!a->Size.empty())
      {
        std::tie(pipeline.View.Width, pipeline.View.Height) = ParseSize(a->Size);
      }
      cw::PipelineResult result = cw::EvaluatePipeline(pipeline, a->File);
      for (const std::string& w : result.Warnings.Warnings)
      {
        std::cerr << "cutaway: warning: " << w << "\n";
      }
      if (!a->Export.empty())
      {
        const std::set<std::string> hidden(
          pipeline.View.Hidden.begin(), pipeline.View.Hidden.end());
        cw::CutExport out;
        for (unsigned int i = 0; i < cw::GetNumberOfParts(result.Model); ++i)
        {
          const std::string name = cw::GetPartName(result.Model, i);
          vtkPolyData* mesh = cw::GetPartMesh(result.Model, i);
          if (hidden.count(name) || !mesh || mesh->GetNumberOfCells() == 0)
          {
            out.Removed.push_back(name);
            continue;
          }
          out.Parts.emplace_back(name, mesh);
        }
        out.HasCamera = pipeline.View.Camera.has_value();
        if (out.HasCamera)
        {
          out.Camera = *pipeline.View.Camera;
        }
        cw::WriteCutExport(out, a->Export);
        std::cout << a->Export << "\n";
      }
      if (a->Output.empty())
      {
        return static_cast<int>(ExitOk);
      }
      const std::string why = PrepareRendering();
      if (!why.empty())
      {
        std::cerr << "cutaway: error: " << why << "\n";
        return static_cast<int>(ExitNoDisplay);
      }
      cw::WritePng(cw::RenderPipelineView(pipeline.View, result.Model, result.Shown), a->Output);
      std::cout << a->Output << "\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
