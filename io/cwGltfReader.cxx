// glTF 2.0 reader — placeholder being written; see cwFormatReaders.h.
#include "cwFormatReaders.h"
namespace cw
{
std::vector<RawPart> ReadGltfParts(const std::string& path, Diagnostics&)
{
  throw InputError(path, "", "glTF reading is not built yet");
}
}
