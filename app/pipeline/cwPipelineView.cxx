#include "cwPipelineView.h"

#include "cwIllustrationRenderer.h"

namespace cw
{

IllustrationStyle PipelineStyle(const PipelineView& view)
{
  IllustrationStyle style = view.Style == "illustrative" ? IllustrativeStyle() : PlainStyle();
  style.Labels.Enabled = view.Labels;
  style.Labels.FitView = false;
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
  return RenderIllustration(shown, PipelineRenderOptions(view, model), PipelineStyle(view));
}

} // namespace cw
