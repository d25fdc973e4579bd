// The byte-level helpers of the shape index's binary files (descriptors, records, light
// fields): values appended as their bytes, and the FNV-1a checksum each file ends with. An
// implementation detail (installed with the folder's headers, namespace cw::indexfile); the
// files' layouts are in cwShapeIndex.h and cwLightField.h. Hand-written: a
// checksum of a few lines, for which no Debian package is worth a dependency (zlib's crc32
// would change every existing index's checksums).
#ifndef cwIndexFileCodec_h
#define cwIndexFileCodec_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace cw
{
namespace indexfile
{

/// FNV-1a (64 bits) of n bytes, continuing from h (the offset basis by default).
inline std::uint64_t Fnv1a(
  const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

/// v's bytes appended to out.
template <typename T>
void Put(std::string& out, const T& v)
{
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

} // namespace indexfile
} // namespace cw

#endif
