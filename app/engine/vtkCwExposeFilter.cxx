#include "vtkCwExposeFilter.h"

#include "cwExposeFilterInputs.h"
#include "cwExposeReport.h"
#include "cwModel.h"

#include <vtkCamera.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkStringArray.h>

#include <chrono>

vtkStandardNewMacro(vtkCwExposeFilter);

vtkCwExposeFilter::vtkCwExposeFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetProgressText("exposing"); // what the executive's first ProgressEvent shows
  // The session's defaults, in one place (cwExpose.h).
  const cwcli::ExposeOptions defaults;
  this->Width = defaults.Width;
  this->Height = defaults.Height;
  this->RayStride = defaults.RayStride;
  this->VisibilityGoal = defaults.VisibilityGoal;
  this->ViewsToTry = defaults.ViewsToTry;
  this->RepairRounds = defaults.RepairRounds;
  this->MinimumAreaFraction = defaults.MinimumAreaFraction;
  this->InteractiveCuts = defaults.CutModel.Interactive;
  this->RenderedMeasurement = defaults.RenderedMeasurement;
}

vtkCwExposeFilter::~vtkCwExposeFilter() = default;

void vtkCwExposeFilter::AddTarget(const char* name)
{
  if (!name)
  {
    vtkErrorMacro("AddTarget needs a part name");
    return;
  }
  this->Targets.emplace_back(name);
  this->Modified();
}

void vtkCwExposeFilter::RemoveAllTargets()
{
  if (!this->Targets.empty())
  {
    this->Targets.clear();
    this->Modified();
  }
}

void vtkCwExposeFilter::SetTargets(vtkStringArray* names)
{
  this->Targets.clear();
  for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
  {
    this->Targets.push_back(names->GetValue(k));
  }
  this->Modified();
}

const char* vtkCwExposeFilter::GetTarget(int i) const
{
  return i >= 0 && i < this->GetNumberOfTargets() ? this->Targets[i].c_str() : nullptr;
}

void vtkCwExposeFilter::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera)
  {
    this->Camera = camera;
    this->Modified();
  }
}

vtkCamera* vtkCwExposeFilter::GetCamera()
{
  return this->Camera;
}

vtkMTimeType vtkCwExposeFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Camera ? std::max(t, this->Camera->GetMTime()) : t;
}

void vtkCwExposeFilter::SetRig(const cw::Rig& rig)
{
  this->GivenRig = rig;
  this->Modified();
}

void vtkCwExposeFilter::ClearRig()
{
  if (this->GivenRig)
  {
    this->GivenRig.reset();
    this->Modified();
  }
}

const std::vector<cwcli::ExposeView>& vtkCwExposeFilter::GetViews() const
{
  static const std::vector<cwcli::ExposeView> none;
  return this->Session ? this->Session->Views() : none;
}

int vtkCwExposeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Cancelled = false;
  this->LastError.clear();
  this->LastException = nullptr;
  this->ExposeJson.clear();
  this->Result = {};
  this->Session.reset();
  this->ViewsFromRig = false;
  this->PrepareSeconds = 0.0;
  auto* model = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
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
    options.RayStride = this->RayStride;
    options.VisibilityGoal = this->VisibilityGoal;
    options.ViewsToTry = this->ViewsToTry;
    options.RepairRounds = this->RepairRounds;
    options.MinimumAreaFraction = this->MinimumAreaFraction;
    options.CutModel.Interactive = this->InteractiveCuts;
    options.RenderedMeasurement = this->RenderedMeasurement;
    options.Cancel = this->Cancel;
    if (this->Camera)
    {
      cw::RigView view;
      view.Name = this->CameraName;
      this->Camera->GetPosition(view.Camera.Position.data());
      this->Camera->GetFocalPoint(view.Camera.FocalPoint.data());
      this->Camera->GetViewUp(view.Camera.ViewUp.data());
      view.Camera.ViewAngle = this->Camera->GetViewAngle();
      options.FromView = view;
    }
    options.Progress = cwcli::AlgorithmProgress(this, "expose");
    this->UpdateProgress(0.0);
    this->Session = std::make_unique<cwcli::ExposeSession>(model, in.Rig, options);
    const auto t0 = std::chrono::steady_clock::now();
    this->Session->Prepare();
    this->PrepareSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    this->Result = this->Session->Expose(in.Targets);
    if (this->Result.View < 0)
    {
      throw cwcli::ExposeInputError("no view shows the targets");
    }
    this->ViewsFromRig = this->Session->ViewsFromRig();
    this->ExposeJson = cwcli::ExposeJson(
      model, this->Session->Views(), this->ViewsFromRig, this->Result, this->Targets)
                         .dump(2);

    output->ShallowCopy(this->Result.Cut.Model);
    vtkNew<vtkFieldData> fields;
    if (model->GetFieldData())
    {
      fields->ShallowCopy(model->GetFieldData());
    }
    vtkNew<vtkStringArray> json;
    json->SetName("CutawayExpose");
    json->InsertNextValue(this->ExposeJson);
    fields->RemoveArray("CutawayExpose");
    fields->AddArray(json);
    output->SetFieldData(fields);
    this->SetProgressText("exposed");
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const cw::Cancelled& e)
  {
    this->Cancelled = true;
    this->LastError = e.what();
    this->LastException = std::current_exception();
    vtkWarningMacro(<< this->LastError);
    this->Result = {};
    this->ExposeJson.clear();
    this->Session.reset();
    output->Initialize();
    return 1; // an abort, not a failure: the output is empty (VTK's convention)
  }
  catch (const std::exception& e)
  {
    this->LastError = e.what();
    this->LastException = std::current_exception();
    vtkErrorMacro(<< this->LastError);
  }
  this->Result = {};
  this->ExposeJson.clear();
  this->Session.reset();
  output->Initialize();
  return 0;
}

void vtkCwExposeFilter::PrintSelf(ostream& os, vtkIndent indent)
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
  os << indent << "Camera: " << (this->Camera ? this->CameraName : std::string("(none)")) << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "RayStride: " << this->RayStride << "\n";
  os << indent << "VisibilityGoal: " << this->VisibilityGoal << "\n";
  os << indent << "ViewsToTry: " << this->ViewsToTry << "\n";
  os << indent << "RepairRounds: " << this->RepairRounds << "\n";
  os << indent << "MinimumAreaFraction: " << this->MinimumAreaFraction << "\n";
  os << indent << "InteractiveCuts: " << (this->InteractiveCuts ? "On" : "Off") << "\n";
  os << indent << "RenderedMeasurement: " << (this->RenderedMeasurement ? "On" : "Off") << "\n";
}
