// Tests of the glTF 2.0 reader and .glb writer: a real CAD assembly (2CylinderEngine), the
// broken files of assimp's test suite, GLBs corrupted here (truncated, random, patched), and
// the WriteGlb -> ReadModel round trip. Expected numbers are cross-checked by a small
// independent parse of the file's JSON with nlohmann-json, not taken from the reader.
#include "cwFormatReaders.h"
#include "cwMeshInfo.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwTestUtil.h"

#include <nlohmann/json.hpp>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <random>

namespace
{

using json = nlohmann::json;

const std::string Gltf2 = std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/";
const std::string EnginePath = Gltf2 + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";

// --- GLB packing, independent of the code under test --------------------------------------

uint32_t U32(const std::string& b, size_t at)
{
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

void PutU32(std::string& b, uint32_t v)
{
  b.append(reinterpret_cast<const char*>(&v), 4);
}

/// JSON and BIN chunk of a well-formed GLB.
std::pair<json, std::string> UnpackGlb(const std::string& bytes)
{
  const uint32_t jsonLength = U32(bytes, 12);
  json doc = json::parse(bytes.substr(20, jsonLength));
  std::string bin;
  const size_t binAt = 20 + jsonLength;
  if (binAt + 8 <= bytes.size())
  {
    bin = bytes.substr(binAt + 8, U32(bytes, binAt));
  }
  return { doc, bin };
}

std::string PackGlb(const json& doc, const std::string& bin)
{
  std::string text = doc.dump();
  text.append((4 - text.size() % 4) % 4, ' ');
  std::string padded = bin;
  padded.append((4 - padded.size() % 4) % 4, '\0');
  std::string out;
  PutU32(out, 0x46546C67);
  PutU32(out, 2);
  PutU32(out, static_cast<uint32_t>(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + padded.size())));
  PutU32(out, static_cast<uint32_t>(text.size()));
  PutU32(out, 0x4E4F534A);
  out += text;
  if (!bin.empty())
  {
    PutU32(out, static_cast<uint32_t>(padded.size()));
    PutU32(out, 0x004E4942);
    out += padded;
  }
  return out;
}

std::string Base64(const std::string& in)
{
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3)
  {
    const uint32_t v = (uint8_t(in[i]) << 16) | (uint8_t(in[i + 1]) << 8) | uint8_t(in[i + 2]);
    for (int k = 3; k >= 0; --k)
    {
      out += abc[(v >> (6 * k)) & 63];
    }
  }
  if (i < in.size())
  {
    uint32_t v = uint8_t(in[i]) << 16;
    if (i + 1 < in.size())
    {
      v |= uint8_t(in[i + 1]) << 8;
    }
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < in.size() ? abc[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

template <typename T>
std::string Bytes(const std::vector<T>& v)
{
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

/// A .gltf of one node and one primitive over a buffer given inline: positions (float
/// VEC3) then optional uint32 indices. Tests edit the returned document to break it.
json TinyGltf(
  const std::vector<float>& positions, const std::vector<uint32_t>& indices, std::string* binOut)
{
  const std::string bin = Bytes(positions) + Bytes(indices);
  *binOut = bin;
  json doc = { { "asset", { { "version", "2.0" } } }, { "scene", 0 },
    { "scenes", { { { "nodes", { 0 } } } } }, { "nodes", { { { "name", "tri" }, { "mesh", 0 } } } },
    { "meshes",
      { { { "name", "triMesh" },
        { "primitives", { { { "attributes", { { "POSITION", 0 } } }, { "mode", 4 } } } } } } },
    { "buffers",
      { { { "byteLength", bin.size() },
        { "uri", "data:application/octet-stream;base64," + Base64(bin) } } } },
    { "bufferViews",
      { { { "buffer", 0 }, { "byteOffset", 0 }, { "byteLength", positions.size() * 4 } } } },
    { "accessors",
      { { { "bufferView", 0 }, { "componentType", 5126 }, { "count", positions.size() / 3 },
        { "type", "VEC3" } } } } };
  if (!indices.empty())
  {
    doc["bufferViews"].push_back({ { "buffer", 0 }, { "byteOffset", positions.size() * 4 },
      { "byteLength", indices.size() * 4 } });
    doc["accessors"].push_back({ { "bufferView", 1 }, { "componentType", 5125 },
      { "count", indices.size() }, { "type", "SCALAR" } });
    doc["meshes"][0]["primitives"][0]["indices"] = 1;
  }
  return doc;
}

const std::vector<float> Quad = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0 };

/// Reads path and returns the InputError's message; fails the test if it loads or throws
/// anything else.
std::string ReadError(const std::string& path)
{
  try
  {
    cw::ReadModel(path);
  }
  catch (const cw::InputError& e)
  {
    return e.what();
  }
  catch (const std::exception& e)
  {
    ADD_FAILURE() << path << ": threw a non-InputError: " << e.what();
    return "";
  }
  ADD_FAILURE() << path << ": loaded, expected an InputError";
  return "";
}

vtkSmartPointer<vtkPolyData> Cube(double x0, bool withNormals = false)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(x0 + (i & 1), (i >> 1) & 1, (i >> 2) & 1);
  }
  const vtkIdType faces[12][3] = { { 0, 2, 1 }, { 1, 2, 3 }, { 4, 5, 6 }, { 5, 7, 6 }, { 0, 1, 4 },
    { 1, 5, 4 }, { 2, 6, 3 }, { 3, 6, 7 }, { 0, 4, 2 }, { 2, 4, 6 }, { 1, 3, 5 }, { 3, 7, 5 } };
  vtkNew<vtkCellArray> polys;
  for (const auto& f : faces)
  {
    polys->InsertNextCell(3, f);
  }
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  if (withNormals)
  {
    vtkNew<vtkFloatArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    for (int i = 0; i < 8; ++i)
    {
      normals->InsertNextTuple3(0, 0, 1);
    }
    mesh->GetPointData()->SetNormals(normals);
  }
  return mesh;
}

/// A model of four cubes: "a" in G1, "a" in G1/G2, "b" at the root, "c" in G1 again.
vtkSmartPointer<vtkPartitionedDataSetCollection> SmallModel()
{
  std::vector<cw::RawPart> parts(4);
  parts[0].Name = "a";
  parts[0].Groups = { "G1" };
  parts[0].HasColor = true;
  parts[0].Color = { { 1.0, 0.0, 0.0 } };
  parts[1].Name = "a";
  parts[1].Groups = { "G1", "G2" };
  parts[1].HasColor = true;
  parts[1].Color = { { 0.25, 0.5, 0.75 } };
  parts[2].Name = "b";
  parts[3].Name = "c";
  parts[3].Groups = { "G1" };
  for (size_t i = 0; i < parts.size(); ++i)
  {
    parts[i].Mesh = Cube(2.0 * i + 0.1, i == 1);
  }
  return cw::BuildModel(parts);
}

std::string ValidGlb(const cwtest::TempDir& dir)
{
  const std::string path = dir.File("valid.glb");
  cw::WriteGlb(SmallModel(), path);
  return cwtest::ReadText(path);
}

// --- Column-major 4x4 matrices for the independent transform check -----------------------

using M4 = std::array<double, 16>;

M4 Mul(const M4& a, const M4& b)
{
  M4 c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row)
      for (int k = 0; k < 4; ++k)
        c[col * 4 + row] += a[k * 4 + row] * b[col * 4 + k];
  return c;
}

} // namespace

