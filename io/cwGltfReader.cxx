// glTF 2.0 reader: .gltf (JSON with external .bin files or base64 data: URIs) and .glb (the
// binary container: a JSON chunk and a BIN chunk), see cwFormatReaders.h.
//
// Hand-written on nlohmann-json instead of VTK 9.1's vtkGLTFReader because model files are
// untrusted input: that loader trusts accessor ranges and follows node cycles, so a hostile
// file can make it read out of bounds or never return. Here every JSON type, every index and
// every byte range is checked before buffer memory is read, and each problem becomes an
// InputError that names the file, the part and the offending field ("accessors[3].count").
//
// Semantics: one part per TRIANGLES / TRIANGLE_STRIP / TRIANGLE_FAN primitive of each node
// that has a mesh, in depth-first scene order (a primitive is one material of a mesh; CAD
// exporters and assimp treat them as parts: the engine has 67 mesh nodes and 115 parts);
// points and lines are skipped with a warning; the node's world transform is applied to the
// points; the part is named after the node, else its mesh (BuildModel makes repeats unique);
// the names of its named ancestor nodes are its groups; its material's baseColorFactor is its
// colour. Index values are checked against the primitive's vertex count here.
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwResourceLimits.h"

#include <nlohmann/json.hpp>

#include <vtkBase64Utilities.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <list>
#include <new>
#include <set>
#include <string_view>

namespace fs = std::filesystem;

