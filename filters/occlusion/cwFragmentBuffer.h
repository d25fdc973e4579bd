// The occlusion graph's measurement in one software rasterization (Li et al. 2007, section
// 5.2.1, computed without the repeated rendering): every part is rasterized once from the
// view, and each pixel keeps, per part, that part's nearest depth there (an A-buffer of
// (part, depth) fragments, at most one per part per pixel, nearest first). Everything the
// repeated rendering measures follows from it exactly:
//  - a part's pixels drawn alone = the pixels where it has a fragment;
//  - the part shown at a pixel when only a set S is drawn = the nearest fragment whose part
//    is in S (what a depth-tested render of S shows);
// so cw::ComputeOcclusionGraph runs on it unchanged (FragmentVisibility is a
// VisibilityMeasurement whose Render is a look-up), every layer and every edge included.
//
// The rasterizer follows OpenGL's: VTK's camera matrices (vtkCamera: view transform from
// position, focal point and orthogonalized view up; vertical view angle; aspect width /
// height), samples at pixel centres, rows from the bottom, the top-left fill rule (a pixel
// centre on an edge shared by two triangles belongs to exactly one), depth interpolated
// perspective-correctly (1/w is affine in screen space), no back-face culling, triangles
// clipped at a near plane 0.001 of the model's far extent (VTK's ResetCameraClippingRange
// clamp for 24-bit depth). Rows are split into bands rasterized by std::thread workers.
// VTK-free.
#ifndef cwFragmentBuffer_h
#define cwFragmentBuffer_h

#include "cwCamera.h"
#include "cwOcclusionGraph.h"
#include "cwocclusion_export.h"

#include <array>
#include <vector>

namespace cw
{

/// One part as triangles (indices into Points). An empty mesh covers no pixel.
struct CWOCCLUSION_EXPORT RasterMesh
{
  std::vector<std::array<double, 3>> Points;
  std::vector<std::array<int, 3>> Triangles;
};

struct CWOCCLUSION_EXPORT FragmentBufferParameters
{
  int Width = 512;  ///< pixels; range >= 1
  int Height = 512; ///< pixels; range >= 1
  /// Worker threads; 0 = std::thread::hardware_concurrency(). Range >= 0.
  int Threads = 0;
  /// Polled per part projected and per part (and every 8192 triangles) rasterized in each band;
  /// when set, the constructor throws cw::Cancelled("fragments cancelled") after the workers
  /// stop. Null (default): cw::GlobalCancel() (the CLI's Ctrl-C).
  const CancelFlag* Cancel = nullptr;
};

/// The A-buffer of one view: per pixel (row-major from the bottom-left) the parts covering it,
/// nearest first, each with its nearest view depth there (distance along the view direction).
class CWOCCLUSION_EXPORT FragmentBuffer
{
public:
  FragmentBuffer() = default;
  FragmentBuffer(const std::vector<RasterMesh>& parts, const CameraParameters& camera,
    const FragmentBufferParameters& parameters = {});

  int Width() const { return this->W; }
  int Height() const { return this->H; }
  int NumberOfParts() const { return this->Parts; }
  /// Fragments of pixel k: [Begin(k), End(k)) into FragmentPart / FragmentDepth.
  size_t Begin(size_t k) const { return this->Offsets[k]; }
  size_t End(size_t k) const { return this->Offsets[k + 1]; }
  const std::vector<int>& FragmentPart() const { return this->PartOf; }
  const std::vector<float>& FragmentDepth() const { return this->Depth; }
  size_t NumberOfFragments() const { return this->PartOf.size(); }

  /// Per pixel the nearest part among those with drawn[part] != 0 (-1 = none): the ID render
  /// of that set.
  PartIndexImage Render(const std::vector<char>& drawn) const;
  /// Pixels each part covers (its pixels drawn alone).
  std::vector<long> CoveredPixels() const;

private:
  int W = 0, H = 0, Parts = 0;
  std::vector<size_t> Offsets; ///< W * H + 1
  std::vector<int> PartOf;
  std::vector<float> Depth;
};

/// cw::VisibilityMeasurement on a FragmentBuffer: the quantities of the repeated ID renders
/// (cwVisibilityRenderer.h) from one rasterization.
class CWOCCLUSION_EXPORT FragmentVisibility : public VisibilityMeasurement
{
public:
  explicit FragmentVisibility(FragmentBuffer buffer);
  FragmentVisibility(const std::vector<RasterMesh>& parts, const CameraParameters& camera,
    const FragmentBufferParameters& parameters = {});

  int NumberOfParts() const override;
  PartIndexImage Render(const std::vector<int>& parts) override;
  std::vector<long> AlonePixelCounts() override;
  const FragmentBuffer& Buffer() const { return this->B; }

private:
  FragmentBuffer B;
};

} // namespace cw

#endif
