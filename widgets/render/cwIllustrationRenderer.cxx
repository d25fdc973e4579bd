#include "cwIllustrationRenderer.h"

#include "vtkCwIllustrationPass.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <mutex>
#include <numeric>
#include <stdexcept>

namespace cw
{

namespace
{

std::array<double, 3> PartColor(vtkPartitionedDataSetCollection* model, unsigned int i)
{
  double rgb[3];
  if (!GetPartColor(model, i, rgb))
  {
    return PaletteColor(i);
  }
  return { rgb[0], rgb[1], rgb[2] };
}

/// Splits a part's polygons by its "cut_surface" cell array: {exterior, cut faces}; the cut
/// mesh is null when the part has no cut faces.
std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>> SplitCutSurface(
  vtkPolyData* mesh)
{
  vtkDataArray* flags = mesh->GetCellData()->GetArray(CutSurfaceArrayName());
  if (!flags || flags->GetNumberOfTuples() != mesh->GetNumberOfCells())
  {
    return { mesh, nullptr };
  }
  const vtkIdType offset = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  vtkNew<vtkCellArray> outer, cut;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType cellId = offset;
  for (polys->InitTraversal(); polys->GetNextCell(ids); ++cellId)
  {
    (flags->GetTuple1(cellId) > 0.5 ? cut.Get() : outer.Get())->InsertNextCell(ids);
  }
  if (cut->GetNumberOfCells() == 0)
  {
    return { mesh, nullptr };
  }
  auto make = [mesh](vtkCellArray* cells)
  {
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(mesh->GetPoints());
    pd->SetPolys(cells);
    return pd;
  };
  return { make(outer), make(cut) };
}

vtkSmartPointer<vtkActor> MakeActor(vtkPolyData* mesh)
{
  return MakePartActor(mesh); // the plain style's actor, so both styles shade alike
}

std::array<double, 3> Deemphasise(
  const std::array<double, 3>& c, double desaturation, double lighten)
{
  const double grey = 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
  std::array<double, 3> out;
  for (int k = 0; k < 3; ++k)
  {
    const double v = c[k] + desaturation * (grey - c[k]);
    out[k] = v + lighten * (1.0 - v);
  }
  return out;
}

std::vector<int> PartIndices(
  vtkPartitionedDataSetCollection* model, const std::vector<std::string>& names)
{
  std::vector<int> out;
  for (const std::string& name : names)
  {
    const int i = FindPart(model, name);
    if (i < 0)
    {
      throw std::invalid_argument("no part named '" + name + "'");
    }
    out.push_back(i);
  }
  return out;
}

/// rerender = false: the window was just rendered, read it as it is (one frame, not two).
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* window, bool rerender = true)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetShouldRerender(rerender);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

/// The parts to label: those named, else every visible part, largest first.
std::vector<int> LabelledParts(
  vtkPartitionedDataSetCollection* model, const PartIdImage& ids, const LabelStyle& style)
{
  if (!style.Parts.empty())
  {
    return PartIndices(model, style.Parts);
  }
  const int n = static_cast<int>(GetNumberOfParts(model));
  const std::vector<long> counts = ids.CountPixels(n);
  std::vector<int> parts;
  for (int i = 0; i < n; ++i)
  {
    if (counts[i] > 0)
    {
      parts.push_back(i);
    }
  }
  std::stable_sort(parts.begin(), parts.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  return parts;
}

void SetUpLabelText(vtkTextProperty* text, const LabelStyle& style)
{
  text->SetFontSize(std::min(std::max(style.FontSize, 6), 72));
  text->SetFontFamilyToArial();
  text->SetColor(style.TextColor.data());
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
}

std::array<int, 4> TextBox(vtkTextProperty* text, const std::string& s, int dpi)
{
  int bbox[4] = { 0, 0, 0, 0 };
  if (vtkTextRenderer* tr = vtkTextRenderer::GetInstance())
  {
    tr->GetBoundingBox(text, s, bbox, dpi);
  }
  return { bbox[0], bbox[1], bbox[2], bbox[3] };
}

} // namespace

const char* CutSurfaceArrayName()
{
  return "cut_surface";
}

void IllustrationActorCache::Sweep(vtkWindow* window)
{
  for (auto it = this->Entries.begin(); it != this->Entries.end();)
  {
    if (it->second.Used)
    {
      it->second.Used = false;
      ++it;
      continue;
    }
    for (vtkActor* a : { it->second.Outer.Get(), it->second.Cut.Get() })
    {
      if (a && window)
      {
        a->ReleaseGraphicsResources(window);
      }
    }
    it = this->Entries.erase(it);
  }
}

bool IllustrationActorCache::Holds(vtkProp* prop) const
{
  for (const auto& [key, e] : this->Entries)
  {
    if (prop == e.Outer.Get() || prop == e.Cut.Get())
    {
      return true;
    }
  }
  return false;
}

void AddIllustrationActors(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model,
  const IllustrationStyle& style, IllustrationActorCache* cache)
{
  const EmphasisStyle& em = style.Emphasis;
  std::vector<bool> target(GetNumberOfParts(model), false);
  for (int i : PartIndices(model, em.Targets))
  {
    target[i] = true;
  }
  const bool emphasise = em.Enabled && !em.Targets.empty();
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh)
    {
      continue;
    }
    std::array<double, 3> color = PartColor(model, i);
    if (emphasise && !target[i])
    {
      color = Deemphasise(color, em.Desaturation, em.Lighten);
    }
    IllustrationActorCache::Entry made;
    IllustrationActorCache::Entry* entry = &made;
    if (cache)
    {
      vtkDataArray* flags = mesh->GetCellData()->GetArray(CutSurfaceArrayName());
      vtkMTimeType t = flags ? flags->GetMTime() : 0;
      for (vtkObject* o :
        { static_cast<vtkObject*>(mesh->GetPoints()), static_cast<vtkObject*>(mesh->GetPolys()),
          static_cast<vtkObject*>(mesh->GetStrips()) })
      {
        t = std::max(t, o ? o->GetMTime() : 0);
      }
      entry = &cache->Entries[IllustrationActorCache::Key{
        mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips(), flags, t }];
    }
    if (!entry->Outer)
    {
      auto split = SplitCutSurface(mesh);
      entry->Mesh = mesh;
      entry->Outer = MakeActor(split.first);
      if (split.second)
      {
        entry->Cut = MakeActor(split.second);
        vtkNew<vtkInformation> keys;
        keys->Set(vtkCwIllustrationPass::CUT_SURFACE(), 1);
        entry->Cut->SetPropertyKeys(keys);
      }
    }
    entry->Used = true;
    vtkActor* outer = entry->Outer;
    outer->GetProperty()->SetColor(color.data());
    outer->GetProperty()->SetOpacity(1.0);
    renderer->AddActor(outer);
    vtkActor* cut = entry->Cut;
    if (!cut)
    {
      continue;
    }
    // Cut faces show the configured colour as it is, on targets and others alike.
    std::array<double, 3> cutColor = em.Enabled && em.ColorCutSurfaces ? em.CutSurfaceColor : color;
    cut->GetProperty()->SetColor(cutColor.data());
    cut->GetProperty()->SetOpacity(1.0);
    if (style.EdgeShading.Enabled)
    {
      // Fully lit; the pass darkens only the band along the creases.
      cut->GetProperty()->SetAmbient(1.0);
      cut->GetProperty()->SetDiffuse(0.0);
      cut->GetProperty()->SetSpecular(0.0);
    }
    else
    {
      // MakePartActor's lighting.
      cut->GetProperty()->SetAmbient(0.15);
      cut->GetProperty()->SetDiffuse(0.8);
      cut->GetProperty()->SetSpecular(0.15);
    }
    renderer->AddActor(cut);
  }
}

