// Geomview OFF reader (OFF, COFF, NOFF, CNOFF, STOFF and their combinations): one part named
// after the file, with per-vertex colours kept as the point-data array "Colors".
//
// Hand-written because VTK has no OFF reader. The counts line is checked against what the file
// holds before anything is allocated from it, so a corrupt "2000000000 1 0" costs an error,
// not gigabytes; every error names the line, and faces out of range name the face.
#include "cwFormatReaders.h"
#include "cwResourceLimits.h"

#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>

namespace cw
{
namespace
{

/// Whitespace-separated tokens with '#' comments, aware of line ends (OFF's optional colours
/// are "the rest of the line").
class OffTokens
{
public:
  explicit OffTokens(std::string_view text)
    : Text(text)
  {
  }

  /// The next token, or empty at the end of the file; with sameLine, empty at the end of the
  /// current line too.
  std::string_view Next(bool sameLine = false)
  {
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos];
      if (c == '\n')
      {
        if (sameLine)
        {
          return {};
        }
        ++this->Line;
        ++this->Pos;
      }
      else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v')
      {
        ++this->Pos;
      }
      else if (c == '#')
      {
        while (this->Pos < this->Text.size() && this->Text[this->Pos] != '\n')
        {
          ++this->Pos;
        }
      }
      else
      {
        break;
      }
    }
    const size_t b = this->Pos;
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos];
      if (c == '\n' || c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '#')
      {
        break;
      }
      ++this->Pos;
    }
    return this->Text.substr(b, this->Pos - b);
  }

  /// Skips the rest of the current line (comments and ignored trailing values).
  void EndLine()
  {
    while (this->Pos < this->Text.size() && this->Text[this->Pos] != '\n')
    {
      ++this->Pos;
    }
  }

  size_t Line = 1;
  size_t Pos = 0;

private:
  std::string_view Text;
};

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
    value = std::strtod(std::string(tok).c_str(), nullptr); // overflow -> inf, underflow -> 0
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

