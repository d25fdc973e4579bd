#include "vtkCwWindowCutVolume.h"

#include "cwCuttingVolumeData.h"
#include "cwFourSidedWindow.h"
#include "cwRigModel.h"
#include "cwWindowCut.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>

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
  os << indent << "Mode: " << (this->Mode == FOUR_SIDED ? "FourSided" : "Freeform") << "\n";
  os << indent << "U: " << this->U << "\n";
  os << indent << "Offset: " << this->Offset << "\n";
  os << indent << "Levels: " << this->Levels << "\n";
  os << indent << "Direction: " << this->Direction[0] << " " << this->Direction[1] << " "
     << this->Direction[2] << "\n";
  os << indent << "U0, U1, V0, V1: " << this->U0 << ", " << this->U1 << ", " << this->V0 << ", "
     << this->V1 << "\n";
  os << indent << "Corners: " << this->Corners[0] << " " << this->Corners[1] << " "
     << this->Corners[2] << " " << this->Corners[3] << "\n";
  os << indent << "Paths: " << this->Paths << "\n";
  os << indent << "Region: "
     << (this->Region == SURFACE     ? "Surface"
            : this->Region == PLANAR ? "Planar"
                                     : "Auto")
     << "\n";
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
  if (this->Mode == FOUR_SIDED)
  {
    return this->RequestFourSided(shell, curve, time, output);
  }
  if (!this->Window || this->WindowTime != time || this->WindowOffset != this->Offset ||
    this->WindowLevels != this->Levels || this->WindowRegion != this->Region ||
    !std::equal(this->Direction, this->Direction + 3, this->WindowDirection))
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
    parameters.Erosion = this->Region == SURFACE ? cw::FreeformWindowParameters::Surface
      : this->Region == PLANAR                   ? cw::FreeformWindowParameters::Planar
                                                 : cw::FreeformWindowParameters::Auto;
    parameters.Direction =
      Eigen::Vector3d(this->Direction[0], this->Direction[1], this->Direction[2]);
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
    this->WindowRegion = this->Region;
    std::copy(this->Direction, this->Direction + 3, this->WindowDirection);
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

namespace
{
std::vector<Eigen::Vector3d> CurvePoints(vtkPolyData* curve)
{
  std::vector<Eigen::Vector3d> points;
  for (vtkIdType i = 0; i < curve->GetNumberOfPoints(); ++i)
  {
    double p[3];
    curve->GetPoint(i, p);
    points.emplace_back(p[0], p[1], p[2]);
  }
  return points;
}
} // namespace

int vtkCwWindowCutVolume::RequestFourSided(
  vtkPolyData* shell, vtkPolyData* curve, vtkMTimeType time, vtkPolyData* output)
{
  if (!this->FourSided || this->FourSidedTime != time || this->FourSidedOffset != this->Offset ||
    this->FourSidedPaths != this->Paths || this->FourSidedRegion != this->Region ||
    !std::equal(this->Corners, this->Corners + 4, this->FourSidedCorners))
  {
    cw::FourSidedWindowParameters parameters;
    parameters.Offset = this->Offset;
    parameters.Paths = this->Paths;
    parameters.Region = this->Region == SURFACE ? cw::FourSidedWindowParameters::Surface
      : this->Region == PLANAR                  ? cw::FourSidedWindowParameters::Planar
                                                : cw::FourSidedWindowParameters::Auto;
    const std::array<int, 4> corners{ { this->Corners[0], this->Corners[1], this->Corners[2],
      this->Corners[3] } };
    try
    {
      this->FourSided = std::make_unique<cw::FourSidedWindow>(
        cw::ToTriangleMesh(shell), CurvePoints(curve), corners, parameters);
    }
    catch (const std::exception& e)
    {
      this->FourSided.reset();
      vtkErrorMacro(<< "the four-sided window could not be made: " << e.what());
      return 0;
    }
    this->FourSidedTime = time;
    this->FourSidedOffset = this->Offset;
    this->FourSidedPaths = this->Paths;
    this->FourSidedRegion = this->Region;
    std::copy(this->Corners, this->Corners + 4, this->FourSidedCorners);
  }
  if (!this->FourSided->IsValid())
  {
    vtkErrorMacro(<< "four-sided window: " << this->FourSided->Error());
    return 0;
  }
  cw::ParameterRange range;
  range.U0 = this->U0;
  range.U1 = this->U1;
  range.V0 = this->V0;
  range.V1 = this->V1;
  const cw::CuttingVolume volume = this->FourSided->Volume(range);
  if (volume.IsValid())
  {
    output->ShallowCopy(cw::CuttingVolumeToPolyData(volume));
  }
  return 1;
}
