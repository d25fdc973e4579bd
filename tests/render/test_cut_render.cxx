// Image regression tests of cuts (Li et al. 2007, section 5.1, Fig. 13 and 15): the engine
// with a transverse tube cut through a cylinder and a box cut through the crankcase, the knee
// sample with a box cut through the tibia and a freeform window through the infrapatellar fat
// body, cut surfaces coloured (illustrative style); and
// the interactive and exact paths giving the same picture of a sphere cut by a box and a
// cylinder cut by a wedge. Fixed cameras, 400x300, no multisampling.
#include "cwAutomaticWindow.h"
#include "cwCamera.h"
#include "cwCutModel.h"
#include "cwDisplay.h"
#include "cwIllustrationRenderer.h"
#include "cwImageCompare.h"
#include "cwInteractiveCut.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwRigModel.h"
#include "cwWindowCut.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataDisplayAttributes.h>
#include <vtkCompositePolyDataMapper2.h>
#include <vtkCylinderSource.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

namespace
{

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/cut";

void ExpectMatchesBaseline(vtkImageData* image, const std::string& name)
{
  cw::ImageComparison r = cw::CompareWithBaseline(image, CUTAWAY_BASELINES, name, OutputDir, 0.15);
  EXPECT_TRUE(r.Passed) << r.Message;
}

/// Fraction of pixels whose colour differs by more than tolerance (0..255) in some channel.
double ChangedFraction(vtkImageData* a, vtkImageData* b, int tolerance)
{
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  const int na = a->GetNumberOfScalarComponents(), nb = b->GetNumberOfScalarComponents();
  int d[3];
  a->GetDimensions(d);
  const long n = long(d[0]) * d[1];
  long changed = 0;
  for (long i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(pa[i * na + c]) - int(pb[i * nb + c])) > tolerance)
      {
        ++changed;
        break;
      }
    }
  }
  return double(changed) / n;
}

/// Cap cells of a part of a cut model.
vtkIdType CapCells(vtkPartitionedDataSetCollection* model, const std::string& part)
{
  vtkPolyData* mesh = cw::GetPartMesh(model, cw::FindPart(model, part));
  vtkDataArray* flags = mesh ? mesh->GetCellData()->GetArray("cut_surface") : nullptr;
  vtkIdType caps = 0;
  for (vtkIdType c = 0; flags && c < flags->GetNumberOfTuples(); ++c)
  {
    caps += flags->GetTuple1(c) == 1;
  }
  return caps;
}

cw::RenderOptions Options(const cw::CameraParameters& camera, double azimuth, double elevation)
{
  cw::RenderOptions o;
  o.Width = 400;
  o.Height = 300;
  o.Camera = camera;
  o.Azimuth = azimuth;
  o.Elevation = elevation;
  return o;
}

cw::IllustrationStyle Illustrative()
{
  cw::IllustrationStyle style;
  cw::StyleFromName("illustrative", style);
  return style;
}

cw::CutRequest Cut(const std::string& part, std::vector<double> r)
{
  cw::CutRequest cut;
  cut.Part = part;
  cut.Range.U0 = r[0];
  cut.Range.U1 = r[1];
  if (r.size() == 6)
  {
    cut.HasVW = true;
    cut.Range.V0 = r[2];
    cut.Range.V1 = r[3];
    cut.Range.W0 = r[4];
    cut.Range.W1 = r[5];
  }
  return cut;
}

