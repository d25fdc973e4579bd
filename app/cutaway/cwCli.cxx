#include "cwCli.h"

#include "cwResourceLimits.h"

#include "cwAlgorithmRun.h"
#include "cwDisplay.h"
#include "cwModelReader.h"
#include "vtkCwModelReader.h"
#include "vtkCwSmoothModelFilter.h"

#include <vtkAlgorithm.h>
#include <vtkNew.h>

#include <exception>
#include <iostream>
#include <regex>

namespace cwcli
{

vtkSmartPointer<vtkAlgorithm> OpenModel(const std::string& path, cw::Diagnostics& diag, bool quiet)
{
  vtkNew<vtkCwModelReader> reader;
  reader->SetFileName(path.c_str());
  SilenceVtkMessages(reader); // its error comes back as the exception below
  reader->Update();
  if (std::exception_ptr failure = reader->GetLastException())
  {
    std::rethrow_exception(failure);
  }
  const std::vector<std::string>& warnings = reader->GetDiagnostics().Warnings;
  diag.Warnings.insert(diag.Warnings.end(), warnings.begin(), warnings.end());
  if (!quiet)
  {
    for (const auto& w : warnings)
    {
      std::cerr << "cutaway: warning: " << w << "\n";
    }
  }
  if (!SmoothOnLoad())
  {
    return reader;
  }
  vtkNew<vtkCwSmoothModelFilter> smooth;
  smooth->SetInputConnection(reader->GetOutputPort());
  smooth->Update();
  if (!quiet && smooth->GetSmoothed() == 0)
  {
    std::cerr << "cutaway: warning: --smooth: no part of " << path
              << " is uniformly triangulated (a segmentation's surface); nothing smoothed\n";
  }
  return smooth;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> LoadModel(
  const std::string& path, cw::Diagnostics& diag, bool quiet)
{
  return vtkPartitionedDataSetCollection::SafeDownCast(
    OpenModel(path, diag, quiet)->GetOutputDataObject(0));
}

bool& SmoothOnLoad()
{
  static bool smooth = false;
  return smooth;
}

std::pair<int, int> ParseSize(const std::string& text)
{
  std::smatch m;
  static const std::regex re("^([0-9]{1,5})[xX]([0-9]{1,5})$");
  if (!std::regex_match(text, m, re))
  {
    throw UsageError("--size must be WIDTHxHEIGHT, e.g. 800x600, not '" + text + "'");
  }
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  try
  {
    cw::CheckImageSize(static_cast<uint64_t>(w), static_cast<uint64_t>(h));
  }
  catch (const std::invalid_argument& e)
  {
    throw UsageError(std::string("--size: ") + e.what());
  }
  if (w < 1 || h < 1 || w > 8192 || h > 8192)
  {
    throw UsageError("--size must be between 1x1 and 8192x8192");
  }
  return { w, h };
}

void SilenceVtkMessages(vtkAlgorithm* algorithm)
{
  cw::SilenceMessages(algorithm);
}

ExitCode PreparePlot(const std::string& plot)
{
  if (plot.empty())
  {
    return ExitOk;
  }
  if (cw::LowerExtension(plot) != ".png")
  {
    throw UsageError("--plot must name a .png file, not '" + plot + "'");
  }
  const std::string why = PrepareRendering();
  if (!why.empty())
  {
    std::cerr << "cutaway: cannot draw --plot " << plot << ": " << why << "\n";
    return ExitNoDisplay;
  }
  return ExitOk;
}

std::string PrepareRendering()
{
  const std::string why = cw::EnsureDisplay();
  if (why.empty())
  {
    cw::UseSoftwareRendering();
  }
  return why;
}

} // namespace cwcli
