#include "cwCli.h"

#include "cwResourceLimits.h"

#include "cwDisplay.h"
#include "cwModelReader.h"
#include "cwSmoothModel.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkExecutive.h>
#include <vtkNew.h>

#include <iostream>
#include <regex>

namespace cwcli
{

vtkSmartPointer<vtkPartitionedDataSetCollection> LoadModel(
  const std::string& path, cw::Diagnostics& diag, bool quiet)
{
  auto model = cw::ReadModel(path, &diag);
  if (!quiet)
  {
    for (const auto& w : diag.Warnings)
    {
      std::cerr << "cutaway: warning: " << w << "\n";
    }
  }
  if (SmoothOnLoad())
  {
    const cw::SmoothReport r = cw::SmoothModel(model);
    if (!quiet && r.Smoothed == 0)
    {
      std::cerr << "cutaway: warning: --smooth: no part of " << path
                << " is uniformly triangulated (a segmentation's surface); nothing smoothed\n";
    }
  }
  return model;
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
  vtkNew<vtkCallbackCommand> swallow; // no callback: the message is dropped
  for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
  {
    algorithm->AddObserver(event, swallow);
    algorithm->GetExecutive()->AddObserver(event, swallow);
  }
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
