#include "vtkCwExposeFilter.h"

#include "cwAlgorithmRun.h"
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
#include <initializer_list>

vtkStandardNewMacro(vtkCwExposeFilter);

vtkCwExposeFilter::vtkCwExposeFilter()
{
  // What the executive's first ProgressEvent of every run shows.
  cw::ResetProgressTextAtStart(this, "exposing");
  // The session's defaults, in one place (cwExpose.h).
  const cwcli::ExposeOptions defaults;
  this->RayStride = defaults.RayStride;
  this->VisibilityGoal = defaults.VisibilityGoal;
  this->ViewsToTry = defaults.ViewsToTry;
  this->RepairRounds = defaults.RepairRounds;
  this->InteractiveCuts = defaults.CutModel.Interactive;
}

vtkCwExposeFilter::~vtkCwExposeFilter() = default;

vtkPartitionedDataSetCollection* vtkCwExposeFilter::GetOutput()
{
  return this->GetOutput(0);
}

vtkPartitionedDataSetCollection* vtkCwExposeFilter::GetOutput(int port)
{
  return vtkPartitionedDataSetCollection::SafeDownCast(this->GetOutputDataObject(port));
}

int vtkCwExposeFilter::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPartitionedDataSetCollection");
  return 1;
}

void vtkCwExposeFilter::SetCamera(vtkCamera* camera)
{
  if (this->Camera != camera || this->GivenCamera)
  {
    this->Camera = camera;
    this->GivenCamera.reset();
    this->Modified();
  }
}

void vtkCwExposeFilter::SetCameraParameters(const cw::CameraParameters& camera)
{
  this->Camera = nullptr;
  this->GivenCamera = camera;
  this->Modified();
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

const std::vector<cwcli::ExposeView>& vtkCwExposeFilter::GetViews() const
{
  static const std::vector<cwcli::ExposeView> none;
  return this->Session ? this->Session->Views() : none;
}

int vtkCwExposeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->ResetRun();
  this->ExposeJson.clear();
  this->Result = {};
  this->Session.reset();
  this->ViewsFromRig = false;
  this->PrepareSeconds = 0.0;
  auto* model = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  try
  {
    const cwcli::ExposeInputs in = this->ReadInputs(model);
    cwcli::ExposeOptions options = this->InputOptions();
    options.RayStride = this->RayStride;
    options.VisibilityGoal = this->VisibilityGoal;
    options.ViewsToTry = this->ViewsToTry;
    options.RepairRounds = this->RepairRounds;
    options.CutModel.Interactive = this->InteractiveCuts;
    if (this->GivenCamera)
    {
      cw::RigView view;
      view.Name = this->CameraName;
      view.Camera = *this->GivenCamera;
      options.FromView = view;
    }
    else if (this->Camera)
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
  catch (...)
  {
    this->Result = {};
    this->ExposeJson.clear();
    this->Session.reset();
    return this->FailRun({ output });
  }
}

void vtkCwExposeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent
     << "Camera: " << (this->Camera || this->GivenCamera ? this->CameraName : std::string("(none)"))
     << "\n";
  os << indent << "RayStride: " << this->RayStride << "\n";
  os << indent << "VisibilityGoal: " << this->VisibilityGoal << "\n";
  os << indent << "ViewsToTry: " << this->ViewsToTry << "\n";
  os << indent << "RepairRounds: " << this->RepairRounds << "\n";
  os << indent << "InteractiveCuts: " << (this->InteractiveCuts ? "On" : "Off") << "\n";
}
