#include "cwPartInWhole.h"

#include "cwModel.h"
#include "cwModelReader.h"
#include "cwShapeSearchModel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <stdexcept>
#include <thread>

namespace cw
{

namespace
{

// Area-weighted centroid of a surface (the vertex mean when it has no area); false when it
// has no point at all.
bool Centroid(const SurfaceMesh& mesh, std::array<double, 3>& c)
{
  double area = 0.0;
  std::array<double, 3> sum{ { 0, 0, 0 } };
  for (const auto& t : mesh.Triangles)
  {
    const auto& a = mesh.Points[t[0]];
    const auto& b = mesh.Points[t[1]];
    const auto& d = mesh.Points[t[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
    const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2],
                 z = u[0] * v[1] - u[1] * v[0];
    const double s = 0.5 * std::sqrt(x * x + y * y + z * z);
    area += s;
    for (int k = 0; k < 3; ++k)
    {
      sum[k] += s * (a[k] + b[k] + d[k]) / 3.0;
    }
  }
  if (area > 0.0)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] = sum[k] / area;
    }
    return true;
  }
  if (mesh.Points.empty())
  {
    return false;
  }
  c = { { 0, 0, 0 } };
  for (const auto& p : mesh.Points)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] += p[k] / static_cast<double>(mesh.Points.size());
    }
  }
  return true;
}

void Append(const SurfaceMesh& part, SurfaceMesh& out)
{
  const auto base = static_cast<std::uint32_t>(out.Points.size());
  out.Points.insert(out.Points.end(), part.Points.begin(), part.Points.end());
  for (const auto& t : part.Triangles)
  {
    out.Triangles.push_back({ { t[0] + base, t[1] + base, t[2] + base } });
  }
}

std::vector<std::uint32_t> SortedUnion(
  const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b)
{
  std::vector<std::uint32_t> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Runs body(i) for i in [0, count) on threads (round robin); rethrows the first error.
template <typename Body>
void ParallelFor(std::size_t count, int threads, const Body& body)
{
  const int n =
    std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::vector<std::string> errors(static_cast<std::size_t>(n));
  std::vector<std::thread> pool;
  for (int t = 0; t < n; ++t)
  {
    pool.emplace_back(
      [&, t]()
      {
        try
        {
          for (std::size_t i = static_cast<std::size_t>(t); i < count; i += n)
          {
            body(i);
          }
        }
        catch (const std::exception& e)
        {
          errors[static_cast<std::size_t>(t)] = e.what();
        }
      });
  }
  for (auto& th : pool)
  {
    th.join();
  }
  for (const auto& e : errors)
  {
    if (!e.empty())
    {
      throw std::invalid_argument(e);
    }
  }
}

} // namespace

std::vector<PartInWholeModel> ModelWholes(const std::vector<PartInWholeSource>& sources)
{
  std::vector<PartInWholeModel> out;
  for (std::size_t s = 0; s < sources.size(); ++s)
  {
    PartInWholeModel whole;
    whole.Name = sources[s].Name;
    whole.Source = s;
    for (std::size_t p = 0; p < sources[s].Parts.size(); ++p)
    {
      whole.Parts.push_back(p);
    }
    out.push_back(std::move(whole));
  }
  return out;
}

