#include "cwPictureOptions.h"

#include "cwLegibility.h"
#include "cwRequest.h"

namespace cwcli
{

void SetExposePictureDefaults(PictureArgs& a)
{
  a.Framing = "targets";
  a.LabelsByDefault = true;
  a.CalloutsByDefault = true;
}

std::string PictureKey(const PictureArgs& a)
{
  return a.Style + " " + a.Emphasis + " " + a.Highlight + " " + a.CutColour + " " + a.Framing +
    (a.NoLabels ? " no-labels" : "");
}

cw::IllustrationStyle MakePictureStyle(const PictureArgs& a, vtkPartitionedDataSetCollection* model,
  const std::string& modelPath, const std::vector<std::string>& targets)
{
  cw::IllustrationStyle style;
  if (!cw::StyleFromName(a.Style, style))
  {
    throw UsageError("--style must be plain or illustrative, not '" + a.Style + "'");
  }
  if (a.Framing == "targets")
  {
    style.Framing.Mode = cw::FramingStyle::FramingMode::Targets;
  }
  else if (a.Framing != "model")
  {
    throw UsageError("--framing must be targets or model, not '" + a.Framing + "'");
  }
  style.Emphasis.Targets = targets;
  style.Antialias = !a.NoAntialias;
  style.Callouts.Enabled = a.CalloutsByDefault && !targets.empty();
  if (!cw::SetEmphasisFromName(a.Emphasis, style.Emphasis))
  {
    throw UsageError("--emphasis must be auto, colour, outline or none, not '" + a.Emphasis + "'");
  }
  auto colour = [](const char* option, const std::string& text)
  {
    cw::Rgb c;
    if (!cw::ParseColor(text, c))
    {
      throw UsageError(std::string(option) + ": cannot read the colour '" + text +
        "' (#rrggbb, r,g,b or a colour name)");
    }
    return c;
  };
  if (!a.Highlight.empty())
  {
    style.Emphasis.Highlight = cw::EmphasisStyle::HighlightMode::Fixed;
    style.Emphasis.HighlightColor = colour("--highlight", a.Highlight);
  }
  if (!a.CutColour.empty())
  {
    style.Emphasis.CutSurfaces = cw::EmphasisStyle::CutSurfaceMode::Fixed;
    style.Emphasis.CutSurfaceColor = colour("--cut-colour", a.CutColour);
  }
  const bool asked = a.LabelsAsked;
  if (asked && a.NoLabels)
  {
    throw UsageError("--labels and --no-labels cannot go together");
  }
  style.Labels.Enabled = !a.NoLabels && (asked || (a.LabelsByDefault && !targets.empty()));
  for (const std::string& name : a.Labels)
  {
    if (name.empty())
    {
      continue; // a bare --labels
    }
    const std::string id = PartIdentifier(model, name, "--labels");
    if (cw::FindPart(model, id) < 0)
    {
      throw UsageError("--labels: no part named '" + name + "' in " + modelPath);
    }
    style.Labels.Parts.push_back(id);
  }
  style.Labels.Emphasized = targets;
  if (style.Labels.Enabled && a.LabelsByDefault && style.Labels.Parts.empty())
  {
    // The default of expose: the targets first, then a few of the largest visible parts.
    style.Labels.MaximumContextLabels = 6;
  }
  if (style.Labels.Enabled && style.Framing.Mode == cw::FramingStyle::FramingMode::Targets)
  {
    style.Labels.BackgroundOpacity = 0.8; // labels may sit over the context
  }
  return style;
}

} // namespace cwcli
