#include "vtkCwCutModelFilter.h"

#include "cwAlgorithmRun.h"
#include "cwResourceLimits.h" // cw::CancelFlag

#include <nlohmann/json.hpp>

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkStringArray.h>

#include <Eigen/Core>

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkCwCutModelFilter);

vtkCwCutModelFilter::vtkCwCutModelFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  // What the executive's first ProgressEvent of every run shows.
  cw::ResetProgressTextAtStart(this, "cutting");
  const cw::CutModelOptions defaults; // in one place (cwCutModel.h)
  this->Interactive = defaults.Interactive;
  this->BevelDegrees = defaults.BevelDegrees;
  this->ExactTimeLimit = defaults.ExactTimeLimit;
}

vtkCwCutModelFilter::~vtkCwCutModelFilter() = default;

void vtkCwCutModelFilter::AddCut(const char* part, double u0, double u1)
{
  this->AddCut(part, u0, u1, 0.0, 1.0, 0.0, 1.0);
  this->Cuts.back().HasVW = false;
}

void vtkCwCutModelFilter::AddCut(const char* part, double u0, double u1, double v0, double v1)
{
  this->AddCut(part, u0, u1, v0, v1, 0.0, 1.0);
}

void vtkCwCutModelFilter::AddCut(
  const char* part, double u0, double u1, double v0, double v1, double w0, double w1)
{
  cw::CutRequest cut;
  cut.Part = part ? part : "";
  cut.Range.U0 = u0;
  cut.Range.U1 = u1;
  cut.Range.V0 = v0;
  cut.Range.V1 = v1;
  cut.Range.W0 = w0;
  cut.Range.W1 = w1;
  cut.HasVW = true;
  this->Cuts.push_back(std::move(cut));
  this->Modified();
}

void vtkCwCutModelFilter::RemoveAllCuts()
{
  if (!this->Cuts.empty())
  {
    this->Cuts.clear();
    this->Modified();
  }
}

void vtkCwCutModelFilter::SetCuts(const std::vector<cw::CutRequest>& cuts)
{
  this->Cuts = cuts;
  this->Modified();
}

void vtkCwCutModelFilter::SetRig(const cw::Rig& rig)
{
  this->GivenRig = rig;
  this->Modified();
}

void vtkCwCutModelFilter::ClearRig()
{
  if (this->GivenRig)
  {
    this->GivenRig.reset();
    this->Modified();
  }
}

namespace
{

/// A cut's range: each bound in [0, 1], lower < upper (the CLI's --cut rule); throws
/// CutModelError naming the part.
void CheckRange(const cw::CutRequest& cut)
{
  if (cut.Part.empty())
  {
    throw cw::CutModelError(cut.Part, "a cut names no part");
  }
  if (cut.Volume)
  {
    return; // a window's volume: no range
  }
  const cw::ParameterRange& r = cut.Range;
  const double bounds[3][2] = { { r.U0, r.U1 }, { r.V0, r.V1 }, { r.W0, r.W1 } };
  for (int k = 0; k < 3; ++k)
  {
    if (!(bounds[k][0] >= 0.0 && bounds[k][1] <= 1.0 && bounds[k][0] < bounds[k][1]))
    {
      std::ostringstream text;
      text << "the cut of part '" << cut.Part << "': the "
           << "uvw"[k] << " range must satisfy 0 <= lower < upper <= 1, not [" << bounds[k][0]
           << ", " << bounds[k][1] << "]";
      throw cw::CutModelError(cut.Part, text.str());
    }
  }
}

} // namespace

int vtkCwCutModelFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Cancelled = false;
  this->LastError.clear();
  this->LastException = nullptr;
  this->Result = {};
  auto* model = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  try
  {
    if (!model || model->GetNumberOfPartitionedDataSets() == 0)
    {
      throw std::invalid_argument("the model is empty");
    }
    const std::optional<cw::Rig> rig =
      cw::FilterInputRig(model, this->GivenRig, this->RigJson, "the rig JSON (SetRigJson)");
    if (!rig)
    {
      throw std::invalid_argument("no rig: connect the input to a vtkCwRigFilter (its output "
                                  "carries the rig as field data \"CutawayRig\") or give one "
                                  "with SetRigJson");
    }
    for (const cw::CutRequest& cut : this->Cuts)
    {
      CheckRange(cut);
    }
    cw::CutModelOptions options;
    options.Interactive = this->Interactive;
    options.BevelDegrees = this->BevelDegrees;
    Eigen::Vector3d direction(
      this->ViewDirection[0], this->ViewDirection[1], this->ViewDirection[2]);
    // As given (the bevel normalizes it), so a caller's numbers give its cut bit for bit.
    options.ViewDirection = direction.norm() > 0.0 ? direction : Eigen::Vector3d::UnitZ();
    options.ExactTimeLimit = this->ExactTimeLimit;
    options.Progress = [this](const std::string& step, double fraction)
    {
      this->SetProgressText(step.c_str());
      this->UpdateProgress(std::min(1.0, std::max(0.0, fraction)));
      if (this->GetAbortExecute())
      {
        cw::CancelFlag::Throw("cut");
      }
    };
    this->UpdateProgress(0.0);
    this->Result = cw::CutModel(model, *rig, this->Cuts, options);

    output->ShallowCopy(this->Result.Model);
    nlohmann::json report = { { "cut", this->Result.CutParts }, { "removed", this->Result.Removed },
      { "warnings", this->Result.Warnings } };
    vtkNew<vtkFieldData> fields;
    if (model->GetFieldData())
    {
      fields->ShallowCopy(model->GetFieldData());
    }
    vtkNew<vtkStringArray> json;
    json->SetName("CutawayCut");
    json->InsertNextValue(report.dump());
    fields->RemoveArray("CutawayCut");
    fields->AddArray(json);
    output->SetFieldData(fields);
    this->Result.Model = nullptr; // the output holds it
    this->SetProgressText("cut");
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (...)
  {
    this->Result = {};
    return cw::FailRun(this, { output }, this->Cancelled, this->LastError, this->LastException);
  }
}

void vtkCwCutModelFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Cuts:";
  for (const cw::CutRequest& cut : this->Cuts)
  {
    os << " " << cut.Part << (cut.Volume ? "(window)" : "");
  }
  os << "\n";
  os << indent << "Rig: "
     << (this->GivenRig             ? "given"
            : this->RigJson.empty() ? "from the input"
                                    : "JSON")
     << "\n";
  os << indent << "Interactive: " << (this->Interactive ? "On" : "Off") << "\n";
  os << indent << "BevelDegrees: " << this->BevelDegrees << "\n";
  os << indent << "ViewDirection: " << this->ViewDirection[0] << " " << this->ViewDirection[1]
     << " " << this->ViewDirection[2] << "\n";
  os << indent << "ExactTimeLimit: " << this->ExactTimeLimit << "\n";
  os << indent << "Cancelled: " << (this->Cancelled ? "yes" : "no") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
