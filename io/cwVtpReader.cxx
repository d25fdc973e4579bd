// VTK XML PolyData (.vtp) reader.
//
// Hand-written because VTK 9.1's vtkXMLPolyDataReader dereferences null on mutated files (our
// libFuzzer run: vtkXMLDataParser::ReadBlock from ReadCompressedData, kept as
// tests/data/fuzz-crashes/vtkXMLDataParser-ReadBlock-null.vtp): it trusts the sizes and
// offsets in its block headers. Here expat parses only the XML structure (up to the start of
// the raw appended data, which is not XML), and the arrays are decoded by us with every size,
// count and offset checked before anything is allocated; a bad file is an InputError naming
// the piece, element and array.
//
// Reads what vtkXMLPolyDataWriter writes in all its modes: format ascii, binary (base64) and
// appended (raw or base64), uncompressed or vtkZLibDataCompressor blocks, header_type UInt32
// or UInt64, either byte order, any numeric type. Keeps Points, Verts/Lines/Strips/Polys and
// the point normals (PointData's Normals attribute) and, for a single piece, the cut-surface flags
// (CellData's "cut_surface", written by `cutaway cut --export`); other arrays are not decoded.
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_expat.h>
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string_view>

namespace cw
{
namespace
{

// --- the XML structure -------------------------------------------------------------------

struct XmlElement
{
  std::string Name;
  std::vector<std::pair<std::string, std::string>> Attributes;
  std::vector<std::unique_ptr<XmlElement>> Children;
  std::string Text; // character data directly inside (kept for DataArray only)
  XmlElement* Parent = nullptr;

  const std::string* Attribute(const char* name) const
  {
    for (const auto& a : this->Attributes)
    {
      if (a.first == name)
      {
        return &a.second;
      }
    }
    return nullptr;
  }

  const XmlElement* Child(const char* name) const
  {
    for (const auto& c : this->Children)
    {
      if (c->Name == name)
      {
        return c.get();
      }
    }
    return nullptr;
  }
};

struct XmlTree
{
  std::unique_ptr<XmlElement> Root;
  XmlElement* Open = nullptr;
  int Depth = 0;
  const XmlElement* Appended = nullptr;
  std::string Error;
  XML_Parser Parser = nullptr;
};

constexpr int MaxDepth = 64;

void XMLCALL StartElement(void* data, const XML_Char* name, const XML_Char** attrs)
{
  auto* tree = static_cast<XmlTree*>(data);
  if (++tree->Depth > MaxDepth)
  {
    tree->Error = "elements nested more than " + std::to_string(MaxDepth) + " deep";
    XML_StopParser(tree->Parser, XML_FALSE);
    return;
  }
  auto element = std::make_unique<XmlElement>();
  element->Name = name;
  for (int k = 0; attrs[k] && attrs[k + 1]; k += 2)
  {
    element->Attributes.emplace_back(attrs[k], attrs[k + 1]);
  }
  XmlElement* raw = element.get();
  if (!tree->Open)
  {
    tree->Root = std::move(element);
  }
  else
  {
    raw->Parent = tree->Open;
    tree->Open->Children.push_back(std::move(element));
  }
  tree->Open = raw;
  if (raw->Name == "AppendedData" && !tree->Appended)
  {
    tree->Appended = raw;
  }
}

void XMLCALL EndElement(void* data, const XML_Char*)
{
  auto* tree = static_cast<XmlTree*>(data);
  --tree->Depth;
  if (tree->Open)
  {
    tree->Open = tree->Open->Parent;
  }
}

void XMLCALL CharacterData(void* data, const XML_Char* s, int len)
{
  auto* tree = static_cast<XmlTree*>(data);
  if (tree->Open && tree->Open->Name == "DataArray")
  {
    tree->Open->Text.append(s, static_cast<size_t>(len));
  }
}

void XMLCALL StartDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int)
{
  // VTK files have none; refusing it also refuses entity definitions (billion laughs).
  auto* tree = static_cast<XmlTree*>(data);
  tree->Error = "has a DOCTYPE, which VTK files do not";
  XML_StopParser(tree->Parser, XML_FALSE);
}

// --- byte sources for binary data --------------------------------------------------------

/// Raw bytes (appended data, encoding="raw").
class RawSource
{
public:
  RawSource(const char* begin, const char* end)
    : P(begin)
    , End(end)
  {
  }
  size_t Remaining() const { return static_cast<size_t>(this->End - this->P); }
  bool Read(size_t n, std::string& out)
  {
    if (n > this->Remaining())
    {
      return false;
    }
    out.assign(this->P, n);
    this->P += n;
    return true;
  }

private:
  const char* P;
  const char* End;
};

int Base64Value(unsigned char c)
{
  if (c >= 'A' && c <= 'Z')
    return c - 'A';
  if (c >= 'a' && c <= 'z')
    return c - 'a' + 26;
  if (c >= '0' && c <= '9')
    return c - '0' + 52;
  if (c == '+')
    return 62;
  if (c == '/')
    return 63;
  return -1;
}

/// Base64 text decoded on demand. VTK encodes a block's header and its data as separate
/// base64 runs (each padded) or as one; decoding group by group and keeping what a read did
/// not take reads both.
class Base64Source
{
public:
  Base64Source(const char* begin, const char* end)
    : P(begin)
    , End(end)
  {
  }
  /// An upper bound of the decoded bytes left.
  size_t Remaining() const
  {
    return this->Pending.size() - this->PendingPos +
      static_cast<size_t>(this->End - this->P) / 4 * 3;
  }
  bool Read(size_t n, std::string& out)
  {
    if (n > this->Remaining())
    {
      return false;
    }
    out.clear();
    out.reserve(n);
    while (out.size() < n && this->PendingPos < this->Pending.size())
    {
      out.push_back(this->Pending[this->PendingPos++]);
    }
    if (this->PendingPos == this->Pending.size())
    {
      this->Pending.clear();
      this->PendingPos = 0;
    }
    while (out.size() < n)
    {
      unsigned char g[4];
      int got = 0;
      while (got < 4)
      {
        if (this->P == this->End)
        {
          return false;
        }
        const char c = *this->P++;
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t')
        {
          continue;
        }
        g[got++] = static_cast<unsigned char>(c);
      }
      const int a = Base64Value(g[0]), b = Base64Value(g[1]);
      if (a < 0 || b < 0)
      {
        return false;
      }
      char bytes[3];
      int count = 1;
      bytes[0] = static_cast<char>((a << 2) | (b >> 4));
      if (g[2] != '=')
      {
        const int c = Base64Value(g[2]);
        if (c < 0)
        {
          return false;
        }
        bytes[1] = static_cast<char>(((b & 15) << 4) | (c >> 2));
        count = 2;
        if (g[3] != '=')
        {
          const int d = Base64Value(g[3]);
          if (d < 0)
          {
            return false;
          }
          bytes[2] = static_cast<char>(((c & 3) << 6) | d);
          count = 3;
        }
      }
      else if (g[3] != '=')
      {
        return false;
      }
      for (int k = 0; k < count; ++k)
      {
        if (out.size() < n)
        {
          out.push_back(bytes[k]);
        }
        else
        {
          this->Pending.push_back(bytes[k]);
        }
      }
    }
    return true;
  }

private:
  const char* P;
  const char* End;
  std::string Pending;
  size_t PendingPos = 0;
};

// --- scalar types ------------------------------------------------------------------------

enum class Scalar
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64,
  Invalid
};

