// Image regression: compare a render against a baseline PNG the way VTK's own tests do
// (vtkImageDifference, which forgives one-pixel shifts of edges), writing the render and a
// difference image next to the test output when they differ.
#ifndef cwImageCompare_h
#define cwImageCompare_h

#include "cwrender_export.h"

#include <vtkImageData.h>

#include <string>

namespace cw
{

struct CWRENDER_EXPORT ImageComparison
{
  bool Passed = false;
  double Error = -1;   ///< vtkImageDifference's thresholded error (mean per pixel)
  std::string Message; ///< why it failed, and where the images are
};

/// Compares image with baselineDir/name.png. A missing baseline fails (the render is written
/// to outputDir/name.png to be looked at and copied). With the environment variable
/// CUTAWAY_UPDATE_BASELINES=1 the baseline is (re)written instead and the test passes.
CWRENDER_EXPORT ImageComparison CompareWithBaseline(vtkImageData* image,
  const std::string& baselineDir, const std::string& name, const std::string& outputDir,
  double threshold = 0.15);

} // namespace cw

#endif
