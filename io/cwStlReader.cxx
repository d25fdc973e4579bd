// STL reader (binary and ASCII). Hand-written because VTK 9.1's vtkSTLReader decides
// "binary" by its own heuristic and then allocates what the header's triangle count says: a
// 200-byte file that starts with "solid" and holds "facet" exhausted memory in our fuzz run.
// Here a file is binary exactly when its size is 84 + 50·n for the n in its header; otherwise
// it must parse as ASCII. Coincident vertices are merged (STL stores each triangle's corners
// separately), and every "solid" of an ASCII file is a part, named after the solid (a file
// with one solid takes the file's name).
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <cstring>
#include <unordered_map>

namespace cw
{
namespace
{

struct Key
{
  float X, Y, Z;
  bool operator==(const Key& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
};

struct KeyHash
{
  size_t operator()(const Key& k) const
  {
    auto bits = [](float v)
    {
      if (v == 0.0f)
      {
        v = 0.0f; // -0 and +0 alike
      }
      uint32_t b;
      std::memcpy(&b, &v, 4);
      return static_cast<uint64_t>(b);
    };
    uint64_t h = bits(k.X) * 0x9e3779b97f4a7c15ULL;
    h ^= bits(k.Y) + 0x7f4a7c159e3779b9ULL + (h << 6) + (h >> 2);
    h ^= bits(k.Z) + 0x94d049bb133111ebULL + (h << 6) + (h >> 2);
    return static_cast<size_t>(h);
  }
};

/// Builds one part's mesh, merging coincident corners.
class MeshBuilder
{
public:
  explicit MeshBuilder(size_t triangles)
  {
    this->Points->SetDataTypeToFloat();
    this->Points->Allocate(static_cast<vtkIdType>(triangles));
    this->Index.reserve(triangles);
    this->Cells->AllocateEstimate(static_cast<vtkIdType>(triangles), 3);
  }

  void AddTriangle(const float v[9])
  {
    vtkIdType ids[3];
    for (int c = 0; c < 3; ++c)
    {
      const Key k{ v[3 * c], v[3 * c + 1], v[3 * c + 2] };
      auto it = this->Index.find(k);
      if (it == this->Index.end())
      {
        it = this->Index.emplace(k, this->Points->InsertNextPoint(k.X, k.Y, k.Z)).first;
      }
      ids[c] = it->second;
    }
    this->Cells->InsertNextCell(3, ids);
  }

  RawPart Take(const std::string& name)
  {
    RawPart p;
    p.Name = name;
    p.Mesh = vtkSmartPointer<vtkPolyData>::New();
    p.Mesh->SetPoints(this->Points);
    p.Mesh->SetPolys(this->Cells);
    return p;
  }

private:
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Cells;
  std::unordered_map<Key, vtkIdType, KeyHash> Index;
};

/// Tokens of an ASCII STL, with line numbers for messages.
class Tokens
{
public:
  Tokens(const std::string& text, const std::string& path)
    : Text(text)
    , Path(path)
  {
  }

  bool Next(std::string& token)
  {
    while (this->Pos < this->Text.size() &&
      std::isspace(static_cast<unsigned char>(this->Text[this->Pos])))
    {
      this->Line += this->Text[this->Pos] == '\n';
      ++this->Pos;
    }
    if (this->Pos >= this->Text.size())
    {
      return false;
    }
    const size_t start = this->Pos;
    while (this->Pos < this->Text.size() &&
      !std::isspace(static_cast<unsigned char>(this->Text[this->Pos])))
    {
      ++this->Pos;
    }
    token.assign(this->Text, start, this->Pos - start);
    return true;
  }

  /// The rest of the current line (a solid's name), trimmed.
  std::string RestOfLine()
  {
    const size_t end = this->Text.find('\n', this->Pos);
    std::string rest =
      this->Text.substr(this->Pos, end == std::string::npos ? std::string::npos : end - this->Pos);
    this->Pos = end == std::string::npos ? this->Text.size() : end;
    const size_t a = rest.find_first_not_of(" \t\r");
    const size_t b = rest.find_last_not_of(" \t\r");
    return a == std::string::npos ? std::string() : rest.substr(a, b - a + 1);
  }

