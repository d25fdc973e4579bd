// The options every `cutaway` command that draws a final picture shares (issue 18): the style,
// labels, target emphasis, highlight and cut colours, framing. One place, so `render`, `cut`,
// `expose` and `eval-expose` spell and check them alike; each command says only its defaults.
#ifndef cwPictureOptions_h
#define cwPictureOptions_h

#include "cwIllustrationStyle.h"
#include "cwModel.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace cwcli
{

struct PictureArgs
{
  std::string Style = "illustrative";
  std::vector<std::string> Labels; ///< --labels NAME ...; one empty name for a bare --labels
  bool NoLabels = false;
  bool NoAntialias = false;
  std::string Emphasis = "auto";
  std::string Highlight, CutColour;
  std::string Framing = "model";
  // Set by AddPictureOptions.
  CLI::Option* LabelsOption = nullptr;
  bool LabelsByDefault = false; ///< expose: the targets and the largest context parts
  bool CalloutsByDefault = false;
};

/// Adds --style, --labels [NAME ...], --no-labels, --emphasis auto|colour|outline|none,
/// --highlight COLOR, --cut-colour COLOR, --framing targets|model and --no-antialias (final
/// pictures are anti-aliased with FXAA by default) to sub, with the defaults
/// already in args (Style, Framing, LabelsByDefault).
void AddPictureOptions(CLI::App* sub, PictureArgs& args);

/// AddPictureOptions with the defaults of an automatic cutaway's picture (`expose`,
/// `eval-expose`, `guide`): framed on the targets, labelled, callouts for tiny targets.
void AddExposePictureOptions(CLI::App* sub, PictureArgs& args);

/// The defaults AddExposePictureOptions gives (framed on the targets, labelled, callouts): the
/// picture of `cutaway guide` without options, which the studio's study guide draws too.
void SetExposePictureDefaults(PictureArgs& args);

/// The options as text for a study guide's entry keys (cwGuide.h, GuideOptions::PictureKey).
std::string PictureKey(const PictureArgs& args);

/// The style the options ask for, for these targets (names in the model; may be empty).
/// Throws UsageError for a malformed value or an unknown --labels name (naming modelPath).
cw::IllustrationStyle MakePictureStyle(const PictureArgs& args,
  vtkPartitionedDataSetCollection* model, const std::string& modelPath,
  const std::vector<std::string>& targets);

} // namespace cwcli

#endif
