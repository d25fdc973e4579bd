// Open Anatomy atlases and Slicer colour tables (issue 21): the bundled nested-group atlas
// (tests/data/atlas-nested: the spellings the knee atlas does not use), its round trip through
// a folder save, every malformed case naming its entry, colour tables, and name lookup.
#include "cwFormatReaders.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwPartNames.h"
#include "cwTestUtil.h"

#include <vtkNew.h>
#include <vtkPoints.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace
{

const std::string Nested = std::string(CUTAWAY_TEST_DATA) + "/atlas-nested";

std::string Joined(const cw::Diagnostics& diag)
{
  std::string all;
  for (const auto& w : diag.Warnings)
  {
    all += w + "\n";
  }
  return all;
}

std::array<double, 3> Color(vtkPartitionedDataSetCollection* model, int i)
{
  double rgb[3] = { -1, -1, -1 };
  EXPECT_TRUE(cw::GetPartColor(model, static_cast<unsigned>(i), rgb)) << i;
  return { { rgb[0], rgb[1], rgb[2] } };
}

void ExpectColor(vtkPartitionedDataSetCollection* model, int i, int r, int g, int b)
{
  const auto c = Color(model, i);
  EXPECT_NEAR(c[0], r / 255.0, 1e-9) << cw::GetPartName(model, i);
  EXPECT_NEAR(c[1], g / 255.0, 1e-9) << cw::GetPartName(model, i);
  EXPECT_NEAR(c[2], b / 255.0, 1e-9) << cw::GetPartName(model, i);
}

using Groups = std::vector<std::string>;

/// The message of the InputError reading path throws ("" when it reads).
std::string ReadError(const std::string& path)
{
  try
  {
    cw::ReadModel(path);
  }
  catch (const cw::InputError& e)
  {
    return e.what();
  }
  return std::string();
}

/// An atlas of one box structure "a" (and whatever entries are added) in a fresh folder.
std::string SmallAtlas(const cwtest::TempDir& dir, const std::string& extraEntries,
  const std::string& color = "\"rgb(10,20,30)\"")
{
  fs::copy_file(Nested + "/Model_1_left_femur.off", dir.File("a.off"));
  return cwtest::WriteText(dir.File("atlasStructure.json"),
    R"([{"@id":"d","@type":"datasource","source":"a.off"},
        {"@id":"s","@type":"structure","annotation":{"name":"A box"},
         "sourceSelector":{"dataSource":"d"},"renderOptions":{"color":)" +
      color + "}}" + extraEntries + "]");
}

} // namespace

TEST(Atlas, NestedGroupsAndTheOtherSpellings)
{
  cw::Diagnostics diag;
  auto model = cw::ReadModel(Nested + "/atlasStructure.json", &diag);
  // Five structures have files; the patella's is not shipped.
  ASSERT_EQ(cw::GetNumberOfParts(model), 5u);
  const std::vector<std::string> ids = { "Model_1_left_femur", "Model_2_left_tibia",
    "Model_3_right_femur", "Model_4_right_tibia", "Model_5_skin" };
  const std::vector<std::string> names = { "Left femur", "Left tibia", "Right femur", "Right tibia",
    "Skin" };
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(cw::GetPartName(model, i), ids[i]); // the file's name: the stable identifier
    EXPECT_EQ(cw::PartDisplayName(model, i), names[i]);
    EXPECT_EQ(cw::GetPartMesh(model, i)->GetNumberOfPolys(), 12);
  }
  EXPECT_EQ(cw::GetPartGroups(model, 0), (Groups{ "Body", "Legs", "Left" }));
  EXPECT_EQ(cw::GetPartGroups(model, 1), (Groups{ "Body", "Legs", "Left" }));
  EXPECT_EQ(cw::GetPartGroups(model, 2), (Groups{ "Body", "Legs", "Right" }));
  EXPECT_EQ(cw::GetPartGroups(model, 3), (Groups{ "Body", "Legs", "Right" }));
  EXPECT_EQ(cw::GetPartGroups(model, 4), Groups{}); // in no group: at the root
  ExpectColor(model, 0, 0xc4, 0xbc, 0xb1);
  ExpectColor(model, 1, 0xe6, 0x7c, 0x7c);
  ExpectColor(model, 3, 230, 124, 124);
  ExpectColor(model, 4, 255, 224, 189);
  const std::string all = Joined(diag);
  EXPECT_NE(all.find("part 'Left patella': source file 'Model_6_patella.off' is not there"),
    std::string::npos)
    << all;
  // The right tibia's "../../Data/..." is found by its file name below the atlas.
  EXPECT_NE(all.find("1 source is not where the atlas says"), std::string::npos) << all;
  EXPECT_NE(all.find("meshes/Model_4_right_tibia.off"), std::string::npos) << all;
}

