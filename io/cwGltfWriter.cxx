// Binary glTF 2.0 (.glb) writer for a whole Model, see cwModelWriter.h.
//
// Hand-written (with nlohmann-json for the JSON chunk) because VTK 9.1's vtkGLTFExporter
// exports a render window, not a dataset, and knows nothing of part names, colours or groups.
// Layout: one mesh and one node per part (node name = part name), FLOAT VEC3 positions with
// the min/max the specification requires, optional float normals, UNSIGNED_INT triangle
// indices, a material per coloured part (baseColorFactor), and the groups as parent nodes.
// A group is written as a new node each time the part order enters it again, so that the
// depth-first node order cwGltfReader uses gives back the parts in their original order.
#include "cwModelWriter.h"

#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <new>
#include <utility>

namespace cw
{
namespace
{

using json = nlohmann::json;

constexpr uint32_t GlbMagic = 0x46546C67;     // "glTF"
constexpr uint32_t GlbJsonChunk = 0x4E4F534A; // "JSON"
constexpr uint32_t GlbBinChunk = 0x004E4942;  // "BIN\0"
constexpr int FloatType = 5126;
constexpr int UnsignedIntType = 5125;
constexpr int ArrayBufferTarget = 34962;
constexpr int ElementArrayBufferTarget = 34963;

void AppendU32(std::string& out, uint32_t v)
{
  const char bytes[4] = { char(v & 0xFF), char((v >> 8) & 0xFF), char((v >> 16) & 0xFF),
    char((v >> 24) & 0xFF) };
  out.append(bytes, 4);
}

class GlbBuilder
{
public:
  explicit GlbBuilder(const std::string& path)
    : Path(path)
  {
    this->Doc["asset"] = { { "version", "2.0" }, { "generator", "Cutaway" } };
    this->Doc["nodes"] = json::array();
  }

  /// A bufferView of the bytes, 4-byte aligned in the BIN chunk; returns its index.
  size_t AddBufferView(const void* data, size_t size, int target)
  {
    const size_t offset = this->Bin.size();
    this->Bin.append(static_cast<const char*>(data), size);
    this->Bin.append((4 - this->Bin.size() % 4) % 4, '\0');
    this->Doc["bufferViews"].push_back(
      { { "buffer", 0 }, { "byteOffset", offset }, { "byteLength", size }, { "target", target } });
    return this->Doc["bufferViews"].size() - 1;
  }

  size_t AddAccessor(size_t view, int componentType, size_t count, const char* type)
  {
    this->Doc["accessors"].push_back({ { "bufferView", view }, { "componentType", componentType },
      { "count", count }, { "type", type } });
    return this->Doc["accessors"].size() - 1;
  }

  size_t AddNode(const std::string& name)
  {
    this->Doc["nodes"].push_back({ { "name", name } });
    return this->Doc["nodes"].size() - 1;
  }

  /// Makes node a child of parent, or a scene root when parent is -1.
  void Attach(size_t node, long parent)
  {
    if (parent < 0)
    {
      this->Roots.push_back(node);
    }
    else
    {
      this->Doc["nodes"][static_cast<size_t>(parent)]["children"].push_back(node);
    }
  }

  /// The mesh of one part, or -1 when it has no triangle (glTF accessors cannot be empty).
  long AddMesh(vtkPolyData* mesh, const std::string& name, const double* rgb)
  {
    if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPoints() == 0 || !mesh->GetPolys())
    {
      return -1;
    }
    const vtkIdType n = mesh->GetNumberOfPoints();
    if (static_cast<uint64_t>(n) > std::numeric_limits<uint32_t>::max())
    {
      throw WriteError(this->Path + ": part '" + name + "' has too many points for glTF");
    }
    std::vector<uint32_t> indices;
    indices.reserve(static_cast<size_t>(mesh->GetNumberOfPolys()) * 3);
    auto it = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      for (vtkIdType k = 1; k + 1 < size; ++k) // parts are triangles; fan anything else
      {
        indices.push_back(static_cast<uint32_t>(ids[0]));
        indices.push_back(static_cast<uint32_t>(ids[k]));
        indices.push_back(static_cast<uint32_t>(ids[k + 1]));
      }
    }
    if (indices.empty())
    {
      return -1;
    }

    std::vector<float> positions(static_cast<size_t>(n) * 3);
    std::vector<double> lo(3, std::numeric_limits<double>::max());
    std::vector<double> hi(3, std::numeric_limits<double>::lowest());
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      mesh->GetPoints()->GetPoint(i, p);
      for (int c = 0; c < 3; ++c)
      {
        const float f = static_cast<float>(p[c]);
        positions[3 * i + c] = f;
        // min/max of the stored floats, as the specification asks.
        lo[c] = std::min(lo[c], static_cast<double>(f));
        hi[c] = std::max(hi[c], static_cast<double>(f));
      }
    }
    json attributes;
    const size_t posView =
      this->AddBufferView(positions.data(), positions.size() * sizeof(float), ArrayBufferTarget);
    const size_t posAccessor =
      this->AddAccessor(posView, FloatType, static_cast<size_t>(n), "VEC3");
    this->Doc["accessors"][posAccessor]["min"] = lo;
    this->Doc["accessors"][posAccessor]["max"] = hi;
    attributes["POSITION"] = posAccessor;

