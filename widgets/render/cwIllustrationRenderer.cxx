#include "cwIllustrationRenderer.h"

#include "cwLegibility.h"
#include "cwPartNames.h"
#include "vtkCwIllustrationPass.h"

#include <vtkMatrix4x4.h>

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCameraPass.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkIdList.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>
#include <vtkTexture.h>
#include <vtkTexturedActor2D.h>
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

/// The text of part i's label.
std::string LabelText(vtkPartitionedDataSetCollection* model, int i)
{
  return PartDisplayName(model, i);
}

/// The parts to label, in priority order: the emphasized ones (the targets) first, then those
/// named, else every visible part, largest first (at most MaximumContextLabels of them).
std::vector<int> LabelledParts(
  vtkPartitionedDataSetCollection* model, const PartIdImage& ids, const LabelStyle& style)
{
  std::vector<int> parts = PartIndices(model, style.Emphasized);
  auto add = [&parts](int i)
  {
    if (std::find(parts.begin(), parts.end(), i) == parts.end())
    {
      parts.push_back(i);
    }
  };
  if (!style.Parts.empty())
  {
    for (int i : PartIndices(model, style.Parts))
    {
      add(i);
    }
    return parts;
  }
  const int n = static_cast<int>(GetNumberOfParts(model));
  const std::vector<long> counts = ids.CountPixels(n);
  std::vector<int> visible;
  for (int i = 0; i < n; ++i)
  {
    if (counts[i] > 0)
    {
      visible.push_back(i);
    }
  }
  std::stable_sort(
    visible.begin(), visible.end(), [&](int a, int b) { return counts[a] > counts[b]; });
  const size_t emphasized = parts.size();
  for (int i : visible)
  {
    if (style.MaximumContextLabels > 0 &&
      parts.size() >= emphasized + static_cast<size_t>(style.MaximumContextLabels))
    {
      break;
    }
    add(i);
  }
  return parts;
}

bool IsEmphasized(vtkPartitionedDataSetCollection* model, const LabelStyle& style, int part)
{
  for (const std::string& name : style.Emphasized)
  {
    if (FindPart(model, name) == part)
    {
      return true;
    }
  }
  return false;
}

