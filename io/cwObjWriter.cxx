// Writing a whole Model as Wavefront OBJ: one "o <part name>" per part, global vertex
// numbering, and a companion .mtl whose Kd holds each part's colour.
//
// Hand-written because vtkOBJWriter writes one polydata without groups or materials. Numbers
// are formatted with std::to_chars (shortest round-trip form), so ReadModel of the file gives
// back the same names, order, colours and coordinates; both files are written atomically,
// the .mtl first, so an .obj never names a library that is not there.
#include "cwModelWriter.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <charconv>
#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace cw
{
namespace
{

void AppendNumber(std::string& out, double v)
{
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, res.ptr);
}

void AppendNumber(std::string& out, float v)
{
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, res.ptr);
}

void AppendInteger(std::string& out, long long v)
{
  char buf[24];
  auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, res.ptr);
}

/// A name on one OBJ line: control characters (a newline would end the statement) become '_'.
std::string LineSafe(const std::string& name)
{
  std::string s = name;
  for (char& c : s)
  {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
    {
      c = '_';
    }
  }
  return s;
}

/// A material name without whitespace (other readers split "usemtl" arguments on it).
std::string MaterialName(const std::string& part)
{
  std::string s = LineSafe(part);
  for (char& c : s)
  {
    if (c == ' ')
    {
      c = '_';
    }
  }
  return s.empty() ? std::string("part") : s;
}

} // namespace

void WriteObj(vtkPartitionedDataSetCollection* model, const std::string& path)
{
  if (!model)
  {
    throw WriteError(path + ": no model to write");
  }
  const unsigned int numParts = GetNumberOfParts(model);
  std::vector<bool> hasColor(numParts, false);
  std::vector<std::array<double, 3>> colors(numParts);
  bool anyColor = false;
  for (unsigned int i = 0; i < numParts; ++i)
  {
    hasColor[i] = GetPartColor(model, i, colors[i].data());
    anyColor = anyColor || hasColor[i];
  }

  // Materials: one per coloured part, plus one without Kd for parts that have no colour (the
  // material state of OBJ carries over from one group to the next, so they need one too).
  const std::string mtlName = fs::path(path).stem().string() + ".mtl";
  const std::string mtlPath = (fs::path(path).parent_path() / mtlName).string();
  std::vector<std::string> materials(numParts);
  std::string mtl;
  if (anyColor)
  {
    std::set<std::string> used;
    const std::string none = "no_color";
    used.insert(none);
    mtl += "# Cutaway: one material per part; Kd is the part's colour\n";
    mtl += "newmtl " + none + "\n\n";
    for (unsigned int i = 0; i < numParts; ++i)
    {
      if (!hasColor[i])
      {
        materials[i] = none;
        continue;
      }
      const std::string base = MaterialName(GetPartName(model, i));
      std::string name = base;
      for (int k = 2; used.count(name); ++k)
      {
        name = base + "_" + std::to_string(k);
      }
      used.insert(name);
      materials[i] = name;
      mtl += "newmtl " + name + "\nKd ";
      for (int k = 0; k < 3; ++k)
      {
        AppendNumber(mtl, colors[i][k]);
        mtl += k < 2 ? " " : "\n";
      }
      mtl += "\n";
    }
  }

  std::string obj;
  obj += "# Cutaway model: " + std::to_string(numParts) + " parts\n";
  if (anyColor)
  {
    obj += "mtllib " + LineSafe(mtlName) + "\n";
  }
  long long base = 1; // OBJ vertex numbers start at 1 and run on across parts
  for (unsigned int i = 0; i < numParts; ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    obj += "o " + LineSafe(GetPartName(model, i)) + "\n";
    if (anyColor)
    {
      obj += "usemtl " + materials[i] + "\n";
    }
    vtkPoints* points = mesh ? mesh->GetPoints() : nullptr;
    if (!points)
    {
      continue;
    }
    const vtkIdType numPoints = points->GetNumberOfPoints();
    obj.reserve(obj.size() + static_cast<size_t>(numPoints) * 40 +
      static_cast<size_t>(mesh->GetNumberOfPolys()) * 24);
    const bool isFloat = points->GetDataType() == VTK_FLOAT;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      obj += "v";
      for (int k = 0; k < 3; ++k)
      {
        obj += ' ';
        // Float points in their shortest float form: "0.1", not "0.10000000149011612".
        if (isFloat)
        {
          AppendNumber(obj, static_cast<float>(x[k]));
        }
        else
        {
          AppendNumber(obj, x[k]);
        }
      }
      obj += '\n';
    }
    auto writeFace = [&](vtkIdType n, const vtkIdType* ids)
    {
      if (n < 3)
      {
        return; // no surface; "f" with fewer vertices is not valid OBJ
      }
      obj += "f";
      for (vtkIdType k = 0; k < n; ++k)
      {
        obj += ' ';
        AppendInteger(obj, base + ids[k]);
      }
      obj += '\n';
    };
    auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      polys->GetCurrentCell(n, ids);
      writeFace(n, ids);
    }
    // Triangle strips as triangles, alternating the order so all face the same way.
    auto strips = vtk::TakeSmartPointer(mesh->GetStrips()->NewIterator());
    for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      strips->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        const vtkIdType tri[3] = { ids[k + (k % 2)], ids[k + 1 - (k % 2)], ids[k + 2] };
        writeFace(3, tri);
      }
    }
    base += numPoints;
  }

  if (anyColor)
  {
    AtomicWriteBytes(mtlPath, mtl);
  }
  AtomicWriteBytes(path, obj);
}

} // namespace cw
