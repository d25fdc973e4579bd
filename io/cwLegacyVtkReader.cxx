// Legacy VTK (.vtk) POLYDATA reader, versions 1.0 to 5.1, ASCII and BINARY (big-endian).
//
// Hand-written because VTK 9.1's vtkPolyDataReader dereferences null on mutated files (our
// libFuzzer run: vtkDataReader::ReadString from ReadMeshSimple, kept as
// tests/data/fuzz-crashes/vtkDataReader-ReadString-null.vtk) and trusts the counts in its
// headers. Here every count is checked against the bytes left before anything is allocated,
// every read is bounds-checked, and a malformed file is an InputError naming the keyword and
// the line (ASCII) or byte offset (binary).
//
// Reads POINTS (any numeric type), VERTICES, LINES, POLYGONS and TRIANGLE_STRIPS in the old
// layout ("POLYGONS n size", then records "k i0 .. ik-1") and the 5.x layout ("POLYGONS
// nOffsets nConn", then OFFSETS and CONNECTIVITY arrays), and the point normals of
// POINT_DATA. Every other attribute, FIELD array and METADATA block is skipped by its declared
// type and count, which in binary files must be exact.
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string_view>

namespace cw
{
namespace
{

enum class Type
{
  Bit,
  UInt8,
  Int8,
  UInt16,
  Int16,
  UInt32,
  Int32,
  UInt64,
  Int64,
  Float32,
  Float64,
  String,
  Invalid
};

std::string Lower(std::string_view s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string Upper(std::string_view s)
{
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

Type ParseType(std::string_view name)
{
  const std::string t = Lower(name);
  if (t.rfind("vtktype", 0) == 0) // fixed-size names: vtktypeint8 .. vtktypeuint64
  {
    static const std::pair<const char*, Type> sized[] = { { "vtktypeint8", Type::Int8 },
      { "vtktypeuint8", Type::UInt8 }, { "vtktypeint16", Type::Int16 },
      { "vtktypeuint16", Type::UInt16 }, { "vtktypeint32", Type::Int32 },
      { "vtktypeuint32", Type::UInt32 }, { "vtktypeint64", Type::Int64 },
      { "vtktypeuint64", Type::UInt64 }, { "vtktypefloat32", Type::Float32 },
      { "vtktypefloat64", Type::Float64 } };
    for (const auto& s : sized)
    {
      if (t == s.first)
      {
        return s.second;
      }
    }
    return Type::Invalid;
  }
  if (t == "bit")
    return Type::Bit;
  if (t == "unsigned_char")
    return Type::UInt8;
  if (t == "char" || t == "signed_char")
    return Type::Int8;
  if (t == "unsigned_short")
    return Type::UInt16;
  if (t == "short")
    return Type::Int16;
  if (t == "unsigned_int")
    return Type::UInt32;
  // vtkDataWriter writes vtkIdType arrays as 32-bit ints.
  if (t == "int" || t == "vtkidtype")
    return Type::Int32;
  if (t == "unsigned_long" || t == "unsigned_long_long" || t == "unsigned___int64")
    return Type::UInt64;
  if (t == "long" || t == "long_long" || t == "__int64")
    return Type::Int64;
  if (t == "float")
    return Type::Float32;
  if (t == "double")
    return Type::Float64;
  if (t == "string" || t == "utf8_string")
    return Type::String;
  return Type::Invalid;
}

size_t SizeOf(Type t)
{
  switch (t)
  {
    case Type::UInt8:
    case Type::Int8:
      return 1;
    case Type::UInt16:
    case Type::Int16:
      return 2;
    case Type::UInt32:
    case Type::Int32:
    case Type::Float32:
      return 4;
    case Type::UInt64:
    case Type::Int64:
    case Type::Float64:
      return 8;
    default:
      return 0;
  }
}

bool IsSpace(char c)
{
  return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v';
}

/// Big-endian value of type t at p, as double (coordinates, normals).
double BinaryAsDouble(Type t, const unsigned char* p)
{
  uint64_t u = 0;
  const size_t n = SizeOf(t);
  for (size_t k = 0; k < n; ++k)
  {
    u = (u << 8) | p[k];
  }
  switch (t)
  {
    case Type::UInt8:
    case Type::UInt16:
    case Type::UInt32:
    case Type::UInt64:
      return static_cast<double>(u);
    case Type::Int8:
      return static_cast<int8_t>(u);
    case Type::Int16:
      return static_cast<int16_t>(u);
    case Type::Int32:
      return static_cast<int32_t>(u);
    case Type::Int64:
      return static_cast<double>(static_cast<int64_t>(u));
    case Type::Float32:
    {
      const uint32_t u32 = static_cast<uint32_t>(u);
      float f;
      std::memcpy(&f, &u32, 4);
      return f;
    }
    case Type::Float64:
    {
      double d;
      std::memcpy(&d, &u, 8);
      return d;
    }
    default:
      return 0;
  }
}

/// The file's bytes and a position in them; every read is checked against the end.
class LegacyParser
{
public:
  LegacyParser(const std::string& bytes, const std::string& path)
    : Bytes(bytes)
    , Path(path)
  {
  }

  std::vector<RawPart> Parse();

private:
  // --- errors -----------------------------------------------------------------------------
  [[noreturn]] void Fail(const std::string& keyword, const std::string& problem) const
  {
    std::string where;
    if (this->Binary)
    {
      where = "byte " + std::to_string(this->Pos);
    }
    else
    {
      const size_t line = 1 +
        static_cast<size_t>(std::count(this->Bytes.begin(),
          this->Bytes.begin() +
            static_cast<std::ptrdiff_t>(std::min(this->Pos, this->Bytes.size())),
          '\n'));
      where = "line " + std::to_string(line);
    }
    throw InputError(this->Path, "",
      "legacy VTK, " + where + (keyword.empty() ? "" : ", " + keyword) + ": " + problem);
  }

  // --- tokens and lines -------------------------------------------------------------------
  size_t Remaining() const { return this->Bytes.size() - this->Pos; }

  /// The next whitespace-separated word; empty at the end of the file.
  std::string_view Token()
  {
    const char* data = this->Bytes.data();
    const size_t end = this->Bytes.size();
    while (this->Pos < end && IsSpace(data[this->Pos]))
    {
      ++this->Pos;
    }
    const size_t start = this->Pos;
    while (this->Pos < end && !IsSpace(data[this->Pos]))
    {
      ++this->Pos;
    }
    return std::string_view(data + start, this->Pos - start);
  }

  std::string_view PeekToken()
  {
    const size_t keep = this->Pos;
    std::string_view t = this->Token();
    this->Pos = keep;
    return t;
  }

  /// The rest of the current line, without its newline (which is consumed).
  std::string_view Line()
  {
    const size_t start = this->Pos;
    const size_t nl = this->Bytes.find('\n', this->Pos);
    const size_t stop = nl == std::string::npos ? this->Bytes.size() : nl;
    this->Pos = nl == std::string::npos ? this->Bytes.size() : nl + 1;
    return std::string_view(this->Bytes.data() + start, stop - start);
  }

  std::string_view Required(const std::string& keyword, const char* what)
  {
    std::string_view t = this->Token();
    if (t.empty())
    {
      this->Fail(keyword, std::string("the file ends where ") + what + " should be");
    }
    return t;
  }

  uint64_t Count(const std::string& keyword, const char* what)
  {
    std::string_view t = this->Required(keyword, what);
    uint64_t v = 0;
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    {
      this->Fail(keyword,
        std::string("expected ") + what + " (a count), found '" + std::string(t.substr(0, 40)) +
          "'");
    }
    return v;
  }

  Type ValueType(const std::string& keyword)
  {
    std::string_view t = this->Required(keyword, "the data type");
    const Type type = ParseType(t);
    if (type == Type::Invalid)
    {
      this->Fail(keyword, "unknown data type '" + std::string(t.substr(0, 40)) + "'");
    }
    return type;
  }

  // --- values -----------------------------------------------------------------------------
  /// Fails unless count values of type t can be in the rest of the file. Called before
  /// anything is allocated for them.
  void CheckFits(Type t, uint64_t count, const std::string& keyword) const
  {
    if (!this->Binary)
    {
      // Every ASCII value takes a character and a separator.
      if (count > (this->Remaining() + 1) / 2)
      {
        this->Fail(keyword,
          "announces " + std::to_string(count) + " values but only " +
            std::to_string(this->Remaining()) + " bytes are left");
      }
      return;
    }
    const uint64_t need = this->BinarySize(t, count);
    if (need > this->Remaining())
    {
      this->Fail(keyword,
        "announces " + std::to_string(count) + " values (" + std::to_string(need) +
          " bytes) but only " + std::to_string(this->Remaining()) + " bytes are left");
    }
  }

  static uint64_t BinarySize(Type t, uint64_t count)
  {
    if (t == Type::Bit)
    {
      return count / 8 + (count % 8 ? 1 : 0);
    }
    uint64_t need = 0;
    if (__builtin_mul_overflow(count, static_cast<uint64_t>(SizeOf(t)), &need))
    {
      return std::numeric_limits<uint64_t>::max();
    }
    return need;
  }

  /// Checks that the values fit and, in binary files, moves to the first byte of the block
  /// (after the keyword line's newline). Returns the block's size in bytes (0 for ASCII).
  size_t BeginBlock(Type t, uint64_t count, const std::string& keyword)
  {
    if (this->Binary)
    {
      this->Line();
    }
    this->CheckFits(t, count, keyword);
    return this->Binary ? static_cast<size_t>(BinarySize(t, count)) : 0;
  }

  double AsciiDouble(const std::string& keyword, bool asFloat)
  {
    std::string_view t = this->Token();
    if (t.empty())
    {
      this->Fail(keyword, "the file ends before all the values announced");
    }
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (*b == '+')
    {
      ++b;
    }
    double v = 0;
    std::from_chars_result r;
    if (asFloat)
    {
      float f = 0;
      r = std::from_chars(b, e, f);
      v = f;
    }
    else
    {
      r = std::from_chars(b, e, v);
    }
    // from_chars accepts "nan" and "inf"; VTK's stream reads do not, and neither do we.
    if (r.ec != std::errc() || r.ptr != e ||
      std::string_view(b, static_cast<size_t>(e - b)).find_first_not_of("0123456789.eE+-") !=
        std::string_view::npos)
    {
      this->Fail(keyword, "bad number '" + std::string(t.substr(0, 40)) + "'");
    }
    return v;
  }

  int64_t AsciiInt(const std::string& keyword)
  {
    std::string_view t = this->Token();
    if (t.empty())
    {
      this->Fail(keyword, "the file ends before all the values announced");
    }
    const char* b = t.data();
    const char* e = t.data() + t.size();
    if (*b == '+')
    {
      ++b;
    }
    int64_t v = 0;
    auto r = std::from_chars(b, e, v);
    if (r.ec != std::errc() || r.ptr != e)
    {
      this->Fail(keyword, "bad integer '" + std::string(t.substr(0, 40)) + "'");
    }
    return v;
  }

  /// count values as floating point into out (float or double).
  template <typename Real>
  void ReadReals(Type t, uint64_t count, Real* out, const std::string& keyword)
  {
    if (t == Type::Bit || t == Type::String)
    {
      this->Fail(keyword, "needs numbers, not bit or string data");
    }
    const size_t bytes = this->BeginBlock(t, count, keyword);
    if (!this->Binary)
    {
      const bool asFloat = t == Type::Float32 && std::is_same<Real, float>::value;
      for (uint64_t i = 0; i < count; ++i)
      {
        out[i] = static_cast<Real>(this->AsciiDouble(keyword, asFloat));
      }
      return;
    }
    const unsigned char* p = reinterpret_cast<const unsigned char*>(this->Bytes.data()) + this->Pos;
    if (t == Type::Float32)
    {
      for (uint64_t i = 0; i < count; ++i, p += 4)
      {
        uint32_t u;
        std::memcpy(&u, p, 4);
        u = __builtin_bswap32(u);
        float f;
        std::memcpy(&f, &u, 4);
        out[i] = static_cast<Real>(f);
      }
    }
    else
    {
      const size_t n = SizeOf(t);
      for (uint64_t i = 0; i < count; ++i, p += n)
      {
        out[i] = static_cast<Real>(BinaryAsDouble(t, p));
      }
    }
    this->Pos += bytes;
  }

  /// count integer values (cell connectivity, offsets) into out.
  template <typename Int>
  void ReadInts(Type t, uint64_t count, Int* out, const std::string& keyword)
  {
    if (t == Type::Bit || t == Type::String || t == Type::Float32 || t == Type::Float64)
    {
      this->Fail(keyword, "needs integers");
    }
    const size_t bytes = this->BeginBlock(t, count, keyword);
    if (!this->Binary)
    {
      for (uint64_t i = 0; i < count; ++i)
      {
        out[i] = this->AsciiInt(keyword);
      }
      return;
    }
    const unsigned char* p = reinterpret_cast<const unsigned char*>(this->Bytes.data()) + this->Pos;
    const size_t n = SizeOf(t);
    for (uint64_t i = 0; i < count; ++i, p += n)
    {
      switch (t)
      {
        case Type::Int32:
        {
          uint32_t u;
          std::memcpy(&u, p, 4);
          out[i] = static_cast<int32_t>(__builtin_bswap32(u));
          break;
        }
        case Type::Int64:
        case Type::UInt64:
        {
          uint64_t u;
          std::memcpy(&u, p, 8);
          u = __builtin_bswap64(u);
          if (t == Type::UInt64 && u > uint64_t(std::numeric_limits<int64_t>::max()))
          {
            this->Fail(keyword, "index " + std::to_string(u) + " is out of range");
          }
          out[i] = static_cast<Int>(u);
          break;
        }
        default:
          out[i] = static_cast<Int>(BinaryAsDouble(t, p));
      }
    }
    this->Pos += bytes;
  }

  /// Moves past count values of type t without keeping them.
  void SkipValues(Type t, uint64_t count, const std::string& keyword)
  {
    if (t == Type::String)
    {
      this->SkipStrings(count, keyword);
      return;
    }
    const size_t bytes = this->BeginBlock(t, count, keyword);
    if (this->Binary)
    {
      this->Pos += bytes;
      return;
    }
    for (uint64_t i = 0; i < count; ++i)
    {
      if (this->Token().empty())
      {
        this->Fail(keyword, "the file ends before all the values announced");
      }
    }
  }

  /// String arrays: one (escaped) string a line in ASCII; in binary each string has a
  /// big-endian length of 1, 2, 4 or 8 bytes, chosen by the top two bits of its first byte.
  void SkipStrings(uint64_t count, const std::string& keyword)
  {
    this->Line();
    if (count > this->Remaining())
    {
      this->Fail(keyword,
        "announces " + std::to_string(count) + " strings but only " +
          std::to_string(this->Remaining()) + " bytes are left");
    }
    for (uint64_t i = 0; i < count; ++i)
    {
      if (!this->Binary)
      {
        if (this->Remaining() == 0)
        {
          this->Fail(keyword, "the file ends before all the strings announced");
        }
        this->Line();
        continue;
      }
      if (this->Remaining() == 0)
      {
        this->Fail(keyword, "the file ends before all the strings announced");
      }
      const unsigned char* p =
        reinterpret_cast<const unsigned char*>(this->Bytes.data()) + this->Pos;
      const int tag = p[0] >> 6;
      const size_t lenBytes = tag == 3 ? 1 : tag == 2 ? 2 : tag == 1 ? 4 : 8;
      if (lenBytes > this->Remaining())
      {
        this->Fail(keyword, "the file ends inside a string length");
      }
      uint64_t len = p[0] & (tag == 0 ? 0xFF : 0x3F);
      for (size_t k = 1; k < lenBytes; ++k)
      {
        len = (len << 8) | p[k];
      }
      this->Pos += lenBytes;
      if (len > this->Remaining())
      {
        this->Fail(keyword, "a string of " + std::to_string(len) + " bytes runs past the end");
      }
      this->Pos += static_cast<size_t>(len);
    }
  }

  /// After "METADATA": lines up to the first empty one (COMPONENT_NAMES, INFORMATION keys).
  void SkipMetadata()
  {
    this->Line();
    while (this->Remaining() > 0)
    {
      std::string_view line = this->Line();
      if (std::all_of(line.begin(), line.end(), IsSpace))
      {
        break;
      }
    }
  }

  /// "FIELD name numArrays", then per array "name numComponents numTuples type" and its data.
  void SkipField()
  {
    const std::string keyword = "FIELD";
    this->Required(keyword, "the field name");
    const uint64_t arrays = this->Count(keyword, "the number of arrays");
    if (arrays > this->Remaining())
    {
      this->Fail(
        keyword, "announces " + std::to_string(arrays) + " arrays, more than the file holds");
    }
    for (uint64_t a = 0; a < arrays; ++a)
    {
      std::string_view name = this->Required(keyword, "an array name");
      if (Lower(name) == "metadata")
      {
        this->SkipMetadata();
        --a;
        continue;
      }
      if (name == "NULL_ARRAY")
      {
        continue;
      }
      const std::string arrayKeyword = "FIELD array '" + std::string(name.substr(0, 40)) + "'";
      const uint64_t comps = this->Count(arrayKeyword, "the number of components");
      const uint64_t tuples = this->Count(arrayKeyword, "the number of tuples");
      const Type t = this->ValueType(arrayKeyword);
      uint64_t values = 0;
      if (__builtin_mul_overflow(comps, tuples, &values))
      {
        this->Fail(arrayKeyword, "its size overflows");
      }
      this->SkipValues(t, values, arrayKeyword);
    }
  }

  // --- sections ---------------------------------------------------------------------------
  vtkSmartPointer<vtkCellArray> ReadCells(const std::string& keyword);
  void ReadAttribute(const std::string& kw, uint64_t n, bool pointSection);

  const std::string& Bytes;
  const std::string& Path;
  size_t Pos = 0;
  bool Binary = false;
  int MajorVersion = 0;
  uint64_t Triangles = 0; ///< polygon and strip cells announced so far (the triangle cap)

  vtkSmartPointer<vtkPoints> Points;
  vtkSmartPointer<vtkCellArray> Cells[4]; // verts, lines, polys, strips
  vtkSmartPointer<vtkDataArray> Normals;
};

vtkSmartPointer<vtkCellArray> LegacyParser::ReadCells(const std::string& keyword)
{
  const uint64_t a = this->Count(keyword, "the number of cells (or offsets)");
  const uint64_t b = this->Count(keyword, "the size of the connectivity");
  if (keyword == "POLYGONS" || keyword == "TRIANGLE_STRIPS")
  {
    // The header's cell count (each at least one triangle), before allocating for it.
    const uint64_t cells = this->MajorVersion >= 5 && a > 0 ? a - 1 : a;
    this->Triangles += cells;
    CheckTriangles(this->Path, this->Triangles);
  }
  CheckCancelled("reading " + this->Path);
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  auto conn = vtkSmartPointer<vtkIdTypeArray>::New();
  static_assert(sizeof(vtkIdType) == sizeof(int64_t), "indices are read as 64-bit");

  if (this->MajorVersion >= 5)
  {
    if (Lower(this->PeekToken()) != "offsets")
    {
      if (a == 0 && b == 0)
      {
        offsets->InsertNextValue(0);
        auto cells = vtkSmartPointer<vtkCellArray>::New();
        cells->SetData(offsets, conn);
        return cells;
      }
      this->Fail(keyword, "expected OFFSETS (file version 5 layout)");
    }
    this->Token();
    const Type ot = this->ValueType(keyword + " OFFSETS");
    this->CheckFits(ot, a, keyword + " OFFSETS");
    offsets->SetNumberOfValues(static_cast<vtkIdType>(a));
    this->ReadInts(ot, a, offsets->GetPointer(0), keyword + " OFFSETS");
    while (Lower(this->PeekToken()) == "metadata")
    {
      this->Token();
      this->SkipMetadata();
    }
    if (Lower(this->Token()) != "connectivity")
    {
      this->Fail(keyword, "expected CONNECTIVITY after the OFFSETS");
    }
    const Type ct = this->ValueType(keyword + " CONNECTIVITY");
    this->CheckFits(ct, b, keyword + " CONNECTIVITY");
    conn->SetNumberOfValues(static_cast<vtkIdType>(b));
    this->ReadInts(ct, b, conn->GetPointer(0), keyword + " CONNECTIVITY");
    if (a == 0)
    {
      if (b != 0)
      {
        this->Fail(keyword, "connectivity without offsets");
      }
      offsets->InsertNextValue(0);
    }
    else
    {
      const vtkIdType* o = offsets->GetPointer(0);
      if (o[0] != 0)
      {
        this->Fail(keyword, "the first offset is " + std::to_string(o[0]) + ", not 0");
      }
      for (uint64_t i = 1; i < a; ++i)
      {
        if (o[i] < o[i - 1])
        {
          this->Fail(keyword, "offset " + std::to_string(i) + " is smaller than the one before");
        }
      }
      if (static_cast<uint64_t>(o[a - 1]) != b)
      {
        this->Fail(keyword,
          "the last offset is " + std::to_string(o[a - 1]) + " but the connectivity has " +
            std::to_string(b) + " entries");
      }
    }
  }
  else
  {
    // Old layout: a records "k i0 .. ik-1" in b integers.
    if (b < a)
    {
      this->Fail(
        keyword, std::to_string(a) + " cells cannot fit in " + std::to_string(b) + " integers");
    }
    this->CheckFits(Type::Int32, b, keyword);
    std::vector<int64_t> records(static_cast<size_t>(b));
    this->ReadInts(Type::Int32, b, records.data(), keyword);
    offsets->SetNumberOfValues(static_cast<vtkIdType>(a + 1));
    conn->SetNumberOfValues(static_cast<vtkIdType>(b - a));
    vtkIdType* o = offsets->GetPointer(0);
    vtkIdType* c = conn->GetPointer(0);
    size_t r = 0;
    vtkIdType used = 0;
    o[0] = 0;
    for (uint64_t i = 0; i < a; ++i)
    {
      const int64_t k = records[r++];
      // Each cell after this one needs at least its count: so the ids fit in conn.
      if (k < 0 || static_cast<uint64_t>(k) > (b - r) - (a - i - 1))
      {
        this->Fail(keyword,
          "cell " + std::to_string(i) + " announces " + std::to_string(k) +
            " points, more than the " + std::to_string(b) + " integers declared hold");
      }
      std::copy(records.begin() + static_cast<std::ptrdiff_t>(r),
        records.begin() + static_cast<std::ptrdiff_t>(r + static_cast<size_t>(k)), c + used);
      r += static_cast<size_t>(k);
      used += k;
      o[i + 1] = used;
    }
    if (r != b)
    {
      this->Fail(keyword,
        std::to_string(a) + " cells use " + std::to_string(r) + " integers, not the " +
          std::to_string(b) + " declared");
    }
  }
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, conn);
  return cells;
}

void LegacyParser::ReadAttribute(const std::string& kw, uint64_t n, bool pointSection)
{
  const std::string k = Lower(kw);
  const std::string key = Upper(k.substr(0, 40));
  auto times = [&](uint64_t count, uint64_t per)
  {
    uint64_t v = 0;
    if (__builtin_mul_overflow(count, per, &v))
    {
      this->Fail(key, "its size overflows");
    }
    return v;
  };
  if (k == "scalars")
  {
    this->Required(key, "the array name");
    const Type t = this->ValueType(key);
    uint64_t comps = 1;
    std::string_view next = this->Required(key, "LOOKUP_TABLE");
    if (Lower(next) != "lookup_table")
    {
      auto r = std::from_chars(next.data(), next.data() + next.size(), comps);
      if (r.ec != std::errc() || r.ptr != next.data() + next.size() || comps < 1)
      {
        this->Fail(key, "bad number of components '" + std::string(next.substr(0, 40)) + "'");
      }
      next = this->Required(key, "LOOKUP_TABLE");
    }
    if (Lower(next) != "lookup_table")
    {
      this->Fail(key, "expected LOOKUP_TABLE, found '" + std::string(next.substr(0, 40)) + "'");
    }
    this->Required(key, "the lookup table name");
    this->SkipValues(t, times(n, comps), key);
  }
  else if (k == "color_scalars")
  {
    this->Required(key, "the array name");
    const uint64_t comps = this->Count(key, "the number of values");
    this->SkipValues(this->Binary ? Type::UInt8 : Type::Float32, times(n, comps), key);
  }
  else if (k == "lookup_table")
  {
    this->Required(key, "the table name");
    const uint64_t size = this->Count(key, "the table size");
    this->SkipValues(this->Binary ? Type::UInt8 : Type::Float32, times(size, 4), key);
  }
  else if (k == "vectors" || k == "normals")
  {
    std::string_view name = this->Required(key, "the array name");
    const Type t = this->ValueType(key);
    if (k == "normals" && pointSection)
    {
      if (t == Type::Float64)
      {
        this->Normals = vtkSmartPointer<vtkDoubleArray>::New();
      }
      else
      {
        this->Normals = vtkSmartPointer<vtkFloatArray>::New();
      }
      this->Normals->SetName(std::string(name).c_str());
      this->Normals->SetNumberOfComponents(3);
      this->CheckFits(t, times(n, 3), key);
      this->Normals->SetNumberOfTuples(static_cast<vtkIdType>(n));
      if (t == Type::Float64)
      {
        this->ReadReals(
          t, n * 3, static_cast<vtkDoubleArray*>(this->Normals.Get())->GetPointer(0), key);
      }
      else
      {
        this->ReadReals(
          t, n * 3, static_cast<vtkFloatArray*>(this->Normals.Get())->GetPointer(0), key);
      }
    }
    else
    {
      this->SkipValues(t, times(n, 3), key);
    }
  }
  else if (k == "texture_coordinates")
  {
    this->Required(key, "the array name");
    const uint64_t dim = this->Count(key, "the dimension");
    if (dim < 1 || dim > 3)
    {
      this->Fail(key, "dimension " + std::to_string(dim) + " is not 1, 2 or 3");
    }
    const Type t = this->ValueType(key);
    this->SkipValues(t, times(n, dim), key);
  }
  else if (k == "tensors" || k == "tensors6")
  {
    this->Required(key, "the array name");
    const Type t = this->ValueType(key);
    this->SkipValues(t, times(n, k == "tensors" ? 9 : 6), key);
  }
  else if (k == "global_ids" || k == "pedigree_ids" || k == "edge_flags")
  {
    this->Required(key, "the array name");
    const Type t = this->ValueType(key);
    this->SkipValues(t, n, key);
  }
  else if (k == "field")
  {
    this->SkipField();
  }
  else
  {
    this->Fail(key, "unknown keyword in " + std::string(pointSection ? "POINT_DATA" : "CELL_DATA"));
  }
}

std::vector<RawPart> LegacyParser::Parse()
{
  static const char magic[] = "# vtk DataFile Version";
  if (this->Bytes.compare(0, sizeof(magic) - 1, magic) != 0)
  {
    throw InputError(this->Path, "", "not a legacy VTK file (no '# vtk DataFile Version' line)");
  }
  this->Pos = sizeof(magic) - 1;
  {
    const std::string_view versionLine = this->Line();
    const char* b = versionLine.data();
    const char* e = b + versionLine.size();
    while (b < e && IsSpace(*b))
    {
      ++b;
    }
    int major = -1;
    auto r = std::from_chars(b, e, major);
    if (r.ec != std::errc() || major < 1 || major > 5)
    {
      this->Pos = 0;
      this->Fail("# vtk DataFile Version",
        "unsupported version '" + std::string(versionLine.substr(0, 20)) + "' (reads 1.0 to 5.1)");
    }
    this->MajorVersion = major;
  }
  if (this->Remaining() == 0)
  {
    this->Fail("", "the file ends after its first line (a title line is missing)");
  }
  this->Line(); // title
  {
    const std::string mode = Lower(this->Required("ASCII/BINARY", "ASCII or BINARY"));
    if (mode == "binary")
    {
      this->Binary = true;
    }
    else if (mode != "ascii")
    {
      this->Fail("", "expected ASCII or BINARY, found '" + mode.substr(0, 40) + "'");
    }
  }
  {
    const std::string kw = Lower(this->Required("DATASET", "DATASET"));
    if (kw != "dataset")
    {
      this->Fail("DATASET", "expected DATASET, found '" + kw.substr(0, 40) + "'");
    }
    const std::string type = Lower(this->Required("DATASET", "the dataset type"));
    if (type != "polydata")
    {
      throw InputError(this->Path, "",
        "legacy VTK file does not hold POLYDATA (DATASET " + Upper(type.substr(0, 40)) + ")");
    }
  }

  enum Section
  {
    Geometry,
    PointData,
    CellData
  } section = Geometry;
  uint64_t sectionCount = 0;
  const char* cellKeywords[4] = { "vertices", "lines", "polygons", "triangle_strips" };
  for (;;)
  {
    const std::string_view token = this->Token();
    if (token.empty())
    {
      break;
    }
    const std::string kw = Lower(token);
    const std::string key = Upper(token.substr(0, 40));
    int cellKind = -1;
    for (int c = 0; c < 4; ++c)
    {
      cellKind = kw == cellKeywords[c] ? c : cellKind;
    }
    if (kw == "points")
    {
      if (this->Points)
      {
        this->Fail(key, "appears twice");
      }
      const uint64_t n = this->Count(key, "the number of points");
      const Type t = this->ValueType(key);
      uint64_t values = 0;
      if (__builtin_mul_overflow(n, uint64_t(3), &values))
      {
        this->Fail(key, "its size overflows");
      }
      this->CheckFits(t, values, key);
      this->Points = vtkSmartPointer<vtkPoints>::New();
      if (t == Type::Float32)
      {
        vtkNew<vtkFloatArray> data;
        data->SetNumberOfComponents(3);
        data->SetNumberOfTuples(static_cast<vtkIdType>(n));
        this->ReadReals(t, values, data->GetPointer(0), key);
        this->Points->SetData(data);
      }
      else
      {
        vtkNew<vtkDoubleArray> data;
        data->SetNumberOfComponents(3);
        data->SetNumberOfTuples(static_cast<vtkIdType>(n));
        this->ReadReals(t, values, data->GetPointer(0), key);
        this->Points->SetData(data);
      }
    }
    else if (cellKind >= 0)
    {
      if (this->Cells[cellKind])
      {
        this->Fail(key, "appears twice");
      }
      this->Cells[cellKind] = this->ReadCells(key);
    }
    else if (kw == "point_data" || kw == "cell_data")
    {
      sectionCount = this->Count(key, "the number of values");
      section = kw == "point_data" ? PointData : CellData;
      const vtkIdType numPoints = this->Points ? this->Points->GetNumberOfPoints() : 0;
      if (section == PointData && sectionCount != static_cast<uint64_t>(numPoints))
      {
        this->Fail(key,
          "announces " + std::to_string(sectionCount) + " values for " + std::to_string(numPoints) +
            " points");
      }
    }
    else if (kw == "metadata")
    {
      this->SkipMetadata();
    }
    else if (kw == "field" && section == Geometry)
    {
      this->SkipField();
    }
    else if (section != Geometry)
    {
      this->ReadAttribute(kw, sectionCount, section == PointData);
    }
    else
    {
      this->Fail(key, "unknown keyword");
    }
  }

  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  if (this->Points)
  {
    mesh->SetPoints(this->Points);
  }
  if (this->Cells[0])
    mesh->SetVerts(this->Cells[0]);
  if (this->Cells[1])
    mesh->SetLines(this->Cells[1]);
  if (this->Cells[2])
    mesh->SetPolys(this->Cells[2]);
  if (this->Cells[3])
    mesh->SetStrips(this->Cells[3]);
  if (this->Normals)
  {
    const vtkIdType numPoints = this->Points ? this->Points->GetNumberOfPoints() : 0;
    if (this->Normals->GetNumberOfTuples() != numPoints)
    {
      throw InputError(this->Path, "",
        "legacy VTK: NORMALS has " + std::to_string(this->Normals->GetNumberOfTuples()) +
          " tuples for " + std::to_string(numPoints) + " points");
    }
    mesh->GetPointData()->SetNormals(this->Normals);
  }
  RawPart part;
  part.Name = PartNameFromPath(this->Path);
  part.Mesh = mesh;
  std::vector<RawPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

} // namespace

std::vector<RawPart> ReadLegacyVtkParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  LegacyParser parser(bytes, path);
  return parser.Parse();
}

} // namespace cw
