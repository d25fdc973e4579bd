// `cutaway guide MODEL (--target NAME ... | --group NAME ... | --all) -o DIR`: class
// materials (issue 21; Li et al. 2007 section 9: educators preparing "interactive cutaway
// illustrations that could be used as teaching aids and study guides"). One labelled
// automatic cutaway per structure or group (the Expose of cwExpose.h, one session, so the
// rig, the views' occlusion graphs and rays are paid once), and in DIR:
//   <slug>.png    the cutaway, targets labelled, the rest desaturated (illustrative style);
//   <slug>.html   one page per entry: the picture, its name and groups, the view used (name
//                 and camera), what was cut (each open cut's u/v/w range) and removed, and
//                 each target's visibility;
//   index.html    every entry: thumbnail, name, groups, view, how much was cut;
//   guide.json    the records the pages are made from, with each entry's key (model and rig
//                 stamps, options, targets): a re-run redoes only the entries whose key
//                 changed or whose files are gone.
// Progress on stderr, one line per entry. Ctrl-C: the entries done so far stay (index and
// guide.json are rewritten after each), then exit 130. No dates in the output: the same
// inputs give the same files.
#include "cwCli.h"
#include "cwPictureOptions.h"

#include "cwAtomicFile.h"
#include "cwExpose.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwPartNames.h"
#include "cwRigModel.h"

#include <nlohmann/json.hpp>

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

/// Size and modification time of a file, or of every file below a folder (a scene or an
/// atlas: the folder holding it), so that a changed part file changes the stamp.
std::string Stamp(const std::string& path)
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

struct Entry
{
  std::string Slug, Title, Kind; // Kind: "structure" or "group"
  std::vector<int> Parts;
  std::string Groups; // "Vascular System/Arteries"
  std::string Key;
};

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

std::string Index(const std::string& model, const std::vector<ojson>& records)
{
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
    << "<title>Study guide: " << Escape(model) << "</title>\n"
    << "<style>body{font-family:sans-serif;margin:1em}"
       ".entry{display:inline-block;vertical-align:top;width:330px;margin:0 1em 1.5em 0}"
       ".entry img{display:block;border:1px solid #ccc}.meta{color:#555;font-size:90%}"
       "</style>\n</head>\n<body>\n<h1>Study guide</h1>\n<p>"
    << Escape(model) << ": " << records.size() << " cutaway" << (records.size() == 1 ? "" : "s")
    << "</p>\n";
  for (const ojson& r : records)
  {
    const std::string page = r["page"].get<std::string>();
    h << "<div class=\"entry\" id=\"" << Escape(r["slug"].get<std::string>()) << "\">\n";
    if (r.contains("image"))
    {
      const int w = 320, ht = r["height"].get<int>() * 320 / std::max(1, r["width"].get<int>());
      h << "<a href=\"" << Escape(page) << "\"><img src=\"" << Escape(r["image"].get<std::string>())
        << "\" alt=\"" << Escape(r["title"].get<std::string>()) << "\" width=\"" << w
        << "\" height=\"" << ht << "\"></a>\n";
    }
    h << "<a href=\"" << Escape(page) << "\">" << Escape(r["title"].get<std::string>())
      << "</a>\n<div class=\"meta\">";
    if (!r["groups"].get<std::string>().empty())
    {
      h << Escape(r["groups"].get<std::string>()) << "<br>";
    }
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
  h << "</body>\n</html>\n";
  return h.str();
}

} // namespace

