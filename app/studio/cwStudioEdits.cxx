#include "cwStudioEdits.h"

#include <algorithm>

namespace cw
{

std::vector<int> BevelSteps(
  const std::vector<PipelineStep>& steps, const std::vector<std::string>& selected)
{
  std::vector<int> out;
  for (size_t s = 0; s < steps.size(); ++s)
  {
    const PipelineStep& step = steps[s];
    if (step.Type != "cut")
    {
      continue;
    }
    const bool cutsSelected = selected.empty() || step.Parts.empty() ||
      std::any_of(step.Parts.begin(), step.Parts.end(),
        [&selected](const std::string& p)
        { return std::find(selected.begin(), selected.end(), p) != selected.end(); });
    if (cutsSelected)
    {
      out.push_back(int(s));
    }
  }
  return out;
}

int SetBevel(std::vector<PipelineStep>& steps, const std::vector<int>& which, double degrees,
  const std::array<double, 3>& view)
{
  int changed = 0;
  for (const int s : which)
  {
    if (s < 0 || size_t(s) >= steps.size())
    {
      continue;
    }
    PipelineStep& step = steps[size_t(s)];
    const PipelineStep before = step;
    step.Parameters["bevel"] = PipelineValue::FromNumber(degrees);
    step.Parameters["bevel_view"] = PipelineValue::FromVector(view);
    changed += step == before ? 0 : 1;
  }
  return changed;
}

} // namespace cw