    vtkDataArray* normals = mesh->GetPointData()->GetNormals();
    if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == n)
    {
      std::vector<float> values(static_cast<size_t>(n) * 3);
      for (vtkIdType i = 0; i < n; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          values[3 * i + c] = static_cast<float>(normals->GetComponent(i, c));
        }
      }
      const size_t view =
        this->AddBufferView(values.data(), values.size() * sizeof(float), ArrayBufferTarget);
      attributes["NORMAL"] = this->AddAccessor(view, FloatType, static_cast<size_t>(n), "VEC3");
    }

    const size_t indexView = this->AddBufferView(
      indices.data(), indices.size() * sizeof(uint32_t), ElementArrayBufferTarget);
    json primitive = { { "attributes", attributes },
      { "indices", this->AddAccessor(indexView, UnsignedIntType, indices.size(), "SCALAR") },
      { "mode", 4 } };
    if (rgb)
    {
      this->Doc["materials"].push_back({ { "name", name },
        { "pbrMetallicRoughness",
          { { "baseColorFactor", { rgb[0], rgb[1], rgb[2], 1.0 } }, { "metallicFactor", 0.0 },
            { "roughnessFactor", 1.0 } } } });
      primitive["material"] = this->Doc["materials"].size() - 1;
    }
    this->Doc["meshes"].push_back({ { "name", name }, { "primitives", { primitive } } });
    return static_cast<long>(this->Doc["meshes"].size() - 1);
  }

  std::string Finish()
  {
    this->Doc["scene"] = 0;
    this->Doc["scenes"] = { { { "nodes", this->Roots } } };
    if (!this->Bin.empty())
    {
      this->Doc["buffers"] = { { { "byteLength", this->Bin.size() } } };
    }
    // Part names come from files; replace invalid UTF-8 rather than fail the save.
    std::string text = this->Doc.dump(-1, ' ', false, json::error_handler_t::replace);
    text.append((4 - text.size() % 4) % 4, ' ');
    const uint64_t total =
      12 + 8 + text.size() + (this->Bin.empty() ? 0 : 8 + uint64_t(this->Bin.size()));
    if (total > std::numeric_limits<uint32_t>::max())
    {
      throw WriteError(this->Path + ": the model is too large for a .glb (over 4 GiB)");
    }
    std::string out;
    out.reserve(static_cast<size_t>(total));
    AppendU32(out, GlbMagic);
    AppendU32(out, 2);
    AppendU32(out, static_cast<uint32_t>(total));
    AppendU32(out, static_cast<uint32_t>(text.size()));
    AppendU32(out, GlbJsonChunk);
    out += text;
    if (!this->Bin.empty())
    {
      AppendU32(out, static_cast<uint32_t>(this->Bin.size()));
      AppendU32(out, GlbBinChunk);
      out += this->Bin;
    }
    return out;
  }

  json& Nodes() { return this->Doc["nodes"]; }

private:
  std::string Path;
  json Doc;
  std::string Bin;
  std::vector<size_t> Roots;
};

} // namespace

void WriteGlb(vtkPartitionedDataSetCollection* model, const std::string& path)
{
  if (!model)
  {
    throw WriteError(path + ": no model to write");
  }
  std::string bytes;
  try
  {
    GlbBuilder glb(path);
    // The chain of group nodes the previous part sat in: (group name, node index).
    std::vector<std::pair<std::string, size_t>> open;
    for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
    {
      const std::string name = GetPartName(model, i);
      const std::vector<std::string> groups = GetPartGroups(model, i);
      size_t keep = 0;
      while (keep < open.size() && keep < groups.size() && open[keep].first == groups[keep])
      {
        ++keep;
      }
      open.resize(keep);
      for (size_t g = keep; g < groups.size(); ++g)
      {
        const size_t node = glb.AddNode(groups[g]);
        glb.Attach(node, open.empty() ? -1 : static_cast<long>(open.back().second));
        open.emplace_back(groups[g], node);
      }
      double rgb[3];
      const bool hasColor = GetPartColor(model, i, rgb);
      const long mesh = glb.AddMesh(GetPartMesh(model, i), name, hasColor ? rgb : nullptr);
      const size_t node = glb.AddNode(name);
      if (mesh >= 0)
      {
        glb.Nodes()[node]["mesh"] = mesh;
      }
      glb.Attach(node, open.empty() ? -1 : static_cast<long>(open.back().second));
    }
    bytes = glb.Finish();
  }
  catch (const WriteError&)
  {
    throw;
  }
  catch (const std::bad_alloc&)
  {
    throw WriteError(path + ": out of memory while building the .glb");
  }
  catch (const std::exception& e)
  {
    throw WriteError(path + ": cannot build the .glb: " + e.what());
  }
  AtomicWriteBytes(path, bytes);
}

} // namespace cw