Command RegisterGuide(CLI::App& app)
{
  struct Args
  {
    std::string Model, Rig, Output, Size = "800x600";
    std::vector<std::string> Targets, Groups;
    bool All = false, InteractiveCuts = false;
    PictureArgs Picture;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("guide",
    "Study guide: one labelled automatic cutaway per structure or group, index.html, a page each");
  sub->add_option("MODEL", a->Model, "Model file or folder (an atlas)")->required();
  sub->add_option("--target", a->Targets, "A structure (identifier or display name); repeatable");
  sub->add_option("--group,--target-group", a->Groups,
    "A group: one cutaway exposing all of it (nested groups included); repeatable");
  sub->add_flag("--all", a->All, "One cutaway per part of the model");
  sub->add_option("-o,--output", a->Output, "Folder to write the guide to")->required();
  sub->add_option("--rig", a->Rig, "Rig file (default: rig the model first)");
  sub->add_option("--size", a->Size, "Image size WxH")->capture_default_str();
  sub->add_flag("--interactive-cuts", a->InteractiveCuts,
    "Cut on the interactive path (convex clipping) instead of the exact CGAL one");
  AddExposePictureOptions(sub, a->Picture); // framed, labelled, callouts (issue 18)

  return { sub,
    [a]()
    {
      if (a->Targets.empty() && a->Groups.empty() && !a->All)
      {
        throw UsageError("give what the guide shows: --target NAME, --group NAME or --all");
      }
      ExposeOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      options.CutModel.Interactive = a->InteractiveCuts;

      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag);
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
      // The entries, in the order asked for; slugs unique.
      std::vector<Entry> entries;
      std::set<std::string> slugs;
      auto add = [&](Entry e)
      {
        for (const Entry& had : entries)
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
        add({ Slug(cw::GetPartName(model, i)), cw::PartDisplayName(model, i), "structure", { i },
          joined(partGroups[i]), "" });
      };
      for (const std::string& t : a->Targets)
      {
        const int i = cw::FindPart(model, PartIdentifier(model, t, "--target"));
        if (i < 0)
        {
          throw cw::InputError(
            a->Model, t, "no part of that name (`cutaway info " + a->Model + "` lists the parts)");
        }
        addPart(i);
      }
      for (const std::string& g : a->Groups)
      {
        std::vector<std::string> names;
        AddGroupParts(model, a->Model, { g }, names);
        Entry e;
        const int node = cw::FindGroups(model, g).front();
        e.Groups = cw::GroupPath(model, node);
        e.Title = e.Groups.substr(e.Groups.rfind('/') + 1);
        e.Slug = "group-" + Slug(e.Title);
        e.Kind = "group";
        for (const std::string& n : names)
        {
          e.Parts.push_back(cw::FindPart(model, n));
        }
        add(e);
      }
      if (a->All)
      {
        for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
        {
          addPart(static_cast<int>(i));
        }
      }
      const std::string common = "model " + Stamp(a->Model) + "; rig " +
        (a->Rig.empty() ? std::string("auto") : Stamp(a->Rig)) + "; size " + a->Size + "; " +
        (a->InteractiveCuts ? "interactive" : "exact") + " cuts; picture " + a->Picture.Style +
        " " + a->Picture.Emphasis + " " + a->Picture.Highlight + " " + a->Picture.CutColour + " " +
        a->Picture.Framing + (a->Picture.NoLabels ? " no-labels" : "") + "; targets ";
      for (Entry& e : entries)
      {
        e.Key = common;
        for (int i : e.Parts)
        {
          e.Key += cw::GetPartName(model, i) + ",";
        }
      }

      const fs::path dir(a->Output);
      std::error_code ec;
      fs::create_directories(dir, ec);
      if (ec)
      {
        throw cw::WriteError(a->Output + ": cannot create the folder: " + ec.message());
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
        guide["model"] = a->Model;
        guide["entries"] = records;
        cw::AtomicWriteBytes((dir / "guide.json").string(), guide.dump(2) + "\n");
        cw::AtomicWriteBytes((dir / "index.html").string(), Index(a->Model, records));
      };

      std::unique_ptr<ExposeSession> session;
      cw::Rig rig;
      const auto start = std::chrono::steady_clock::now();
      size_t made = 0, kept = 0;
      for (size_t k = 0; k < entries.size(); ++k)
      {
        const Entry& e = entries[k];
        auto old = earlier.find(e.Slug);
        if (old != earlier.end() && old->second.value("key", "") == e.Key &&
          fs::exists(dir / (e.Slug + ".html")) &&
          (old->second.contains("error") || fs::exists(dir / (e.Slug + ".png"))))
        {
          records.push_back(old->second);
          ++kept;
          std::cerr << "[" << k + 1 << "/" << entries.size() << "] " << e.Title
                    << ": unchanged, kept\n";
          continue;
        }
        if (!session)
        {
          const std::string why = PrepareRendering();
          if (!why.empty())
          {
            std::cerr << "cutaway: error: " << why << "\n";
            return static_cast<int>(ExitNoDisplay);
          }
          rig = a->Rig.empty() ? cw::RigModel(model, a->Model) : cw::ReadRig(a->Rig);
          session = std::make_unique<ExposeSession>(model, rig, options);
          session->Prepare();
        }
        ojson r;
        r["slug"] = e.Slug;
        r["title"] = e.Title;
        r["kind"] = e.Kind;
        r["groups"] = e.Groups;
        r["key"] = e.Key;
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
          const cw::IllustrationStyle style = MakePictureStyle(a->Picture, model, a->Model, names);
          cw::RenderOptions ro;
          ro.Width = options.Width;
          ro.Height = options.Height;
          ro.Camera = view.Camera;
          cw::IllustrationReport picture;
          cw::WritePng(cw::RenderIllustration(x.Cut.Model, ro, style, picture),
            (dir / (e.Slug + ".png")).string());
          r["image"] = e.Slug + ".png";
          r["width"] = options.Width;
          r["height"] = options.Height;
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
                { "display_name", cw::PartDisplayName(model, i) },
                { "u", { c.Range.U0, c.Range.U1 } }, { "v", { c.Range.V0, c.Range.V1 } },
                { "w", { c.Range.W0, c.Range.W1 } } });
            }
          }
        }
        cw::AtomicWriteBytes((dir / (e.Slug + ".html")).string(), Page(r));
        records.push_back(r);
        writeIndex(); // after every entry: Ctrl-C keeps a consistent guide of what is done
        ++made;
        std::cerr << "[" << k + 1 << "/" << entries.size() << "] " << e.Title << ": "
                  << (r.contains("error") ? r["error"].get<std::string>()
                                          : "view " + r["view"]["name"].get<std::string>())
                  << "\n";
      }
      writeIndex();
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << (dir / "index.html").string() << ": " << entries.size()
                << (entries.size() == 1 ? " entry (" : " entries (") << made << " made, " << kept
                << " unchanged) in " << std::fixed << std::setprecision(1) << seconds << " s\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
