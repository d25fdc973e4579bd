// The picture options every front end that draws a final picture shares (issue 18): the style,
// labels, target emphasis, highlight and cut colours, framing. One place, so `render`, `cut`,
// `expose`, `eval-expose`, `guide` and the studio's study guide read and check them alike. The
// CLI's flags for them are app/cutaway/cwPictureFlags.h.
#ifndef cwPictureOptions_h
#define cwPictureOptions_h

#include "cwIllustrationStyle.h"
#include "cwModel.h"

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
  bool LabelsAsked = false;     ///< --labels was given (bare or with names)
  bool LabelsByDefault = false; ///< expose: the targets and the largest context parts
  bool CalloutsByDefault = false;
};

/// The defaults of an automatic cutaway's picture (`expose`, `eval-expose`, `guide`; the CLI's
/// AddExposePictureOptions) (framed on the targets, labelled, callouts): the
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
