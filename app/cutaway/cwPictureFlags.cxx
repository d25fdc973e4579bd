#include "cwPictureFlags.h"

namespace cwcli
{

void AddPictureOptions(CLI::App* sub, PictureArgs& a)
{
  sub->add_option("--style", a.Style, "plain | illustrative (edge shadows, depth cueing)")
    ->capture_default_str();
  CLI::Option* labels = sub->add_option("--labels", a.Labels,
    a.LabelsByDefault
      ? "Label these parts (by name); default: the targets first, then the largest parts"
      : "Label these parts (by name; none given = every visible part)");
  labels->expected(0, -1);
  // Whether --labels was given at all (a bare --labels asks for every visible part), for
  // MakePictureStyle, which knows no CLI11.
  sub->parse_complete_callback([&a, labels] { a.LabelsAsked = labels->count() > 0; });
  sub->add_flag("--no-labels", a.NoLabels, "No labels");
  sub->add_flag("--no-antialias", a.NoAntialias, "No anti-aliasing (FXAA) of the picture");
  sub
    ->add_option("--emphasis", a.Emphasis,
      "How targets stand out: auto (own colour when it reads, else a highlight colour, and an "
      "outline) | colour | outline | none")
    ->capture_default_str();
  sub->add_option("--highlight", a.Highlight,
    "Draw every target in this colour (#rrggbb, r,g,b or a name: red, blue, green, magenta, "
    "orange, teal, violet, crimson, yellow)");
  sub->add_option("--cut-colour", a.CutColour,
    "Cut surfaces in this one colour (default: a darker tone of their own part)");
  sub
    ->add_option("--framing", a.Framing,
      "targets (zoom and re-centre on the targets and the cut around them) | model (the "
      "whole model)")
    ->capture_default_str();
}

void AddExposePictureOptions(CLI::App* sub, PictureArgs& a)
{
  SetExposePictureDefaults(a);
  AddPictureOptions(sub, a);
}

} // namespace cwcli