double ModelFeatureScale(vtkPartitionedDataSetCollection* model)
{
  // The last model's answer, for a scene rebuilt often from the same model (the studio).
  static std::mutex mutex;
  static std::pair<vtkPartitionedDataSetCollection*, vtkMTimeType> lastKey{ nullptr, 0 };
  static double lastScale = 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (model && lastKey.first == model && lastKey.second == model->GetMTime())
    {
      return lastScale;
    }
  }
  const unsigned int n = model ? GetNumberOfParts(model) : 0;
  vtkIdType cells = 0;
  for (unsigned int i = 0; i < n; ++i)
  {
    if (vtkPolyData* mesh = GetPartMesh(model, i))
    {
      cells += mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips();
    }
  }
  const vtkIdType stride = std::max<vtkIdType>(1, cells / 100000);
  std::vector<std::array<float, 3>> edges;
  edges.reserve(static_cast<size_t>(3 * (cells / stride + n)));
  vtkIdType counter = 0;
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh || !mesh->GetPoints() || mesh->GetNumberOfPoints() == 0)
    {
      continue;
    }
    double b[6];
    mesh->GetBounds(b);
    for (int k = 0; k < 3; ++k)
    {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
    vtkPoints* points = mesh->GetPoints();
    vtkDataArray* cut = mesh->GetCellData()->GetArray(CutSurfaceArrayName());
    if (cut && cut->GetNumberOfTuples() != mesh->GetNumberOfCells())
    {
      cut = nullptr;
    }
    auto edge = [&](vtkIdType a, vtkIdType b)
    {
      double pa[3], pb[3];
      points->GetPoint(a, pa);
      points->GetPoint(b, pb);
      edges.push_back({ { static_cast<float>(pb[0] - pa[0]), static_cast<float>(pb[1] - pa[1]),
        static_cast<float>(pb[2] - pa[2]) } });
    };
    // Cell ids run over verts, lines, polys, then strips (the cut_surface array's order).
    // Only the sampled cells are visited (random access): a traversal of all 2 million cells
    // of an atlas cost more than the rest.
    vtkIdType first = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
    vtkNew<vtkIdList> ids;
    for (int strips = 0; strips < 2; ++strips)
    {
      vtkCellArray* ca = strips ? mesh->GetStrips() : mesh->GetPolys();
      const vtkIdType count = ca ? ca->GetNumberOfCells() : 0;
      for (vtkIdType c = (stride - counter % stride) % stride; c < count; c += stride)
      {
        ca->GetCellAtId(c, ids);
        const vtkIdType npts = ids->GetNumberOfIds();
        if ((cut && cut->GetTuple1(first + c) > 0.5) || npts < 2)
        {
          continue;
        }
        for (vtkIdType k = 0; k + 1 < npts; ++k)
        {
          edge(ids->GetId(k), ids->GetId(k + 1));
          if (strips && k + 2 < npts)
          {
            edge(ids->GetId(k), ids->GetId(k + 2));
          }
        }
        if (!strips && npts > 2)
        {
          edge(ids->GetId(npts - 1), ids->GetId(0));
        }
      }
      counter += count;
      first += count;
    }
  }
  const double size = bounds[0] <= bounds[1]
    ? ((bounds[1] - bounds[0]) + (bounds[3] - bounds[2]) + (bounds[5] - bounds[4])) / 3.0
    : 0.0;
  const double scale = FeatureScale(edges, size);
  if (model)
  {
    std::lock_guard<std::mutex> lock(mutex);
    lastKey = { model, model->GetMTime() };
    lastScale = scale;
  }
  return scale;
}

