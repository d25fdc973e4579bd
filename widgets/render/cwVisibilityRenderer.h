// The pixel measurement of the occlusion graph (Li et al. 2007, section 5.2.1), with VTK:
// cw::VisibilityMeasurement by flat ID-colour renders of a model from one camera. One render
// window and one unlit actor per part are made once; each Render call only toggles which
// actors are drawn, so a visibility layer costs one render. The alone counts draw many parts
// per render: parts whose projected bounding boxes cannot overlap share one.
#ifndef cwVisibilityRenderer_h
#define cwVisibilityRenderer_h

#include "cwCamera.h"
#include "cwOcclusionGraph.h"
#include "cwrender_export.h"

#include <vtkPartitionedDataSetCollection.h>

#include <memory>

namespace cw
{

class CWRENDER_EXPORT VisibilityRenderer : public VisibilityMeasurement
{
public:
  /// EnsureDisplay() must have succeeded. The camera is used as given (no azimuth, the
  /// clipping range reset per render).
  VisibilityRenderer(
    vtkPartitionedDataSetCollection* model, const CameraParameters& camera, int width, int height);
  ~VisibilityRenderer() override;

  int NumberOfParts() const override;
  PartIndexImage Render(const std::vector<int>& parts) override;
  std::vector<long> AlonePixelCounts() override;
  /// Renders made so far.
  int GetRenders() const;

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

/// The occlusion graph of a model from camera at width x height, rendered.
CWRENDER_EXPORT OcclusionGraph ComputeVisibilityGraph(vtkPartitionedDataSetCollection* model,
  const CameraParameters& camera, int width, int height,
  const OcclusionGraphParameters& parameters = {});

} // namespace cw

#endif
