#include "vtkCwSmoothModelFilter.h"

#include "cwSmoothModel.h"

#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>

#include <exception>

vtkStandardNewMacro(vtkCwSmoothModelFilter);

vtkCwSmoothModelFilter::vtkCwSmoothModelFilter()
{
  this->SetProgressText("smoothing"); // what the executive's first ProgressEvent shows
}

int vtkCwSmoothModelFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Smoothed = 0;
  this->Skipped = 0;
  auto* input = vtkPartitionedDataSetCollection::GetData(inputVector[0], 0);
  auto* output = vtkPartitionedDataSetCollection::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro(<< "the input is not a model (a vtkPartitionedDataSetCollection)");
    return 0;
  }
  // A shallow copy shares the parts' meshes; each mesh gets its own vtkPolyData, so that
  // SmoothModel's new points go to the output only.
  output->ShallowCopy(input);
  for (unsigned int i = 0; i < output->GetNumberOfPartitionedDataSets(); ++i)
  {
    vtkPartitionedDataSet* parts = output->GetPartitionedDataSet(i);
    for (unsigned int k = 0; parts && k < parts->GetNumberOfPartitions(); ++k)
    {
      if (auto* mesh = vtkPolyData::SafeDownCast(parts->GetPartition(k)))
      {
        vtkNew<vtkPolyData> copy;
        copy->ShallowCopy(mesh);
        parts->SetPartition(k, copy);
      }
    }
  }
  cw::SmoothParameters parameters;
  parameters.Iterations = this->Iterations;
  parameters.PassBand = this->PassBand;
  parameters.AllParts = this->AllParts;
  try
  {
    this->UpdateProgress(0.0);
    const cw::SmoothReport report = cw::SmoothModel(output, parameters);
    this->Smoothed = report.Smoothed;
    this->Skipped = report.Skipped;
    this->UpdateProgress(1.0);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkCwSmoothModelFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "PassBand: " << this->PassBand << "\n";
  os << indent << "AllParts: " << (this->AllParts ? "on" : "off") << "\n";
  os << indent << "Smoothed: " << this->Smoothed << ", Skipped: " << this->Skipped << "\n";
}