// --- A real assembly ------------------------------------------------------------------------

TEST(GltfEngine, PartsTrianglesAndTransforms)
{
  cw::Diagnostics diag;
  auto model = cw::ReadModel(EnginePath, &diag);
  ASSERT_TRUE(model);

  // Independent reading of the same file: JSON and BIN chunk.
  auto [doc, bin] = UnpackGlb(cwtest::ReadText(EnginePath));
  std::vector<long> parent(doc["nodes"].size(), -1);
  for (size_t i = 0; i < doc["nodes"].size(); ++i)
    for (const auto& c : doc["nodes"][i].value("children", json::array()))
      parent[c.get<size_t>()] = static_cast<long>(i);

  // The file's nodes in depth-first order from the scene: one part per triangle primitive of
  // each node with a mesh.
  std::vector<size_t> meshNodes;
  std::vector<size_t> stack;
  for (auto it = doc["scenes"][0]["nodes"].rbegin(); it != doc["scenes"][0]["nodes"].rend(); ++it)
    stack.push_back(it->get<size_t>());
  while (!stack.empty())
  {
    size_t n = stack.back();
    stack.pop_back();
    if (doc["nodes"][n].contains("mesh"))
      meshNodes.push_back(n);
    auto children = doc["nodes"][n].value("children", json::array());
    for (auto it = children.rbegin(); it != children.rend(); ++it)
      stack.push_back(it->get<size_t>());
  }
  EXPECT_EQ(meshNodes.size(), 67u);
  std::vector<std::string> partMesh; // the mesh name of each expected part, in order
  for (size_t n : meshNodes)
  {
    const json& mesh = doc["meshes"][doc["nodes"][n]["mesh"].get<size_t>()];
    for (size_t k = 0; k < mesh["primitives"].size(); ++k)
      partMesh.push_back(mesh["name"]);
  }
  EXPECT_EQ(partMesh.size(), 115u); // the data README's 115 parts
  ASSERT_EQ(cw::GetNumberOfParts(model), partMesh.size());

  // Nodes are unnamed, so parts take their mesh's name, repeats made unique in order.
  EXPECT_EQ(cw::GetPartName(model, 0), "body");
  EXPECT_GE(cw::FindPart(model, "Piston_123-844_0_Parts_1"), 0);
  EXPECT_GE(cw::FindPart(model, "Piston_123-844_0_Parts_1_2"), 0);
  EXPECT_GE(cw::FindPart(model, "Spring_Link__0_Parts_1_20"), 0);
  EXPECT_GE(cw::FindPart(model, "Spring_Link__0_Parts_1_60"), 0); // 60 spring-link parts
  EXPECT_EQ(cw::FindPart(model, "Spring_Link__0_Parts_1_61"), -1);
  EXPECT_GE(cw::FindPart(model, "Lifter_123-923_0_Parts_1"), 0);
  for (size_t k = 0; k < partMesh.size(); ++k)
  {
    EXPECT_EQ(cw::GetPartName(model, static_cast<unsigned>(k)).rfind(partMesh[k], 0), 0u)
      << "part " << k;
    EXPECT_TRUE(cw::GetPartGroups(model, k).empty()); // no ancestor is named
  }

  // Triangles: the index counts of the file, less the degenerate ones CleanPartMesh reports.
  long fileTriangles = 0;
  for (size_t n : meshNodes)
    for (const auto& p : doc["meshes"][doc["nodes"][n]["mesh"].get<size_t>()]["primitives"])
      fileTriangles += doc["accessors"][p["indices"].get<size_t>()]["count"].get<long>() / 3;
  EXPECT_EQ(fileTriangles, 121496);
  long degenerate = 0;
  for (const auto& w : diag.Warnings)
  {
    const size_t at = w.find(" degenerate triangles removed");
    if (at != std::string::npos)
    {
      const size_t start = w.rfind(' ', at - 1) + 1;
      degenerate += std::stol(w.substr(start, at - start));
    }
  }
  EXPECT_EQ(cw::GetNumberOfTriangles(model) + degenerate, fileTriangles);
  // 11154 triangles repeat an index (counted below from the indices), 6 more have zero area.
  long repeated = 0;
  for (size_t n : meshNodes)
    for (const auto& p : doc["meshes"][doc["nodes"][n]["mesh"].get<size_t>()]["primitives"])
    {
      const json& acc = doc["accessors"][p["indices"].get<size_t>()];
      ASSERT_EQ(acc["componentType"], 5123);
      const json& view = doc["bufferViews"][acc["bufferView"].get<size_t>()];
      const size_t base = view.value("byteOffset", 0) + acc.value("byteOffset", 0);
      for (size_t t = 0; t + 2 < acc["count"].get<size_t>(); t += 3)
      {
        uint16_t v[3];
        std::memcpy(v, bin.data() + base + 2 * t, 6);
        repeated += v[0] == v[1] || v[1] == v[2] || v[0] == v[2];
      }
    }
  EXPECT_EQ(repeated, 11154);
  EXPECT_EQ(degenerate, 11160);
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 110336);

  // Transforms: every part's points equal its accessor data moved by the composed node
  // matrices, computed here from the JSON.
  double modelLo[3] = { 1e300, 1e300, 1e300 }, modelHi[3] = { -1e300, -1e300, -1e300 };
  unsigned int part = 0;
  for (size_t k = 0; k < meshNodes.size(); ++k)
  {
    M4 world = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };
    for (long n = static_cast<long>(meshNodes[k]); n >= 0; n = parent[n])
    {
      if (doc["nodes"][n].contains("matrix"))
        world = Mul(doc["nodes"][n]["matrix"].get<M4>(), world);
    }
    for (const auto& prim :
      doc["meshes"][doc["nodes"][meshNodes[k]]["mesh"].get<size_t>()]["primitives"])
    {
      vtkPoints* points = cw::GetPartMesh(model, part)->GetPoints();
      const json& acc = doc["accessors"][prim["attributes"]["POSITION"].get<size_t>()];
      const json& view = doc["bufferViews"][acc["bufferView"].get<size_t>()];
      const size_t stride = view.value("byteStride", 12);
      const size_t base = view.value("byteOffset", 0) + acc.value("byteOffset", 0);
      vtkIdType p = 0;
      for (size_t i = 0; i < acc["count"].get<size_t>(); ++i, ++p)
      {
        float v[3];
        std::memcpy(v, bin.data() + base + i * stride, 12);
        double expected[3];
        for (int r = 0; r < 3; ++r)
          expected[r] = world[r] * v[0] + world[4 + r] * v[1] + world[8 + r] * v[2] + world[12 + r];
        double got[3];
        points->GetPoint(p, got);
        for (int r = 0; r < 3; ++r)
        {
          ASSERT_NEAR(got[r], expected[r], 1e-3 * (1 + std::abs(expected[r])))
            << "part " << part << " point " << i;
          modelLo[r] = std::min(modelLo[r], expected[r]);
          modelHi[r] = std::max(modelHi[r], expected[r]);
        }
      }
      EXPECT_EQ(p, points->GetNumberOfPoints()) << "part " << part;
      ++part;
    }
  }
  // 26 of the 115 parts are closed once coincident points are merged (the data README).
  int closed = 0;
  for (unsigned int k = 0; k < cw::GetNumberOfParts(model); ++k)
    closed += cw::IsClosedSurface(cw::GetPartMesh(model, k)) ? 1 : 0;
  EXPECT_EQ(closed, 26);
  // The model's bounds, and the node matrices matter: without them the data lies elsewhere.
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  double rawLo[3] = { 1e300, 1e300, 1e300 }, rawHi[3] = { -1e300, -1e300, -1e300 };
  for (unsigned int k = 0; k < cw::GetNumberOfParts(model); ++k)
  {
    double b[6];
    cw::GetPartMesh(model, k)->GetPoints()->GetBounds(b);
    for (int r = 0; r < 3; ++r)
    {
      lo[r] = std::min(lo[r], b[2 * r]);
      hi[r] = std::max(hi[r], b[2 * r + 1]);
    }
  }
  for (size_t n : meshNodes)
    for (const auto& prim : doc["meshes"][doc["nodes"][n]["mesh"].get<size_t>()]["primitives"])
    {
      const json& acc = doc["accessors"][prim["attributes"]["POSITION"].get<size_t>()];
      for (int r = 0; r < 3; ++r)
      {
        rawLo[r] = std::min(rawLo[r], acc["min"][r].get<double>());
        rawHi[r] = std::max(rawHi[r], acc["max"][r].get<double>());
      }
    }
  double rawDifference = 0;
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_NEAR(lo[r], modelLo[r], 1e-3);
    EXPECT_NEAR(hi[r], modelHi[r], 1e-3);
    rawDifference =
      std::max({ rawDifference, std::abs(rawLo[r] - modelLo[r]), std::abs(rawHi[r] - modelHi[r]) });
  }
  EXPECT_NEAR(modelLo[0], -371.692, 1e-3);
  EXPECT_NEAR(modelHi[0], 371.692, 1e-3);
  EXPECT_NEAR(modelLo[2], -140.0, 1e-3);
  EXPECT_GT(rawDifference, 50.0);
}

