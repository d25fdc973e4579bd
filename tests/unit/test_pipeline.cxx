// Pipeline files (io/cwPipeline.h) and the filter registry (app/pipeline): errors name the file
// and the bad step/field; every description is self-consistent; the filters do what they say
// on shapes with known answers (a sphere, a cube).
#include "cwFilterRegistry.h"
#include "cwModel.h"
#include "cwPartMapping.h"
#include "cwPipeline.h"
#include "cwTestUtil.h"

#include <vtkCellData.h>
#include <vtkCubeSource.h>
#include <vtkMassProperties.h>
#include <vtkMath.h>
#include <vtkPoints.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <set>

namespace
{

std::string Message(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const cw::InputError& e)
  {
    return e.what();
  }
  return "(no InputError)";
}

vtkSmartPointer<vtkPolyData> Sphere(double radius, int resolution = 40)
{
  vtkNew<vtkSphereSource> s;
  s->SetRadius(radius);
  s->SetThetaResolution(resolution);
  s->SetPhiResolution(resolution);
  s->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(s->GetOutput());
  return out;
}

vtkSmartPointer<vtkPolyData> Cube(double side)
{
  vtkNew<vtkCubeSource> c;
  c->SetXLength(side);
  c->SetYLength(side);
  c->SetZLength(side);
  vtkNew<vtkTriangleFilter> t;
  t->SetInputConnection(c->GetOutputPort());
  t->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->DeepCopy(t->GetOutput());
  return out;
}

vtkSmartPointer<vtkPartitionedDataSetCollection> Model(
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& parts)
{
  std::vector<cw::RawPart> raw;
  for (const auto& p : parts)
  {
    cw::RawPart r;
    r.Name = p.first;
    r.Mesh = p.second;
    r.HasColor = true;
    r.Color = { { 0.2, 0.4, 0.6 } };
    raw.push_back(r);
  }
  return cw::BuildModel(raw);
}

double Volume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> m;
  m->SetInputData(mesh);
  m->Update();
  return m->GetVolume();
}

cw::Pipeline OneStep(const std::string& type, cw::ParameterValues params = {})
{
  cw::Pipeline p;
  p.Model = "model.vtp";
  cw::PipelineStep s;
  s.Type = type;
  s.Parameters = std::move(params);
  p.Steps.push_back(s);
  return p;
}

} // namespace

TEST(PipelineFile, RoundTripsThroughJson)
{
  cw::Pipeline p;
  p.Model = "knee.mrml";
  p.Rig = "knee.rig.json";
  cw::PipelineStep a;
  a.Type = "smooth";
  a.Parameters["iterations"] = cw::PipelineValue::FromNumber(30);
  a.Parameters["boundary_smoothing"] = cw::PipelineValue::FromBool(false);
  cw::PipelineStep b;
  b.Type = "clip";
  b.Enabled = false;
  b.Parts = { "tibia", "fibula" };
  b.Parameters["normal"] = cw::PipelineValue::FromVector({ { 0, 0, 1 } });
  cw::PipelineStep c;
  c.Type = "cut";
  c.Parameters["volume"] = cw::PipelineValue::FromString("wedge");
  p.Steps = { a, b, c };
  p.View.Width = 640;
  p.View.Height = 480;
  p.View.Style = "illustrative";
  p.View.Labels = true;
  p.View.Hidden = { "skin" };
  p.View.Colors["tibia"] = { { 1, 0.5, 0 } };
  p.View.Targets = { "tibia" };
  cw::CameraParameters cam;
  cam.Position = { 1, 2, 3 };
  p.View.Camera = cam;

  const std::string text = cw::PipelineToJson(p);
  const cw::Pipeline q = cw::ParsePipeline(text, "p.json");
  EXPECT_EQ(q.Model, p.Model);
  EXPECT_EQ(q.Rig, p.Rig);
  ASSERT_EQ(q.Steps.size(), 3u);
  EXPECT_TRUE(q.Steps[0] == a);
  EXPECT_TRUE(q.Steps[1] == b);
  EXPECT_TRUE(q.Steps[2] == c);
  EXPECT_EQ(q.View.Width, 640);
  EXPECT_EQ(q.View.Style, "illustrative");
  EXPECT_TRUE(q.View.Labels);
  EXPECT_EQ(q.View.Hidden, p.View.Hidden);
  EXPECT_EQ(q.View.Colors, p.View.Colors);
  EXPECT_EQ(q.View.Targets, p.View.Targets);
  ASSERT_TRUE(q.View.Camera.has_value());
  EXPECT_EQ(q.View.Camera->Position, cam.Position);
  EXPECT_EQ(cw::PipelineToJson(q), text); // stable
  EXPECT_NO_THROW(cw::ValidatePipeline(q, "p.json"));
}

