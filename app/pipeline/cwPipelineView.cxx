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
  // Checked when the file was read. "auto" and "outline" outline the targets as `cutaway
  // expose` does: the picture by cw::RenderIllustration, the studio's live view by the same
  // pixels as an overlay (cw::AddOutlineOverlay).
  SetEmphasisFromName(view.Emphasis, style.Emphasis);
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