vtkSmartPointer<vtkCwIllustrationPass> InstallIllustrationPass(
  vtkRenderer* renderer, const IllustrationStyle& style, vtkPartitionedDataSetCollection* model)
{
  vtkNew<vtkRenderStepsPass> steps;
  auto pass = vtkSmartPointer<vtkCwIllustrationPass>::New();
  pass->SetDelegatePass(steps);
  pass->SetStyle(style);
  pass->SetFeatureScale(model ? ModelFeatureScale(model) : 0.0);
  renderer->SetPass(pass);
  return pass;
}

CameraParameters ApplyRenderCamera(
  vtkRenderer* renderer, vtkPartitionedDataSetCollection* model, const RenderOptions& options)
{
  // The same steps as RenderModel, so both styles frame a model identically.
  return ApplyCamera(renderer, options.Camera ? *options.Camera : DefaultCamera(model),
    options.Azimuth, options.Elevation);
}

struct PartIdRenderer::Internals
{
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkPartitionedDataSetCollection* Model = nullptr;
  vtkMTimeType ModelTime = 0;
  std::vector<int> Drawn;
};

PartIdRenderer::PartIdRenderer()
  : Impl(new Internals)
{
}

PartIdRenderer::~PartIdRenderer()
{
  if (this->Impl->Window)
  {
    this->Impl->Window->Finalize();
  }
}