TEST(Atlas, ThreadsGiveTheSerialModelAndWarnings)
{
  cw::Diagnostics serial, pooled;
  cw::ReadOptions one, four;
  one.Threads = 1;
  four.Threads = 4;
  auto a = cw::ReadModel(Nested, &serial, one);
  auto b = cw::ReadModel(Nested, &pooled, four);
  ASSERT_EQ(cw::GetNumberOfParts(a), cw::GetNumberOfParts(b));
  for (unsigned i = 0; i < cw::GetNumberOfParts(a); ++i)
  {
    EXPECT_EQ(cw::GetPartName(a, i), cw::GetPartName(b, i));
    EXPECT_EQ(cw::PartDisplayName(a, i), cw::PartDisplayName(b, i));
  }
  EXPECT_EQ(serial.Warnings, pooled.Warnings);
}

TEST(Atlas, FolderWithAnAtlasReadsTheAtlas)
{
  cw::Diagnostics diag;
  auto model = cw::ReadModel(Nested, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 5u);
  EXPECT_EQ(cw::PartDisplayName(model, 2), "Right femur");
  EXPECT_EQ(cw::GetPartGroups(model, 2), (Groups{ "Body", "Legs", "Right" }));
  EXPECT_EQ(Joined(diag).find("not a mesh file"), std::string::npos) << Joined(diag);
}

TEST(Atlas, RoundTripThroughAFolder)
{
  cw::Diagnostics diag;
  auto model = cw::ReadModel(Nested, &diag);
  cwtest::TempDir dir;
  const std::string out = dir.File("saved") + "/";
  cw::WriteModel(model, out);
  ASSERT_TRUE(fs::exists(dir.File("saved/atlasStructure.json")));
  cw::Diagnostics diag2;
  auto back = cw::ReadModel(out, &diag2);
  EXPECT_TRUE(diag2.Warnings.empty()) << Joined(diag2);
  ASSERT_EQ(cw::GetNumberOfParts(back), cw::GetNumberOfParts(model));
  for (unsigned i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    EXPECT_EQ(cw::GetPartName(back, i), cw::GetPartName(model, i));
    EXPECT_EQ(cw::PartDisplayName(back, i), cw::PartDisplayName(model, i));
    EXPECT_EQ(cw::GetPartGroups(back, i), cw::GetPartGroups(model, i));
    const auto a = Color(model, i), b = Color(back, i);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(a[k], b[k], 0.5 / 255) << i;
    }
    EXPECT_EQ(
      cw::GetPartMesh(back, i)->GetNumberOfPolys(), cw::GetPartMesh(model, i)->GetNumberOfPolys());
  }
  // Groups as targets on the read-back model: Legs holds the four bones through Left/Right.
  const std::vector<int> legs = cw::FindGroups(back, "legs");
  ASSERT_EQ(legs.size(), 1u);
  EXPECT_EQ(cw::GroupParts(back, legs[0]), (std::vector<int>{ 0, 1, 2, 3 }));
  EXPECT_EQ(cw::GroupPath(back, cw::FindGroups(back, "Right")[0]), "Body/Legs/Right");
  // Saving the read-back model again writes the same bytes (deterministic ids).
  const std::string first = cwtest::ReadText(dir.File("saved/atlasStructure.json"));
  cw::WriteModel(back, out);
  EXPECT_EQ(cwtest::ReadText(dir.File("saved/atlasStructure.json")), first);
}

TEST(Atlas, MalformedColoursNameTheStructure)
{
  for (const std::string c :
    { "\"rgb(300,0,0)\"", "\"rgb(1,2)\"", "\"#12345\"", "\"blue\"", "\"rgb(1,2,x)\"", "[1,2,3]" })
  {
    cwtest::TempDir dir;
    const std::string path = SmallAtlas(dir, "", c);
    const std::string e = ReadError(path);
    EXPECT_NE(e.find("atlasStructure.json"), std::string::npos) << c << ": " << e;
    EXPECT_NE(e.find("structure 'A box' (@id s): malformed colour"), std::string::npos)
      << c << ": " << e;
  }
  std::array<double, 3> rgb{};
  EXPECT_TRUE(cw::ParseAtlasColor("#fff", rgb));
  EXPECT_DOUBLE_EQ(rgb[2], 1.0);
  EXPECT_TRUE(cw::ParseAtlasColor("rgb(0, 127.5, 255)", rgb));
  EXPECT_DOUBLE_EQ(rgb[1], 0.5);
  EXPECT_FALSE(cw::ParseAtlasColor("rgba(1,2,3,7)", rgb)); // alpha is 0..1
}