void SetUpLabelText(vtkTextProperty* text, const LabelStyle& style, bool emphasized = false)
{
  text->SetFontSize(
    std::min(std::max(emphasized ? style.EmphasizedFontSize : style.FontSize, 6), 72));
  text->SetBold(emphasized);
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

std::vector<std::array<double, 3>> EmphasisColors(
  vtkPartitionedDataSetCollection* model, const EmphasisStyle& em)
{
  const unsigned int n = GetNumberOfParts(model);
  std::vector<bool> target(n, false);
  const std::vector<int> targets = PartIndices(model, em.Targets);
  for (int i : targets)
  {
    target[i] = true;
  }
  std::vector<std::array<double, 3>> colors(n);
  for (unsigned int i = 0; i < n; ++i)
  {
    colors[i] = PartColor(model, i);
  }
  if (!em.Enabled || targets.empty())
  {
    return colors;
  }
  std::vector<Rgb> context, own;
  for (unsigned int i = 0; i < n; ++i)
  {
    if (!target[i])
    {
      colors[i] = DeemphasiseColor(colors[i], em.Desaturation, em.Lighten, em.Paper);
      context.push_back(colors[i]);
    }
  }
  // The cut surfaces are context too (drawn next to the targets).
  if (em.ColorCutSurfaces)
  {
    if (em.CutSurfaces == EmphasisStyle::CutSurfaceMode::Fixed)
    {
      context.push_back(em.CutSurfaceColor);
    }
    else
    {
      for (const Rgb& c : std::vector<Rgb>(context))
      {
        context.push_back(DarkenColor(c, em.CutSurfaceDarken));
      }
    }
  }
  for (int i : targets)
  {
    own.push_back(colors[i]);
  }
  std::vector<Rgb> chosen = own;
  if (em.Highlight == EmphasisStyle::HighlightMode::Auto)
  {
    chosen = ChooseTargetColors(own, context);
  }
  else if (em.Highlight == EmphasisStyle::HighlightMode::Fixed)
  {
    std::fill(chosen.begin(), chosen.end(), em.HighlightColor);
  }
  for (size_t k = 0; k < targets.size(); ++k)
  {
    colors[targets[k]] = chosen[k];
  }
  return colors;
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
  const std::vector<std::array<double, 3>> colors = EmphasisColors(model, em);
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh)
    {
      continue;
    }
    std::array<double, 3> color = colors[i];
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
      }
    }
    entry->Used = true;
    // The pass's flags, set at every call (a cached actor may have become a target).
    for (vtkActor* a : { entry->Outer.Get(), entry->Cut.Get() })
    {
      if (!a)
      {
        continue;
      }
      // The keys the passes keep there (vtkOpenGLRenderPass::RenderPasses()) stay.
      vtkInformation* keys = a->GetPropertyKeys();
      if (!keys)
      {
        vtkNew<vtkInformation> made;
        a->SetPropertyKeys(made);
        keys = made;
      }
      const int cut = a == entry->Cut.Get() ? 1 : 0;
      if (!keys->Has(vtkCwIllustrationPass::CUT_SURFACE()) ||
        keys->Get(vtkCwIllustrationPass::CUT_SURFACE()) != cut)
      {
        keys->Set(vtkCwIllustrationPass::CUT_SURFACE(), cut);
      }
      const int t = target[i] ? 1 : 0;
      if (!keys->Has(vtkCwIllustrationPass::TARGET()) ||
        keys->Get(vtkCwIllustrationPass::TARGET()) != t)
      {
        keys->Set(vtkCwIllustrationPass::TARGET(), t);
      }
    }
    vtkActor* outer = entry->Outer;
    outer->GetProperty()->SetColor(color.data());
    outer->GetProperty()->SetOpacity(1.0);
    renderer->AddActor(outer);
    vtkActor* cut = entry->Cut;
    if (!cut)
    {
      continue;
    }
    // Cut faces: a darker tone of the part's drawn colour, or the one configured colour.
    std::array<double, 3> cutColor = color;
    if (em.ColorCutSurfaces)
    {
      cutColor = em.CutSurfaces == EmphasisStyle::CutSurfaceMode::Fixed
        ? em.CutSurfaceColor
        : DarkenColor(color, em.CutSurfaceDarken);
    }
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
  bool Hosted = false; ///< Window is the caller's: shared, never finalized here
};

PartIdRenderer::PartIdRenderer()
  : Impl(new Internals)
{
}

PartIdRenderer::PartIdRenderer(vtkRenderWindow* host)
  : Impl(new Internals)
{
  this->Impl->Window = host;
  this->Impl->Hosted = host != nullptr;
}

