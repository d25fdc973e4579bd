#include "vtkCwVersion.h"

#include <vtkObjectFactory.h>

vtkStandardNewMacro(vtkCwVersion);

void vtkCwVersion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Version: " << vtkCwVersion::GetVersion() << "\n";
}

const char* vtkCwVersion::GetVersion()
{
  return CUTAWAY_VERSION;
}
