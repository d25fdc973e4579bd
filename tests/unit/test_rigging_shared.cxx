// Rigging real models (shared-data suite, skipped loudly without ../shared/data): the whole
// SPL knee atlas (47 parts, 2.13M triangles) and the 115-part two-cylinder engine rig without
// error, their rig files validate, and the knee atlas' automatic typing agrees with an
// anatomical labelling (below) for at least 90% of its parts.
#include "cwModelReader.h"
#include "cwRig.h"
#include "cwRigModel.h"

#include "cwTestUtil.h"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace
{

/// The anatomical labelling, written from anatomy (not from the classifier's output):
///  - muscles, tendons, ligaments, nerves and vessels are long, narrow structures cut
///    transversely or along their length: long_tube (the rule; the collateral and
///    patellar ligaments are long bands, the cruciate ligaments short cords);
///  - the iliotibial tract is fascia (the thickened lateral part of the fascia lata, a broad
///    sheet), here a 29 x 29 mm piece of it: shell;
///  - the menisci are C-shaped wedges around the tibial plateau, cut radially about their
///    centre: short_tube (a short, radially symmetric "tube");
///  - articular cartilage is a thin layer over a bone end: shell;
///  - tibia and fibula are long bones, but this atlas holds only their proximal ends (the tibial
///    plateau, 80 x 58 x 46 mm, wider than tall; the fibular head, 29 x 27 x 33 mm), which an
///    illustrator cuts with object-aligned boxes: box; the patella (a thick, rounded
///    triangular block) and the infrapatellar fat body (an irregular pad filling the space
///    behind the patellar ligament): box.
const std::map<std::string, cw::PartType>& KneeAnatomy()
{
  using T = cw::PartType;
  static const std::map<std::string, cw::PartType> table = {
    { "Model_12_vastus_lateralis_muscle", T::LongTube },
    { "Model_13_vastus_medialis_muscle", T::LongTube },
    { "Model_15_biceps_femoris_muscle", T::LongTube },
    { "Model_16_semimembranosus_muscle", T::LongTube },
    { "Model_17_semitendinosus_muscle", T::LongTube },
    { "Model_18_gracilis_muscle", T::LongTube },
    { "Model_19_sartorius_muscle", T::LongTube },
    { "Model_20_medial_head_gastrocnemius_muscle", T::LongTube },
    { "Model_21_lateral_head_gastrocnemius_muscle", T::LongTube },
    { "Model_22_popliteus_muscle", T::LongTube },
    { "Model_23_soleus_muscle", T::LongTube },
    { "Model_24_tibialis_anterior_muscle", T::LongTube },
    { "Model_25_extensor_digitorum_longus_muscle", T::LongTube },
    { "Model_26_peroneus_longus_muscle", T::LongTube },
    { "Model_31_anterior_cruciate_ligament", T::LongTube },
    { "Model_32_posterior_cruciate_ligament", T::LongTube },
    { "Model_33_fibular_collateral_ligament", T::LongTube },
    { "Model_34_tibial_collateral_ligament", T::LongTube },
    { "Model_35_patellar_ligament", T::LongTube },
    { "Model_41_adductor_magnus_tendon", T::LongTube },
    { "Model_42_biceps_femoris_tendon", T::LongTube },
    { "Model_43_iliotibial_tract", T::Shell },
    { "Model_44_popliteus_tendon", T::LongTube },
    { "Model_46_soleus_tendon", T::LongTube },
    { "Model_47_semitendinosus_tendon", T::LongTube },
    { "Model_48_gracilis_tendon", T::LongTube },
    { "Model_61_peroneus_nerve", T::LongTube },
    { "Model_62_tibialis_nerve", T::LongTube },
    { "Model_63_muscular_branches_tibialis_nerve", T::LongTube },
    { "Model_64_medial_sural_cutaneous_nerve", T::LongTube },
    { "Model_71_popliteal_artery", T::LongTube },
    { "Model_72_popliteal_vein", T::LongTube },
    { "Model_73_superior_medial_genicular_artery", T::LongTube },
    { "Model_74_superior_lateral_genicular_artery", T::LongTube },
    { "Model_75_middle_genicular_artery", T::LongTube },
    { "Model_77_great_saphenous_vein", T::LongTube },
    { "Model_78_small_saphenous_vein", T::LongTube },
    { "Model_81_lateral_meniscus", T::ShortTube },
    { "Model_82_medial_meniscus", T::ShortTube },
    { "Model_83_femoral_cartilage", T::Shell },
    { "Model_84_lateral_tibial_cartilage", T::Shell },
    { "Model_85_medial_tibial_cartilage", T::Shell },
    { "Model_86_patellar_cartilage", T::Shell },
    { "Model_96_tibia", T::Box },
    { "Model_97_fibula", T::Box },
    { "Model_98_patella", T::Box },
    { "Model_9_infrapatellar_fat_body", T::Box },
  };
  return table;
}

/// Every mapping is geometrically sound: unit, orthogonal frames; axis points within the
/// part's (slightly grown) bounds; positive cylinders whose base centre lies within a radius
/// of those bounds.
void ExpectSoundMappings(vtkPartitionedDataSetCollection* model, const cw::Rig& rig)
{
  ASSERT_EQ(rig.Parts.size(), cw::GetNumberOfParts(model));
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    const cw::RigPart& p = rig.Parts[i];
    EXPECT_EQ(p.Name, cw::GetPartName(model, i));
    EXPECT_GE(p.Confidence, 0.25) << p.Name;
    EXPECT_LE(p.Confidence, 1.0) << p.Name;
    double b[6];
    cw::GetPartMesh(model, i)->GetBounds(b);
    const double grow = 0.05 *
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
    auto inside = [&](const cw::Vec3& q, double margin = 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (q[k] < b[2 * k] - grow - margin || q[k] > b[2 * k + 1] + grow + margin)
        {
          return false;
        }
      }
      return true;
    };
    if (p.Type == cw::PartType::LongTube)
    {
      ASSERT_GE(p.Tube.Points.size(), 2u) << p.Name;
      for (size_t k = 0; k < p.Tube.Points.size(); ++k)
      {
        EXPECT_TRUE(inside(p.Tube.Points[k])) << p.Name << " axis point " << k;
        const auto& t = p.Tube.Tangents[k];
        const auto& n = p.Tube.Normals[k];
        EXPECT_NEAR(t[0] * n[0] + t[1] * n[1] + t[2] * n[2], 0.0, 1e-6) << p.Name;
      }
    }
    else if (p.Type == cw::PartType::ShortTube)
    {
      EXPECT_GT(p.Cylinder.Radius, 0) << p.Name;
      EXPECT_GT(p.Cylinder.Length, 0) << p.Name;
      // The origin is the centre of the cylinder's base, on its axis, and the axis need not
      // pass through the part's bounds: the axis of a C or of a partial ring runs through its
      // empty centre, and the base of a tilted axis lies beside a slab (the engine's body_8,
      // 23 mm outside its bounds, radius 92 mm). The origin is the foot on the axis of the
      // part's lowest point, which lies on or within the fitted cylinder: so the origin is
      // within a radius of the part's bounds.
      EXPECT_TRUE(inside(p.Cylinder.Origin, p.Cylinder.Radius))
        << p.Name << " origin " << p.Cylinder.Origin[0] << " " << p.Cylinder.Origin[1] << " "
        << p.Cylinder.Origin[2] << " bounds " << b[0] << " " << b[1] << " " << b[2] << " " << b[3]
        << " " << b[4] << " " << b[5] << " direction " << p.Cylinder.Direction[0] << " "
        << p.Cylinder.Direction[1] << " " << p.Cylinder.Direction[2] << " radius "
        << p.Cylinder.Radius << " length " << p.Cylinder.Length;
    }
    else if (p.Type == cw::PartType::Box)
    {
      EXPECT_TRUE(p.HasFrame) << p.Name;
      EXPECT_TRUE(inside(p.Frame.Origin)) << p.Name;
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_LE(p.Frame.ExtentMin[k], p.Frame.ExtentMax[k]) << p.Name;
      }
    }
  }
}

