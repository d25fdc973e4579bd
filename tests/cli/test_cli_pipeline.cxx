// `cutaway pipeline run|filters` end to end: exit codes, errors naming the field, the image
// the view asks for, and that the steps change the picture.
#include "cwCliRun.h"
#include "cwModelRenderer.h"

#include <nlohmann/json.hpp>

#include <vtkImageData.h>

namespace
{

const std::string Knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";

std::string PipelineText(const std::string& steps, const std::string& view = "{}")
{
  return R"({"version":1,"source":{"model":")" + Knee + R"("},"steps":)" + steps + R"(,"view":)" +
    view + "}";
}

} // namespace

TEST(CliPipeline, RunRendersTheViewAtItsSize)
{
  cwtest::TempDir dir;
  const std::string file = cwtest::WriteText(dir.File("p.json"),
    PipelineText(R"([{"type":"decimate","parameters":{"target_reduction":0.5}}])",
      R"({"width":320,"height":200,"style":"illustrative","labels":true})"));
  const std::string png = dir.File("out.png");
  const cwtest::CliResult r = cwtest::RunCutaway("pipeline run " + file + " -o " + png);
  ASSERT_EQ(r.Code, 0) << r.Err;
  auto image = cw::ReadPng(png);
  ASSERT_NE(image, nullptr);
  int dims[3];
  image->GetDimensions(dims);
  EXPECT_EQ(dims[0], 320);
  EXPECT_EQ(dims[1], 200);

  const cwtest::CliResult sized =
    cwtest::RunCutaway("pipeline run " + file + " -o " + png + " --size 100x80");
  ASSERT_EQ(sized.Code, 0) << sized.Err;
  cw::ReadPng(png)->GetDimensions(dims);
  EXPECT_EQ(dims[0], 100);
  EXPECT_EQ(dims[1], 80);
}

TEST(CliPipeline, HiddenPartsAndStepsChangeThePicture)
{
  cwtest::TempDir dir;
  auto render = [&](const std::string& steps, const std::string& view)
  {
    const std::string file = cwtest::WriteText(dir.File("p.json"), PipelineText(steps, view));
    const std::string png = dir.File("out.png");
    const cwtest::CliResult r = cwtest::RunCutaway("pipeline run " + file + " -o " + png);
    EXPECT_EQ(r.Code, 0) << r.Err;
    return cw::ReadPng(png);
  };
  auto count = [](vtkImageData* a)
  {
    int d[3];
    a->GetDimensions(d);
    const auto* p = static_cast<unsigned char*>(a->GetScalarPointer());
    const int n = a->GetNumberOfScalarComponents();
    long covered = 0;
    for (long i = 0; i < long(d[0]) * d[1]; ++i)
    {
      covered += (p[i * n] < 250 || p[i * n + 1] < 250 || p[i * n + 2] < 250) ? 1 : 0;
    }
    return covered;
  };
  const std::string view = R"({"width":200,"height":150})";
  const long all = count(render("[]", view));
  const long hidden = count(render("[]", R"({"width":200,"height":150,"hidden":["Model_96_tibia",
    "Model_97_fibula","Model_9_infrapatellar_fat_body","Model_83_femoral_cartilage"]})"));
  // A plane clip through the middle keeps the upper half of every part.
  const long clipped =
    count(render(R"([{"type":"clip","parameters":{"origin":[0,0,0],"normal":[0,0,1]}}])", view));
  const long disabled = count(render(
    R"([{"type":"clip","enabled":false,"parameters":{"origin":[0,0,0],"normal":[0,0,1]}}])", view));
  EXPECT_GT(all, 3000);
  EXPECT_LT(hidden, all * 0.9);
  EXPECT_LT(clipped, all * 0.8);
  EXPECT_EQ(disabled, all);
}

TEST(CliPipeline, BadFilesExitThreeNamingTheField)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("out.png");
  auto run = [&](const std::string& text)
  {
    const std::string file = cwtest::WriteText(dir.File("bad.json"), text);
    return cwtest::RunCutaway("pipeline run " + file + " -o " + png);
  };
  cwtest::CliResult r = run(PipelineText(R"([{"type":"smooth"},{"type":"sharpen"}])"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(
    r.Err.find("bad.json: pipeline: steps[1].type: unknown filter \"sharpen\""), std::string::npos)
    << r.Err;
  r = run(PipelineText(R"([{"type":"smooth","parameters":{"pass_band":5}}])"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("steps[0].parameters.pass_band: 5 is out of range"), std::string::npos)
    << r.Err;
  r = run(PipelineText(R"([{"type":"smooth","parts":["Model_99_kneecap"]}])"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(
    r.Err.find("steps[0].parts[0]: the model has no part \"Model_99_kneecap\""), std::string::npos)
    << r.Err;
  r = run(R"({"version":1,"source":{"model":"missing.glb"}})");
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("missing.glb"), std::string::npos) << r.Err;
  r = run("{\"version\":1,");
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("not valid JSON"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(png)) << "no output on failure";

  const std::string good = cwtest::WriteText(dir.File("good.json"), PipelineText("[]"));
  EXPECT_EQ(cwtest::RunCutaway("pipeline run " + good + " -o " + dir.File("out.jpg")).Code, 2);
  EXPECT_EQ(cwtest::RunCutaway("pipeline run " + good + " -o " + png + " --size 0x3").Code, 2);
  EXPECT_EQ(cwtest::RunCutaway("pipeline").Code, 2);
}

TEST(CliPipeline, FiltersListsEveryParameterDescription)
{
  const cwtest::CliResult r = cwtest::RunCutaway("pipeline filters --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const auto j = nlohmann::json::parse(r.Out);
  ASSERT_TRUE(j.is_array());
  bool smooth = false;
  for (const auto& f : j)
  {
    EXPECT_TRUE(f.contains("vtk_class"));
    if (f["type"] == "smooth")
    {
      smooth = true;
      EXPECT_EQ(f["vtk_class"], "vtkWindowedSincPolyDataFilter");
      ASSERT_FALSE(f["parameters"].empty());
      EXPECT_EQ(f["parameters"][0]["name"], "iterations");
      EXPECT_EQ(f["parameters"][0]["default"], 20);
      EXPECT_EQ(f["parameters"][0]["range"][1], 200);
    }
  }
  EXPECT_TRUE(smooth);
}
