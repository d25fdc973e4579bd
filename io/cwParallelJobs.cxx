#include "cwParallelJobs.h"

#include <vtkObjectFactory.h>

namespace cw
{
void PrepareVtkForThreads()
{
  // GetRegisteredFactories builds the registry if there is none yet (vtkObjectFactory::Init).
  vtkObjectFactory::GetRegisteredFactories();
}
} // namespace cw
