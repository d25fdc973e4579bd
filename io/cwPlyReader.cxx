// PLY reader (ASCII, binary little- and big-endian). Hand-written because VTK 9.1's vtkPLY
// frees an invalid pointer on truncated files (found by tests/unit/test_readers.cxx) and
// fills missing data with zeros otherwise; here every read is bounds-checked and a short
// file is an InputError. Reads the "vertex" element's x, y, z (and red, green, blue as point
// colours) and the "face" element's vertex_indices / vertex_index list; other elements and
// properties are skipped by their declared types.
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <charconv>
#include <cstring>
#include <sstream>

namespace cw
{
namespace
{

enum class Type
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
  Invalid
};

Type ParseType(const std::string& t)
{
  if (t == "char" || t == "int8")
    return Type::Int8;
  if (t == "uchar" || t == "uint8")
    return Type::UInt8;
  if (t == "short" || t == "int16")
    return Type::Int16;
  if (t == "ushort" || t == "uint16")
    return Type::UInt16;
  if (t == "int" || t == "int32")
    return Type::Int32;
  if (t == "uint" || t == "uint32")
    return Type::UInt32;
  if (t == "float" || t == "float32")
    return Type::Float32;
  if (t == "double" || t == "float64")
    return Type::Float64;
  return Type::Invalid;
}

size_t SizeOf(Type t)
{
  switch (t)
  {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
    default:
      return 0;
  }
}

struct Property
{
  std::string Name;
  Type ValueType = Type::Invalid;
  bool IsList = false;
  Type CountType = Type::Invalid;
};

struct Element
{
  std::string Name;
  uint64_t Count = 0;
  std::vector<Property> Properties;
};

/// Reads values from the body, ASCII or binary, never past its end.
class Body
{
public:
  Body(const std::string& bytes, size_t start, int format, const std::string& path)
    : Bytes(bytes)
    , Pos(start)
    , Format(format)
    , Path(path)
  {
  }

  double Read(Type t) { return this->Format == 0 ? this->ReadAscii() : this->ReadBinary(t); }

  size_t Remaining() const { return this->Bytes.size() - this->Pos; }

private:
  double ReadAscii()
  {
    const char* p = this->Bytes.data() + this->Pos;
    const char* end = this->Bytes.data() + this->Bytes.size();
    while (p < end && std::isspace(static_cast<unsigned char>(*p)))
    {
      ++p;
    }
    if (p == end)
    {
      throw InputError(this->Path, "", "truncated PLY: the data ends before the header's counts");
    }
    const char* q = p;
    while (q < end && !std::isspace(static_cast<unsigned char>(*q)))
    {
      ++q;
    }
    std::string token(p, q);
    char* stop = nullptr;
    double v = std::strtod(token.c_str(), &stop);
    if (!stop || *stop != '\0')
    {
      throw InputError(this->Path, "", "bad number '" + token.substr(0, 40) + "' in PLY data");
    }
    this->Pos = static_cast<size_t>(q - this->Bytes.data());
    return v;
  }

