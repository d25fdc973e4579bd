// 3D Slicer scenes (.mrml): the model nodes of the scene, with their names, display colours
// and the model hierarchy (Slicer 4.x ModelHierarchy nodes) as groups. This is how the SPL
// anatomy atlases ship. Files the scene references that are not there (Slicer bundles often
// point at volumes or scene-view snapshots that were not shipped) are reported and skipped,
// as Slicer itself does; non-model data (volumes, colour tables, snapshots) is skipped.
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwParallelJobs.h"

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace cw
{
namespace
{

struct Node
{
  std::string Tag;
  std::map<std::string, std::string> Attributes;
  std::string Get(const std::string& key) const
  {
    auto it = this->Attributes.find(key);
    return it == this->Attributes.end() ? std::string() : it->second;
  }
};

class ParserErrors : public vtkCommand
{
public:
  static ParserErrors* New() { return new ParserErrors; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if (this->First.empty() && data)
    {
      this->First = static_cast<const char*>(data);
      auto pos = this->First.find("): ");
      if (pos != std::string::npos)
      {
        this->First = this->First.substr(pos + 3);
      }
      while (!this->First.empty() && this->First.back() == '\n')
      {
        this->First.pop_back();
      }
    }
  }
  std::string First;
};

std::string PercentDecode(const std::string& s)
{
  std::string out;
  for (size_t i = 0; i < s.size(); ++i)
  {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
      std::isxdigit(static_cast<unsigned char>(s[i + 2])))
    {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    }
    else
    {
      out += s[i];
    }
  }
  return out;
}

/// The first id of a reference attribute (Slicer allows a space-separated list).
std::string FirstRef(const std::string& refs)
{
  std::istringstream in(refs);
  std::string first;
  in >> first;
  return first;
}

/// A referenced file, relative to the scene's folder; Slicer percent-encodes names, sometimes
/// twice: try the name as written, then decoded once and twice.
std::string ResolveFile(const fs::path& sceneDir, const std::string& name)
{
  std::string candidate = name;
  for (int round = 0; round < 3; ++round)
  {
    fs::path p(candidate);
    if (p.is_relative())
    {
      p = sceneDir / p;
    }
    std::error_code ec;
    if (fs::exists(p, ec))
    {
      return p.string();
    }
    candidate = PercentDecode(candidate);
  }
  return std::string();
}

bool ParseColor(const std::string& text, std::array<double, 3>& rgb)
{
  std::istringstream in(text);
  double r, g, b;
  if (!(in >> r >> g >> b))
  {
    return false;
  }
  rgb = { r, g, b };
  return true;
}

// The scene text without its <SceneView> elements (snapshots of the scene that repeat its
// nodes, most of the SPL knee atlas's 0.9 MB): the reader ignores them, so they are cut out
// before the XML parser builds its tree. Each is replaced by the line breaks it held (the
// parser's error lines stay the file's). Comments, CDATA, processing instructions and quoted
// attribute values are stepped over; text this scan cannot follow (an unterminated tag,
// unbalanced SceneView tags) is returned whole, for the parser to report.
std::string WithoutSceneViews(const std::string& s)
{
  static const std::string Tag = "SceneView";
  std::string out;
  size_t copyFrom = 0; // s[copyFrom, ..) not yet copied to out
  size_t start = 0;    // where the outermost open SceneView began
  int depth = 0;
  const auto cut = [&](size_t from, size_t to)
  {
    out.append(s, copyFrom, from - copyFrom);
    out.append(size_t(std::count(s.begin() + long(from), s.begin() + long(to), '\n')), '\n');
    copyFrom = to;
  };
  const auto skipTo = [&](size_t from, const char* end) -> size_t
  {
    const size_t e = s.find(end, from);
    return e == std::string::npos ? e : e + std::char_traits<char>::length(end);
  };
  size_t i = 0;
  while ((i = s.find('<', i)) != std::string::npos)
  {
    size_t next = std::string::npos;
    if (s.compare(i, 4, "<!--") == 0)
    {
      next = skipTo(i + 4, "-->");
    }
    else if (s.compare(i, 9, "<![CDATA[") == 0)
    {
      next = skipTo(i + 9, "]]>");
    }
    else if (s.compare(i, 2, "<?") == 0)
    {
      next = skipTo(i + 2, "?>");
    }
    else if (s.compare(i, 2, "<!") == 0)
    {
      next = skipTo(i + 2, ">");
    }
    else
    {
      const bool closing = i + 1 < s.size() && s[i + 1] == '/';
      const size_t nameAt = i + 1 + (closing ? 1 : 0);
      size_t j = nameAt;
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])) && s[j] != '>' &&
        s[j] != '/')
      {
        ++j;
      }
      const bool isSceneView = s.compare(nameAt, j - nameAt, Tag) == 0;
      char quote = 0;
      for (; j < s.size(); ++j)
      {
        if (quote)
        {
          quote = s[j] == quote ? 0 : quote;
        }
        else if (s[j] == '"' || s[j] == '\'')
        {
          quote = s[j];
        }
        else if (s[j] == '>')
        {
          break;
        }
      }
      if (j >= s.size())
      {
        return s;
      }
      next = j + 1;
      if (isSceneView)
      {
        const bool empty = !closing && s[j - 1] == '/';
        if (closing)
        {
          if (depth == 0)
          {
            return s;
          }
          if (--depth == 0)
          {
            cut(start, next);
          }
        }
        else if (depth == 0 && empty)
        {
          cut(i, next);
        }
        else if (!empty && depth++ == 0)
        {
          start = i;
        }
      }
    }
    if (next == std::string::npos)
    {
      return s;
    }
    i = next;
  }
  if (depth != 0)
  {
    return s;
  }
  out.append(s, copyFrom, std::string::npos);
  return out;
}

} // namespace

