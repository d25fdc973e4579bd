// `cutaway align SOURCE TARGET [--json] [-o ALIGNED] [--method ssd|pca] [--bandwidth B]
//  [--no-mirror]`: places SOURCE onto TARGET (Funkhouser et al. 2004, section 6.1): the
// similarity minimizing the sum of squared distances between the surfaces, rotation and
// mirror found globally by SO(3) correlation (ssd, the default), or by principal axes with
// heaviest-side flips (pca, the section 8.3 baseline). All parts of a model count as one
// surface. JSON: {"matrix":[16, row-major],"rotation":[9],"translation":[3],"scale":s,
// "mirror":bool,"distance":d,"seconds":t} with matrix = [scale * rotation | translation],
// rotation orthonormal (determinant -1 when mirror), distance the SSD distance at the result.
// -o writes the moved source: .vtp/.ply/.stl as one merged surface, .glb/.obj or a folder
// with its parts.
#include "cwCli.h"

#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwOptimalAlignment.h"
#include "cwShapeSearchModel.h"
#include "vtkCwOptimalAligner.h"

#include <vtkAppendPolyData.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

namespace cwcli
{

namespace
{
cw::SurfaceMesh Surface(vtkPartitionedDataSetCollection* model, const std::string& path)
{
  cw::SurfaceMesh mesh = cw::SurfaceFromModel(model);
  if (mesh.Triangles.empty())
  {
    throw cw::InputError(path, "", "the model has no polygons to align");
  }
  return mesh;
}

void WriteAligned(
  vtkPartitionedDataSetCollection* model, const std::array<double, 16>& m, const std::string& path)
{
  const std::string ext = cw::LowerExtension(path);
  const unsigned int parts = cw::GetNumberOfParts(model);
  for (unsigned int i = 0; i < parts; ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(model, i);
    if (mesh)
    {
      mesh->ShallowCopy(vtkCwOptimalAligner::TransformPolyData(mesh, m));
    }
  }
  if ((ext == ".vtp" || ext == ".ply" || ext == ".stl") && parts != 1)
  {
    vtkNew<vtkAppendPolyData> append;
    for (unsigned int i = 0; i < parts; ++i)
    {
      if (cw::GetPartMesh(model, i))
      {
        append->AddInputData(cw::GetPartMesh(model, i));
      }
    }
    append->Update();
    cw::WritePartMesh(append->GetOutput(), path);
    return;
  }
  cw::WriteModel(model, path);
}
} // namespace

Command RegisterAlign(CLI::App& app)
{
  struct Args
  {
    std::string Source, Target, Out, Method = "ssd";
    int Bandwidth = 16;
    bool Json = false, NoMirror = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "align", "Place a model onto another: optimal SSD alignment (or the PCA baseline)");
  sub->add_option("SOURCE", a->Source, "Model to move (any format `info` reads)")->required();
  sub->add_option("TARGET", a->Target, "Model to place it onto")->required();
  sub->add_option("-o,--output", a->Out, "Write the moved source (.vtp, .ply, .stl, .glb, .obj)");
  sub->add_option("--method", a->Method, "ssd (SO(3) correlation, section 6.1) or pca")
    ->capture_default_str()
    ->check(CLI::IsMember({ "ssd", "pca" }));
  sub->add_option("--bandwidth", a->Bandwidth, "SO(3) bandwidth B ((2B)^3 rotations)")
    ->capture_default_str()
    ->check(CLI::Range(4, 32));
  sub->add_flag("--no-mirror", a->NoMirror, "Do not consider mirrored placements (ssd)");
  sub->add_flag("--json", a->Json, "Print JSON");

  return { sub,
    [a]()
    {
      if (!a->Out.empty() && !cw::IsWritableExtension(cw::LowerExtension(a->Out)) &&
        a->Out.back() != '/')
      {
        throw UsageError("-o: cannot write '" + a->Out + "' (use .vtp, .ply, .stl, .glb or .obj)");
      }
      cw::Diagnostics diag;
      auto source = LoadModel(a->Source, diag, a->Json);
      auto target = LoadModel(a->Target, diag, a->Json);
      const cw::SurfaceMesh s = Surface(source, a->Source);
      const cw::SurfaceMesh t = Surface(target, a->Target);
      cw::AlignmentParameters p;
      p.Bandwidth = a->Bandwidth;
      p.AllowMirror = !a->NoMirror;
      const auto start = std::chrono::steady_clock::now();
      cw::AlignmentResult r;
      try
      {
        r = a->Method == "pca" ? cw::AlignPca(s, t, p) : cw::AlignOptimal(s, t, p);
      }
      catch (const std::invalid_argument& e)
      {
        throw cw::InputError(a->Source + " / " + a->Target, "", e.what());
      }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!a->Out.empty())
      {
        WriteAligned(source, r.Matrix, a->Out);
      }
      nlohmann::ordered_json out;
      out["matrix"] = r.Matrix;
      out["rotation"] = r.Rotation;
      out["translation"] = r.Translation;
      out["scale"] = r.Scale;
      out["mirror"] = r.Mirror;
      out["distance"] = r.Distance;
      out["seconds"] = seconds;
      if (a->Json)
      {
        std::cout << out.dump() << "\n";
      }
      else
      {
        std::printf("%s alignment of %s onto %s (%.3f s)\n", a->Method == "pca" ? "PCA" : "SSD",
          a->Source.c_str(), a->Target.c_str(), seconds);
        for (int i = 0; i < 4; ++i)
        {
          std::printf("  [% .6g % .6g % .6g % .6g]\n", r.Matrix[4 * i], r.Matrix[4 * i + 1],
            r.Matrix[4 * i + 2], r.Matrix[4 * i + 3]);
        }
        std::printf("scale %.6g, mirror %s, SSD distance %.6g\n", r.Scale, r.Mirror ? "yes" : "no",
          r.Distance);
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
