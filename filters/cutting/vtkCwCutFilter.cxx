#include "vtkCwCutFilter.h"
#include "cwCappedCut.h"

#include "cwCut.h"
#include "cwCuttingVolumeData.h"
#include "cwInteractiveCut.h"
#include "cwRigModel.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>

vtkStandardNewMacro(vtkCwCutFilter);

vtkCwCutFilter::vtkCwCutFilter()
{
  this->SetNumberOfInputPorts(2);
}

vtkCwCutFilter::~vtkCwCutFilter() = default;

int vtkCwCutFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  (void)port;
  return 1;
}

void vtkCwCutFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "WindingThreshold: " << this->WindingThreshold << "\n";
  os << indent << "Method: "
     << (this->Method == Exact            ? "Exact"
            : this->Method == Interactive ? "Interactive"
                                          : "ExactElseInteractive")
     << "\n";
  os << indent << "TimeLimit: " << this->TimeLimit << "\n";
}

int vtkCwCutFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* part = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* volume = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!part || !output)
  {
    vtkErrorMacro(<< "missing part or output polydata; connect a vtkPolyData part to port 0");
    return 0;
  }
  output->Initialize();
  if (part->GetNumberOfPoints() == 0 || part->GetNumberOfPolys() + part->GetNumberOfStrips() == 0)
  {
    return 1;
  }
  if (!volume || volume->GetNumberOfPolys() == 0)
  {
    vtkErrorMacro(<< "no cutting volume; connect a closed vtkPolyData with "
                     "SetCuttingVolumeConnection");
    return 0;
  }
  cw::CutParameters parameters;
  parameters.WindingThreshold = this->WindingThreshold;
  parameters.TimeLimit = this->TimeLimit;
  parameters.Abort = [this]() { return this->GetAbortExecute() != 0; };
  parameters.Cancel = this->CancelFlag;
  this->Cancelled = false;
  this->Fallback.clear();
  cw::CutResult cut;
  try
  {
    if (this->Method == ExactElseInteractive)
    {
      // The interactive cutter (its winding-number hierarchy) is made only when the exact cut
      // fails, unless an interactive run already made it for this part.
      const bool cached =
        this->Cutter && this->CutterPart == part && this->CutterTime == part->GetMTime();
      cut = cw::CutPartCapped(cw::ToTriangleMesh(part), cw::CuttingVolumeFromPolyData(volume),
        parameters, &this->Fallback, cached ? this->Cutter.get() : nullptr);
    }
    else if (this->Method == Interactive)
    {
      const cw::CuttingVolume cells = cw::CuttingVolumeFromPolyData(volume);
      if (cells.Cells.empty())
      {
        vtkErrorMacro(<< "the interactive cut needs the cutting volume's convex cells (make it "
                         "with cw::CuttingVolumeToPolyData) or a convex volume; use "
                         "SetMethodToExact for other volumes");
        return 0;
      }
      if (!this->Cutter || this->CutterPart != part || this->CutterTime != part->GetMTime())
      {
        this->Cutter = std::make_unique<cw::InteractiveCutter>(cw::ToTriangleMesh(part));
        this->CutterPart = part;
        this->CutterTime = part->GetMTime();
      }
      cut = this->Cutter->Cut(cells, parameters);
    }
    else
    {
      cut = cw::CutPart(cw::ToTriangleMesh(part), cw::ToTriangleMesh(volume), parameters);
    }
  }
  catch (const cw::Cancelled& e)
  {
    // Not thrown through the VTK executive; the caller sees GetCancelled().
    this->Cancelled = true;
    vtkErrorMacro(<< e.what());
    return 0;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "the cut failed: " << e.what());
    return 0;
  }
  if (!cut.Ok)
  {
    vtkErrorMacro(<< "the cut failed: " << cut.Error);
    return 0;
  }
  this->UpdateProgress(0.9);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(cut.Mesh.Points.size()));
  for (size_t i = 0; i < cut.Mesh.Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), cut.Mesh.Points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("cut_surface");
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (size_t i = 0; i < cut.Mesh.Triangles.size(); ++i)
  {
    const auto& t = cut.Mesh.Triangles[i];
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
    flags->InsertNextValue(cut.CutSurface[i]);
    const Eigen::Vector3d& a = cut.Mesh.Points[t[0]];
    Eigen::Vector3d n = (cut.Mesh.Points[t[1]] - a).cross(cut.Mesh.Points[t[2]] - a);
    if (n.norm() > 0)
    {
      n.normalize();
    }
    normals->InsertNextTuple(n.data());
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(flags);
  output->GetCellData()->SetNormals(normals);
  return 1;
}
