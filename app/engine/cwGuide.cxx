// The study-guide engine (cwGuide.h): the entries, their pictures, pages, index and record.
#include "cwGuide.h"

#include "cwAtomicFile.h"
#include "cwIllustrationRenderer.h"
#include "cwInputError.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwPartNames.h"
#include "cwRigModel.h"

#include <vtkImageData.h>
#include <vtkImageResize.h>
#include <vtkNew.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace cwcli
{
namespace
{

using ojson = nlohmann::ordered_json;

std::string Escape(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A file name stem safe in URLs and on every file system.
std::string Slug(const std::string& s)
{
  std::string out;
  for (unsigned char c : s)
  {
    out += (std::isalnum(c) || c == '-' || c == '_' || c == '.') ? static_cast<char>(c) : '_';
  }
  if (out.empty() || out[0] == '.')
  {
    out = "_" + out;
  }
  return out;
}

std::string Range(double a, double b)
{
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << a << "&ndash;" << b;
  return s.str();
}

std::string Page(const ojson& r)
{
  std::ostringstream h;
  const std::string title = r["title"].get<std::string>();
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
    << Escape(title) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:2em;max-width:60em}"
       "img{max-width:100%;border:1px solid #ccc}td,th{padding:0.2em 0.8em;text-align:left}"
       "</style>\n</head>\n<body>\n<p><a href=\"index.html\">Study guide</a></p>\n<h1>"
    << Escape(title) << "</h1>\n";
  if (!r["groups"].get<std::string>().empty())
  {
    h << "<p>Group: " << Escape(r["groups"].get<std::string>()) << "</p>\n";
  }
  if (r.contains("error"))
  {
    h << "<p>Not exposed: " << Escape(r["error"].get<std::string>()) << "</p>\n</body>\n</html>\n";
    return h.str();
  }
  h << "<p><img src=\"" << Escape(r["image"].get<std::string>()) << "\" alt=\"" << Escape(title)
    << "\" width=\"" << r["width"].get<int>() << "\" height=\"" << r["height"].get<int>()
    << "\"></p>\n<h2>Visibility</h2>\n<table>\n";
  for (const auto& t : r["targets"])
  {
    std::ostringstream v;
    v << std::fixed << std::setprecision(2) << t["visibility"].get<double>();
    h << "<tr><td>" << Escape(t["display_name"].get<std::string>()) << "</td><td>" << v.str()
      << "</td></tr>\n";
  }
  const ojson& cam = r["view"]["camera"];
  auto point = [](const ojson& p)
  {
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "(" << p[0].get<double>() << ", "
      << p[1].get<double>() << ", " << p[2].get<double>() << ")";
    return s.str();
  };
  h << "</table>\n<h2>View</h2>\n<p>" << Escape(r["view"]["name"].get<std::string>())
    << ": camera at " << point(cam["position"]) << " looking at " << point(cam["focal_point"])
    << ", up " << point(cam["view_up"]) << "</p>\n<h2>What was cut</h2>\n";
  if (r["cut"].empty() && r["removed"].empty())
  {
    h << "<p>Nothing: the targets are in view.</p>\n";
  }
  if (!r["cut"].empty())
  {
    h << "<table>\n<tr><th>part</th><th>u</th><th>v</th><th>w</th></tr>\n";
    for (const auto& c : r["cut"])
    {
      h << "<tr><td>" << Escape(c["display_name"].get<std::string>()) << "</td><td>"
        << Range(c["u"][0].get<double>(), c["u"][1].get<double>()) << "</td><td>"
        << Range(c["v"][0].get<double>(), c["v"][1].get<double>()) << "</td><td>"
        << Range(c["w"][0].get<double>(), c["w"][1].get<double>()) << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (!r["removed"].empty())
  {
    h << "<p>Removed:";
    bool first = true;
    for (const auto& name : r["removed"])
    {
      h << (first ? " " : ", ") << Escape(name.get<std::string>());
      first = false;
    }
    h << "</p>\n";
  }
  h << "</body>\n</html>\n";
  return h.str();
}

/// index.html on the fixed grid of IndexLayout: a header of fixed height, then one cell per
/// entry (the thumbnail at its top-left corner, three lines of caption below), Columns a row.
std::string Index(
  const std::string& model, const std::vector<ojson>& records, const GuideIndexLayout& g)
{
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>Study guide: " << Escape(model) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:0;min-width:"
    << 2 * g.Left + g.Columns * g.CellWidth << "px}header{box-sizing:border-box;height:" << g.Top
    << "px;padding:8px " << g.Left
    << "px;overflow:hidden}h1{margin:0 0 4px 0;font-size:28px}header p{margin:0}"
    << ".grid{display:grid;grid-template-columns:repeat(" << g.Columns << "," << g.CellWidth
    << "px);grid-auto-rows:" << g.CellHeight << "px;margin:0 " << g.Left << "px}"
    << ".entry{overflow:hidden;font-size:14px;line-height:18px}"
    << ".entry img,.entry .none{display:block;width:" << g.ThumbWidth
    << "px;height:" << g.ThumbHeight << "px;margin:0 0 4px 0;border:0}"
    << ".none{background:#eee;color:#555}.meta{color:#555;white-space:nowrap;overflow:hidden}"
       ".name{white-space:nowrap;overflow:hidden}"
       "</style>\n</head>\n<body>\n<header>\n<h1>Study guide</h1>\n<p>"
    << Escape(model) << ": " << records.size() << " cutaway" << (records.size() == 1 ? "" : "s")
    << "</p>\n</header>\n<div class=\"grid\" data-left=\"" << g.Left << "\" data-top=\"" << g.Top
    << "\" data-columns=\"" << g.Columns << "\" data-cell-width=\"" << g.CellWidth
    << "\" data-cell-height=\"" << g.CellHeight << "\" data-thumb-width=\"" << g.ThumbWidth
    << "\" data-thumb-height=\"" << g.ThumbHeight << "\">\n";
  for (const ojson& r : records)
  {
    const std::string page = r["page"].get<std::string>();
    h << "<div class=\"entry\" id=\"" << Escape(r["slug"].get<std::string>()) << "\">\n";
    if (r.contains("thumbnail"))
    {
      h << "<a href=\"" << Escape(page) << "\"><img src=\""
        << Escape(r["thumbnail"].get<std::string>()) << "\" alt=\""
        << Escape(r["title"].get<std::string>()) << "\" width=\"" << g.ThumbWidth << "\" height=\""
        << g.ThumbHeight << "\"></a>\n";
    }
    else
    {
      h << "<div class=\"none\"></div>\n";
    }
    h << "<div class=\"name\"><a href=\"" << Escape(page) << "\">"
      << Escape(r["title"].get<std::string>()) << "</a></div>\n<div class=\"meta\">"
      << Escape(r["groups"].get<std::string>()) << "</div>\n<div class=\"meta\">";
    if (r.contains("error"))
    {
      h << "not exposed: " << Escape(r["error"].get<std::string>());
    }
    else
    {
      h << "view " << Escape(r["view"]["name"].get<std::string>()) << "; " << r["cut"].size()
        << " cut, " << r["removed"].size() << " removed";
    }
    h << "</div>\n</div>\n";
  }
  h << "</div>\n</body>\n</html>\n";
  return h.str();
}

/// The picture scaled to the thumbnail's size (vtkImageResize's antialiased sinc).
vtkSmartPointer<vtkImageData> Thumbnail(vtkImageData* picture, const GuideIndexLayout& g)
{
  int dims[3];
  picture->GetDimensions(dims);
  if (dims[0] == g.ThumbWidth && dims[1] == g.ThumbHeight)
  {
    return picture;
  }
  vtkNew<vtkImageResize> resize;
  resize->SetInputData(picture);
  resize->SetResizeMethodToOutputDimensions();
  resize->SetOutputDimensions(g.ThumbWidth, g.ThumbHeight, 1);
  resize->Update();
  return resize->GetOutput();
}

} // namespace

std::string GuideStamp(const std::string& path)
{
  std::error_code ec;
  fs::path root(path);
  const std::string ext = cw::LowerExtension(path);
  if (!fs::is_directory(root, ec) && (ext == ".mrml" || ext == ".json"))
  {
    root = root.parent_path().empty() ? fs::path(".") : root.parent_path();
  }
  uintmax_t bytes = 0, files = 0;
  long long newest = 0;
  auto add = [&](const fs::path& p)
  {
    std::error_code e;
    bytes += fs::file_size(p, e);
    ++files;
    const auto t = fs::last_write_time(p, e).time_since_epoch().count();
    newest = std::max<long long>(newest, static_cast<long long>(t));
  };
  if (fs::is_directory(root, ec))
  {
    auto it =
      fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
    for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    {
      std::error_code e;
      if (it.depth() > 4)
      {
        it.disable_recursion_pending();
      }
      if (it->is_regular_file(e))
      {
        add(it->path());
      }
    }
  }
  else
  {
    add(root);
  }
  return std::to_string(files) + ":" + std::to_string(bytes) + ":" + std::to_string(newest);
}

GuideIndexLayout IndexLayout(int pictureWidth, int pictureHeight)
{
  GuideIndexLayout g;
  g.ThumbWidth = std::min(GuideThumbnailWidth, std::max(1, pictureWidth));
  g.ThumbHeight = std::max(1,
    static_cast<int>(
      std::lround(double(pictureHeight) * g.ThumbWidth / std::max(1, pictureWidth))));
  g.CellWidth = g.ThumbWidth + 20;
  g.CellHeight = g.ThumbHeight + 4 + 3 * 18 + 14; // thumbnail, three caption lines, a gap
  return g;
}

std::vector<GuideEntry> MakeGuideEntries(vtkPartitionedDataSetCollection* model,
  const std::string& modelPath, const std::vector<int>& parts, const std::vector<int>& groups,
  bool all)
{
  const std::vector<std::vector<std::string>> partGroups = cw::GetAllPartGroups(model);
  auto joined = [](const std::vector<std::string>& g)
  {
    std::string s;
    for (const auto& x : g)
    {
      s += (s.empty() ? "" : "/") + x;
    }
    return s;
  };
  std::vector<GuideEntry> entries;
  std::set<std::string> slugs;
  auto add = [&](GuideEntry e)
  {
    for (const GuideEntry& had : entries)
    {
      if (had.Parts == e.Parts)
      {
        return; // asked twice (a --target also in --all): one entry
      }
    }
    std::string s = e.Slug;
    for (int k = 2; slugs.count(s); ++k)
    {
      s = e.Slug + "_" + std::to_string(k);
    }
    slugs.insert(s);
    e.Slug = s;
    entries.push_back(e);
  };
  auto addPart = [&](int i)
  {
    add({ Slug(cw::GetPartName(model, i)), cw::PartDisplayName(model, i), "structure",
      joined(partGroups[i]), { i } });
  };
  for (int i : parts)
  {
    addPart(i);
  }
  for (int node : groups)
  {
    GuideEntry e;
    e.Groups = cw::GroupPath(model, node);
    e.Title = e.Groups.substr(e.Groups.rfind('/') + 1);
    e.Slug = "group-" + Slug(e.Title);
    e.Kind = "group";
    e.Parts = cw::GroupParts(model, node);
    if (e.Parts.empty())
    {
      throw cw::InputError(modelPath, "", "group '" + e.Groups + "' holds no part");
    }
    add(e);
  }
  if (all)
  {
    for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
    {
      addPart(static_cast<int>(i));
    }
  }
  return entries;
}

GuideSummary WriteGuide(vtkPartitionedDataSetCollection* model,
  const std::vector<GuideEntry>& entries, const std::string& folder, const GuideOptions& options)
{
  const ExposeOptions& expose = options.Expose;
  const std::string common = "model " +
    (options.ModelKey.empty() ? GuideStamp(options.ModelPath) : options.ModelKey) + "; rig " +
    (options.RigKey.empty() ? std::string("auto") : options.RigKey) + "; size " +
    std::to_string(expose.Width) + "x" + std::to_string(expose.Height) + "; " +
    (expose.CutModel.Interactive ? "interactive" : "exact") + " cuts; picture " +
    options.PictureKey + "; targets ";
  auto keyOf = [&](const GuideEntry& e)
  {
    std::string key = common;
    for (int i : e.Parts)
    {
      key += cw::GetPartName(model, i) + ",";
    }
    return key;
  };
  const GuideIndexLayout layout = IndexLayout(expose.Width, expose.Height);

  const fs::path dir(folder);
  std::error_code ec;
  fs::create_directories(dir / "thumbs", ec);
  if (ec)
  {
    throw cw::WriteError(folder + ": cannot create the folder: " + ec.message());
  }
  // What an earlier run left: records by slug, kept when their key and files still match.
  std::map<std::string, ojson> earlier;
  {
    std::ifstream in(dir / "guide.json");
    if (in)
    {
      try
      {
        const ojson old = ojson::parse(in);
        for (const auto& r : old.at("entries"))
        {
          earlier[r.at("slug").get<std::string>()] = r;
        }
      }
      catch (const std::exception&)
      {
        std::cerr << "cutaway: warning: " << (dir / "guide.json").string()
                  << " is unreadable; every entry is made again\n";
      }
    }
  }
  std::vector<ojson> records;
  auto writeIndex = [&]()
  {
    ojson guide;
    guide["model"] = options.ModelPath;
    guide["entries"] = records;
    cw::AtomicWriteBytes((dir / "guide.json").string(), guide.dump(2) + "\n");
    cw::AtomicWriteBytes((dir / "index.html").string(), Index(options.ModelPath, records, layout));
  };

  std::unique_ptr<ExposeSession> session;
  const auto start = std::chrono::steady_clock::now();
  GuideSummary summary;
  summary.Entries = entries.size();
  for (size_t k = 0; k < entries.size(); ++k)
  {
    const GuideEntry& e = entries[k];
    const std::string key = keyOf(e);
    auto old = earlier.find(e.Slug);
    if (old != earlier.end() && old->second.value("key", "") == key &&
      fs::exists(dir / (e.Slug + ".html")) &&
      (old->second.contains("error") ||
        (fs::exists(dir / (e.Slug + ".png")) &&
          fs::exists(dir / old->second.value("thumbnail", "thumbs/-")))))
    {
      records.push_back(old->second);
      ++summary.Kept;
      if (options.Progress)
      {
        options.Progress(k + 1, entries.size(), e, "unchanged, kept");
      }
      continue;
    }
    if (!session)
    {
      if (options.BeforeRendering)
      {
        options.BeforeRendering();
      }
      const cw::Rig rig = options.Rig ? options.Rig() : cw::RigModel(model, options.ModelPath);
      session = std::make_unique<ExposeSession>(model, rig, expose);
      session->Prepare();
    }
    ojson r;
    r["slug"] = e.Slug;
    r["title"] = e.Title;
    r["kind"] = e.Kind;
    r["groups"] = e.Groups;
    r["key"] = key;
    r["page"] = e.Slug + ".html";
    const ExposeResult x = session->Expose(e.Parts);
    if (x.View < 0)
    {
      r["error"] = "no view shows it";
    }
    else
    {
      const ExposeView& view = session->Views()[x.View];
      std::vector<std::string> names;
      for (int i : e.Parts)
      {
        names.push_back(cw::GetPartName(model, i));
      }
      const cw::IllustrationStyle style = options.Style(names);
      cw::RenderOptions ro;
      ro.Width = expose.Width;
      ro.Height = expose.Height;
      ro.Camera = view.Camera;
      cw::IllustrationReport picture;
      const vtkSmartPointer<vtkImageData> image =
        cw::RenderIllustration(x.Cut.Model, ro, style, picture);
      cw::WritePng(image, (dir / (e.Slug + ".png")).string());
      cw::WritePng(Thumbnail(image, layout), (dir / "thumbs" / (e.Slug + ".png")).string());
      r["image"] = e.Slug + ".png";
      r["thumbnail"] = "thumbs/" + e.Slug + ".png";
      r["width"] = expose.Width;
      r["height"] = expose.Height;
      r["view"] = { { "name", view.Name },
        { "camera", ojson::parse(cw::CameraToJson(view.Camera)) } };
      r["targets"] = ojson::array();
      for (size_t t = 0; t < e.Parts.size(); ++t)
      {
        r["targets"].push_back({ { "name", cw::GetPartName(model, e.Parts[t]) },
          { "display_name", cw::PartDisplayName(model, e.Parts[t]) },
          { "visibility", x.Visibility[t] } });
      }
      r["cut"] = ojson::array();
      r["removed"] = ojson::array();
      for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
      {
        const cw::PartCut& c = x.Solution.Final.Cuts[i];
        if (x.Cut.Removed[i])
        {
          r["removed"].push_back(cw::PartDisplayName(model, i));
        }
        else if (c.Open)
        {
          r["cut"].push_back({ { "name", cw::GetPartName(model, i) },
            { "display_name", cw::PartDisplayName(model, i) }, { "u", { c.Range.U0, c.Range.U1 } },
            { "v", { c.Range.V0, c.Range.V1 } }, { "w", { c.Range.W0, c.Range.W1 } } });
        }
      }
    }
    cw::AtomicWriteBytes((dir / (e.Slug + ".html")).string(), Page(r));
    records.push_back(r);
    writeIndex(); // after every entry: a cancel keeps a consistent guide of what is done
    ++summary.Made;
    if (options.Progress)
    {
      options.Progress(k + 1, entries.size(), e,
        r.contains("error") ? r["error"].get<std::string>()
                            : "view " + r["view"]["name"].get<std::string>());
    }
  }
  writeIndex();
  summary.Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.Index = (dir / "index.html").string();
  return summary;
}

} // namespace cwcli