TEST(PipelineFile, StructuralErrorsNameTheFileAndTheField)
{
  auto parse = [](const std::string& text)
  { return Message([&]() { cw::ParsePipeline(text, "bad.json"); }); };
  EXPECT_NE(parse("{").find("bad.json: pipeline: not valid JSON"), std::string::npos);
  EXPECT_NE(parse("[]").find("expected a JSON object"), std::string::npos);
  EXPECT_NE(
    parse(R"({"version":2,"source":{"model":"m"}})").find("version: must be 1"), std::string::npos);
  EXPECT_NE(parse(R"({"version":1})").find("source.model: missing"), std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"steps":[{"type":"smooth"},{}]})")
              .find("steps[1].type: missing"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"steps":[{"type":"smooth","enabled":1}]})")
              .find("steps[0].enabled: must be true or false"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"steps":[{"type":"clip",
      "parameters":{"normal":[0,1]}}]})")
              .find("steps[0].parameters.normal: must be"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"colour":{}}})")
              .find("view.colour: unknown field"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"width":0}})")
              .find("view.width: must be in [1, 8192]"),
    std::string::npos);
  EXPECT_NE(
    parse(R"({"version":1,"source":{"model":"m"},"view":{"style":"comic"}})").find("view.style"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"colors":{"a":[2,0,0]}}})")
              .find("view.colors.a: components must be in [0, 1]"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"camera":{"position":[0,0,0]}}})")
              .find("view.camera"),
    std::string::npos);
}

TEST(PipelineFile, ViewEmphasisRoundTripsAndBadValuesNameTheField)
{
  // Issue 18: the view's target emphasis, highlight and cut colours, as the studio saves them.
  cw::Pipeline p;
  p.Model = "m.vtp";
  p.View.Targets = { "a" };
  p.View.Emphasis = "outline";
  p.View.Highlight = std::array<double, 3>{ 0.1, 0.35, 0.85 };
  p.View.CutColor = std::array<double, 3>{ 0.9, 0.1, 0.1 };
  const cw::Pipeline q = cw::ParsePipeline(cw::PipelineToJson(p), "p.json");
  EXPECT_EQ(q.View.Emphasis, "outline");
  ASSERT_TRUE(q.View.Highlight && q.View.CutColor);
  EXPECT_EQ(*q.View.Highlight, *p.View.Highlight);
  EXPECT_EQ(*q.View.CutColor, *p.View.CutColor);
  // The defaults: automatic emphasis, colours chosen per picture.
  const cw::Pipeline d = cw::ParsePipeline(R"({"version":1,"source":{"model":"m"}})", "d.json");
  EXPECT_EQ(d.View.Emphasis, "auto");
  EXPECT_FALSE(d.View.Highlight || d.View.CutColor);
  auto parse = [](const std::string& text)
  { return Message([&]() { cw::ParsePipeline(text, "bad.json"); }); };
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"emphasis":"loud"}})")
              .find("view.emphasis"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"highlight":[2,0,0]}})")
              .find("view.highlight: must be [r, g, b]"),
    std::string::npos);
  EXPECT_NE(parse(R"({"version":1,"source":{"model":"m"},"view":{"cut_color":"red"}})")
              .find("view.cut_color"),
    std::string::npos);
}

TEST(PipelineFile, ParserNeverCrashesOnTruncatedText)
{
  cw::Pipeline p = OneStep("smooth", { { "iterations", cw::PipelineValue::FromNumber(3) } });
  const std::string text = cw::PipelineToJson(p);
  // Every proper prefix of the object (the text ends with "}\n").
  for (size_t n = 0; n < text.rfind('}'); ++n)
  {
    EXPECT_THROW(cw::ParsePipeline(text.substr(0, n), "t.json"), cw::InputError) << n;
  }
}

TEST(PipelineFile, RelativePathsAreRelativeToTheFile)
{
  EXPECT_EQ(cw::ResolvePipelinePath("/a/b/p.json", "m.glb"), "/a/b/m.glb");
  EXPECT_EQ(cw::ResolvePipelinePath("/a/b/p.json", "../m.glb"), "/a/m.glb");
  EXPECT_EQ(cw::ResolvePipelinePath("/a/b/p.json", "/x/m.glb"), "/x/m.glb");
  EXPECT_EQ(cw::ResolvePipelinePath("p.json", "m.glb"), "m.glb");
}

