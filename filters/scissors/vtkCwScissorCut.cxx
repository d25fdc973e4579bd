#include "vtkCwScissorCut.h"

#include "cwIntelligentScissors.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>
#include <exception>

vtkStandardNewMacro(vtkCwScissorCut);

vtkCwScissorCut::vtkCwScissorCut()
{
  this->SetNumberOfOutputPorts(2);
}

void vtkCwScissorCut::SetStroke(const cw::Stroke& stroke)
{
  this->Stroke = stroke;
  this->StrokeSet = true;
  this->Modified();
}

void vtkCwScissorCut::AddOverDrawStroke(const cw::Stroke& stroke)
{
  this->OverDraw.push_back(stroke);
  this->Modified();
}

bool vtkCwScissorCut::SetStrokeJson(const char* json)
{
  if (!json || !*json)
  {
    if (this->StrokeSet)
    {
      this->Stroke = cw::Stroke();
      this->StrokeSet = false;
      this->Modified();
    }
    return true;
  }
  try
  {
    this->SetStroke(cw::ParseStroke(json ? json : "", "stroke JSON"));
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "SetStrokeJson: " << e.what());
    return false;
  }
}

bool vtkCwScissorCut::AddOverDrawStrokeJson(const char* json)
{
  try
  {
    this->AddOverDrawStroke(cw::ParseStroke(json ? json : "", "over-draw stroke JSON"));
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "AddOverDrawStrokeJson: " << e.what());
    return false;
  }
}

const char* vtkCwScissorCut::GetWarning(int i) const
{
  return i >= 0 && i < this->GetNumberOfWarnings() ? this->Warnings[i].c_str() : "";
}

void vtkCwScissorCut::RemoveAllOverDrawStrokes()
{
  if (!this->OverDraw.empty())
  {
    this->OverDraw.clear();
    this->Modified();
  }
}

vtkPolyData* vtkCwScissorCut::GetContourOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int vtkCwScissorCut::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* contour = vtkPolyData::GetData(outputVector, 1);
  this->NumberOfParts = 0;
  this->ContourCost = 0;
  this->Warnings.clear();
  if (!input || !output || !contour)
  {
    vtkErrorMacro(<< "missing input or output polydata");
    return 0;
  }
  output->ShallowCopy(input);
  if (input->GetNumberOfPoints() == 0 || input->GetNumberOfCells() == 0)
  {
    return 1;
  }
  if (!this->StrokeSet)
  {
    vtkErrorMacro(<< "no stroke: call SetStroke() with the stroke drawn on the mesh");
    return 0;
  }

  // Plain arrays for the kernel; every triangle remembers its input cell.
  cw::IndexedMesh mesh;
  const vtkIdType np = input->GetNumberOfPoints();
  mesh.Points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    input->GetPoint(i, mesh.Points[i].data());
  }
  std::vector<vtkIdType> triangleCell;
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkIdType cellId = firstPoly;
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : { input->GetPolys(), input->GetStrips() })
  {
    const bool strips = cells == input->GetStrips();
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c, ++cellId)
    {
      cells->GetCellAtId(c, ids);
      const vtkIdType n = ids->GetNumberOfIds();
      for (vtkIdType k = 2; k < n; ++k)
      {
        std::array<int, 3> t;
        if (strips)
        {
          t = { { static_cast<int>(ids->GetId(k - 2)), static_cast<int>(ids->GetId(k - 1)),
            static_cast<int>(ids->GetId(k)) } };
          if (k % 2 == 1)
          {
            std::swap(t[0], t[1]);
          }
        }
        else
        {
          t = { { static_cast<int>(ids->GetId(0)), static_cast<int>(ids->GetId(k - 1)),
            static_cast<int>(ids->GetId(k)) } };
        }
        mesh.Triangles.push_back(t);
        triangleCell.push_back(cellId);
      }
    }
  }
  if (mesh.Triangles.empty())
  {
    return 1;
  }

  cw::ScissorParameters p;
  p.Alpha = this->Alpha;
  p.Beta = this->Beta;
  p.Gamma = this->Gamma;
  p.Delta = this->Delta;
  p.InvisibleFactor = this->InvisibleFactor;
  p.CentreFactor = this->CentreFactor;
  p.MinimumFactor = this->MinimumFactor;
  p.MergeTolerance = this->MergeTolerance;
  p.DepthTolerance = this->DepthTolerance;
  p.NumberOfThreads = this->NumberOfThreads;
  std::vector<cw::Stroke> strokes{ this->Stroke };
  strokes.insert(strokes.end(), this->OverDraw.begin(), this->OverDraw.end());

  cw::ScissorResult result;
  try
  {
    result = cw::ScissorCut(mesh, strokes, p, this->Mode == LASER);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.9);

  vtkNew<vtkIntArray> part;
  part->SetName("part");
  part->SetNumberOfTuples(input->GetNumberOfCells());
  part->Fill(-1);
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    // A polygon split by the cut keeps the label of its first triangle with area.
    if (result.TriangleParts[t] >= 0 && part->GetValue(triangleCell[t]) < 0)
    {
      part->SetValue(triangleCell[t], result.TriangleParts[t]);
    }
  }
  output->GetCellData()->AddArray(part);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  for (size_t c = 0; c < result.Contours.size(); ++c)
  {
    const auto& chain = result.Contours[c];
    const vtkIdType start = points->GetNumberOfPoints();
    for (const auto& q : chain)
    {
      points->InsertNextPoint(q.data());
    }
    const vtkIdType n = static_cast<vtkIdType>(chain.size());
    lines->InsertNextCell(n + (result.ContourClosed[c] ? 1 : 0));
    for (vtkIdType k = 0; k < n; ++k)
    {
      lines->InsertCellPoint(start + k);
    }
    if (result.ContourClosed[c])
    {
      lines->InsertCellPoint(start);
    }
  }
  contour->SetPoints(points);
  contour->SetLines(lines);

  this->NumberOfParts = result.NumberOfParts;
  this->ContourCost = result.Cost;
  this->Warnings = result.Warnings;
  for (const auto& w : result.Warnings)
  {
    vtkWarningMacro(<< w);
  }
  return 1;
}

