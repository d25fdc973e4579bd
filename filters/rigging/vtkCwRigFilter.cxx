#include "vtkCwRigFilter.h"

#include "cwAlgorithmRun.h"
#include "cwModel.h"
#include "cwPartNames.h"
#include "cwRigModel.h"

#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkSignedCharArray.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <array>
#include <exception>

vtkStandardNewMacro(vtkCwRigFilter);

vtkCwRigFilter::vtkCwRigFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  // What the executive's first ProgressEvent of every run shows (not the last run's "rigged").
  cw::ResetProgressTextAtStart(this, "rigging");
}

void vtkCwRigFilter::SetPartType(const char* part, const char* type)
{
  if (!part || !type)
  {
    vtkErrorMacro("SetPartType needs a part name and a type name");
    return;
  }
  this->PartTypes[part] = type;
  this->Modified();
}

void vtkCwRigFilter::RemoveAllPartTypes()
{
  if (!this->PartTypes.empty())
  {
    this->PartTypes.clear();
    this->Modified();
  }
}

int vtkCwRigFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(
    vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPartitionedDataSetCollection" : "vtkTable");
  return 1;
}

int vtkCwRigFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Rig = {};
  this->Details.clear();
  this->Cancelled = false;
  this->LastError.clear();
  this->LastException = nullptr;
  auto* input = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  auto* table = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !table)
  {
    this->LastError = "the input is not a model (a vtkPartitionedDataSetCollection)";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  output->ShallowCopy(input);

  cw::RigModelOptions options;
  options.Parts.NumberOfSamples = this->NumberOfSamples;
  options.Parts.NumberOfFitSamples =
    std::min(options.Parts.NumberOfFitSamples, this->NumberOfSamples);
  options.Parts.Curve.Frames =
    this->FrameMode == FRENET ? cw::FrameMode::Frenet : cw::FrameMode::RotationMinimizing;
  for (const auto& [part, typeName] : this->PartTypes)
  {
    cw::PartType type;
    if (!cw::ParsePartType(typeName, type))
    {
      this->LastError = "part '" + part + "': the type must be box, long_tube, short_tube or " +
        "shell, not '" + typeName + "'";
      vtkErrorMacro(<< this->LastError);
      output->Initialize();
      return 0;
    }
    options.Types[part] = type;
  }
  options.Cancel = this->Cancel;
  const unsigned int n = cw::GetNumberOfParts(input);
  options.Progress = [this, input, n](unsigned int done, unsigned int)
  {
    const std::string next = done < n ? "rigging " + cw::PartDisplayName(input, done) : "rigged";
    this->SetProgressText(next.c_str());
    this->UpdateProgress(n > 0 ? static_cast<double>(done) / n : 1.0);
    if (this->GetAbortExecute())
    {
      cw::CancelFlag::Throw("rigging");
    }
  };
  if (n > 0)
  {
    this->SetProgressText(("rigging " + cw::PartDisplayName(input, 0)).c_str());
    this->UpdateProgress(0.0);
  }
  try
  {
    this->Rig = cw::RigModel(input, this->ModelName, options, &this->Details);
  }
  catch (...)
  {
    this->Rig = {};
    this->Details.clear();
    return cw::FailRun(
      this, { output, table }, this->Cancelled, this->LastError, this->LastException);
  }

  vtkNew<vtkStringArray> json;
  json->SetName("CutawayRig");
  json->InsertNextValue(cw::RigToJson(this->Rig));
  vtkNew<vtkFieldData> fields;
  if (input->GetFieldData())
  {
    fields->ShallowCopy(input->GetFieldData());
  }
  fields->RemoveArray("CutawayRig");
  fields->AddArray(json);
  output->SetFieldData(fields);

  vtkNew<vtkStringArray> names, types, automaticTypes;
  vtkNew<vtkDoubleArray> confidence;
  vtkNew<vtkSignedCharArray> automatic;
  std::array<vtkNew<vtkDoubleArray>, 4> probabilities;
  names->SetName("name");
  types->SetName("type");
  confidence->SetName("confidence");
  automatic->SetName("auto");
  automaticTypes->SetName("automatic_type");
  const char* probabilityNames[4] = { "p_box", "p_long_tube", "p_short_tube", "p_shell" };
  for (int k = 0; k < 4; ++k)
  {
    probabilities[k]->SetName(probabilityNames[k]);
  }
  for (size_t i = 0; i < this->Rig.Parts.size(); ++i)
  {
    const cw::RigPart& part = this->Rig.Parts[i];
    const cw::PartRigging& d = this->Details[i];
    names->InsertNextValue(part.Name);
    types->InsertNextValue(cw::PartTypeName(part.Type));
    confidence->InsertNextValue(part.Confidence);
    automatic->InsertNextValue(part.Auto ? 1 : 0);
    automaticTypes->InsertNextValue(cw::PartTypeName(d.Typing.Type));
    for (int k = 0; k < 4; ++k)
    {
      probabilities[k]->InsertNextValue(d.Typing.Probabilities[k]);
    }
  }
  table->AddColumn(names);
  table->AddColumn(types);
  table->AddColumn(confidence);
  table->AddColumn(automatic);
  table->AddColumn(automaticTypes);
  for (int k = 0; k < 4; ++k)
  {
    table->AddColumn(probabilities[k]);
  }
  return 1;
}

void vtkCwRigFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelName: " << this->ModelName << "\n";
  os << indent << "FrameMode: " << (this->FrameMode == FRENET ? "Frenet" : "RotationMinimizing")
     << "\n";
  os << indent << "NumberOfSamples: " << this->NumberOfSamples << "\n";
  for (const auto& [part, type] : this->PartTypes)
  {
    os << indent << "PartType: " << part << " = " << type << "\n";
  }
  os << indent << "Parts rigged: " << this->Rig.Parts.size() << "\n";
}