TEST(CutRender, EngineTubeCutThroughACylinderAndBoxCutThroughTheCrankcase)
{
  const std::string path =
    std::string(CUTAWAY_ASSIMP_MODELS) + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  auto engine = cw::ReadModel(path);
  // body_2: the right cylinder (fins and bore), typed as a short tube; body_1: the crankcase.
  cw::RigModelOptions rigging;
  rigging.Types["body_2"] = cw::PartType::ShortTube;
  rigging.Types["body_1"] = cw::PartType::Box;
  const cw::Rig rig = cw::RigModel(engine, path, rigging);
  cw::CutModelOptions options;
  options.Interactive = true; // the CAD parts self-intersect: the exact path would fall back
  const cw::CutModelResult cut = cw::CutModel(
    engine, rig, { Cut("body_2", { 0.3, 0.7 }), Cut("body_1", { 0.5, 1, 0, 1, 0.5, 1 }) }, options);
  EXPECT_GT(CapCells(cut.Model, "body_2"), 0);
  EXPECT_GT(CapCells(cut.Model, "body_1"), 0);
  EXPECT_TRUE(cut.Removed.empty());
  // The default view, closer, centred between the crankcase and the cut cylinder.
  cw::CameraParameters camera = cw::DefaultCamera(engine);
  const std::array<double, 3> focal{ { 70, -30, 0 } };
  for (int k = 0; k < 3; ++k)
  {
    camera.Position[k] = focal[k] + 0.55 * (camera.Position[k] - camera.FocalPoint[k]);
  }
  camera.FocalPoint = focal;
  const cw::RenderOptions view = Options(camera, 30, 25);
  auto image = cw::RenderIllustration(cut.Model, view, Illustrative());
  auto uncut = cw::RenderIllustration(engine, view, Illustrative());
  const double changed = ChangedFraction(image, uncut, 12);
  std::printf("engine cut: %.1f%% of the pixels changed\n", 100 * changed);
  EXPECT_GT(changed, 0.02);
  ExpectMatchesBaseline(image, "cut-engine-tube-box");
}

TEST(CutRender, KneeBoxCutThroughTheTibia)
{
  auto knee = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  const cw::Rig rig = cw::RigModel(knee, "knee-sample", {});
  // Exact path (the tibia and fibula are clean enough): the lateral half of the tibia and
  // the whole fibula away.
  const cw::CutModelResult cut = cw::CutModel(
    knee, rig, { Cut("Model_96_tibia", { 0.5, 1 }), Cut("Model_97_fibula", { 0, 1 }) });
  EXPECT_GT(CapCells(cut.Model, "Model_96_tibia"), 0);
  EXPECT_EQ(cut.Removed, std::vector<std::string>{ "Model_97_fibula" });
  cw::CameraParameters cam; // test_render's anterior view, turned to the lateral side
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -5, 380, 0 };
  cam.ViewUp = { 0, 0, 1 };
  auto image = cw::RenderIllustration(cut.Model, Options(cam, -90, 10), Illustrative());
  ExpectMatchesBaseline(image, "cut-knee-tibia");
}

TEST(CutRender, ACutModelRendersWholeInVtksCompositeMapper)
{
  // Three balls with point normals (vtkSphereSource's), the middle one cut in half: drawn by
  // one vtkCompositePolyDataMapper2 (how ParaView and a VTK pipeline draw a whole model), the
  // cut ball is there, as much of it as drawn alone. VTK 9.1 leaves out a block whose active
  // normals are cell normals among blocks with point normals (issue 20's black cap in
  // ParaView).
  std::vector<cw::RawPart> parts;
  for (int i = 0; i < 3; ++i)
  {
    vtkNew<vtkSphereSource> ball;
    ball->SetCenter(3.0 * i, 0, 0);
    ball->SetRadius(1.2);
    ball->SetThetaResolution(48);
    ball->SetPhiResolution(24);
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputConnection(ball->GetOutputPort());
    tri->Update();
    cw::RawPart p;
    p.Name = "ball " + std::to_string(i);
    p.Mesh = tri->GetOutput();
    parts.push_back(p);
  }
  auto model = cw::BuildModel(parts);
  const cw::Rig rig = cw::RigModel(model, "balls", {});
  cw::CutModelOptions interactive;
  interactive.Interactive = true;
  const cw::CutModelResult cut =
    cw::CutModel(model, rig, { Cut("ball 1", { 0.5, 1 }) }, interactive);
  ASSERT_GT(CapCells(cut.Model, "ball 1"), 0);
  vtkPolyData* cutBall = cw::GetPartMesh(cut.Model, 1);
  ASSERT_NE(cutBall, nullptr);
  EXPECT_NE(cutBall->GetCellData()->GetArray("Normals"), nullptr); // kept, as an array
  ASSERT_NE(cw::GetPartMesh(cut.Model, 0)->GetPointData()->GetNormals(), nullptr);

  // Red pixels of the cut ball, drawn with the others by one composite mapper or alone.
  auto redPixels = [&](bool all)
  {
    vtkNew<vtkMultiBlockDataSet> blocks;
    for (unsigned int i = 0; i < 3; ++i)
    {
      blocks->SetBlock(i, all || i == 1 ? cw::GetPartMesh(cut.Model, i) : nullptr);
    }
    vtkNew<vtkCompositePolyDataMapper2> mapper;
    mapper->SetInputDataObject(blocks);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkCompositeDataDisplayAttributes> attributes;
    mapper->SetCompositeDataDisplayAttributes(attributes);
    mapper->SetBlockColor(2, 1.0, 0.0, 0.0); // flat index 2: the second block
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.8, 0.8, 0.8);
    vtkNew<vtkRenderer> renderer;
    renderer->AddActor(actor);
    renderer->SetBackground(0, 0, 0);
    renderer->GetActiveCamera()->SetFocalPoint(3, 0, 0);
    renderer->GetActiveCamera()->SetPosition(3, -14, 0);
    renderer->GetActiveCamera()->SetViewUp(0, 0, 1);
    renderer->ResetCameraClippingRange();
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(300, 120);
    window->AddRenderer(renderer);
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->Update();
    vtkImageData* image = grab->GetOutput();
    const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
    const int comps = image->GetNumberOfScalarComponents();
    long red = 0;
    for (long i = 0; i < 300L * 120; ++i)
    {
      red += px[i * comps] > 40 && px[i * comps] > 2 * px[i * comps + 1] + 10 ? 1 : 0;
    }
    return red;
  };
  const long alone = redPixels(false), together = redPixels(true);
  std::printf("cut ball: %ld red pixels alone, %ld among the others\n", alone, together);
  EXPECT_GT(alone, 500);
  EXPECT_GT(together, 0.9 * alone);
}

