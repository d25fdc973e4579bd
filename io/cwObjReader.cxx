// Wavefront OBJ reader: every "o" or "g" statement starts a part named by its argument, with
// its colour from the Kd of its material in the .mtl beside the file. A file whose only part
// was named by a "g" takes the file's name instead: exporters write a generic "g grp1" or
// "g default" into single-object files (all BodyParts3D files do), and the file name is what
// the user knows the part by.
//
// Hand-written rather than vtkOBJReader because that reader neither hands over o/g groups as
// separate named parts nor says on which line a file is broken, and the Model needs both.
// It parses the whole file from memory with std::from_chars (real anatomy files have 100k+
// lines), keeps polygons as polygons (CleanPartMesh triangulates them) and gives each part
// only the vertices its faces use, in file order.
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <string_view>

namespace fs = std::filesystem;

namespace cw
{
namespace
{

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view Trim(std::string_view s)
{
  while (!s.empty() && IsSpace(s.front()))
  {
    s.remove_prefix(1);
  }
  while (!s.empty() && IsSpace(s.back()))
  {
    s.remove_suffix(1);
  }
  return s;
}

/// Splits off the next whitespace-separated token of s (empty at the end of s).
std::string_view NextToken(std::string_view& s)
{
  size_t b = 0;
  while (b < s.size() && IsSpace(s[b]))
  {
    ++b;
  }
  size_t e = b;
  while (e < s.size() && !IsSpace(s[e]))
  {
    ++e;
  }
  std::string_view tok = s.substr(b, e - b);
  s.remove_prefix(e);
  return tok;
}

/// A whole token as a double; false when it is not a number. from_chars takes no leading '+'.
bool ParseDouble(std::string_view tok, double& value)
{
  if (!tok.empty() && tok.front() == '+')
  {
    tok.remove_prefix(1);
  }
  if (tok.empty())
  {
    return false;
  }
  auto res = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  if (res.ec == std::errc::result_out_of_range && res.ptr == tok.data() + tok.size())
  {
    // 1e999 overflows (a non-finite coordinate, reported as such), 1e-999 underflows to 0:
    // strtod tells the two apart.
    value = std::strtod(std::string(tok).c_str(), nullptr);
    return true;
  }
  return res.ec == std::errc() && res.ptr == tok.data() + tok.size();
}

bool ParseInt(std::string_view tok, long long& value)
{
  if (!tok.empty() && tok.front() == '+')
  {
    tok.remove_prefix(1);
  }
  if (tok.empty())
  {
    return false;
  }
  auto res = std::from_chars(tok.data(), tok.data() + tok.size(), value);
  return res.ec == std::errc() && res.ptr == tok.data() + tok.size();
}

std::string Quote(std::string_view tok)
{
  std::string s(tok.substr(0, 40));
  for (char& c : s)
  {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
    {
      c = '?';
    }
  }
  return "'" + s + (tok.size() > 40 ? "...'" : "'");
}

struct Material
{
  bool HasKd = false;
  std::array<double, 3> Kd{ { 0.8, 0.8, 0.8 } };
};

/// Reads the Kd of every material of a .mtl file. Problems are warnings: a broken material
/// library costs colours, not the geometry.
void ReadMtl(const std::string& mtlPath, const std::string& objPath,
  std::map<std::string, Material>& materials, Diagnostics& diag)
{
  std::string bytes;
  try
  {
    bytes = ReadFileBytes(mtlPath, size_t(256) << 20);
  }
  catch (const InputError& e)
  {
    diag.Warn(
      objPath, "", "material library " + mtlPath + ": " + e.Problem() + "; parts keep no colour");
    return;
  }
  std::string_view text(bytes);
  Material* current = nullptr;
  size_t lineNo = 0;
  while (!text.empty())
  {
    ++lineNo;
    size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    std::string_view rest = line;
    std::string_view kw = NextToken(rest);
    if (kw == "newmtl")
    {
      current = &materials[std::string(Trim(rest))];
    }
    else if (kw == "Kd" && current)
    {
      std::string_view copy = rest;
      std::string_view first = NextToken(copy);
      if (first == "spectral" || first == "xyz")
      {
        continue; // no RGB to take
      }
      double rgb[3];
      int n = 0;
      for (std::string_view tok = NextToken(rest); !tok.empty() && n < 3; tok = NextToken(rest))
      {
        if (!ParseDouble(tok, rgb[n]) || !std::isfinite(rgb[n]))
        {
          n = -1;
          break;
        }
        ++n;
      }
      if (n == 1)
      {
        rgb[1] = rgb[2] = rgb[0]; // "Kd r" means r r r
        n = 3;
      }
      if (n != 3)
      {
        diag.Warn(
          objPath, "", mtlPath + " line " + std::to_string(lineNo) + ": malformed Kd, ignored");
        continue;
      }
      current->HasKd = true;
      for (int k = 0; k < 3; ++k)
      {
        current->Kd[k] = std::clamp(rgb[k], 0.0, 1.0);
      }
    }
  }
}

/// A part while its faces are being read: faces hold global (0-based) vertex indices.
struct PartBuilder
{
  std::string Name;
  bool FromGroup = false; ///< named by a "g" statement (not "o")
  std::string MaterialName;
  bool HasMaterial = false;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;
};

class ObjParser
{
public:
  ObjParser(const std::string& path, Diagnostics& diag)
    : Path(path)
    , Diag(diag)
    , TriangleCap(Limits().MaxTriangles)
  {
  }