PartIdRenderer::~PartIdRenderer()
{
  Internals& d = *this->Impl;
  if (d.Hosted)
  {
    if (d.Renderer)
    {
      d.Window->RemoveRenderer(d.Renderer); // releases its GL resources in the host's context
    }
  }
  else if (d.Window)
  {
    d.Window->Finalize();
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
  // In a host window only this renderer draws; the host's own are put back as they were.
  std::vector<std::pair<vtkRenderer*, vtkTypeBool>> others;
  if (d.Hosted)
  {
    vtkRendererCollection* all = d.Window->GetRenderers();
    all->InitTraversal();
    while (vtkRenderer* r = all->GetNextItem())
    {
      if (r != d.Renderer)
      {
        others.emplace_back(r, r->GetDraw());
        r->DrawOff();
      }
    }
    d.Renderer->DrawOn();
  }
  d.Window->Render();
  vtkSmartPointer<vtkImageData> image = Grab(d.Window, false);
  if (d.Hosted)
  {
    d.Renderer->DrawOff();
    for (const auto& [r, draw] : others)
    {
      r->SetDraw(draw);
    }
  }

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

namespace
{
/// The outline's width as drawn (EmphasisStyle::OutlineWidth within its documented range).
double OutlineWidthOf(const EmphasisStyle& emphasis)
{
  return std::min(std::max(emphasis.OutlineWidth, 0.5), 8.0);
}
/// The outline's ink for a target: a dark tone of its own drawn colour.
std::array<double, 3> OutlineInk(const std::array<double, 3>& drawn)
{
  return DarkenColor(drawn, 0.55);
}
} // namespace

vtkSmartPointer<vtkProp> AddOutlineOverlay(vtkRenderer* renderer,
  vtkPartitionedDataSetCollection* model, const PartIdImage& ids, const EmphasisStyle& emphasis,
  long* pixels)
{
  if (pixels)
  {
    *pixels = 0;
  }
  const std::vector<int> targets = PartIndices(model, emphasis.Targets);
  if (!renderer || !emphasis.Enabled || !emphasis.Outline || targets.empty() || ids.Width <= 0 ||
    ids.Height <= 0)
  {
    return nullptr;
  }
  const std::vector<std::array<double, 3>> colors = EmphasisColors(model, emphasis);
  const int w = ids.Width, h = ids.Height;
  vtkNew<vtkImageData> image;
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  auto* px = static_cast<unsigned char*>(image->GetScalarPointer()); // every byte set below
  // Each target's ring composited "over" the ones before, as DrawOutline blends them one after
  // the other onto a picture: the overlay over the view gives the picture's pixels.
  std::vector<float> rgba(size_t(4) * w * h, 0.0f);
  bool any = false;
  for (int t : targets)
  {
    const std::vector<float> coverage = OutlineCoverage(ids, { t }, OutlineWidthOf(emphasis));
    const std::array<double, 3> ink = OutlineInk(colors[t]);
    for (size_t k = 0; k < coverage.size(); ++k)
    {
      const float a = coverage[k];
      if (a <= 0)
      {
        continue;
      }
      any = true;
      float* o = &rgba[4 * k];
      const float alpha = a + o[3] * (1 - a);
      for (int c = 0; c < 3; ++c)
      {
        o[c] = (float(ink[c]) * a + o[c] * o[3] * (1 - a)) / alpha;
      }
      o[3] = alpha;
    }
  }
  if (!any)
  {
    return nullptr;
  }
  if (pixels)
  {
    for (size_t k = 0; k < rgba.size(); k += 4)
    {
      *pixels += rgba[k + 3] > 0 ? 1 : 0;
    }
  }
  for (size_t k = 0; k < rgba.size(); ++k)
  {
    px[k] = static_cast<unsigned char>(std::lround(std::min(1.0f, std::max(0.0f, rgba[k])) * 255));
  }
  // A quad over the whole viewport, one texel per pixel (nearest: the ring's own edge).
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0, 0, 0);
  corners->InsertNextPoint(w, 0, 0);
  corners->InsertNextPoint(w, h, 0);
  corners->InsertNextPoint(0, h, 0);
  vtkNew<vtkCellArray> quad;
  const vtkIdType cell[4] = { 0, 1, 2, 3 };
  quad->InsertNextCell(4, cell);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  const float uv[8] = { 0, 0, 1, 0, 1, 1, 0, 1 };
  for (int k = 0; k < 4; ++k)
  {
    tcoords->InsertNextTuple(uv + 2 * k);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(corners);
  poly->SetPolys(quad);
  poly->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(poly);
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOff();
  texture->SetColorModeToDirectScalars();
  vtkNew<vtkTexturedActor2D> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->PickableOff();
  renderer->AddActor2D(actor);
  return vtkSmartPointer<vtkProp>(actor.GetPointer());
}

LabelReport AddLabels(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model,
  const PartIdImage& ids, const LabelStyle& style)
{
  LabelReport report;
  report.Parts = LabelledParts(model, ids, style);
  report.Anchors = ChooseLabelAnchors(ids, report.Parts);

  const int dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;
  std::vector<vtkSmartPointer<vtkTextProperty>> texts;
  std::vector<LabelRequest> requests;
  std::vector<size_t> requestOf; // label index per request
  std::vector<std::array<int, 4>> boxes(report.Parts.size());
  // The box behind a label: its text box grown by this many pixels each side.
  const int pad = style.BackgroundOpacity > 0 ? 2 : 0;
  for (size_t k = 0; k < report.Parts.size(); ++k)
  {
    auto text = vtkSmartPointer<vtkTextProperty>::New();
    const bool strong = IsEmphasized(model, style, report.Parts[k]);
    SetUpLabelText(text, style, strong);
    if (style.BackgroundOpacity > 0)
    {
      text->SetBackgroundColor(0.97, 0.95, 0.91);
      text->SetBackgroundOpacity(std::min(style.BackgroundOpacity, 1.0));
    }
    texts.push_back(text);
    report.Texts.push_back(LabelText(model, report.Parts[k]));
    boxes[k] = TextBox(text, report.Texts[k], dpi);
    const std::array<int, 4>& bbox = boxes[k];
    if (report.Anchors[k].VisiblePixels == 0)
    {
      continue;
    }
    LabelRequest r;
    r.AnchorX = report.Anchors[k].X;
    r.AnchorY = report.Anchors[k].Y;
    r.Width = bbox[1] - bbox[0] + 1 + 2 * pad;
    r.Height = bbox[3] - bbox[2] + 1 + 2 * pad;
    requests.push_back(r);
    requestOf.push_back(k);
  }
  LabelLayoutParameters par;
  par.ImageWidth = ids.Width;
  par.ImageHeight = ids.Height;
  par.Margin = style.Margin;
  par.Gap = style.Gap;
  par.Spacing = style.Spacing;
  // A label never covers a target: laid out beside the whole silhouette, and where that puts a
  // label over a target (a framed picture leaves no room beside the model), beside the
  // targets' silhouette alone; a label still over a target is dropped.
  const std::vector<int> targets = PartIndices(model, style.Emphasized);
  auto coversTarget = [&](const LabelPlacement& q)
  {
    if (targets.empty())
    {
      return false;
    }
    const int x0 = std::max(0, int(std::floor(q.X))), x1 = std::min(ids.Width, int(q.X + q.Width));
    const int y0 = std::max(0, int(std::floor(q.Y))),
              y1 = std::min(ids.Height, int(q.Y + q.Height));
    for (int y = y0; y < y1; ++y)
    {
      for (int x = x0; x < x1; ++x)
      {
        const int id = ids.At(x, y);
        if (id >= 0 && std::find(targets.begin(), targets.end(), id) != targets.end())
        {
          return true;
        }
      }
    }
    return false;
  };
  SilhouetteProfile profile = ComputeSilhouetteProfile(ids);
  std::vector<LabelPlacement> placed = LayoutLabels(requests, &profile, par);
  if (std::any_of(placed.begin(), placed.end(),
        [&](const LabelPlacement& q) { return q.Placed && coversTarget(q); }))
  {
    PartIdImage only = ids;
    for (int& id : only.Ids)
    {
      if (id >= 0 && std::find(targets.begin(), targets.end(), id) == targets.end())
      {
        id = -1;
      }
    }
    profile = ComputeSilhouetteProfile(only);
    placed = LayoutLabels(requests, &profile, par);
  }
  // Nor does another part's leader cross a target (a line over the part the picture is about
  // reads as an edge of it): such a label moves to the other column, and is dropped if its
  // leader still crosses a target there.
  auto crossesTarget = [&](size_t q)
  {
    if (!placed[q].Placed || targets.empty() ||
      std::find(targets.begin(), targets.end(), report.Parts[requestOf[q]]) != targets.end())
    {
      return false;
    }
    const double ax = requests[q].AnchorX, ay = requests[q].AnchorY;
    const std::array<double, 2> end = LeaderEnd(placed[q], ax, ay);
    return SegmentPixelsOnParts(ids, targets, ax, ay, end[0], end[1]) > 0;
  };
  for (int round = 0; round < 3; ++round) // a move can bring another leader over a target
  {
    bool moved = false;
    for (size_t q = 0; q < placed.size(); ++q)
    {
      if (requests[q].Side < 0 && crossesTarget(q))
      {
        requests[q].Side = placed[q].Left ? 1 : 0;
        moved = true;
      }
    }
    if (!moved)
    {
      break;
    }
    placed = LayoutLabels(requests, &profile, par);
  }
  for (size_t q = 0; q < placed.size(); ++q)
  {
    if (placed[q].Placed && (coversTarget(placed[q]) || crossesTarget(q)))
    {
      placed[q].Placed = false;
    }
  }
  // An emphasized label the columns could not take (a target filling the picture's width)
  // goes above or below the picture's content instead, at its anchor's x, where it covers no
  // target and no other label.
  for (size_t q = 0; q < placed.size(); ++q)
  {
    if (placed[q].Placed || !IsEmphasized(model, style, report.Parts[requestOf[q]]))
    {
      continue;
    }
    const LabelRequest& r = requests[q];
    const double x = std::min(
      std::max(r.AnchorX - 0.5 * r.Width, style.Margin), ids.Width - style.Margin - r.Width);
    for (double y : { ids.Height - style.Margin - r.Height, style.Margin })
    {
      LabelPlacement p;
      p.Placed = true;
      p.Left = r.AnchorX < 0.5 * ids.Width;
      p.X = x;
      p.Y = y;
      p.Width = r.Width;
      p.Height = r.Height;
      p.LeaderX = r.AnchorX;
      p.LeaderY = y > r.AnchorY ? y : y + r.Height;
      bool free = x >= 0 && !coversTarget(p);
      for (size_t o = 0; free && o < placed.size(); ++o)
      {
        free = !(o != q && placed[o].Placed && LabelsOverlap(placed[o], p));
      }
      if (free)
      {
        placed[q] = p;
        break;
      }
    }
  }

  report.Placements.assign(report.Parts.size(), LabelPlacement());
  std::vector<vtkSmartPointer<vtkTextActor>> labelActors;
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
    label->GetTextProperty()->ShallowCopy(texts[k]);
    label->SetPosition(placed[q].X + pad - boxes[k][0], placed[q].Y + pad - boxes[k][2]);
    labelActors.push_back(label);
    // The leader meets the label's edge nearest its anchor (a label over the model, in a
    // framed picture, may have its anchor beside or below it rather than inwards).
    const double ax = requests[q].AnchorX, ay = requests[q].AnchorY;
    const std::array<double, 2> end = LeaderEnd(placed[q], ax, ay);
    const double lx = end[0], ly = end[1];
    report.Placements[k].LeaderX = lx;
    report.Placements[k].LeaderY = ly;
    const vtkIdType a = points->InsertNextPoint(ax, ay, 0);
    const vtkIdType b = points->InsertNextPoint(lx, ly, 0);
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
  // After the leaders: a label's box hides a leader that passes under it.
  for (vtkTextActor* label : labelActors)
  {
    renderer->AddActor2D(label);
  }
  return report;
}

namespace
{

/// The screen rectangle, through the renderer's camera at width x height, of the points of the
/// given parts' cells (every part when parts is empty) -- only of their cut faces (cells flagged
/// "cut_surface") when cutFacesOnly; empty when there are none or a point lies behind the camera.
ScreenRect ProjectedRect(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model, int width,
  int height, const std::vector<int>& parts, bool cutFacesOnly)
{
  vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    double(width) / std::max(height, 1), -1, 1);
  double x0 = VTK_DOUBLE_MAX, y0 = VTK_DOUBLE_MAX, x1 = -VTK_DOUBLE_MAX, y1 = -VTK_DOUBLE_MAX;
  vtkNew<vtkIdList> ids;
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    if (!parts.empty() && std::find(parts.begin(), parts.end(), int(i)) == parts.end())
    {
      continue;
    }
    vtkPolyData* mesh = GetPartMesh(model, i);
    vtkDataArray* flags = mesh ? mesh->GetCellData()->GetArray(CutSurfaceArrayName()) : nullptr;
    if (!mesh ||
      (cutFacesOnly && (!flags || flags->GetNumberOfTuples() != mesh->GetNumberOfCells())))
    {
      continue;
    }
    std::vector<char> seen(mesh->GetNumberOfPoints(), 0);
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      if (cutFacesOnly && flags->GetTuple1(c) < 0.5)
      {
        continue;
      }
      mesh->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        const vtkIdType pt = ids->GetId(k);
        if (seen[pt])
        {
          continue;
        }
        seen[pt] = 1;
        double p[4] = { 0, 0, 0, 1 };
        mesh->GetPoint(pt, p);
        double q[4];
        m->MultiplyPoint(p, q);
        if (!(q[3] > 1e-12))
        {
          return {};
        }
        const double px = 0.5 * (q[0] / q[3] + 1.0) * width;
        const double py = 0.5 * (q[1] / q[3] + 1.0) * height;
        x0 = std::min(x0, px);
        x1 = std::max(x1, px);
        y0 = std::min(y0, py);
        y1 = std::max(y1, py);
      }
    }
  }
  if (x0 > x1)
  {
    return {};
  }
  return { std::max(x0, 0.0), std::max(y0, 0.0), std::min(x1, double(width)),
    std::min(y1, double(height)) };
}

