// Plain offscreen renders of a Model: one actor per part in its colour (or a fixed palette),
// fixed size, no multisampling, a fixed camera — the same picture on every machine running
// Mesa's llvmpipe. Later passes (illustrative styles, labels) build on the same scene.
#ifndef cwModelRenderer_h
#define cwModelRenderer_h

#include "cwCamera.h"
#include "cwModel.h"
#include "cwrender_export.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include <optional>
#include <string>

class vtkActor;
class vtkRenderer;

namespace cw
{

struct CWRENDER_EXPORT RenderOptions
{
  int Width = 800;  ///< pixels, 1..8192
  int Height = 600; ///< pixels, 1..8192
  /// Camera to use; when unset, the default view: looking along -Y (from +Y; anterior
  /// for RAS anatomy) with +Z up, framing the whole model.
  std::optional<CameraParameters> Camera;
  double Azimuth = 0.0;   ///< degrees about view-up, applied after the camera
  double Elevation = 0.0; ///< degrees, applied after the azimuth
  std::array<double, 3> Background{ { 1.0, 1.0, 1.0 } };
  /// FXAA on the final picture (the plain style: the renderer's UseFXAA; the illustrative
  /// style: IllustrationStyle::Antialias, either one switches it on). Off by default.
  bool Antialias = false;
};

/// Colour for part i when the file gave none: a fixed, well-spread palette.
CWRENDER_EXPORT std::array<double, 3> PaletteColor(unsigned int i);

/// The actor every render style draws a part's surface with: smooth normals with creases kept
/// (40°), the material below, back faces lit; colour left to the caller.
CWRENDER_EXPORT vtkSmartPointer<vtkActor> MakePartActor(vtkPolyData* mesh);

/// Adds one actor per part to the renderer.
CWRENDER_EXPORT void AddModelActors(vtkRenderer* renderer, vtkPartitionedDataSetCollection* model);

/// Brings the normals of the renderer's part actors (MakePartActor's vtkPolyDataNormals on a
/// mesh of its own) up to date on a pool of threads (cw::RunJobs: the calling thread and up to
/// threads - 1 more; 0 = the machine's cores), before the render that would compute them one
/// after the other on the calling thread: half of the first frame of a big model (issue 7).
/// Filters on the same mesh run on the same thread, one after the other; filters already up to
/// date, and actors drawing anything else, are left to the render. Returns how many ran.
CWRENDER_EXPORT int UpdatePartNormals(vtkRenderer* renderer, unsigned threads = 0);

/// The default camera for a model (see RenderOptions::Camera), framing all of it.
CWRENDER_EXPORT CameraParameters DefaultCamera(
  vtkPartitionedDataSetCollection* model, double viewAngle = 30.0);

/// Sets the renderer's active camera to camera, then rotates it by azimuth and elevation
/// (degrees) and resets the clipping range: the one camera set-up every render style shares,
/// so renders with the same options line up pixel for pixel. Returns the resulting camera.
CWRENDER_EXPORT CameraParameters ApplyCamera(
  vtkRenderer* renderer, const CameraParameters& camera, double azimuth, double elevation);

/// Renders the model offscreen. EnsureDisplay() must have succeeded. usedCamera, when given,
/// receives the camera after azimuth/elevation (for saving next to the image).
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> RenderModel(vtkPartitionedDataSetCollection* model,
  const RenderOptions& options, CameraParameters* usedCamera = nullptr);

/// Writes an RGB(A) image as PNG, atomically. Throws WriteError.
CWRENDER_EXPORT void WritePng(vtkImageData* image, const std::string& path);

/// Reads a PNG; nullptr when it cannot be read.
CWRENDER_EXPORT vtkSmartPointer<vtkImageData> ReadPng(const std::string& path);

} // namespace cw

#endif