TEST(Atlas, MissingMemberNamesTheGroup)
{
  cwtest::TempDir dir;
  const std::string path = SmallAtlas(
    dir, R"(,{"@id":"#g","@type":"Group","annotation":{"name":"Bones"},"member":["s","#nope"]})");
  const std::string e = ReadError(path);
  EXPECT_NE(e.find("group 'Bones' (@id g): member 'nope' does not exist"), std::string::npos) << e;
}

TEST(Atlas, GroupCycleNamesTheGroups)
{
  cwtest::TempDir dir;
  const std::string path = SmallAtlas(dir,
    R"(,{"@id":"g1","@type":"group","annotation":{"name":"Outer"},"members":["g2","s"]},
       {"@id":"g2","@type":"group","annotation":{"name":"Inner"},"members":["g3"]},
       {"@id":"g3","@type":"group","annotation":{"name":"Deepest"},"members":["g1"]})");
  const std::string e = ReadError(path);
  EXPECT_NE(e.find("the groups form a cycle (Outer > Inner > Deepest > Outer)"), std::string::npos)
    << e;
  // A group holding itself.
  cwtest::TempDir dir2;
  const std::string self = SmallAtlas(
    dir2, R"(,{"@id":"g","@type":"group","annotation":{"name":"Self"},"members":["g"]})");
  EXPECT_NE(ReadError(self).find("group 'Self' (@id g): the groups form a cycle (Self > Self)"),
    std::string::npos)
    << ReadError(self);
}

TEST(Atlas, OtherBrokenEntriesNameThemselves)
{
  struct Case
  {
    std::string Extra, Expected;
  };
  const std::vector<Case> cases = {
    { R"(,{"@id":"s","@type":"structure","annotation":{"name":"Twin"}})",
      "structure 'Twin' (@id s): the id is also used by structure 'A box' (@id s)" },
    { R"(,{"@id":"t","@type":"structure","annotation":{"name":"Lost"},"sourceSelector":{"dataSource":"zz"}})",
      "structure 'Lost' (@id t): data source 'zz' does not exist" },
    { R"(,{"@type":"group","annotation":{"name":"Anon"},"members":["s"]})",
      "group 'Anon' (entry 3) has no \"@id\"" },
    { R"(,{"@id":"g","@type":"group","annotation":{"name":"Odd"},"members":["d"]})",
      "group 'Odd' (@id g): member 'd' is data source (@id d), not a structure or group" },
    { R"(,{"@id":"e","@type":"datasource"},{"@id":"t","@type":"structure","sourceSelector":{"dataSource":"e"}})",
      "data source (@id e) has no \"source\"" },
    { R"(,7)", "entry 3 is not a JSON object" },
  };
  for (const Case& c : cases)
  {
    cwtest::TempDir dir;
    const std::string e = ReadError(SmallAtlas(dir, c.Extra));
    EXPECT_NE(e.find(c.Expected), std::string::npos) << c.Extra << "\n" << e;
  }
  cwtest::TempDir dir;
  const std::string e = ReadError(cwtest::WriteText(dir.File("rig.json"), R"({"parts":[]})"));
  EXPECT_NE(e.find("not an Open Anatomy atlas structure"), std::string::npos) << e;
  const std::string bad = ReadError(cwtest::WriteText(dir.File("atlasStructure.json"), "[{"));
  EXPECT_NE(bad.find("not valid JSON"), std::string::npos) << bad;
}

TEST(Atlas, SharedMembersAndHostileHierarchies)
{
  // A structure in two groups, a group in two groups: kept under the first, with a warning.
  {
    cwtest::TempDir dir;
    const std::string path = SmallAtlas(dir,
      R"(,{"@id":"a","@type":"group","annotation":{"name":"A"},"members":["s","c"]},
         {"@id":"b","@type":"group","annotation":{"name":"B"},"members":["s","c"]},
         {"@id":"c","@type":"group","annotation":{"name":"C"},"members":[]})");
    cw::Diagnostics diag;
    auto model = cw::ReadModel(path, &diag);
    EXPECT_EQ(cw::GetPartGroups(model, 0), Groups{ "A" });
    const std::string all = Joined(diag);
    EXPECT_NE(all.find("structure 'A box' (@id s) is also in group 'B'; the model keeps it under "
                       "'A' only"),
      std::string::npos)
      << all;
    EXPECT_NE(all.find("group 'C' (@id c) is also in group 'B'; the model keeps it under 'A'"),
      std::string::npos)
      << all;
  }
  // A diamond ladder of 40 levels (2^40 paths) reads at once; a 300-deep chain is refused.
  {
    cwtest::TempDir dir;
    std::string extra;
    for (int k = 0; k < 40; ++k)
    {
      const std::string next = k + 1 < 40 ? "\"l" + std::to_string(k + 1) + "\"" : "\"s\"";
      extra += ",{\"@id\":\"l" + std::to_string(k) + "\",\"@type\":\"group\",\"members\":[" + next +
        "," + next + "]}";
    }
    cw::Diagnostics diag;
    EXPECT_EQ(cw::GetNumberOfParts(cw::ReadModel(SmallAtlas(dir, extra), &diag)), 1u);
  }
  {
    cwtest::TempDir dir;
    std::string extra;
    for (int k = 0; k < 300; ++k)
    {
      extra += ",{\"@id\":\"g" + std::to_string(k) + "\",\"@type\":\"group\",\"members\":[\"" +
        (k + 1 < 300 ? "g" + std::to_string(k + 1) : std::string("s")) + "\"]}";
    }
    const std::string e = ReadError(SmallAtlas(dir, extra));
    EXPECT_NE(e.find("groups nested more than 256 deep"), std::string::npos) << e;
  }
}

TEST(Atlas, AGroupCanBeWrittenEitherWay)
{
  // "members" of objects with "@id", "root": true, "#"-references into un-prefixed ids.
  cwtest::TempDir dir;
  const std::string path = SmallAtlas(dir,
    R"(,{"@id":"g","@type":"GROUP","annotation":{"name":"Boxes"},"root":true,
         "members":[{"@id":"#s"}]})");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(path, &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 1u);
  EXPECT_EQ(cw::GetPartGroups(model, 0), Groups{ "Boxes" });
  EXPECT_EQ(cw::PartDisplayName(model, 0), "A box");
  ExpectColor(model, 0, 10, 20, 30);
}