TEST(GltfEngine, ColoursFromMaterials)
{
  auto model = cw::ReadModel(EnginePath);
  auto [doc, bin] = UnpackGlb(cwtest::ReadText(EnginePath));
  // body_20 (mesh 5) uses material 6: (0, 0.425, 0.425).
  const int part = cw::FindPart(model, "body_20");
  ASSERT_GE(part, 0);
  ASSERT_EQ(doc["meshes"][5]["name"], "body_20");
  const auto factor = doc["materials"][doc["meshes"][5]["primitives"][0]["material"].get<size_t>()]
                         ["pbrMetallicRoughness"]["baseColorFactor"];
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, part, rgb));
  for (int c = 0; c < 3; ++c)
    EXPECT_DOUBLE_EQ(rgb[c], factor[c].get<double>());
}

// --- The broken files of assimp's glTF2 test suite -----------------------------------------

TEST(GltfBrokenFiles, EachGivesAnInputErrorNamingFileAndProblem)
{
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
    { "IndexOutOfRange/IndexOutOfRange.gltf", { "refers to vertex 255", "only 24 vertices" } },
    { "IndexOutOfRange/AllIndicesOutOfRange.gltf", { "refers to vertex", "only 24 vertices" } },
    { "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", { "non-finite" } },
    { "MissingBin/BoxTextured.gltf", { "BoxTextured0.bin", "not found" } },
    { "RecursiveNodes/RecursiveNodes.gltf", { "cycle" } },
    { "SchemaFailures/sceneWrongType.gltf", { "scene:", "non-negative integer", "hello" } },
    { "wrongTypes/badArray.gltf", { "meshes[0].primitives", "expected an array" } },
    { "wrongTypes/badExtension.gltf", { "KHR_texture_transform", "expected an object" } },
    { "wrongTypes/badNumber.gltf", { "normalTexture.scale", "expected a number" } },
    { "wrongTypes/badObject.gltf", { "pbrMetallicRoughness", "expected an object" } },
    { "wrongTypes/badString.gltf", { "scenes[0].name", "expected a string" } },
    { "wrongTypes/badUint.gltf", { "baseColorTexture.index", "non-negative integer" } },
    { "IncorrectVertexArrays/Cube.gltf", { "bufferViews[2]", "past the end of buffers[0]" } },
    { "TestNoRootNode/NoScene.gltf", { "scene", "out of range", "0 scenes" } },
    { "TestNoRootNode/SceneWithoutNodes.gltf", { "no part with triangles" } },
    { "draco/2CylinderEngine.gltf", { "KHR_draco_mesh_compression", "not supported" } },
  };
  for (const auto& [file, words] : cases)
  {
    const std::string path = Gltf2 + file;
    const std::string message = ReadError(path);
    std::cout << "  " << file << " -> " << message.substr(message.find(": ") + 2) << "\n";
    EXPECT_NE(message.find(path), std::string::npos) << message;
    for (const auto& w : words)
    {
      EXPECT_NE(message.find(w), std::string::npos)
        << file << ": '" << w << "' not in: " << message;
    }
  }
}

