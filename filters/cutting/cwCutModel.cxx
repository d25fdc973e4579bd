#include "cwCutModel.h"
#include "cwResourceLimits.h"

#include "cwBevel.h"
#include "cwCuttingVolumeData.h"
#include "cwModel.h"
#include "cwRigWindow.h"
#include "vtkCwCutFilter.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <map>

namespace cw
{

namespace
{
/// Collects a filter's error messages (so they reach the CLI as one line, not VTK's log).
struct ErrorText : public vtkCommand
{
  static ErrorText* New() { return new ErrorText; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (data && this->Text.empty()) // the filter's own message, not the executive's echo
    {
      // VTK prefixes "ERROR: In FILE, line N\nCLASS (ADDRESS): ".
      std::string text = static_cast<const char*>(data);
      const size_t start = text.find("): ");
      text = start == std::string::npos ? text : text.substr(start + 3);
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      this->Text = text;
    }
  }
  std::string Text;
};
} // namespace

CuttingVolume PartCuttingVolume(const RigPart& part, const CutRequest& cut,
  const CutModelOptions& options, vtkPolyData* mesh, std::vector<std::string>* warnings)
{
  CuttingVolume volume;
  std::string what;
  if (cut.Volume)
  {
    if (!cut.Volume->IsValid())
    {
      throw CutModelError(part.Name,
        "the window cutting volume of part '" + part.Name +
          "' is empty (a closed window, or a window that misses the part)");
    }
    volume = *cut.Volume;
  }
  else
  {
    switch (part.Type)
    {
      case PartType::Box:
        volume = BoxCuttingVolume(part.Frame, cut.Range, options.Box);
        what = "box";
        break;
      case PartType::Shell:
        if (part.HasWindow)
        {
          if (!mesh)
          {
            throw CutModelError(
              part.Name, "part '" + part.Name + "': a window cut needs the part's surface");
          }
          const auto window = CachedRigWindow(part, mesh);
          if (!window->IsValid())
          {
            throw CutModelError(part.Name, window->Error());
          }
          volume = window->Volume(cut.Range);
          what = window->IsFourSided() ? "four-sided window" : "freeform window";
          break;
        }
        if (!part.HasFrame)
        {
          throw CutModelError(part.Name,
            "part '" + part.Name +
              "' is a shell with neither a window nor a frame in the rig: no cut for it "
              "(`cutaway rig --window` attaches a window)");
        }
        volume = BoxCuttingVolume(part.Frame, cut.Range, options.Box);
        what = "box (shell frame)";
        break;
      case PartType::LongTube:
      case PartType::ShortTube:
      {
        const RigTubeAxis axis =
          part.Type == PartType::LongTube ? part.Tube : TubeAxisOfCylinder(part.Cylinder);
        TubeCutParameters tube = options.Tube;
        if (part.Type == PartType::ShortTube)
        {
          tube.Radius = part.Cylinder.Radius;
        }
        volume = cut.HasVW ? WedgeCuttingVolume(axis, cut.Range, tube)
                           : TransverseTubeCuttingVolume(axis, cut.Range, tube);
        what = cut.HasVW ? "wedge" : "transverse tube";
        break;
      }
    }
  }
  if (!volume.IsValid())
  {
    throw CutModelError(part.Name,
      "no " + what + " cutting volume for part '" + part.Name +
        "' with that range (empty range, a full-turn ring, a closed window, a window that "
        "misses the part, or a degenerate mapping)");
  }
  if (options.BevelDegrees > 0.0)
  {
    BevelResult bevel =
      BevelCuttingVolumeWithStatus(volume, options.ViewDirection, options.BevelDegrees);
    if (!bevel.Complete && warnings)
    {
      warnings->push_back("part '" + part.Name + "': " + what + " bevel: " + bevel.Problem);
    }
    volume = std::move(bevel.Volume);
  }
  return volume;
}

CutModelResult CutModel(vtkPartitionedDataSetCollection* model, const Rig& rig,
  const std::vector<CutRequest>& cuts, const CutModelOptions& options)
{
  CutModelResult result;
  std::map<int, std::vector<const CutRequest*>> byPart;
  for (const CutRequest& cut : cuts)
  {
    const int index = FindPart(model, cut.Part);
    if (index < 0)
    {
      throw CutModelError(cut.Part, "the model has no part named '" + cut.Part + "'");
    }
    byPart[index].push_back(&cut);
  }
  std::map<std::string, const RigPart*> rigged;
  for (const RigPart& p : rig.Parts)
  {
    rigged[p.Name] = &p;
  }

  result.Model = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  result.Model->ShallowCopy(model);
  for (const auto& entry : byPart)
  {
    const std::string name = GetPartName(model, entry.first);
    auto r = rigged.find(name);
    RigPart unrigged; // parts cut only by windows need no rig entry
    unrigged.Name = name;
    unrigged.Type = PartType::Shell;
    const bool windowsOnly = std::all_of(entry.second.begin(), entry.second.end(),
      [](const CutRequest* c) { return c->Volume != nullptr; });
    if (r == rigged.end() && !windowsOnly)
    {
      throw CutModelError(name, "the rig has no entry for part '" + name + "'");
    }
    const RigPart& rigPart = r == rigged.end() ? unrigged : *r->second;
    vtkSmartPointer<vtkPolyData> mesh = GetPartMesh(model, entry.first);
    if (!mesh)
    {
      throw CutModelError(name, "part '" + name + "' has no surface");
    }
    vtkSmartPointer<vtkPolyData> current = mesh;
    for (const CutRequest* cut : entry.second)
    {
      const CuttingVolume volume =
        PartCuttingVolume(rigPart, *cut, options, mesh, &result.Warnings);
      // The exact path refuses self-intersecting parts (CGAL corefinement) and gives up past
      // its time limit; the interactive path has neither, so it stands in, with a warning.
      std::string error;
      vtkSmartPointer<vtkPolyData> cutMesh;
      for (const bool interactive : { options.Interactive, true })
      {
        vtkNew<vtkCwCutFilter> filter;
        vtkNew<ErrorText> errors;
        filter->AddObserver(vtkCommand::ErrorEvent, errors);
        filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
        filter->SetMethod(interactive ? vtkCwCutFilter::Interactive : vtkCwCutFilter::Exact);
        filter->SetTimeLimit(options.ExactTimeLimit);
        filter->SetInputData(current);
        filter->SetCuttingVolumeData(CuttingVolumeToPolyData(volume));
        filter->Update();
        if (filter->GetCancelled())
        {
          CancelFlag::Throw("cut"); // Ctrl-C mid-cut: no interactive stand-in, no output
        }
        if (errors->Text.empty())
        {
          cutMesh = filter->GetOutput();
          if (interactive && !options.Interactive)
          {
            result.Warnings.push_back(
              "part '" + name + "': " + error + "; cut on the interactive path instead");
          }
          break;
        }
        error = errors->Text;
        if (interactive)
        {
          break;
        }
      }
      if (!cutMesh)
      {
        throw CutModelError(name, "cutting part '" + name + "' failed: " + error);
      }
      current = vtkSmartPointer<vtkPolyData>::New();
      current->ShallowCopy(cutMesh);
      if (current->GetNumberOfCells() == 0)
      {
        break;
      }
    }
    current->GetFieldData()->PassData(mesh->GetFieldData()); // colour, source
    auto parts = vtkSmartPointer<vtkPartitionedDataSet>::New();
    parts->SetNumberOfPartitions(1);
    parts->SetPartition(0, current);
    result.Model->SetPartitionedDataSet(entry.first, parts);
    result.CutParts.push_back(name);
    if (current->GetNumberOfCells() == 0)
    {
      result.Removed.push_back(name);
    }
  }
  return result;
}

} // namespace cw
