#include "cwFilterRegistry.h"

#include "cwCuttingVolume.h"
#include "cwCuttingVolumeData.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwPartCuttingVolume.h"
#include "cwPartNames.h"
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

#include <algorithm>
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
        "volume mapping or wedge, tubes: the angle where the v range starts, in turns"),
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
      // Exact, else (corefinement refuses self-intersecting parts, common in atlases and CAD
      // exports) the interactive cut, capped as well (cwCappedCut.h, as `cutaway cut` does).
      vtkNew<vtkCwCutFilter> cut;
      cut->SetMethodToExactElseInteractive();
      cut->SetCuttingVolumeData(CuttingVolumeToPolyData(cv));
      try
      {
        return Execute(cut, mesh);
      }
      catch (const std::runtime_error&)
      {
        if (cut->GetCancelled())
        {
          CancelFlag::Throw("cut"); // mid-cut cancel: cw::Cancelled (the CLI's exit 130)
        }
        throw;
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

void WriteCutStep(
  PipelineStep& step, const ParameterRange& range, double phase, bool open, bool mapping)
{
  ParameterRange r = range;
  if (!open)
  {
    // Closed: the empty u range at the middle of the range (opening grows from there).
    r.U0 = r.U1 = 0.5 * (r.U0 + r.U1);
  }
  auto set = [&step](const char* name, double x)
  { step.Parameters[name] = PipelineValue::FromNumber(std::clamp(x, 0.0, 1.0)); };
  set("u0", r.U0);
  set("u1", r.U1);
  set("v0", r.V0);
  set("v1", r.V1);
  set("w0", r.W0);
  set("w1", r.W1);
  if (mapping)
  {
    step.Parameters["volume"] = PipelineValue::FromString("mapping");
    set("phase", phase);
  }
}

CuttingVolume CutStepVolume(
  const ParameterValues& v, const RigPart& mapping, bool* closed, vtkPolyData* mesh)
{
  // The step's parameters as a request for the one cutting-volume path
  // (filters/cutting/cwPartCuttingVolume.h), which `cutaway cut` and Expose use too.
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
  PartVolumeRequest request;
  request.Range.U0 = num("u0");
  request.Range.U1 = num("u1");
  request.Range.V0 = num("v0");
  request.Range.V1 = num("v1");
  request.Range.W0 = num("w0");
  request.Range.W1 = num("w1");
  request.Phase = num("phase");
  const auto found = v.find("volume");
  const std::string kind = found != v.end() ? found->second.String : "auto";
  if (!ParseCuttingVolumeKind(kind, request.Kind))
  {
    throw std::runtime_error("unknown cutting volume '" + kind + "'");
  }
  request.BevelDegrees = std::max(0.0, num("bevel"));
  const auto view = v.find("bevel_view");
  const Vec3 d = view != v.end() ? view->second.Vector : Vec3{ { 0.0, 0.0, 1.0 } };
  request.ViewDirection = Eigen::Vector3d(d[0], d[1], d[2]);
  bool empty = false;
  const CuttingVolume cv = PartCuttingVolume(mapping, request, mesh, &empty);
  if (closed)
  {
    *closed = empty;
  }
  return cv; // empty: invalid, a closed cut removes nothing
}

} // namespace cw
