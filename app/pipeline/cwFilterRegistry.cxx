#include "cwFilterRegistry.h"

#include "cwBevel.h"
#include "cwCuttingVolume.h"
#include "cwCuttingVolumeData.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwPartMapping.h"
#include "cwPartNames.h"
#include "cwRigWindow.h"
#include "cwVtkErrorCapture.h"
#include "vtkCwCutFilter.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkDecimatePro.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>
#include <vtkSmoothPolyDataFilter.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace cw
{
namespace
{

using Kind = ParameterDescription::Kind;

ParameterDescription Bool(const std::string& name, bool def, const std::string& help)
{
  ParameterDescription p;
  p.Name = name;
  p.Type = Kind::Bool;
  p.Default = PipelineValue::FromBool(def);
  p.Help = help;
  return p;
}

ParameterDescription Number(
  const std::string& name, Kind kind, double def, double lo, double hi, const std::string& help)
{
  ParameterDescription p;
  p.Name = name;
  p.Type = kind;
  p.Default = PipelineValue::FromNumber(def);
  p.Min = lo;
  p.Max = hi;
  p.Help = help;
  return p;
}

ParameterDescription Vector(
  const std::string& name, const std::array<double, 3>& def, const std::string& help)
{
  ParameterDescription p;
  p.Name = name;
  p.Type = Kind::Vector;
  p.Default = PipelineValue::FromVector(def);
  p.Help = help;
  return p;
}

ParameterDescription Choice(
  const std::string& name, const std::vector<std::string>& choices, const std::string& help)
{
  ParameterDescription p;
  p.Name = name;
  p.Type = Kind::Choice;
  p.Default = PipelineValue::FromString(choices.front());
  p.Choices = choices;
  p.Help = help;
  return p;
}

double Num(const ParameterValues& v, const char* name)
{
  return v.at(name).Number;
}

bool Flag(const ParameterValues& v, const char* name)
{
  return v.at(name).Bool;
}

/// Runs algo on mesh; the output keeps the input's field data (the part's "Color").
vtkSmartPointer<vtkPolyData> Execute(vtkPolyDataAlgorithm* algo, vtkPolyData* mesh)
{
  vtkNew<VtkErrorCapture> errors;
  errors->Watch(algo);
  algo->SetInputData(mesh);
  algo->Update();
  if (errors->Errors > 0)
  {
    throw std::runtime_error(std::string(algo->GetClassName()) + ": " + errors->First);
  }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(algo->GetOutput());
  if (mesh->GetFieldData()->GetArray("Color") && !out->GetFieldData()->GetArray("Color"))
  {
    out->GetFieldData()->AddArray(mesh->GetFieldData()->GetArray("Color"));
  }
  return out;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const TriangleMesh& mesh)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : mesh.Points)
  {
    points->InsertNextPoint(p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

std::vector<FilterDescription> MakeRegistry()
{
  std::vector<FilterDescription> r;
  {
    FilterDescription f;
    f.Type = "clean";
    f.Label = "Clean";
    f.VtkClass = "vtkCleanPolyData";
    f.Help = "Merges coincident points and removes degenerate cells.";
    f.Parameters = { Number("tolerance", Kind::Double, 0.0, 0.0, 0.1,
                       "Merge distance as a fraction of the part's bounding-box diagonal; "
                       "0 merges exact duplicates only"),
      Bool("point_merging", true, "Merge coincident points") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkCleanPolyData> c;
      c->SetTolerance(Num(v, "tolerance"));
      c->SetPointMerging(Flag(v, "point_merging"));
      return Execute(c, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "decimate";
    f.Label = "Decimate (quadric)";
    f.VtkClass = "vtkQuadricDecimation";
    f.Help = "Garland-Heckbert quadric edge collapse to a fraction of the triangles.";
    f.Parameters = { Number("target_reduction", Kind::Double, 0.5, 0.0, 0.99,
                       "Fraction of the triangles to remove, [0, 0.99]"),
      Bool("volume_preservation", false, "Keep the enclosed volume while collapsing") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkTriangleFilter> tri;
      tri->SetInputData(mesh);
      tri->Update();
      vtkNew<vtkQuadricDecimation> d;
      d->SetTargetReduction(Num(v, "target_reduction"));
      d->SetVolumePreservation(Flag(v, "volume_preservation"));
      return Execute(d, tri->GetOutput());
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "decimate_pro";
    f.Label = "Decimate (topology preserving)";
    f.VtkClass = "vtkDecimatePro";
    f.Help = "Vertex removal decimation (Schroeder 1992), optionally keeping the topology.";
    f.Parameters = { Number("target_reduction", Kind::Double, 0.5, 0.0, 0.99,
                       "Fraction of the triangles to remove, [0, 0.99]"),
      Bool("preserve_topology", true, "Never split the mesh or close holes"),
      Number("feature_angle", Kind::Double, 15.0, 0.0, 180.0,
        "Edges sharper than this (degrees) are features") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkTriangleFilter> tri;
      tri->SetInputData(mesh);
      tri->Update();
      vtkNew<vtkDecimatePro> d;
      d->SetTargetReduction(Num(v, "target_reduction"));
      d->SetPreserveTopology(Flag(v, "preserve_topology"));
      d->SetFeatureAngle(Num(v, "feature_angle"));
      return Execute(d, tri->GetOutput());
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "smooth";
    f.Label = "Smooth (windowed sinc)";
    f.VtkClass = "vtkWindowedSincPolyDataFilter";
    f.Help = "Taubin's windowed-sinc smoothing: removes noise with little shrinkage.";
    f.Parameters = { Number("iterations", Kind::Int, 20, 1, 200, "Filter order, [1, 200]"),
      Number("pass_band", Kind::Double, 0.1, 0.001, 2.0, "Pass band, (0, 2]; smaller smooths more"),
      Bool("boundary_smoothing", true, "Also move boundary vertices"),
      Bool("feature_edge_smoothing", false, "Also move vertices on feature edges"),
      Number("feature_angle", Kind::Double, 45.0, 0.0, 180.0,
        "Edges sharper than this (degrees) are features"),
      Bool("normalize_coordinates", true, "Work in unit-box coordinates (numerically stabler)") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkWindowedSincPolyDataFilter> s;
      s->SetNumberOfIterations(static_cast<int>(Num(v, "iterations")));
      s->SetPassBand(Num(v, "pass_band"));
      s->SetBoundarySmoothing(Flag(v, "boundary_smoothing"));
      s->SetFeatureEdgeSmoothing(Flag(v, "feature_edge_smoothing"));
      s->SetFeatureAngle(Num(v, "feature_angle"));
      s->SetNormalizeCoordinates(Flag(v, "normalize_coordinates"));
      return Execute(s, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "smooth_laplacian";
    f.Label = "Smooth (Laplacian)";
    f.VtkClass = "vtkSmoothPolyDataFilter";
    f.Help = "Laplacian smoothing: moves each vertex towards the mean of its neighbours.";
    f.Parameters = { Number("iterations", Kind::Int, 20, 0, 1000, "Iterations, [0, 1000]"),
      Number("relaxation_factor", Kind::Double, 0.1, 0.0, 1.0,
        "Fraction of the way to the neighbours' mean per iteration, [0, 1]"),
      Bool("boundary_smoothing", true, "Also move boundary vertices"),
      Bool("feature_edge_smoothing", false, "Also move vertices on feature edges"),
      Number("feature_angle", Kind::Double, 45.0, 0.0, 180.0,
        "Edges sharper than this (degrees) are features") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkSmoothPolyDataFilter> s;
      s->SetNumberOfIterations(static_cast<int>(Num(v, "iterations")));
      s->SetRelaxationFactor(Num(v, "relaxation_factor"));
      s->SetBoundarySmoothing(Flag(v, "boundary_smoothing"));
      s->SetFeatureEdgeSmoothing(Flag(v, "feature_edge_smoothing"));
      s->SetFeatureAngle(Num(v, "feature_angle"));
      return Execute(s, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "normals";
    f.Label = "Normals";
    f.VtkClass = "vtkPolyDataNormals";
    f.Help = "Point normals, split at sharp edges; consistent orientation.";
    f.Parameters = { Number("feature_angle", Kind::Double, 30.0, 0.0, 180.0,
                       "Edges sharper than this (degrees) are split"),
      Bool("splitting", true, "Split sharp edges (crisp creases)"),
      Bool("consistency", true, "Reorder polygons to a consistent orientation"),
      Bool("auto_orient", false, "Orient normals outwards (closed surfaces only)") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkPolyDataNormals> n;
      n->SetFeatureAngle(Num(v, "feature_angle"));
      n->SetSplitting(Flag(v, "splitting"));
      n->SetConsistency(Flag(v, "consistency"));
      n->SetAutoOrientNormals(Flag(v, "auto_orient"));
      return Execute(n, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "clip";
    f.Label = "Clip by plane";
    f.VtkClass = "vtkClipPolyData";
    f.Help = "Keeps the side of a plane the normal points to (the other with inside_out).";
    f.Parameters = { Vector("origin", { { 0, 0, 0 } }, "A point of the plane, model coordinates"),
      Vector("normal", { { 1, 0, 0 } }, "Plane normal (not zero); the kept side"),
      Bool("inside_out", false, "Keep the other side") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart*)
    {
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(v.at("origin").Vector.data());
      plane->SetNormal(v.at("normal").Vector.data());
      vtkNew<vtkClipPolyData> c;
      c->SetClipFunction(plane);
      c->SetInsideOut(Flag(v, "inside_out"));
      return Execute(c, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "triangulate";
    f.Label = "Triangulate";
    f.VtkClass = "vtkTriangleFilter";
    f.Help = "Polygons and strips to triangles.";
    f.Run = [](vtkPolyData* mesh, const ParameterValues&, const RigPart*)
    {
      vtkNew<vtkTriangleFilter> t;
      return Execute(t, mesh);
    };
    r.push_back(f);
  }
  {
    FilterDescription f;
    f.Type = "cut";
    f.Label = "Cut (exact, capped)";
    f.VtkClass = "vtkCwCutFilter";
    f.Help = "Li et al. 2007, 5.1: removes the part's cutting volume over a normalized "
             "parameter range of its mapping and caps the cut (cells cut_surface = 1); an "
             "empty range (u0 = u1, ...) is a closed cut. A self-intersecting part, which "
             "corefinement refuses, is cut on the interactive path (same caps).";
    f.NeedsRig = true;
    f.Parameters = { Choice("volume", { "auto", "box", "transverse", "wedge", "mapping", "window" },
                       "auto: the window for shells with a window mapping, box for box frames, "
                       "transverse for tubes; mapping: the inset solver's volumes (boxes, "
                       "wedges about a tube's axis turned by phase); window: the shell's window "
                       "(freeform: eroded by u0 + 1 - u1; four-sided: the (u, v) rectangle)"),
      Number("u0", Kind::Double, 0.0, 0.0, 1.0, "Range start along the first parameter"),
      Number("u1", Kind::Double, 0.0, 0.0, 1.0,
        "Range end along the first parameter; the default 0 is a closed cut, open it from here"),
      Number("v0", Kind::Double, 0.0, 0.0, 1.0, "Range start, second parameter"),
      Number("v1", Kind::Double, 1.0, 0.0, 1.0, "Range end, second parameter"),
      Number("w0", Kind::Double, 0.0, 0.0, 1.0, "Range start, third parameter"),
      Number("w1", Kind::Double, 1.0, 0.0, 1.0, "Range end, third parameter"),
      Number("phase", Kind::Double, 0.0, 0.0, 1.0,
        "volume mapping, tubes: the angle where the v range starts, in turns"),
      Number("bevel", Kind::Double, 0.0, 0.0, 60.0,
        "Li 2007 5.1 bevelled cuts: faces seen nearly edge-on turn toward the viewer by this "
        "angle, in degrees (0: none)"),
      Vector("bevel_view", { { 0.0, 0.0, 1.0 } },
        "the direction from the model toward the camera that the bevel faces (model axes)") };
    f.Run = [](vtkPolyData* mesh, const ParameterValues& v, const RigPart* mapping)
    {
      if (!mapping)
      {
        throw std::runtime_error("the rig has no mapping for this part");
      }
      bool closed = false;
      const CuttingVolume cv = CutStepVolume(v, *mapping, &closed, mesh);
      if (closed)
      {
        return vtkSmartPointer<vtkPolyData>(mesh); // a closed cut removes nothing
      }
      vtkNew<vtkCwCutFilter> cut;
      cut->SetCuttingVolumeData(ToPolyData(cv.Mesh));
      try
      {
        return Execute(cut, mesh);
      }
      catch (const std::runtime_error& exact)
      {
        if (cut->GetCancelled())
        {
          CancelFlag::Throw("cut"); // mid-cut cancel: cw::Cancelled (the CLI's exit 130)
        }
        // Corefinement refuses self-intersecting parts (common in atlases and CAD exports);
        // the interactive path clips triangles against the volume's convex cells and caps by
        // winding numbers, which needs no manifold input: the same picture up to tessellation.
        if (std::string(exact.what()).find("self-intersect") == std::string::npos)
        {
          throw;
        }
        vtkNew<vtkCwCutFilter> interactive;
        interactive->SetMethodToInteractive();
        interactive->SetCuttingVolumeData(CuttingVolumeToPolyData(cv));
        return Execute(interactive, mesh);
      }
    };
    r.push_back(f);
  }
  return r;
}

std::string KindName(Kind k)
{
  switch (k)
  {
    case Kind::Bool:
      return "true or false";
    case Kind::Int:
      return "an integer";
    case Kind::Double:
      return "a number";
    case Kind::Vector:
      return "an array of 3 numbers";
    case Kind::Choice:
    default:
      return "a string";
  }
}

std::string FormatNumber(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

} // namespace

const ParameterDescription* FilterDescription::FindParameter(const std::string& name) const
{
  for (const auto& p : this->Parameters)
  {
    if (p.Name == name)
    {
      return &p;
    }
  }
  return nullptr;
}

const std::vector<FilterDescription>& FilterRegistry()
{
  static const std::vector<FilterDescription> registry = MakeRegistry();
  return registry;
}

const FilterDescription* FindFilter(const std::string& type)
{
  for (const auto& f : FilterRegistry())
  {
    if (f.Type == type)
    {
      return &f;
    }
  }
  return nullptr;
}

ParameterValues ResolveParameters(const FilterDescription& filter, const PipelineStep& step,
  const std::string& field, const std::string& source)
{
  ParameterValues out;
  for (const auto& kv : step.Parameters)
  {
    const std::string where = "pipeline: " + field + ".parameters." + kv.first + ": ";
    const ParameterDescription* d = filter.FindParameter(kv.first);
    if (!d)
    {
      std::string known;
      for (const auto& p : filter.Parameters)
      {
        known += (known.empty() ? "" : ", ") + p.Name;
      }
      throw InputError(source, "",
        where + "unknown parameter of " + filter.Type +
          (known.empty() ? " (it has none)" : " (it has " + known + ")"));
    }
    const PipelineValue& v = kv.second;
    using VK = PipelineValue::Kind;
    const bool typeOk = (d->Type == Kind::Bool && v.Type == VK::Bool) ||
      ((d->Type == Kind::Int || d->Type == Kind::Double) && v.Type == VK::Number) ||
      (d->Type == Kind::Vector && v.Type == VK::Vector) ||
      (d->Type == Kind::Choice && v.Type == VK::String);
    if (!typeOk)
    {
      throw InputError(source, "", where + "must be " + KindName(d->Type));
    }
    if (d->Type == Kind::Int && v.Number != std::floor(v.Number))
    {
      throw InputError(source, "", where + "must be an integer, not " + FormatNumber(v.Number));
    }
    if ((d->Type == Kind::Int || d->Type == Kind::Double) &&
      !(v.Number >= d->Min && v.Number <= d->Max))
    {
      throw InputError(source, "",
        where + FormatNumber(v.Number) + " is out of range [" + FormatNumber(d->Min) + ", " +
          FormatNumber(d->Max) + "]");
    }
    if (d->Type == Kind::Choice)
    {
      bool ok = false;
      std::string choices;
      for (const auto& c : d->Choices)
      {
        ok = ok || c == v.String;
        choices += (choices.empty() ? "" : ", ") + c;
      }
      if (!ok)
      {
        throw InputError(source, "", where + "\"" + v.String + "\" is not one of " + choices);
      }
    }
    if (d->Name == "normal" && v.Vector[0] == 0 && v.Vector[1] == 0 && v.Vector[2] == 0)
    {
      throw InputError(source, "", where + "must not be the zero vector");
    }
    out[kv.first] = v;
  }
  for (const auto& p : filter.Parameters)
  {
    if (!out.count(p.Name))
    {
      out[p.Name] = p.Default;
    }
  }
  return out;
}

void ValidatePipeline(
  const Pipeline& pipeline, const std::string& source, vtkPartitionedDataSetCollection* model)
{
  for (size_t i = 0; i < pipeline.Steps.size(); ++i)
  {
    const PipelineStep& step = pipeline.Steps[i];
    const std::string field = "steps[" + std::to_string(i) + "]";
    const FilterDescription* f = FindFilter(step.Type);
    if (!f)
    {
      std::string known;
      for (const auto& d : FilterRegistry())
      {
        known += (known.empty() ? "" : ", ") + d.Type;
      }
      throw InputError(source, "",
        "pipeline: " + field + ".type: unknown filter \"" + step.Type + "\" (known: " + known +
          ")");
    }
    ResolveParameters(*f, step, field, source);
    if (f->NeedsRig && step.Enabled && pipeline.Rig.empty())
    {
      throw InputError(source, "",
        "pipeline: " + field + ": the " + f->Type +
          " filter needs the part mappings: give \"rig\"");
    }
    if (model)
    {
      for (size_t k = 0; k < step.Parts.size(); ++k)
      {
        if (FindPart(model, step.Parts[k]) < 0)
        {
          throw InputError(source, "",
            "pipeline: " + field + ".parts[" + std::to_string(k) + "]: the model has no part \"" +
              step.Parts[k] + "\"");
        }
      }
    }
  }
  if (model)
  {
    for (size_t k = 0; k < pipeline.View.Targets.size(); ++k)
    {
      if (FindPart(model, pipeline.View.Targets[k]) < 0)
      {
        throw InputError(source, "",
          "pipeline: view.targets[" + std::to_string(k) + "]: the model has no part \"" +
            pipeline.View.Targets[k] + "\"");
      }
    }
    for (size_t k = 0; k < pipeline.View.Hidden.size(); ++k)
    {
      if (FindPart(model, pipeline.View.Hidden[k]) < 0)
      {
        throw InputError(source, "",
          "pipeline: view.hidden[" + std::to_string(k) + "]: the model has no part \"" +
            pipeline.View.Hidden[k] + "\"");
      }
    }
  }
}

namespace
{

/// groups: GetAllPartGroups(model), walked once per model.
RawPart PartOf(vtkPartitionedDataSetCollection* model, unsigned int i, vtkPolyData* mesh,
  const std::vector<std::vector<std::string>>& groups)
{
  RawPart p;
  p.Name = GetPartName(model, i);
  p.Groups = i < groups.size() ? groups[i] : std::vector<std::string>();
  p.Mesh = mesh;
  p.DisplayName = GetStoredDisplayName(model, i);
  double rgb[3];
  if (GetPartColor(model, i, rgb))
  {
    p.HasColor = true;
    p.Color = { { rgb[0], rgb[1], rgb[2] } };
  }
  return p;
}

} // namespace

vtkSmartPointer<vtkPartitionedDataSetCollection> RunPipeline(vtkPartitionedDataSetCollection* model,
  const Pipeline& pipeline, const Rig* rig, const std::string& source, const StepRunner& runner)
{
  ValidatePipeline(pipeline, source, model);
  const unsigned int n = GetNumberOfParts(model);
  std::vector<vtkSmartPointer<vtkPolyData>> meshes(n);
  for (unsigned int i = 0; i < n; ++i)
  {
    meshes[i] = GetPartMesh(model, i);
  }
  for (size_t s = 0; s < pipeline.Steps.size(); ++s)
  {
    const PipelineStep& step = pipeline.Steps[s];
    if (!step.Enabled)
    {
      continue;
    }
    const FilterDescription* f = FindFilter(step.Type);
    const std::string field = "steps[" + std::to_string(s) + "]";
    const ParameterValues values = ResolveParameters(*f, step, field, source);
    const std::set<std::string> only(step.Parts.begin(), step.Parts.end());
    for (unsigned int i = 0; i < n; ++i)
    {
      const std::string name = GetPartName(model, i);
      if ((!only.empty() && !only.count(name)) || !meshes[i])
      {
        continue;
      }
      const RigPart* mapping = nullptr;
      if (rig)
      {
        for (const RigPart& p : rig->Parts)
        {
          if (p.Name == name)
          {
            mapping = &p;
          }
        }
      }
      if (f->NeedsRig && !mapping)
      {
        throw InputError(source, name,
          "pipeline: " + field + " (" + f->Type + "): the rig has no mapping for this part");
      }
      try
      {
        vtkSmartPointer<vtkPolyData> out;
        if (runner)
        {
          out = runner(*f, values, name, meshes[i], mapping);
        }
        meshes[i] = out ? out : f->Run(meshes[i], values, mapping);
      }
      catch (const std::exception& e)
      {
        throw InputError(source, name, "pipeline: " + field + " (" + f->Type + "): " + e.what());
      }
    }
  }
  std::vector<RawPart> parts;
  const std::vector<std::vector<std::string>> groups = GetAllPartGroups(model);
  for (unsigned int i = 0; i < n; ++i)
  {
    parts.push_back(PartOf(model, i, meshes[i], groups));
  }
  return BuildModel(parts);
}

vtkSmartPointer<vtkPartitionedDataSetCollection> ShownModel(
  vtkPartitionedDataSetCollection* model, const PipelineView& view)
{
  const std::set<std::string> skip(view.Hidden.begin(), view.Hidden.end());
  std::vector<RawPart> parts;
  const std::vector<std::vector<std::string>> groups = GetAllPartGroups(model);
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    const std::string name = GetPartName(model, i);
    if (skip.count(name))
    {
      continue;
    }
    vtkPolyData* mesh = GetPartMesh(model, i);
    RawPart p = PartOf(model, i, mesh, groups);
    const auto color = view.Colors.find(name);
    // A part keeps the colour it has in the whole model, so hiding one does not recolour the
    // others: palette colours follow the index in the model, not among the shown parts.
    const bool recolour = color != view.Colors.end() || !p.HasColor;
    if (recolour && mesh)
    {
      // BuildModel writes the colour into the mesh's field data: give it its own field data
      // (points and cells stay shared).
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->ShallowCopy(mesh);
      auto fd = vtkSmartPointer<vtkFieldData>::New();
      copy->SetFieldData(fd);
      p.Mesh = copy;
      p.HasColor = true;
      p.Color = color != view.Colors.end() ? color->second : PaletteColor(i);
    }
    parts.push_back(std::move(p));
  }
  return BuildModel(parts);
}

PipelineResult EvaluatePipeline(const Pipeline& pipeline, const std::string& file)
{
  ValidatePipeline(pipeline, file);
  PipelineResult r;
  auto model = ReadModel(ResolvePipelinePath(file, pipeline.Model), &r.Warnings);
  Rig rig;
  const bool hasRig = !pipeline.Rig.empty();
  if (hasRig)
  {
    rig = ReadRig(ResolvePipelinePath(file, pipeline.Rig));
  }
  r.Model = RunPipeline(model, pipeline, hasRig ? &rig : nullptr, file);
  r.Shown = ShownModel(r.Model, pipeline.View);
  return r;
}

CuttingVolume CutStepVolume(
  const ParameterValues& v, const RigPart& mapping, bool* closed, vtkPolyData* mesh)
{
  auto num = [&v](const char* name)
  {
    const auto it = v.find(name);
    if (it != v.end())
    {
      return it->second.Number;
    }
    const ParameterDescription* p = FindFilter("cut")->FindParameter(name);
    return p ? p->Default.Number : 0.0;
  };
  ParameterRange range;
  range.U0 = num("u0");
  range.U1 = num("u1");
  range.V0 = num("v0");
  range.V1 = num("v1");
  range.W0 = num("w0");
  range.W1 = num("w1");
  if (range.U0 > range.U1 || range.V0 > range.V1 || range.W0 > range.W1)
  {
    throw std::runtime_error("each lower bound (u0, v0, w0) must not exceed its upper one");
  }
  if (closed)
  {
    *closed = false;
  }
  if (range.U0 == range.U1 || range.V0 == range.V1 || range.W0 == range.W1)
  {
    if (closed)
    {
      *closed = true;
    }
    return {}; // a closed cut removes nothing
  }
  const auto found = v.find("volume");
  std::string volume = found != v.end() ? found->second.String : "auto";
  const bool tube = mapping.Type == PartType::LongTube || mapping.Type == PartType::ShortTube;
  if (volume == "auto" || (volume == "mapping" && mapping.HasWindow))
  {
    // "mapping" on a window: the solver's window (cwPartMapping.h), [0, u1] when freeform, the
    // rectangle of the window's (u, v) when four-sided.
    volume = tube ? "transverse" : (mapping.HasWindow ? "window" : "box");
  }
  CuttingVolume cv;
  if (volume == "window")
  {
    if (!mapping.HasWindow)
    {
      throw std::runtime_error(std::string("a window cut needs a window mapping; the part is a ") +
        PartTypeName(mapping.Type) + " without one (`cutaway rig --window` attaches one)");
    }
    if (!mesh)
    {
      throw std::runtime_error("a window cut needs the part's surface");
    }
    const auto window = CachedRigWindow(mapping, mesh);
    if (!window->IsValid())
    {
      throw std::runtime_error(window->Error());
    }
    cv = window->Volume(range);
    if (!cv.IsValid())
    {
      if (closed && RigWindowCut::Erosion(range) >= 1.0)
      {
        *closed = true;
        return {};
      }
      throw std::runtime_error(
        "the window's region misses the part's surface for this range (or it is closed)");
    }
  }
  else if (volume == "mapping")
  {
    // The inset solver's cutting volumes (cwPartMapping.h), so an automatic cutaway saved as
    // cut steps cuts exactly what the solver planned.
    const PartMapping m(mapping);
    if (!m.IsCuttable())
    {
      throw std::runtime_error(std::string("the part's mapping cannot be cut (a ") +
        PartTypeName(mapping.Type) + " without a frame or a degenerate axis)");
    }
    PartCut cut;
    cut.Open = true;
    cut.Range = range;
    cut.Phase = num("phase");
    cv = m.Volume(cut);
  }
  else if (volume == "box")
  {
    if (!mapping.HasFrame)
    {
      throw std::runtime_error(
        std::string("a box cut needs a box frame; the part is a ") + PartTypeName(mapping.Type));
    }
    cv = BoxCuttingVolume(mapping.Frame, range);
  }
  else
  {
    if (!tube)
    {
      throw std::runtime_error(std::string("a ") + volume +
        " cut needs a tube mapping; the part is a " + PartTypeName(mapping.Type));
    }
    const RigTubeAxis axis =
      mapping.Type == PartType::LongTube ? mapping.Tube : TubeAxisOfCylinder(mapping.Cylinder);
    cv = volume == "wedge" ? WedgeCuttingVolume(axis, range)
                           : TransverseTubeCuttingVolume(axis, range);
  }
  if (!cv.IsValid())
  {
    throw std::runtime_error("no cutting volume for this range and mapping");
  }
  const auto bevel = v.find("bevel");
  if (bevel != v.end() && bevel->second.Number > 0.0)
  {
    const auto view = v.find("bevel_view");
    const Vec3 d = view != v.end() ? view->second.Vector : Vec3{ { 0.0, 0.0, 1.0 } };
    BevelResult bevelled =
      BevelCuttingVolumeWithStatus(cv, Eigen::Vector3d(d[0], d[1], d[2]), bevel->second.Number);
    if (!bevelled.Complete)
    {
      throw std::runtime_error(
        "the bevelled cutting volume could not be built: " + bevelled.Problem);
    }
    cv = std::move(bevelled.Volume);
  }
  return cv;
}

} // namespace cw
