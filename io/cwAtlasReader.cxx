// Open Anatomy atlases (issue 21): atlasStructure.json, the JSON-LD list of an atlas's
// structures (name, colour, data source) and the groups that hold them, as Open Anatomy's
// atlas browser and 3D Slicer's Open Anatomy export write it; and 3D Slicer colour tables
// (.ctbl: "label name r g b a" per line) for folders of Model_<label>_<name> files.
//
// Atlases in the wild spell the JSON more than one way; every spelling met is read:
//  - "@type": "structure" / "Structure", "group" / "Group", "datasource" / "DataSource",
//    "header" (any case);
//  - a group's "member" or "members": ids, or objects with an "@id";
//  - "renderOption" or "renderOptions" with "color": "rgb(r,g,b)", "rgba(r,g,b,a)",
//    "#rrggbb", "#rrggbbaa" or "#rgb";
//  - ids with or without a leading '#' (JSON-LD fragment references);
//  - groups marked "root": true or not: the outermost groups are those no group holds;
//  - "sourceSelector" one object or a list (a label-map selector beside the geometry one):
//    the first whose data source is a mesh file is the structure's surface;
//  - the document a list, or an object with the list under "@graph".
// A source path that does not resolve beside the JSON (the knee atlas's "../../Data/..." was
// written relative to where the file once lay) is looked up by its file name in the JSON's
// folder and below, with one note. A structure whose file is missing is a warning naming it
// and the rest opens; a member or data source that does not exist, a cycle in the groups,
// a duplicate id or a malformed colour is an InputError naming the file and the entry.
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwParallelJobs.h"
#include "cwPartNames.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace cw
{
namespace
{

std::string Trim(const std::string& s)
{
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
  {
    ++b;
  }
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
  {
    --e;
  }
  return s.substr(b, e - b);
}

/// "#abc" and "abc" are the same id.
std::string NormalId(const std::string& id)
{
  return !id.empty() && id[0] == '#' ? id.substr(1) : id;
}

enum class Kind
{
  Other,
  Header,
  Structure,
  Group,
  DataSource
};

struct Entry
{
  Kind Type = Kind::Other;
  std::string Id;   // normalised
  std::string Name; // annotation.name
  const json* Json = nullptr;
  size_t Index = 0; // position in the document
};

/// "structure 'femur' (@id 6dad...)": how messages name an entry.
std::string Describe(const Entry& e)
{
  const char* what = e.Type == Kind::Structure ? "structure"
    : e.Type == Kind::Group                    ? "group"
    : e.Type == Kind::DataSource               ? "data source"
                                               : "entry";
  std::string s = what;
  if (!e.Name.empty())
  {
    s += " '" + e.Name + "'";
  }
  if (!e.Id.empty())
  {
    s += " (@id " + e.Id + ")";
  }
  else
  {
    s += " (entry " + std::to_string(e.Index + 1) + ")";
  }
  return s;
}

const json* Member(const json& obj, std::initializer_list<const char*> keys)
{
  for (const char* k : keys)
  {
    auto it = obj.find(k);
    if (it != obj.end())
    {
      return &*it;
    }
  }
  return nullptr;
}

/// A reference: "id", "#id" or {"@id": "id"}; "" when it is neither.
std::string Reference(const json& v)
{
  if (v.is_string())
  {
    return NormalId(v.get<std::string>());
  }
  if (v.is_object())
  {
    const json* id = Member(v, { "@id", "id" });
    if (id && id->is_string())
    {
      return NormalId(id->get<std::string>());
    }
  }
  return std::string();
}

} // namespace

bool ParseAtlasColor(const std::string& textIn, std::array<double, 3>& rgb)
{
  const std::string text = LowerCase(Trim(textIn));
  if (!text.empty() && text[0] == '#')
  {
    std::string hex = text.substr(1);
    if (hex.size() == 3)
    {
      hex = { hex[0], hex[0], hex[1], hex[1], hex[2], hex[2] };
    }
    if ((hex.size() != 6 && hex.size() != 8) ||
      !std::all_of(hex.begin(), hex.end(), [](unsigned char c) { return std::isxdigit(c); }))
    {
      return false;
    }
    for (int k = 0; k < 3; ++k)
    {
      rgb[k] = std::stoi(hex.substr(2 * k, 2), nullptr, 16) / 255.0;
    }
    return true;
  }
  const bool rgba = text.compare(0, 5, "rgba(") == 0;
  if (!rgba && text.compare(0, 4, "rgb(") != 0)
  {
    return false;
  }
  if (text.back() != ')')
  {
    return false;
  }
  const size_t open = text.find('(');
  std::string inner = text.substr(open + 1, text.size() - open - 2);
  std::vector<double> values;
  std::stringstream in(inner);
  std::string item;
  while (std::getline(in, item, ','))
  {
    item = Trim(item);
    if (item.empty())
    {
      return false;
    }
    size_t used = 0;
    double v = 0;
    try
    {
      v = std::stod(item, &used);
    }
    catch (const std::exception&)
    {
      return false;
    }
    if (used != item.size() || !std::isfinite(v))
    {
      return false;
    }
    values.push_back(v);
  }
  if (values.size() != (rgba ? 4u : 3u))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    if (values[k] < 0 || values[k] > 255)
    {
      return false;
    }
    rgb[k] = values[k] / 255.0;
  }
  return !rgba || (values[3] >= 0 && values[3] <= 1);
}

