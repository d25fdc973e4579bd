#include "vtkCwTubeAxisFilter.h"

#include "cwRigModel.h"
#include "cwSkeletalCurve.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <exception>

vtkStandardNewMacro(vtkCwTubeAxisFilter);

namespace
{

vtkNew<vtkDoubleArray> VectorArray(const char* name, const std::vector<Eigen::Vector3d>& v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (size_t i = 0; i < v.size(); ++i)
  {
    a->SetTuple3(static_cast<vtkIdType>(i), v[i].x(), v[i].y(), v[i].z());
  }
  return a;
}

void AddValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

} // namespace

int vtkCwTubeAxisFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro(<< "missing input or output polydata; connect a vtkPolyData source");
    return 0;
  }
  output->Initialize();
  if (input->GetNumberOfPoints() == 0 ||
    input->GetNumberOfPolys() + input->GetNumberOfStrips() == 0)
  {
    return 1;
  }

  cw::SkeletalCurveParameters par;
  par.NumberOfIntervals = this->NumberOfIntervals;
  par.SmoothingIterations = this->SmoothingIterations;
  par.CurvatureThreshold = this->CurvatureThreshold;
  par.Frames = this->FrameMode == ROTATION_MINIMIZING ? cw::FrameMode::RotationMinimizing
                                                      : cw::FrameMode::Frenet;
  par.MergeTolerance = this->MergeTolerance;
  cw::SkeletalCurve curve;
  try
  {
    this->UpdateProgress(0.0);
    curve = cw::ExtractSkeletalCurve(cw::ToTriangleMesh(input), par);
    this->UpdateProgress(1.0);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "skeletal curve failed: " << e.what());
    return 0;
  }
  if (!curve.IsValid())
  {
    vtkErrorMacro(<< "the input surface has no skeletal curve (no area, or all its vertices "
                     "fall into one level-set interval); give it a surface with extent");
    return 0;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  const vtkIdType n = static_cast<vtkIdType>(curve.Points.size());
  lines->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& p = curve.Points[static_cast<size_t>(i)];
    points->InsertNextPoint(p.x(), p.y(), p.z());
    lines->InsertCellPoint(i);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(VectorArray("Tangent", curve.Tangents));
  output->GetPointData()->AddArray(VectorArray("Normal", curve.Normals));
  output->GetPointData()->AddArray(VectorArray("Binormal", curve.Binormals));
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  for (double r : curve.Radii)
  {
    radius->InsertNextValue(r);
  }
  output->GetPointData()->AddArray(radius);
  AddValue(output->GetFieldData(), "GeodesicExtent", curve.GeodesicExtent);
  AddValue(output->GetFieldData(), "MeanRadius", curve.MeanRadius);
  return 1;
}

void vtkCwTubeAxisFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfIntervals: " << this->NumberOfIntervals << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "CurvatureThreshold: " << this->CurvatureThreshold << "\n";
  os << indent
     << "FrameMode: " << (this->FrameMode == ROTATION_MINIMIZING ? "RotationMinimizing" : "Frenet")
     << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
}
