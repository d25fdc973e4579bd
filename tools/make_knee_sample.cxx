// Builds resources/knee-sample/ from the SPL knee atlas: the structures around the knee joint,
// decimated (vtkQuadricDecimation) to a size that ships with the project, written as a 3D
// Slicer scene (.mrml) with VTP models, keeping the atlas's names, colours and hierarchy.
//
//   make_knee_sample ATLAS.mrml OUTDIR [TRIANGLES_PER_PART]
//
// Run once by a developer; the output is committed with the atlas's license notice.
#include "cwModelReader.h"
#include "cwModelWriter.h"

#include <vtkCleanPolyData.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricDecimation.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::cerr << "usage: make_knee_sample ATLAS.mrml OUTDIR [TRIANGLES_PER_PART]\n";
    return 2;
  }
  const std::string outDir = argv[2];
  const double perPart = argc > 3 ? std::stod(argv[3]) : 4000;
  const std::set<std::string> keep = { "Model_96_tibia", "Model_97_fibula", "Model_98_patella",
    "Model_83_femoral_cartilage", "Model_84_lateral_tibial_cartilage",
    "Model_85_medial_tibial_cartilage", "Model_86_patellar_cartilage", "Model_81_lateral_meniscus",
    "Model_82_medial_meniscus", "Model_31_anterior_cruciate_ligament",
    "Model_32_posterior_cruciate_ligament", "Model_33_fibular_collateral_ligament",
    "Model_34_tibial_collateral_ligament", "Model_35_patellar_ligament",
    "Model_71_popliteal_artery", "Model_72_popliteal_vein", "Model_9_infrapatellar_fat_body",
    "Model_22_popliteus_muscle" };
  try
  {
    cw::Diagnostics diag;
    auto atlas = cw::ReadModel(argv[1], &diag);
    fs::create_directories(fs::path(outDir) / "Data");
    std::ostringstream nodes, hier;
    std::map<std::string, int> groupIds;
    int n = 0, total = 0;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(atlas); ++i)
    {
      const std::string name = cw::GetPartName(atlas, i);
      if (!keep.count(name))
      {
        continue;
      }
      ++n;
      vtkPolyData* mesh = cw::GetPartMesh(atlas, i);
      // Merge coincident points first: the atlas's strips duplicate vertices, which the
      // decimation would otherwise treat as boundaries and open up.
      vtkNew<vtkCleanPolyData> clean;
      clean->SetInputData(mesh);
      clean->PointMergingOn();
      clean->SetTolerance(0.0);
      vtkNew<vtkQuadricDecimation> decimate;
      decimate->SetInputConnection(clean->GetOutputPort());
      const double tris = static_cast<double>(mesh->GetNumberOfPolys());
      decimate->SetTargetReduction(tris > perPart ? 1.0 - perPart / tris : 0.0);
      decimate->VolumePreservationOn();
      vtkNew<vtkPolyDataNormals> normals;
      normals->SetInputConnection(decimate->GetOutputPort());
      normals->SplittingOff();
      normals->ComputePointNormalsOn();
      normals->Update();
      vtkPolyData* out = normals->GetOutput();
      out->GetFieldData()->Initialize();
      total += static_cast<int>(out->GetNumberOfPolys());
      cw::WritePartMesh(out, (fs::path(outDir) / "Data" / (name + ".vtp")).string());

      double rgb[3] = { 0.8, 0.8, 0.8 };
      cw::GetPartColor(atlas, i, rgb);
      const auto groups = cw::GetPartGroups(atlas, i);
      const std::string group = groups.empty() ? "Other" : groups.back();
      if (!groupIds.count(group))
      {
        int gid = 1000 + static_cast<int>(groupIds.size());
        groupIds[group] = gid;
        hier << " <ModelHierarchy id=\"vtkMRMLModelHierarchyNode" << gid << "\" name=\"" << group
             << "\" expanded=\"true\"></ModelHierarchy>\n";
      }
      nodes << " <Model id=\"vtkMRMLModelNode" << n << "\" name=\"" << name
            << "\" displayNodeRef=\"vtkMRMLModelDisplayNode" << n
            << "\" storageNodeRef=\"vtkMRMLModelStorageNode" << n << "\"></Model>\n"
            << " <ModelStorage id=\"vtkMRMLModelStorageNode" << n << "\" name=\"" << name
            << "\" fileName=\"Data/" << name << ".vtp\"></ModelStorage>\n"
            << " <ModelDisplay id=\"vtkMRMLModelDisplayNode" << n << "\" name=\"" << name
            << "\" color=\"" << rgb[0] << " " << rgb[1] << " " << rgb[2]
            << "\" visibility=\"true\"></ModelDisplay>\n"
            << " <ModelHierarchy id=\"vtkMRMLModelHierarchyNode" << n
            << "\" parentNodeRef=\"vtkMRMLModelHierarchyNode" << groupIds[group]
            << "\" associatedNodeRef=\"vtkMRMLModelNode" << n << "\"></ModelHierarchy>\n";
    }
    std::ofstream mrml(fs::path(outDir) / "knee-sample.mrml");
    mrml << "<MRML version=\"Slicer4.4.0\" userTags=\"\">\n"
         << hier.str() << nodes.str() << "</MRML>\n";
    std::cout << n << " parts, " << total << " triangles -> " << outDir << "\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "make_knee_sample: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