/// Turns the renderer's camera so that picture point (cx, cy) comes to the centre, then zooms
/// by zoom (the view angle, or the parallel scale, shrinks). A perspective camera turns about
/// its position (a rotation maps every depth alike: panning it would move a near target more
/// than the focal plane, and the zoom would magnify the miss); a parallel one pans.
void PanAndZoom(vtkRenderer* renderer, double cx, double cy, double zoom, int width, int height)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  double pos[3], focal[3], up[3], dop[3];
  camera->GetPosition(pos);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(dop);
  double right[3];
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up);
  vtkMath::Normalize(up);
  const double distance = camera->GetDistance();
  const double dx = cx - 0.5 * width, dy = cy - 0.5 * height;
  if (camera->GetParallelProjection())
  {
    const double perPixel = 2.0 * camera->GetParallelScale() / std::max(height, 1);
    for (int k = 0; k < 3; ++k)
    {
      const double d = (dx * right[k] + dy * up[k]) * perPixel;
      pos[k] += d;
      focal[k] += d;
    }
    camera->SetPosition(pos);
    camera->SetFocalPoint(focal);
  }
  else
  {
    // The ray through (cx, cy): on the image plane at unit distance, a pixel is
    // 2 tan(angle / 2) / height.
    const double perPixel = 2.0 *
      std::tan(0.5 * vtkMath::RadiansFromDegrees(camera->GetViewAngle())) / std::max(height, 1);
    double ray[3];
    for (int k = 0; k < 3; ++k)
    {
      ray[k] = dop[k] + perPixel * (dx * right[k] + dy * up[k]);
    }
    vtkMath::Normalize(ray);
    for (int k = 0; k < 3; ++k)
    {
      focal[k] = pos[k] + distance * ray[k];
    }
    // The picture's up stays up: the new up is the old one made orthogonal to the ray.
    double newRight[3], newUp[3];
    vtkMath::Cross(ray, up, newRight);
    vtkMath::Normalize(newRight);
    vtkMath::Cross(newRight, ray, newUp);
    camera->SetFocalPoint(focal);
    camera->SetViewUp(newUp);
  }
  camera->Zoom(zoom);
  renderer->ResetCameraClippingRange();
}