/// Writes the rig and reads it back through the validating loader.
void ExpectRigFileValid(const cw::Rig& rig)
{
  cwtest::TempDir dir;
  const std::string path = dir.File("rig.json");
  cw::WriteRig(rig, path);
  const cw::Rig back = cw::ReadRig(path);
  ASSERT_EQ(back.Parts.size(), rig.Parts.size());
  for (size_t i = 0; i < rig.Parts.size(); ++i)
  {
    EXPECT_EQ(back.Parts[i].Type, rig.Parts[i].Type);
  }
}

std::map<cw::PartType, int> CountTypes(const cw::Rig& rig)
{
  std::map<cw::PartType, int> count;
  for (const auto& p : rig.Parts)
  {
    ++count[p.Type];
  }
  return count;
}

/// Every number rigging computed for a part, bit for bit: the rig part (whatever its type)
/// and the measures it was typed by.
std::vector<double> RiggingNumbers(const cw::RigPart& p, const cw::PartRigging& r)
{
  std::vector<double> v = { static_cast<double>(p.Type), p.Confidence };
  auto add = [&v](const cw::Vec3& x) { v.insert(v.end(), x.begin(), x.end()); };
  add(p.Frame.Origin);
  for (const auto& axis : p.Frame.Axes)
  {
    add(axis);
  }
  add(p.Frame.ExtentMin);
  add(p.Frame.ExtentMax);
  for (size_t k = 0; k < p.Tube.Points.size(); ++k)
  {
    add(p.Tube.Points[k]);
    add(p.Tube.Normals[k]);
  }
  v.insert(v.end(), p.Tube.Radii.begin(), p.Tube.Radii.end());
  add(p.Cylinder.Origin);
  add(p.Cylinder.Direction);
  v.insert(v.end(), { p.Cylinder.Radius, p.Cylinder.Length });
  const cw::ShapeMeasures& m = r.Measures;
  v.insert(v.end(),
    { m.Area, m.Volume, m.Thickness, m.CrossSectionAspect, m.Slenderness, m.CurveClosure,
      m.CurvePlanarity, m.CylinderResidual, m.CylinderSideFraction, m.CylinderAspect,
      m.CylinderCoverage, m.Solidity, m.Elongation, m.Flatness, m.BoxFaces });
  return v;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace

TEST(RiggingShared, KneeAtlasTypingAgreesWithAnatomy)
{
  CW_REQUIRE_SHARED(dir, "knee-atlas/Data");
  auto model = cw::ReadModel(dir);
  ASSERT_EQ(cw::GetNumberOfParts(model), 47u);
  std::vector<cw::PartRigging> details;
  const cw::Rig rig = cw::RigModel(model, dir, {}, &details);
  ExpectSoundMappings(model, rig);
  ExpectRigFileValid(rig);

  int agree = 0;
  std::string disagreements;
  for (size_t i = 0; i < rig.Parts.size(); ++i)
  {
    const auto& p = rig.Parts[i];
    const auto it = KneeAnatomy().find(p.Name);
    ASSERT_NE(it, KneeAnatomy().end()) << p.Name << " is not in the anatomical table";
    std::cout << "[ typing   ] " << p.Name << ": " << cw::PartTypeName(p.Type) << " ("
              << p.Confidence << "), anatomy " << cw::PartTypeName(it->second) << "; "
              << cw::DescribeMeasures(details[i].Measures) << "\n";
    if (p.Type == it->second)
    {
      ++agree;
    }
    else
    {
      disagreements += "  " + p.Name + ": " + cw::PartTypeName(p.Type) + " (anatomy " +
        cw::PartTypeName(it->second) + ")\n";
    }
  }
  const double agreement = static_cast<double>(agree) / rig.Parts.size();
  std::cout << "[ figures  ] knee atlas typing agrees with anatomy for " << agree << " of "
            << rig.Parts.size() << " parts (" << 100 * agreement << "%); disagreements:\n"
            << disagreements;
  EXPECT_GE(agreement, 0.9) << disagreements;
}

TEST(RiggingShared, KneeAtlasUserTypesOverride)
{
  CW_REQUIRE_SHARED(dir, "knee-atlas/Data");
  auto model = cw::ReadModel(dir);
  cw::RigModelOptions options;
  options.Types["Model_98_patella"] = cw::PartType::ShortTube;
  options.Types["Model_9_infrapatellar_fat_body"] = cw::PartType::Shell;
  const cw::Rig rig = cw::RigModel(model, dir, options);
  const auto& patella = rig.Parts[cw::FindPart(model, "Model_98_patella")];
  EXPECT_EQ(patella.Type, cw::PartType::ShortTube);
  EXPECT_FALSE(patella.Auto);
  EXPECT_GT(patella.Cylinder.Radius, 5.0); // the patella is ~4 cm across
  EXPECT_EQ(
    rig.Parts[cw::FindPart(model, "Model_9_infrapatellar_fat_body")].Type, cw::PartType::Shell);
}

TEST(RiggingShared, EngineRigsWithoutError)
{
  const std::string path =
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "SKIPPED: " << path << " is absent (install assimp-testmodels)";
  }
  auto model = cw::ReadModel(path);
  ASSERT_EQ(cw::GetNumberOfParts(model), 115u);
  const cw::Rig rig = cw::RigModel(model, path);
  ExpectSoundMappings(model, rig);
  ExpectRigFileValid(rig);
  const auto count = CountTypes(rig);
  std::cout << "[ figures  ] engine: ";
  for (const auto& c : count)
  {
    std::cout << c.second << " " << cw::PartTypeName(c.first) << "  ";
  }
  std::cout << "\n";
  // Rigging does not depend on where a part is: the engine's repeated parts (the same
  // triangle count and area, placed elsewhere) must get the same type.
  std::map<std::pair<vtkIdType, long long>, cw::PartType> seen;
  int repeated = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(model, i);
    const cw::TriangleMesh tm = cw::ToTriangleMesh(mesh);
    double area = 0;
    for (const auto& t : tm.Triangles)
    {
      area +=
        0.5 * (tm.Points[t[1]] - tm.Points[t[0]]).cross(tm.Points[t[2]] - tm.Points[t[0]]).norm();
    }
    const auto key = std::make_pair(mesh->GetNumberOfPolys(), std::llround(area * 100));
    const auto it = seen.find(key);
    if (it == seen.end())
    {
      seen[key] = rig.Parts[i].Type;
    }
    else
    {
      ++repeated;
      EXPECT_EQ(cw::PartTypeName(rig.Parts[i].Type), std::string(cw::PartTypeName(it->second)))
        << rig.Parts[i].Name << " is typed unlike an identical part";
    }
  }
  std::cout << "[ figures  ] engine: " << repeated << " parts repeat an earlier one\n";
  EXPECT_GT(repeated, 20);
}

