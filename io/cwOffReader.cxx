#include "cwFormatReaders.h"
namespace cw
{
std::vector<RawPart> ReadOffParts(const std::string& path, Diagnostics&)
{
  throw InputError(path, "", "not built yet");
}
}
