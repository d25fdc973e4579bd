#include "vtkCwCuttingVolumeSource.h"

#include "cwCuttingVolumeData.h"
#include "cwPartCuttingVolume.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>

#include <exception>
#include <string>

vtkStandardNewMacro(vtkCwCuttingVolumeSource);

vtkCwCuttingVolumeSource::vtkCwCuttingVolumeSource()
{
  this->SetNumberOfInputPorts(1);
}

void vtkCwCuttingVolumeSource::SetMapping(const cw::RigPart& mapping)
{
  this->Part = mapping;
  this->MappingSet = true;
  this->Modified();
}

bool vtkCwCuttingVolumeSource::SetMappingFromRigJson(const char* rigJson, const char* part)
{
  if (!rigJson || !*rigJson)
  {
    if (this->MappingSet)
    {
      this->Part = cw::RigPart();
      this->MappingSet = false;
      this->Modified();
    }
    return true;
  }
  const std::string name = part ? part : "";
  try
  {
    const cw::Rig rig = cw::ParseRig(rigJson ? rigJson : "", "rig JSON");
    for (const cw::RigPart& p : rig.Parts)
    {
      if (p.Name == name)
      {
        this->SetMapping(p);
        return true;
      }
    }
    std::string names;
    for (const cw::RigPart& p : rig.Parts)
    {
      names += (names.empty() ? "" : ", ") + p.Name;
    }
    vtkErrorMacro(<< "SetMappingFromRigJson: no part named '" << name << "' in the rig (its "
                  << rig.Parts.size() << " parts: " << names << ")");
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "SetMappingFromRigJson: " << e.what());
  }
  return false;
}

int vtkCwCuttingVolumeSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkCwCuttingVolumeSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  if (this->MappingSet)
  {
    os << indent << "Mapping: " << this->Part.Name << " (" << cw::PartTypeName(this->Part.Type)
       << ")\n";
  }
  else
  {
    os << indent << "Mapping: (none)\n";
  }
  os << indent << "Range: (" << this->Range[0] << ", " << this->Range[1] << ", " << this->Range[2]
     << ", " << this->Range[3] << ", " << this->Range[4] << ", " << this->Range[5] << ")\n";
  os << indent << "Phase: " << this->Phase << "\n";
  os << indent << "VolumeKind: "
     << cw::CuttingVolumeKindName(static_cast<cw::CuttingVolumeKind>(this->VolumeKind)) << "\n";
  os << indent << "FitToPart: " << (this->FitToPart ? "On" : "Off") << "\n";
  os << indent << "BevelDegrees: " << this->BevelDegrees << "\n";
  os << indent << "BevelView: (" << this->BevelView[0] << ", " << this->BevelView[1] << ", "
     << this->BevelView[2] << ")\n";
}

int vtkCwCuttingVolumeSource::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->Closed = false;
  if (!this->MappingSet)
  {
    vtkErrorMacro(<< "no mapping: give the part's rig mapping (SetMapping, or "
                     "SetMappingFromRigJson with a rig's JSON and the part's name)");
    return 0;
  }
  cw::PartVolumeRequest request;
  request.Range = { this->Range[0], this->Range[1], this->Range[2], this->Range[3], this->Range[4],
    this->Range[5] };
  request.Kind = static_cast<cw::CuttingVolumeKind>(this->VolumeKind);
  request.Phase = this->Phase;
  request.FitToPart = this->FitToPart != 0;
  request.BevelDegrees = this->BevelDegrees;
  request.ViewDirection = { this->BevelView[0], this->BevelView[1], this->BevelView[2] };
  try
  {
    const cw::CuttingVolume volume =
      cw::PartCuttingVolume(this->Part, request, surface, &this->Closed);
    if (!this->Closed)
    {
      output->ShallowCopy(cw::CuttingVolumeToPolyData(volume));
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}
