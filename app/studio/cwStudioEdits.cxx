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

RetypedPart RetypePart(const RigPart& old, const RigPart& rigged)
{
  RetypedPart out;
  out.Part = rigged;
  out.Part.Name = old.Name;
  const PartType t = rigged.Type;
  // A window: a shell's only.
  if (old.HasWindow)
  {
    if (t == PartType::Shell)
    {
      out.Part.HasWindow = true;
      out.Part.Window = old.Window;
      out.Kept.push_back("its window");
    }
    else
    {
      out.Dropped.push_back("its window (only a shell has one)");
    }
  }
  // A frame: a box's mapping, and a shell's optional one.
  if (old.HasFrame && (old.Type == PartType::Box || old.Type == PartType::Shell))
  {
    if (t == PartType::Box || t == PartType::Shell)
    {
      out.Part.HasFrame = true;
      out.Part.Frame = old.Frame;
      out.Kept.push_back("its box frame");
    }
    else
    {
      out.Dropped.push_back(
        std::string("its box frame (a ") + PartTypeName(t) + " is mapped along an axis)");
    }
  }
  if (old.Type == PartType::LongTube && !old.Tube.Points.empty())
  {
    if (t == PartType::LongTube)
    {
      out.Part.Tube = old.Tube;
      out.Kept.push_back("its tube axis");
    }
    else
    {
      out.Dropped.push_back(
        std::string("its tube axis (only a long tube has one; a ") + PartTypeName(t) + " now)");
    }
  }
  if (old.Type == PartType::ShortTube)
  {
    if (t == PartType::ShortTube)
    {
      out.Part.Cylinder = old.Cylinder;
      out.Kept.push_back("its cylinder axis");
    }
    else
    {
      out.Dropped.push_back(std::string("its cylinder axis (only a short tube has one; a ") +
        PartTypeName(t) + " now)");
    }
  }
  return out;
}

} // namespace cw
