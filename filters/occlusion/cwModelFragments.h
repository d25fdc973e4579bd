// The model side of the fragment measurement (cwFragmentBuffer.h): a model's part meshes as
// triangles, the way VTK's polydata mapper draws them (polygons fanned from their first point,
// triangle strips unrolled; vertices and lines cover no area and are left out), and the
// fragment measurement of a model from a camera.
#ifndef cwModelFragments_h
#define cwModelFragments_h

#include "cwFragmentBuffer.h"

#include <vtkPartitionedDataSetCollection.h>

#include <vector>

namespace cw
{

/// Per part (model order) its triangles; an absent or empty part gives an empty mesh.
CWOCCLUSION_EXPORT std::vector<RasterMesh> ModelRasterMeshes(
  vtkPartitionedDataSetCollection* model);

/// The occlusion graph of a model from camera at width x height, from one rasterization.
CWOCCLUSION_EXPORT OcclusionGraph ComputeFragmentGraph(vtkPartitionedDataSetCollection* model,
  const CameraParameters& camera, int width, int height,
  const OcclusionGraphParameters& parameters = {});

} // namespace cw

#endif
