// The studio's Qt-free edits (app/studio/cwStudioEdits.h): which cuts the bevel slider sets,
// (issue 24).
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
