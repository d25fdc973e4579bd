#include "cwImageCompare.h"

#include "cwModelRenderer.h"

#include <vtkImageDifference.h>
#include <vtkNew.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;

namespace cw
{

ImageComparison CompareWithBaseline(vtkImageData* image, const std::string& baselineDir,
  const std::string& name, const std::string& outputDir, double threshold)
{
  ImageComparison result;
  std::error_code ec;
  fs::create_directories(outputDir, ec);
  const std::string baseline = (fs::path(baselineDir) / (name + ".png")).string();
  const std::string rendered = (fs::path(outputDir) / (name + ".png")).string();
  WritePng(image, rendered);

  const char* update = std::getenv("CUTAWAY_UPDATE_BASELINES");
  if (update && std::string(update) == "1")
  {
    WritePng(image, baseline);
    result.Passed = true;
    result.Error = 0;
    result.Message = "baseline written: " + baseline;
    return result;
  }
  vtkSmartPointer<vtkImageData> expected = ReadPng(baseline);
  if (!expected)
  {
    result.Message = "missing baseline " + baseline + "; the render is " + rendered +
      " (look at it, then copy it there or rerun with CUTAWAY_UPDATE_BASELINES=1)";
    return result;
  }
  int a[3], b[3];
  image->GetDimensions(a);
  expected->GetDimensions(b);
  if (a[0] != b[0] || a[1] != b[1])
  {
    std::ostringstream msg;
    msg << "size " << a[0] << "x" << a[1] << " differs from the baseline's " << b[0] << "x" << b[1]
        << " (" << baseline << ")";
    result.Message = msg.str();
    return result;
  }
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(image);
  diff->SetImageData(expected);
  diff->SetThreshold(0);
  diff->Update();
  result.Error = diff->GetThresholdedError();
  result.Passed = result.Error <= threshold;
  if (!result.Passed)
  {
    const std::string diffPath = (fs::path(outputDir) / (name + ".diff.png")).string();
    WritePng(diff->GetOutput(), diffPath);
    std::ostringstream msg;
    msg << "image differs from " << baseline << ": error " << result.Error << " > " << threshold
        << "; render " << rendered << ", difference " << diffPath;
    result.Message = msg.str();
  }
  return result;
}

} // namespace cw
