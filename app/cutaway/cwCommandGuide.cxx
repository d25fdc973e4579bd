// `cutaway guide MODEL (--target NAME ... | --group NAME ... | --all) -o DIR`: a study guide
// (issue 21), written by the engine of cwGuide.h (the studio's File > Study guide calls the
// same): one labelled automatic cutaway per structure or group, a page each, index.html with
// thumbnails, guide.json. Progress on stderr, one line per entry. Ctrl-C: the entries done so
// far stay (index and guide.json are rewritten after each), then exit 130; a re-run redoes
// only what changed or is missing.
#include "cwCli.h"
#include "cwPictureFlags.h"

#include "cwGuide.h"
#include "cwModelReader.h"
#include "cwPartNames.h"

#include <iomanip>
#include <iostream>
#include <memory>

namespace cwcli
{
namespace
{

/// The display could not be prepared (exit 5).
struct NoDisplay : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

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
      GuideOptions options;
      std::tie(options.Expose.Width, options.Expose.Height) = ParseSize(a->Size);
      options.Expose.CutModel.Interactive = a->InteractiveCuts;

      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag);
      std::vector<int> parts, groups;
      for (const std::string& t : a->Targets)
      {
        const int i = cw::FindPart(model, PartIdentifier(model, t, "--target"));
        if (i < 0)
        {
          throw cw::InputError(
            a->Model, t, "no part of that name (`cutaway info " + a->Model + "` lists the parts)");
        }
        parts.push_back(i);
      }
      for (const std::string& g : a->Groups)
      {
        std::vector<std::string> names;
        AddGroupParts(model, a->Model, { g }, names); // unknown: exit 3; ambiguous: exit 2
        groups.push_back(cw::FindGroups(model, g).front());
      }
      const std::vector<GuideEntry> entries =
        MakeGuideEntries(model, a->Model, parts, groups, a->All);

      MakePictureStyle(a->Picture, model, a->Model, {}); // a malformed option: exit 2 first
      options.ModelPath = a->Model;
      options.RigKey = a->Rig.empty() ? std::string() : GuideStamp(a->Rig);
      options.PictureKey = PictureKey(a->Picture);
      options.Style = [a, model](const std::vector<std::string>& targets)
      { return MakePictureStyle(a->Picture, model, a->Model, targets); };
      if (!a->Rig.empty())
      {
        options.Rig = [a]() { return cw::ReadRig(a->Rig); };
      }
      options.BeforeRendering = []()
      {
        const std::string why = PrepareRendering();
        if (!why.empty())
        {
          throw NoDisplay(why);
        }
      };
      options.Progress = [](size_t done, size_t count, const GuideEntry& e, const std::string& what)
      { std::cerr << "[" << done << "/" << count << "] " << e.Title << ": " << what << "\n"; };
      GuideSummary s;
      try
      {
        s = WriteGuide(model, entries, a->Output, options);
      }
      catch (const NoDisplay& e)
      {
        std::cerr << "cutaway: error: " << e.what() << "\n";
        return static_cast<int>(ExitNoDisplay);
      }
      std::cout << s.Index << ": " << s.Entries << (s.Entries == 1 ? " entry (" : " entries (")
                << s.Made << " made, " << s.Kept << " unchanged) in " << std::fixed
                << std::setprecision(1) << s.Seconds << " s\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
