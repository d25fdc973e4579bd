#include "cwModelWriter.h"
namespace cw
{
void WriteGlb(vtkPartitionedDataSetCollection*, const std::string& path)
{
  throw WriteError(path + ": .glb writing is not built yet");
}
}