// Rigging is a function of the model alone: not of where the allocator puts things. CGAL's
// convex_hull_3 orders its work by vertex address (a std::map keyed by handles), so the
// hull's triangulation once followed the heap, and with it the hull samples, the cylinder
// fits and some parts' types (the engine gave 21 or 22 short tubes depending on the process
// environment). The engine is rigged twice, the second time with the heap fragmented by
// blocks of many sizes, and every number must agree bit for bit.
TEST(RiggingShared, EngineRiggingDoesNotDependOnTheHeap)
{
  const std::string path =
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (!std::filesystem::exists(path))
  {
    GTEST_SKIP() << "SKIPPED: " << path << " is absent (install assimp-testmodels)";
  }
  auto model = cw::ReadModel(path);
  std::vector<cw::PartRigging> first, second;
  const cw::Rig a = cw::RigModel(model, path, {}, &first);

  std::vector<std::unique_ptr<char[]>> junk;
  for (int i = 0; i < 2000; ++i)
  {
    const size_t size = 16 + (static_cast<size_t>(i) * 7919) % 40000;
    junk.emplace_back(new char[size]);
    junk.back()[0] = static_cast<char>(i);
  }
  for (size_t i = 0; i < junk.size(); i += 2)
  {
    junk[i].reset(); // holes of every size, so the next run's blocks land elsewhere
  }
  const cw::Rig b = cw::RigModel(model, path, {}, &second);

  ASSERT_EQ(a.Parts.size(), b.Parts.size());
  int differing = 0;
  for (size_t i = 0; i < a.Parts.size(); ++i)
  {
    const bool same =
      SameBits(RiggingNumbers(a.Parts[i], first[i]), RiggingNumbers(b.Parts[i], second[i]));
    differing += same ? 0 : 1;
    EXPECT_TRUE(same) << a.Parts[i].Name << " was rigged differently the second time ("
                      << cw::PartTypeName(a.Parts[i].Type) << ", then "
                      << cw::PartTypeName(b.Parts[i].Type) << ")";
  }
  EXPECT_EQ(differing, 0);
  EXPECT_TRUE(cw::RigToJson(a) == cw::RigToJson(b)); // (no EXPECT_EQ: its diff of two rigs is slow)
}
