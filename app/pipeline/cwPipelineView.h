// The view of a pipeline file as render settings, one translation for the studio and for
// `cutaway pipeline run`, so both draw the same picture from the same file.
#ifndef cwPipelineView_h
#define cwPipelineView_h

#include "cwIllustrationStyle.h"
#include "cwModelRenderer.h"
#include "cwPipeline.h"
#include "cwpipeline_export.h"

namespace cw
{

/// view.style and view.labels as an IllustrationStyle. Labels never zoom the camera
/// (FitView off): the studio's camera must not jump when labels are switched on.
/// view.targets become the emphasised targets; with shown, only those it holds (a hidden
/// target is no target).
CWPIPELINE_EXPORT IllustrationStyle PipelineStyle(
  const PipelineView& view, vtkPartitionedDataSetCollection* shown = nullptr);

/// Size and camera (view.camera, else the model's default camera) as RenderOptions.
CWPIPELINE_EXPORT RenderOptions PipelineRenderOptions(
  const PipelineView& view, vtkPartitionedDataSetCollection* model);

/// Renders the shown parts offscreen as the view says; the default camera frames the whole
/// model (hiding a part does not move the camera). EnsureDisplay() must have succeeded.
CWPIPELINE_EXPORT vtkSmartPointer<vtkImageData> RenderPipelineView(const PipelineView& view,
  vtkPartitionedDataSetCollection* model, vtkPartitionedDataSetCollection* shown);

} // namespace cw

#endif