  std::vector<RawPart> Parse()
  {
    this->Bytes = ReadFileBytes(this->Path);
    if (std::memchr(this->Bytes.data(), '\0', this->Bytes.size()))
    {
      const size_t at = std::strlen(this->Bytes.c_str());
      const size_t line = 1 + std::count(this->Bytes.begin(), this->Bytes.begin() + at, '\n');
      throw InputError(this->Path, "",
        "binary data (a NUL byte) at line " + std::to_string(line) + ", not a text OBJ file");
    }
    this->Current.Name = PartNameFromPath(this->Path);

    std::string_view text(this->Bytes);
    std::string joined;
    while (!text.empty())
    {
      ++this->Line;
      size_t nl = text.find('\n');
      std::string_view line = text.substr(0, nl);
      text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
      const size_t firstLine = this->Line;
      // A backslash at the end of a line continues the statement on the next line (not in a
      // comment, where it is more likely the end of a Windows path).
      const std::string_view trimmed = Trim(line);
      if (!trimmed.empty() && trimmed.back() == '\\' && trimmed.front() != '#')
      {
        joined.clear();
        std::string_view part = trimmed;
        while (!part.empty() && part.back() == '\\')
        {
          joined.append(part.data(), part.size() - 1);
          joined += ' ';
          if (text.empty())
          {
            break;
          }
          ++this->Line;
          nl = text.find('\n');
          part = Trim(text.substr(0, nl));
          text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
        }
        if (part.empty() || part.back() != '\\')
        {
          joined.append(part.data(), part.size());
        }
        this->Statement(joined, firstLine);
      }
      else
      {
        this->Statement(line, firstLine);
      }
    }
    this->FinishPart();
    if (this->UnknownCount > 0)
    {
      this->Diag.Warn(this->Path, "",
        std::to_string(this->UnknownCount) + " statements of unknown kind ignored (first: " +
          Quote(this->FirstUnknown) + " at line " + std::to_string(this->FirstUnknownLine) + ")");
    }
    return this->BuildParts();
  }

private:
  [[noreturn]] void Fail(size_t line, const std::string& problem) const
  {
    throw InputError(
      this->Path, this->Current.Name, "line " + std::to_string(line) + ": " + problem);
  }

