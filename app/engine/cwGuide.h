// Study guides (issue 21; Li et al. 2007 section 9: educators preparing "interactive cutaway
// illustrations that could be used as teaching aids and study guides"): one labelled
// automatic cutaway per structure or group (the Expose of cwExpose.h, one session, so the rig,
// the views' occlusion graphs and rays are paid once). The one engine of `cutaway guide` and
// the studio's File > Study guide. In the guide's folder:
//   <slug>.png         the cutaway, targets labelled (the picture style the caller gives);
//   thumbs/<slug>.png  the same picture at most GuideThumbnailWidth pixels wide;
//   <slug>.html        one page per entry: the picture, its name and groups, the view used
//                      (name and camera), what was cut (each open cut's u/v/w range) and
//                      removed, and each target's visibility;
//   index.html         every entry: thumbnail, name, groups, view, how much was cut, on a
//                      fixed grid the page states (GuideIndexLayout), so a browser's
//                      screenshot can be checked thumbnail by thumbnail;
//   guide.json         the records the pages are made from, with each entry's key (model and
//                      rig stamps, options, targets): a re-run redoes only the entries whose
//                      key changed or whose files are gone.
// index.html and guide.json are rewritten after every entry, so a cancel (Ctrl-C) keeps a
// consistent guide of the entries done. No dates in the output: the same inputs give the same
// files.
#ifndef cwGuide_h
#define cwGuide_h

#include "cwExpose.h"
#include "cwIllustrationStyle.h"
#include "cwRig.h"

#include <vtkPartitionedDataSetCollection.h>

#include <functional>
#include <string>
#include <vector>

namespace cwcli
{

/// One cutaway of a guide: a structure (one part) or a group (its parts, nested included).
struct GuideEntry
{
  std::string Slug;   ///< file name stem, unique in the guide
  std::string Title;  ///< the display name of the part, or the group's label
  std::string Kind;   ///< "structure" or "group"
  std::string Groups; ///< "Vascular System/Arteries": the groups holding it
  std::vector<int> Parts;
};

/// The entries of a guide, in this order: one per part of parts, one per group node (an
/// assembly node of the model, cw::FindGroups), then, with all, one per part of the model. A
/// set of parts asked twice is one entry (the first); slugs are made unique. A group holding no
/// part is a cw::InputError naming modelPath.
std::vector<GuideEntry> MakeGuideEntries(vtkPartitionedDataSetCollection* model,
  const std::string& modelPath, const std::vector<int>& parts, const std::vector<int>& groups,
  bool all);

struct GuideOptions
{
  /// Picture size (Width x Height, also the Expose's), the cut path
  /// (CutModel.Interactive), the cancel flag (null: cw::GlobalCancel(), the CLI's Ctrl-C).
  ExposeOptions Expose;
  std::string ModelPath; ///< shown in the index and guide.json
  /// What the entries' keys say of the model and rig; "" = GuideStamp(ModelPath) and "auto".
  std::string ModelKey, RigKey;
  /// The picture's options as text, part of every key (a changed style remakes the guide).
  std::string PictureKey;
  /// The picture style of an entry, given its targets' identifiers. Required.
  std::function<cw::IllustrationStyle(const std::vector<std::string>& targets)> Style;
  /// The rig, asked once, only when an entry must be made; empty: cw::RigModel(model).
  std::function<cw::Rig()> Rig;
  /// Called once before the first entry is made (the CLI starts its Xvfb there; it may throw).
  std::function<void()> BeforeRendering;
  /// After each entry: done (1-based), count, the entry, and what happened ("view NAME",
  /// "unchanged, kept", "no view shows it").
  std::function<void(size_t done, size_t count, const GuideEntry&, const std::string&)> Progress;
};

struct GuideSummary
{
  size_t Entries = 0, Made = 0, Kept = 0;
  double Seconds = 0.0;
  std::string Index; ///< the path of index.html
};

/// Writes (or brings up to date) the guide of entries in dir (made when missing). Throws
/// cw::Cancelled when cancelled (the entries done are in index.html and guide.json),
/// cw::WriteError when dir cannot be made, and what options.Style / Rig / BeforeRendering
/// throw.
GuideSummary WriteGuide(vtkPartitionedDataSetCollection* model,
  const std::vector<GuideEntry>& entries, const std::string& dir, const GuideOptions& options);

/// Size and modification time of a file, or of every file below a folder (a scene or an atlas
/// file stamps the folder holding it), so that a changed part file changes the stamp.
std::string GuideStamp(const std::string& path);

/// The widest thumbnail of index.html (a narrower picture is its own thumbnail).
constexpr int GuideThumbnailWidth = 320;

/// The grid index.html lays its entries on, in CSS pixels from the page's top-left corner;
/// the page states it as data attributes of its `.grid` element (data-left, data-top,
/// data-columns, data-cell-width, data-cell-height, data-thumb-width, data-thumb-height), and
/// entry k's thumbnail has its top-left corner at (Left + (k % Columns) * CellWidth,
/// Top + (k / Columns) * CellHeight).
struct GuideIndexLayout
{
  int Left = 16, Top = 96, Columns = 4;
  int ThumbWidth = 0, ThumbHeight = 0, CellWidth = 0, CellHeight = 0;
};
GuideIndexLayout IndexLayout(int pictureWidth, int pictureHeight);

} // namespace cwcli

#endif
