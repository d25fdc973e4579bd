#include "cwModelRenderer.h"

#include "cwAtomicFile.h"
#include "cwParallelJobs.h"
#include "cwVtkErrorCapture.h"

#include <vtkActor.h>
#include <vtkActorCollection.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointSet.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTrivialProducer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace cw
{

std::array<double, 3> PaletteColor(unsigned int i)
{
  // Hues spaced by the golden angle; soft saturation reads well under illustration styles.
  const double h = std::fmod(0.08 + 0.618033988749895 * i, 1.0) * 6.0;
  const double s = 0.45, v = 0.9;
  const int k = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (k)
  {
    case 0:
      return { v, t, p };
    case 1:
      return { q, v, p };
    case 2:
      return { p, v, t };
    case 3:
      return { p, q, v };
    case 4:
      return { t, p, v };
    default:
      return { v, p, q };
  }
}

vtkSmartPointer<vtkActor> MakePartActor(vtkPolyData* mesh)
{
  // Smooth shading with creases kept: CAD parts keep sharp edges, anatomy looks smooth.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SetFeatureAngle(40.0);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(normals->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetDiffuse(0.8);
  actor->GetProperty()->SetAmbient(0.15);
  actor->GetProperty()->SetSpecular(0.15);
  actor->GetProperty()->SetSpecularPower(20);
  // Open CAD surfaces show their back faces: light them like the front.
  actor->GetProperty()->BackfaceCullingOff();
  return actor;
}

void AddModelActors(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model)
{
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    vtkPolyData* mesh = GetPartMesh(model, i);
    if (!mesh)
    {
      continue;
    }
    vtkSmartPointer<vtkActor> actor = MakePartActor(mesh);
    double rgb[3];
    if (!GetPartColor(model, i, rgb))
    {
      auto c = PaletteColor(i);
      rgb[0] = c[0];
      rgb[1] = c[1];
      rgb[2] = c[2];
    }
    actor->GetProperty()->SetColor(rgb);
    renderer->AddActor(actor);
  }
}

int UpdatePartNormals(vtkRenderer* renderer, unsigned threads)
{
  // The stale normals filters that read a mesh given as data (SetInputData: a trivial
  // producer), grouped by the mesh's points: two pipelines updating at once write the same data
  // object's information when they share their input, and meshes sharing points (the
  // illustrative style's outer and cut pieces of a part) share cached bounds, so those run on
  // one thread, one after the other.
  std::map<vtkObject*, std::vector<vtkPolyDataNormals*>> byInput;
  std::vector<vtkObject*> order; // first-seen order, so the jobs are the same every time
  vtkActorCollection* actors = renderer->GetActors();
  vtkCollectionSimpleIterator it;
  actors->InitTraversal(it);
  while (vtkActor* actor = actors->GetNextActor(it))
  {
    vtkMapper* mapper = actor->GetMapper();
    auto* normals =
      vtkPolyDataNormals::SafeDownCast(mapper ? mapper->GetInputAlgorithm() : nullptr);
    if (!normals || normals->GetNumberOfInputConnections(0) != 1 ||
      !vtkTrivialProducer::SafeDownCast(normals->GetInputAlgorithm()))
    {
      continue;
    }
    vtkDataObject* input = normals->GetInputDataObject(0, 0);
    vtkDataObject* output = normals->GetOutputDataObject(0);
    if (!input || !output ||
      output->GetUpdateTime() > std::max(normals->GetMTime(), input->GetMTime()))
    {
      continue; // up to date (or nothing to do): the render's Update returns at once
    }
    auto* mesh = vtkPointSet::SafeDownCast(input);
    vtkObject* key = mesh && mesh->GetPoints() ? static_cast<vtkObject*>(mesh->GetPoints())
                                               : static_cast<vtkObject*>(input);
    std::vector<vtkPolyDataNormals*>& group = byInput[key];
    if (std::find(group.begin(), group.end(), normals) == group.end())
    {
      if (group.empty())
      {
        order.push_back(key);
      }
      group.push_back(normals);
    }
  }
  int count = 0;
  for (const auto& [input, group] : byInput)
  {
    count += int(group.size());
  }
  // Each job its own filters and mesh; nothing else runs VTK on them meanwhile (the caller
  // works in the pool until all are done). An error stays with the filter (VTK reports it), as
  // in the render. Never cancelled: a render is not a kernel the user stops.
  static const CancelFlag never;
  RunJobs(order.size(), threads, &never, "normals",
    [&](std::size_t i)
    {
      for (vtkPolyDataNormals* normals : byInput.find(order[i])->second)
      {
        normals->Update();
      }
    });
  return count;
}

CameraParameters DefaultCamera(vtkPartitionedDataSetCollection* model, double viewAngle)
{
  vtkBoundingBox box;
  for (unsigned int i = 0; i < GetNumberOfParts(model); ++i)
  {
    if (vtkPolyData* mesh = GetPartMesh(model, i))
    {
      box.AddBounds(mesh->GetBounds());
    }
  }
  double c[3] = { 0, 0, 0 };
  double radius = 1.0;
  if (box.IsValid())
  {
    box.GetCenter(c);
    radius = std::max(0.5 * box.GetDiagonalLength(), 1e-12);
  }
  const double distance = radius / std::sin(0.5 * viewAngle * M_PI / 180.0);
  CameraParameters cam;
  cam.FocalPoint = { c[0], c[1], c[2] };
  cam.Position = { c[0], c[1] + distance, c[2] };
  cam.ViewUp = { 0, 0, 1 };
  cam.ViewAngle = viewAngle;
  return cam;
}

CameraParameters ApplyCamera(
  vtkRenderer* renderer, const CameraParameters& cam, double azimuth, double elevation)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(cam.Position.data());
  camera->SetFocalPoint(cam.FocalPoint.data());
  camera->SetViewUp(cam.ViewUp.data());
  camera->SetViewAngle(cam.ViewAngle);
  camera->OrthogonalizeViewUp();
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCameraClippingRange();
  CameraParameters used;
  camera->GetPosition(used.Position.data());
  camera->GetFocalPoint(used.FocalPoint.data());
  camera->GetViewUp(used.ViewUp.data());
  used.ViewAngle = camera->GetViewAngle();
  return used;
}

vtkSmartPointer<vtkImageData> RenderModel(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, CameraParameters* usedCamera)
{
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(options.Background.data());
  renderer->SetUseFXAA(options.Antialias);
  AddModelActors(renderer, model);
  UpdatePartNormals(renderer);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(options.Width, options.Height);
  window->AddRenderer(renderer);

  const CameraParameters used = ApplyCamera(renderer,
    options.Camera ? *options.Camera : DefaultCamera(model), options.Azimuth, options.Elevation);
  if (usedCamera)
  {
    *usedCamera = used;
  }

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

void WritePng(vtkImageData* image, const std::string& path)
{
  AtomicWrite(path,
    [&](const std::string& tmp)
    {
      vtkNew<vtkPNGWriter> writer;
      vtkNew<VtkErrorCapture> errors;
      writer->AddObserver(vtkCommand::ErrorEvent, errors);
      writer->SetInputData(image);
      writer->SetFileName(tmp.c_str());
      writer->Write();
      if (errors->Errors > 0)
      {
        throw WriteError(errors->First);
      }
      return true;
    });
}

vtkSmartPointer<vtkImageData> ReadPng(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    return nullptr;
  }
  vtkNew<VtkErrorCapture> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->Update();
  if (errors->Errors > 0)
  {
    return nullptr;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

} // namespace cw
