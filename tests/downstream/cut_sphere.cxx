// A downstream program built against an installed Cutaway (tests/downstream/CMakeLists.txt):
// a unit sphere (vtkSphereSource) less the box x > 0, cut exactly by vtkCwCutFilter. Prints
// the volumes of the sphere and of the cut part; tests/package/downstream.cmake checks the
// part against half the sphere and the hemisphere's 2/3 pi. Exit 1 when the cut fails.
#include "vtkCwCutFilter.h"

#include <vtkCleanPolyData.h>
#include <vtkCubeSource.h>
#include <vtkExecutive.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>
#include <vtkTriangleFilter.h>

#include <cstdio>

namespace
{
double Volume(vtkAlgorithm* algorithm)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputConnection(algorithm->GetOutputPort());
  mass->Update();
  return mass->GetVolume();
}
}

int main()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(64);

  // The cutting volume: a closed, outward box over x > 0 (points merged, triangles).
  vtkNew<vtkCubeSource> box;
  box->SetBounds(0.0, 2.0, -2.0, 2.0, -2.0, 2.0);
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());

  vtkNew<vtkCwCutFilter> cut;
  cut->SetInputConnection(sphere->GetOutputPort());
  cut->SetCuttingVolumeConnection(triangles->GetOutputPort());
  if (!cut->GetExecutive()->Update() || cut->GetOutput()->GetNumberOfPolys() == 0)
  {
    std::fprintf(stderr, "cut_sphere: the cut failed\n");
    return 1;
  }
  std::printf("sphere volume %.6f\ncut volume %.6f\n", Volume(sphere), Volume(cut));
  return 0;
}
