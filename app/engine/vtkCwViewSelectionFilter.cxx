#include "vtkCwViewSelectionFilter.h"

#include "cwExposeFilterInputs.h"
#include "cwModel.h"

#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <exception>
#include <limits>

vtkStandardNewMacro(vtkCwViewSelectionFilter);

vtkCwViewSelectionFilter::vtkCwViewSelectionFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetProgressText("selecting views"); // what the executive's first ProgressEvent shows
  // The session's defaults, in one place (cwExpose.h).
  const cwcli::ExposeOptions defaults;
  this->Width = defaults.Width;
  this->Height = defaults.Height;
  this->MinimumAreaFraction = defaults.MinimumAreaFraction;
  this->RenderedMeasurement = defaults.RenderedMeasurement;
}

vtkCwViewSelectionFilter::~vtkCwViewSelectionFilter() = default;

void vtkCwViewSelectionFilter::AddTarget(const char* name)
{
  if (!name)
  {
    vtkErrorMacro("AddTarget needs a part name");
    return;
  }
  this->Targets.emplace_back(name);
  this->Modified();
}

void vtkCwViewSelectionFilter::RemoveAllTargets()
{
  if (!this->Targets.empty())
  {
    this->Targets.clear();
    this->Modified();
  }
}

void vtkCwViewSelectionFilter::SetTargets(vtkStringArray* names)
{
  this->Targets.clear();
  for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
  {
    this->Targets.push_back(names->GetValue(k));
  }
  this->Modified();
}

const char* vtkCwViewSelectionFilter::GetTarget(int i) const
{
  return i >= 0 && i < this->GetNumberOfTargets() ? this->Targets[i].c_str() : nullptr;
}

void vtkCwViewSelectionFilter::SetRig(const cw::Rig& rig)
{
  this->GivenRig = rig;
  this->Modified();
}

void vtkCwViewSelectionFilter::ClearRig()
{
  if (this->GivenRig)
  {
    this->GivenRig.reset();
    this->Modified();
  }
}

int vtkCwViewSelectionFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkCwViewSelectionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Cancelled = false;
  this->LastError.clear();
  this->Selection = {};
  this->Views.clear();
  auto* model = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  try
  {
    const cwcli::ExposeInputs in =
      cwcli::ReadExposeInputs(model, this->GivenRig, this->RigJson, this->Targets);
    if (this->RenderedMeasurement)
    {
      cwcli::RequireDisplay();
    }
    cwcli::ExposeOptions options;
    options.Width = this->Width;
    options.Height = this->Height;
    options.MinimumAreaFraction = this->MinimumAreaFraction;
    options.RenderedMeasurement = this->RenderedMeasurement;
    options.Cancel = this->Cancel;
    // The session reports its fractions of a whole expose: the graphs end at
    // ViewsPreparedFraction, all that view selection does.
    options.Progress =
      cwcli::AlgorithmProgress(this, "view selection", cwcli::ViewsPreparedFraction);
    this->UpdateProgress(0.0);
    cwcli::ExposeSession session(model, in.Rig, options);
    this->Selection = session.SelectViews(in.Targets);
    this->Views = session.Views();
    for (cwcli::ExposeView& v : this->Views)
    {
      v.Measurement.reset(); // the fragment buffers: not kept past the run
    }
    this->SetProgressText("views ranked");
    this->UpdateProgress(1.0);

    // Ranked views first, then the others in view order.
    std::vector<int> rows = this->Selection.Order;
    std::vector<int> rank(this->Views.size(), 0);
    for (size_t k = 0; k < rows.size(); ++k)
    {
      rank[rows[k]] = static_cast<int>(k) + 1;
    }
    for (size_t v = 0; v < this->Views.size(); ++v)
    {
      if (rank[v] == 0)
      {
        rows.push_back(static_cast<int>(v));
      }
    }
    vtkNew<vtkIntArray> rankColumn, viewColumn, visibleCount;
    vtkNew<vtkStringArray> names;
    vtkNew<vtkDoubleArray> energy, occluders, angle, position, focal, up;
    vtkNew<vtkIdTypeArray> targetPixels, windowPixels;
    std::vector<vtkSmartPointer<vtkIdTypeArray>> visible;
    rankColumn->SetName("rank");
    viewColumn->SetName("view");
    names->SetName("name");
    energy->SetName("energy");
    occluders->SetName("mean_occluders");
    targetPixels->SetName("target_pixels");
    windowPixels->SetName("window_pixels");
    position->SetName("position");
    focal->SetName("focal_point");
    up->SetName("view_up");
    angle->SetName("view_angle");
    visibleCount->SetName("targets_visible");
    for (vtkDoubleArray* a : { position.Get(), focal.Get(), up.Get() })
    {
      a->SetNumberOfComponents(3);
    }
    for (int t : in.Targets)
    {
      visible.push_back(vtkSmartPointer<vtkIdTypeArray>::New());
      visible.back()->SetName(("visible:" + cw::GetPartName(model, t)).c_str());
    }
    for (int v : rows)
    {
      const cwcli::ExposeView& view = this->Views[v];
      const cw::ViewEnergy& e = this->Selection.Energies[v];
      rankColumn->InsertNextValue(rank[v]);
      viewColumn->InsertNextValue(v);
      names->InsertNextValue(view.Name);
      energy->InsertNextValue(e.Energy);
      occluders->InsertNextValue(e.MeanOccluders);
      targetPixels->InsertNextValue(e.TargetPixels);
      windowPixels->InsertNextValue(e.WindowPixels);
      position->InsertNextTuple(view.Camera.Position.data());
      focal->InsertNextTuple(view.Camera.FocalPoint.data());
      up->InsertNextTuple(view.Camera.ViewUp.data());
      angle->InsertNextValue(view.Camera.ViewAngle);
      int seen = 0;
      for (size_t k = 0; k < in.Targets.size(); ++k)
      {
        vtkIdType pixels = 0;
        for (int id : view.UncutIds)
        {
          pixels += id == in.Targets[k];
        }
        visible[k]->InsertNextValue(pixels);
        seen += pixels > 0;
      }
      visibleCount->InsertNextValue(seen);
    }
    for (vtkAbstractArray* a :
      std::initializer_list<vtkAbstractArray*>{ rankColumn, viewColumn, names, energy, occluders,
        targetPixels, windowPixels, position, focal, up, angle, visibleCount })
    {
      table->AddColumn(a);
    }
    for (const auto& a : visible)
    {
      table->AddColumn(a);
    }
    return 1;
  }
  catch (const cw::Cancelled& e)
  {
    this->Cancelled = true;
    this->LastError = e.what();
    vtkWarningMacro(<< this->LastError);
    this->Selection = {};
    this->Views.clear();
    table->Initialize();
    return 1; // an abort, not a failure: the output is empty (VTK's convention)
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    vtkErrorMacro(<< this->LastError);
  }
  this->Selection = {};
  this->Views.clear();
  table->Initialize();
  return 0;
}

void vtkCwViewSelectionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Targets:";
  for (const std::string& t : this->Targets)
  {
    os << " " << t;
  }
  os << "\n";
  os << indent << "Rig: "
     << (this->GivenRig             ? "given"
            : this->RigJson.empty() ? "from the input"
                                    : "JSON")
     << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "MinimumAreaFraction: " << this->MinimumAreaFraction << "\n";
  os << indent << "RenderedMeasurement: " << (this->RenderedMeasurement ? "On" : "Off") << "\n";
  os << indent << "Views ranked: " << this->Selection.Order.size() << " of " << this->Views.size()
     << "\n";
}
