#include "vtkCwViewSelectionFilter.h"

#include "cwAlgorithmRun.h"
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

#include <limits>

vtkStandardNewMacro(vtkCwViewSelectionFilter);

vtkCwViewSelectionFilter::vtkCwViewSelectionFilter()
{
  // What the executive's first ProgressEvent of every run shows.
  cw::ResetProgressTextAtStart(this, "selecting views");
}

vtkCwViewSelectionFilter::~vtkCwViewSelectionFilter() = default;

vtkTable* vtkCwViewSelectionFilter::GetOutput()
{
  return this->GetOutput(0);
}

vtkTable* vtkCwViewSelectionFilter::GetOutput(int port)
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(port));
}

int vtkCwViewSelectionFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

int vtkCwViewSelectionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ResetRun();
  this->Selection = {};
  this->Views.clear();
  auto* model = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  try
  {
    const cwcli::ExposeInputs in = this->ReadInputs(model);
    cwcli::ExposeOptions options = this->InputOptions();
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
  catch (...)
  {
    this->Selection = {};
    this->Views.clear();
    return this->FailRun({ table });
  }
}

void vtkCwViewSelectionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Views ranked: " << this->Selection.Order.size() << " of " << this->Views.size()
     << "\n";
}
