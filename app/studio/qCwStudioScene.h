// What the studio's 3D view draws (Li et al. 2007, section 7: the viewing side of the workflow):
// the controller's shown model as part actors in the plain or the illustrative style (the same
// set-up as cw::RenderIllustration, so the view and a headless render of the same pipeline draw
// the same pixels), the rig's mappings on request, the labels and the targets' outline laid out
// for the current camera, the edited part drawn see-through, and the level of detail while a
// gesture runs (qCwStudioLod's decimated copies; the full meshes on release).
//
// Actors are kept between rebuilds by their mesh's arrays (a drag frame re-cuts one part: only
// its actor changes, the others keep their mappers, shaders and buffers). qCwStudioWindow owns
// one and calls rebuild() on the controller's sceneChanged; it knows no widgets but the view.
#ifndef qCwStudioScene_h
#define qCwStudioScene_h

#include "cwIllustrationRenderer.h"

#include <QObject>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

class QVTKOpenGLNativeWidget;
class qCwStudioController;
class qCwStudioLod;
class vtkCwStudioInteractorStyle;
class vtkMapper;
class vtkPartitionedDataSetCollection;
class vtkRenderWindow;

class qCwStudioScene : public QObject
{
  Q_OBJECT
public:
  /// view: the widget that shows renderer (its render window); style: the view's interactor
  /// style (rebuild() tells it whether camera moves wait for the labels' re-layout).
  qCwStudioScene(qCwStudioController* controller, QVTKOpenGLNativeWidget* view,
    vtkRenderer* renderer, vtkCwStudioInteractorStyle* style, QObject* parent = nullptr);
  ~qCwStudioScene() override;

  /// Draws the controller's shown model again (and renders).
  void rebuild();
  /// How many rebuilds ran (a caller can tell whether something redrew).
  int rebuilds() const { return this->Rebuilds; }
  /// Number of part actors drawn now.
  int partActors() const { return this->PartActors; }
  /// The view's camera into the controller.
  void storeCamera();
  /// The camera's gestures (the interactor style's events): a start draws the level of detail
  /// (not a wheel step's, drawn in full); a move lays the labels and the targets' outline out
  /// for the new camera and draws the frame the style deferred (live labels, issues 6 and 18);
  /// an end draws the full meshes again (the overlays' relayout, which follows, draws them).
  void interactionStarted();
  void cameraMoved();
  void interactionEnded();
  /// The shown part drawn at the view pixel (x, y) (VTK's lower-left origin), by an ID render
  /// from the view's camera (exactly as the occlusion code sees it: no tolerance, no hidden
  /// parts): false for the background or no model; else *part is its index in the source
  /// model (-1 when it has none).
  bool partAt(int x, int y, int* part);
  /// The view ray through the view pixel (x, y) (VTK's lower-left origin), model coordinates.
  void viewRay(int x, int y, double origin[3], double direction[3]) const;

  /// Draws the rig's mappings over the model seen through (View > Show mappings).
  void setShowMappings(bool on) { this->ShowMappings = on; }
  /// The part being edited (qCwStudioMappingEditor), or -1; asked at every rebuild.
  std::function<int()> EditedPart;
  /// Puts the edited part's actor at EditedPartOpacity (and the previous one back).
  void updateSeeThrough(bool render = true);
  static constexpr double EditedPartOpacity = 0.35;
  vtkActor* seeThroughActor() const { return this->SeeThrough; }

  // --- labels and the targets' outline, laid out for the camera ---
  /// Whether labels or the targets' outline are laid out again at each camera move.
  bool overlaysFollowCamera() const;
  /// Lays them out again for the view's camera (an ID render of the shown parts, then the
  /// two-column layout); removes them when off. Does not render.
  void relayoutLabels();
  const cw::LabelReport& labelReport() const { return this->LastLabels; }
  double labelIdRenderMs() const { return this->LabelIdMs; }
  double labelLayoutMs() const { return this->LabelLayoutMs; }
  int labelLayouts() const { return this->LabelLayouts; }
  long outlinePixels() const { return this->OutlinePixels; }