TEST(GltfBrokenFiles, BadNormalsStillLoad)
{
  // The normals are wrong, the geometry is not; normals are not read.
  auto model = cw::ReadModel(Gltf2 + "BoxBadNormals-glTF-Binary/BoxBadNormals.glb");
  ASSERT_EQ(cw::GetNumberOfParts(model), 1u);
  EXPECT_EQ(cw::GetPartName(model, 0), "nodes_1");
  EXPECT_EQ(cw::GetPartGroups(model, 0), std::vector<std::string>{ "nodes_0" });
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 12);
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(model, 0, rgb));
  EXPECT_NEAR(rgb[0], 0.8, 1e-6);
  EXPECT_EQ(rgb[1], 0.0);
  // The root's matrix turns +y into +z: the 0.5 box (accessor 0) stays a 0.5 box.
  double b[6];
  cw::GetPartMesh(model, 0)->GetPoints()->GetBounds(b);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(b[i], i % 2 ? 0.5 : -0.5, 1e-6);
}

TEST(GltfBrokenFiles, EmbeddedBoxLoads)
{
  // data: URIs in a file from the wild.
  auto model = cw::ReadModel(Gltf2 + "BoxTextured-glTF-Embedded/BoxTextured.gltf");
  EXPECT_EQ(cw::GetNumberOfParts(model), 1u);
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 12);
}

// --- GLBs corrupted here ------------------------------------------------------------------

