#include "cwCutModel.h"
#include "cwResourceLimits.h"

#include "cwCuttingVolumeData.h"
#include "cwModel.h"
#include "cwPartNames.h"
#include "vtkCwCutFilter.h"

#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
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

PartVolumeRequest CutVolumeRequest(
  const RigPart& rigPart, const CutRequest& cut, const CutModelOptions& options)
{
  PartVolumeRequest request;
  request.Range = cut.Range;
  // A range giving v and w cuts a tube with a wedge (a box or shell ignores them).
  request.Kind =
    cut.HasVW && (rigPart.Type == PartType::LongTube || rigPart.Type == PartType::ShortTube)
    ? CuttingVolumeKind::Wedge
    : CuttingVolumeKind::Auto;
  request.Box = options.Box;
  request.Tube = options.Tube;
  request.BevelDegrees = options.BevelDegrees;
  request.ViewDirection = options.ViewDirection;
  request.Given = cut.Volume;
  return request;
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
  // Progress: each cut one share, its filter's progress within it.
  struct Share
  {
    const CutModelOptions* Options;
    std::string Step;
    double Done = 0.0, Total = 1.0;
    void Tell(double fraction) const
    {
      if (this->Options->Progress)
      {
        this->Options->Progress(
          this->Step, std::min(1.0, (this->Done + std::min(1.0, fraction)) / this->Total));
      }
    }
  } share{ &options, "", 0.0, static_cast<double>(std::max<std::size_t>(1, cuts.size())) };
  vtkNew<vtkCallbackCommand> forward;
  forward->SetClientData(&share);
  forward->SetCallback([](vtkObject* caller, unsigned long, void* data, void*)
    { static_cast<Share*>(data)->Tell(static_cast<vtkAlgorithm*>(caller)->GetProgress()); });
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
    share.Step = "cutting " + PartDisplayName(model, static_cast<unsigned int>(entry.first));
    for (const CutRequest* cut : entry.second)
    {
      share.Tell(0.0);
      const CuttingVolume volume = PartCuttingVolume(
        rigPart, CutVolumeRequest(rigPart, *cut, options), mesh, nullptr, &result.Warnings);
      // The exact path refuses self-intersecting parts (CGAL corefinement) and gives up past
      // its time limit; the interactive path has neither, so it stands in (cwCappedCut.h),
      // with a warning.
      vtkNew<vtkCwCutFilter> filter;
      vtkNew<ErrorText> errors;
      filter->AddObserver(vtkCommand::ErrorEvent, errors);
      filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
      filter->SetMethod(
        options.Interactive ? vtkCwCutFilter::Interactive : vtkCwCutFilter::ExactElseInteractive);
      filter->SetTimeLimit(options.ExactTimeLimit);
      if (options.Progress)
      {
        filter->AddObserver(vtkCommand::ProgressEvent, forward);
      }
      filter->SetInputData(current);
      filter->SetCuttingVolumeData(CuttingVolumeToPolyData(volume));
      filter->Update();
      if (filter->GetCancelled())
      {
        CancelFlag::Throw("cut"); // Ctrl-C mid-cut: no interactive stand-in, no output
      }
      if (!errors->Text.empty())
      {
        throw CutModelError(name, "cutting part '" + name + "' failed: " + errors->Text);
      }
      if (!filter->GetFallback().empty())
      {
        result.Warnings.push_back("part '" + name + "': the cut failed: " + filter->GetFallback() +
          "; cut on the interactive path instead");
      }
      share.Done += 1.0;
      vtkPolyData* cutMesh = filter->GetOutput();
      current = vtkSmartPointer<vtkPolyData>::New();
      current->ShallowCopy(cutMesh);
      if (current->GetNumberOfCells() == 0)
      {
        break;
      }
    }
    current->GetFieldData()->PassData(mesh->GetFieldData()); // colour, source
    // The cut's "Normals" stay a cell array but not the active normals: VTK 9.1's
    // vtkCompositePolyDataMapper2 (ParaView's, and any pipeline's, renderer of a whole model)
    // leaves out a block with cell normals among blocks with point normals (ParaView shades
    // it and its neighbours with wrong normals). Without them the mapper shades the cut part
    // flat, which is exact on the caps; the illustrative renderer computes its own normals.
    if (vtkSmartPointer<vtkDataArray> cellNormals = current->GetCellData()->GetNormals())
    {
      current->GetCellData()->SetNormals(nullptr);
      current->GetCellData()->AddArray(cellNormals);
    }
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
  if (options.Progress)
  {
    options.Progress("cut", 1.0);
  }
  return result;
}

} // namespace cw