  // --- level of detail while interacting ---
  qCwStudioLod* lod() { return this->Lod; }
  void setLodEnabled(bool on) { this->LodEnabled = on; }
  int lodThreshold() const { return this->LodThreshold; }
  /// Sets the threshold (at least 1), without rebuilding.
  void setLodThreshold(int triangles);
  void setInteracting(bool on);
  bool isInteracting() const { return this->Interacting; }
  bool lodActive() const;
  vtkIdType lodTarget(vtkPolyData* mesh) const;
  /// The decimated copy of full to draw during the current gesture, or null (the Cut tool's
  /// drag re-cuts a part's copy).
  vtkSmartPointer<vtkPolyData> gestureCopy(vtkPolyData* full);
  void finishLodCopies();
  long long drawnTriangles() const;

private:
  using MeshKey = std::tuple<void*, void*, void*>;
  struct CachedActor
  {
    vtkSmartPointer<vtkPolyData> Mesh; ///< keeps the arrays (and so the key) alive
    vtkSmartPointer<vtkActor> Actor;
    std::string Part; ///< the part's name: a new mesh of the same part takes the actor over
  };
  /// The plain style's actor of each part of shown (null where it has no mesh): the cached
  /// one of its mesh, else the actor of the same part whose mesh left the scene with its mesh
  /// swapped (a drag frame's re-cut part keeps its mapper, shaders and buffers), else a new one.
  std::vector<CachedActor> planActors(vtkPartitionedDataSetCollection* shown);
  /// The camera's clipping range for shown (during a gesture from the meshes' bounds).
  void resetClippingRange(vtkPartitionedDataSetCollection* shown);
  struct LodSlot
  {
    vtkSmartPointer<vtkActor> Actor;
    vtkSmartPointer<vtkPolyData> Mesh;
    vtkSmartPointer<vtkMapper> Full;      ///< the full-resolution mapper (the still picture)
    vtkSmartPointer<vtkMapper> LodMapper; ///< the decimated copy's, once it is ready
    vtkPolyData* LodMesh = nullptr;
  };
  /// The actors of the new scene (with their meshes) become the slots; dropped ones get
  /// their full mapper back and release both.
  void setLodActors(const std::vector<std::pair<vtkActor*, vtkPolyData*>>& drawn);
  /// Gives the slots' actors their LOD mappers (requesting the copies when asked), then puts the
  /// LOD or the full mapper on each as the interaction state says.
  void updateLod(bool request);
  /// Requests the copies of the shown and the source meshes (queued after a rebuild's frame).
  void requestLods();

  qCwStudioController* Controller;
  QVTKOpenGLNativeWidget* View;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkRenderWindow* RenderWindow;
  vtkCwStudioInteractorStyle* Style;
  bool ShowMappings = false;
  std::map<MeshKey, CachedActor> ActorCache;
  cw::IllustrationActorCache IllustrationActors;
  std::map<vtkActor*, LodSlot> LodSlots;
  vtkSmartPointer<vtkActor> SeeThrough;
  double SeeThroughWas = 1.0;
  int PartActors = 0;
  int Rebuilds = 0;
  std::vector<vtkSmartPointer<vtkProp>> LabelProps;
  cw::LabelReport LastLabels;
  std::unique_ptr<cw::PartIdRenderer> LabelIds; ///< kept between layouts (live labels)
  double LabelIdMs = 0, LabelLayoutMs = 0;
  int LabelLayouts = 0;
  long OutlinePixels = 0;
  qCwStudioLod* Lod = nullptr;
  bool LodEnabled = true;
  int LodThreshold = 50000;
  bool Interacting = false;
  bool LodRequestQueued = false;
  vtkIdType ShownTriangles = 0;  ///< of the still scene
  vtkIdType SourceTriangles = 0; ///< of the model as opened (the copies' targets)
};

#endif