  void Expect(const char* word)
  {
    std::string t;
    if (!this->Next(t) || t != word)
    {
      this->Fail(std::string("expected '") + word + "'" +
        (t.empty() ? std::string(" before the end of the file")
                   : ", found '" + t.substr(0, 32) + "'"));
    }
  }

  float Number()
  {
    std::string t;
    if (!this->Next(t))
    {
      this->Fail("expected a number before the end of the file");
    }
    char* end = nullptr;
    const float v = std::strtof(t.c_str(), &end);
    if (!end || *end != '\0')
    {
      this->Fail("bad number '" + t.substr(0, 32) + "'");
    }
    return v;
  }

  [[noreturn]] void Fail(const std::string& what) const
  {
    throw InputError(this->Path, "", "ASCII STL, line " + std::to_string(this->Line) + ": " + what);
  }

private:
  const std::string& Text;
  const std::string& Path;
  size_t Pos = 0;
  size_t Line = 1;
};

std::vector<RawPart> ReadAscii(const std::string& bytes, const std::string& path)
{
  if (std::memchr(bytes.data(), '\0', bytes.size()))
  {
    throw InputError(path, "",
      "neither binary STL (its size does not match the triangle count in its header) nor "
      "ASCII STL (it holds NUL bytes)");
  }
  Tokens in(bytes, path);
  std::vector<RawPart> parts;
  std::string t;
  uint64_t triangles = 0;
  const uint64_t cap = Limits().MaxTriangles;
  while (in.Next(t))
  {
    if (t != "solid")
    {
      in.Fail("expected 'solid', found '" + t.substr(0, 32) + "'");
    }
    const std::string name = in.RestOfLine();
    MeshBuilder mesh(bytes.size() / 256 + 1);
    for (;;)
    {
      if (!in.Next(t))
      {
        in.Fail("the file ends inside solid '" + name + "' (no 'endsolid')");
      }
      if (t == "endsolid")
      {
        in.RestOfLine();
        break;
      }
      if (t != "facet")
      {
        in.Fail("expected 'facet' or 'endsolid', found '" + t.substr(0, 32) + "'");
      }
      in.Expect("normal");
      in.Number();
      in.Number();
      in.Number();
      in.Expect("outer");
      in.Expect("loop");
      float v[9];
      for (int c = 0; c < 3; ++c)
      {
        in.Expect("vertex");
        v[3 * c] = in.Number();
        v[3 * c + 1] = in.Number();
        v[3 * c + 2] = in.Number();
      }
      in.Expect("endloop");
      in.Expect("endfacet");
      if (++triangles > cap)
      {
        CheckTriangles(path, triangles, name);
      }
      if ((triangles & 0xffff) == 0)
      {
        CheckCancelled("reading " + path);
      }
      mesh.AddTriangle(v);
    }
    parts.push_back(mesh.Take(name));
  }
  if (parts.empty())
  {
    throw InputError(path, "", "empty STL file");
  }
  if (parts.size() == 1)
  {
    parts[0].Name = PartNameFromPath(path);
  }
  return parts;
}

} // namespace

std::vector<RawPart> ReadStlParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  if (bytes.size() >= 84)
  {
    uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + uint64_t(50) * n)
    {
      CheckTriangles(path, n); // the header's count, before allocating for it
      MeshBuilder mesh(n);
      for (uint32_t t = 0; t < n; ++t)
      {
        if ((t & 0xffff) == 0)
        {
          CheckCancelled("reading " + path);
        }
        float v[12];
        std::memcpy(v, bytes.data() + 84 + size_t(50) * t, sizeof v); // normal, 3 corners
        mesh.AddTriangle(v + 3);
      }
      std::vector<RawPart> parts;
      parts.push_back(mesh.Take(PartNameFromPath(path)));
      return parts;
    }
  }
  if (bytes.compare(0, 5, "solid") == 0)
  {
    return ReadAscii(bytes, path);
  }
  if (bytes.size() < 84)
  {
    throw InputError(path, "",
      "too short for binary STL (" + std::to_string(bytes.size()) +
        " bytes; a header alone is 84) and not ASCII STL");
  }
  uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  throw InputError(path, "",
    "truncated binary STL: the header announces " + std::to_string(n) + " triangles (" +
      std::to_string(84 + uint64_t(50) * n) + " bytes) but the file has " +
      std::to_string(bytes.size()));
}

} // namespace cw
