// Readers for the formats VTK reads well itself: STL. It is guarded by cheap structural
// checks first (VTK's readers trust sizes in headers) and its error messages are captured
// and turned into an InputError naming the file. Legacy VTK and VTP have hand-written readers
// (cwLegacyVtkReader.cxx, cwVtpReader.cxx): VTK's crashed on fuzzed files.
#include "cwFormatReaders.h"
#include "cwVtkErrorCapture.h"

#include <vtkNew.h>
#include <vtkSTLReader.h>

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
  ScopedVtkLogCapture log;
  reader->Update();
  if (errors->Errors > 0)
  {
    throw InputError(path, "", errors->First.empty() ? "cannot be read" : errors->First);
  }
  if (!log.First.empty())
  {
    // The reader carried on after a read error: its output is not the file's content.
    throw InputError(path, "", log.First);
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

} // namespace cw
