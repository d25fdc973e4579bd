#include "vtkCwWindowCutVolume.h"

#include "cwCuttingVolumeData.h"
#include "cwRigModel.h"
#include "cwWindowCut.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>

vtkStandardNewMacro(vtkCwWindowCutVolume);

vtkCwWindowCutVolume::vtkCwWindowCutVolume()
{
  this->SetNumberOfInputPorts(2);
}

vtkCwWindowCutVolume::~vtkCwWindowCutVolume() = default;

int vtkCwWindowCutVolume::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkCwWindowCutVolume::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "U: " << this->U << "\n";
  os << indent << "Offset: " << this->Offset << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
}

int vtkCwWindowCutVolume::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* shell = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* curve = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (!shell || shell->GetNumberOfPolys() + shell->GetNumberOfStrips() == 0)
  {
    return 1;
  }
  if (!curve || !curve->GetPoints() || curve->GetNumberOfPoints() < 3)
  {
    vtkErrorMacro(<< "the bounding curve needs at least 3 points, in order along the curve; "
                     "connect it with SetBoundingCurveConnection");
    return 0;
  }
  const vtkMTimeType time = std::max(shell->GetMTime(), curve->GetMTime());
  if (!this->Window || this->WindowTime != time || this->WindowOffset != this->Offset ||
    this->WindowLevels != this->Levels)
  {
    std::vector<Eigen::Vector3d> points;
    for (vtkIdType i = 0; i < curve->GetNumberOfPoints(); ++i)
    {
      double p[3];
      curve->GetPoint(i, p);
      points.emplace_back(p[0], p[1], p[2]);
    }
    cw::FreeformWindowParameters parameters;
    parameters.Offset = this->Offset;
    parameters.Levels = this->Levels;
    try
    {
      this->Window =
        std::make_unique<cw::FreeformWindow>(cw::ToTriangleMesh(shell), points, parameters);
    }
    catch (const std::exception& e)
    {
      this->Window.reset();
      vtkErrorMacro(<< "the window could not be made: " << e.what());
      return 0;
    }
    this->WindowTime = time;
    this->WindowOffset = this->Offset;
    this->WindowLevels = this->Levels;
  }
  if (!this->Window->IsValid())
  {
    vtkErrorMacro(<< "the bounding curve encloses no area in its plane; draw a closed curve "
                     "around the window");
    return 0;
  }
  const cw::CuttingVolume volume = this->Window->Volume(this->U);
  if (volume.IsValid())
  {
    output->ShallowCopy(cw::CuttingVolumeToPolyData(volume));
  }
  return 1;
}