TEST(ColorTable, NamesAndColoursAFolderOfSlicerModels)
{
  cwtest::TempDir dir;
  fs::copy_file(Nested + "/Model_1_left_femur.off", dir.File("Model_31_anterior_cruciate.off"));
  fs::copy_file(Nested + "/Model_2_left_tibia.off", dir.File("Model_96_tibia.off"));
  fs::copy_file(Nested + "/Model_3_right_femur.off", dir.File("other.off"));
  cwtest::WriteText(dir.File("atlas.ctbl"),
    "# Color table file\n# 3 values\n"
    "0 Background 0 0 0 0\n"
    "31 anterior_cruciate_ligament 255 255 255 255\n"
    "96 tibia 196 188 177 255\n");
  cw::Diagnostics diag;
  auto model = cw::ReadModel(dir.Path.string(), &diag);
  ASSERT_EQ(cw::GetNumberOfParts(model), 3u);
  EXPECT_EQ(Joined(diag).find("atlas.ctbl"), std::string::npos) << Joined(diag);
  const int acl = cw::FindPart(model, "Model_31_anterior_cruciate");
  const int tibia = cw::FindPart(model, "Model_96_tibia");
  const int other = cw::FindPart(model, "other");
  ASSERT_GE(acl, 0);
  ASSERT_GE(tibia, 0);
  ASSERT_GE(other, 0);
  EXPECT_EQ(cw::PartDisplayName(model, acl), "anterior cruciate ligament"); // the table's name
  ExpectColor(model, acl, 255, 255, 255);
  ExpectColor(model, tibia, 196, 188, 177);
  double rgb[3];
  EXPECT_FALSE(cw::GetPartColor(model, other, rgb));
  EXPECT_EQ(cw::PartDisplayName(model, other), "other");

  cwtest::WriteText(dir.File("atlas.ctbl"), "31 acl 255 255\n");
  EXPECT_NE(ReadError(dir.Path.string())
              .find("atlas.ctbl: line 1: '31 acl 255 255' is not a "
                    "colour table entry"),
    std::string::npos)
    << ReadError(dir.Path.string());
  cwtest::WriteText(dir.File("atlas.ctbl"), "# x\n31 acl 255 256 0 255\n");
  EXPECT_NE(
    ReadError(dir.Path.string()).find("line 2: colour component 256 of 'acl'"), std::string::npos)
    << ReadError(dir.Path.string());
}