TEST(FilterRegistry, DescriptionsAreConsistent)
{
  std::set<std::string> types;
  for (const cw::FilterDescription& f : cw::FilterRegistry())
  {
    EXPECT_TRUE(types.insert(f.Type).second) << "duplicate " << f.Type;
    EXPECT_FALSE(f.Label.empty()) << f.Type;
    EXPECT_FALSE(f.VtkClass.empty()) << f.Type;
    EXPECT_TRUE(bool(f.Run)) << f.Type;
    EXPECT_EQ(cw::FindFilter(f.Type), &f);
    cw::PipelineStep step;
    step.Type = f.Type;
    std::set<std::string> names;
    for (const cw::ParameterDescription& p : f.Parameters)
    {
      EXPECT_TRUE(names.insert(p.Name).second) << f.Type << "." << p.Name;
      EXPECT_FALSE(p.Help.empty()) << f.Type << "." << p.Name;
      if (p.Type == cw::ParameterDescription::Kind::Int ||
        p.Type == cw::ParameterDescription::Kind::Double)
      {
        EXPECT_LE(p.Min, p.Default.Number) << f.Type << "." << p.Name;
        EXPECT_LE(p.Default.Number, p.Max) << f.Type << "." << p.Name;
      }
      // Writing every default explicitly is valid and changes nothing.
      step.Parameters[p.Name] = p.Default;
    }
    const cw::ParameterValues values = cw::ResolveParameters(f, step, "steps[0]", "x.json");
    EXPECT_EQ(values.size(), f.Parameters.size());
    const cw::ParameterValues defaults =
      cw::ResolveParameters(f, cw::PipelineStep{ f.Type }, "steps[0]", "x.json");
    EXPECT_TRUE(values == defaults) << f.Type;
  }
  for (const char* t : { "clean", "decimate", "smooth", "normals", "clip", "cut" })
  {
    EXPECT_NE(cw::FindFilter(t), nullptr) << t;
  }
  EXPECT_EQ(cw::FindFilter("blur"), nullptr);
}

TEST(FilterRegistry, BadStepsAreInputErrorsNamingThem)
{
  auto validate = [](const cw::Pipeline& p)
  { return Message([&]() { cw::ValidatePipeline(p, "p.json"); }); };
  cw::Pipeline p = OneStep("smooth");
  p.Steps.push_back(cw::PipelineStep{ "blur" });
  EXPECT_NE(
    validate(p).find("p.json: pipeline: steps[1].type: unknown filter \"blur\""), std::string::npos)
    << validate(p);
  EXPECT_NE(validate(OneStep("smooth", { { "iterations", cw::PipelineValue::FromNumber(0) } }))
              .find("steps[0].parameters.iterations: 0 is out of range [1, 200]"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("smooth", { { "iterations", cw::PipelineValue::FromNumber(2.5) } }))
              .find("steps[0].parameters.iterations: must be an integer"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("smooth", { { "iterations", cw::PipelineValue::FromBool(true) } }))
              .find("steps[0].parameters.iterations: must be an integer"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("smooth", { { "passband", cw::PipelineValue::FromNumber(1) } }))
              .find("steps[0].parameters.passband: unknown parameter of smooth"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("clip", { { "normal", cw::PipelineValue::FromVector({}) } }))
              .find("steps[0].parameters.normal: must not be the zero vector"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("cut", { { "volume", cw::PipelineValue::FromString("sphere") } }))
              .find("steps[0].parameters.volume: \"sphere\" is not one of"),
    std::string::npos);
  EXPECT_NE(validate(OneStep("cut")).find("steps[0]: the cut filter needs the part mappings"),
    std::string::npos);

  auto model = Model({ { "ball", Sphere(1) } });
  cw::Pipeline parts = OneStep("smooth");
  parts.Steps[0].Parts = { "ball", "cube" };
  EXPECT_NE(Message([&]() { cw::ValidatePipeline(parts, "p.json", model); })
              .find("steps[0].parts[1]: the model has no part \"cube\""),
    std::string::npos);
}

