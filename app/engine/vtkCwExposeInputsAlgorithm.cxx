#include "vtkCwExposeInputsAlgorithm.h"

#include "cwAlgorithmRun.h"

#include <vtkDataObject.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkInformation.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>

vtkCwExposeInputsAlgorithm::vtkCwExposeInputsAlgorithm()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // The session's defaults, in one place (cwExpose.h).
  const cwcli::ExposeOptions defaults;
  this->Width = defaults.Width;
  this->Height = defaults.Height;
  this->MinimumAreaFraction = defaults.MinimumAreaFraction;
  this->RenderedMeasurement = defaults.RenderedMeasurement;
}

vtkCwExposeInputsAlgorithm::~vtkCwExposeInputsAlgorithm() = default;

void vtkCwExposeInputsAlgorithm::AddTarget(const char* name)
{
  if (!name)
  {
    vtkErrorMacro("AddTarget needs a part name");
    return;
  }
  this->Targets.emplace_back(name);
  this->Modified();
}

void vtkCwExposeInputsAlgorithm::RemoveAllTargets()
{
  if (!this->Targets.empty())
  {
    this->Targets.clear();
    this->Modified();
  }
}

void vtkCwExposeInputsAlgorithm::SetTargets(vtkStringArray* names)
{
  this->Targets.clear();
  for (vtkIdType k = 0; names && k < names->GetNumberOfValues(); ++k)
  {
    this->Targets.push_back(names->GetValue(k));
  }
  this->Modified();
}

const char* vtkCwExposeInputsAlgorithm::GetTarget(int i) const
{
  return i >= 0 && i < this->GetNumberOfTargets() ? this->Targets[i].c_str() : nullptr;
}

void vtkCwExposeInputsAlgorithm::SetRig(const cw::Rig& rig)
{
  this->GivenRig = rig;
  this->Modified();
}

void vtkCwExposeInputsAlgorithm::ClearRig()
{
  if (this->GivenRig)
  {
    this->GivenRig.reset();
    this->Modified();
  }
}

int vtkCwExposeInputsAlgorithm::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

vtkTypeBool vtkCwExposeInputsAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** in, vtkInformationVector* out)
{
  // The output is made from the port's DATA_TYPE_NAME (FillOutputPortInformation); the
  // information and update-extent passes need nothing of these filters.
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, in, out);
  }
  return this->Superclass::ProcessRequest(request, in, out);
}

void vtkCwExposeInputsAlgorithm::ResetRun()
{
  this->Cancelled = false;
  this->LastError.clear();
  this->LastException = nullptr;
}

cwcli::ExposeInputs vtkCwExposeInputsAlgorithm::ReadInputs(
  vtkPartitionedDataSetCollection* model) const
{
  cwcli::ExposeInputs in =
    cwcli::ReadExposeInputs(model, this->GivenRig, this->RigJson, this->Targets);
  if (this->RenderedMeasurement)
  {
    cwcli::RequireDisplay();
  }
  return in;
}

cwcli::ExposeOptions vtkCwExposeInputsAlgorithm::InputOptions() const
{
  cwcli::ExposeOptions options;
  options.Width = this->Width;
  options.Height = this->Height;
  options.MinimumAreaFraction = this->MinimumAreaFraction;
  options.RenderedMeasurement = this->RenderedMeasurement;
  options.Cancel = this->Cancel;
  return options;
}

int vtkCwExposeInputsAlgorithm::FailRun(std::initializer_list<vtkDataObject*> outputs)
{
  return cw::FailRun(this, outputs, this->Cancelled, this->LastError, this->LastException);
}

void vtkCwExposeInputsAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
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
  os << indent << "Cancelled: " << (this->Cancelled ? "yes" : "no") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
