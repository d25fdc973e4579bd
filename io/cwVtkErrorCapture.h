// Internal: collects the error messages a VTK algorithm (and its executive) would print, so
// readers built on VTK can turn them into an InputError naming the file instead of writing
// to the console.
#ifndef cwVtkErrorCapture_h
#define cwVtkErrorCapture_h

#include <vtkAlgorithm.h>
#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkLogger.h>
#include <vtkSmartPointer.h>

#include <string>

namespace cw
{

class VtkErrorCapture : public vtkCommand
{
public:
  static VtkErrorCapture* New() { return new VtkErrorCapture; }

  /// Observes errors and warnings of algo and of its executive.
  void Watch(vtkAlgorithm* algo)
  {
    algo->AddObserver(vtkCommand::ErrorEvent, this);
    algo->AddObserver(vtkCommand::WarningEvent, this);
    algo->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this);
  }

  void Execute(vtkObject*, unsigned long event, void* callData) override
  {
    std::string msg = callData ? static_cast<const char*>(callData) : "";
    // VTK prefixes "ERROR: In /path/file.cxx, line N\nvtkClass (0x..): "; keep the sentence.
    auto pos = msg.find("): ");
    if (pos != std::string::npos)
    {
      msg = msg.substr(pos + 3);
    }
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
    {
      msg.pop_back();
    }
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      if (this->First.empty())
      {
        this->First = msg;
      }
    }
    else if (this->FirstWarning.empty())
    {
      this->FirstWarning = msg;
    }
  }

  int Errors = 0;
  std::string First;
  std::string FirstWarning;
};

/// Collects what VTK code reports through vtkLogger while alive (vtkDataReader and vtkPLY log
/// "Error reading binary data!" and carry on with zeros instead of failing the update).
class ScopedVtkLogCapture
{
public:
  ScopedVtkLogCapture()
  {
    vtkLogger::AddCallback(
      "cw-log-capture", &ScopedVtkLogCapture::Handle, this, vtkLogger::VERBOSITY_WARNING);
  }
  ~ScopedVtkLogCapture() { vtkLogger::RemoveCallback("cw-log-capture"); }
  ScopedVtkLogCapture(const ScopedVtkLogCapture&) = delete;
  ScopedVtkLogCapture& operator=(const ScopedVtkLogCapture&) = delete;

  std::string First;

private:
  static void Handle(void* self, const vtkLogger::Message& m)
  {
    auto* capture = static_cast<ScopedVtkLogCapture*>(self);
    if (capture->First.empty() && m.message)
    {
      capture->First = m.message;
    }
  }
};

} // namespace cw

#endif
