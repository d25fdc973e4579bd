// `cutaway align SOURCE (TARGET | --box CX,CY,CZ,SX,SY,SZ[,AXES...] ...) [--json] [-o ALIGNED]
//  [--method ssd|pca] [--bandwidth B] [--no-mirror] [--rigid] [--alternatives K]`: places
// SOURCE onto TARGET (or into
// inserted boxes: centre, edge lengths, optionally 9 numbers of axes as rows; Fig. 2e) (Funkhouser
// et al. 2004, section 6.1): the similarity minimizing the sum of squared distances between the
// surfaces, rotation and mirror found globally by SO(3) correlation (ssd, the default), or by
// principal axes with heaviest-side flips (pca, the section 8.3 baseline). All parts of a model
// count as one surface. JSON: {"matrix":[16, row-major],"rotation":[9],"translation":[3],"scale":s,
// "mirror":bool,"distance":d,"seconds":t} with matrix = [scale * rotation | translation],
// rotation orthonormal (determinant -1 when mirror), distance the SSD distance at the result.
// -o writes the moved source: .vtp/.ply/.stl as one merged surface, .glb/.obj or a folder
// with its parts. --alternatives K (ssd): the K best distinct placements (cw::AlignAlternatives;
// a symmetric target has several equally good ones), best first, as "alternatives" (each with
// the fields above but seconds); the top-level fields and -o are the first. --rigid: the
// rotation of the best rigid fit, not of the affine fit (AlignmentParameters::Anisotropic).
#include "cwCli.h"

#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwOptimalAlignment.h"
#include "cwProgressLine.h"
#include "cwShapeSearchModel.h"
#include "vtkCwOptimalAligner.h"

#include <vtkAppendPolyData.h>
#include <vtkPolyData.h>

#include <nlohmann/json.hpp>

#include <algorithm>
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

// "cx,cy,cz,sx,sy,sz[,a00..a22]" -> the box's surface.
cw::SurfaceMesh ParseBox(const std::string& text)
{
  std::vector<double> v;
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t end = std::min(text.find(',', start), text.size());
    try
    {
      std::size_t used = 0;
      const std::string item = text.substr(start, end - start);
      v.push_back(std::stod(item, &used));
      if (used != item.size())
      {
        throw std::invalid_argument(item);
      }
    }
    catch (const std::exception&)
    {
      throw UsageError("--box '" + text + "': expected comma-separated numbers");
    }
    start = end + 1;
  }
  if ((v.size() != 6 && v.size() != 15) || !(v[3] > 0 && v[4] > 0 && v[5] > 0))
  {
    throw UsageError("--box '" + text +
      "': expected CX,CY,CZ,SX,SY,SZ (positive sizes), optionally followed by 9 axis numbers");
  }
  std::array<double, 9> axes{ { 1, 0, 0, 0, 1, 0, 0, 0, 1 } };
  if (v.size() == 15)
  {
    std::copy(v.begin() + 6, v.end(), axes.begin());
  }
  return cw::BoxSurface({ { v[0], v[1], v[2] } }, { { v[3], v[4], v[5] } }, axes);
}

