// `cutaway cut` end to end on the bundled knee sample: --export writes a VTP per remaining part
// with caps marked, parts.json in the format ({"parts":{name:file},"removed":[...]})
// and camera.json; -o renders; --bevel and --interactive run; a part the model lacks exits 3
// naming it, malformed cuts and ranges exit 2, with one stderr line and no outputs.
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <nlohmann/json.hpp>

#include <filesystem>

namespace
{

const std::string KneeSample = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
using cwtest::RunCutaway;

/// The knee sample's rig, made once.
const std::string& KneeRig()
{
  static cwtest::TempDir* dir = new cwtest::TempDir(); // outlives the tests; removed by ctest
  static const std::string rig = []
  {
    const std::string path = dir->File("knee-rig.json");
    const auto r = RunCutaway("rig " + KneeSample + " -o " + path);
    EXPECT_EQ(r.Code, 0) << r.Err;
    return path;
  }();
  return rig;
}

vtkIdType CapCells(const std::string& vtp)
{
  // VTK's reader: Cutaway's own VTP reader decodes point normals only, not cell arrays.
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(vtp.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkDataArray* flags = mesh ? mesh->GetCellData()->GetArray("cut_surface") : nullptr;
  vtkIdType caps = 0;
  for (vtkIdType c = 0; flags && c < flags->GetNumberOfTuples(); ++c)
  {
    caps += flags->GetTuple1(c) == 1;
  }
  return caps;
}

TEST(CliCut, ExportsPartsWithCapsAndTheRemovedList)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("export");
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut Model_96_tibia:0.5,1 --cut Model_97_fibula:0,1 --export " + out);
  ASSERT_EQ(r.Code, 0) << r.Err;
  const nlohmann::json parts = nlohmann::json::parse(cwtest::ReadText(out + "/parts.json"));
  ASSERT_TRUE(parts.at("parts").is_object());
  EXPECT_EQ(parts["parts"].size(), 17u);
  EXPECT_FALSE(parts["parts"].contains("Model_97_fibula"));
  EXPECT_EQ(parts.at("removed"), nlohmann::json::array({ "Model_97_fibula" }));
  const std::string tibia = out + "/" + parts["parts"].at("Model_96_tibia").get<std::string>();
  EXPECT_GT(CapCells(tibia), 0);
  const std::string patella = out + "/" + parts["parts"].at("Model_98_patella").get<std::string>();
  EXPECT_EQ(CapCells(patella), 0); // uncut
  EXPECT_TRUE(std::filesystem::exists(out + "/camera.json"));
  EXPECT_NE(r.Out.find("cut Model_96_tibia"), std::string::npos);
  EXPECT_NE(r.Out.find("removed Model_97_fibula"), std::string::npos);
}

TEST(CliCut, RendersBevelledInteractiveCuts)
{
  cwtest::TempDir dir;
  const std::string png = dir.File("cut.png");
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut Model_96_tibia:0.5,1,0,1,0.4,1 --cut Model_71_popliteal_artery:0.3,0.6 --bevel 20 "
    "--interactive --size 200x150 -o " +
    png);
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
}

TEST(CliCut, UnknownPartExits3NamingIt)
{
  cwtest::TempDir dir;
  const auto r = RunCutaway("cut " + KneeSample + " --rig " + KneeRig() +
    " --cut no_such_part:0,0.5 --export " + dir.File("x"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("no_such_part"), std::string::npos) << r.Err;
  EXPECT_FALSE(std::filesystem::exists(dir.File("x")));
}

TEST(CliCut, BadCutsAndRangesExit2)
{
  cwtest::TempDir dir;
  const std::string base =
    "cut " + KneeSample + " --rig " + KneeRig() + " --export " + dir.File("x") + " ";
  for (const std::string& bad : { "--cut Model_96_tibia:0.7,0.2", "--cut Model_96_tibia:0.2,1.5",
         "--cut Model_96_tibia", "--cut Model_96_tibia:0.1,0.2,0.3", "--cut Model_96_tibia:a,b",
         "--cut Model_96_tibia:0.1,0.5 --bevel 80" })
  {
    SCOPED_TRACE(bad);
    const auto r = RunCutaway(base + bad);
    EXPECT_EQ(r.Code, 2) << r.Err;
    EXPECT_FALSE(r.Err.empty());
  }
  const auto none =
    RunCutaway("cut " + KneeSample + " --rig " + KneeRig() + " --cut Model_96_tibia:0,0.5");
  EXPECT_EQ(none.Code, 2); // nothing to write
  EXPECT_FALSE(std::filesystem::exists(dir.File("x")));
}

} // namespace