cw::IndexedMesh vtkCwScissorCut::ToIndexedMesh(vtkPolyData* mesh)
{
  cw::IndexedMesh m;
  m.Points.resize(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, m.Points[i].data());
  }
  vtkNew<vtkIdList> ids;
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    const bool strips = cells == mesh->GetStrips();
    for (vtkIdType c = 0; c < cells->GetNumberOfCells(); ++c)
    {
      cells->GetCellAtId(c, ids);
      for (vtkIdType k = 2; k < ids->GetNumberOfIds(); ++k)
      {
        std::array<int, 3> t = { { static_cast<int>(ids->GetId(strips ? k - 2 : 0)),
          static_cast<int>(ids->GetId(k - 1)), static_cast<int>(ids->GetId(k)) } };
        if (strips && k % 2 == 1)
        {
          std::swap(t[0], t[1]);
        }
        m.Triangles.push_back(t);
      }
    }
  }
  return m;
}

vtkSmartPointer<vtkPolyData> vtkCwScissorCut::PartMesh(
  const cw::IndexedMesh& mesh, const std::vector<int>& labels, int part)
{
  std::vector<vtkIdType> map(mesh.Points.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  for (size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    if (labels[t] != part)
    {
      continue;
    }
    vtkIdType ids[3];
    for (int c = 0; c < 3; ++c)
    {
      const int v = mesh.Triangles[t][c];
      if (map[v] < 0)
      {
        map[v] = points->InsertNextPoint(mesh.Points[v].data());
      }
      ids[c] = map[v];
    }
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

void vtkCwScissorCut::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Mode: " << (this->Mode == LASER ? "LASER" : "SCISSORS") << "\n";
  os << indent << "Stroke: "
     << (this->StrokeSet ? std::to_string(this->Stroke.Points.size()) + " points, radius " +
              std::to_string(this->Stroke.Radius) + " px"
                         : std::string("(none)"))
     << "\n";
  os << indent << "OverDrawStrokes: " << this->OverDraw.size() << "\n";
  os << indent << "Alpha: " << this->Alpha << "\n";
  os << indent << "Beta: " << this->Beta << "\n";
  os << indent << "Gamma: " << this->Gamma << "\n";
  os << indent << "Delta: " << this->Delta << "\n";
  os << indent << "InvisibleFactor: " << this->InvisibleFactor << "\n";
  os << indent << "CentreFactor: " << this->CentreFactor << "\n";
  os << indent << "MinimumFactor: " << this->MinimumFactor << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "DepthTolerance: " << this->DepthTolerance << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