bool IsAtlasStructureFile(const std::string& path)
{
  return LowerCase(fs::path(path).filename().string()) == "atlasstructure.json";
}

std::string FindAtlasStructure(const std::string& folder)
{
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
  {
    if (entry.is_regular_file(ec) && IsAtlasStructureFile(entry.path().string()))
    {
      return entry.path().string();
    }
  }
  return std::string();
}

std::map<int, ColorTableEntry> ReadColorTable(const std::string& path)
{
  const std::string bytes = ReadFileBytes(path, size_t(64) << 20);
  std::map<int, ColorTableEntry> table;
  std::istringstream in(bytes);
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo)
  {
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#')
    {
      continue;
    }
    std::istringstream fields(t);
    long label = 0;
    std::string name;
    long c[4] = { 0, 0, 0, 255 };
    std::string rest;
    if (!(fields >> label >> name >> c[0] >> c[1] >> c[2]) || !(fields >> c[3] || fields.eof()) ||
      (fields.clear(), fields >> rest))
    {
      throw InputError(path, "",
        "line " + std::to_string(lineNo) + ": '" + t.substr(0, 80) +
          "' is not a colour table entry (expected: label name r g b a, 0-255)");
    }
    for (long v : c)
    {
      if (v < 0 || v > 255)
      {
        throw InputError(path, "",
          "line " + std::to_string(lineNo) + ": colour component " + std::to_string(v) + " of '" +
            name + "' is out of 0-255");
      }
    }
    if (label < 0 || label > 1000000)
    {
      throw InputError(path, "",
        "line " + std::to_string(lineNo) + ": label " + std::to_string(label) +
          " is out of 0-1000000");
    }
    ColorTableEntry& e = table[static_cast<int>(label)];
    e.Name = name;
    e.Color = { { c[0] / 255.0, c[1] / 255.0, c[2] / 255.0 } };
  }
  return table;
}

int SlicerModelLabel(const std::string& stem)
{
  if (stem.compare(0, 6, "Model_") != 0)
  {
    return -1;
  }
  size_t i = 6;
  while (i < stem.size() && std::isdigit(static_cast<unsigned char>(stem[i])))
  {
    ++i;
  }
  if (i == 6 || i - 6 > 7 || i >= stem.size() || stem[i] != '_')
  {
    return -1;
  }
  return std::stoi(stem.substr(6, i - 6));
}

