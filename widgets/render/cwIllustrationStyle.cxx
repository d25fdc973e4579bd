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