CameraParameters CurrentCamera(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  CameraParameters c;
  camera->GetPosition(c.Position.data());
  camera->GetFocalPoint(c.FocalPoint.data());
  camera->GetViewUp(c.ViewUp.data());
  c.ViewAngle = camera->GetViewAngle();
  return c;
}

/// The widest label the style would draw for these parts, pixels; with no ID render yet
/// (ids empty), of the emphasized labels (the targets') alone.
double WidestLabel(
  vtkPartitionedDataSetCollection* model, const PartIdImage& ids, const LabelStyle& style, int dpi)
{
  double widest = 0;
  const std::vector<long> counts = ids.CountPixels(int(GetNumberOfParts(model)));
  const std::vector<int> parts =
    ids.Ids.empty() ? PartIndices(model, style.Emphasized) : LabelledParts(model, ids, style);
  for (int i : parts)
  {
    if (!ids.Ids.empty() && counts[i] == 0)
    {
      continue; // hidden: no label
    }
    vtkNew<vtkTextProperty> text;
    SetUpLabelText(text, style, IsEmphasized(model, style, i));
    const std::array<int, 4> box = TextBox(text, LabelText(model, i), dpi);
    widest = std::max(widest, double(box[1] - box[0] + 1));
  }
  return widest;
}

} // namespace