TEST(PartNames, Readable)
{
  EXPECT_EQ(
    cw::ReadablePartName("Model_31_anterior_cruciate_ligament"), "anterior cruciate ligament");
  EXPECT_EQ(cw::ReadablePartName("Model_9_infrapatellar_fat_body.vtk"), "infrapatellar fat body");
  EXPECT_EQ(cw::ReadablePartName("12_tibia"), "tibia");
  EXPECT_EQ(cw::ReadablePartName("crankShaft"), "crank shaft");
  EXPECT_EQ(cw::ReadablePartName("ACL_graft"), "ACL graft");
  EXPECT_EQ(cw::ReadablePartName("__femur__"), "femur");
  EXPECT_EQ(cw::ReadablePartName("Model_"), "Model");
  EXPECT_EQ(cw::ReadablePartName("___"), "___"); // nothing left: unchanged
  EXPECT_EQ(cw::ReadablePartName("part_3"), "part 3");
  // BodyParts3D: the FJ, BP and FMA ids before the name go.
  EXPECT_EQ(cw::ReadablePartName("FJ806_BP62274_FMA9710_Vomer.obj"), "Vomer");
  EXPECT_EQ(cw::ReadablePartName("FJ120_BP62458_FMA53647_Right nasal bone"), "Right nasal bone");
  EXPECT_EQ(cw::ReadablePartName("FMA_notes"), "FMA notes"); // no id: kept
}

TEST(PartNames, LookupExactReadableAmbiguous)
{
  auto mesh = [](double x)
  {
    vtkNew<vtkPoints> pts;
    pts->InsertNextPoint(x, 0, 0);
    pts->InsertNextPoint(x + 1, 0, 0);
    pts->InsertNextPoint(x, 1, 0);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    vtkNew<vtkCellArray> tris;
    const vtkIdType t[3] = { 0, 1, 2 };
    tris->InsertNextCell(3, t);
    pd->SetPolys(tris);
    return pd;
  };
  std::vector<cw::RawPart> raw(4);
  raw[0].Name = "Model_31_anterior_cruciate_ligament";
  raw[1].Name = "Model_12_vastus_lateralis_muscle";
  raw[1].DisplayName = "Vastus lateralis";
  raw[2].Name = "left/tibia";
  raw[2].DisplayName = "Tibia";
  raw[2].Groups = { "Left" };
  raw[3].Name = "right/tibia";
  raw[3].DisplayName = "tibia";
  raw[3].Groups = { "Right" };
  for (int i = 0; i < 4; ++i)
  {
    raw[i].Mesh = mesh(i);
  }
  auto model = cw::BuildModel(raw);
  using V = std::vector<int>;
  // Exact identifier.
  EXPECT_EQ(cw::FindParts(model, "Model_31_anterior_cruciate_ligament"), V{ 0 });
  EXPECT_EQ(cw::FindParts(model, "left/tibia"), V{ 2 });
  // Readable name of a part without a stored one, any case.
  EXPECT_EQ(cw::FindParts(model, "Anterior Cruciate LIGAMENT"), V{ 0 });
  // Stored display name, any case; the readable form of the identifier is not a second name.
  EXPECT_EQ(cw::FindParts(model, "vastus LATERALIS"), V{ 1 });
  EXPECT_EQ(cw::FindParts(model, "vastus lateralis muscle"), V{});
  // Ambiguous: both tibias.
  EXPECT_EQ(cw::FindParts(model, "TIBIA"), (V{ 2, 3 }));
  EXPECT_EQ(cw::FindParts(model, "femur"), V{});
  EXPECT_EQ(cw::PartDisplayName(model, 0), "anterior cruciate ligament");
  EXPECT_EQ(cw::PartDisplayName(model, 1), "Vastus lateralis");
  EXPECT_EQ(cw::PartDisplayName(model, 9), "");
  EXPECT_EQ(cw::GroupParts(model, cw::FindGroups(model, "left").at(0)), V{ 2 });
  EXPECT_TRUE(cw::FindGroups(model, "Middle").empty());
  EXPECT_EQ(cw::GroupLabels(model), (std::vector<std::string>{ "Left", "Right" }));
}
