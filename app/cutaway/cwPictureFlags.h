// The CLI's flags for the picture options (cwPictureOptions.h, in the engine): every `cutaway`
// command that draws a final picture adds them here, so they are spelt alike everywhere.
#ifndef cwPictureFlags_h
#define cwPictureFlags_h

#include "cwPictureOptions.h"

#include <CLI/CLI.hpp>

namespace cwcli
{

/// Adds --style, --labels [NAME ...], --no-labels, --emphasis auto|colour|outline|none,
/// --highlight COLOR, --cut-colour COLOR, --framing targets|model and --no-antialias (final
/// pictures are anti-aliased with FXAA by default) to sub, with the defaults
/// already in args (Style, Framing, LabelsByDefault).
void AddPictureOptions(CLI::App* sub, PictureArgs& args);

/// AddPictureOptions with the defaults of an automatic cutaway's picture (`expose`,
/// `eval-expose`, `guide`): framed on the targets, labelled, callouts for tiny targets.
void AddExposePictureOptions(CLI::App* sub, PictureArgs& args);

} // namespace cwcli

#endif
