#include "cwModelWriter.h"

#include "cwModelReader.h"

#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;

namespace cw
{
namespace
{

template <typename Writer>
bool RunWriter(Writer* writer, vtkPolyData* mesh, const std::string& tmp)
{
  writer->SetInputData(mesh);
  writer->SetFileName(tmp.c_str());
  return writer->Write() == 1;
}

} // namespace

std::string PartFileStem(const std::string& part)
{
  std::string s;
  for (char c : part)
  {
    s += (c == '/' || c == '\\' || c == ':' || c == '\0' || c == '*' || c == '?' || c == '"' ||
           c == '<' || c == '>' || c == '|')
      ? '_'
      : c;
  }
  if (s.empty() || s == "." || s == "..")
  {
    s = "_" + s;
  }
  return s;
}

bool IsWritableExtension(const std::string& ext)
{
  return ext == ".glb" || ext == ".obj" || ext == ".vtp" || ext == ".ply" || ext == ".stl";
}

void WritePartMesh(vtkPolyData* mesh, const std::string& path)
{
  const std::string ext = LowerExtension(path);
  AtomicWrite(path,
    [&](const std::string& tmp)
    {
      if (ext == ".vtp")
      {
        vtkNew<vtkXMLPolyDataWriter> w;
        w->SetDataModeToAppended();
        w->EncodeAppendedDataOff();
        w->SetCompressorTypeToZLib();
        return RunWriter(w.Get(), mesh, tmp);
      }
      if (ext == ".ply")
      {
        vtkNew<vtkPLYWriter> w;
        w->SetFileTypeToBinary();
        return RunWriter(w.Get(), mesh, tmp);
      }
      if (ext == ".stl")
      {
        vtkNew<vtkSTLWriter> w;
        w->SetFileTypeToBinary();
        return RunWriter(w.Get(), mesh, tmp);
      }
      if (ext == ".obj")
      {
        vtkNew<vtkOBJWriter> w;
        return RunWriter(w.Get(), mesh, tmp);
      }
      throw WriteError(
        path + ": cannot write a part as '" + ext + "' (use .vtp, .ply, .stl or .obj)");
    });
}

void WriteModel(
  vtkPartitionedDataSetCollection* model, const std::string& path, const std::string& partFormat)
{
  std::error_code ec;
  const bool isDir = (!path.empty() && path.back() == '/') || fs::is_directory(path, ec);
  if (isDir)
  {
    if (partFormat != ".vtp" && partFormat != ".ply" && partFormat != ".stl" &&
      partFormat != ".obj")
    {
      throw WriteError(
        path + ": part format must be .vtp, .ply, .stl or .obj, not '" + partFormat + "'");
    }
    fs::create_directories(path, ec);
    if (ec)
    {
      throw WriteError(path + ": cannot create the folder: " + ec.message());
    }
    std::set<std::string> used;
    std::vector<std::string> files;
    for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
    {
      std::string base = PartFileStem(GetPartName(model, i));
      std::string name = base;
      for (int k = 2; used.count(name); ++k)
      {
        name = base + "_" + std::to_string(k);
      }
      used.insert(name);
      WritePartMesh(GetPartMesh(model, i), (fs::path(path) / (name + partFormat)).string());
      files.push_back(name + partFormat);
    }
    WriteAtlasStructure(model, (fs::path(path) / "atlasStructure.json").string(), files);
    return;
  }
  const std::string ext = LowerExtension(path);
  if (ext == ".glb")
  {
    WriteGlb(model, path);
  }
  else if (ext == ".obj")
  {
    WriteObj(model, path);
  }
  else if (ext == ".vtp" || ext == ".ply" || ext == ".stl")
  {
    if (GetNumberOfParts(model) != 1)
    {
      throw WriteError(path + ": a " + ext + " file holds one part but the model has " +
        std::to_string(GetNumberOfParts(model)) +
        "; write .glb or .obj, or a folder (path ending in '/') with one file per part");
    }
    WritePartMesh(GetPartMesh(model, 0), path);
  }
  else
  {
    throw WriteError(path + ": cannot write '" + ext +
      "' (writable: .glb .obj .vtp .ply .stl, or a folder ending in '/')");
  }
}

} // namespace cw
