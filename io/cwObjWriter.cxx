#include "cwModelWriter.h"
namespace cw
{
void WriteObj(vtkPartitionedDataSetCollection*, const std::string& path)
{
  throw WriteError(path + ": .obj writing is not built yet");
}
}
