// Level of detail while interacting (issue 7: drag and orbit frames on big scenes), as ParaView
// does it: above a triangle threshold the view draws decimated copies of the parts while a
// gesture runs (camera orbit, Cut-tool drag) and the full-resolution meshes again on release,
// so the still picture is exactly the one without LOD.
//
// qCwStudioLod makes the decimated copies (cw::DecimateForLod: vtkQuadricClustering on a grid
// sized for a triangle target, then the view's normals) on one worker thread, once per mesh:
// copies are cached by the mesh's arrays (points, polygons, strips: shallow copies share
// them) and their modification times, and the target. The worker never reads a mesh the GUI
// thread uses: request() deep-copies the arrays first (a few ms for the knee atlas).
#ifndef qCwStudioLod_h
#define qCwStudioLod_h

#include <QObject>

#include <condition_variable>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <thread>
#include <tuple>

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace cw
{
/// A copy of mesh with about target triangles (quadric clustering; never more than the mesh
/// has), with point normals as the view computes them (feature angle 40, split). Cell and point
/// data are dropped. Thread-safe for a mesh no other thread touches.
vtkSmartPointer<vtkPolyData> DecimateForLod(vtkPolyData* mesh, vtkIdType target);
}

class qCwStudioLod : public QObject
{
  Q_OBJECT
public:
  explicit qCwStudioLod(QObject* parent = nullptr);
  ~qCwStudioLod() override;

  /// The decimated copy of mesh for target triangles, when it is ready; else null, and it is
  /// requested when request is true.
  vtkPolyData* copyOf(vtkPolyData* mesh, vtkIdType target, bool request = true);
  /// Queues the copy (nothing when it is ready or queued).
  void request(vtkPolyData* mesh, vtkIdType target);
  /// Drops the queued copies (not the one being made): another model was opened.
  void cancelPending();
  /// Copies queued or being made.
  int pending() const;
  /// Blocks until the worker is idle, then delivers its results (tests, benchmarks).
  void waitForIdle();
  /// Copies kept; the least recently used past Capacity are dropped.
  size_t size() const { return this->Ready.size(); }
  size_t Capacity = 512;

signals:
  /// Copies became ready (copyOf returns them now).
  void ready();

private:
  using Key = std::tuple<void*, void*, void*, vtkMTimeType, vtkIdType>;
  static Key KeyOf(vtkPolyData* mesh, vtkIdType target);
  struct Job
  {
    Key K;
    vtkSmartPointer<vtkPolyData> Copy; ///< the worker's own copy of the mesh
    vtkIdType Target = 0;
  };
  struct Entry
  {
    vtkSmartPointer<vtkPolyData> Source; ///< keeps the arrays (and so the key) alive
    vtkSmartPointer<vtkPolyData> Lod;
  };
  void run();
  void deliver();

  std::map<Key, std::list<std::pair<Key, Entry>>::iterator> Index;
  std::list<std::pair<Key, Entry>> Ready;             ///< most recently used first
  std::map<Key, vtkSmartPointer<vtkPolyData>> Queued; ///< source of each queued key (GUI side)

  mutable std::mutex Mutex;
  std::condition_variable Wake, Idle;
  std::deque<Job> Jobs;
  std::vector<std::pair<Key, vtkSmartPointer<vtkPolyData>>> Done;
  int Busy = 0;
  bool Stop = false;
  std::thread Worker;
};

#endif
