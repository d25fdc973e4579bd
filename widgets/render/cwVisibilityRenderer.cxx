#include "cwVisibilityRenderer.h"

#include "cwModel.h"
#include "cwModelRenderer.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>

namespace cw
{

struct VisibilityRenderer::Internals
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  std::vector<vtkSmartPointer<vtkActor>> Actors; // per part, null for empty parts
  std::vector<std::array<int, 4>> Rects;         // projected bounds x0, x1, y0, y1
  int Width = 0, Height = 0, Renders = 0;
};

VisibilityRenderer::VisibilityRenderer(
  vtkPartitionedDataSetCollection* model, const CameraParameters& camera, int width, int height)
  : I(new Internals)
{
  this->I->Width = width;
  this->I->Height = height;
  const unsigned int n = GetNumberOfParts(model);
  this->I->Renderer->SetBackground(0, 0, 0);
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh || mesh->GetNumberOfCells() == 0)
    {
      this->I->Actors.push_back(nullptr);
      continue;
    }
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(mesh);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const unsigned int code = i + 1; // index + 1 in 24 bits, as cw::RenderPartIds
    actor->GetProperty()->SetColor(
      (code & 0xff) / 255.0, ((code >> 8) & 0xff) / 255.0, ((code >> 16) & 0xff) / 255.0);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetAmbient(0.0);
    actor->GetProperty()->SetDiffuse(1.0);
    actor->GetProperty()->SetSpecular(0.0);
    actor->GetProperty()->BackfaceCullingOff();
    this->I->Renderer->AddActor(actor);
    this->I->Actors.push_back(actor);
  }
  this->I->Window->SetOffScreenRendering(1);
  this->I->Window->SetMultiSamples(0);
  this->I->Window->SetSize(width, height);
  this->I->Window->AddRenderer(this->I->Renderer);
  ApplyCamera(this->I->Renderer, camera, 0.0, 0.0);

  // Projected bounding boxes, for batching the alone renders.
  for (unsigned int i = 0; i < n; ++i)
  {
    std::array<int, 4> r = { { width, -1, height, -1 } };
    if (this->I->Actors[i])
    {
      double b[6];
      GetPartMesh(model, i)->GetBounds(b);
      for (int c = 0; c < 8; ++c)
      {
        double p[3] = { b[c & 1 ? 1 : 0], b[c & 2 ? 3 : 2], b[c & 4 ? 5 : 4] };
        this->I->Renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
        this->I->Renderer->WorldToDisplay();
        double d[3];
        this->I->Renderer->GetDisplayPoint(d);
        r[0] = std::min(r[0], static_cast<int>(std::floor(d[0])) - 2);
        r[1] = std::max(r[1], static_cast<int>(std::ceil(d[0])) + 2);
        r[2] = std::min(r[2], static_cast<int>(std::floor(d[1])) - 2);
        r[3] = std::max(r[3], static_cast<int>(std::ceil(d[1])) + 2);
      }
    }
    this->I->Rects.push_back(r);
  }
}

VisibilityRenderer::~VisibilityRenderer() = default;

int VisibilityRenderer::NumberOfParts() const
{
  return static_cast<int>(this->I->Actors.size());
}

int VisibilityRenderer::GetRenders() const
{
  return this->I->Renders;
}

PartIndexImage VisibilityRenderer::Render(const std::vector<int>& parts)
{
  const int n = this->NumberOfParts();
  std::vector<char> on(n, 0);
  for (int p : parts)
  {
    if (p >= 0 && p < n)
    {
      on[p] = 1;
    }
  }
  for (int i = 0; i < n; ++i)
  {
    if (this->I->Actors[i])
    {
      this->I->Actors[i]->SetVisibility(on[i]);
    }
  }
  this->I->Renderer->ResetCameraClippingRange();
  this->I->Window->Render();
  ++this->I->Renders;
  vtkNew<vtkUnsignedCharArray> pixels;
  const int w = this->I->Width, h = this->I->Height;
  this->I->Window->GetPixelData(0, 0, w - 1, h - 1, 0, pixels);
  PartIndexImage image;
  image.Width = w;
  image.Height = h;
  image.Ids.assign(static_cast<size_t>(w) * h, -1);
  const unsigned char* px = pixels->GetPointer(0);
  const int nc = pixels->GetNumberOfComponents();
  for (size_t k = 0; k < image.Ids.size(); ++k)
  {
    const unsigned int code = px[k * nc] | (px[k * nc + 1] << 8) | (px[k * nc + 2] << 16);
    if (code > 0 && code <= static_cast<unsigned int>(n))
    {
      image.Ids[k] = static_cast<int>(code) - 1;
    }
  }
  return image;
}

std::vector<long> VisibilityRenderer::AlonePixelCounts()
{
  const int n = this->NumberOfParts();
  std::vector<long> counts(n, 0);
  std::vector<int> left;
  for (int i = 0; i < n; ++i)
  {
    const auto& r = this->I->Rects[i];
    if (this->I->Actors[i] && r[1] >= 0 && r[0] < this->I->Width && r[3] >= 0 &&
      r[2] < this->I->Height)
    {
      left.push_back(i);
    }
  }
  // Greedy batches of parts whose projected boxes are pairwise disjoint.
  while (!left.empty())
  {
    std::vector<int> batch, rest;
    for (int i : left)
    {
      const auto& a = this->I->Rects[i];
      bool free = true;
      for (int j : batch)
      {
        const auto& b = this->I->Rects[j];
        if (a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3])
        {
          free = false;
          break;
        }
      }
      (free ? batch : rest).push_back(i);
    }
    const std::vector<long> c = this->Render(batch).CountPixels(n);
    for (int i : batch)
    {
      counts[i] = c[i];
    }
    left.swap(rest);
  }
  return counts;
}

OcclusionGraph ComputeVisibilityGraph(vtkPartitionedDataSetCollection* model,
  const CameraParameters& camera, int width, int height, const OcclusionGraphParameters& parameters)
{
  VisibilityRenderer renderer(model, camera, width, height);
  OcclusionGraph graph = ComputeOcclusionGraph(renderer, parameters);
  graph.Renders = renderer.GetRenders();
  return graph;
}

} // namespace cw