TEST(GltfCorrupt, TruncatedAtEveryByte)
{
  cwtest::TempDir dir;
  const std::string good = ValidGlb(dir);
  ASSERT_GT(good.size(), 100u);
  const std::string path = dir.File("cut.glb");
  for (size_t n = 0; n < good.size(); ++n)
  {
    cwtest::WriteText(path, good.substr(0, n));
    const std::string message = ReadError(path);
    ASSERT_FALSE(message.empty()) << "truncated at " << n;
    if (n >= 12)
    {
      ASSERT_NE(message.find("truncated GLB"), std::string::npos) << n << ": " << message;
    }
  }
}

TEST(GltfCorrupt, EveryByteChangedNeverCrashes)
{
  // Each byte replaced in turn: an InputError or a model, never a crash or another exception
  // (run under AddressSanitizer to catch out-of-bounds reads).
  cwtest::TempDir dir;
  const std::string good = ValidGlb(dir);
  const std::string path = dir.File("mutated.glb");
  std::mt19937 rng(7);
  int errors = 0, loads = 0;
  for (size_t i = 0; i < good.size(); ++i)
  {
    std::string bad = good;
    bad[i] = static_cast<char>(bad[i] ^ (1 + rng() % 255));
    cwtest::WriteText(path, bad);
    try
    {
      cw::Diagnostics diag;
      cw::ReadModel(path, &diag);
      ++loads;
    }
    catch (const cw::InputError&)
    {
      ++errors;
    }
  }
  EXPECT_GT(errors, 0);
  EXPECT_GT(loads, 0); // most of the BIN chunk is coordinates: any value reads
}

TEST(GltfCorrupt, RandomBytes)
{
  cwtest::TempDir dir;
  std::mt19937 rng(12345);
  const std::string path = dir.File("random.glb");
  const std::string gltfPath = dir.File("random.gltf");
  for (int trial = 0; trial < 300; ++trial)
  {
    std::string bytes(rng() % 2000, '\0');
    for (auto& c : bytes)
      c = static_cast<char>(rng());
    if (trial % 2 == 1 && bytes.size() >= 12)
    {
      // A valid header over random chunks gets past the magic check.
      std::string header;
      PutU32(header, 0x46546C67);
      PutU32(header, 2);
      PutU32(header, static_cast<uint32_t>(bytes.size()));
      bytes.replace(0, 12, header);
    }
    cwtest::WriteText(path, bytes);
    ASSERT_FALSE(ReadError(path).empty()) << "trial " << trial;
    cwtest::WriteText(gltfPath, bytes);
    ASSERT_FALSE(ReadError(gltfPath).empty()) << "trial " << trial;
  }
}

TEST(GltfCorrupt, HeaderAndChunkLengths)
{
  cwtest::TempDir dir;
  const std::string good = ValidGlb(dir);
  const std::string path = dir.File("bad.glb");
  auto withU32 = [&](size_t at, uint32_t v)
  {
    std::string b = good;
    std::memcpy(&b[at], &v, 4);
    return cwtest::WriteText(path, b);
  };
  EXPECT_NE(ReadError(withU32(0, 0x12345678)).find("magic"), std::string::npos);
  EXPECT_NE(ReadError(withU32(4, 1)).find("version 1"), std::string::npos);
  EXPECT_NE(ReadError(withU32(8, 0xFFFFFFF0u)).find("truncated GLB"), std::string::npos);
  EXPECT_NE(ReadError(withU32(8, 40)).find("but the file has"), std::string::npos);
  // JSON chunk length past the end of the file, and a BIN chunk length past the end.
  EXPECT_NE(ReadError(withU32(12, 0xFFFFFFF0u)).find("only"), std::string::npos);
  const size_t binAt = 20 + U32(good, 12);
  EXPECT_NE(ReadError(withU32(binAt, U32(good, binAt) + 4)).find("remain"), std::string::npos);
  // A BIN chunk shorter than the buffer's byteLength.
  {
    auto [doc, bin] = UnpackGlb(good);
    cwtest::WriteText(path, PackGlb(doc, bin.substr(0, bin.size() - 8)));
    const std::string m = ReadError(path);
    EXPECT_NE(m.find("byteLength is " + std::to_string(bin.size())), std::string::npos) << m;
    // A buffer too short for its views.
    doc["buffers"][0]["byteLength"] = 16;
    cwtest::WriteText(path, PackGlb(doc, bin));
    EXPECT_NE(ReadError(path).find("past the end of buffers[0]"), std::string::npos);
  }
  // The first chunk must be JSON.
  EXPECT_NE(ReadError(withU32(16, 0x004E4942)).find("not the JSON chunk"), std::string::npos);
}