TEST(FilterRegistry, DecimateRemovesTheAskedFraction)
{
  auto model = Model({ { "ball", Sphere(1, 60) } });
  const vtkIdType before = cw::GetNumberOfTriangles(model);
  auto out = cw::RunPipeline(model,
    OneStep("decimate", { { "target_reduction", cw::PipelineValue::FromNumber(0.75) } }), nullptr,
    "p.json");
  const double kept = double(cw::GetNumberOfTriangles(out)) / double(before);
  EXPECT_NEAR(kept, 0.25, 0.03);
  // Names and colours survive.
  EXPECT_EQ(cw::GetPartName(out, 0), "ball");
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(out, 0, rgb));
  EXPECT_DOUBLE_EQ(rgb[2], 0.6);
}

TEST(FilterRegistry, ClipKeepsTheSideTheNormalPointsTo)
{
  auto model = Model({ { "ball", Sphere(2) } });
  auto out = cw::RunPipeline(model,
    OneStep("clip",
      { { "origin", cw::PipelineValue::FromVector({ { 0.5, 0, 0 } }) },
        { "normal", cw::PipelineValue::FromVector({ { 1, 0, 0 } }) } }),
    nullptr, "p.json");
  double b[6];
  cw::GetPartMesh(out, 0)->GetBounds(b);
  EXPECT_NEAR(b[0], 0.5, 1e-6);
  EXPECT_NEAR(b[1], 2.0, 0.01);
  auto other = cw::RunPipeline(model,
    OneStep("clip",
      { { "origin", cw::PipelineValue::FromVector({ { 0.5, 0, 0 } }) },
        { "normal", cw::PipelineValue::FromVector({ { 1, 0, 0 } }) },
        { "inside_out", cw::PipelineValue::FromBool(true) } }),
    nullptr, "p.json");
  cw::GetPartMesh(other, 0)->GetBounds(b);
  EXPECT_NEAR(b[1], 0.5, 1e-6);
}

TEST(FilterRegistry, SmoothingReducesNoiseAndDisabledStepsDoNothing)
{
  auto noisy = Sphere(1, 50);
  vtkMath::RandomSeed(7);
  for (vtkIdType i = 0; i < noisy->GetNumberOfPoints(); ++i)
  {
    double p[3];
    noisy->GetPoint(i, p);
    const double s = 1.0 + vtkMath::Random(-0.05, 0.05);
    noisy->GetPoints()->SetPoint(i, p[0] * s, p[1] * s, p[2] * s);
  }
  auto radiusSpread = [](vtkPolyData* m)
  {
    double lo = 1e9, hi = 0;
    for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
    {
      double p[3];
      m->GetPoint(i, p);
      lo = std::min(lo, vtkMath::Norm(p));
      hi = std::max(hi, vtkMath::Norm(p));
    }
    return hi - lo;
  };
  auto model = Model({ { "ball", noisy }, { "other", Sphere(3) } });
  cw::Pipeline p = OneStep("smooth", { { "pass_band", cw::PipelineValue::FromNumber(0.05) } });
  p.Steps[0].Parts = { "ball" };
  auto out = cw::RunPipeline(model, p, nullptr, "p.json");
  EXPECT_LT(radiusSpread(cw::GetPartMesh(out, 0)), 0.5 * radiusSpread(noisy));
  // The part the step does not name is the very same mesh.
  EXPECT_EQ(cw::GetPartMesh(out, 1), cw::GetPartMesh(model, 1));
  p.Steps[0].Enabled = false;
  auto off = cw::RunPipeline(model, p, nullptr, "p.json");
  EXPECT_EQ(cw::GetPartMesh(off, 0), cw::GetPartMesh(model, 0));
}

TEST(FilterRegistry, CutRemovesTheBoxRangeOfTheMapping)
{
  // A cube of side 2 with its own box frame: cutting u in [0.5, 1] leaves half the volume.
  auto model = Model({ { "cube", Cube(2) } });
  cw::Rig rig;
  cw::RigPart part;
  part.Name = "cube";
  part.Type = cw::PartType::Box;
  part.HasFrame = true;
  part.Frame.ExtentMin = { { -1, -1, -1 } };
  part.Frame.ExtentMax = { { 1, 1, 1 } };
  rig.Parts.push_back(part);
  cw::Pipeline p = OneStep("cut");
  p.Rig = "cube.rig.json";
  // A new cut step is closed: nothing removed, the very same mesh.
  EXPECT_EQ(
    cw::GetPartMesh(cw::RunPipeline(model, p, &rig, "p.json"), 0), cw::GetPartMesh(model, 0));
  p.Steps[0].Parameters["u0"] = cw::PipelineValue::FromNumber(0.5);
  p.Steps[0].Parameters["u1"] = cw::PipelineValue::FromNumber(1.0);
  auto out = cw::RunPipeline(model, p, &rig, "p.json");
  EXPECT_NEAR(Volume(cw::GetPartMesh(out, 0)), 4.0, 1e-6);
  EXPECT_NE(cw::GetPartMesh(out, 0)->GetCellData()->GetArray("cut_surface"), nullptr);

  // A tube cut on a box mapping is refused, naming the step and the part.
  p.Steps[0].Parameters["volume"] = cw::PipelineValue::FromString("wedge");
  const std::string m = Message([&]() { cw::RunPipeline(model, p, &rig, "p.json"); });
  EXPECT_NE(m.find("p.json: part 'cube': pipeline: steps[0] (cut): a wedge cut needs a tube"),
    std::string::npos)
    << m;
}

