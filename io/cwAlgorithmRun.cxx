#include "cwAlgorithmRun.h"

#include "cwResourceLimits.h" // cw::Cancelled

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkExecutive.h>
#include <vtkNew.h>
#include <vtkSetGet.h>

namespace cw
{

int FailRun(vtkAlgorithm* algorithm, std::initializer_list<vtkDataObject*> outputs, bool& cancelled,
  std::string& lastError, std::exception_ptr& lastException,
  const std::function<std::string(const std::exception&)>& describe)
{
  lastException = std::current_exception();
  for (vtkDataObject* output : outputs)
  {
    if (output)
    {
      output->Initialize();
    }
  }
  try
  {
    std::rethrow_exception(lastException);
  }
  catch (const Cancelled& e)
  {
    cancelled = true;
    lastError = e.what();
    vtkWarningWithObjectMacro(algorithm, << lastError);
    return 1; // an abort, not a failure: the output is empty (VTK's convention)
  }
  catch (const std::exception& e)
  {
    lastError = describe ? describe(e) : std::string(e.what());
  }
  catch (...)
  {
    lastError = "unknown error";
  }
  vtkErrorWithObjectMacro(algorithm, << lastError);
  return 0;
}

void ResetProgressTextAtStart(vtkAlgorithm* algorithm, const std::string& text)
{
  algorithm->SetProgressText(text.c_str());
  vtkNew<vtkCallbackCommand> reset;
  reset->SetClientData(new std::string(text));
  reset->SetClientDataDeleteCallback([](void* data) { delete static_cast<std::string*>(data); });
  reset->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<vtkAlgorithm*>(caller)->SetProgressText(
        static_cast<const std::string*>(data)->c_str());
    });
  // Before any other StartEvent observer (a higher priority runs first); the command holds no
  // reference to the algorithm.
  algorithm->AddObserver(vtkCommand::StartEvent, reset, 1000.0f);
}

void SilenceMessages(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> swallow; // no callback: the message is dropped
  for (unsigned long event : { vtkCommand::ErrorEvent, vtkCommand::WarningEvent })
  {
    algorithm->AddObserver(event, swallow);
    algorithm->GetExecutive()->AddObserver(event, swallow);
  }
}

} // namespace cw