TEST(GltfCorrupt, PatchedDocuments)
{
  cwtest::TempDir dir;
  const auto unpacked = UnpackGlb(ValidGlb(dir));
  const json& doc0 = unpacked.first;
  const std::string& bin = unpacked.second;
  const std::string path = dir.File("patched.glb");
  auto check = [&](const std::function<void(json&)>& patch, const std::vector<std::string>& words)
  {
    json doc = doc0;
    patch(doc);
    cwtest::WriteText(path, PackGlb(doc, bin));
    const std::string m = ReadError(path);
    for (const auto& w : words)
      EXPECT_NE(m.find(w), std::string::npos) << "'" << w << "' not in: " << m;
  };
  check([](json& d) { d["accessors"][0]["count"] = 100000; }, { "accessors[0]", "do not fit" });
  check([](json& d) { d["accessors"][0]["count"] = uint64_t(1) << 62; }, { "do not fit" });
  check([](json& d) { d["accessors"][0]["byteOffset"] = 90; }, { "do not fit" });
  check([](json& d) { d["accessors"][0]["count"] = "8"; }, { "accessors[0].count", "expected" });
  check([](json& d) { d["accessors"][0]["count"] = -1; }, { "accessors[0].count" });
  check([](json& d) { d["accessors"][0]["count"] = 1.5; }, { "accessors[0].count" });
  check([](json& d) { d["accessors"][0]["count"] = 0; }, { "at least 1" });
  check([](json& d) { d["accessors"][0]["type"] = "VEC7"; }, { "VEC7" });
  check([](json& d) { d["accessors"][0]["type"] = "VEC2"; }, { "VEC3" });
  check([](json& d) { d["accessors"][0]["componentType"] = 5130; }, { "5130" });
  check(
    [](json& d) { d["accessors"][0]["sparse"] = json::object(); }, { "sparse", "not supported" });
  check([](json& d) { d["accessors"][0].erase("bufferView"); }, { "no bufferView" });
  check([](json& d) { d["accessors"][0]["bufferView"] = 999; }, { "bufferViews index 999" });
  check([](json& d) { d["bufferViews"][0]["buffer"] = 3; }, { "buffers index 3" });
  check([](json& d) { d["bufferViews"][0]["byteOffset"] = uint64_t(-1); }, { "past the end" });
  check([](json& d) { d["bufferViews"][0]["byteLength"] = uint64_t(-1); }, { "past the end" });
  check([](json& d) { d["bufferViews"][0]["byteStride"] = 6; }, { "byteStride" });
  check([](json& d) { d["bufferViews"][0]["byteStride"] = 4; }, { "smaller than the element" });
  check([](json& d) { d["meshes"][0]["primitives"][0]["indices"] = 0; }, { "SCALAR" });
  check([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1; }, { "VEC3" });
  check([](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
    { "no POSITION" });
  check([](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; }, { "mode 9" });
  check([](json& d) { d["meshes"][0]["primitives"][0]["material"] = 50; }, { "materials index" });
  check([](json& d) { d["nodes"][1]["mesh"] = 77; }, { "meshes index 77" });
  check([](json& d) { d["nodes"][0]["children"].push_back(0); }, { "cycle" });
  check([](json& d) { d["nodes"][5]["children"].push_back(1); }, { "child of both" });
  check([](json& d) { d["scenes"][0]["nodes"].push_back(1); }, { "reached twice" });
  check([](json& d) { d["nodes"][1]["matrix"] = { 1, 2, 3 }; }, { "expected 16 numbers" });
  check([](json& d) { d["nodes"][1]["rotation"] = { 0, 0, 0, 0 }; }, { "quaternion" });
  check([](json& d) { d["nodes"][1]["name"] = json::array(); }, { "nodes[1].name" });
  check([](json& d) { d["asset"]["version"] = "1.0"; }, { "2.x" });
  check([](json& d) { d.erase("asset"); }, { "asset" });
  check([](json& d) { d["buffers"][0]["uri"] = "missing.bin"; }, { "missing.bin", "not found" });
  check([](json& d) { d["buffers"][0]["uri"] = "/etc/passwd"; }, { "relative" });
  check([](json& d) { d["buffers"][0]["uri"] = "http://example.com/a.bin"; }, { "relative" });
  check([](json& d) { d["buffers"][0]["uri"] = "data:;base64,@@@@"; }, { "base64" });
  check([](json& d) { d["extensionsRequired"] = { "KHR_draco_mesh_compression" }; },
    { "KHR_draco_mesh_compression" });
  check(
    [](json& d) {
      d["meshes"][0]["primitives"][0]["extensions"] = { { "EXT_x", 1 } };
    },
    { "extensions.EXT_x", "expected an object" });
}

TEST(GltfCorrupt, HugeIndexValues)
{
  cwtest::TempDir dir;
  std::string bin;
  json doc = TinyGltf(Quad, { 0, 1, 2, 0, 2, 2147483648u }, &bin);
  const std::string m = ReadError(cwtest::WriteText(dir.File("huge.gltf"), doc.dump()));
  EXPECT_NE(m.find("refers to vertex 2147483648"), std::string::npos) << m;
  doc = TinyGltf(Quad, { 0, 1, 2, 0, 2, 0xFFFFFFFFu }, &bin);
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("max.gltf"), doc.dump())).find("only 4 vertices"),
    std::string::npos);
}

TEST(GltfCorrupt, DeepAndCyclicHierarchies)
{
  cwtest::TempDir dir;
  std::string bin;
  json doc = TinyGltf(Quad, { 0, 1, 2 }, &bin);
  // A chain of 5000 named nodes over the mesh node.
  json nodes = json::array();
  for (int i = 0; i < 5000; ++i)
    nodes.push_back({ { "name", "n" + std::to_string(i) }, { "children", { i + 1 } } });
  nodes.push_back({ { "mesh", 0 } });
  doc["nodes"] = nodes;
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("deep.gltf"), doc.dump())).find("deeper than"),
    std::string::npos);
  // A cycle without scenes: no node is a root, and the cycle is still reported.
  doc.erase("scenes");
  doc.erase("scene");
  doc["nodes"] = { { { "children", { 1 } } }, { { "children", { 2 } } },
    { { "children", { 0 } }, { "mesh", 0 } } };
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("ring.gltf"), doc.dump())).find("cycle"),
    std::string::npos);
}

