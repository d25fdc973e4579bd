#include "cwFormatReaders.h"
namespace cw
{
std::vector<RawPart> ReadObjParts(const std::string& path, Diagnostics&)
{
  throw InputError(path, "", "not built yet");
}
}
