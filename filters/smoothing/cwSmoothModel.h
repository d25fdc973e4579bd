// Smoothing of segmentation-derived parts on load (issue 18, clean lines on scanned data), as 3D
// Slicer's model maker smooths the marching-cubes surfaces of a label map: a windowed-sinc
// low-pass filter on the vertex positions (vtkWindowedSincPolyDataFilter; Taubin 1996), which
// removes the voxels' stair steps without shrinking the part. Connectivity and the number of
// points are kept (a closed part stays closed); cell and field data (colour, cut_surface) are
// kept; point normals are dropped (they would be stale; renderers compute their own).
//
// Only uniformly triangulated parts are smoothed (marching cubes, smoothed or decimated:
// the edge lengths' 95th percentile at most 4 x their median, cw::FeatureScale's criterion):
// a CAD tessellation's flat faces and sharp edges are left as they are.
//
// Run it before cutting: a cut cap is made from the smoothed surface, never moved afterwards.
#ifndef cwSmoothModel_h
#define cwSmoothModel_h

#include "cwModel.h"
#include "cwsmoothing_export.h"

namespace cw
{

struct CWSMOOTHING_EXPORT SmoothParameters
{
  /// Windowed-sinc iterations, [1, 500], default 20 (Slicer's segmentation surfaces).
  int Iterations = 20;
  /// Pass band, (0, 2], default 0.01 (Slicer's smoothing factor 0.5: 10^(-4 x 0.5)); smaller
  /// smooths more. Coordinates are normalized first, so it does not depend on the units.
  double PassBand = 0.01;
  /// Also smooth parts that are not uniformly triangulated (CAD tessellations); default off.
  bool AllParts = false;
};

struct CWSMOOTHING_EXPORT SmoothReport
{
  int Smoothed = 0; ///< parts smoothed
  int Skipped = 0;  ///< parts left alone (no polygons, or not uniformly triangulated)
};

/// Whether a mesh is uniformly triangulated (see above); false without polygons.
CWSMOOTHING_EXPORT bool IsUniformlyTriangulated(vtkPolyData* mesh);

/// Smooths the model's parts in place (each part's points replaced, the model and the meshes
/// Modified). Boundary vertices of open parts stay where they are (BoundarySmoothingOff); no
/// feature edges are singled out (FeatureEdgeSmoothingOff: a segmentation's sharp edges are
/// its stair steps); non-manifold vertices are smoothed too, as Slicer does. Throws
/// std::invalid_argument naming the parameter when one is out of range.
CWSMOOTHING_EXPORT SmoothReport SmoothModel(
  vtkPartitionedDataSetCollection* model, const SmoothParameters& parameters = {});

} // namespace cw

#endif