TEST(GltfCorrupt, DeeplyNestedJson)
{
  // A million nested arrays where an object is expected, and in "extras": no stack overflow.
  cwtest::TempDir dir;
  std::string bin;
  const std::string deep = std::string(1000000, '[') + std::string(1000000, ']');
  std::string text = TinyGltf(Quad, { 0, 1, 2 }, &bin).dump();
  const std::string bad = text.substr(0, text.size() - 1) + ",\"materials\":[" + deep + "]}";
  const std::string m = ReadError(cwtest::WriteText(dir.File("deep.gltf"), bad));
  EXPECT_NE(
    m.find("materials[0]: expected an object, got an array of 1 elements"), std::string::npos)
    << m;
  const std::string extras = text.substr(0, text.size() - 1) + ",\"extras\":" + deep + "}";
  EXPECT_EQ(cw::GetNumberOfParts(cw::ReadModel(cwtest::WriteText(dir.File("x.gltf"), extras))), 1u);
}

// --- Semantics on small files ---------------------------------------------------------------

TEST(GltfSemantics, DataUriBufferAndTransforms)
{
  cwtest::TempDir dir;
  std::string bin;
  json doc = TinyGltf(Quad, { 0, 1, 2, 0, 2, 3 }, &bin);
  // A named parent with T * R * S: scale 2, 90 degrees about z, then translate (10, 0, 0).
  doc["nodes"] = { { { "name", "root" }, { "children", { 1 } }, { "translation", { 10, 0, 0 } },
                     { "rotation", { 0, 0, std::sqrt(0.5), std::sqrt(0.5) } },
                     { "scale", { 2, 2, 2 } } },
    { { "mesh", 0 } } };
  doc["scenes"][0]["nodes"] = { 0 };
  const std::string path = cwtest::WriteText(dir.File("quad.gltf"), doc.dump());
  auto model = cw::ReadModel(path);
  ASSERT_EQ(cw::GetNumberOfParts(model), 1u);
  EXPECT_EQ(cw::GetPartName(model, 0), "triMesh"); // the node is unnamed
  EXPECT_EQ(cw::GetPartGroups(model, 0), std::vector<std::string>{ "root" });
  EXPECT_FALSE(cw::GetPartColor(model, 0, std::array<double, 3>().data()));
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 2);
  // (1, 0, 0) -> scaled (2, 0, 0) -> rotated (0, 2, 0) -> translated (10, 2, 0).
  double p[3];
  cw::GetPartMesh(model, 0)->GetPoints()->GetPoint(1, p);
  EXPECT_NEAR(p[0], 10, 1e-6);
  EXPECT_NEAR(p[1], 2, 1e-6);
  EXPECT_NEAR(p[2], 0, 1e-6);
  cw::GetPartMesh(model, 0)->GetPoints()->GetPoint(2, p); // (1, 1, 0) -> (8, 2, 0)
  EXPECT_NEAR(p[0], 8, 1e-6);
  EXPECT_NEAR(p[1], 2, 1e-6);

  // A corrupted base64 payload, and one too short for byteLength.
  json bad = doc;
  std::string uri = bad["buffers"][0]["uri"];
  uri[uri.size() - 5] = '*';
  bad["buffers"][0]["uri"] = uri;
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("b1.gltf"), bad.dump())).find("invalid base64"),
    std::string::npos);
  bad = doc;
  bad["buffers"][0]["uri"] = "data:application/octet-stream;base64," + Base64(bin.substr(0, 20));
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("b2.gltf"), bad.dump())).find("only 20 bytes"),
    std::string::npos);
}

TEST(GltfSemantics, StripsFansLinesAndCounts)
{
  cwtest::TempDir dir;
  std::string bin;
  json doc = TinyGltf(Quad, {}, &bin);
  auto& prims = doc["meshes"][0]["primitives"];
  json strip = prims[0];
  strip["mode"] = 5;
  json fan = prims[0];
  fan["mode"] = 6;
  json lines = prims[0];
  lines["mode"] = 1;
  prims = { strip, fan, lines };
  cw::Diagnostics diag;
  auto model = cw::ReadModel(cwtest::WriteText(dir.File("modes.gltf"), doc.dump()), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 2u);    // one part per triangle primitive
  EXPECT_EQ(cw::GetNumberOfTriangles(model), 4); // 2 from the strip, 2 from the fan
  EXPECT_EQ(cw::GetPartName(model, 0), "tri");
  EXPECT_EQ(cw::GetPartName(model, 1), "tri_2");
  bool warned = false;
  for (const auto& w : diag.Warnings)
    warned = warned || w.find("1 point/line primitives skipped") != std::string::npos;
  EXPECT_TRUE(warned);

  // 4 vertices cannot be TRIANGLES.
  doc = TinyGltf(Quad, {}, &bin);
  EXPECT_NE(ReadError(cwtest::WriteText(dir.File("four.gltf"), doc.dump())).find("multiple of 3"),
    std::string::npos);
  // Error messages name the part.
  EXPECT_NE(ReadError(dir.File("four.gltf")).find("part 'tri'"), std::string::npos);
}