Scalar ParseScalar(const std::string& t)
{
  if (t == "Int8" || t == "Char")
    return Scalar::Int8;
  if (t == "UInt8")
    return Scalar::UInt8;
  if (t == "Int16")
    return Scalar::Int16;
  if (t == "UInt16")
    return Scalar::UInt16;
  if (t == "Int32")
    return Scalar::Int32;
  if (t == "UInt32")
    return Scalar::UInt32;
  if (t == "Int64")
    return Scalar::Int64;
  if (t == "UInt64")
    return Scalar::UInt64;
  if (t == "Float32")
    return Scalar::Float32;
  if (t == "Float64")
    return Scalar::Float64;
  return Scalar::Invalid;
}

size_t SizeOf(Scalar s)
{
  switch (s)
  {
    case Scalar::Int8:
    case Scalar::UInt8:
      return 1;
    case Scalar::Int16:
    case Scalar::UInt16:
      return 2;
    case Scalar::Int32:
    case Scalar::UInt32:
    case Scalar::Float32:
      return 4;
    case Scalar::Int64:
    case Scalar::UInt64:
    case Scalar::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsFloat(Scalar s)
{
  return s == Scalar::Float32 || s == Scalar::Float64;
}

/// Unsigned integer of n bytes (1..8) at p in the file's byte order.
uint64_t LoadUnsigned(const unsigned char* p, size_t n, bool bigEndian)
{
  uint64_t u = 0;
  for (size_t k = 0; k < n; ++k)
  {
    const size_t i = bigEndian ? k : n - 1 - k;
    u = (u << 8) | p[i];
  }
  return u;
}

// --- the reader --------------------------------------------------------------------------

struct PieceData
{
  vtkSmartPointer<vtkDataArray> Points;
  vtkSmartPointer<vtkCellArray> Cells[4]; // verts, lines, strips, polys
  vtkSmartPointer<vtkDataArray> Normals;
  vtkSmartPointer<vtkDataArray> CutSurface; // CellData "cut_surface", one value per cell
};

class VtpParser
{
public:
  VtpParser(const std::string& bytes, const std::string& path)
    : Bytes(bytes)
    , Path(path)
  {
  }

  std::vector<RawPart> Parse();

private:
  [[noreturn]] void Fail(const std::string& where, const std::string& problem) const
  {
    throw InputError(this->Path, "", "VTP" + (where.empty() ? "" : " " + where) + ": " + problem);
  }

  void ParseXml();
  PieceData ReadPiece(const XmlElement& piece, const std::string& where);
  vtkSmartPointer<vtkCellArray> ReadCells(
    const XmlElement* element, uint64_t numCells, const std::string& where);

  /// Decodes the array's raw bytes, checked to be exactly count values of its type.
  std::string DecodeRaw(
    const XmlElement& array, Scalar type, uint64_t count, const std::string& where);
  template <typename Source>
  std::string DecodeBinary(Source& src, uint64_t expectedBytes, const std::string& where);
  uint64_t Header(const std::string& bytes, size_t index) const
  {
    const size_t n = this->HeaderBytes;
    return LoadUnsigned(
      reinterpret_cast<const unsigned char*>(bytes.data()) + index * n, n, this->BigEndian);
  }

  /// count values of the array converted to Out (float, double or vtkIdType). Allocates only
  /// once the file is known to hold them.
  template <typename Out>
  std::vector<Out> ReadValues(const XmlElement& array, uint64_t count, const std::string& where);

  /// The DataArray's type, checked to hold numComponents components.
  Scalar ArrayType(const XmlElement& array, int numComponents, const std::string& where) const;
  uint64_t CountAttribute(const XmlElement& e, const char* name, const std::string& where) const;

  const std::string& Bytes;
  mutable uint64_t Triangles = 0; ///< polygon and strip cells announced so far (the triangle cap)
  const std::string& Path;
  XmlTree Tree;
  const char* AppendedBegin = nullptr;
  const char* AppendedEnd = nullptr;
  bool BigEndian = false;
  size_t HeaderBytes = 4;
  bool Compressed = false;
};

void VtpParser::ParseXml()
{
  // The appended data is raw bytes after '_', not XML: expat sees the file only up to the end
  // of the <AppendedData ...> start tag.
  size_t xmlEnd = this->Bytes.size();
  bool partial = false;
  size_t tag = this->Bytes.find("<AppendedData");
  while (tag != std::string::npos)
  {
    const size_t after = tag + 13;
    if (after < this->Bytes.size() &&
      (this->Bytes[after] == '>' || this->Bytes[after] == '/' || this->Bytes[after] == ' ' ||
        this->Bytes[after] == '\t' || this->Bytes[after] == '\n' || this->Bytes[after] == '\r'))
    {
      break;
    }
    tag = this->Bytes.find("<AppendedData", after);
  }
  if (tag != std::string::npos)
  {
    const size_t close = this->Bytes.find('>', tag);
    if (close == std::string::npos)
    {
      this->Fail("AppendedData", "the start tag is not closed");
    }
    xmlEnd = close + 1;
    partial = true;
    if (this->Bytes[close - 1] != '/')
    {
      size_t u = xmlEnd;
      while (u < this->Bytes.size() &&
        (this->Bytes[u] == ' ' || this->Bytes[u] == '\n' || this->Bytes[u] == '\r' ||
          this->Bytes[u] == '\t'))
      {
        ++u;
      }
      if (u >= this->Bytes.size() || this->Bytes[u] != '_')
      {
        this->Fail("AppendedData", "the data does not start with '_'");
      }
      this->AppendedBegin = this->Bytes.data() + u + 1;
      this->AppendedEnd = this->Bytes.data() + this->Bytes.size();
    }
  }
  if (xmlEnd > static_cast<size_t>(INT_MAX))
  {
    this->Fail("", "the XML part is too large");
  }

  XML_Parser parser = XML_ParserCreate(nullptr);
  if (!parser)
  {
    throw std::bad_alloc();
  }
  this->Tree.Parser = parser;
  XML_SetUserData(parser, &this->Tree);
  XML_SetElementHandler(parser, StartElement, EndElement);
  XML_SetCharacterDataHandler(parser, CharacterData);
  XML_SetStartDoctypeDeclHandler(parser, StartDoctype);
  const XML_Status status =
    XML_Parse(parser, this->Bytes.data(), static_cast<int>(xmlEnd), partial ? XML_FALSE : XML_TRUE);
  const unsigned long line = XML_GetCurrentLineNumber(parser);
  const std::string expatError =
    status == XML_STATUS_ERROR ? XML_ErrorString(XML_GetErrorCode(parser)) : "";
  XML_ParserFree(parser);
  this->Tree.Parser = nullptr;
  if (!this->Tree.Error.empty())
  {
    this->Fail("XML line " + std::to_string(line), this->Tree.Error);
  }
  if (status == XML_STATUS_ERROR)
  {
    this->Fail("XML line " + std::to_string(line), expatError);
  }
  if (!this->Tree.Root)
  {
    this->Fail("", "no XML element");
  }
  if (partial && !this->Tree.Appended)
  {
    this->Fail("AppendedData", "the element is not where the file's text says");
  }
}

uint64_t VtpParser::CountAttribute(
  const XmlElement& e, const char* name, const std::string& where) const
{
  const std::string* value = e.Attribute(name);
  if (!value)
  {
    return 0;
  }
  uint64_t v = 0;
  const char* b = value->data();
  const char* end = b + value->size();
  while (b < end && *b == ' ')
  {
    ++b;
  }
  while (end > b && end[-1] == ' ')
  {
    --end;
  }
  auto r = std::from_chars(b, end, v);
  if (r.ec != std::errc() || r.ptr != end)
  {
    this->Fail(where, std::string(name) + "=\"" + value->substr(0, 40) + "\" is not a count");
  }
  return v;
}

Scalar VtpParser::ArrayType(
  const XmlElement& array, int numComponents, const std::string& where) const
{
  const std::string* type = array.Attribute("type");
  const Scalar s = type ? ParseScalar(*type) : Scalar::Invalid;
  if (s == Scalar::Invalid)
  {
    this->Fail(where, "unknown or missing type '" + (type ? type->substr(0, 40) : "") + "'");
  }
  const std::string* comps = array.Attribute("NumberOfComponents");
  const uint64_t n = comps ? this->CountAttribute(array, "NumberOfComponents", where) : 1;
  if (n != static_cast<uint64_t>(numComponents))
  {
    this->Fail(
      where, "has " + std::to_string(n) + " components, not " + std::to_string(numComponents));
  }
  return s;
}

template <typename Source>
std::string VtpParser::DecodeBinary(Source& src, uint64_t expectedBytes, const std::string& where)
{
  const size_t hs = this->HeaderBytes;
  std::string header;
  std::string out;
  if (!this->Compressed)
  {
    if (!src.Read(hs, header))
    {
      this->Fail(where, "the data ends inside the block header");
    }
    const uint64_t n = this->Header(header, 0);
    if (n != expectedBytes)
    {
      this->Fail(where,
        "holds " + std::to_string(n) + " bytes, but its count needs " +
          std::to_string(expectedBytes));
    }
    if (n > src.Remaining() || !src.Read(static_cast<size_t>(n), out))
    {
      this->Fail(where, "its " + std::to_string(n) + " bytes run past the end of the data");
    }
    return out;
  }
  // vtkZLibDataCompressor: [nblocks, blocksize, lastblocksize, compressed size of each block],
  // then the zlib streams one after the other.
  if (!src.Read(3 * hs, header))
  {
    this->Fail(where, "the data ends inside the compression header");
  }
  const uint64_t nblocks = this->Header(header, 0);
  const uint64_t blockSize = this->Header(header, 1);
  const uint64_t lastSize = this->Header(header, 2);
  if (nblocks > src.Remaining() / hs)
  {
    this->Fail(where,
      "announces " + std::to_string(nblocks) + " compressed blocks, more than the data holds");
  }
  std::string sizes;
  if (nblocks > 0 && !src.Read(static_cast<size_t>(nblocks) * hs, sizes))
  {
    this->Fail(where, "the data ends inside the compression header");
  }
  uint64_t total = 0;
  if (nblocks > 0)
  {
    const uint64_t last = lastSize == 0 ? blockSize : lastSize;
    if (lastSize > blockSize || __builtin_mul_overflow(nblocks - 1, blockSize, &total) ||
      __builtin_add_overflow(total, last, &total))
    {
      this->Fail(where, "bad compression header (block sizes)");
    }
  }
  if (total != expectedBytes)
  {
    this->Fail(where,
      "holds " + std::to_string(total) + " bytes uncompressed, but its count needs " +
        std::to_string(expectedBytes));
  }
  uint64_t compressedTotal = 0;
  for (uint64_t b = 0; b < nblocks; ++b)
  {
    const uint64_t c = this->Header(sizes, static_cast<size_t>(b));
    const uint64_t u = (b + 1 == nblocks && lastSize != 0) ? lastSize : blockSize;
    // zlib cannot expand a stream more than about 1032 times: a larger claim is a lie, and
    // must not make us allocate for it.
    if (c == 0 || u / 1100 > c || __builtin_add_overflow(compressedTotal, c, &compressedTotal))
    {
      this->Fail(where, "bad compressed size of block " + std::to_string(b));
    }
  }
  if (compressedTotal > src.Remaining())
  {
    this->Fail(where,
      "its compressed blocks (" + std::to_string(compressedTotal) +
        " bytes) run past the end of the data");
  }
  out.resize(static_cast<size_t>(total));
  std::string block;
  size_t at = 0;
  for (uint64_t b = 0; b < nblocks; ++b)
  {
    const uint64_t c = this->Header(sizes, static_cast<size_t>(b));
    const uint64_t u = (b + 1 == nblocks && lastSize != 0) ? lastSize : blockSize;
    if (!src.Read(static_cast<size_t>(c), block))
    {
      this->Fail(where, "compressed block " + std::to_string(b) + " runs past the end of the data");
    }
    uLongf got = static_cast<uLongf>(u);
    const int rc = ::uncompress(reinterpret_cast<Bytef*>(&out[at]), &got,
      reinterpret_cast<const Bytef*>(block.data()), static_cast<uLong>(block.size()));
    if (rc != Z_OK || got != u)
    {
      this->Fail(where,
        "compressed block " + std::to_string(b) + " does not decompress to " + std::to_string(u) +
          " bytes (" + (rc == Z_OK ? "got " + std::to_string(got) : std::string(zError(rc))) + ")");
    }
    at += static_cast<size_t>(u);
  }
  return out;
}

std::string VtpParser::DecodeRaw(
  const XmlElement& array, Scalar type, uint64_t count, const std::string& where)
{
  uint64_t expected = 0;
  if (__builtin_mul_overflow(count, static_cast<uint64_t>(SizeOf(type)), &expected) ||
    expected > (uint64_t(1) << 40))
  {
    this->Fail(where, "its size overflows");
  }
  const std::string* format = array.Attribute("format");
  const std::string fmt = format ? *format : "";
  if (fmt == "binary")
  {
    const std::string& text = array.Text;
    Base64Source src(text.data(), text.data() + text.size());
    return this->DecodeBinary(src, expected, where);
  }
  if (fmt == "appended")
  {
    if (!this->Tree.Appended)
    {
      this->Fail(where, "is appended, but the file has no AppendedData");
    }
    const uint64_t offset = this->CountAttribute(array, "offset", where);
    const size_t size = static_cast<size_t>(this->AppendedEnd - this->AppendedBegin);
    if (!this->AppendedBegin || offset >= size)
    {
      this->Fail(where,
        "offset " + std::to_string(offset) + " is outside the appended data (" +
          std::to_string(this->AppendedBegin ? size : 0) + " bytes)");
    }
    const std::string* encoding = this->Tree.Appended->Attribute("encoding");
    const char* begin = this->AppendedBegin + offset;
    if (encoding && *encoding == "base64")
    {
      Base64Source src(begin, this->AppendedEnd);
      return this->DecodeBinary(src, expected, where);
    }
    if (encoding && *encoding != "raw")
    {
      this->Fail("AppendedData", "unknown encoding '" + encoding->substr(0, 40) + "'");
    }
    RawSource src(begin, this->AppendedEnd);
    return this->DecodeBinary(src, expected, where);
  }
  this->Fail(where, "unknown format '" + fmt.substr(0, 40) + "'");
}

template <typename Out>
std::vector<Out> VtpParser::ReadValues(
  const XmlElement& array, uint64_t count, const std::string& where)
{
  constexpr bool wantInt = std::is_integral<Out>::value;
  const std::string* typeName = array.Attribute("type");
  const Scalar type = typeName ? ParseScalar(*typeName) : Scalar::Invalid;
  if (wantInt && IsFloat(type))
  {
    this->Fail(where, "holds " + *typeName + " values where indices are needed");
  }
  const std::string* format = array.Attribute("format");
  if (format && *format == "ascii")
  {
    const std::string& text = array.Text;
    if (count > (text.size() + 1) / 2)
    {
      this->Fail(where,
        "announces " + std::to_string(count) + " values but holds only " +
          std::to_string(text.size()) + " characters");
    }
    std::vector<Out> out(static_cast<size_t>(count));
    const char* p = text.data();
    const char* end = p + text.size();
    for (uint64_t i = 0; i < count; ++i)
    {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t'))
      {
        ++p;
      }
      const char* q = p;
      while (q < end && !(*q == ' ' || *q == '\n' || *q == '\r' || *q == '\t'))
      {
        ++q;
      }
      if (p == q)
      {
        this->Fail(where, "holds " + std::to_string(i) + " values, not " + std::to_string(count));
      }
      const char* b = *p == '+' ? p + 1 : p;
      std::from_chars_result r{};
      if constexpr (wantInt)
      {
        int64_t v = 0;
        r = std::from_chars(b, q, v);
        out[i] = static_cast<Out>(v);
      }
      else
      {
        Out v = 0;
        r = std::from_chars(b, q, v);
        out[i] = v;
      }
      if (r.ec != std::errc() || r.ptr != q)
      {
        this->Fail(where, "bad number '" + std::string(p, std::min<size_t>(q - p, 40)) + "'");
      }
      p = q;
    }
    return out;
  }
  const std::string raw = this->DecodeRaw(array, type, count, where);
  std::vector<Out> out(static_cast<size_t>(count));
  const unsigned char* p = reinterpret_cast<const unsigned char*>(raw.data());
  const size_t n = SizeOf(type);
  const bool swap = this->BigEndian;
  if (!swap &&
    ((type == Scalar::Float32 && std::is_same<Out, float>::value) ||
      (type == Scalar::Float64 && std::is_same<Out, double>::value) ||
      (type == Scalar::Int64 && wantInt && sizeof(Out) == 8)))
  {
    std::memcpy(out.data(), p, static_cast<size_t>(count) * n);
    return out;
  }
  for (uint64_t i = 0; i < count; ++i, p += n)
  {
    const uint64_t u = LoadUnsigned(p, n, swap);
    switch (type)
    {
      case Scalar::Int8:
        out[i] = static_cast<Out>(static_cast<int8_t>(u));
        break;
      case Scalar::Int16:
        out[i] = static_cast<Out>(static_cast<int16_t>(u));
        break;
      case Scalar::Int32:
        out[i] = static_cast<Out>(static_cast<int32_t>(u));
        break;
      case Scalar::Int64:
        out[i] = static_cast<Out>(static_cast<int64_t>(u));
        break;
      case Scalar::UInt64:
        if (wantInt && u > uint64_t(std::numeric_limits<int64_t>::max()))
        {
          this->Fail(where, "index " + std::to_string(u) + " is out of range");
        }
        out[i] = static_cast<Out>(u);
        break;
      case Scalar::Float32:
      {
        const uint32_t u32 = static_cast<uint32_t>(u);
        float f;
        std::memcpy(&f, &u32, 4);
        out[i] = static_cast<Out>(f);
        break;
      }
      case Scalar::Float64:
      {
        double d;
        std::memcpy(&d, &u, 8);
        out[i] = static_cast<Out>(d);
        break;
      }
      default: // unsigned 8, 16, 32
        out[i] = static_cast<Out>(u);
    }
  }
  return out;
}

vtkSmartPointer<vtkCellArray> VtpParser::ReadCells(
  const XmlElement* element, uint64_t numCells, const std::string& where)
{
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->InsertNextValue(0);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  if (numCells == 0)
  {
    cells->SetData(offsets, conn);
    return cells;
  }
  if (!element)
  {
    this->Fail(where, "is missing, but the Piece announces " + std::to_string(numCells) + " cells");
  }
  const XmlElement* offsetsArray = nullptr;
  const XmlElement* connArray = nullptr;
  for (const auto& c : element->Children)
  {
    const std::string* name = c->Attribute("Name");
    if (c->Name == "DataArray" && name)
    {
      offsetsArray = *name == "offsets" ? c.get() : offsetsArray;
      connArray = *name == "connectivity" ? c.get() : connArray;
    }
  }
  if (!offsetsArray || !connArray)
  {
    this->Fail(where, "lacks its 'offsets' or 'connectivity' DataArray");
  }
  const std::string ow = where + " DataArray 'offsets'";
  const std::string cw = where + " DataArray 'connectivity'";
  this->ArrayType(*offsetsArray, 1, ow);
  this->ArrayType(*connArray, 1, cw);
  // Each cell takes at least a byte in the file (an ASCII digit and a space, or compressed):
  // a larger count cannot be honest.
  if (numCells > this->Bytes.size() * 1100)
  {
    this->Fail(where, "announces " + std::to_string(numCells) + " cells, more than the file holds");
  }
  const std::vector<vtkIdType> ends = this->ReadValues<vtkIdType>(*offsetsArray, numCells, ow);
  vtkIdType previous = 0;
  for (uint64_t i = 0; i < numCells; ++i)
  {
    if (ends[i] < previous)
    {
      this->Fail(ow, "offset " + std::to_string(i) + " is smaller than the one before");
    }
    previous = ends[i];
  }
  const uint64_t numIds = static_cast<uint64_t>(previous);
  if (numIds > this->Bytes.size() * 1100)
  {
    this->Fail(ow, "announces " + std::to_string(numIds) + " indices, more than the file holds");
  }
  const std::vector<vtkIdType> ids = this->ReadValues<vtkIdType>(*connArray, numIds, cw);
  conn->SetNumberOfValues(static_cast<vtkIdType>(numIds));
  std::copy(ids.begin(), ids.end(), conn->GetPointer(0));
  offsets->SetNumberOfValues(static_cast<vtkIdType>(numCells + 1));
  std::copy(ends.begin(), ends.end(), offsets->GetPointer(1));
  cells->SetData(offsets, conn);
  return cells;
}

PieceData VtpParser::ReadPiece(const XmlElement& piece, const std::string& where)
{
  PieceData data;
  const uint64_t numPoints = this->CountAttribute(piece, "NumberOfPoints", where);
  const uint64_t limit = this->Bytes.size() * 1100;
  if (numPoints > limit / 3)
  {
    this->Fail(
      where, "announces " + std::to_string(numPoints) + " points, more than the file holds");
  }
  const XmlElement* points = piece.Child("Points");
  if (numPoints > 0)
  {
    const XmlElement* array = points ? points->Child("DataArray") : nullptr;
    if (!array)
    {
      this->Fail(where + " Points", "has no DataArray");
    }
    const std::string* name = array->Attribute("Name");
    const std::string aw =
      where + " Points DataArray '" + (name ? name->substr(0, 40) : std::string()) + "'";
    const Scalar type = this->ArrayType(*array, 3, aw);
    if (type == Scalar::Float32)
    {
      auto a = vtkSmartPointer<vtkFloatArray>::New();
      a->SetNumberOfComponents(3);
      const std::vector<float> values = this->ReadValues<float>(*array, numPoints * 3, aw);
      a->SetNumberOfTuples(static_cast<vtkIdType>(numPoints));
      std::copy(values.begin(), values.end(), a->GetPointer(0));
      data.Points = a;
    }
    else
    {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetNumberOfComponents(3);
      const std::vector<double> values = this->ReadValues<double>(*array, numPoints * 3, aw);
      a->SetNumberOfTuples(static_cast<vtkIdType>(numPoints));
      std::copy(values.begin(), values.end(), a->GetPointer(0));
      data.Points = a;
    }
  }
  const char* kinds[4] = { "Verts", "Lines", "Strips", "Polys" };
  for (int k = 0; k < 4; ++k)
  {
    const uint64_t n =
      this->CountAttribute(piece, (std::string("NumberOf") + kinds[k]).c_str(), where);
    if (k >= 2) // strips and polygons: at least one triangle each, checked before reading
    {
      this->Triangles += n;
      CheckTriangles(this->Path, this->Triangles);
    }
    CheckCancelled("reading " + this->Path);
    data.Cells[k] = this->ReadCells(piece.Child(kinds[k]), n, where + " " + kinds[k]);
  }
  const XmlElement* pointData = piece.Child("PointData");
  const std::string* normalsName = pointData ? pointData->Attribute("Normals") : nullptr;
  if (normalsName && numPoints > 0)
  {
    const XmlElement* array = nullptr;
    for (const auto& c : pointData->Children)
    {
      const std::string* name = c->Attribute("Name");
      if (c->Name == "DataArray" && name && *name == *normalsName)
      {
        array = c.get();
        break;
      }
    }
    const std::string aw = where + " PointData DataArray '" + normalsName->substr(0, 40) + "'";
    if (!array)
    {
      this->Fail(aw, "is named as the normals but is not there");
    }
    const Scalar type = this->ArrayType(*array, 3, aw);
    if (type == Scalar::Float64)
    {
      auto a = vtkSmartPointer<vtkDoubleArray>::New();
      a->SetNumberOfComponents(3);
      const std::vector<double> values = this->ReadValues<double>(*array, numPoints * 3, aw);
      a->SetNumberOfTuples(static_cast<vtkIdType>(numPoints));
      std::copy(values.begin(), values.end(), a->GetPointer(0));
      data.Normals = a;
    }
    else
    {
      auto a = vtkSmartPointer<vtkFloatArray>::New();
      a->SetNumberOfComponents(3);
      const std::vector<float> values = this->ReadValues<float>(*array, numPoints * 3, aw);
      a->SetNumberOfTuples(static_cast<vtkIdType>(numPoints));
      std::copy(values.begin(), values.end(), a->GetPointer(0));
      data.Normals = a;
    }
    data.Normals->SetName(normalsName->c_str());
  }
  if (const XmlElement* cellData = piece.Child("CellData"))
  {
    uint64_t numCells = 0;
    for (int k = 0; k < 4; ++k)
    {
      numCells += static_cast<uint64_t>(data.Cells[k]->GetNumberOfCells());
    }
    for (const auto& c : cellData->Children)
    {
      const std::string* name = c->Attribute("Name");
      if (c->Name == "DataArray" && name && *name == "cut_surface" && numCells > 0)
      {
        const std::string aw = where + " CellData DataArray 'cut_surface'";
        this->ArrayType(*c, 1, aw);
        const std::vector<float> values = this->ReadValues<float>(*c, numCells, aw);
        auto a = vtkSmartPointer<vtkUnsignedCharArray>::New();
        a->SetName("cut_surface");
        a->SetNumberOfTuples(static_cast<vtkIdType>(numCells));
        for (size_t i = 0; i < values.size(); ++i)
        {
          a->SetValue(static_cast<vtkIdType>(i), values[i] > 0.5f ? 1 : 0);
        }
        data.CutSurface = a;
        break;
      }
    }
  }
  return data;
}

std::vector<RawPart> VtpParser::Parse()
{
  this->ParseXml();
  const XmlElement& root = *this->Tree.Root;
  const std::string* type = root.Attribute("type");
  if (root.Name != "VTKFile" || !type || *type != "PolyData")
  {
    this->Fail("", "not a VTK XML PolyData (.vtp) file (no <VTKFile type=\"PolyData\">)");
  }
  if (const std::string* order = root.Attribute("byte_order"))
  {
    if (*order != "LittleEndian" && *order != "BigEndian")
    {
      this->Fail("VTKFile", "unknown byte_order '" + order->substr(0, 40) + "'");
    }
    this->BigEndian = *order == "BigEndian";
  }
  if (const std::string* header = root.Attribute("header_type"))
  {
    if (*header != "UInt32" && *header != "UInt64")
    {
      this->Fail("VTKFile", "unknown header_type '" + header->substr(0, 40) + "'");
    }
    this->HeaderBytes = *header == "UInt64" ? 8 : 4;
  }
  if (const std::string* compressor = root.Attribute("compressor"))
  {
    if (!compressor->empty() && *compressor != "vtkZLibDataCompressor")
    {
      this->Fail("VTKFile",
        "compressor '" + compressor->substr(0, 40) +
          "' is not supported (only vtkZLibDataCompressor)");
    }
    this->Compressed = !compressor->empty();
  }
  const XmlElement* polyData = root.Child("PolyData");
  if (!polyData)
  {
    this->Fail("VTKFile", "has no PolyData element");
  }
  std::vector<PieceData> pieces;
  for (const auto& c : polyData->Children)
  {
    if (c->Name == "Piece")
    {
      pieces.push_back(this->ReadPiece(*c, "Piece " + std::to_string(pieces.size())));
    }
  }

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  if (pieces.size() == 1)
  {
    PieceData& p = pieces[0];
    if (p.Points)
    {
      vtkNew<vtkPoints> points;
      points->SetData(p.Points);
      mesh->SetPoints(points);
    }
    mesh->SetVerts(p.Cells[0]);
    mesh->SetLines(p.Cells[1]);
    mesh->SetStrips(p.Cells[2]);
    mesh->SetPolys(p.Cells[3]);
    if (p.Normals)
    {
      mesh->GetPointData()->SetNormals(p.Normals);
    }
    if (p.CutSurface)
    {
      mesh->GetCellData()->AddArray(p.CutSurface);
    }
  }
  else if (pieces.size() > 1)
  {
    // Pieces are appended into one mesh, as VTK's reader does: point indices shift by the
    // points of the pieces before.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> normals;
    normals->SetNumberOfComponents(3);
    bool allNormals = true;
    vtkSmartPointer<vtkCellArray> cells[4];
    for (auto& c : cells)
    {
      c = vtkSmartPointer<vtkCellArray>::New();
    }
    for (const PieceData& p : pieces)
    {
      const vtkIdType base = points->GetNumberOfPoints();
      const vtkIdType n = p.Points ? p.Points->GetNumberOfTuples() : 0;
      for (vtkIdType i = 0; i < n; ++i)
      {
        points->InsertNextPoint(p.Points->GetTuple3(i));
      }
      allNormals = allNormals && (n == 0 || p.Normals);
      if (allNormals)
      {
        for (vtkIdType i = 0; i < n; ++i)
        {
          normals->InsertNextTuple(p.Normals->GetTuple3(i));
        }
      }
      std::vector<vtkIdType> ids;
      for (int k = 0; k < 4; ++k)
      {
        auto it = vtk::TakeSmartPointer(p.Cells[k]->NewIterator());
        for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
        {
          vtkIdType size;
          const vtkIdType* pts;
          it->GetCurrentCell(size, pts);
          ids.assign(pts, pts + size);
          for (auto& id : ids)
          {
            // Out-of-range indices stay out of range, for CleanPartMesh to report.
            id = (id >= 0 && id < n) ? id + base : -1;
          }
          cells[k]->InsertNextCell(size, ids.data());
        }
      }
    }
    mesh->SetPoints(points);
    mesh->SetVerts(cells[0]);
    mesh->SetLines(cells[1]);
    mesh->SetStrips(cells[2]);
    mesh->SetPolys(cells[3]);
    if (allNormals && normals->GetNumberOfTuples() == points->GetNumberOfPoints())
    {
      normals->SetName("Normals");
      mesh->GetPointData()->SetNormals(normals);
    }
  }
  RawPart part;
  part.Name = PartNameFromPath(this->Path);
  part.Mesh = mesh;
  std::vector<RawPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

} // namespace

std::vector<RawPart> ReadVtpParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  VtpParser parser(bytes, path);
  return parser.Parse();
}

} // namespace cw