PartIdImage PartIdRenderer::Render(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, const std::vector<int>& parts)
{
  Internals& d = *this->Impl;
  const unsigned int n = GetNumberOfParts(model);
  std::vector<int> drawn = parts;
  if (drawn.empty())
  {
    drawn.resize(n);
    std::iota(drawn.begin(), drawn.end(), 0);
  }
  if (!d.Window)
  {
    d.Window = vtkSmartPointer<vtkRenderWindow>::New();
    d.Window->SetOffScreenRendering(1);
    d.Window->SetMultiSamples(0);
  }
  // The actors are made again only for another model (or one modified since) or other parts.
  if (!d.Renderer || d.Model != model || d.ModelTime != model->GetMTime() || d.Drawn != drawn)
  {
    if (d.Renderer)
    {
      d.Window->RemoveRenderer(d.Renderer);
    }
    d.Renderer = vtkSmartPointer<vtkRenderer>::New();
    d.Renderer->SetBackground(0, 0, 0); // index -1
    for (int i : drawn)
    {
      vtkPolyData* mesh =
        i >= 0 && static_cast<unsigned int>(i) < n ? GetPartMesh(model, i) : nullptr;
      if (!mesh)
      {
        continue;
      }
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputData(mesh);
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      // Index + 1 in 24 bits; unlit, so the framebuffer holds the colour exactly.
      const unsigned int code = static_cast<unsigned int>(i) + 1;
      actor->GetProperty()->SetColor(
        (code & 0xff) / 255.0, ((code >> 8) & 0xff) / 255.0, ((code >> 16) & 0xff) / 255.0);
      actor->GetProperty()->LightingOff();
      actor->GetProperty()->SetAmbient(0.0);
      actor->GetProperty()->SetDiffuse(1.0);
      actor->GetProperty()->SetSpecular(0.0);
      actor->GetProperty()->BackfaceCullingOff();
      d.Renderer->AddActor(actor);
    }
    d.Window->AddRenderer(d.Renderer);
    d.Model = model;
    d.ModelTime = model->GetMTime();
    d.Drawn = drawn;
  }
  d.Window->SetSize(options.Width, options.Height);
  ApplyRenderCamera(d.Renderer, model, options);
  d.Window->Render();
  vtkSmartPointer<vtkImageData> image = Grab(d.Window, false);

  PartIdImage ids;
  int dims[3];
  image->GetDimensions(dims);
  ids.Width = dims[0];
  ids.Height = dims[1];
  ids.Ids.assign(static_cast<size_t>(dims[0]) * dims[1], -1);
  const auto* px = static_cast<const unsigned char*>(image->GetScalarPointer());
  const int nc = image->GetNumberOfScalarComponents();
  for (size_t k = 0; k < ids.Ids.size(); ++k)
  {
    const unsigned int code = px[k * nc] | (px[k * nc + 1] << 8) | (px[k * nc + 2] << 16);
    if (code > 0 && code <= n)
    {
      ids.Ids[k] = static_cast<int>(code) - 1;
    }
  }
  return ids;
}

PartIdImage RenderPartIds(vtkPartitionedDataSetCollection* model, const RenderOptions& options,
  const std::vector<int>& parts)
{
  PartIdRenderer renderer;
  return renderer.Render(model, options, parts);
}

LabelReport AddLabels(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model,
  const PartIdImage& ids, const LabelStyle& style)
{
  LabelReport report;
  report.Parts = LabelledParts(model, ids, style);
  report.Anchors = ChooseLabelAnchors(ids, report.Parts);

  vtkNew<vtkTextProperty> text;
  SetUpLabelText(text, style);
  const int dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;

  std::vector<LabelRequest> requests;
  std::vector<size_t> requestOf; // label index per request
  std::vector<std::array<int, 4>> boxes(report.Parts.size());
  for (size_t k = 0; k < report.Parts.size(); ++k)
  {
    report.Texts.push_back(ReadablePartName(GetPartName(model, report.Parts[k])));
    boxes[k] = TextBox(text, report.Texts[k], dpi);
    const std::array<int, 4>& bbox = boxes[k];
    if (report.Anchors[k].VisiblePixels == 0)
    {
      continue;
    }
    LabelRequest r;
    r.AnchorX = report.Anchors[k].X;
    r.AnchorY = report.Anchors[k].Y;
    r.Width = bbox[1] - bbox[0] + 1;
    r.Height = bbox[3] - bbox[2] + 1;
    requests.push_back(r);
    requestOf.push_back(k);
  }
  const SilhouetteProfile profile = ComputeSilhouetteProfile(ids);
  LabelLayoutParameters par;
  par.ImageWidth = ids.Width;
  par.ImageHeight = ids.Height;
  par.Margin = style.Margin;
  par.Gap = style.Gap;
  par.Spacing = style.Spacing;
  const std::vector<LabelPlacement> placed = LayoutLabels(requests, &profile, par);

  report.Placements.assign(report.Parts.size(), LabelPlacement());
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines, dots;
  for (size_t q = 0; q < placed.size(); ++q)
  {
    const size_t k = requestOf[q];
    report.Placements[k] = placed[q];
    if (!placed[q].Placed)
    {
      continue;
    }
    vtkNew<vtkTextActor> label;
    label->SetInput(report.Texts[k].c_str());
    label->GetTextProperty()->ShallowCopy(text);
    label->SetPosition(placed[q].X - boxes[k][0], placed[q].Y - boxes[k][2]);
    renderer->AddActor2D(label);
    const vtkIdType a = points->InsertNextPoint(requests[q].AnchorX, requests[q].AnchorY, 0);
    const vtkIdType b = points->InsertNextPoint(placed[q].LeaderX, placed[q].LeaderY, 0);
    const vtkIdType seg[2] = { a, b };
    lines->InsertNextCell(2, seg);
    dots->InsertNextCell(1, &a);
  }
  if (lines->GetNumberOfCells() > 0)
  {
    vtkNew<vtkPolyData> leaders;
    leaders->SetPoints(points);
    leaders->SetLines(lines);
    leaders->SetVerts(dots);
    vtkNew<vtkPolyDataMapper2D> mapper;
    mapper->SetInputData(leaders);
    vtkNew<vtkActor2D> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(style.LeaderColor.data());
    actor->GetProperty()->SetLineWidth(1.0);
    actor->GetProperty()->SetPointSize(4.0);
    renderer->AddActor2D(actor);
  }
  return report;
}