TEST(CutRender, KneeWindowCutThroughTheInfrapatellarFatBody)
{
  auto knee = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  const cw::Rig rig = cw::RigModel(knee, "knee-sample", {});
  const std::string name = "Model_9_infrapatellar_fat_body";
  const cw::RigPart* shell = nullptr;
  for (const cw::RigPart& p : rig.Parts)
  {
    shell = p.Name == name ? &p : shell;
  }
  ASSERT_NE(shell, nullptr);
  ASSERT_TRUE(shell->HasFrame);
  // The bounding curve: a circle of radius 12 mm, 20 mm off the part's centre (beside the
  // patellar ligament), in the plane of its two largest principal axes; the window is lifted
  // onto the surface facing along the third.
  const cw::RigBoxFrame& f = shell->Frame;
  Eigen::Vector3d center(f.Origin[0], f.Origin[1], f.Origin[2]), a0, a1;
  for (int k = 0; k < 3; ++k)
  {
    center += 0.5 * (f.ExtentMin[k] + f.ExtentMax[k]) *
      Eigen::Vector3d(f.Axes[k][0], f.Axes[k][1], f.Axes[k][2]);
  }
  a0 = Eigen::Vector3d(f.Axes[0][0], f.Axes[0][1], f.Axes[0][2]);
  a1 = Eigen::Vector3d(f.Axes[1][0], f.Axes[1][1], f.Axes[1][2]);
  std::vector<Eigen::Vector3d> curve;
  for (int j = 0; j < 48; ++j)
  {
    const double t = 2 * M_PI * j / 48;
    curve.push_back(center + 20.0 * a0 + 12.0 * (std::cos(t) * a0 + std::sin(t) * a1));
  }
  const int index = cw::FindPart(knee, name);
  const cw::TriangleMesh part = cw::ToTriangleMesh(cw::GetPartMesh(knee, index));
  cw::FreeformWindowParameters parameters;
  parameters.Offset = f.ExtentMax[2] - f.ExtentMin[2]; // through the whole fat pad
  const cw::FreeformWindow window(part, curve, parameters);
  ASSERT_TRUE(window.IsValid());
  // The default (auto) erosion: sheets along the normals through the whole pad fold over, so
  // the planar erosion (issue 24).
  std::cout << "[ figures  ] fat body window: surface sheets fold " << window.SurfaceFold() << "\n";
  EXPECT_EQ(window.Mode(), cw::FreeformWindowParameters::Planar);
  EXPECT_GT(window.SurfaceFold(), parameters.FoldLimit);
  const cw::CuttingVolume volume = window.Volume(0.2);
  ASSERT_TRUE(volume.IsValid());
  // The part self-intersects (the exact path refuses it): the interactive path.
  const cw::CutResult cut = cw::CutPartInteractive(part, volume);
  ASSERT_TRUE(cut.Ok) << cut.Error;
  EXPECT_GT(cut.NumberOfCapTriangles, 0);
  vtkNew<vtkPoints> points;
  for (const auto& p : cut.Mesh.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> flags;
  flags->SetName("cut_surface");
  for (size_t i = 0; i < cut.Mesh.Triangles.size(); ++i)
  {
    const vtkIdType ids[3] = { cut.Mesh.Triangles[i][0], cut.Mesh.Triangles[i][1],
      cut.Mesh.Triangles[i][2] };
    polys->InsertNextCell(3, ids);
    flags->InsertNextValue(cut.CutSurface[i]);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetCellData()->AddArray(flags);
  mesh->GetFieldData()->PassData(cw::GetPartMesh(knee, index)->GetFieldData());
  auto cutKnee = vtkSmartPointer<vtkPartitionedDataSetCollection>::New();
  cutKnee->ShallowCopy(knee);
  vtkNew<vtkPartitionedDataSet> partitions;
  partitions->SetNumberOfPartitions(1);
  partitions->SetPartition(0, mesh);
  cutKnee->SetPartitionedDataSet(index, partitions);
  cw::CameraParameters cam; // test_render's anterior view
  cam.FocalPoint = { -5, -5, 0 };
  cam.Position = { -5, 380, 0 };
  cam.ViewUp = { 0, 0, 1 };
  auto image = cw::RenderIllustration(cutKnee, Options(cam, 25, 10), Illustrative());
  auto uncut = cw::RenderIllustration(knee, Options(cam, 25, 10), Illustrative());
  EXPECT_GT(ChangedFraction(image, uncut, 12), 0.005);
  ExpectMatchesBaseline(image, "cut-knee-window");
}

TEST(CutRender, KneeAutomaticWindowThroughTheInfrapatellarFatBody)
{
  // As `cutaway cut --window Model_9_infrapatellar_fat_body:auto:0.3 --window-offset 30
  // --interactive --camera anterolateral.camera.json`: the bounding curve from the view, eroded
  // by 0.3, lifted along the view, through the whole fat pad.
  auto knee = cw::ReadModel(std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml");
  const cw::CameraParameters cam =
    cw::ReadCamera(std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json");
  const std::string name = "Model_9_infrapatellar_fat_body";
  const int index = cw::FindPart(knee, name);
  ASSERT_GE(index, 0);
  cw::AutomaticWindowParameters found;
  found.Width = 400;
  found.Height = 300;
  const cw::AutomaticWindowResult curve = cw::AutomaticWindowCurve(knee, index, cam, found);
  ASSERT_TRUE(curve.Ok) << curve.Error;
  cw::FreeformWindowParameters parameters;
  parameters.Offset = 30.0;
  parameters.Direction = Eigen::Vector3d(cam.Position[0] - cam.FocalPoint[0],
    cam.Position[1] - cam.FocalPoint[1], cam.Position[2] - cam.FocalPoint[2]);
  const cw::FreeformWindow window(
    cw::ToTriangleMesh(cw::GetPartMesh(knee, index)), curve.Curve, parameters);
  ASSERT_TRUE(window.IsValid());
  // The default (auto) erosion takes the prism along the view through the pad (issue 24).
  std::cout << "[ figures  ] fat body automatic window: surface sheets fold "
            << window.SurfaceFold() << ", no deeper than the offset under " << window.Through()
            << "\n";
  EXPECT_EQ(window.Mode(), cw::FreeformWindowParameters::Planar);
  cw::CutRequest request;
  request.Part = name;
  request.Volume = std::make_shared<cw::CuttingVolume>(window.Volume(0.3));
  ASSERT_TRUE(request.Volume->IsValid());
  cw::CutModelOptions options;
  options.Interactive = true;
  const cw::CutModelResult cut = cw::CutModel(knee, cw::Rig{}, { request }, options);
  auto image = cw::RenderIllustration(cut.Model, Options(cam, 0, 0), Illustrative());
  auto uncut = cw::RenderIllustration(knee, Options(cam, 0, 0), Illustrative());
  EXPECT_GT(ChangedFraction(image, uncut, 12), 0.01);
  ExpectMatchesBaseline(image, "cut-knee-auto-window");
}

/// A closed sphere (box part) and a capped cylinder (short tube) with their mappings.
struct Shapes
{
  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  cw::Rig Rig;
};

Shapes MakeShapes()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  sphere->SetCenter(-1.3, 0, 0);
  sphere->Update();
  vtkNew<vtkCylinderSource> cylinder; // along y, centred at the origin
  cylinder->SetResolution(96);
  cylinder->SetHeight(2.0);
  vtkNew<vtkTransform> move;
  move->Translate(1.3, 0, 0);
  vtkNew<vtkTransformPolyDataFilter> moved;
  moved->SetInputConnection(cylinder->GetOutputPort());
  moved->SetTransform(move);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(moved->GetOutputPort());
  triangles->Update();
  std::vector<cw::RawPart> parts(2);
  parts[0].Name = "sphere";
  parts[0].Mesh = sphere->GetOutput();
  parts[0].HasColor = true;
  parts[0].Color = { 0.55, 0.65, 0.85 };
  parts[1].Name = "cylinder";
  parts[1].Mesh = triangles->GetOutput();
  parts[1].HasColor = true;
  parts[1].Color = { 0.6, 0.8, 0.6 };
  Shapes s;
  s.Model = cw::BuildModel(parts);
  cw::RigPart box;
  box.Name = "sphere";
  box.Type = cw::PartType::Box;
  box.HasFrame = true;
  box.Frame.Origin = { -1.3, 0, 0 };
  box.Frame.ExtentMin = { -0.5, -0.5, -0.5 };
  box.Frame.ExtentMax = { 0.5, 0.5, 0.5 };
  cw::RigPart tube;
  tube.Name = "cylinder";
  tube.Type = cw::PartType::ShortTube;
  tube.Cylinder.Origin = { 1.3, -1, 0 };
  tube.Cylinder.Direction = { 0, 1, 0 };
  tube.Cylinder.Radius = 0.5;
  tube.Cylinder.Length = 2.0;
  s.Rig.Parts = { box, tube };
  return s;
}

TEST(CutRender, InteractiveAndExactPathsGiveTheSamePicture)
{
  const Shapes shapes = MakeShapes();
  const std::vector<cw::CutRequest> cuts = { Cut("sphere", { 0.43, 1, 0.37, 1, 0.41, 1 }),
    Cut("cylinder", { 0.2, 0.8, 0.7, 0.95, 0, 1 }) };
  cw::CutModelOptions exact, interactive;
  interactive.Interactive = true;
  const cw::CutModelResult a = cw::CutModel(shapes.Model, shapes.Rig, cuts, exact);
  const cw::CutModelResult b = cw::CutModel(shapes.Model, shapes.Rig, cuts, interactive);
  EXPECT_TRUE(a.Warnings.empty()); // the exact path really ran
  cw::CameraParameters cam;
  cam.FocalPoint = { 0, 0, 0 };
  cam.Position = { 2.4, 2.6, 4.2 };
  cam.ViewUp = { 0, 1, 0 };
  const cw::RenderOptions view = Options(cam, 0, 0);
  auto imageA = cw::RenderIllustration(a.Model, view, Illustrative());
  auto imageB = cw::RenderIllustration(b.Model, view, Illustrative());
  // Up to tessellation: shading interpolated over different triangles differs by a few
  // levels; allow 1% of the pixels to differ by more than 24 of 255.
  const double changed = ChangedFraction(imageA, imageB, 24);
  std::printf("exact vs interactive: %.3f%% of the pixels differ by more than 24\n", 100 * changed);
  EXPECT_LT(changed, 0.01);
  // And the cut is visible at all: both differ from the uncut picture.
  auto uncut = cw::RenderIllustration(shapes.Model, view, Illustrative());
  EXPECT_GT(ChangedFraction(imageA, uncut, 24), 0.01);
  ExpectMatchesBaseline(imageA, "cut-shapes-exact");
}

} // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_cut_render: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
