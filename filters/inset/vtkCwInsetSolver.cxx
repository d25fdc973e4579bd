#include "vtkCwInsetSolver.h"

#include "cwModel.h"
#include "cwViewRays.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>

#include <exception>
#include <map>

vtkStandardNewMacro(vtkCwInsetSolver);

vtkCwInsetSolver::vtkCwInsetSolver() = default;

void vtkCwInsetSolver::SetRig(const cw::Rig& rig)
{
  this->Rig = rig;
  this->HasRig = true;
  this->Modified();
}

void vtkCwInsetSolver::SetCamera(const cw::CameraParameters& camera)
{
  this->Camera = camera;
  this->Modified();
}

void vtkCwInsetSolver::SetOcclusionGraph(const cw::OcclusionGraph& graph)
{
  this->Graph = graph;
  this->Modified();
}

void vtkCwInsetSolver::SetTargets(const std::vector<std::string>& targets)
{
  this->Targets = targets;
  this->Modified();
}

bool vtkCwInsetSolver::SetRigJson(const char* json)
{
  try
  {
    this->SetRig(cw::ParseRig(json ? json : "", "rig JSON"));
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "SetRigJson: " << e.what());
    return false;
  }
}

bool vtkCwInsetSolver::SetCameraJson(const char* json)
{
  try
  {
    this->SetCamera(cw::ParseCamera(json ? json : "", "camera JSON"));
    return true;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "SetCameraJson: " << e.what());
    return false;
  }
}

void vtkCwInsetSolver::SetCamera(
  const double position[3], const double focalPoint[3], const double viewUp[3], double viewAngle)
{
  cw::CameraParameters camera;
  for (int i = 0; i < 3; ++i)
  {
    camera.Position[i] = position[i];
    camera.FocalPoint[i] = focalPoint[i];
    camera.ViewUp[i] = viewUp[i];
  }
  camera.ViewAngle = viewAngle;
  this->SetCamera(camera);
}

void vtkCwInsetSolver::AddTarget(const char* name)
{
  this->Targets.emplace_back(name ? name : "");
  this->Modified();
}

void vtkCwInsetSolver::RemoveAllTargets()
{
  if (!this->Targets.empty())
  {
    this->Targets.clear();
    this->Modified();
  }
}

void vtkCwInsetSolver::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rig: " << (this->HasRig ? this->Rig.Parts.size() : 0) << " parts\n";
  os << indent << "Camera position: " << this->Camera.Position[0] << " " << this->Camera.Position[1]
     << " " << this->Camera.Position[2] << "\n";
  os << indent << "OcclusionGraph: " << this->Graph.Layers.size() << " layers, "
     << this->Graph.Edges.size() << " edges\n";
  os << indent << "Targets:";
  for (const auto& t : this->Targets)
  {
    os << " " << t;
  }
  os << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "RayStride: " << this->RayStride << "\n";
  os << indent << "InsetFraction: " << this->InsetFraction << "\n";
  os << indent << "LooseVolumeFraction: " << this->LooseVolumeFraction << "\n";
}

int vtkCwInsetSolver::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  auto* input = vtkPartitionedDataSetCollection::GetData(inputVector[0]);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector);
  this->Solution = {};
  this->Result = {};
  if (!input || !output)
  {
    return 0;
  }
  const unsigned int n = cw::GetNumberOfParts(input);
  if (n == 0)
  {
    output->Initialize();
    return 1;
  }
  if (!this->HasRig)
  {
    vtkErrorMacro(<< "no rig; call SetRig with the model's rig (cutaway rig writes one)");
    return 0;
  }
  if (this->Targets.empty())
  {
    vtkErrorMacro(<< "no targets; SetTargets with at least one part name");
    return 0;
  }
  try
  {
    std::map<std::string, const cw::RigPart*> byName;
    for (const auto& p : this->Rig.Parts)
    {
      byName[p.Name] = &p;
    }
    cw::InsetProblem problem;
    problem.Parameters.InsetFraction = this->InsetFraction;
    for (unsigned int i = 0; i < n; ++i)
    {
      auto it = byName.find(cw::GetPartName(input, i));
      problem.Mappings.push_back(it == byName.end() ? cw::PartMapping{}
          : it->second->HasWindow                   ? cw::PartMapping(*it->second,
                                                        cw::CachedRigWindow(*it->second, cw::GetPartMesh(input, i)))
                                                    : cw::PartMapping(*it->second));
    }
    std::vector<int> targets;
    for (const auto& t : this->Targets)
    {
      const int k = cw::FindPart(input, t);
      if (k < 0)
      {
        vtkErrorMacro(<< "no part named '" << t << "' in the input model");
        return 0;
      }
      targets.push_back(k);
    }
    if (this->Graph.NumberOfParts() == static_cast<int>(n))
    {
      problem.Graph = this->Graph;
    }
    else if (this->Graph.NumberOfParts() != 0)
    {
      vtkErrorMacro(<< "the occlusion graph has " << this->Graph.NumberOfParts()
                    << " parts, the model " << n << "; compute it for this model");
      return 0;
    }
    this->UpdateProgress(0.1);
    cw::ModelRayCaster caster(input);
    problem.Rays = caster.CastGrid(this->Camera, this->Width, this->Height, this->RayStride);
    this->UpdateProgress(0.4);
    if (this->GetAbortExecute())
    {
      return 0;
    }
    this->Solution = cw::SolveAutomaticCutaway(problem, targets);
    this->UpdateProgress(0.5);
    cw::CutawayModelParameters cp;
    cp.LooseVolumeFraction = this->LooseVolumeFraction;
    this->Result = cw::ApplyCutaway(input, problem.Mappings, this->Solution.Final, targets, cp);
    output->ShallowCopy(this->Result.Model);
    this->UpdateProgress(1.0);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "automatic cutaway failed: " << e.what());
    return 0;
  }
  return 1;
}
