#include "cwProgressLine.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkNew.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

namespace cwcli
{

bool& Quiet()
{
  static bool quiet = false;
  return quiet;
}

ProgressLine::ProgressLine(std::string command)
  : Command(std::move(command))
  , Active(!Quiet() && isatty(fileno(stderr)) == 1)
  , Start(std::chrono::steady_clock::now())
{
  if (const char* after = std::getenv("CUTAWAY_PROGRESS_AFTER"))
  {
    char* end = nullptr;
    const double seconds = std::strtod(after, &end);
    if (end != after && std::isfinite(seconds) && seconds >= 0.0)
    {
      this->After = seconds;
      this->Throttle = false; // a developer's knob: every report is drawn (the tests read them)
    }
  }
}

ProgressLine::~ProgressLine()
{
  for (auto& [algorithm, tag] : this->Observed)
  {
    if (algorithm)
    {
      algorithm->RemoveObserver(tag);
    }
  }
  this->Finish();
}

void ProgressLine::Observe(vtkAlgorithm* algorithm)
{
  if (!this->Active || !algorithm)
  {
    return;
  }
  vtkNew<vtkCallbackCommand> callback;
  callback->SetClientData(this);
  callback->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* algorithm = static_cast<vtkAlgorithm*>(caller);
      const char* text = algorithm->GetProgressText();
      static_cast<ProgressLine*>(self)->Report(
        text ? text : algorithm->GetClassName(), algorithm->GetProgress());
    });
  this->Observed.emplace_back(
    algorithm, algorithm->AddObserver(vtkCommand::ProgressEvent, callback));
}

void ProgressLine::Report(const std::string& text, double fraction)
{
  if (!this->Active)
  {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - this->Start).count() < this->After)
  {
    return;
  }
  // At most ten redraws a second, but always the last step.
  if (this->Throttle && this->Shown && fraction < 1.0 &&
    std::chrono::duration<double>(now - this->Last).count() < 0.1)
  {
    return;
  }
  this->Last = now;
  std::string line = "cutaway " + this->Command + ": " + text;
  if (fraction >= 0.0)
  {
    char percent[16];
    std::snprintf(percent, sizeof(percent), "  %3.0f%%", 100.0 * std::min(1.0, fraction));
    line += percent;
  }
  if (line.size() > 100)
  {
    line = line.substr(0, 97) + "...";
  }
  const size_t width = line.size();
  if (line.size() < this->Width)
  {
    line.append(this->Width - line.size(), ' '); // cover the longer line before
  }
  this->Width = width;
  std::cerr << '\r' << line << std::flush;
  this->Shown = true;
}

void ProgressLine::Finish()
{
  if (this->Shown)
  {
    std::cerr << '\r' << std::string(this->Width, ' ') << '\r' << std::flush;
    this->Shown = false;
    this->Width = 0;
  }
}

} // namespace cwcli
