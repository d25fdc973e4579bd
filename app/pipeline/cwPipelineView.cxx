#include "cwPipelineView.h"

#include "cwIllustrationRenderer.h"

namespace cw
{

IllustrationStyle PipelineStyle(const PipelineView& view, vtkPartitionedDataSetCollection* shown)
{
  IllustrationStyle style = view.Style == "illustrative" ? IllustrativeStyle() : PlainStyle();
  style.Labels.Enabled = view.Labels;
  style.Labels.FitView = false;
  for (const std::string& t : view.Targets)
  {
    if (!shown || FindPart(shown, t) >= 0)
    {
      style.Emphasis.Targets.push_back(t);
    }
  }
  SetEmphasisFromName(view.Emphasis, style.Emphasis); // checked when the file was read
  // A pipeline's picture is the studio's view, whose live renderer draws no outline (the outline
  // is drawn on a picture read back, cw::RenderIllustration): "auto" and "outline" colour as
  // they do in `cutaway expose`, without it.
  style.Emphasis.Outline = false;
  if (view.Highlight)
  {
    style.Emphasis.Highlight = EmphasisStyle::HighlightMode::Fixed;
    style.Emphasis.HighlightColor = *view.Highlight;
  }
  if (view.CutColor)
  {
    style.Emphasis.CutSurfaces = EmphasisStyle::CutSurfaceMode::Fixed;
    style.Emphasis.CutSurfaceColor = *view.CutColor;
  }
  return style;
}

RenderOptions PipelineRenderOptions(
  const PipelineView& view, vtkPartitionedDataSetCollection* model)
{
  RenderOptions o;
  o.Width = view.Width;
  o.Height = view.Height;
  o.Camera = view.Camera ? *view.Camera : DefaultCamera(model);
  return o;
}

vtkSmartPointer<vtkImageData> RenderPipelineView(const PipelineView& view,
  vtkPartitionedDataSetCollection* model, vtkPartitionedDataSetCollection* shown)
{
  return RenderIllustration(shown, PipelineRenderOptions(view, model), PipelineStyle(view, shown));
}

} // namespace cw
