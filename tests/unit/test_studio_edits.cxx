// The studio's Qt-free edits (app/studio/cwStudioEdits.h): which cuts the bevel slider sets,
// and what re-typing a part keeps of the user's mappings (issue 24).
#include "cwStudioEdits.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace
{

cw::PipelineStep Step(const std::string& type, std::vector<std::string> parts)
{
  cw::PipelineStep s;
  s.Type = type;
  s.Parts = std::move(parts);
  return s;
}

bool Has(const std::vector<std::string>& items, const std::string& start)
{
  return std::any_of(
    items.begin(), items.end(), [&start](const std::string& s) { return s.rfind(start, 0) == 0; });
}

} // namespace

TEST(StudioEdits, BevelSetsTheSelectedPartsCutsOrAllWhenNoneIsSelected)
{
  const std::vector<cw::PipelineStep> steps = { Step("cut", { "a" }), Step("smooth", { "a" }),
    Step("cut", { "b" }), Step("cut", {}), Step("cut", { "c", "a" }) };
  EXPECT_EQ(cw::BevelSteps(steps, {}), (std::vector<int>{ 0, 2, 3, 4 }));
  EXPECT_EQ(cw::BevelSteps(steps, { "a" }), (std::vector<int>{ 0, 3, 4 }));
  EXPECT_EQ(cw::BevelSteps(steps, { "b" }), (std::vector<int>{ 2, 3 }));
  EXPECT_EQ(cw::BevelSteps(steps, { "z" }), (std::vector<int>{ 3 })) << "a cut of every part";
  std::vector<cw::PipelineStep> edited = steps;
  EXPECT_EQ(cw::SetBevel(edited, { 2 }, 30.0, { { 0, 0, 1 } }), 1);
  EXPECT_EQ(edited[2].Parameters.at("bevel").Number, 30.0);
  EXPECT_EQ(edited[2].Parameters.at("bevel_view").Vector[2], 1.0);
  EXPECT_TRUE(edited[0] == steps[0]) << "unlisted steps untouched";
  EXPECT_EQ(cw::SetBevel(edited, { 2 }, 30.0, { { 0, 0, 1 } }), 0) << "unchanged";
}

TEST(StudioEdits, RetypingKeepsTheMappingsThatStillApplyAndListsTheRest)
{
  cw::RigPart shell;
  shell.Name = "p";
  shell.Type = cw::PartType::Shell;
  shell.Auto = false;
  shell.HasWindow = true;
  shell.Window.Curve.Points = { { { 1, 2, 3 } }, { { 4, 5, 6 } }, { { 7, 8, 0 } } };
  shell.HasFrame = true;
  shell.Frame.ExtentMax = { { 9, 9, 9 } };
  // Re-rigged as a shell: window and frame kept, the fresh ones replaced.
  cw::RigPart rigged;
  rigged.Name = "p";
  rigged.Type = cw::PartType::Shell;
  rigged.HasFrame = true;
  rigged.Frame.ExtentMax = { { 1, 1, 1 } };
  cw::RetypedPart r = cw::RetypePart(shell, rigged);
  EXPECT_TRUE(r.Part.HasWindow);
  EXPECT_EQ(r.Part.Window.Curve.Points.size(), 3u);
  EXPECT_EQ(r.Part.Frame.ExtentMax[0], 9.0);
  EXPECT_TRUE(r.Dropped.empty());
  EXPECT_TRUE(Has(r.Kept, "its window"));
  // As a box: the frame still applies, the window does not.
  rigged.Type = cw::PartType::Box;
  r = cw::RetypePart(shell, rigged);
  EXPECT_EQ(r.Part.Type, cw::PartType::Box);
  EXPECT_FALSE(r.Part.HasWindow);
  EXPECT_EQ(r.Part.Frame.ExtentMax[0], 9.0);
  EXPECT_TRUE(Has(r.Dropped, "its window"));
  EXPECT_TRUE(Has(r.Kept, "its box frame"));
  // A long tube's edited axis: kept as a long tube, dropped (and said) as a short tube.
  cw::RigPart tube;
  tube.Name = "t";
  tube.Type = cw::PartType::LongTube;
  tube.Tube.Points = { { { 0, 0, 0 } }, { { 0, 0, 5 } } };
  tube.Tube.Radii = { 1, 1 };
  cw::RigPart fresh;
  fresh.Type = cw::PartType::LongTube;
  fresh.Tube.Points = { { { 0, 0, 0 } }, { { 0, 1, 2 } }, { { 0, 0, 5 } } };
  r = cw::RetypePart(tube, fresh);
  EXPECT_EQ(r.Part.Tube.Points.size(), 2u);
  EXPECT_EQ(r.Part.Name, "t");
  EXPECT_TRUE(Has(r.Kept, "its tube axis"));
  fresh.Type = cw::PartType::ShortTube;
  fresh.Cylinder.Radius = 3;
  r = cw::RetypePart(tube, fresh);
  EXPECT_EQ(r.Part.Cylinder.Radius, 3.0);
  EXPECT_TRUE(Has(r.Dropped, "its tube axis"));
  EXPECT_TRUE(r.Kept.empty());
  // A short tube's cylinder (the axis from the view) kept as a short tube.
  cw::RigPart cylinder;
  cylinder.Type = cw::PartType::ShortTube;
  cylinder.Cylinder.Radius = 7;
  r = cw::RetypePart(cylinder, fresh);
  EXPECT_EQ(r.Part.Cylinder.Radius, 7.0);
  fresh.Type = cw::PartType::Box;
  r = cw::RetypePart(cylinder, fresh);
  EXPECT_TRUE(Has(r.Dropped, "its cylinder axis"));
}
