#include "vtkCwOptimalAligner.h"

#include "cwShapeSearchModel.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkMatrix4x4.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <vtkCellData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <exception>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkCwOptimalAligner);

vtkCwOptimalAligner::vtkCwOptimalAligner()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
  this->SetProgressText("aligning"); // what the executive's first ProgressEvent shows
}

void vtkCwOptimalAligner::GetMatrix(vtkMatrix4x4* matrix) const
{
  if (matrix)
  {
    matrix->DeepCopy(this->Result.Matrix.data());
  }
}

void vtkCwOptimalAligner::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Method: " << (this->Method == SSD ? "SSD" : "PCA") << "\n";
  os << indent << "GridSize: " << this->GridSize << "\n";
  os << indent << "Bandwidth: " << this->Bandwidth << "\n";
  os << indent << "AllowMirror: " << this->AllowMirror << "\n";
  os << indent << "Anisotropic: " << this->Anisotropic << "\n";
}

int vtkCwOptimalAligner::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

vtkSmartPointer<vtkPolyData> vtkCwOptimalAligner::TransformPolyData(
  vtkPolyData* mesh, const std::array<double, 16>& m)
{
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->ShallowCopy(mesh);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  const vtkIdType np = mesh->GetNumberOfPoints();
  points->SetNumberOfPoints(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    double y[3];
    for (int r = 0; r < 3; ++r)
    {
      y[r] = m[4 * r] * x[0] + m[4 * r + 1] * x[1] + m[4 * r + 2] * x[2] + m[4 * r + 3];
    }
    points->SetPoint(i, y);
  }
  output->SetPoints(points);
  output->GetPointData()->SetNormals(nullptr);
  output->GetCellData()->SetNormals(nullptr);
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (det < 0 && mesh->GetPolys())
  {
    // A mirror turns the faces inside out unless their vertex order is reversed.
    vtkNew<vtkCellArray> polys;
    auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    std::vector<vtkIdType> ids;
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* cell;
      it->GetCurrentCell(count, cell);
      ids.assign(cell, cell + count);
      std::reverse(ids.begin(), ids.end());
      polys->InsertNextCell(count, ids.data());
    }
    output->SetPolys(polys);
  }
  return output;
}

int vtkCwOptimalAligner::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* source = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* target = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->Result = cw::AlignmentResult();
  if (!source || source->GetNumberOfPolys() == 0)
  {
    return 1; // empty in, empty out
  }
  if (!target || target->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "no target surface: connect one with polygons to input port 1 "
                     "(SetTargetConnection or SetTargetData)");
    return 0;
  }
  if (this->GridSize % 2 != 0)
  {
    vtkErrorMacro(<< "GridSize " << this->GridSize << " is odd; use an even size such as 64");
    return 0;
  }
  cw::AlignmentParameters p;
  p.GridSize = this->GridSize;
  p.Bandwidth = this->Bandwidth;
  p.AllowMirror = this->AllowMirror;
  p.Anisotropic = this->Anisotropic;
  p.Progress = [this](const std::string& step, double fraction)
  {
    this->SetProgressText(step.c_str());
    this->UpdateProgress(0.1 + 0.9 * fraction);
  };
  try
  {
    const cw::SurfaceMesh a = cw::SurfaceFromPolyData(source);
    const cw::SurfaceMesh b = cw::SurfaceFromPolyData(target);
    this->UpdateProgress(0.1);
    this->Result = this->Method == PCA ? cw::AlignPca(a, b, p) : cw::AlignOptimal(a, b, p);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "cannot align: " << e.what()
                  << "; source and target need triangles with non-zero area");
    this->Result = cw::AlignmentResult();
    return 0;
  }
  output->ShallowCopy(TransformPolyData(source, this->Result.Matrix));
  const auto& m = this->Result.Matrix;
  vtkNew<vtkDoubleArray> matrix;
  matrix->SetName("AlignmentMatrix");
  matrix->SetNumberOfValues(16);
  for (int i = 0; i < 16; ++i)
  {
    matrix->SetValue(i, m[i]);
  }
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("AlignmentDistance");
  distance->InsertNextValue(this->Result.Distance);
  vtkNew<vtkIntArray> mirror;
  mirror->SetName("AlignmentMirror");
  mirror->InsertNextValue(this->Result.Mirror ? 1 : 0);
  output->GetFieldData()->AddArray(matrix);
  output->GetFieldData()->AddArray(distance);
  output->GetFieldData()->AddArray(mirror);
  this->UpdateProgress(1.0);
  return 1;
}