vtkSmartPointer<vtkImageData> RenderIllustration(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, const IllustrationStyle& style, CameraParameters* usedCamera,
  LabelReport* labels)
{
  if (!style.Illustrative && !style.Labels.Enabled)
  {
    RenderOptions plain = options;
    plain.Antialias = options.Antialias || style.Antialias;
    return RenderModel(model, plain, usedCamera);
  }
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(options.Background.data());
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);
  if (style.Illustrative)
  {
    AddIllustrationActors(renderer, model, style);
    IllustrationStyle passStyle = style;
    passStyle.Antialias = options.Antialias || style.Antialias;
    InstallIllustrationPass(renderer, passStyle, model);
  }
  else
  {
    AddModelActors(renderer, model);
    renderer->SetUseFXAA(options.Antialias || style.Antialias);
  }
  UpdatePartNormals(renderer);
  const CameraParameters cam = ApplyRenderCamera(renderer, model, options);
  if (usedCamera)
  {
    *usedCamera = cam;
  }
  if (style.Labels.Enabled)
  {
    RenderOptions idOptions = options;
    idOptions.Camera = cam;
    idOptions.Azimuth = 0;
    idOptions.Elevation = 0;
    PartIdImage ids = RenderPartIds(model, idOptions);
    if (style.Labels.FitView)
    {
      // Room for the widest label, its gap and the margin on each side of the silhouette.
      vtkNew<vtkTextProperty> text;
      SetUpLabelText(text, style.Labels);
      double widest = 0;
      const std::vector<long> counts = ids.CountPixels(int(GetNumberOfParts(model)));
      for (int i : LabelledParts(model, ids, style.Labels))
      {
        if (counts[i] == 0)
        {
          continue; // hidden: no label
        }
        const std::array<int, 4> box =
          TextBox(text, ReadablePartName(GetPartName(model, i)), window->GetDPI());
        widest = std::max(widest, double(box[1] - box[0] + 1));
      }
      const SilhouetteProfile profile = ComputeSilhouetteProfile(ids);
      int x0 = ids.Width, x1 = -1;
      for (size_t y = 0; y < profile.MinX.size(); ++y)
      {
        if (profile.MinX[y] >= 0)
        {
          x0 = std::min(x0, profile.MinX[y]);
          x1 = std::max(x1, profile.MaxX[y]);
        }
      }
      const double room = ids.Width - 2 * (widest + style.Labels.Gap + style.Labels.Margin);
      // The silhouette's farther side from the centre decides, since zooming is about it.
      const double half = std::max(0.5 * ids.Width - x0, x1 + 1 - 0.5 * ids.Width);
      if (x1 >= x0 && 2 * half > room)
      {
        const double zoom = std::max(0.4, room / (2 * half));
        renderer->GetActiveCamera()->Zoom(zoom);
        renderer->ResetCameraClippingRange();
        idOptions.Camera->ViewAngle = renderer->GetActiveCamera()->GetViewAngle();
        if (usedCamera)
        {
          usedCamera->ViewAngle = idOptions.Camera->ViewAngle;
        }
        ids = RenderPartIds(model, idOptions);
      }
    }
    LabelReport report = AddLabels(renderer, model, ids, style.Labels);
    if (labels)
    {
      *labels = std::move(report);
    }
  }
  window->Render();
  vtkSmartPointer<vtkImageData> image = Grab(window, false);
  // Release the pass's textures while the context is current.
  window->Finalize();
  return image;
}

} // namespace cw