  double ReadBinary(Type t)
  {
    const size_t n = SizeOf(t);
    if (this->Remaining() < n)
    {
      throw InputError(this->Path, "", "truncated PLY: the data ends before the header's counts");
    }
    unsigned char b[8];
    std::memcpy(b, this->Bytes.data() + this->Pos, n);
    this->Pos += n;
    const bool big = this->Format == 2;
    if (big)
    {
      std::reverse(b, b + n);
    }
    switch (t)
    {
      case Type::Int8:
        return static_cast<int8_t>(b[0]);
      case Type::UInt8:
        return b[0];
      case Type::Int16:
      {
        int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::UInt16:
      {
        uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case Type::Int32:
      {
        int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::UInt32:
      {
        uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::Float32:
      {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case Type::Float64:
      {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
      default:
        return 0;
    }
  }

  const std::string& Bytes;
  size_t Pos;
  int Format; // 0 ascii, 1 little endian, 2 big endian
  const std::string& Path;
};

} // namespace

std::vector<RawPart> ReadPlyParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  if (bytes.compare(0, 3, "ply") != 0)
  {
    throw InputError(path, "", "not a PLY file (does not start with 'ply')");
  }
  const size_t headerEnd = bytes.find("end_header");
  if (headerEnd == std::string::npos)
  {
    throw InputError(path, "", "PLY header has no 'end_header'");
  }
  size_t bodyStart = bytes.find('\n', headerEnd);
  bodyStart = bodyStart == std::string::npos ? bytes.size() : bodyStart + 1;

  std::istringstream header(bytes.substr(0, headerEnd));
  std::string line;
  int format = -1;
  std::vector<Element> elements;
  int lineNo = 0;
  while (std::getline(header, line))
  {
    ++lineNo;
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    auto bad = [&](const std::string& what)
    { return InputError(path, "", "PLY header line " + std::to_string(lineNo) + ": " + what); };
    if (word == "format")
    {
      std::string fmt;
      ls >> fmt;
      format = fmt == "ascii"           ? 0
        : fmt == "binary_little_endian" ? 1
        : fmt == "binary_big_endian"    ? 2
                                        : -2;
      if (format == -2)
      {
        throw bad("unknown format '" + fmt + "'");
      }
    }
    else if (word == "element")
    {
      Element e;
      long long count = -1;
      ls >> e.Name >> count;
      if (!ls || count < 0)
      {
        throw bad("bad element line '" + line + "'");
      }
      e.Count = static_cast<uint64_t>(count);
      if (e.Name == "face")
      {
        CheckTriangles(path, e.Count); // every face is at least one triangle
      }
      elements.push_back(e);
    }
    else if (word == "property")
    {
      if (elements.empty())
      {
        throw bad("property before any element");
      }
      Property p;
      std::string t;
      ls >> t;
      if (t == "list")
      {
        std::string ct, vt;
        ls >> ct >> vt >> p.Name;
        p.IsList = true;
        p.CountType = ParseType(ct);
        p.ValueType = ParseType(vt);
        if (p.CountType == Type::Invalid || p.CountType == Type::Float32 ||
          p.CountType == Type::Float64 || p.ValueType == Type::Invalid)
        {
          throw bad("bad list property '" + line + "'");
        }
      }
      else
      {
        p.ValueType = ParseType(t);
        ls >> p.Name;
        if (p.ValueType == Type::Invalid)
        {
          throw bad("unknown property type '" + t + "'");
        }
      }
      elements.back().Properties.push_back(p);
    }
  }
  if (format < 0)
  {
    throw InputError(path, "", "PLY header has no 'format' line");
  }
  // Every element takes at least one byte (binary) or two characters (ASCII): a header that
  // announces more cannot be honest, and must not make us allocate for it.
  uint64_t minBytes = 0;
  for (const auto& e : elements)
  {
    minBytes += e.Count * (format == 0 ? 2 : 1) * std::max<size_t>(1, e.Properties.size());
  }
  if (minBytes > bytes.size() - std::min(bodyStart, bytes.size()))
  {
    throw InputError(
      path, "", "truncated PLY: the header announces more elements than the file holds");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetName("Colors");
  colors->SetNumberOfComponents(3);
  bool hasColors = false;
  Body body(bytes, bodyStart, format, path);
  std::vector<vtkIdType> ids;
  for (const auto& e : elements)
  {
    int ix = -1, iy = -1, iz = -1, ir = -1, ig = -1, ib = -1, ilist = -1;
    for (size_t k = 0; k < e.Properties.size(); ++k)
    {
      const std::string& n = e.Properties[k].Name;
      const int kk = static_cast<int>(k);
      ix = n == "x" ? kk : ix;
      iy = n == "y" ? kk : iy;
      iz = n == "z" ? kk : iz;
      ir = (n == "red" || n == "r") ? kk : ir;
      ig = (n == "green" || n == "g") ? kk : ig;
      ib = (n == "blue" || n == "b") ? kk : ib;
      ilist =
        ((n == "vertex_indices" || n == "vertex_index") && e.Properties[k].IsList) ? kk : ilist;
    }
    const bool isVertex = e.Name == "vertex";
    const bool isFace = e.Name == "face";
    if (isVertex && (ix < 0 || iy < 0 || iz < 0))
    {
      throw InputError(path, "", "PLY vertex element lacks x, y or z");
    }
    if (isVertex)
    {
      points->Allocate(static_cast<vtkIdType>(e.Count));
      hasColors = ir >= 0 && ig >= 0 && ib >= 0;
    }
    double values[64];
    for (uint64_t i = 0; i < e.Count; ++i)
    {
      if ((i & 0xffff) == 0)
      {
        CheckCancelled("reading " + path);
      }
      ids.clear();
      for (size_t k = 0; k < e.Properties.size(); ++k)
      {
        const Property& p = e.Properties[k];
        if (p.IsList)
        {
          const double count = body.Read(p.CountType);
          if (count < 0 || count > 1e6)
          {
            throw InputError(path, "",
              "PLY " + e.Name + " " + std::to_string(i) + ": bad list length " +
                std::to_string(count));
          }
          for (int c = 0; c < static_cast<int>(count); ++c)
          {
            const double v = body.Read(p.ValueType);
            if (isFace && static_cast<int>(k) == ilist)
            {
              ids.push_back(static_cast<vtkIdType>(v));
            }
          }
        }
        else
        {
          const double v = body.Read(p.ValueType);
          if (k < 64)
          {
            values[k] = v;
          }
        }
      }
      if (isVertex)
      {
        points->InsertNextPoint(values[ix], values[iy], values[iz]);
        if (hasColors)
        {
          const bool floats = e.Properties[ir].ValueType == Type::Float32 ||
            e.Properties[ir].ValueType == Type::Float64;
          const double s = floats ? 255.0 : 1.0;
          colors->InsertNextTuple3(values[ir] * s, values[ig] * s, values[ib] * s);
        }
      }
      else if (isFace && !ids.empty())
      {
        polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      }
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (hasColors && colors->GetNumberOfTuples() == points->GetNumberOfPoints())
  {
    mesh->GetPointData()->SetScalars(colors);
  }
  RawPart part;
  part.Name = PartNameFromPath(path);
  part.Mesh = mesh;
  std::vector<RawPart> parts;
  parts.push_back(std::move(part));
  return parts;
}

} // namespace cw