bool IsInteger(std::string_view tok)
{
  long long v;
  return ParseInt(tok, v);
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

/// Geomview allows colours as 0..1 floats or 0..255 integers; a file whose colour values
/// all stay within 0..1 is taken as floats, one with any value above 1 as 0..255.
unsigned char ToByte(double v, bool bytes)
{
  return static_cast<unsigned char>(std::lround(std::clamp(bytes ? v : v * 255.0, 0.0, 255.0)));
}

struct OffHeader
{
  bool TexCoords = false;
  bool Colors = false;
  bool Normals = false;
};

class OffParser
{
public:
  OffParser(const std::string& path, Diagnostics& diag)
    : Path(path)
    , Diag(diag)
    , Part(PartNameFromPath(path))
  {
  }

  std::vector<RawPart> Parse()
  {
    const std::string bytes = ReadFileBytes(this->Path);
    OffTokens tok(bytes);
    OffHeader header;

    std::string_view first = tok.Next();
    if (first.empty())
    {
      this->Fail(tok.Line, "empty file, expected the OFF header");
    }
    long long nv = 0, nf = 0;
    if (IsInteger(first))
    {
      // The header keyword is optional in Geomview's format: the file starts with the counts.
      if (!ParseInt(first, nv))
      {
        this->Fail(tok.Line, "malformed vertex count " + Quote(first));
      }
    }
    else
    {
      this->ParseKeyword(first, tok.Line, header);
      std::string_view after = tok.Next(true);
      if (after == "BINARY")
      {
        this->Fail(tok.Line, "binary OFF is not supported; convert it to ASCII OFF");
      }
      if (!after.empty())
      {
        // "OFF 8 6 0": the counts on the header line.
        if (!ParseInt(after, nv))
        {
          this->Fail(tok.Line, "malformed vertex count " + Quote(after));
        }
      }
      else
      {
        std::string_view count = tok.Next();
        if (count.empty() || !ParseInt(count, nv))
        {
          this->Fail(tok.Line,
            count.empty() ? std::string("truncated: no counts line")
                          : "malformed vertex count " + Quote(count));
        }
      }
    }
    const size_t countsLine = tok.Line;
    std::string_view faces = tok.Next();
    if (faces.empty() || !ParseInt(faces, nf))
    {
      this->Fail(tok.Line,
        faces.empty() ? std::string("truncated: no face count")
                      : "malformed face count " + Quote(faces));
    }
    std::string_view edges = tok.Next(true);
    long long ne;
    if (!edges.empty() && !ParseInt(edges, ne))
    {
      this->Fail(tok.Line, "malformed edge count " + Quote(edges));
    }
    tok.EndLine();
    if (nv < 0 || nf < 0)
    {
      this->Fail(countsLine, "negative vertex or face count");
    }
    // Every face is at least one triangle: the header's count is checked before allocating.
    CheckTriangles(this->Path, static_cast<uint64_t>(nf));

    // Each vertex takes at least 6 bytes ("0 0 0\n") and each face 2 ("0\n"): reserve no more
    // than the file can hold, so a corrupt count fails as "truncated" without a huge allocation.
    const auto fileSize = static_cast<long long>(bytes.size());
    const vtkIdType vertexReserve = static_cast<vtkIdType>(std::min(nv, fileSize / 6 + 1));
    const vtkIdType faceReserve = static_cast<vtkIdType>(std::min(nf, fileSize / 2 + 1));

    std::vector<double> xyz;
    xyz.reserve(3 * static_cast<size_t>(vertexReserve));
    std::vector<double> rgb; // per-vertex colours as written, scaled once all are read
    double maxColor = 0.0;
    if (header.Colors)
    {
      rgb.reserve(3 * static_cast<size_t>(vertexReserve));
    }
    long long found = 0;
    for (; found < nv; ++found)
    {
      std::string_view t = tok.Next();
      if (t.empty())
      {
        break;
      }
      double p[3];
      for (int k = 0; k < 3; ++k)
      {
        if (k > 0)
        {
          t = tok.Next();
          if (t.empty())
          {
            this->Fail(tok.Line,
              "truncated: expected " + std::to_string(nv) + " vertices, found " +
                std::to_string(found) + " and part of one");
          }
        }
        if (!ParseDouble(t, p[k]))
        {
          this->Fail(
            tok.Line, "vertex " + std::to_string(found) + ": malformed number " + Quote(t));
        }
        if (!std::isfinite(p[k]))
        {
          this->Fail(
            tok.Line, "vertex " + std::to_string(found) + ": non-finite coordinate " + Quote(t));
        }
      }
      xyz.insert(xyz.end(), p, p + 3);
      // The rest of the line: [nx ny nz] [r g b [a]] [s t], in that order.
      std::array<std::string_view, 9> extra;
      size_t numExtra = 0;
      for (std::string_view e = tok.Next(true); !e.empty(); e = tok.Next(true))
      {
        if (numExtra < extra.size())
        {
          extra[numExtra++] = e;
        }
      }
      if (header.Colors)
      {
        const size_t start = header.Normals ? 3 : 0;
        const size_t avail = numExtra > start ? numExtra - start : 0;
        const size_t texture = header.TexCoords ? 2 : 0;
        const size_t n = avail >= 4 + texture ? 4 : 3;
        if (avail < 3)
        {
          this->Fail(tok.Line,
            "vertex " + std::to_string(found) +
              ": expected a colour (r g b [a]) after the coordinates");
        }
        for (size_t k = 0; k < n; ++k)
        {
          double v;
          if (!ParseDouble(extra[start + k], v) || !std::isfinite(v))
          {
            this->Fail(tok.Line,
              "vertex " + std::to_string(found) + ": malformed colour " + Quote(extra[start + k]));
          }
          if (k < 3)
          {
            rgb.push_back(v);
            maxColor = std::max(maxColor, v);
          }
        }
      }
    }
    if (found < nv)
    {
      this->Fail(tok.Line,
        "truncated: expected " + std::to_string(nv) + " vertices, found " + std::to_string(found));
    }

    std::vector<vtkIdType> offsets{ 0 };
    std::vector<vtkIdType> connectivity;
    offsets.reserve(static_cast<size_t>(faceReserve) + 1);
    connectivity.reserve(3 * static_cast<size_t>(faceReserve));
    bool sameColor = true;
    bool anyColor = false;
    std::array<double, 3> faceColor{};
    long long faceCount = 0;
    for (; faceCount < nf; ++faceCount)
    {
      if ((faceCount & 0xfffff) == 0)
      {
        CheckCancelled("reading " + this->Path);
      }
      std::string_view t = tok.Next();
      if (t.empty())
      {
        break;
      }
      const size_t faceLine = tok.Line;
      long long n;
      if (!ParseInt(t, n) || n < 0)
      {
        this->Fail(
          faceLine, "face " + std::to_string(faceCount) + ": malformed vertex count " + Quote(t));
      }
      for (long long k = 0; k < n; ++k)
      {
        t = tok.Next();
        long long index;
        if (t.empty())
        {
          this->Fail(tok.Line,
            "truncated: face " + std::to_string(faceCount) + " lists " + std::to_string(k) +
              " of its " + std::to_string(n) + " vertices");
        }
        if (!ParseInt(t, index))
        {
          this->Fail(
            tok.Line, "face " + std::to_string(faceCount) + ": malformed index " + Quote(t));
        }
        if (index < 0 || index >= nv)
        {
          this->Fail(tok.Line,
            "face " + std::to_string(faceCount) + " refers to vertex " + std::to_string(index) +
              " but there are " + std::to_string(nv) + " vertices (0 to " + std::to_string(nv - 1) +
              ")");
        }
        connectivity.push_back(static_cast<vtkIdType>(index));
      }
      offsets.push_back(static_cast<vtkIdType>(connectivity.size()));
      // Optional face colour: r g b [a], or a single colour-map index (not used).
      std::string_view c[4];
      int nc = 0;
      for (std::string_view e = tok.Next(true); !e.empty(); e = tok.Next(true))
      {
        if (nc < 4)
        {
          c[nc] = e;
        }
        ++nc;
      }
      if (nc >= 3)
      {
        std::array<double, 3> v;
        bool ok = true;
        for (int k = 0; k < 3; ++k)
        {
          ok = ok && ParseDouble(c[k], v[k]) && std::isfinite(v[k]);
        }
        if (!ok)
        {
          this->Fail(tok.Line, "face " + std::to_string(faceCount) + ": malformed colour");
        }
        if (!anyColor)
        {
          faceColor = v;
          anyColor = true;
        }
        sameColor = sameColor && v == faceColor;
      }
      else
      {
        sameColor = false;
      }
    }
    if (faceCount < nf)
    {
      this->Fail(tok.Line,
        "truncated: expected " + std::to_string(nf) + " faces, found " + std::to_string(faceCount));
    }

    if (!tok.Next().empty())
    {
      this->Diag.Warn(this->Path, this->Part,
        "line " + std::to_string(tok.Line) + ": data after the last face ignored");
    }

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(static_cast<vtkIdType>(nv));
    for (vtkIdType i = 0; i < static_cast<vtkIdType>(nv); ++i)
    {
      points->SetPoint(i, &xyz[3 * static_cast<size_t>(i)]);
    }
    vtkNew<vtkIdTypeArray> offsetArray;
    offsetArray->SetNumberOfValues(static_cast<vtkIdType>(offsets.size()));
    std::copy(offsets.begin(), offsets.end(), offsetArray->GetPointer(0));
    vtkNew<vtkIdTypeArray> connArray;
    connArray->SetNumberOfValues(static_cast<vtkIdType>(connectivity.size()));
    std::copy(connectivity.begin(), connectivity.end(), connArray->GetPointer(0));
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsetArray, connArray);

    RawPart part;
    part.Name = this->Part;
    part.Mesh = vtkSmartPointer<vtkPolyData>::New();
    part.Mesh->SetPoints(points);
    part.Mesh->SetPolys(polys);
    if (header.Colors)
    {
      vtkNew<vtkUnsignedCharArray> colors;
      colors->SetName("Colors");
      colors->SetNumberOfComponents(3);
      colors->SetNumberOfTuples(static_cast<vtkIdType>(nv));
      const bool bytes = maxColor > 1.0;
      for (size_t k = 0; k < rgb.size(); ++k)
      {
        colors->SetValue(static_cast<vtkIdType>(k), ToByte(rgb[k], bytes));
      }
      part.Mesh->GetPointData()->AddArray(colors);
    }
    // Per-face colours do not survive triangulation as cell data; a file whose faces all
    // share one colour (a common way to colour a whole OFF model) gives the part that colour.
    if (anyColor && sameColor && nf > 0)
    {
      part.HasColor = true;
      const bool bytes = std::max({ faceColor[0], faceColor[1], faceColor[2] }) > 1.0;
      for (int k = 0; k < 3; ++k)
      {
        part.Color[k] = ToByte(faceColor[k], bytes) / 255.0;
      }
    }
    std::vector<RawPart> parts;
    parts.push_back(std::move(part));
    return parts;
  }

private:
  [[noreturn]] void Fail(size_t line, const std::string& problem) const
  {
    throw InputError(this->Path, this->Part, "line " + std::to_string(line) + ": " + problem);
  }

  void ParseKeyword(std::string_view kw, size_t line, OffHeader& header) const
  {
    std::string_view k = kw;
    if (k.size() >= 3 && k.substr(k.size() - 3) == "OFF")
    {
      k.remove_suffix(3);
      if (k.size() >= 2 && k.substr(0, 2) == "ST")
      {
        header.TexCoords = true;
        k.remove_prefix(2);
      }
      if (!k.empty() && k.front() == 'C')
      {
        header.Colors = true;
        k.remove_prefix(1);
      }
      if (!k.empty() && k.front() == 'N')
      {
        header.Normals = true;
        k.remove_prefix(1);
      }
      if (!k.empty() && (k.front() == '4' || k.front() == 'n'))
      {
        this->Fail(line, "4D / nD OFF (" + Quote(kw) + ") is not supported");
      }
      if (k.empty())
      {
        return;
      }
    }
    this->Fail(line, "not an OFF file: expected OFF, COFF, NOFF or CNOFF, found " + Quote(kw));
  }

  const std::string Path;
  Diagnostics& Diag;
  const std::string Part;
};

} // namespace

std::vector<RawPart> ReadOffParts(const std::string& path, Diagnostics& diag)
{
  OffParser parser(path, diag);
  return parser.Parse();
}

} // namespace cw
