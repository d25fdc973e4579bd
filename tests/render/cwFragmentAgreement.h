// Shared by the fragment-agreement tests: both occlusion measurements of a model from one
// camera (the fragment A-buffer and ID renders on llvmpipe), expected to agree.
#ifndef cwFragmentAgreement_h
#define cwFragmentAgreement_h

#include "cwModel.h"
#include "cwModelFragments.h"
#include "cwModelRenderer.h"
#include "cwVisibilityRenderer.h"

#include <vtkNew.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>

namespace cwtest
{

/// Both measurements of model from camera; expects the same graph.
inline void ExpectAgreement(vtkPartitionedDataSetCollection* model,
  const cw::CameraParameters& camera, int width, int height, const std::string& what)
{
  SCOPED_TRACE(what);
  cw::VisibilityRenderer gpu(model, camera, width, height);
  const cw::OcclusionGraph a = cw::ComputeOcclusionGraph(gpu);
  cw::FragmentBufferParameters raster;
  raster.Width = width;
  raster.Height = height;
  cw::FragmentVisibility fragments(cw::ModelRasterMeshes(model), camera, raster);
  const cw::OcclusionGraph b = cw::ComputeOcclusionGraph(fragments);

  EXPECT_EQ(a.Layers, b.Layers);
  std::set<std::pair<int, int>> ea, eb;
  for (const auto& e : a.Edges)
  {
    ea.insert({ e.Occluder, e.Occluded });
  }
  for (const auto& e : b.Edges)
  {
    eb.insert({ e.Occluder, e.Occluded });
  }
  EXPECT_EQ(ea, eb);
  // Pixel counts differ only along silhouettes (the two rasterizers snap vertices
  // to subpixel grids differently): at most 0.5% of a part's pixels, or 3 pixels.
  for (int p = 0; p < a.NumberOfParts(); ++p)
  {
    const double tolA = std::max(3.0, 0.005 * a.AlonePixels[p]);
    EXPECT_NEAR(a.AlonePixels[p], b.AlonePixels[p], tolA) << cw::GetPartName(model, p);
    const double tolV = std::max(3.0, 0.005 * a.VisiblePixels[p]);
    EXPECT_NEAR(a.VisiblePixels[p], b.VisiblePixels[p], tolV) << cw::GetPartName(model, p);
  }
  std::vector<int> all(a.NumberOfParts());
  for (size_t i = 0; i < all.size(); ++i)
  {
    all[i] = static_cast<int>(i);
  }
  const std::vector<int> ia = gpu.Render(all).Ids, ib = fragments.Render(all).Ids;
  ASSERT_EQ(ia.size(), ib.size());
  long same = 0, covered = 0;
  for (size_t k = 0; k < ia.size(); ++k)
  {
    same += ia[k] == ib[k];
    covered += ia[k] >= 0 || ib[k] >= 0;
  }
  ASSERT_GT(covered, 0);
  const long differ = static_cast<long>(ia.size()) - same;
  EXPECT_LE(differ, 0.001 * covered) << differ << " of " << covered << " pixels differ";
  std::printf("%s: %zu layers, %zu edges, %ld of %ld covered pixels differ\n", what.c_str(),
    b.Layers.size(), b.Edges.size(), differ, covered);
}

inline cw::CameraParameters Orbit(vtkPartitionedDataSetCollection* model, double az, double el)
{
  vtkNew<vtkRenderer> renderer;
  return cw::ApplyCamera(renderer, cw::DefaultCamera(model), az, el);
}

} // namespace cwtest

#endif
