#include "cwRigRenderer.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTubeFilter.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>

namespace cw
{

namespace
{

Vec3 Add(const Vec3& a, const Vec3& b, double s = 1.0)
{
  return { a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2] };
}

double Distance(const Vec3& a, const Vec3& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/// Polylines of one colour, drawn as tubes (GL line widths are not portable; tubes also shade).
class LineSet
{
public:
  void AddPolyline(const std::vector<Vec3>& points)
  {
    std::vector<vtkIdType> ids;
    for (const Vec3& p : points)
    {
      // vtkTubeFilter cannot frame a zero-length segment.
      if (!ids.empty() && Distance(p, this->Last) <= 0.0)
      {
        continue;
      }
      ids.push_back(this->Points->InsertNextPoint(p.data()));
      this->Last = p;
    }
    if (ids.size() >= 2)
    {
      this->Lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }

  void AddSegment(const Vec3& a, const Vec3& b) { this->AddPolyline({ a, b }); }

  void AddTo(vtkRenderer* renderer, const std::array<double, 3>& rgb, double radius) const
  {
    if (this->Lines->GetNumberOfCells() == 0)
    {
      return;
    }
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(this->Points);
    lines->SetLines(this->Lines);
    vtkNew<vtkTubeFilter> tubes;
    tubes->SetInputData(lines);
    tubes->SetRadius(radius);
    tubes->SetNumberOfSides(8);
    tubes->CappingOn();
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(tubes->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetAmbient(0.3);
    actor->GetProperty()->SetDiffuse(0.7);
    actor->GetProperty()->SetSpecular(0.0);
    renderer->AddActor(actor);
  }

private:
  vtkNew<vtkPoints> Points;
  vtkNew<vtkCellArray> Lines;
  Vec3 Last{ { 0, 0, 0 } };
};

std::array<Vec3, 8> BoxCorners(const RigBoxFrame& f)
{
  std::array<Vec3, 8> corners;
  for (int c = 0; c < 8; ++c)
  {
    Vec3 p = f.Origin;
    for (int k = 0; k < 3; ++k)
    {
      p = Add(p, f.Axes[k], (c >> k) & 1 ? f.ExtentMax[k] : f.ExtentMin[k]);
    }
    corners[c] = p;
  }
  return corners;
}

void AddBoxEdges(LineSet& lines, const RigBoxFrame& f)
{
  const auto c = BoxCorners(f);
  // Corner index bit k set = at ExtentMax along axis k; an edge joins corners one bit apart.
  for (int i = 0; i < 8; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!((i >> k) & 1))
      {
        lines.AddSegment(c[i], c[i | (1 << k)]);
      }
    }
  }
}

/// Two unit vectors completing d (unit) to an orthonormal frame.
void Perpendiculars(const Vec3& d, Vec3& u, Vec3& v)
{
  const Vec3 ref = std::fabs(d[0]) < 0.9 ? Vec3{ { 1, 0, 0 } } : Vec3{ { 0, 1, 0 } };
  u = { d[1] * ref[2] - d[2] * ref[1], d[2] * ref[0] - d[0] * ref[2],
    d[0] * ref[1] - d[1] * ref[0] };
  const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  u = { u[0] / n, u[1] / n, u[2] / n };
  v = { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0] };
}

void ExpandBounds(vtkBoundingBox& box, const Vec3& p)
{
  box.AddPoint(p[0], p[1], p[2]);
}

void SetupCamera(vtkRenderer* renderer, const CameraParameters& cam, const RenderOptions& options,
  CameraParameters* usedCamera)
{
  // As RenderModel does, so a rig render and a plain render with the same options line up.
  const CameraParameters used = ApplyCamera(renderer, cam, options.Azimuth, options.Elevation);
  if (usedCamera)
  {
    *usedCamera = used;
  }
}

} // namespace

double RigOverlaySize(const Rig& rig)
{
  vtkBoundingBox box;
  for (const RigPart& part : rig.Parts)
  {
    if (part.HasFrame)
    {
      for (const Vec3& c : BoxCorners(part.Frame))
      {
        ExpandBounds(box, c);
      }
    }
    if (part.Type == PartType::LongTube)
    {
      for (const Vec3& p : part.Tube.Points)
      {
        ExpandBounds(box, p);
      }
    }
    if (part.Type == PartType::ShortTube)
    {
      ExpandBounds(box, part.Cylinder.Origin);
      ExpandBounds(box, Add(part.Cylinder.Origin, part.Cylinder.Direction, part.Cylinder.Length));
    }
  }
  return box.IsValid() && box.GetDiagonalLength() > 0 ? box.GetDiagonalLength() : 1.0;
}

