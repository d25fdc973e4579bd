#include "cwIllustrationStyle.h"

namespace cw
{

IllustrationStyle PlainStyle()
{
  IllustrationStyle s;
  s.Illustrative = false;
  s.EdgeShadows.Enabled = false;
  s.EdgeShading.Enabled = false;
  s.DepthCue.Lines = false;
  s.DepthCue.Fade = false;
  s.Emphasis.Enabled = false;
  return s;
}

IllustrationStyle IllustrativeStyle()
{
  return IllustrationStyle();
}

IllustrationStyle NoEffectsStyle()
{
  IllustrationStyle s = PlainStyle();
  s.Illustrative = true;
  return s;
}

bool SetEmphasisFromName(const std::string& name, EmphasisStyle& e)
{
  if (name == "auto")
  {
    e.Enabled = true;
    e.Outline = true;
    e.Highlight = EmphasisStyle::HighlightMode::Auto;
  }
  else if (name == "colour" || name == "color")
  {
    e.Enabled = true;
    e.Outline = false;
    e.Highlight = EmphasisStyle::HighlightMode::Auto;
  }
  else if (name == "outline")
  {
    e.Enabled = true;
    e.Outline = true;
    e.Highlight = EmphasisStyle::HighlightMode::Own;
  }
  else if (name == "none")
  {
    e.Enabled = false;
    e.Outline = false;
  }
  else
  {
    return false;
  }
  return true;
}

bool StyleFromName(const std::string& name, IllustrationStyle& style)
{
  if (name == "plain")
  {
    style = PlainStyle();
    return true;
  }
  if (name == "illustrative")
  {
    style = IllustrativeStyle();
    return true;
  }
  return false;
}

} // namespace cw