std::vector<SurfaceMesh> ConnectedComponents(const SurfaceMesh& mesh)
{
  // Points of identical coordinates get one id; union-find over ids by triangle.
  std::map<std::array<double, 3>, std::uint32_t> ids;
  std::vector<std::uint32_t> id(mesh.Points.size());
  for (std::size_t i = 0; i < mesh.Points.size(); ++i)
  {
    id[i] = ids.emplace(mesh.Points[i], static_cast<std::uint32_t>(ids.size())).first->second;
  }
  std::vector<std::uint32_t> parent(ids.size());
  for (std::size_t i = 0; i < parent.size(); ++i)
  {
    parent[i] = static_cast<std::uint32_t>(i);
  }
  auto find = [&](std::uint32_t a)
  {
    while (parent[a] != a)
    {
      a = parent[a] = parent[parent[a]];
    }
    return a;
  };
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    for (auto v : mesh.Triangles[t])
    {
      if (v >= mesh.Points.size())
      {
        throw std::invalid_argument("triangle " + std::to_string(t) + " uses point " +
          std::to_string(v) + " of " + std::to_string(mesh.Points.size()));
      }
    }
    const auto a = find(id[mesh.Triangles[t][0]]);
    parent[find(id[mesh.Triangles[t][1]])] = a;
    parent[find(id[mesh.Triangles[t][2]])] = a;
  }
  std::map<std::uint32_t, std::size_t> component; // root -> index, by first triangle
  std::vector<SurfaceMesh> out;
  std::vector<std::map<std::uint32_t, std::uint32_t>> local;
  const bool selected = mesh.Selected.size() == mesh.Triangles.size();
  for (std::size_t t = 0; t < mesh.Triangles.size(); ++t)
  {
    const auto root = find(id[mesh.Triangles[t][0]]);
    const auto it = component.emplace(root, out.size()).first;
    if (it->second == out.size())
    {
      out.emplace_back();
      local.emplace_back();
    }
    SurfaceMesh& c = out[it->second];
    std::array<std::uint32_t, 3> tri{};
    for (int k = 0; k < 3; ++k)
    {
      const auto v = mesh.Triangles[t][static_cast<std::size_t>(k)];
      const auto inserted =
        local[it->second].emplace(v, static_cast<std::uint32_t>(c.Points.size()));
      if (inserted.second)
      {
        c.Points.push_back(mesh.Points[v]);
      }
      tri[static_cast<std::size_t>(k)] = inserted.first->second;
    }
    c.Triangles.push_back(tri);
    if (selected)
    {
      c.Selected.push_back(mesh.Selected[t]);
    }
  }
  return out;
}

