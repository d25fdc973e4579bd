#include "cwPictureOptions.h"

#include "cwCli.h"
#include "cwLegibility.h"

namespace cwcli
{

void AddPictureOptions(CLI::App* sub, PictureArgs& a)
{
  sub->add_option("--style", a.Style, "plain | illustrative (edge shadows, depth cueing)")
    ->capture_default_str();
  a.LabelsOption = sub->add_option("--labels", a.Labels,
    a.LabelsByDefault
      ? "Label these parts (by name); default: the targets first, then the largest parts"
      : "Label these parts (by name; none given = every visible part)");
  a.LabelsOption->expected(0, -1);
  sub->add_flag("--no-labels", a.NoLabels, "No labels");
  sub->add_flag("--no-antialias", a.NoAntialias, "No anti-aliasing (FXAA) of the picture");
  sub
    ->add_option("--emphasis", a.Emphasis,
      "How targets stand out: auto (own colour when it reads, else a highlight colour, and an "
      "outline) | colour | outline | none")
    ->capture_default_str();
  sub->add_option("--highlight", a.Highlight,
    "Draw every target in this colour (#rrggbb, r,g,b or a name: red, blue, green, magenta, "
    "orange, teal, violet, crimson, yellow)");
  sub->add_option("--cut-colour", a.CutColour,
    "Cut surfaces in this one colour (default: a darker tone of their own part)");
  sub
    ->add_option("--framing", a.Framing,
      "targets (zoom and re-centre on the targets and the cut around them) | model (the "
      "whole model)")
    ->capture_default_str();
}

void SetExposePictureDefaults(PictureArgs& a)
{
  a.Framing = "targets";
  a.LabelsByDefault = true;
  a.CalloutsByDefault = true;
}

void AddExposePictureOptions(CLI::App* sub, PictureArgs& a)
{
  SetExposePictureDefaults(a);
  AddPictureOptions(sub, a);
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
  const bool asked = a.LabelsOption && a.LabelsOption->count() > 0;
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
