// Readers for the formats VTK reads well itself: STL, PLY, legacy VTK, VTP. Each is guarded
// by cheap structural checks first (VTK's readers trust sizes in headers) and its error
// messages are captured and turned into an InputError naming the file.
#include "cwFormatReaders.h"
#include "cwVtkErrorCapture.h"

#include <vtkNew.h>
#include <vtkPLYReader.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cstring>
#include <sstream>

namespace cw
{
namespace
{

template <typename Reader>
vtkSmartPointer<vtkPolyData> RunReader(Reader* reader, const std::string& path)
{
  vtkNew<VtkErrorCapture> errors;
  errors->Watch(reader);
  reader->Update();
  if (errors->Errors > 0)
  {
    throw InputError(path, "", errors->First.empty() ? "cannot be read" : errors->First);
  }
  vtkPolyData* out = reader->GetOutput();
  if (!out)
  {
    throw InputError(path, "", "cannot be read");
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(out);
  return copy;
}

std::vector<RawPart> OnePart(const std::string& path, vtkSmartPointer<vtkPolyData> mesh)
{
  RawPart p;
  p.Name = PartNameFromPath(path);
  p.Mesh = std::move(mesh);
  std::vector<RawPart> parts;
  parts.push_back(std::move(p));
  return parts;
}

size_t FileSize(const std::string& path)
{
  return ReadFileBytes(path, size_t(4) << 30).size();
}

} // namespace

std::vector<RawPart> ReadStlParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  const bool ascii = bytes.size() >= 5 && bytes.compare(0, 5, "solid") == 0 &&
    bytes.find("facet", 5) != std::string::npos;
  if (!ascii)
  {
    // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle.
    if (bytes.size() < 84)
    {
      throw InputError(path, "",
        "too short for binary STL (" + std::to_string(bytes.size()) +
          " bytes; a header alone is 84) and not ASCII STL");
    }
    uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    const uint64_t need = 84 + uint64_t(50) * n;
    if (bytes.size() < need)
    {
      throw InputError(path, "",
        "truncated binary STL: the header announces " + std::to_string(n) + " triangles (" +
          std::to_string(need) + " bytes) but the file has " + std::to_string(bytes.size()));
    }
  }
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->MergingOn();
  return OnePart(path, RunReader(reader.Get(), path));
}

std::vector<RawPart> ReadPlyParts(const std::string& path, Diagnostics&)
{
  // vtkPLY allocates what the header announces: check the announced counts fit the file.
  const std::string bytes = ReadFileBytes(path);
  if (bytes.compare(0, 3, "ply") != 0)
  {
    throw InputError(path, "", "not a PLY file (does not start with 'ply')");
  }
  const auto headerEnd = bytes.find("end_header");
  if (headerEnd == std::string::npos)
  {
    throw InputError(path, "", "PLY header has no 'end_header'");
  }
  std::istringstream header(bytes.substr(0, headerEnd));
  std::string line;
  bool binary = false;
  uint64_t minBytes = 0;
  while (std::getline(header, line))
  {
    std::istringstream ls(line);
    std::string word, name;
    ls >> word;
    if (word == "format")
    {
      std::string fmt;
      ls >> fmt;
      binary = fmt.rfind("binary", 0) == 0;
      if (fmt != "ascii" && fmt != "binary_little_endian" && fmt != "binary_big_endian")
      {
        throw InputError(path, "", "unknown PLY format '" + fmt + "'");
      }
    }
    else if (word == "element")
    {
      long long count = -1;
      ls >> name >> count;
      if (!ls || count < 0)
      {
        throw InputError(path, "", "bad PLY element line '" + line + "'");
      }
      // At least one byte (binary) or two characters (ASCII) per element.
      minBytes += static_cast<uint64_t>(count) * (binary ? 1 : 2);
    }
  }
  if (minBytes > bytes.size() - headerEnd)
  {
    throw InputError(path, "", "truncated PLY: the header announces more elements than the file holds");
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(path.c_str());
  return OnePart(path, RunReader(reader.Get(), path));
}

std::vector<RawPart> ReadLegacyVtkParts(const std::string& path, Diagnostics&)
{
  const std::string bytes = ReadFileBytes(path);
  if (bytes.compare(0, 23, "# vtk DataFile Version ") != 0)
  {
    throw InputError(path, "", "not a legacy VTK file (no '# vtk DataFile Version' line)");
  }
  if (bytes.find("POLYDATA") == std::string::npos)
  {
    throw InputError(path, "", "legacy VTK file does not hold POLYDATA");
  }
  vtkNew<vtkPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->ReadAllScalarsOn();
  return OnePart(path, RunReader(reader.Get(), path));
}

std::vector<RawPart> ReadVtpParts(const std::string& path, Diagnostics&)
{
  (void)FileSize(path); // existence and readability, with a clear message
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  if (!reader->CanReadFile(path.c_str()))
  {
    throw InputError(path, "", "not a VTK XML PolyData (.vtp) file");
  }
  return OnePart(path, RunReader(reader.Get(), path));
}

} // namespace cw
