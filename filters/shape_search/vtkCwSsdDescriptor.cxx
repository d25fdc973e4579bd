#include "vtkCwSsdDescriptor.h"

#include "cwShapeSearchModel.h"

#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPolyData.h>
#include <vtkTable.h>

#include <cmath>
#include <exception>
#include <string>

vtkStandardNewMacro(vtkCwSsdDescriptor);

vtkCwSsdDescriptor::vtkCwSsdDescriptor()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

void vtkCwSsdDescriptor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "GridSize: " << this->GridSize << "\n";
  os << indent << "Weight: " << this->Weight << "\n";
  os << indent << "TwiceRmsRadius: " << this->TwiceRmsRadius << "\n";
  os << indent << "SelectionArrayName: " << this->SelectionArrayName << "\n";
}

namespace
{
/// The descriptor held in an output table, or a description of what is wrong with it.
bool TableToDescriptor(vtkTable* table, cw::SsdDescriptor& d, std::string& problem)
{
  if (!table)
  {
    problem = "no table";
    return false;
  }
  auto* r = vtkFloatArray::SafeDownCast(table->GetColumnByName("R"));
  auto* e = vtkFloatArray::SafeDownCast(table->GetColumnByName("E"));
  if (!r || !e)
  {
    problem = "no float columns R and E (not a vtkCwSsdDescriptor output, or an empty one)";
    return false;
  }
  const vtkIdType size = r->GetNumberOfValues();
  const long half = std::lround(std::cbrt(static_cast<double>(size) / 8.0));
  if (size == 0 || e->GetNumberOfValues() != size || 8 * half * half * half != size)
  {
    problem = "columns R and E of " + std::to_string(size) + " and " +
      std::to_string(e->GetNumberOfValues()) + " values, not 8 (GridSize/2)^3 each";
    return false;
  }
  d.GridSize = static_cast<int>(2 * half);
  d.R.assign(r->GetPointer(0), r->GetPointer(0) + size);
  d.E.assign(e->GetPointer(0), e->GetPointer(0) + size);
  return true;
}
} // namespace

double vtkCwSsdDescriptor::ComputeDistance(vtkTable* a, vtkTable* b)
{
  cw::SsdDescriptor da, db;
  std::string problem;
  if (!TableToDescriptor(a, da, problem))
  {
    vtkErrorMacro(<< "ComputeDistance: first table: " << problem);
    return -1.0;
  }
  if (!TableToDescriptor(b, db, problem))
  {
    vtkErrorMacro(<< "ComputeDistance: second table: " << problem);
    return -1.0;
  }
  if (da.GridSize != db.GridSize)
  {
    vtkErrorMacro(<< "ComputeDistance: descriptors of grid " << da.GridSize << " and "
                  << db.GridSize << "; compute both with the same GridSize");
    return -1.0;
  }
  return cw::SsdDistance(da, db).Distance;
}

int vtkCwSsdDescriptor::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkCwSsdDescriptor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  this->Descriptor = cw::SsdDescriptor();
  if (!input || input->GetNumberOfPolys() == 0)
  {
    return 1; // empty in, empty out
  }
  if (this->GridSize % 2 != 0)
  {
    vtkErrorMacro(<< "GridSize " << this->GridSize << " is odd; use an even size such as 64");
    return 0;
  }
  if (this->TwiceRmsRadius > this->GridSize)
  {
    vtkErrorMacro(<< "TwiceRmsRadius " << this->TwiceRmsRadius << " exceeds GridSize "
                  << this->GridSize << "; the model would not fit the grid");
    return 0;
  }
  cw::SsdParameters p;
  p.GridSize = this->GridSize;
  p.Weight = this->Weight;
  p.TwiceRmsRadius = this->TwiceRmsRadius;
  cw::SsdNormalization normalization;
  try
  {
    const cw::SurfaceMesh mesh = cw::SurfaceFromPolyData(
      input, this->SelectionArrayName.empty() ? nullptr : this->SelectionArrayName.c_str());
    this->UpdateProgress(0.1);
    normalization = cw::ComputeSsdNormalization(mesh, p);
    const cw::SsdRasterization raster = cw::RasterizeSurface(mesh, normalization, p);
    this->UpdateProgress(0.4);
    this->Descriptor = cw::ComputeSsdDescriptor(raster, p.Weight);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "cannot compute the SSD descriptor: " << e.what()
                  << "; the input needs triangles with non-zero area");
    this->Descriptor = cw::SsdDescriptor();
    return 0;
  }
  vtkNew<vtkFloatArray> r;
  r->SetName("R");
  r->SetNumberOfValues(static_cast<vtkIdType>(this->Descriptor.R.size()));
  std::copy(this->Descriptor.R.begin(), this->Descriptor.R.end(), r->GetPointer(0));
  vtkNew<vtkFloatArray> e;
  e->SetName("E");
  e->SetNumberOfValues(static_cast<vtkIdType>(this->Descriptor.E.size()));
  std::copy(this->Descriptor.E.begin(), this->Descriptor.E.end(), e->GetPointer(0));
  output->AddColumn(r);
  output->AddColumn(e);
  vtkNew<vtkDoubleArray> m;
  m->SetName("SsdNormalization");
  m->SetNumberOfValues(16);
  for (int i = 0; i < 3; ++i)
  {
    double t = 0.5 * this->GridSize;
    for (int j = 0; j < 3; ++j)
    {
      const double a = normalization.Scale * normalization.Axes[3 * i + j];
      m->SetValue(4 * i + j, a);
      t -= a * normalization.Center[j];
    }
    m->SetValue(4 * i + 3, t);
  }
  m->SetValue(12, 0.0);
  m->SetValue(13, 0.0);
  m->SetValue(14, 0.0);
  m->SetValue(15, 1.0);
  output->GetFieldData()->AddArray(m);
  this->UpdateProgress(1.0);
  return 1;
}