std::vector<RawPart> ReadMrmlParts(const std::string& path, Diagnostics& diag)
{
  return ReadMrmlParts(path, diag, ReadOptions());
}

std::vector<RawPart> ReadMrmlParts(
  const std::string& path, Diagnostics& diag, const ReadOptions& options)
{
  // Exists, is a file, sane size; parsed without its snapshots.
  std::istringstream text(WithoutSceneViews(ReadFileBytes(path, size_t(256) << 20)));
  vtkNew<vtkXMLDataParser> parser;
  vtkNew<ParserErrors> errors;
  parser->AddObserver(vtkCommand::ErrorEvent, errors);
  parser->AddObserver(vtkCommand::WarningEvent, errors);
  parser->SetStream(&text);
  if (!parser->Parse() || !parser->GetRootElement())
  {
    throw InputError(path, "",
      "not a valid MRML scene (XML): " + (errors->First.empty() ? "parse error" : errors->First));
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  if (std::string(root->GetName() ? root->GetName() : "") != "MRML")
  {
    throw InputError(path, "", "not a MRML scene: the root element is not <MRML>");
  }

  // Only the scene's own nodes (children of <MRML>; the <SceneView> snapshots that repeat
  // them were cut out above).
  std::map<std::string, Node> byId;
  std::vector<std::string> order;
  for (int i = 0; i < root->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* e = root->GetNestedElement(i);
    Node n;
    n.Tag = e->GetName() ? e->GetName() : "";
    for (int a = 0; a < e->GetNumberOfAttributes(); ++a)
    {
      n.Attributes[e->GetAttributeName(a)] = e->GetAttributeValue(a) ? e->GetAttributeValue(a) : "";
    }
    std::string id = n.Get("id");
    if (id.empty())
    {
      continue;
    }
    order.push_back(id);
    byId[id] = std::move(n);
  }
  const fs::path sceneDir = fs::path(path).parent_path();

  // Model hierarchy: model id -> its hierarchy node's parent (a group).
  std::map<std::string, std::string> modelParent;
  for (const auto& id : order)
  {
    const Node& n = byId[id];
    if (n.Tag == "ModelHierarchy" && !n.Get("associatedNodeRef").empty())
    {
      modelParent[n.Get("associatedNodeRef")] = n.Get("parentNodeRef");
    }
  }
  auto groupPath = [&](const std::string& modelId)
  {
    std::vector<std::string> groups;
    std::set<std::string> seen;
    auto it = modelParent.find(modelId);
    std::string cur = it == modelParent.end() ? std::string() : it->second;
    while (!cur.empty() && !seen.count(cur) && byId.count(cur))
    {
      seen.insert(cur);
      const Node& h = byId[cur];
      groups.insert(groups.begin(), h.Get("name"));
      cur = h.Get("parentNodeRef");
    }
    return groups;
  };

  // The model nodes in scene order: a file to read, or the warning that it is skipped.
  struct ModelFile
  {
    std::string Name, File, Skipped;
    std::vector<std::string> Groups;
    bool HasColor = false;
    std::array<double, 3> Color{};
  };
  std::set<std::string> modelStorage;
  std::vector<ModelFile> models;
  for (const auto& id : order)
  {
    const Node& n = byId[id];
    if (n.Tag != "Model")
    {
      continue;
    }
    ModelFile m;
    m.Name = n.Get("name");
    const std::string storageId = FirstRef(n.Get("storageNodeRef"));
    modelStorage.insert(storageId);
    auto storage = byId.find(storageId);
    if (storage == byId.end() || storage->second.Get("fileName").empty())
    {
      m.Skipped = "model node has no storage node with a file name, skipped";
      models.push_back(std::move(m));
      continue;
    }
    const std::string fileName = storage->second.Get("fileName");
    m.File = ResolveFile(sceneDir, fileName);
    if (m.File.empty())
    {
      m.Skipped = "model file '" + fileName + "' is not there, skipped";
      models.push_back(std::move(m));
      continue;
    }
    m.Groups = groupPath(id);
    auto display = byId.find(FirstRef(n.Get("displayNodeRef")));
    m.HasColor = display != byId.end() && ParseColor(display->second.Get("color"), m.Color);
    models.push_back(std::move(m));
  }

  // The files on the pool (issue 7: the knee atlas's 47 .vtk files), each read by its own
  // reader into its own slot; parts and warnings are gathered in scene order below, so the
  // model is the serial read's and an error is the one of the first broken file in the scene.
  std::vector<std::vector<RawPart>> read(models.size());
  std::vector<Diagnostics> warnings(models.size());
  ReadOptions inner = options;
  inner.Threads = 1;        // a scene naming a scene or a folder: no pool inside the pool
  inner.Progress = nullptr; // the scene's files are the steps
  ReadProgressCounter progress(options, models.size(), 0.0, ReadFilesShare);
  RunJobs(models.size(), options.Threads, options.Cancel, "reading",
    [&](std::size_t i)
    {
      if (models[i].Skipped.empty())
      {
        read[i] = ReadRawParts(models[i].File, warnings[i], inner);
      }
      progress.Done(models[i].File);
    });

  std::vector<RawPart> parts;
  for (std::size_t i = 0; i < models.size(); ++i)
  {
    const ModelFile& m = models[i];
    if (!m.Skipped.empty())
    {
      diag.Warn(path, m.Name, m.Skipped);
      continue;
    }
    diag.Warnings.insert(
      diag.Warnings.end(), warnings[i].Warnings.begin(), warnings[i].Warnings.end());
    std::vector<RawPart>& fileParts = read[i];
    for (size_t k = 0; k < fileParts.size(); ++k)
    {
      RawPart& p = fileParts[k];
      p.Name = fileParts.size() == 1 ? m.Name : m.Name + "_" + std::to_string(k + 1);
      p.Groups = m.Groups;
      if (m.HasColor)
      {
        p.HasColor = true;
        p.Color = m.Color;
      }
      parts.push_back(std::move(p));
    }
  }

  // Report the other files the scene references, as Slicer does when loading it.
  for (const auto& id : order)
  {
    const Node& n = byId[id];
    const std::string fileName = n.Get("fileName");
    if (fileName.empty() || modelStorage.count(id))
    {
      continue;
    }
    if (ResolveFile(sceneDir, fileName).empty())
    {
      diag.Warn(path, "",
        n.Tag + " node '" + id + "' references '" + fileName + "', which is not there; skipped");
    }
    else
    {
      diag.Warn(path, "", "non-model data '" + fileName + "' (" + n.Tag + ") skipped");
    }
  }
  return parts;
}

} // namespace cw