  void Statement(std::string_view line, size_t lineNo)
  {
    std::string_view rest = line;
    std::string_view kw = NextToken(rest);
    if (kw.empty() || kw.front() == '#')
    {
      return;
    }
    if (kw == "v")
    {
      double xyz[3];
      for (int k = 0; k < 3; ++k)
      {
        std::string_view tok = NextToken(rest);
        if (tok.empty())
        {
          this->Fail(lineNo, "vertex has " + std::to_string(k) + " coordinates, expected 3");
        }
        if (!ParseDouble(tok, xyz[k]))
        {
          this->Fail(lineNo, "malformed number " + Quote(tok));
        }
        if (!std::isfinite(xyz[k]))
        {
          throw InputError(this->Path, this->Current.Name,
            "non-finite coordinate at line " + std::to_string(lineNo) + " (" + Quote(tok) + ")");
        }
      }
      // Further numbers (w, or the r g b of the vertex-colour extension) are not used.
      this->Vertices.insert(this->Vertices.end(), xyz, xyz + 3);
      this->Owner.push_back(-1);
    }
    else if (kw == "f" || kw == "fo")
    {
      this->Face(rest, lineNo);
    }
    else if (kw == "o" || kw == "g")
    {
      this->FinishPart();
      this->Current.Name = std::string(Trim(rest));
      this->Current.FromGroup = kw == "g";
    }
    else if (kw == "usemtl")
    {
      // A bare "usemtl" ends the material: the following faces have none.
      this->CurrentMaterial = std::string(Trim(rest));
      this->HasCurrentMaterial = !this->CurrentMaterial.empty();
    }
    else if (kw == "mtllib")
    {
      this->MaterialLibrary(Trim(rest), lineNo);
    }
    else if (kw == "vt" || kw == "vn" || kw == "vp" || kw == "s" || kw == "l" || kw == "p" ||
      kw == "mg" || kw == "usemap" || kw == "maplib" || kw == "lod" || kw == "shadow_obj" ||
      kw == "trace_obj" || kw == "bevel" || kw == "c_interp" || kw == "d_interp" ||
      kw == "cstype" || kw == "deg" || kw == "curv" || kw == "curv2" || kw == "surf" ||
      kw == "parm" || kw == "trim" || kw == "hole" || kw == "scrv" || kw == "sp" || kw == "end" ||
      kw == "con" || kw == "bmat" || kw == "step" || kw == "ctech" || kw == "stech")
    {
      // Texture coordinates, normals, lines, points, smoothing and free-form geometry carry
      // nothing a surface part keeps.
    }
    else
    {
      if (this->UnknownCount++ == 0)
      {
        this->FirstUnknown = std::string(kw.substr(0, 40));
        this->FirstUnknownLine = lineNo;
      }
    }
  }

  void Face(std::string_view rest, size_t lineNo)
  {
    // The triangle cap, checked as the count grows (every face is at least one triangle).
    if (++this->FaceTotal > this->TriangleCap)
    {
      CheckTriangles(this->Path, this->FaceTotal);
    }
    if ((this->FaceTotal & 0xffff) == 0)
    {
      CheckCancelled("reading " + this->Path);
    }
    const auto numVertices = static_cast<long long>(this->Owner.size());
    size_t count = 0;
    for (std::string_view tok = NextToken(rest); !tok.empty(); tok = NextToken(rest))
    {
      if (tok.front() == '#')
      {
        break;
      }
      // v, v/vt, v//vn or v/vt/vn: only v is used, the others must still be integers.
      std::string_view fields[3];
      int nf = 0;
      std::string_view t = tok;
      while (nf < 3)
      {
        size_t slash = t.find('/');
        fields[nf++] = t.substr(0, slash);
        if (slash == std::string_view::npos)
        {
          break;
        }
        t.remove_prefix(slash + 1);
        if (nf == 3)
        {
          this->Fail(lineNo, "malformed face vertex " + Quote(tok));
        }
      }
      long long index = 0;
      if (!ParseInt(fields[0], index))
      {
        this->Fail(lineNo, "malformed face vertex " + Quote(tok));
      }
      for (int k = 1; k < nf; ++k)
      {
        long long other;
        if (!fields[k].empty() && !ParseInt(fields[k], other))
        {
          this->Fail(lineNo, "malformed face vertex " + Quote(tok));
        }
      }
      if (index == 0)
      {
        this->Fail(lineNo, "face refers to vertex 0 (OBJ indices start at 1)");
      }
      const long long global = index > 0 ? index - 1 : numVertices + index;
      if (global < 0 || global >= numVertices)
      {
        this->Fail(lineNo,
          "face refers to vertex " + std::to_string(index) + " but only " +
            std::to_string(numVertices) + " vertices are defined before it");
      }
      this->Current.Connectivity.push_back(static_cast<vtkIdType>(global));
      ++count;
    }
    if (count == 0)
    {
      this->Fail(lineNo, "face without vertices");
    }
    this->Current.Offsets.push_back(static_cast<vtkIdType>(this->Current.Connectivity.size()));
    // The part's colour is that of its first face with a material; the material state
    // carries over from one group to the next, as OBJ defines it.
    if (!this->Current.HasMaterial && this->HasCurrentMaterial)
    {
      this->Current.HasMaterial = true;
      this->Current.MaterialName = this->CurrentMaterial;
    }
  }