namespace cw
{
namespace
{

using json = nlohmann::json;

constexpr uint32_t GlbMagic = 0x46546C67;           // "glTF"
constexpr uint32_t GlbJsonChunk = 0x4E4F534A;       // "JSON"
constexpr uint32_t GlbBinChunk = 0x004E4942;        // "BIN\0"
constexpr size_t MaxNodeDepth = 1000;               // deeper hierarchies are treated as hostile
constexpr uint64_t MaxElements = uint64_t(1) << 29; // vertices + indices over all parts

constexpr int ModeTriangles = 4;
constexpr int ModeTriangleStrip = 5;
constexpr int ModeTriangleFan = 6;

// Extensions a file may require: quantized positions are read as plain integer accessors.
const std::set<std::string> SupportedRequiredExtensions = { "KHR_mesh_quantization" };

/// Column-major 4x4 matrix, as glTF stores it.
using Matrix4 = std::array<double, 16>;

constexpr Matrix4 Identity = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

Matrix4 Multiply(const Matrix4& a, const Matrix4& b)
{
  Matrix4 c{};
  for (int col = 0; col < 4; ++col)
  {
    for (int row = 0; row < 4; ++row)
    {
      double s = 0;
      for (int k = 0; k < 4; ++k)
      {
        s += a[k * 4 + row] * b[col * 4 + k];
      }
      c[col * 4 + row] = s;
    }
  }
  return c;
}

double Determinant3(const Matrix4& m)
{
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
    m[8] * (m[1] * m[6] - m[5] * m[2]);
}

uint32_t ReadU32(const char* p)
{
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return uint32_t(u[0]) | (uint32_t(u[1]) << 8) | (uint32_t(u[2]) << 16) | (uint32_t(u[3]) << 24);
}

/// "number -1", "string \"hello\"", "array of 3 elements": a JSON value for an error message,
/// kept short. Arrays and objects are not dumped: dump() recurses, and a hostile file may nest
/// them a million levels deep.
std::string Describe(const json& j)
{
  if (j.is_array())
  {
    return "an array of " + std::to_string(j.size()) + " elements";
  }
  if (j.is_object())
  {
    return "an object with " + std::to_string(j.size()) + " members";
  }
  std::string text = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (text.size() > 40)
  {
    text = text.substr(0, 37) + "...";
  }
  return std::string(j.type_name()) + " " + text;
}

int ComponentSize(uint64_t componentType)
{
  switch (componentType)
  {
    case 5120: // BYTE
    case 5121: // UNSIGNED_BYTE
      return 1;
    case 5122: // SHORT
    case 5123: // UNSIGNED_SHORT
      return 2;
    case 5125: // UNSIGNED_INT
    case 5126: // FLOAT
      return 4;
    default:
      return 0;
  }
}

int NumberOfComponents(const std::string& type)
{
  static const std::pair<const char*, int> types[] = { { "SCALAR", 1 }, { "VEC2", 2 },
    { "VEC3", 3 }, { "VEC4", 4 }, { "MAT2", 4 }, { "MAT3", 9 }, { "MAT4", 16 } };
  for (const auto& t : types)
  {
    if (type == t.first)
    {
      return t.second;
    }
  }
  return 0;
}

/// One component at p (little-endian, as glTF stores it), normalized integers mapped to
/// [0,1] or [-1,1] by the formulas of the glTF specification (section 3.11).
double ReadComponent(const unsigned char* p, int componentType, bool normalized)
{
  switch (componentType)
  {
    case 5120:
    {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121:
      return normalized ? p[0] / 255.0 : p[0];
    case 5122:
    {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123:
    {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case 5125:
    {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default:
    {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

/// A validated accessor: count elements of elementSize bytes, stride bytes apart from base.
struct AccessorView
{
  const unsigned char* Base = nullptr;
  size_t Count = 0;
  size_t Stride = 0;
  int ComponentType = 0;
  int Components = 0;
  bool Normalized = false;

  const unsigned char* Element(size_t i) const { return this->Base + i * this->Stride; }
};

class GltfReader
{
public:
  GltfReader(const std::string& path, Diagnostics& diag)
    : Path(path)
    , Diag(diag)
  {
  }

  std::vector<RawPart> Read()
  {
    this->Load();
    this->Validate();
    return this->BuildParts();
  }

private:
  // --- errors and typed JSON access -----------------------------------------------------

  [[noreturn]] void Fail(const std::string& problem) const
  {
    throw InputError(this->Path, this->Part, problem);
  }

  static const json* Find(const json& obj, const char* key)
  {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
  }

  const json& AsObject(const json& j, const std::string& where) const
  {
    if (!j.is_object())
    {
      this->Fail(where + ": expected an object, got " + Describe(j));
    }
    return j;
  }

  const json& AsArray(const json& j, const std::string& where) const
  {
    if (!j.is_array())
    {
      this->Fail(where + ": expected an array, got " + Describe(j));
    }
    return j;
  }

  uint64_t AsUint(const json& j, const std::string& where) const
  {
    if (j.is_number_unsigned())
    {
      return j.get<uint64_t>();
    }
    if (j.is_number_float())
    {
      // "3.0" is an integer to most writers; accept it when it is one exactly.
      double d = j.get<double>();
      if (std::isfinite(d) && d >= 0 && d < 9007199254740992.0 && d == std::floor(d))
      {
        return static_cast<uint64_t>(d);
      }
    }
    this->Fail(where + ": expected a non-negative integer, got " + Describe(j));
  }

  double AsNumber(const json& j, const std::string& where) const
  {
    if (!j.is_number() || !std::isfinite(j.get<double>()))
    {
      this->Fail(where + ": expected a number, got " + Describe(j));
    }
    return j.get<double>();
  }

  std::string AsString(const json& j, const std::string& where) const
  {
    if (!j.is_string())
    {
      this->Fail(where + ": expected a string, got " + Describe(j));
    }
    return j.get<std::string>();
  }

  bool AsBool(const json& j, const std::string& where) const
  {
    if (!j.is_boolean())
    {
      this->Fail(where + ": expected true or false, got " + Describe(j));
    }
    return j.get<bool>();
  }

  /// An index into the top-level array `what` ("accessors"), range-checked.
  uint64_t AsIndex(const json& j, const std::string& where, const char* what) const
  {
    uint64_t i = this->AsUint(j, where);
    size_t n = this->Count(what);
    if (i >= n)
    {
      this->Fail(where + ": " + what + " index " + std::to_string(i) +
        " is out of range (the file has " + std::to_string(n) + " " + what + ")");
    }
    return i;
  }

  /// Fixed-length array of numbers (a matrix, a colour).
  std::vector<double> AsNumbers(const json& j, size_t n, const std::string& where) const
  {
    this->AsArray(j, where);
    if (j.size() != n)
    {
      this->Fail(
        where + ": expected " + std::to_string(n) + " numbers, got " + std::to_string(j.size()));
    }
    std::vector<double> v;
    for (size_t i = 0; i < n; ++i)
    {
      v.push_back(this->AsNumber(j[i], where + "[" + std::to_string(i) + "]"));
    }
    return v;
  }

  /// Size of the top-level array `what`, 0 when absent (validated to be an array).
  size_t Count(const char* what) const
  {
    const json* a = Find(this->Doc, what);
    return a && a->is_array() ? a->size() : 0;
  }

  const json& Item(const char* what, uint64_t i) const { return this->Doc.at(what).at(i); }

  static std::string At(const char* what, uint64_t i)
  {
    return std::string(what) + "[" + std::to_string(i) + "]";
  }

  // --- loading: file, GLB container, JSON -----------------------------------------------

  void Load()
  {
    this->Bytes = ReadFileBytes(this->Path);
    std::string_view jsonText;
    if (this->Bytes.size() >= 4 && ReadU32(this->Bytes.data()) == GlbMagic)
    {
      jsonText = this->ParseGlb();
    }
    else if (LowerExtension(this->Path) == ".glb")
    {
      this->Fail("not a binary glTF file (it does not start with the 'glTF' magic)");
    }
    else
    {
      jsonText = this->Bytes;
    }
    // Some writers pad the JSON chunk with NULs instead of spaces.
    while (!jsonText.empty() && (jsonText.back() == '\0' || jsonText.back() == ' '))
    {
      jsonText.remove_suffix(1);
    }
    try
    {
      this->Doc = json::parse(jsonText.begin(), jsonText.end());
    }
    catch (const json::exception& e)
    {
      this->Fail(std::string("invalid JSON: ") + e.what());
    }
  }

  /// Checks the GLB header and chunks; returns the JSON chunk, keeps the BIN chunk.
  std::string_view ParseGlb()
  {
    const std::string& b = this->Bytes;
    this->IsGlb = true;
    if (b.size() < 12)
    {
      this->Fail(
        "truncated GLB: " + std::to_string(b.size()) + " bytes, shorter than the 12-byte header");
    }
    uint32_t version = ReadU32(b.data() + 4);
    uint32_t length = ReadU32(b.data() + 8);
    if (version != 2)
    {
      this->Fail(
        "GLB container version " + std::to_string(version) + " is not supported (only glTF 2.0)");
    }
    if (length != b.size())
    {
      this->Fail((length > b.size() ? "truncated GLB: the header says " : "the GLB header says ") +
        std::to_string(length) + " bytes but the file has " + std::to_string(b.size()));
    }
    std::string_view jsonChunk;
    bool haveJson = false;
    size_t offset = 12;
    for (int chunk = 0; offset < b.size(); ++chunk)
    {
      if (b.size() - offset < 8)
      {
        this->Fail("truncated GLB: chunk " + std::to_string(chunk) + " header at byte " +
          std::to_string(offset) + " is cut off");
      }
      uint32_t chunkLength = ReadU32(b.data() + offset);
      uint32_t chunkType = ReadU32(b.data() + offset + 4);
      offset += 8;
      if (chunkLength > b.size() - offset)
      {
        this->Fail("GLB chunk " + std::to_string(chunk) + " says " + std::to_string(chunkLength) +
          " bytes but only " + std::to_string(b.size() - offset) + " remain in the file");
      }
      std::string_view data(b.data() + offset, chunkLength);
      offset += chunkLength;
      if (chunk == 0)
      {
        if (chunkType != GlbJsonChunk)
        {
          this->Fail("the first GLB chunk is not the JSON chunk");
        }
        jsonChunk = data;
        haveJson = true;
      }
      else if (chunkType == GlbBinChunk)
      {
        if (this->HasBin)
        {
          this->Fail("the GLB has more than one BIN chunk");
        }
        this->Bin = data;
        this->HasBin = true;
      }
      else if (chunkType == GlbJsonChunk)
      {
        this->Fail("the GLB has more than one JSON chunk");
      }
      // Other chunk types are to be ignored (glTF 2.0, section 4.4.3).
    }
    if (!haveJson)
    {
      this->Fail("the GLB has no JSON chunk");
    }
    return jsonChunk;
  }

  // --- validation of the document's structure -------------------------------------------

  /// Types every glTF object may carry: name, extensions (an object of objects), extras.
  void CheckCommon(const json& obj, const std::string& where) const
  {
    if (const json* name = Find(obj, "name"))
    {
      this->AsString(*name, where + ".name");
    }
    if (const json* ext = Find(obj, "extensions"))
    {
      this->AsObject(*ext, where + ".extensions");
      for (auto it = ext->begin(); it != ext->end(); ++it)
      {
        this->AsObject(it.value(), where + ".extensions." + it.key());
      }
    }
  }

  /// Each element of the top-level array `what` is an object; calls check(obj, where).
  template <typename F>
  void ForEach(const char* what, F check) const
  {
    const json* a = Find(this->Doc, what);
    if (!a)
    {
      return;
    }
    this->AsArray(*a, what);
    for (size_t i = 0; i < a->size(); ++i)
    {
      const std::string where = At(what, i);
      this->AsObject((*a)[i], where);
      this->CheckCommon((*a)[i], where);
      check((*a)[i], where);
    }
  }

  template <typename F>
  void IfPresent(const json& obj, const char* key, F check) const
  {
    if (const json* v = Find(obj, key))
    {
      check(*v);
    }
  }

  void CheckTextureInfo(const json& obj, const char* key, const std::string& parent) const
  {
    const json* info = Find(obj, key);
    if (!info)
    {
      return;
    }
    const std::string where = parent + "." + key;
    this->AsObject(*info, where);
    this->CheckCommon(*info, where);
    // Types of the fields present first, then what is required, so that the message names
    // the field that is actually wrong.
    this->IfPresent(
      *info, "texCoord", [&](const json& v) { this->AsUint(v, where + ".texCoord"); });
    this->IfPresent(*info, "scale", [&](const json& v) { this->AsNumber(v, where + ".scale"); });
    this->IfPresent(
      *info, "strength", [&](const json& v) { this->AsNumber(v, where + ".strength"); });
    const json* index = Find(*info, "index");
    if (!index)
    {
      this->Fail(where + ": required field 'index' is missing");
    }
    this->AsIndex(*index, where + ".index", "textures");
  }

  void Validate()
  {
    this->AsObject(this->Doc, "the glTF document");
    const json* asset = Find(this->Doc, "asset");
    if (!asset)
    {
      this->Fail("required field 'asset' is missing (not a glTF 2.0 file?)");
    }
    this->AsObject(*asset, "asset");
    this->CheckCommon(*asset, "asset");
    const json* version = Find(*asset, "version");
    if (!version)
    {
      this->Fail("asset: required field 'version' is missing");
    }
    const std::string versionText = this->AsString(*version, "asset.version");
    if (versionText.rfind("2.", 0) != 0)
    {
      this->Fail("asset.version is '" + versionText + "'; only glTF 2.x is supported");
    }
    this->CheckCommon(this->Doc, "the glTF document");

    for (const char* key : { "extensionsUsed", "extensionsRequired" })
    {
      this->IfPresent(this->Doc, key,
        [&](const json& list)
        {
          this->AsArray(list, key);
          for (size_t i = 0; i < list.size(); ++i)
          {
            this->AsString(list[i], std::string(key) + "[" + std::to_string(i) + "]");
          }
        });
    }
    if (const json* required = Find(this->Doc, "extensionsRequired"))
    {
      for (const auto& e : *required)
      {
        if (!SupportedRequiredExtensions.count(e.get<std::string>()))
        {
          this->Fail(
            "the file requires extension " + e.get<std::string>() + ", which is not supported");
        }
      }
    }

    // Top-level arrays are arrays of objects, whether or not this reader uses them.
    for (const char* what : { "accessors", "animations", "buffers", "bufferViews", "cameras",
           "images", "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures" })
    {
      this->ForEach(what, [](const json&, const std::string&) {});
    }

    this->ForEach("buffers",
      [&](const json& b, const std::string& where)
      {
        this->IfPresent(b, "uri", [&](const json& u) { this->AsString(u, where + ".uri"); });
        const json* length = Find(b, "byteLength");
        if (!length)
        {
          this->Fail(where + ": required field 'byteLength' is missing");
        }
        this->AsUint(*length, where + ".byteLength");
      });

    this->ForEach("bufferViews",
      [&](const json& bv, const std::string& where)
      {
        const json* buffer = Find(bv, "buffer");
        const json* length = Find(bv, "byteLength");
        if (!buffer || !length)
        {
          this->Fail(
            where + ": required field '" + (buffer ? "byteLength" : "buffer") + "' is missing");
        }
        uint64_t b = this->AsIndex(*buffer, where + ".buffer", "buffers");
        uint64_t size = this->AsUint(*length, where + ".byteLength");
        uint64_t offset = 0;
        this->IfPresent(bv, "byteOffset",
          [&](const json& o) { offset = this->AsUint(o, where + ".byteOffset"); });
        this->IfPresent(bv, "byteStride",
          [&](const json& s)
          {
            uint64_t stride = this->AsUint(s, where + ".byteStride");
            if (stride < 4 || stride > 252 || stride % 4 != 0)
            {
              this->Fail(where + ".byteStride is " + std::to_string(stride) +
                "; it must be a multiple of 4 in [4, 252]");
            }
          });
        this->IfPresent(bv, "target", [&](const json& t) { this->AsUint(t, where + ".target"); });
        uint64_t bufferLength = this->Item("buffers", b).at("byteLength").get<uint64_t>();
        if (offset > bufferLength || size > bufferLength - offset)
        {
          this->Fail(where + ": bytes [" + std::to_string(offset) + ", " + std::to_string(offset) +
            "+" + std::to_string(size) + ") extend past the end of buffers[" + std::to_string(b) +
            "] (" + std::to_string(bufferLength) + " bytes)");
        }
      });

    this->ForEach("accessors",
      [&](const json& a, const std::string& where)
      {
        this->IfPresent(a, "bufferView",
          [&](const json& v) { this->AsIndex(v, where + ".bufferView", "bufferViews"); });
        this->IfPresent(
          a, "byteOffset", [&](const json& v) { this->AsUint(v, where + ".byteOffset"); });
        this->IfPresent(
          a, "normalized", [&](const json& v) { this->AsBool(v, where + ".normalized"); });
        this->IfPresent(a, "sparse", [&](const json& v) { this->AsObject(v, where + ".sparse"); });
        for (const char* key : { "min", "max" })
        {
          this->IfPresent(a, key,
            [&](const json& list)
            {
              this->AsArray(list, where + "." + key);
              for (size_t i = 0; i < list.size(); ++i)
              {
                this->AsNumber(list[i], where + "." + key + "[" + std::to_string(i) + "]");
              }
            });
        }
        for (const char* key : { "componentType", "count", "type" })
        {
          if (!Find(a, key))
          {
            this->Fail(where + ": required field '" + key + "' is missing");
          }
        }
        uint64_t ct = this->AsUint(a.at("componentType"), where + ".componentType");
        if (ComponentSize(ct) == 0)
        {
          this->Fail(
            where + ".componentType " + std::to_string(ct) + " is not a glTF component type");
        }
        if (this->AsUint(a.at("count"), where + ".count") == 0)
        {
          this->Fail(where + ".count is 0; it must be at least 1");
        }
        std::string type = this->AsString(a.at("type"), where + ".type");
        if (NumberOfComponents(type) == 0)
        {
          this->Fail(where + ".type '" + type + "' is not a glTF accessor type");
        }
      });

    this->ForEach("meshes",
      [&](const json& m, const std::string& where)
      {
        const json* prims = Find(m, "primitives");
        if (!prims)
        {
          this->Fail(where + ": required field 'primitives' is missing");
        }
        this->AsArray(*prims, where + ".primitives");
        if (prims->empty())
        {
          this->Fail(where + ".primitives is empty");
        }
        for (size_t k = 0; k < prims->size(); ++k)
        {
          const std::string pw = where + ".primitives[" + std::to_string(k) + "]";
          const json& p = this->AsObject((*prims)[k], pw);
          this->CheckCommon(p, pw);
          const json* attributes = Find(p, "attributes");
          if (!attributes)
          {
            this->Fail(pw + ": required field 'attributes' is missing");
          }
          this->AsObject(*attributes, pw + ".attributes");
          for (auto it = attributes->begin(); it != attributes->end(); ++it)
          {
            this->AsIndex(it.value(), pw + ".attributes." + it.key(), "accessors");
          }
          this->IfPresent(
            p, "indices", [&](const json& v) { this->AsIndex(v, pw + ".indices", "accessors"); });
          this->IfPresent(
            p, "material", [&](const json& v) { this->AsIndex(v, pw + ".material", "materials"); });
          this->IfPresent(p, "mode",
            [&](const json& v)
            {
              uint64_t mode = this->AsUint(v, pw + ".mode");
              if (mode > 6)
              {
                this->Fail(
                  pw + ".mode " + std::to_string(mode) + " is not a glTF primitive mode (0-6)");
              }
            });
          this->IfPresent(p, "targets", [&](const json& v) { this->AsArray(v, pw + ".targets"); });
        }
        this->IfPresent(m, "weights", [&](const json& v) { this->AsArray(v, where + ".weights"); });
      });

    this->ForEach("materials",
      [&](const json& m, const std::string& where)
      {
        if (const json* pbr = Find(m, "pbrMetallicRoughness"))
        {
          const std::string pw = where + ".pbrMetallicRoughness";
          this->AsObject(*pbr, pw);
          this->CheckCommon(*pbr, pw);
          this->IfPresent(*pbr, "baseColorFactor",
            [&](const json& v) { this->AsNumbers(v, 4, pw + ".baseColorFactor"); });
          for (const char* key : { "metallicFactor", "roughnessFactor" })
          {
            this->IfPresent(*pbr, key, [&](const json& v) { this->AsNumber(v, pw + "." + key); });
          }
          this->CheckTextureInfo(*pbr, "baseColorTexture", pw);
          this->CheckTextureInfo(*pbr, "metallicRoughnessTexture", pw);
        }
        for (const char* key : { "normalTexture", "occlusionTexture", "emissiveTexture" })
        {
          this->CheckTextureInfo(m, key, where);
        }
        this->IfPresent(m, "emissiveFactor",
          [&](const json& v) { this->AsNumbers(v, 3, where + ".emissiveFactor"); });
        this->IfPresent(
          m, "alphaMode", [&](const json& v) { this->AsString(v, where + ".alphaMode"); });
        this->IfPresent(
          m, "alphaCutoff", [&](const json& v) { this->AsNumber(v, where + ".alphaCutoff"); });
        this->IfPresent(
          m, "doubleSided", [&](const json& v) { this->AsBool(v, where + ".doubleSided"); });
      });

    this->ForEach("textures",
      [&](const json& t, const std::string& where)
      {
        this->IfPresent(
          t, "sampler", [&](const json& v) { this->AsIndex(v, where + ".sampler", "samplers"); });
        this->IfPresent(
          t, "source", [&](const json& v) { this->AsIndex(v, where + ".source", "images"); });
      });
    this->ForEach("images",
      [&](const json& im, const std::string& where)
      {
        this->IfPresent(im, "uri", [&](const json& v) { this->AsString(v, where + ".uri"); });
        this->IfPresent(
          im, "mimeType", [&](const json& v) { this->AsString(v, where + ".mimeType"); });
        this->IfPresent(im, "bufferView",
          [&](const json& v) { this->AsIndex(v, where + ".bufferView", "bufferViews"); });
      });
    this->ForEach("samplers",
      [&](const json& s, const std::string& where)
      {
        for (const char* key : { "magFilter", "minFilter", "wrapS", "wrapT" })
        {
          this->IfPresent(s, key, [&](const json& v) { this->AsUint(v, where + "." + key); });
        }
      });

    this->ForEach("nodes",
      [&](const json& n, const std::string& where)
      {
        this->IfPresent(n, "children",
          [&](const json& list)
          {
            this->AsArray(list, where + ".children");
            for (size_t i = 0; i < list.size(); ++i)
            {
              this->AsIndex(list[i], where + ".children[" + std::to_string(i) + "]", "nodes");
            }
          });
        this->IfPresent(
          n, "mesh", [&](const json& v) { this->AsIndex(v, where + ".mesh", "meshes"); });
        this->IfPresent(
          n, "camera", [&](const json& v) { this->AsIndex(v, where + ".camera", "cameras"); });
        this->IfPresent(
          n, "skin", [&](const json& v) { this->AsIndex(v, where + ".skin", "skins"); });
        this->IfPresent(
          n, "matrix", [&](const json& v) { this->AsNumbers(v, 16, where + ".matrix"); });
        this->IfPresent(
          n, "translation", [&](const json& v) { this->AsNumbers(v, 3, where + ".translation"); });
        this->IfPresent(
          n, "rotation", [&](const json& v) { this->AsNumbers(v, 4, where + ".rotation"); });
        this->IfPresent(
          n, "scale", [&](const json& v) { this->AsNumbers(v, 3, where + ".scale"); });
        this->IfPresent(n, "weights", [&](const json& v) { this->AsArray(v, where + ".weights"); });
      });

    this->ForEach("scenes",
      [&](const json& s, const std::string& where)
      {
        this->IfPresent(s, "nodes",
          [&](const json& list)
          {
            this->AsArray(list, where + ".nodes");
            for (size_t i = 0; i < list.size(); ++i)
            {
              this->AsIndex(list[i], where + ".nodes[" + std::to_string(i) + "]", "nodes");
            }
          });
      });
    this->IfPresent(
      this->Doc, "scene", [&](const json& v) { this->AsIndex(v, "scene", "scenes"); });

    this->CheckHierarchy();
  }

  /// Nodes must form trees: one parent at most, no cycles (checked here once, so that the
  /// traversal below can never loop).
  void CheckHierarchy()
  {
    const size_t n = this->Count("nodes");
    constexpr size_t none = size_t(-1);
    this->Parent.assign(n, none);
    for (size_t p = 0; p < n; ++p)
    {
      const json& node = this->Item("nodes", p);
      const json* children = Find(node, "children");
      if (!children)
      {
        continue;
      }
      for (const auto& c : *children)
      {
        const size_t child = c.get<size_t>();
        if (child == p)
        {
          this->Fail(
            "the node hierarchy has a cycle: nodes[" + std::to_string(p) + "] is its own child");
        }
        if (this->Parent[child] != none)
        {
          this->Fail("nodes[" + std::to_string(child) + "] is a child of both nodes[" +
            std::to_string(this->Parent[child]) + "] and nodes[" + std::to_string(p) +
            "] (nodes must form trees)");
        }
        this->Parent[child] = p;
      }
    }
    // Walk up from every node; meeting a node of the current walk again is a cycle.
    std::vector<int> state(n, 0); // 0 unseen, 1 on the current walk, 2 done
    std::vector<size_t> walk;
    for (size_t start = 0; start < n; ++start)
    {
      walk.clear();
      size_t cur = start;
      while (cur != none && state[cur] == 0)
      {
        state[cur] = 1;
        walk.push_back(cur);
        cur = this->Parent[cur];
      }
      if (cur != none && state[cur] == 1)
      {
        this->Fail("the node hierarchy has a cycle through nodes[" + std::to_string(cur) + "]");
      }
      for (size_t w : walk)
      {
        state[w] = 2;
      }
    }
  }

  // --- buffers, buffer views, accessors -------------------------------------------------

  /// The bytes of buffer b (at least its byteLength), loaded on first use.
  std::string_view Buffer(uint64_t b)
  {
    if (this->Buffers.empty())
    {
      this->Buffers.resize(this->Count("buffers"));
      this->BufferLoaded.assign(this->Buffers.size(), false);
    }
    if (this->BufferLoaded[b])
    {
      return this->Buffers[b];
    }
    const json& buffer = this->Item("buffers", b);
    const std::string where = At("buffers", b);
    const uint64_t byteLength = buffer.at("byteLength").get<uint64_t>();
    std::string_view data;
    const json* uri = Find(buffer, "uri");
    if (!uri)
    {
      if (b != 0 || !this->HasBin)
      {
        this->Fail(where + " has no uri" +
          (this->IsGlb ? " and is not the GLB's BIN chunk" : " (only a .glb may have one)"));
      }
      data = this->Bin;
    }
    else
    {
      const std::string u = uri->get<std::string>();
      if (u.rfind("data:", 0) == 0)
      {
        data = this->Owned.emplace_back(this->DecodeDataUri(u, where));
      }
      else
      {
        data = this->Owned.emplace_back(this->ReadExternal(u, where));
      }
    }
    if (data.size() < byteLength)
    {
      this->Fail(where + ": byteLength is " + std::to_string(byteLength) +
        " but its data has only " + std::to_string(data.size()) + " bytes");
    }
    this->Buffers[b] = data.substr(0, byteLength);
    this->BufferLoaded[b] = true;
    return this->Buffers[b];
  }

  std::string DecodeDataUri(const std::string& uri, const std::string& where) const
  {
    const size_t comma = uri.find(',');
    const std::string header = comma == std::string::npos ? uri : uri.substr(0, comma);
    if (comma == std::string::npos || header.size() < 7 ||
      header.compare(header.size() - 7, 7, ";base64") != 0)
    {
      this->Fail(where + ".uri: only base64 data: URIs are supported");
    }
    const std::string_view payload = std::string_view(uri).substr(comma + 1);
    size_t padding = 0;
    for (size_t i = 0; i < payload.size(); ++i)
    {
      const unsigned char c = payload[i];
      const bool alpha = std::isalnum(c) || c == '+' || c == '/';
      if (c == '=' && i + 2 >= payload.size())
      {
        ++padding;
      }
      else if (!alpha || padding > 0)
      {
        this->Fail(where + ".uri: invalid base64 character at position " + std::to_string(i) +
          " of the data");
      }
    }
    if (payload.size() % 4 != 0)
    {
      this->Fail(where + ".uri: base64 data length " + std::to_string(payload.size()) +
        " is not a multiple of 4");
    }
    const size_t expected = payload.size() / 4 * 3 - padding;
    std::string out(expected + 3, '\0');
    const size_t decoded =
      vtkBase64Utilities::DecodeSafely(reinterpret_cast<const unsigned char*>(payload.data()),
        payload.size(), reinterpret_cast<unsigned char*>(&out[0]), out.size());
    if (decoded != expected)
    {
      this->Fail(where + ".uri: malformed base64 data");
    }
    out.resize(expected);
    return out;
  }

  static std::string PercentDecode(const std::string& s)
  {
    std::string out;
    for (size_t i = 0; i < s.size(); ++i)
    {
      if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2])))
      {
        out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
        i += 2;
      }
      else
      {
        out += s[i];
      }
    }
    return out;
  }

  std::string ReadExternal(const std::string& uri, const std::string& where) const
  {
    const size_t colon = uri.find(':');
    const size_t slash = uri.find('/');
    if (colon != std::string::npos && (slash == std::string::npos || colon < slash))
    {
      this->Fail(
        where + ".uri '" + uri + "': only relative file names and data: URIs are supported");
    }
    const fs::path rel = fs::u8path(PercentDecode(uri));
    if (rel.empty() || rel.is_absolute())
    {
      this->Fail(where + ".uri '" + uri + "' must be a relative file name");
    }
    const fs::path file = fs::path(this->Path).parent_path() / rel;
    std::error_code ec;
    if (!fs::exists(file, ec))
    {
      this->Fail(where + ": file '" + uri + "' not found (looked for " + file.string() + ")");
    }
    if (!fs::is_regular_file(file, ec))
    {
      this->Fail(where + ": '" + file.string() + "' is not a regular file");
    }
    try
    {
      return ReadFileBytes(file.string());
    }
    catch (const InputError& e)
    {
      this->Fail(where + ": cannot read '" + uri + "': " + e.Problem());
    }
  }

  /// Accessor a checked against its buffer view and buffer; never reads outside them.
  AccessorView Accessor(uint64_t a)
  {
    const json& acc = this->Item("accessors", a);
    const std::string where = At("accessors", a);
    if (Find(acc, "sparse"))
    {
      this->Fail(where + ": sparse accessors are not supported");
    }
    const json* view = Find(acc, "bufferView");
    if (!view)
    {
      this->Fail(where + " has no bufferView (all-zero accessors are not supported)");
    }
    AccessorView out;
    out.ComponentType = static_cast<int>(acc.at("componentType").get<uint64_t>());
    out.Components = NumberOfComponents(acc.at("type").get<std::string>());
    out.Normalized = acc.value("normalized", false);
    const uint64_t count = acc.at("count").get<uint64_t>();
    const uint64_t offset =
      acc.contains("byteOffset") ? this->AsUint(acc.at("byteOffset"), where) : 0;
    const size_t elementSize = size_t(ComponentSize(out.ComponentType)) * out.Components;

    const uint64_t v = view->get<uint64_t>();
    const json& bv = this->Item("bufferViews", v);
    const std::string_view buffer = this->Buffer(bv.at("buffer").get<uint64_t>());
    const uint64_t viewOffset = bv.contains("byteOffset") ? bv.at("byteOffset").get<uint64_t>() : 0;
    const uint64_t viewLength = bv.at("byteLength").get<uint64_t>();
    const uint64_t stride =
      bv.contains("byteStride") ? bv.at("byteStride").get<uint64_t>() : elementSize;
    // Validate() put the view inside the buffer's byteLength, Buffer() the data behind it.
    if (stride < elementSize)
    {
      this->Fail(where + ": bufferViews[" + std::to_string(v) + "].byteStride " +
        std::to_string(stride) + " is smaller than the element size " +
        std::to_string(elementSize));
    }
    // count elements need offset + (count-1)*stride + elementSize <= viewLength.
    const bool fits = offset <= viewLength && viewLength - offset >= elementSize &&
      count - 1 <= (viewLength - offset - elementSize) / stride;
    if (!fits)
    {
      this->Fail(where + ": " + std::to_string(count) + " elements of " +
        std::to_string(elementSize) + " bytes (stride " + std::to_string(stride) +
        ") from byteOffset " + std::to_string(offset) + " do not fit in bufferViews[" +
        std::to_string(v) + "] (" + std::to_string(viewLength) + " bytes)");
    }
    out.Base = reinterpret_cast<const unsigned char*>(buffer.data()) + viewOffset + offset;
    out.Count = static_cast<size_t>(count);
    out.Stride = static_cast<size_t>(stride);
    return out;
  }

  AccessorView Positions(uint64_t a)
  {
    AccessorView view = this->Accessor(a);
    if (view.Components != 3)
    {
      this->Fail(At("accessors", a) + ": POSITION must be of type VEC3");
    }
    if (view.ComponentType == 5125)
    {
      this->Fail(At("accessors", a) + ": POSITION cannot have componentType 5125 (UNSIGNED_INT)");
    }
    return view;
  }

  std::vector<uint32_t> Indices(uint64_t a)
  {
    AccessorView view = this->Accessor(a);
    const std::string where = At("accessors", a);
    if (view.Components != 1)
    {
      this->Fail(where + ": indices must be of type SCALAR");
    }
    if (view.ComponentType != 5121 && view.ComponentType != 5123 && view.ComponentType != 5125)
    {
      this->Fail(where + ": indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
        std::to_string(view.ComponentType));
    }
    std::vector<uint32_t> indices(view.Count);
    for (size_t i = 0; i < view.Count; ++i)
    {
      indices[i] = static_cast<uint32_t>(ReadComponent(view.Element(i), view.ComponentType, false));
    }
    return indices;
  }

  // --- nodes to parts --------------------------------------------------------------------

  Matrix4 LocalMatrix(const json& node) const
  {
    if (const json* m = Find(node, "matrix"))
    {
      Matrix4 out;
      for (int i = 0; i < 16; ++i)
      {
        out[i] = (*m)[i].get<double>();
      }
      return out;
    }
    Matrix4 t = Identity, r = Identity, s = Identity;
    if (const json* v = Find(node, "translation"))
    {
      t[12] = (*v)[0].get<double>();
      t[13] = (*v)[1].get<double>();
      t[14] = (*v)[2].get<double>();
    }
    if (const json* q = Find(node, "rotation"))
    {
      double x = (*q)[0].get<double>(), y = (*q)[1].get<double>(), z = (*q)[2].get<double>(),
             w = (*q)[3].get<double>();
      const double norm = std::sqrt(x * x + y * y + z * z + w * w);
      if (!(norm > 0) || !std::isfinite(norm))
      {
        this->Fail("rotation is not a valid quaternion (its norm is " + std::to_string(norm) + ")");
      }
      x /= norm;
      y /= norm;
      z /= norm;
      w /= norm;
      r = { 1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0, //
        2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,     //
        2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,     //
        0, 0, 0, 1 };
    }
    if (const json* v = Find(node, "scale"))
    {
      s[0] = (*v)[0].get<double>();
      s[5] = (*v)[1].get<double>();
      s[10] = (*v)[2].get<double>();
    }
    return Multiply(t, Multiply(r, s));
  }

  /// Roots of the scene to show: "scene", else scene 0, else every parentless node.
  std::vector<size_t> Roots() const
  {
    std::vector<size_t> roots;
    if (this->Count("scenes") > 0)
    {
      const uint64_t s = this->Doc.contains("scene") ? this->Doc.at("scene").get<uint64_t>() : 0;
      const json& scene = this->Item("scenes", s);
      if (const json* nodes = Find(scene, "nodes"))
      {
        for (const auto& n : *nodes)
        {
          roots.push_back(n.get<size_t>());
        }
      }
      return roots;
    }
    for (size_t i = 0; i < this->Parent.size(); ++i)
    {
      if (this->Parent[i] == size_t(-1))
      {
        roots.push_back(i);
      }
    }
    return roots;
  }

  std::vector<RawPart> BuildParts()
  {
    struct Visit
    {
      size_t Node;
      size_t Depth;
      Matrix4 ParentMatrix;
      std::vector<std::string> Groups;
    };
    std::vector<RawPart> parts;
    std::vector<bool> visited(this->Count("nodes"), false);
    std::vector<size_t> roots = this->Roots();
    std::vector<Visit> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
    {
      stack.push_back({ *it, 0, Identity, {} });
    }
    // Depth-first, children in file order, without recursion.
    while (!stack.empty())
    {
      Visit visit = std::move(stack.back());
      stack.pop_back();
      if (visited[visit.Node])
      {
        this->Fail("nodes[" + std::to_string(visit.Node) + "] is reached twice from the scene");
      }
      visited[visit.Node] = true;
      if (visit.Depth > MaxNodeDepth)
      {
        this->Fail("the node hierarchy is deeper than " + std::to_string(MaxNodeDepth) + " levels");
      }
      const json& node = this->Item("nodes", visit.Node);
      std::string nodeName = node.value("name", std::string());
      this->Part = nodeName;
      const Matrix4 world = Multiply(visit.ParentMatrix, this->LocalMatrix(node));
      if (node.contains("mesh"))
      {
        this->AddPart(parts, node, world, visit.Groups);
      }
      this->Part.clear();
      if (const json* children = Find(node, "children"))
      {
        std::vector<std::string> groups = visit.Groups;
        if (!nodeName.empty())
        {
          groups.push_back(nodeName);
        }
        for (size_t k = children->size(); k-- > 0;)
        {
          stack.push_back({ (*children)[k].get<size_t>(), visit.Depth + 1, world, groups });
        }
      }
    }
    return parts;
  }

  /// Many nodes may instance one large mesh; cap what they add up to, so that a small
  /// hostile file cannot demand unbounded memory.
  void Budget(uint64_t elements, const std::string& where)
  {
    this->Elements += elements;
    if (this->Elements > MaxElements)
    {
      this->Fail(where + ": the model has more than " + std::to_string(MaxElements) +
        " vertices and indices in all, too large to read");
    }
  }

  /// baseColorFactor of material m, when it has one.
  bool MaterialColor(uint64_t m, std::array<double, 3>& rgb) const
  {
    const json& material = this->Item("materials", m);
    const json* pbr = Find(material, "pbrMetallicRoughness");
    const json* factor = pbr ? Find(*pbr, "baseColorFactor") : nullptr;
    if (!factor)
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = std::min(1.0, std::max(0.0, (*factor)[c].get<double>()));
    }
    return true;
  }

  void AddPart(std::vector<RawPart>& parts, const json& node, const Matrix4& world,
    const std::vector<std::string>& groups)
  {
    const uint64_t meshIndex = node.at("mesh").get<uint64_t>();
    const json& mesh = this->Item("meshes", meshIndex);
    if (this->Part.empty())
    {
      this->Part = mesh.value("name", std::string());
    }
    const bool flip = Determinant3(world) < 0; // a mirroring transform reverses the winding
    size_t skipped = 0;

    const json& primitives = mesh.at("primitives");
    for (size_t k = 0; k < primitives.size(); ++k)
    {
      const json& prim = primitives[k];
      const std::string where = At("meshes", meshIndex) + ".primitives[" + std::to_string(k) + "]";
      const uint64_t mode = prim.contains("mode") ? prim.at("mode").get<uint64_t>() : ModeTriangles;
      if (mode < ModeTriangles)
      {
        ++skipped;
        continue;
      }
      const json& attributes = prim.at("attributes");
      const json* position = Find(attributes, "POSITION");
      const json* ext = Find(prim, "extensions");
      if (ext && ext->contains("KHR_draco_mesh_compression") &&
        (!position || !this->Item("accessors", position->get<uint64_t>()).contains("bufferView")))
      {
        this->Fail(
          where + " is compressed with KHR_draco_mesh_compression, which is not supported");
      }
      if (!position)
      {
        this->Fail(where + " has no POSITION attribute");
      }
      const AccessorView pos = this->Positions(position->get<uint64_t>());
      this->Budget(pos.Count, where);
      {
        // The triangle cap, from the accessor counts, before anything is allocated.
        const json* idx = Find(prim, "indices");
        const uint64_t n = idx
          ? this->Item("accessors", idx->get<uint64_t>()).at("count").get<uint64_t>()
          : pos.Count;
        this->TriangleTotal += mode == ModeTriangles ? n / 3 : (n >= 2 ? n - 2 : 0);
        CheckTriangles(this->Path, this->TriangleTotal, this->Part);
        CheckCancelled("reading " + this->Path);
      }
      // One part per primitive (each primitive is one material of the mesh), as assimp and
      // the CAD exporters that write these files mean them.
      RawPart part;
      part.Name = this->Part;
      part.Groups = groups;
      vtkNew<vtkPoints> points;
      points->SetDataTypeToFloat();
      vtkNew<vtkCellArray> triangles;
      const vtkIdType base = 0;
      for (size_t i = 0; i < pos.Count; ++i)
      {
        const unsigned char* e = pos.Element(i);
        const size_t cs = ComponentSize(pos.ComponentType);
        const double x = ReadComponent(e, pos.ComponentType, pos.Normalized);
        const double y = ReadComponent(e + cs, pos.ComponentType, pos.Normalized);
        const double z = ReadComponent(e + 2 * cs, pos.ComponentType, pos.Normalized);
        points->InsertNextPoint(world[0] * x + world[4] * y + world[8] * z + world[12],
          world[1] * x + world[5] * y + world[9] * z + world[13],
          world[2] * x + world[6] * y + world[10] * z + world[14]);
      }

      std::vector<uint32_t> indices;
      if (const json* idx = Find(prim, "indices"))
      {
        this->Budget(
          this->Item("accessors", idx->get<uint64_t>()).at("count").get<uint64_t>(), where);
        indices = this->Indices(idx->get<uint64_t>());
      }
      else
      {
        indices.resize(pos.Count);
        for (size_t i = 0; i < pos.Count; ++i)
        {
          indices[i] = static_cast<uint32_t>(i);
        }
      }
      // Merged primitives share one point array: an index past this primitive's vertices
      // would silently pick another primitive's point, so it is checked here, not later.
      for (size_t i = 0; i < indices.size(); ++i)
      {
        if (indices[i] >= pos.Count)
        {
          this->Fail(where + ": index " + std::to_string(i) + " refers to vertex " +
            std::to_string(indices[i]) + " but POSITION has only " + std::to_string(pos.Count) +
            " vertices");
        }
      }
      auto add = [&](uint32_t a, uint32_t b, uint32_t c)
      {
        vtkIdType tri[3] = { base + a, base + b, base + c };
        if (flip)
        {
          std::swap(tri[1], tri[2]);
        }
        triangles->InsertNextCell(3, tri);
      };
      const size_t n = indices.size();
      if (mode == ModeTriangles)
      {
        if (n % 3 != 0)
        {
          this->Fail(where + ": a TRIANGLES primitive needs a multiple of 3 " +
            (prim.contains("indices") ? "indices" : "vertices") + ", it has " + std::to_string(n));
        }
        for (size_t i = 0; i + 2 < n; i += 3)
        {
          add(indices[i], indices[i + 1], indices[i + 2]);
        }
      }
      else if (mode == ModeTriangleStrip)
      {
        for (size_t i = 0; i + 2 < n; ++i)
        {
          if (i % 2 == 0)
          {
            add(indices[i], indices[i + 1], indices[i + 2]);
          }
          else
          {
            add(indices[i + 1], indices[i], indices[i + 2]);
          }
        }
      }
      else if (mode == ModeTriangleFan)
      {
        for (size_t i = 1; i + 1 < n; ++i)
        {
          add(indices[0], indices[i], indices[i + 1]);
        }
      }

      std::array<double, 3> rgb;
      if (prim.contains("material") &&
        this->MaterialColor(prim.at("material").get<uint64_t>(), rgb))
      {
        part.HasColor = true;
        part.Color = rgb;
      }
      if (triangles->GetNumberOfCells() == 0)
      {
        this->Diag.Warn(this->Path, part.Name, where + " has no triangles, skipped");
        continue;
      }
      part.Mesh = vtkSmartPointer<vtkPolyData>::New();
      part.Mesh->SetPoints(points);
      part.Mesh->SetPolys(triangles);
      parts.push_back(std::move(part));
    }
    if (skipped > 0)
    {
      this->Diag.Warn(this->Path, this->Part,
        std::to_string(skipped) + " point/line primitives skipped (only triangles are parts)");
    }
  }

  std::string Path;
  Diagnostics& Diag;
  std::string Part; ///< the part being read, for error messages

  std::string Bytes; ///< the whole file
  bool IsGlb = false;
  bool HasBin = false;
  std::string_view Bin; ///< the GLB BIN chunk, inside Bytes
  json Doc;
  uint64_t Elements = 0;      ///< vertices and indices read so far, see Budget()
  uint64_t TriangleTotal = 0; ///< triangles announced so far, see CheckTriangles()
  std::vector<size_t> Parent; ///< parent node of each node, size_t(-1) for none

  std::vector<std::string_view> Buffers; ///< each buffer's bytes, once loaded
  std::vector<bool> BufferLoaded;
  std::list<std::string> Owned; ///< storage of decoded and external buffers
};

} // namespace

std::vector<RawPart> ReadGltfParts(const std::string& path, Diagnostics& diag)
{
  try
  {
    return GltfReader(path, diag).Read();
  }
  catch (const InputError&)
  {
    throw;
  }
  catch (const json::exception& e)
  {
    // Validate() should leave no type for nlohmann to object to; this is the safety net.
    throw InputError(path, "", std::string("malformed glTF: ") + e.what());
  }
  catch (const std::bad_alloc&)
  {
    throw InputError(path, "", "out of memory while reading");
  }
  catch (const std::exception& e)
  {
    throw InputError(path, "", std::string("cannot read: ") + e.what());
  }
}

} // namespace cw