std::vector<PartInWholeModel> RegionWholes(
  const PartInWholeSource& source, std::size_t sourceIndex, std::size_t minParts)
{
  std::array<double, 3> lo{ { std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::max() } };
  std::array<double, 3> hi{ { std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest() } };
  std::vector<std::array<double, 3>> centroid(source.Parts.size());
  std::vector<bool> present(source.Parts.size(), false);
  for (std::size_t i = 0; i < source.Parts.size(); ++i)
  {
    present[i] = Centroid(source.Parts[i], centroid[i]);
    for (const auto& p : source.Parts[i].Points)
    {
      for (int k = 0; k < 3; ++k)
      {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
  }
  std::array<double, 3> mid{ { 0, 0, 0 } };
  for (int k = 0; k < 3; ++k)
  {
    mid[k] = 0.5 * (lo[k] + hi[k]);
  }
  // Region codes: per axis 0 = either side, 1 = low, 2 = high; fewest constraints first.
  std::vector<std::array<int, 3>> codes;
  for (int constrained = 0; constrained <= 3; ++constrained)
  {
    for (int code = 0; code < 27; ++code)
    {
      const std::array<int, 3> c{ { code % 3, (code / 3) % 3, code / 9 } };
      if ((c[0] != 0) + (c[1] != 0) + (c[2] != 0) == constrained)
      {
        codes.push_back(c);
      }
    }
  }
  std::vector<PartInWholeModel> out;
  std::set<std::vector<std::size_t>> seen;
  for (const auto& c : codes)
  {
    PartInWholeModel whole;
    whole.Source = sourceIndex;
    whole.Name = source.Name;
    for (int k = 0; k < 3; ++k)
    {
      if (c[k] != 0)
      {
        const std::string& named = source.AxisNames[k][c[k] - 1];
        whole.Name +=
          " " + (named.empty() ? std::string(1, "xyz"[k]) + (c[k] == 1 ? "-" : "+") : named);
      }
    }
    for (std::size_t i = 0; i < source.Parts.size(); ++i)
    {
      if (!present[i])
      {
        continue;
      }
      bool inside = true;
      for (int k = 0; k < 3 && inside; ++k)
      {
        const bool low = centroid[i][k] < mid[k];
        inside = c[k] == 0 || (c[k] == 1) == low;
      }
      if (inside)
      {
        whole.Parts.push_back(i);
      }
    }
    if (whole.Parts.size() >= std::max<std::size_t>(minParts, 1) && seen.insert(whole.Parts).second)
    {
      out.push_back(std::move(whole));
    }
  }
  return out;
}

std::vector<PartInWholeModel> ClassSubsetWholes(const PartInWholeSource& source,
  std::size_t sourceIndex, const std::vector<std::string>& classNames, std::size_t count,
  std::uint64_t seed, std::size_t minParts)
{
  auto mix = [](std::uint64_t x)
  {
    // splitmix64's finalizer: a fixed, well-spread hash.
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  };
  std::set<int> classes;
  for (int c : source.PartClasses)
  {
    if (c >= 0)
    {
      classes.insert(c);
    }
  }
  std::vector<PartInWholeModel> out;
  std::set<std::vector<std::size_t>> seen;
  for (std::size_t k = 0; k < count; ++k)
  {
    std::set<int> dropped;
    for (int c : classes)
    {
      if (mix(mix(mix(seed) ^ k) ^ static_cast<std::uint64_t>(c)) & 1)
      {
        dropped.insert(c);
      }
    }
    if (dropped.empty())
    {
      continue;
    }
    PartInWholeModel whole;
    whole.Source = sourceIndex;
    whole.Name = source.Name + " #" + std::to_string(k);
    for (int c : dropped)
    {
      whole.Name += " -" +
        (static_cast<std::size_t>(c) < classNames.size() ? classNames[static_cast<std::size_t>(c)]
                                                         : std::to_string(c));
    }
    for (std::size_t i = 0; i < source.Parts.size(); ++i)
    {
      if (!dropped.count(source.PartClasses[i]))
      {
        whole.Parts.push_back(i);
      }
    }
    if (whole.Parts.size() >= std::max<std::size_t>(minParts, 1) && seen.insert(whole.Parts).second)
    {
      out.push_back(std::move(whole));
    }
  }
  return out;
}

PartInWholeResult EvaluatePartInWhole(const std::vector<PartInWholeSource>& sources,
  const std::vector<PartInWholeModel>& wholes, const PartInWholeOptions& options)
{
  const std::size_t W = wholes.size();
  for (const auto& w : wholes)
  {
    if (w.Source >= sources.size())
    {
      throw std::invalid_argument("whole '" + w.Name + "' names source " +
        std::to_string(w.Source) + " of " + std::to_string(sources.size()));
    }
    if (w.Parts.empty())
    {
      throw std::invalid_argument("whole '" + w.Name + "' has no part");
    }
    for (auto p : w.Parts)
    {
      if (p >= sources[w.Source].Parts.size())
      {
        throw std::invalid_argument("whole '" + w.Name + "' names part " + std::to_string(p) +
          " of " + std::to_string(sources[w.Source].Parts.size()));
      }
    }
  }
  PartInWholeResult result;
  result.DescriptorSeconds.assign(W, 0.0);
  result.BoundaryVoxels.assign(W, 0);
  std::vector<SsdGrid> grids(W);
  std::vector<std::vector<std::vector<std::uint32_t>>> partVoxels(W);
  ParallelFor(W, options.Threads,
    [&](std::size_t w)
    {
      const auto start = std::chrono::steady_clock::now();
      const PartInWholeModel& whole = wholes[w];
      const PartInWholeSource& source = sources[whole.Source];
      SurfaceMesh mesh;
      for (auto p : whole.Parts)
      {
        Append(source.Parts[p], mesh);
      }
      SsdNormalization normalization;
      try
      {
        normalization = ComputeSsdNormalization(mesh, options.Ssd);
      }
      catch (const std::invalid_argument& e)
      {
        throw std::invalid_argument("whole '" + whole.Name + "': " + e.what());
      }
      mesh = SurfaceMesh();
      // Each part rasterized on its own in the whole's frame: the whole's boundary is their
      // union (triangles are sampled one by one), and a query's selection is one of them.
      SsdRasterization raster;
      raster.GridSize = normalization.GridSize;
      for (auto p : whole.Parts)
      {
        // (A part's own Selected flags, if any, only fill the unused Selected list.)
        auto voxels = RasterizeSurface(source.Parts[p], normalization, options.Ssd).Boundary;
        raster.Boundary = SortedUnion(raster.Boundary, voxels);
        partVoxels[w].push_back(std::move(voxels));
      }
      if (raster.Boundary.empty())
      {
        throw std::invalid_argument("whole '" + whole.Name + "' covers no voxel of the grid");
      }
      grids[w] = ComputeSsdGrid(raster, 1.0);
      result.BoundaryVoxels[w] = raster.Boundary.size();
      result.DescriptorSeconds[w] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });

  // Which classes each whole holds.
  std::vector<std::set<int>> holds(W);
  for (std::size_t w = 0; w < W; ++w)
  {
    for (auto p : wholes[w].Parts)
    {
      const int c = sources[wholes[w].Source].PartClasses[p];
      if (c >= 0)
      {
        holds[w].insert(c);
      }
    }
  }
  std::vector<std::size_t> queryPartSlot;
  for (std::size_t w = 0; w < W; ++w)
  {
    const auto& whole = wholes[w];
    for (std::size_t k = 0; k < whole.Parts.size(); ++k)
    {
      const int c = sources[whole.Source].PartClasses[whole.Parts[k]];
      if (c < 0)
      {
        continue;
      }
      PartInWholeQuery q;
      q.Whole = w;
      q.Part = whole.Parts[k];
      q.Class = c;
      for (std::size_t b = 0; b < W; ++b)
      {
        q.Relevant += b != w && holds[b].count(c) ? 1 : 0;
      }
      result.Queries.push_back(q);
      queryPartSlot.push_back(k);
      result.SelectedVoxels.push_back(partVoxels[w][k].size());
    }
  }
  const std::size_t Q = result.Queries.size();

  std::vector<double> wholeDistances(W * W, 0.0);
  ParallelFor(W, options.Threads,
    [&](std::size_t a)
    {
      for (std::size_t b = 0; b < W; ++b)
      {
        wholeDistances[a * W + b] = a == b ? 0.0 : SsdDistance(grids[a], grids[b]).Distance;
      }
    });
  result.Weighted.assign(Q * W, 0.0);
  result.Unweighted.assign(Q * W, 0.0);
  std::vector<signed char> relevance(Q * W, 0);
  ParallelFor(Q, options.Threads,
    [&](std::size_t i)
    {
      const PartInWholeQuery& q = result.Queries[i];
      SsdGrid query = grids[q.Whole];
      WeightSsdGrid(query, partVoxels[q.Whole][queryPartSlot[i]], options.Ssd.Weight);
      for (std::size_t b = 0; b < W; ++b)
      {
        result.Unweighted[i * W + b] = wholeDistances[q.Whole * W + b];
        result.Weighted[i * W + b] = b == q.Whole ? 0.0 : SsdDistance(query, grids[b]).Distance;
        relevance[i * W + b] =
          b == q.Whole ? static_cast<signed char>(-1) : (holds[b].count(q.Class) ? 1 : 0);
      }
    });
  result.WeightedCurve = EvaluateRankings(result.Weighted, relevance, W);
  result.UnweightedCurve = EvaluateRankings(result.Unweighted, relevance, W);
  return result;
}

namespace
{

[[noreturn]] void Fail(const std::string& path, const std::string& problem)
{
  throw std::runtime_error(path + ": " + problem);
}

// One entry of "components": an index or an inclusive range "A-B" (A <= B).
std::vector<std::size_t> ComponentIndices(
  const std::string& path, const std::string& source, const nlohmann::json& item, std::size_t count)
{
  std::size_t first = 0, last = 0;
  if (item.is_number_unsigned())
  {
    first = last = item.get<std::size_t>();
  }
  else if (item.is_string())
  {
    const std::string text = item.get<std::string>();
    std::smatch m;
    if (!std::regex_match(text, m, std::regex("^([0-9]{1,9})-([0-9]{1,9})$")))
    {
      Fail(
        path, "source '" + source + "': component '" + text + "' is not an index or a range A-B");
    }
    first = std::stoul(m[1].str());
    last = std::stoul(m[2].str());
    if (first > last)
    {
      Fail(path, "source '" + source + "': component range '" + text + "' runs backwards");
    }
  }
  else
  {
    Fail(path,
      "source '" + source + "': component " + item.dump() +
        " is not an index (>= 0) or a range \"A-B\"");
  }
  if (last >= count)
  {
    Fail(path,
      "source '" + source + "': component " + std::to_string(last) +
        " does not exist (the model has " + std::to_string(count) + " connected components, 0-" +
        std::to_string(count - 1) + ")");
  }
  std::vector<std::size_t> out;
  for (std::size_t i = first; i <= last; ++i)
  {
    out.push_back(i);
  }
  return out;
}

// A source cut into connected components (the model's meshes appended in order), its entries
// naming components by index; unnamed components stay unlabelled ("component N").
void ReadComponentSource(const std::string& path, const nlohmann::json& s,
  vtkPartitionedDataSetCollection* collection, const std::string& model,
  const std::map<std::string, int>& classId, PartInWholeSource& source, PartInWholeSpec& spec)
{
  SurfaceMesh all;
  for (unsigned int i = 0; i < GetNumberOfParts(collection); ++i)
  {
    Append(SurfaceFromPolyData(GetPartMesh(collection, i)), all);
  }
  const auto components = ConnectedComponents(all);
  if (components.empty())
  {
    Fail(path, "source '" + source.Name + "': model " + model + " has no triangle");
  }
  std::vector<int> owner(components.size(), -1);
  int entryIndex = 0;
  for (const auto& entry : s.at("parts"))
  {
    if (entry.contains("meshes"))
    {
      Fail(path,
        "source '" + source.Name +
          "' is split into components: its entries name \"components\", not \"meshes\"");
    }
    const std::string cls = entry.at("class").get<std::string>();
    const auto it = classId.find(cls);
    if (it == classId.end())
    {
      Fail(path, "source '" + source.Name + "': unknown class '" + cls + "'");
    }
    std::vector<std::size_t> matched;
    for (const auto& item : entry.at("components"))
    {
      for (auto i : ComponentIndices(path, source.Name, item, components.size()))
      {
        if (owner[i] >= 0)
        {
          Fail(path,
            "source '" + source.Name + "': component " + std::to_string(i) + " is labelled twice");
        }
        owner[i] = entryIndex;
        matched.push_back(i);
      }
    }
    if (matched.empty())
    {
      Fail(
        path, "source '" + source.Name + "': an entry of class '" + cls + "' names no component");
    }
    if (entry.contains("part"))
    {
      SurfaceMesh part;
      for (auto i : matched)
      {
        Append(components[i], part);
      }
      source.PartNames.push_back(entry["part"].get<std::string>());
      source.Parts.push_back(std::move(part));
      source.PartClasses.push_back(it->second);
    }
    else
    {
      for (auto i : matched)
      {
        source.PartNames.push_back("component " + std::to_string(i));
        source.Parts.push_back(components[i]);
        source.PartClasses.push_back(it->second);
      }
    }
    ++entryIndex;
  }
  std::vector<std::string> unlabelled;
  for (std::size_t i = 0; i < components.size(); ++i)
  {
    if (owner[i] < 0)
    {
      unlabelled.push_back("component " + std::to_string(i));
      source.PartNames.push_back(unlabelled.back());
      source.Parts.push_back(components[i]);
      source.PartClasses.push_back(-1);
    }
  }
  for (auto& p : source.Parts)
  {
    p.Selected.clear();
  }
  spec.Sources.push_back(std::move(source));
  spec.Unlabelled.push_back(std::move(unlabelled));
}

} // namespace

PartInWholeSpec ReadPartInWholeSpec(const std::string& path)
{
  nlohmann::json doc;
  {
    std::ifstream in(path);
    if (!in)
    {
      Fail(path, "cannot be opened");
    }
    try
    {
      in >> doc;
    }
    catch (const nlohmann::json::exception& e)
    {
      Fail(path, std::string("is not valid JSON: ") + e.what());
    }
  }
  PartInWholeSpec spec;
  std::map<std::string, int> classId;
  try
  {
    if (doc.value("format", "") != "cutaway-part-in-whole")
    {
      Fail(path, "is not a part-in-whole data file (\"format\": \"cutaway-part-in-whole\")");
    }
    for (const auto& c : doc.at("classes"))
    {
      const std::string name = c.at("name").get<std::string>();
      if (!classId.emplace(name, static_cast<int>(spec.Classes.size())).second)
      {
        Fail(path, "class '" + name + "' is listed twice");
      }
      spec.Classes.push_back(name);
      spec.Justifications.push_back(c.value("why", ""));
    }
    const std::filesystem::path folder = std::filesystem::path(path).parent_path();
    for (const auto& s : doc.at("sources"))
    {
      PartInWholeSource source;
      source.Name = s.at("name").get<std::string>();
      for (const auto& earlier : spec.Sources)
      {
        if (earlier.Name == source.Name)
        {
          Fail(path, "source '" + source.Name + "' is listed twice");
        }
      }
      std::filesystem::path model = s.at("model").get<std::string>();
      if (model.is_relative())
      {
        model = folder / model;
      }
      if (!std::filesystem::exists(model))
      {
        Fail(path, "source '" + source.Name + "': model " + model.string() + " does not exist");
      }
      if (s.contains("axes"))
      {
        for (std::size_t k = 0; k < 3 && k < s["axes"].size(); ++k)
        {
          source.AxisNames[k] = { { s["axes"][k].at(0).get<std::string>(),
            s["axes"][k].at(1).get<std::string>() } };
        }
      }
      Diagnostics diag;
      auto collection = ReadModel(model.string(), &diag);
      const std::string split = s.value("split", "meshes");
      if (split == "components")
      {
        ReadComponentSource(path, s, collection, model.string(), classId, source, spec);
        continue;
      }
      if (split != "meshes")
      {
        Fail(path,
          "source '" + source.Name + "': \"split\" is '" + split +
            "'; it is \"meshes\" (the default) or \"components\"");
      }
      const unsigned int meshes = GetNumberOfParts(collection);
      std::vector<std::string> meshNames(meshes);
      for (unsigned int i = 0; i < meshes; ++i)
      {
        meshNames[i] = GetPartName(collection, i);
      }
      std::vector<int> owner(meshes, -1); // entry index that labelled the mesh
      int entryIndex = 0;
      for (const auto& entry : s.at("parts"))
      {
        if (entry.contains("components"))
        {
          Fail(path,
            "source '" + source.Name +
              "': \"components\" needs the source's \"split\": \"components\"");
        }
        const std::string cls = entry.at("class").get<std::string>();
        const auto it = classId.find(cls);
        if (it == classId.end())
        {
          Fail(path, "source '" + source.Name + "': unknown class '" + cls + "'");
        }
        std::vector<unsigned int> matched;
        for (const auto& m : entry.at("meshes"))
        {
          const std::string key = m.get<std::string>();
          std::size_t before = matched.size();
          if (key.rfind("re:", 0) == 0)
          {
            const std::regex re(key.substr(3));
            for (unsigned int i = 0; i < meshes; ++i)
            {
              if (std::regex_search(meshNames[i], re))
              {
                matched.push_back(i);
              }
            }
          }
          else
          {
            for (unsigned int i = 0; i < meshes; ++i)
            {
              if (meshNames[i] == key)
              {
                matched.push_back(i);
              }
            }
          }
          if (matched.size() == before)
          {
            Fail(path,
              "source '" + source.Name + "': '" + key + "' matches no part of " + model.string());
          }
        }
        for (auto i : matched)
        {
          if (owner[i] >= 0)
          {
            Fail(
              path, "source '" + source.Name + "': part '" + meshNames[i] + "' is labelled twice");
          }
          owner[i] = entryIndex;
        }
        if (entry.contains("part"))
        {
          // The meshes together are one part (a spring made of its coils).
          SurfaceMesh part;
          for (auto i : matched)
          {
            Append(SurfaceFromPolyData(GetPartMesh(collection, i)), part);
          }
          source.PartNames.push_back(entry["part"].get<std::string>());
          source.Parts.push_back(std::move(part));
          source.PartClasses.push_back(it->second);
        }
        else
        {
          for (auto i : matched)
          {
            source.PartNames.push_back(meshNames[i]);
            source.Parts.push_back(SurfaceFromPolyData(GetPartMesh(collection, i)));
            source.PartClasses.push_back(it->second);
          }
        }
        ++entryIndex;
      }
      std::vector<std::string> unlabelled;
      for (unsigned int i = 0; i < meshes; ++i)
      {
        if (owner[i] < 0)
        {
          unlabelled.push_back(meshNames[i]);
          source.PartNames.push_back(meshNames[i]);
          source.Parts.push_back(SurfaceFromPolyData(GetPartMesh(collection, i)));
          source.PartClasses.push_back(-1);
        }
      }
      for (auto& p : source.Parts)
      {
        p.Selected.clear();
      }
      spec.Sources.push_back(std::move(source));
      spec.Unlabelled.push_back(std::move(unlabelled));
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    Fail(path, std::string("bad field: ") + e.what());
  }
  catch (const std::regex_error& e)
  {
    Fail(path, std::string("bad pattern: ") + e.what());
  }
  if (spec.Sources.empty())
  {
    Fail(path, "lists no source");
  }
  return spec;
}

} // namespace cw