  void MaterialLibrary(std::string_view args, size_t lineNo)
  {
    const fs::path folder = fs::path(this->Path).parent_path();
    std::vector<std::string> files;
    std::error_code ec;
    // File names may hold spaces: try the whole argument first, then its tokens.
    if (!args.empty() && fs::is_regular_file(folder / std::string(args), ec))
    {
      files.emplace_back(args);
    }
    else
    {
      for (std::string_view tok = NextToken(args); !tok.empty(); tok = NextToken(args))
      {
        files.emplace_back(tok);
      }
    }
    for (const auto& f : files)
    {
      const std::string mtl = (folder / f).string();
      if (!this->LoadedLibraries.insert(mtl).second)
      {
        continue;
      }
      if (!fs::exists(mtl, ec))
      {
        this->Diag.Warn(this->Path, "",
          "line " + std::to_string(lineNo) + ": material library " + f +
            " not found; parts keep no colour");
        continue;
      }
      ReadMtl(mtl, this->Path, this->Materials, this->Diag);
    }
  }

  void FinishPart()
  {
    if (this->Current.Offsets.size() > 1)
    {
      this->Finished.push_back(std::move(this->Current));
    }
    this->Current = PartBuilder();
  }

  std::vector<RawPart> BuildParts()
  {
    if (this->Finished.size() == 1 && this->Finished[0].FromGroup)
    {
      this->Finished[0].Name = PartNameFromPath(this->Path);
    }
    std::vector<RawPart> parts;
    std::set<std::string> missing;
    int partIndex = 0;
    for (auto& b : this->Finished)
    {
      // Each part gets only the vertices it uses, in file order, so a file written one part
      // after the other reads back with its points in the same order.
      std::vector<vtkIdType> used;
      for (vtkIdType g : b.Connectivity)
      {
        if (this->Owner[g] != partIndex)
        {
          this->Owner[g] = partIndex;
          used.push_back(g);
        }
      }
      std::sort(used.begin(), used.end());
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      points->SetNumberOfPoints(static_cast<vtkIdType>(used.size()));
      std::vector<vtkIdType>& local = this->LocalIndex;
      local.resize(this->Owner.size());
      for (size_t k = 0; k < used.size(); ++k)
      {
        local[used[k]] = static_cast<vtkIdType>(k);
        points->SetPoint(static_cast<vtkIdType>(k), &this->Vertices[3 * used[k]]);
      }
      vtkNew<vtkIdTypeArray> offsets;
      offsets->SetNumberOfValues(static_cast<vtkIdType>(b.Offsets.size()));
      std::copy(b.Offsets.begin(), b.Offsets.end(), offsets->GetPointer(0));
      vtkNew<vtkIdTypeArray> connectivity;
      connectivity->SetNumberOfValues(static_cast<vtkIdType>(b.Connectivity.size()));
      vtkIdType* conn = connectivity->GetPointer(0);
      for (size_t k = 0; k < b.Connectivity.size(); ++k)
      {
        conn[k] = local[b.Connectivity[k]];
      }
      vtkNew<vtkCellArray> polys;
      polys->SetData(offsets, connectivity);

      RawPart part;
      part.Name = b.Name;
      part.Mesh = vtkSmartPointer<vtkPolyData>::New();
      part.Mesh->SetPoints(points);
      part.Mesh->SetPolys(polys);
      if (b.HasMaterial)
      {
        auto it = this->Materials.find(b.MaterialName);
        if (it != this->Materials.end() && it->second.HasKd)
        {
          part.HasColor = true;
          part.Color = it->second.Kd;
        }
        else if (it == this->Materials.end() && !this->LoadedLibraries.empty() &&
          missing.insert(b.MaterialName).second)
        {
          this->Diag.Warn(this->Path, b.Name,
            "material " + Quote(b.MaterialName) + " is not in the material library; no colour");
        }
      }
      parts.push_back(std::move(part));
      ++partIndex;
    }
    return parts;
  }

  const std::string Path;
  Diagnostics& Diag;
  uint64_t TriangleCap;
  uint64_t FaceTotal = 0;
  std::string Bytes;
  size_t Line = 0;
  std::vector<double> Vertices;      // x y z per vertex, global numbering
  std::vector<int> Owner;            // last part that used each vertex (for the remap)
  std::vector<vtkIdType> LocalIndex; // global -> local index of the part being built
  PartBuilder Current;
  std::vector<PartBuilder> Finished;
  std::string CurrentMaterial; // the last usemtl
  bool HasCurrentMaterial = false;
  std::map<std::string, Material> Materials;
  std::set<std::string> LoadedLibraries;
  size_t UnknownCount = 0;
  std::string FirstUnknown;
  size_t FirstUnknownLine = 0;
};

} // namespace

std::vector<RawPart> ReadObjParts(const std::string& path, Diagnostics& diag)
{
  ObjParser parser(path, diag);
  return parser.Parse();
}

} // namespace cw
