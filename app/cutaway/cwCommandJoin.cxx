// `cutaway join A B -o OUT [--smooth DISTANCE] [--weight W] [--iterations N] [--json]`: stitches
// B to A along the closest pair of open boundary contours (Funkhouser et al. 2004, section
// 6.2; cut a hole with `cutaway scissor` first): fillet triangles between the contours, B
// reversed if it faces the other way, optional blending of the vertices within DISTANCE of
// the seam. All parts of each model count as one surface. OUT (.vtp, .ply, .stl, .obj) gets
// the joined surface with cell array JoinOrigin (0 A, 1 B, 2 fillet). JSON: {"triangles",
// "fillet_triangles","flipped_b","smoothed_vertices","seconds"}.
#include "cwCli.h"

#include "cwJoinParts.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "vtkCwJoinParts.h"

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
cw::IndexedMesh Surface(vtkPartitionedDataSetCollection* model, const std::string& path)
{
  vtkNew<vtkAppendPolyData> append;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    if (cw::GetPartMesh(model, i))
    {
      append->AddInputData(cw::GetPartMesh(model, i));
    }
  }
  append->Update();
  cw::IndexedMesh m = vtkCwJoinParts::ToTriangleMesh(append->GetOutput());
  if (m.Triangles.empty())
  {
    throw cw::InputError(path, "", "the model has no polygons to join");
  }
  return m;
}
} // namespace

Command RegisterJoin(CLI::App& app)
{
  struct Args
  {
    std::string A, B, Out;
    double Smooth = 0.0, Weight = 0.5;
    int Iterations = 10;
    bool Json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub =
    app.add_subcommand("join", "Stitch two parts along open boundary contours (watertight)");
  sub->add_option("A", a->A, "First part (any format `info` reads)")->required();
  sub->add_option("B", a->B, "Second part")->required();
  sub->add_option("-o,--output", a->Out, "Joined surface (.vtp, .ply, .stl, .obj)")->required();
  sub->add_option("--smooth", a->Smooth, "Blend vertices within this distance of the seam")
    ->capture_default_str()
    ->check(CLI::NonNegativeNumber);
  sub->add_option("--weight", a->Weight, "Weight of the neighbours' average per blend step")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--iterations", a->Iterations, "Blend iterations")
    ->capture_default_str()
    ->check(CLI::Range(0, 10000));
  sub->add_flag("--json", a->Json, "Print JSON");

  return { sub,
    [a]()
    {
      const std::string ext = cw::LowerExtension(a->Out);
      if (ext != ".vtp" && ext != ".ply" && ext != ".stl" && ext != ".obj")
      {
        throw UsageError(
          "-o: write the joined surface as .vtp, .ply, .stl or .obj, not '" + a->Out + "'");
      }
      cw::Diagnostics diag;
      auto ma = LoadModel(a->A, diag, a->Json);
      auto mb = LoadModel(a->B, diag, a->Json);
      const cw::IndexedMesh sa = Surface(ma, a->A);
      const cw::IndexedMesh sb = Surface(mb, a->B);
      cw::JoinParameters p;
      p.SmoothingDistance = a->Smooth;
      p.SmoothingWeight = a->Weight;
      p.SmoothingIterations = a->Iterations;
      const auto start = std::chrono::steady_clock::now();
      cw::JoinResult r;
      try
      {
        r = cw::JoinParts(sa, sb, p);
      }
      catch (const std::invalid_argument& e)
      {
        throw cw::InputError(a->A + " / " + a->B, "", e.what());
      }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      cw::WritePartMesh(vtkCwJoinParts::ToPolyData(r), a->Out);
      if (a->Json)
      {
        nlohmann::ordered_json out;
        out["triangles"] = r.Mesh.Triangles.size();
        out["fillet_triangles"] = r.FilletTriangles;
        out["flipped_b"] = r.FlippedB;
        out["smoothed_vertices"] = r.SmoothedVertices;
        out["seconds"] = seconds;
        std::cout << out.dump() << "\n";
      }
      else
      {
        std::printf("joined %s and %s: %zu triangles (%d fillet)%s, %.3f s -> %s\n", a->A.c_str(),
          a->B.c_str(), r.Mesh.Triangles.size(), r.FilletTriangles,
          r.FlippedB ? ", B reversed to match A" : "", seconds, a->Out.c_str());
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