vtkSmartPointer<vtkImageData> RenderIllustration(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, const IllustrationStyle& style, CameraParameters* usedCamera,
  LabelReport* labels)
{
  IllustrationReport report;
  vtkSmartPointer<vtkImageData> image =
    RenderIllustration(model, options, style, report, usedCamera);
  if (labels)
  {
    *labels = std::move(report.Labels);
  }
  return image;
}

vtkSmartPointer<vtkImageData> RenderIllustration(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, const IllustrationStyle& style, IllustrationReport& report,
  CameraParameters* usedCamera)
{
  const std::vector<int> targets = PartIndices(model, style.Emphasis.Targets);
  const bool frame = style.Framing.Mode == FramingStyle::FramingMode::Targets && !targets.empty();
  const bool outline = style.Emphasis.Enabled && style.Emphasis.Outline && !targets.empty();
  const bool callouts = style.Callouts.Enabled && !targets.empty();
  // The targets are measured in every picture (report.Targets): one ID render more.
  if (!style.Illustrative && !style.Labels.Enabled && targets.empty())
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
  CameraParameters cam = ApplyRenderCamera(renderer, model, options);
  RenderOptions idOptions = options;
  idOptions.Azimuth = 0;
  idOptions.Elevation = 0;
  idOptions.Camera = cam;
  // In the picture's own window and GL context; gone before that context is.
  auto idRenderer = std::make_unique<PartIdRenderer>(window.GetPointer());
  PartIdImage ids;
  bool haveIds = false;
  const int dpi = window->GetDPI();

  if (frame)
  {
    // The targets' whole projection (cut already: what is left of them shows), not an ID
    // render: one render less per picture.
    const ScreenRect targetRect =
      ProjectedRect(renderer, model, options.Width, options.Height, targets, false);
    const ScreenRect cutRect =
      ProjectedRect(renderer, model, options.Width, options.Height, {}, true);
    // Room for the label columns beside the framed content, when that leaves it half the
    // picture; else the labels go over the context (never over a target).
    ScreenRect available;
    if (style.Labels.Enabled)
    {
      const double side =
        WidestLabel(model, ids, style.Labels, dpi) + style.Labels.Gap + style.Labels.Margin;
      if (options.Width - 2 * side >= 0.5 * options.Width)
      {
        available = { side, 0.06 * options.Height, options.Width - side, 0.94 * options.Height };
      }
    }
    FramingParameters fp;
    fp.MinimumTargetExtent = style.Framing.MinimumTargetExtent;
    fp.MaximumTargetExtent = style.Framing.MaximumTargetExtent;
    const Framing f =
      FrameTargets(targetRect, cutRect, options.Width, options.Height, available, fp);
    report.FramingZoom = f.Zoom;
    if (f.Changed())
    {
      PanAndZoom(renderer, f.CenterX, f.CenterY, f.Zoom, options.Width, options.Height);
      cam = CurrentCamera(renderer);
      idOptions.Camera = cam;
    }
  }
  if (style.Labels.Enabled || !targets.empty())
  {
    if (!haveIds)
    {
      ids = idRenderer->Render(model, idOptions);
      haveIds = true;
    }
    if (style.Labels.Enabled && style.Labels.FitView && !frame)
    {
      // Room for the widest label, its gap and the margin on each side of the silhouette.
      const double widest = WidestLabel(model, ids, style.Labels, dpi);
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
        cam.ViewAngle = renderer->GetActiveCamera()->GetViewAngle();
        idOptions.Camera = cam;
        ids = idRenderer->Render(model, idOptions);
      }
    }
  }
  if (usedCamera)
  {
    *usedCamera = cam;
  }
  if (style.Labels.Enabled)
  {
    report.Labels = AddLabels(renderer, model, ids, style.Labels);
  }
  window->Render();
  vtkSmartPointer<vtkImageData> image = Grab(window, false);
  idRenderer.reset();
  // Release the pass's textures while the context is current.
  window->Finalize();

  auto* px = static_cast<unsigned char*>(image->GetScalarPointer());
  const int nc = image->GetNumberOfScalarComponents();
  if (outline)
  {
    const std::vector<std::array<double, 3>> colors = EmphasisColors(model, style.Emphasis);
    for (int t : targets)
    {
      // A dark tone of the target's own drawn colour.
      report.OutlinePixels +=
        DrawOutline(px, nc, ids, { t }, OutlineInk(colors[t]), OutlineWidthOf(style.Emphasis));
    }
  }
  if (haveIds && !targets.empty())
  {
    report.Targets = MeasureTargetLegibility(px, nc, ids, targets);
  }
  if (callouts)
  {
    for (size_t k = 0; k < targets.size(); ++k)
    {
      const TargetLegibility& m = report.Targets[k];
      // Framed on the targets, a target the framing could not bring to its minimum size (the
      // zoom is bounded) gets a callout too.
      const double small = frame
        ? std::max(style.Callouts.MaximumExtent, 0.8 * style.Framing.MinimumTargetExtent)
        : style.Callouts.MaximumExtent;
      if (m.Pixels == 0 || m.Extent >= small)
      {
        continue;
      }
      const ScreenRect rect{ m.X0, m.Y0, m.X1, m.Y1 };
      CalloutPlacement place = PlaceCallout(ids, rect, style.Callouts.RadiusFraction);
      if (!place.Placed)
      {
        continue;
      }
      // The inset: the same camera panned to the target and zoomed so that it spans
      // InsetTargetExtent of the inset's diameter; no labels, framing or callouts of its own.
      const int side = std::max(8, static_cast<int>(std::lround(2 * place.Radius)));
      vtkNew<vtkRenderer> insetCam;
      vtkCamera* c = insetCam->GetActiveCamera();
      c->SetPosition(cam.Position.data());
      c->SetFocalPoint(cam.FocalPoint.data());
      c->SetViewUp(cam.ViewUp.data());
      c->SetViewAngle(cam.ViewAngle);
      const double magnify = std::min(
        style.Callouts.InsetTargetExtent * side / std::max(m.X1 - m.X0, m.Y1 - m.Y0), 40.0);
      // Zoom relative to the main picture's scale: the inset is side pixels high.
      PanAndZoom(insetCam, 0.5 * (m.X0 + m.X1), 0.5 * (m.Y0 + m.Y1),
        magnify * options.Height / double(side), options.Width, options.Height);
      RenderOptions insetOptions;
      insetOptions.Width = insetOptions.Height = side;
      insetOptions.Background = options.Background;
      insetOptions.Camera = CurrentCamera(insetCam);
      IllustrationStyle insetStyle = style;
      insetStyle.Framing.Mode = FramingStyle::FramingMode::Model;
      insetStyle.Callouts.Enabled = false;
      insetStyle.Labels.Enabled = false;
      IllustrationReport insetReport;
      vtkSmartPointer<vtkImageData> inset =
        RenderIllustration(model, insetOptions, insetStyle, insetReport);
      DrawCallout(px, options.Width, options.Height, nc,
        static_cast<unsigned char*>(inset->GetScalarPointer()), side,
        inset->GetNumberOfScalarComponents(), place, { 0.15, 0.15, 0.15 });
      report.Callouts.push_back(place);
      report.CalloutTargets.push_back(targets[k]);
    }
    if (!report.Callouts.empty())
    {
      image->Modified();
    }
  }
  if (outline)
  {
    image->Modified();
  }
  return image;
}

} // namespace cw