TEST(FilterRegistry, ShownModelHidesAndRecolours)
{
  auto model = Model({ { "a", Sphere(1) }, { "b", Sphere(2) }, { "c", Sphere(3) } });
  cw::PipelineView view;
  view.Hidden = { "b", "not-a-part" };
  view.Colors["c"] = { { 1, 0, 0 } };
  auto shown = cw::ShownModel(model, view);
  ASSERT_EQ(cw::GetNumberOfParts(shown), 2u);
  EXPECT_EQ(cw::GetPartName(shown, 1), "c");
  double rgb[3];
  ASSERT_TRUE(cw::GetPartColor(shown, 1, rgb));
  EXPECT_EQ(rgb[0], 1.0);
  // The source model keeps its colour.
  ASSERT_TRUE(cw::GetPartColor(model, 2, rgb));
  EXPECT_EQ(rgb[0], 0.2);
}

// The cut step's "mapping" volume is the inset solver's (cw::PartMapping), so an automatic
// cutaway saved as cut steps (the studio's Expose) cuts what the solver planned.
TEST(PipelineCut, MappingVolumeIsThePartMappingsVolume)
{
  cw::RigPart box;
  box.Name = "box";
  box.Type = cw::PartType::Box;
  box.HasFrame = true;
  box.Frame.Origin = { { 1, 2, 3 } };
  box.Frame.Axes = { { { { 1, 0, 0 } }, { { 0, 1, 0 } }, { { 0, 0, 1 } } } };
  box.Frame.ExtentMin = { { -1, -2, -3 } };
  box.Frame.ExtentMax = { { 1, 2, 3 } };
  cw::ParameterValues v;
  v["volume"] = cw::PipelineValue::FromString("mapping");
  v["u0"] = cw::PipelineValue::FromNumber(0.25);
  v["u1"] = cw::PipelineValue::FromNumber(0.75);
  v["v0"] = cw::PipelineValue::FromNumber(0.0);
  v["v1"] = cw::PipelineValue::FromNumber(0.5);
  bool closed = true;
  const cw::CuttingVolume a = cw::CutStepVolume(v, box, &closed);
  EXPECT_FALSE(closed);
  cw::PartCut cut;
  cut.Open = true;
  cut.Range.U0 = 0.25;
  cut.Range.U1 = 0.75;
  cut.Range.V1 = 0.5;
  const cw::CuttingVolume b = cw::PartMapping(box).Volume(cut);
  ASSERT_TRUE(a.IsValid());
  ASSERT_EQ(a.Mesh.Points.size(), b.Mesh.Points.size());
  for (size_t k = 0; k < a.Mesh.Points.size(); ++k)
  {
    EXPECT_LT((a.Mesh.Points[k] - b.Mesh.Points[k]).norm(), 1e-12);
  }
  // x in [0, 1] along u (extent -1..1 about x = 1: u 0.25..0.75 is x 0.5..1.5).
  double lo = 1e9, hi = -1e9;
  for (const auto& p : a.Mesh.Points)
  {
    lo = std::min(lo, p.x());
    hi = std::max(hi, p.x());
  }
  EXPECT_NEAR(lo, 0.5, 1e-9);
  EXPECT_NEAR(hi, 1.5, 1e-9);
  // An empty range is a closed cut; a reversed one is refused with the reason.
  v["u1"] = cw::PipelineValue::FromNumber(0.25);
  EXPECT_FALSE(cw::CutStepVolume(v, box, &closed).IsValid());
  EXPECT_TRUE(closed);
  v["u1"] = cw::PipelineValue::FromNumber(0.1);
  EXPECT_THROW(cw::CutStepVolume(v, box), std::runtime_error);
}
