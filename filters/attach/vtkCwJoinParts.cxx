#include "vtkCwJoinParts.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkCleanPolyData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <exception>

vtkStandardNewMacro(vtkCwJoinParts);

cw::IndexedMesh vtkCwJoinParts::ToTriangleMesh(vtkPolyData* input)
{
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputData(input);
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  clean->Update();
  vtkPolyData* mesh = clean->GetOutput();
  cw::IndexedMesh m;
  m.Points.resize(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, m.Points[i].data());
  }
  auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      m.Triangles.push_back(
        { { static_cast<int>(ids[0]), static_cast<int>(ids[k]), static_cast<int>(ids[k + 1]) } });
    }
  }
  return m;
}

vtkSmartPointer<vtkPolyData> vtkCwJoinParts::ToPolyData(const cw::JoinResult& result)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(result.Mesh.Points.size()));
  for (std::size_t i = 0; i < result.Mesh.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), result.Mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : result.Mesh.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkUnsignedCharArray> origin;
  origin->SetName("JoinOrigin");
  origin->SetNumberOfValues(static_cast<vtkIdType>(result.Origin.size()));
  for (std::size_t i = 0; i < result.Origin.size(); ++i)
  {
    origin->SetValue(static_cast<vtkIdType>(i), result.Origin[i]);
  }
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(origin);
  return output;
}

vtkCwJoinParts::vtkCwJoinParts()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

void vtkCwJoinParts::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LoopA: " << this->LoopA << "\n";
  os << indent << "LoopB: " << this->LoopB << "\n";
  os << indent << "SmoothingDistance: " << this->SmoothingDistance << "\n";
  os << indent << "SmoothingWeight: " << this->SmoothingWeight << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
}

int vtkCwJoinParts::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCwJoinParts::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* a = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* b = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Result = cw::JoinResult();
  if (!a || a->GetNumberOfPolys() == 0)
  {
    return 1; // empty in, empty out
  }
  if (!b || b->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "no part B: connect a surface with polygons to input port 1 "
                     "(SetPartBConnection or SetPartBData)");
    return 0;
  }
  cw::JoinParameters p;
  p.LoopA = this->LoopA;
  p.LoopB = this->LoopB;
  p.SmoothingDistance = this->SmoothingDistance;
  p.SmoothingWeight = this->SmoothingWeight;
  p.SmoothingIterations = this->SmoothingIterations;
  try
  {
    this->Result = cw::JoinParts(ToTriangleMesh(a), ToTriangleMesh(b), p);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "cannot join the parts: " << e.what());
    this->Result = cw::JoinResult();
    return 0;
  }
  output->ShallowCopy(ToPolyData(this->Result));
  this->UpdateProgress(1.0);
  return 1;
}
