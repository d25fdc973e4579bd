// `cutaway convert MODEL -o OUT [--part-format vtp|ply|stl|obj]`: format from the extension.
#include "cwCli.h"

#include "cwModelReader.h"
#include "cwModelWriter.h"

#include <iostream>
#include <memory>

namespace cwcli
{

Command RegisterConvert(CLI::App& app)
{
  struct Args
  {
    std::string In, Out, PartFormat = "vtp";
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("convert", "Convert a model; the format comes from -o");
  sub->add_option("MODEL", a->In, "Model file or folder of part files")->required();
  sub
    ->add_option("-o,--output", a->Out,
      "Output: .glb or .obj (whole model), .vtp/.ply/.stl (one part), or DIR/ (one file per part)")
    ->required();
  sub->add_option("--part-format", a->PartFormat, "Format of per-part files in DIR/")
    ->capture_default_str();

  return { sub,
    [a]()
    {
      const bool dir = !a->Out.empty() && a->Out.back() == '/';
      const std::string ext = cw::LowerExtension(a->Out);
      if (!dir && !cw::IsWritableExtension(ext))
      {
        throw UsageError("-o must end in .glb, .obj, .vtp, .ply or .stl, or name a folder "
                         "ending in '/', not '" +
          a->Out + "'");
      }
      const std::string& pf = a->PartFormat;
      const std::string fmt = pf.empty() || pf[0] == '.' ? pf : "." + pf;
      if (fmt != ".vtp" && fmt != ".ply" && fmt != ".stl" && fmt != ".obj")
      {
        throw UsageError("--part-format must be vtp, ply, stl or obj");
      }
      cw::Diagnostics diag;
      auto model = LoadModel(a->In, diag);
      if (!dir && (ext == ".vtp" || ext == ".ply" || ext == ".stl") &&
        cw::GetNumberOfParts(model) != 1)
      {
        throw UsageError("a " + ext + " file holds one part but " + a->In + " has " +
          std::to_string(cw::GetNumberOfParts(model)) +
          "; write .glb or .obj, or a folder (-o DIR/ --part-format " + ext.substr(1) + ")");
      }
      cw::WriteModel(model, a->Out, fmt);
      std::cout << a->Out << "\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