TEST(GltfSemantics, NormalizedIntegerPositions)
{
  cwtest::TempDir dir;
  const std::vector<uint16_t> pos = { 0, 0, 0, 65535, 0, 0, 0, 65535, 0, 0 }; // 3 VEC3 + pad
  const std::string bin = Bytes(pos);
  json doc = { { "asset", { { "version", "2.0" } } },
    { "nodes", { { { "name", "q" }, { "mesh", 0 } } } },
    { "meshes", { { { "primitives", { { { "attributes", { { "POSITION", 0 } } } } } } } } },
    { "buffers",
      { { { "byteLength", bin.size() },
        { "uri", "data:application/octet-stream;base64," + Base64(bin) } } } },
    { "bufferViews", { { { "buffer", 0 }, { "byteLength", 18 } } } },
    { "accessors",
      { { { "bufferView", 0 }, { "componentType", 5123 }, { "normalized", true }, { "count", 3 },
        { "type", "VEC3" } } } } };
  // No scenes: the parentless nodes are the roots.
  auto model = cw::ReadModel(cwtest::WriteText(dir.File("u16.gltf"), doc.dump()));
  ASSERT_EQ(cw::GetNumberOfParts(model), 1u);
  double p[3];
  cw::GetPartMesh(model, 0)->GetPoints()->GetPoint(1, p);
  EXPECT_DOUBLE_EQ(p[0], 1.0);
}

// --- Writing ---------------------------------------------------------------------------------

TEST(GltfWriter, RoundTripKeepsNamesOrderColoursGroupsAndPoints)
{
  cwtest::TempDir dir;
  auto model = SmallModel();
  ASSERT_EQ(cw::GetPartName(model, 1), "a_2");
  const std::string path = dir.File("model.glb");
  cw::WriteGlb(model, path);
  auto back = cw::ReadModel(path);
  ASSERT_EQ(cw::GetNumberOfParts(back), 4u);
  for (unsigned int i = 0; i < 4; ++i)
  {
    EXPECT_EQ(cw::GetPartName(back, i), cw::GetPartName(model, i));
    EXPECT_EQ(cw::GetPartGroups(back, i), cw::GetPartGroups(model, i)) << i;
    double c0[3] = { -1, -1, -1 }, c1[3] = { -1, -1, -1 };
    const bool has0 = cw::GetPartColor(model, i, c0);
    EXPECT_EQ(cw::GetPartColor(back, i, c1), has0) << i;
    for (int c = 0; c < 3 && has0; ++c)
      EXPECT_NEAR(c1[c], c0[c], 1e-12);
    vtkPolyData* m0 = cw::GetPartMesh(model, i);
    vtkPolyData* m1 = cw::GetPartMesh(back, i);
    ASSERT_EQ(m1->GetNumberOfPoints(), m0->GetNumberOfPoints());
    ASSERT_EQ(m1->GetNumberOfPolys(), m0->GetNumberOfPolys());
    for (vtkIdType p = 0; p < m0->GetNumberOfPoints(); ++p)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(m1->GetPoint(p)[c], static_cast<float>(m0->GetPoint(p)[c]));
  }
  EXPECT_EQ(cw::GetPartGroups(back, 1), (std::vector<std::string>{ "G1", "G2" }));

  // The file itself: valid header, aligned chunks, min/max, normals on part 1 only.
  const std::string bytes = cwtest::ReadText(path);
  EXPECT_EQ(U32(bytes, 8), bytes.size());
  EXPECT_EQ(U32(bytes, 12) % 4, 0u);
  EXPECT_EQ(bytes.size() % 4, 0u);
  auto [doc, bin] = UnpackGlb(bytes);
  EXPECT_EQ(doc["asset"]["version"], "2.0");
  EXPECT_EQ(doc["asset"]["generator"], "Cutaway");
  EXPECT_EQ(doc["buffers"][0]["byteLength"].get<size_t>(), bin.size());
  for (const auto& view : doc["bufferViews"])
    EXPECT_EQ(view["byteOffset"].get<size_t>() % 4, 0u);
  const json& acc0 =
    doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<size_t>()];
  EXPECT_EQ(acc0["min"], (json{ 0.1f, 0.0, 0.0 }));
  EXPECT_EQ(acc0["max"], (json{ 1.1f, 1.0, 1.0 }));
  EXPECT_FALSE(doc["meshes"][0]["primitives"][0]["attributes"].contains("NORMAL"));
  EXPECT_TRUE(doc["meshes"][1]["primitives"][0]["attributes"].contains("NORMAL"));
  // G1 is opened twice (a, a_2 | b | c) so that depth-first order is part order.
  int g1 = 0;
  for (const auto& n : doc["nodes"])
    g1 += n.value("name", "") == "G1";
  EXPECT_EQ(g1, 2);
}

TEST(GltfWriter, OverwritesAtomicallyAndRejectsBadPaths)
{
  cwtest::TempDir dir;
  EXPECT_THROW(cw::WriteGlb(nullptr, dir.File("x.glb")), cw::WriteError);
  EXPECT_THROW(cw::WriteGlb(SmallModel(), dir.File("no/such/folder/x.glb")), cw::WriteError);
  const std::string path = dir.File("x.glb");
  cwtest::WriteText(path, "old");
  cw::WriteGlb(SmallModel(), path);
  EXPECT_EQ(cw::GetNumberOfParts(cw::ReadModel(path)), 4u);
}
