// View rays of a model for the inset solver (cwInsetSolver.h): the rays of a camera through
// a grid of pixels (or chosen pixels), each with every crossing of every part, from one
// vtkOBBTree over the whole model built once and reused for every view. The rays match the
// pixels of cw::RenderModel with the same camera and size (VTK's vertical view angle, pixel
// centres, rows from the bottom).
#ifndef cwViewRays_h
#define cwViewRays_h

#include "cwCamera.h"
#include "cwInsetSolver.h"
#include "cwinset_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <utility>
#include <vector>

namespace cw
{
class CancelFlag; // cwResourceLimits.h

class CWINSET_EXPORT ModelRayCaster
{
public:
  explicit ModelRayCaster(vtkPartitionedDataSetCollection* model);
  ~ModelRayCaster();
  ModelRayCaster(const ModelRayCaster&) = delete;
  ModelRayCaster& operator=(const ModelRayCaster&) = delete;

  /// Rays through every stride-th pixel (x, y multiples of stride, offset stride / 2) of a
  /// width x height image; stride >= 1. cancel: polled every 4096 triangles; when set, throws
  /// cw::Cancelled("view rays cancelled"); null: cw::GlobalCancel().
  std::vector<ViewRay> CastGrid(const CameraParameters& camera, int width, int height, int stride,
    const CancelFlag* cancel = nullptr) const;
  /// Rays through the given pixels (x, y); spacing as for a grid of stride 1.
  std::vector<ViewRay> CastPixels(const CameraParameters& camera, int width, int height,
    const std::vector<std::pair<int, int>>& pixels, const CancelFlag* cancel = nullptr) const;

private:
  struct Internals;
  std::unique_ptr<Internals> I;
};

} // namespace cw

#endif
