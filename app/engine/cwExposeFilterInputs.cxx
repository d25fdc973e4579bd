#include "cwExposeFilterInputs.h"

#include "cwDisplay.h"
#include "cwModel.h"

#include <vtkAlgorithm.h>

#include <algorithm>
#include <memory>

namespace cwcli
{

ExposeInputs ReadExposeInputs(vtkPartitionedDataSetCollection* model,
  const std::optional<cw::Rig>& given, const std::string& rigJson,
  const std::vector<std::string>& targets)
{
  if (!model)
  {
    throw ExposeInputError("the input is not a model (a vtkPartitionedDataSetCollection)");
  }
  if (cw::GetNumberOfParts(model) == 0)
  {
    throw ExposeInputError("the model is empty: it has no parts to expose");
  }
  ExposeInputs in;
  std::optional<cw::Rig> rig = cw::FilterInputRig(model, given, rigJson, "the rig (SetRigJson)");
  if (!rig)
  {
    throw ExposeInputError("no rig: connect the input to a vtkCwRigFilter (its output carries "
                           "the rig as field data \"CutawayRig\") or give one with SetRigJson");
  }
  in.Rig = std::move(*rig);
  for (const cw::RigPart& p : in.Rig.Parts)
  {
    if (cw::FindPart(model, p.Name) < 0)
    {
      throw ExposeInputError(
        "the rig names a part the model does not have: '" + p.Name + "' (a rig of another model?)");
    }
  }
  if (targets.empty())
  {
    throw ExposeInputError("no targets: give the parts to expose with AddTarget or SetTargets");
  }
  for (const std::string& t : targets)
  {
    const int k = cw::FindPart(model, t);
    if (k < 0)
    {
      throw ExposeInputError("no part named '" + t +
        "' to expose: a target must be a part's name (vtkCompositeDataSet::NAME())");
    }
    in.Targets.push_back(k);
  }
  return in;
}

void RequireDisplay()
{
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    throw ExposeInputError("RenderedMeasurement needs an X display: " + why);
  }
}

std::function<void(const std::string&, double)> AlgorithmProgress(
  vtkAlgorithm* algorithm, const char* what, double scale)
{
  auto last = std::make_shared<double>(0.0);
  return [algorithm, what, scale, last](const std::string& step, double fraction)
  {
    if (fraction >= 0.0)
    {
      *last = std::max(*last, std::min(1.0, fraction / scale));
    }
    algorithm->SetProgressText(step.c_str());
    algorithm->UpdateProgress(*last);
    if (algorithm->GetAbortExecute())
    {
      cw::CancelFlag::Throw(what);
    }
  };
}

} // namespace cwcli