void AddRigActors(vtkRenderer* renderer, const Rig& rig, const RigOverlayStyle& style)
{
  const double size = style.Size > 0 ? style.Size : RigOverlaySize(rig);
  const double radius = 0.003 * size;
  const double glyph = 0.04 * size;

  LineSet curves, normals, binormals, cylinderAxes, cylinders, boxes;
  std::array<LineSet, 3> boxAxes;
  for (const RigPart& part : rig.Parts)
  {
    switch (part.Type)
    {
      case PartType::LongTube:
      {
        const RigTubeAxis& t = part.Tube;
        curves.AddPolyline(t.Points);
        const size_t n = t.Points.size();
        if (n < 2 || t.Normals.size() != n || t.Binormals.size() != n)
        {
          break;
        }
        for (int k = 0; k < 5; ++k)
        {
          const size_t i = static_cast<size_t>(std::lround(k * (n - 1) / 4.0));
          normals.AddSegment(t.Points[i], Add(t.Points[i], t.Normals[i], glyph));
          binormals.AddSegment(t.Points[i], Add(t.Points[i], t.Binormals[i], glyph));
        }
        break;
      }
      case PartType::ShortTube:
      {
        const RigCylinderAxis& c = part.Cylinder;
        const Vec3 top = Add(c.Origin, c.Direction, c.Length);
        cylinderAxes.AddSegment(c.Origin, top);
        Vec3 u, v;
        Perpendiculars(c.Direction, u, v);
        const int sides = 32;
        std::vector<Vec3> bottomRing, topRing;
        for (int s = 0; s <= sides; ++s)
        {
          const double a = 2.0 * M_PI * s / sides;
          const Vec3 offset =
            Add(Add({ { 0, 0, 0 } }, u, c.Radius * std::cos(a)), v, c.Radius * std::sin(a));
          bottomRing.push_back(Add(c.Origin, offset));
          topRing.push_back(Add(top, offset));
          if (s % (sides / 4) == 0 && s < sides)
          {
            cylinders.AddSegment(bottomRing.back(), topRing.back());
          }
        }
        cylinders.AddPolyline(bottomRing);
        cylinders.AddPolyline(topRing);
        break;
      }
      case PartType::Box:
      {
        const RigBoxFrame& f = part.Frame;
        AddBoxEdges(boxes, f);
        Vec3 centre = f.Origin;
        for (int k = 0; k < 3; ++k)
        {
          centre = Add(centre, f.Axes[k], 0.5 * (f.ExtentMin[k] + f.ExtentMax[k]));
        }
        for (int k = 0; k < 3; ++k)
        {
          boxAxes[k].AddSegment(
            centre, Add(centre, f.Axes[k], 0.5 * (f.ExtentMax[k] - f.ExtentMin[k])));
        }
        break;
      }
      case PartType::Shell:
        // Nothing yet: shells get window mappings with the cutting volumes; their principal
        // frame boxes only cluttered the picture.
        break;
    }
  }
  curves.AddTo(renderer, { 0.1, 0.1, 0.1 }, 1.5 * radius);
  normals.AddTo(renderer, { 0.9, 0.1, 0.1 }, radius);
  binormals.AddTo(renderer, { 0.1, 0.7, 0.1 }, radius);
  cylinderAxes.AddTo(renderer, { 0.8, 0.1, 0.7 }, 1.5 * radius);
  cylinders.AddTo(renderer, { 0.8, 0.1, 0.7 }, 0.6 * radius);
  boxes.AddTo(renderer, { 0.3, 0.3, 0.3 }, 0.6 * radius);
  boxAxes[0].AddTo(renderer, { 0.9, 0.1, 0.1 }, 1.5 * radius);
  boxAxes[1].AddTo(renderer, { 0.1, 0.7, 0.1 }, 1.5 * radius);
  boxAxes[2].AddTo(renderer, { 0.1, 0.2, 0.9 }, 1.5 * radius);
}

vtkSmartPointer<vtkImageData> RenderRig(vtkPartitionedDataSetCollection* model, const Rig& rig,
  const RenderOptions& options, const RigOverlayStyle& style, CameraParameters* usedCamera)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(options.Background.data());
  AddModelActors(renderer, model);
  vtkActorCollection* parts = renderer->GetActors();
  parts->InitTraversal();
  while (vtkActor* actor = parts->GetNextActor())
  {
    actor->GetProperty()->SetOpacity(style.ModelOpacity);
  }
  AddRigActors(renderer, rig, style);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);
  SetupCamera(
    renderer, options.Camera ? *options.Camera : DefaultCamera(model), options, usedCamera);

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ShouldRerenderOff(); // the frame just rendered: one render, not two
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

} // namespace cw