std::vector<RawPart> ReadAtlasParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options)
{
  const std::string bytes = ReadFileBytes(path, size_t(256) << 20);
  json doc;
  try
  {
    doc = json::parse(bytes);
  }
  catch (const json::exception& e)
  {
    throw InputError(path, "", std::string("not valid JSON: ") + e.what());
  }
  if (doc.is_object() && doc.contains("@graph"))
  {
    doc = json(doc["@graph"]);
  }
  if (!doc.is_array())
  {
    throw InputError(path, "",
      "not an Open Anatomy atlas structure (expected a JSON list of entries with \"@type\")");
  }

  // The entries, by id.
  std::vector<Entry> entries;
  std::map<std::string, size_t> byId;
  for (size_t k = 0; k < doc.size(); ++k)
  {
    const json& j = doc[k];
    Entry e;
    e.Index = k;
    e.Json = &j;
    if (!j.is_object())
    {
      throw InputError(path, "", "entry " + std::to_string(k + 1) + " is not a JSON object");
    }
    const json* type = Member(j, { "@type", "type" });
    std::string typeName;
    if (type && type->is_array() && !type->empty() && (*type)[0].is_string())
    {
      typeName = (*type)[0].get<std::string>();
    }
    else if (type && type->is_string())
    {
      typeName = type->get<std::string>();
    }
    typeName = LowerCase(typeName);
    e.Type = typeName == "structure" ? Kind::Structure
      : typeName == "group"          ? Kind::Group
      : (typeName == "datasource" || typeName == "data source" || typeName == "data_source")
      ? Kind::DataSource
      : typeName == "header" ? Kind::Header
                             : Kind::Other;
    if (const json* annotation = Member(j, { "annotation" }))
    {
      const json* name = annotation->is_object() ? Member(*annotation, { "name" }) : nullptr;
      if (name && name->is_string())
      {
        e.Name = name->get<std::string>();
      }
    }
    if (const json* id = Member(j, { "@id" }))
    {
      if (!id->is_string())
      {
        throw InputError(path, "", Describe(e) + ": \"@id\" is not a string");
      }
      e.Id = NormalId(id->get<std::string>());
    }
    if (e.Type == Kind::Structure || e.Type == Kind::Group || e.Type == Kind::DataSource)
    {
      if (e.Id.empty())
      {
        throw InputError(path, "", Describe(e) + " has no \"@id\"");
      }
      if (!byId.emplace(e.Id, entries.size()).second)
      {
        throw InputError(
          path, "", Describe(e) + ": the id is also used by " + Describe(entries[byId[e.Id]]));
      }
    }
    entries.push_back(e);
  }
  auto lookup = [&](const std::string& id) -> const Entry*
  {
    auto it = byId.find(id);
    return it == byId.end() ? nullptr : &entries[it->second];
  };

  // Groups: members checked, outermost groups found, cycles refused.
  std::map<std::string, std::vector<std::string>> children; // group id -> member ids
  std::set<std::string> held;                               // ids some group holds
  for (const Entry& e : entries)
  {
    if (e.Type != Kind::Group)
    {
      continue;
    }
    std::vector<std::string>& list = children[e.Id];
    const json* members = Member(*e.Json, { "member", "members" });
    if (!members)
    {
      continue;
    }
    if (!members->is_array())
    {
      throw InputError(path, "", Describe(e) + ": \"members\" is not a list");
    }
    for (const json& m : *members)
    {
      const std::string ref = Reference(m);
      if (ref.empty())
      {
        throw InputError(path, "", Describe(e) + ": a member is not an id: " + m.dump());
      }
      const Entry* target = lookup(ref);
      if (!target)
      {
        throw InputError(path, "", Describe(e) + ": member '" + ref + "' does not exist");
      }
      if (target->Type != Kind::Structure && target->Type != Kind::Group)
      {
        throw InputError(path, "",
          Describe(e) + ": member '" + ref + "' is " + Describe(*target) +
            ", not a structure or group");
      }
      list.push_back(ref);
      held.insert(ref);
    }
  }
  // Depth first from every group, so a cycle no outermost group reaches is found too.
  {
    std::map<std::string, int> state; // 0 new, 1 on the path, 2 done
    std::vector<std::string> stack;
    std::function<void(const std::string&)> visit = [&](const std::string& id)
    {
      state[id] = 1;
      stack.push_back(id);
      if (stack.size() > 256)
      {
        // Real atlases nest a few levels; a hostile chain would overflow the stack.
        throw InputError(path, "", Describe(*lookup(id)) + ": groups nested more than 256 deep");
      }
      for (const std::string& c : children[id])
      {
        if (lookup(c)->Type != Kind::Group)
        {
          continue;
        }
        if (state[c] == 1)
        {
          std::string loop;
          auto from = std::find(stack.begin(), stack.end(), c);
          for (auto it = from; it != stack.end(); ++it)
          {
            const Entry* g = lookup(*it);
            loop += (g->Name.empty() ? g->Id : g->Name) + " > ";
          }
          loop += lookup(c)->Name.empty() ? c : lookup(c)->Name;
          throw InputError(
            path, "", Describe(*lookup(c)) + ": the groups form a cycle (" + loop + ")");
        }
        if (state[c] == 0)
        {
          visit(c);
        }
      }
      stack.pop_back();
      state[id] = 2;
    };
    for (const Entry& e : entries)
    {
      if (e.Type == Kind::Group && state[e.Id] == 0)
      {
        visit(e.Id);
      }
    }
  }
  // Each structure's group path: the first met walking the outermost groups in file order.
  std::map<std::string, std::vector<std::string>> pathOf;
  {
    std::vector<std::string> groupPath;
    std::map<std::string, std::vector<std::string>> walked; // group id -> the path it is under
    auto joined = [](const std::vector<std::string>& p)
    {
      std::string s;
      for (const auto& x : p)
      {
        s += (s.empty() ? "" : "/") + x;
      }
      return s;
    };
    std::function<void(const Entry&)> walk = [&](const Entry& g)
    {
      // A group held by several groups is walked once, under the first (a diamond of groups
      // would otherwise be walked once per path, exponentially many).
      auto seen = walked.find(g.Id);
      if (seen != walked.end())
      {
        diag.Warn(path, "",
          Describe(g) + " is also in group '" + joined(groupPath) +
            "'; the model keeps it under '" + joined(seen->second) + "' only");
        return;
      }
      walked.emplace(g.Id, groupPath);
      groupPath.push_back(g.Name.empty() ? g.Id : g.Name);
      for (const std::string& c : children[g.Id])
      {
        const Entry* m = lookup(c);
        if (m->Type == Kind::Group)
        {
          walk(*m);
          continue;
        }
        auto it = pathOf.find(c);
        if (it == pathOf.end())
        {
          pathOf.emplace(c, groupPath);
        }
        else if (it->second != groupPath)
        {
          diag.Warn(path, "",
            Describe(*m) + " is also in group '" + joined(groupPath) +
              "'; the model keeps it under '" + joined(it->second) + "' only");
        }
      }
      groupPath.pop_back();
    };
    for (const Entry& e : entries)
    {
      if (e.Type == Kind::Group && !held.count(e.Id))
      {
        walk(e);
      }
    }
  }

  // Structures: surface source, colour; sources resolved beside the JSON or by file name.
  const fs::path folder =
    fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::map<std::string, std::vector<std::string>> byFileName; // built when first needed
  bool indexed = false;
  auto findByName = [&](const std::string& fileName) -> std::string
  {
    if (!indexed)
    {
      indexed = true;
      std::error_code ec;
      auto it =
        fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, ec);
      for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
      {
        if (it.depth() > 8)
        {
          it.disable_recursion_pending();
        }
        std::error_code fec;
        if (it->is_regular_file(fec))
        {
          byFileName[it->path().filename().string()].push_back(it->path().string());
        }
      }
      for (auto& kv : byFileName)
      {
        // Shallowest first, then by path: the same choice on every machine.
        std::sort(kv.second.begin(), kv.second.end(),
          [](const std::string& a, const std::string& b)
          {
            const auto da = std::count(a.begin(), a.end(), '/');
            const auto db = std::count(b.begin(), b.end(), '/');
            return da != db ? da < db : a < b;
          });
      }
    }
    auto it = byFileName.find(fileName);
    return it == byFileName.end() ? std::string() : it->second.front();
  };

  struct Wanted
  {
    const Entry* Structure = nullptr;
    std::string File;
    bool HasColor = false;
    std::array<double, 3> Color{ { 0.8, 0.8, 0.8 } };
  };
  std::vector<Wanted> wanted;
  size_t foundByName = 0;
  std::string firstMoved, firstMovedTo;
  for (const Entry& e : entries)
  {
    if (e.Type != Kind::Structure)
    {
      continue;
    }
    Wanted w;
    w.Structure = &e;
    const json* render = Member(*e.Json, { "renderOption", "renderOptions" });
    if (render && render->is_object())
    {
      if (const json* color = Member(*render, { "color", "colour" }))
      {
        if (!color->is_string() || !ParseAtlasColor(color->get<std::string>(), w.Color))
        {
          throw InputError(path, "",
            Describe(e) + ": malformed colour " + color->dump() +
              " (expected \"rgb(r,g,b)\" with 0-255, or \"#rrggbb\")");
        }
        w.HasColor = true;
      }
    }
    const json* selector = Member(*e.Json, { "sourceSelector", "sourceSelectors" });
    std::vector<const json*> selectors;
    if (selector && selector->is_array())
    {
      for (const json& s : *selector)
      {
        selectors.push_back(&s);
      }
    }
    else if (selector)
    {
      selectors.push_back(selector);
    }
    std::string source, others;
    for (const json* s : selectors)
    {
      const json* ds =
        s->is_object() ? Member(*s, { "dataSource", "datasource", "source" }) : nullptr;
      const std::string ref = ds ? Reference(*ds) : std::string();
      if (ref.empty())
      {
        throw InputError(
          path, "", Describe(e) + ": a source selector names no data source: " + s->dump());
      }
      const Entry* d = lookup(ref);
      if (!d || d->Type != Kind::DataSource)
      {
        throw InputError(path, "",
          Describe(e) + ": data source '" + ref + "' " +
            (d ? "is " + Describe(*d) + ", not a data source" : std::string("does not exist")));
      }
      const json* src = Member(*d->Json, { "source", "url" });
      if (!src || !src->is_string() || src->get<std::string>().empty())
      {
        throw InputError(path, "", Describe(*d) + " has no \"source\"");
      }
      const std::string file = src->get<std::string>();
      const std::string ext = LowerExtension(file);
      if (source.empty() && IsMeshExtension(ext) && ext != ".mrml")
      {
        source = file;
      }
      else
      {
        others += (others.empty() ? "" : ", ") + file;
      }
    }
    const std::string label = e.Name.empty() ? e.Id : e.Name;
    if (source.empty())
    {
      diag.Warn(path, label,
        "structure has no surface source" + (others.empty() ? "" : " (only " + others + ")") +
          ", skipped");
      continue;
    }
    std::error_code ec;
    fs::path beside =
      source.find("://") == std::string::npos ? (folder / source).lexically_normal() : fs::path();
    if (!beside.empty() && fs::is_regular_file(beside, ec))
    {
      w.File = beside.string();
    }
    else
    {
      const std::string fileName = fs::path(source).filename().string();
      w.File = fileName.empty() ? std::string() : findByName(fileName);
      if (w.File.empty())
      {
        diag.Warn(path, label,
          "source file '" + source + "' is not there (nor any " + fileName + " in " +
            folder.string() + " or below), skipped");
        continue;
      }
      if (foundByName++ == 0)
      {
        firstMoved = source;
        firstMovedTo = w.File;
      }
    }
    wanted.push_back(w);
  }
  if (foundByName > 0)
  {
    diag.Warn(path, "",
      "note: " + std::to_string(foundByName) + " source" + (foundByName > 1 ? "s are" : " is") +
        " not where the atlas says; found by file name in " + folder.string() +
        " or below (first: '" + firstMoved + "' as " + firstMovedTo + ")");
  }

  // The files on the pool, results and warnings in structure order.
  std::vector<std::vector<RawPart>> read(wanted.size());
  std::vector<Diagnostics> warnings(wanted.size());
  ReadOptions inner = options;
  inner.Threads = 1;
  inner.Progress = nullptr; // the atlas's files are the steps
  ReadProgressCounter progress(options, wanted.size(), 0.0, ReadFilesShare);
  RunJobs(wanted.size(), options.Threads, options.Cancel, "reading",
    [&](std::size_t i)
    {
      read[i] = ReadRawParts(wanted[i].File, warnings[i], inner);
      progress.Done(wanted[i].File);
    });
  std::vector<RawPart> parts;
  for (size_t k = 0; k < wanted.size(); ++k)
  {
    diag.Warnings.insert(
      diag.Warnings.end(), warnings[k].Warnings.begin(), warnings[k].Warnings.end());
    const Wanted& w = wanted[k];
    const Entry& s = *w.Structure;
    auto groups = pathOf.find(s.Id);
    const std::vector<std::string> path0 =
      groups == pathOf.end() ? std::vector<std::string>() : groups->second;
    std::vector<RawPart>& fileParts = read[k];
    for (RawPart& p : fileParts)
    {
      if (fileParts.size() == 1)
      {
        // The stable identifier stays the file's name, as when the folder is read without
        // the atlas: rigs and targets made either way keep working.
        p.Name = PartNameFromPath(w.File);
        p.Groups = path0;
        p.DisplayName = s.Name;
      }
      else
      {
        std::vector<std::string> g = path0;
        g.push_back(s.Name.empty() ? PartNameFromPath(w.File) : s.Name);
        g.insert(g.end(), p.Groups.begin(), p.Groups.end());
        p.Groups = g;
      }
      if (w.HasColor)
      {
        p.HasColor = true;
        p.Color = w.Color;
      }
      parts.push_back(std::move(p));
    }
  }
  return parts;
}

} // namespace cw
