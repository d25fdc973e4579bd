#include "vtkCwModelReader.h"

#include "cwAlgorithmRun.h"
#include "cwInputError.h"
#include "cwModelReader.h"

#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSetCollection.h>

#include <new>
#include <stdexcept>

vtkStandardNewMacro(vtkCwModelReader);

vtkCwModelReader::vtkCwModelReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
  this->Warnings->SetName("CutawayReadWarnings");
  this->SetProgressText("reading"); // what the executive's first ProgressEvent shows
}

int vtkCwModelReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->Cancelled = false;
  this->LastError.clear();
  this->LastException = nullptr;
  this->ReadDiagnostics = {};
  this->Warnings->Initialize();
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  if (!output)
  {
    this->LastError = "the output is not a vtkPartitionedDataSetCollection";
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  output->Initialize();
  if (this->FileName.empty())
  {
    this->LastError = "no file name: call SetFileName with the model file or folder";
    this->LastException = std::make_exception_ptr(std::invalid_argument(this->LastError));
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  this->SetProgressText(("reading " + this->FileName).c_str());
  this->UpdateProgress(0.0);
  try
  {
    cw::ReadOptions options;
    options.Threads = static_cast<unsigned>(this->NumberOfThreads);
    options.Cancel = this->Cancel;
    cw::Diagnostics diag;
    auto model = cw::ReadModel(this->FileName, &diag, options);
    output->ShallowCopy(model);
    this->ReadDiagnostics = std::move(diag);
    for (const std::string& w : this->ReadDiagnostics.Warnings)
    {
      this->Warnings->InsertNextValue(w);
    }
    if (this->Warnings->GetNumberOfValues() > 0)
    {
      vtkNew<vtkFieldData> fields;
      if (output->GetFieldData())
      {
        fields->ShallowCopy(output->GetFieldData());
      }
      vtkNew<vtkStringArray> warnings;
      warnings->DeepCopy(this->Warnings);
      warnings->SetName("CutawayReadWarnings");
      fields->AddArray(warnings);
      output->SetFieldData(fields);
    }
    this->SetProgressText("read");
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (...)
  {
    return cw::FailRun(this, { output }, this->Cancelled, this->LastError, this->LastException,
      [this](const std::exception& e) -> std::string
      {
        if (dynamic_cast<const cw::InputError*>(&e))
        {
          return e.what(); // "FILE: part 'PART': PROBLEM"
        }
        if (dynamic_cast<const std::bad_alloc*>(&e))
        {
          return this->FileName + ": out of memory while reading";
        }
        return this->FileName + ": " + e.what();
      });
  }
}

void vtkCwModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "Warnings: " << this->Warnings->GetNumberOfValues() << "\n";
  os << indent << "Cancelled: " << (this->Cancelled ? "yes" : "no") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