cw::SurfaceMesh AppendSurface(cw::SurfaceMesh a, const cw::SurfaceMesh& b)
{
  const auto offset = static_cast<std::uint32_t>(a.Points.size());
  a.Points.insert(a.Points.end(), b.Points.begin(), b.Points.end());
  for (auto t : b.Triangles)
  {
    a.Triangles.push_back({ { t[0] + offset, t[1] + offset, t[2] + offset } });
  }
  return a;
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
    std::vector<std::string> Boxes;
    int Bandwidth = 16, Alternatives = 0;
    bool Json = false, NoMirror = false, Rigid = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "align", "Place a model onto another: optimal SSD alignment (or the PCA baseline)");
  sub->add_option("SOURCE", a->Source, "Model to move (any format `info` reads)")->required();
  sub->add_option("TARGET", a->Target, "Model to place it onto (or --box)");
  sub->add_option("--box", a->Boxes,
    "Target box CX,CY,CZ,SX,SY,SZ[,9 axis numbers, rows] instead of TARGET (repeatable)");
  sub->add_option("-o,--output", a->Out, "Write the moved source (.vtp, .ply, .stl, .glb, .obj)");
  sub->add_option("--method", a->Method, "ssd (SO(3) correlation, section 6.1) or pca")
    ->capture_default_str()
    ->check(CLI::IsMember({ "ssd", "pca" }));
  sub->add_option("--bandwidth", a->Bandwidth, "SO(3) bandwidth B ((2B)^3 rotations)")
    ->capture_default_str()
    ->check(CLI::Range(4, 32));
  sub->add_flag("--no-mirror", a->NoMirror, "Do not consider mirrored placements (ssd)");
  sub->add_flag("--rigid", a->Rigid, "Rotation of the rigid fit, not of the affine fit (ssd)");
  sub
    ->add_option("--alternatives", a->Alternatives,
      "The K best distinct placements, best first (ssd; symmetric targets have several)")
    ->check(CLI::Range(1, 16));
  sub->add_flag("--json", a->Json, "Print JSON");

  return { sub,
    [a]()
    {
      if (!a->Out.empty() && !cw::IsWritableExtension(cw::LowerExtension(a->Out)) &&
        a->Out.back() != '/')
      {
        throw UsageError("-o: cannot write '" + a->Out + "' (use .vtp, .ply, .stl, .glb or .obj)");
      }
      if (a->Target.empty() == a->Boxes.empty())
      {
        throw UsageError("align needs exactly one of TARGET or --box");
      }
      cw::Diagnostics diag;
      auto source = LoadModel(a->Source, diag, a->Json);
      const cw::SurfaceMesh s = Surface(source, a->Source);
      cw::SurfaceMesh t;
      if (a->Boxes.empty())
      {
        t = Surface(LoadModel(a->Target, diag, a->Json), a->Target);
      }
      for (const std::string& text : a->Boxes)
      {
        t = AppendSurface(t, ParseBox(text));
      }
      if (a->Alternatives > 0 && a->Method == "pca")
      {
        throw UsageError("--alternatives needs --method ssd (PCA has one answer)");
      }
      cw::AlignmentParameters p;
      p.Bandwidth = a->Bandwidth;
      p.AllowMirror = !a->NoMirror;
      p.Anisotropic = !a->Rigid;
      const auto start = std::chrono::steady_clock::now();
      cw::AlignmentResult r;
      std::vector<cw::AlignmentResult> alternatives;
      ProgressLine progress("align"); // on a terminal only (cwProgressLine.h)
      p.Progress = [&progress](const std::string& step, double fraction)
      { progress.Report(step, fraction); };
      try
      {
        if (a->Alternatives > 0)
        {
          alternatives = cw::AlignAlternatives(s, t, a->Alternatives, p);
          r = alternatives.front();
        }
        else
        {
          r = a->Method == "pca" ? cw::AlignPca(s, t, p) : cw::AlignOptimal(s, t, p);
        }
      }
      catch (const std::invalid_argument& e)
      {
        throw cw::InputError(
          a->Source + " / " + (a->Target.empty() ? "--box" : a->Target), "", e.what());
      }
      progress.Finish(); // before any output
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
      if (a->Alternatives > 0)
      {
        out["alternatives"] = nlohmann::ordered_json::array();
        for (const cw::AlignmentResult& x : alternatives)
        {
          out["alternatives"].push_back(
            { { "matrix", x.Matrix }, { "rotation", x.Rotation }, { "translation", x.Translation },
              { "scale", x.Scale }, { "mirror", x.Mirror }, { "distance", x.Distance } });
        }
      }
      if (a->Json)
      {
        std::cout << out.dump() << "\n";
      }
      else
      {
        std::printf("%s alignment of %s onto %s (%.3f s)\n", a->Method == "pca" ? "PCA" : "SSD",
          a->Source.c_str(), a->Target.empty() ? "the boxes" : a->Target.c_str(), seconds);
        for (int i = 0; i < 4; ++i)
        {
          std::printf("  [% .6g % .6g % .6g % .6g]\n", r.Matrix[4 * i], r.Matrix[4 * i + 1],
            r.Matrix[4 * i + 2], r.Matrix[4 * i + 3]);
        }
        std::printf("scale %.6g, mirror %s, SSD distance %.6g\n", r.Scale, r.Mirror ? "yes" : "no",
          r.Distance);
        for (std::size_t k = 1; k < alternatives.size(); ++k)
        {
          const cw::AlignmentResult& x = alternatives[k];
          std::printf("alternative %zu: SSD distance %.6g, mirror %s, matrix", k + 1, x.Distance,
            x.Mirror ? "yes" : "no");
          for (const double v : x.Matrix)
          {
            std::printf(" %.6g", v);
          }
          std::printf("\n");
        }
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
