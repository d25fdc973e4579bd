#include "qCwStudioLod.h"

#include <QMetaObject>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyDataNormals.h>
#include <vtkQuadricClustering.h>
#include <vtkTriangle.h>
#include <vtkTriangleFilter.h>

#include <algorithm>
#include <cmath>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace cw
{

vtkSmartPointer<vtkPolyData> DecimateForLod(vtkPolyData* mesh, vtkIdType target)
{
  target = std::max<vtkIdType>(target, 16);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(mesh);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkSmartPointer<vtkPolyData> out = triangles->GetOutput();
  const vtkIdType n = out->GetNumberOfPolys();
  if (n > target)
  {
    // Quadric clustering (Lindstrom 2000; what ParaView draws while interacting) on cubic bins
    // sized so that about target triangles remain: a surface of area A on bins of side h
    // keeps about A / h^2 vertices, twice as many triangles.
    double area = 0;
    vtkPoints* points = out->GetPoints();
    vtkCellArray* polys = out->GetPolys();
    vtkNew<vtkIdList> ids;
    double p[3][3];
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
    {
      polys->GetCellAtId(c, ids);
      if (ids->GetNumberOfIds() == 3)
      {
        for (int k = 0; k < 3; ++k)
        {
          points->GetPoint(ids->GetId(k), p[k]);
        }
        area += vtkTriangle::TriangleArea(p[0], p[1], p[2]);
      }
    }
    double bounds[6];
    out->GetBounds(bounds);
    double h = std::sqrt(2.0 * std::max(area, 1e-30) / double(target));
    vtkSmartPointer<vtkPolyData> best;
    for (int attempt = 0; attempt < 4; ++attempt)
    {
      int div[3];
      for (int k = 0; k < 3; ++k)
      {
        div[k] = std::clamp(int(std::ceil((bounds[2 * k + 1] - bounds[2 * k]) / h)), 1, 1024);
      }
      // The filter allocates every bin: at most about 1 M of them (~90 MB while it runs).
      const double bins = double(div[0]) * div[1] * div[2];
      if (bins > 1.0e6)
      {
        h *= std::cbrt(bins / 1.0e6) * 1.01;
        --attempt;
        continue;
      }
      vtkNew<vtkQuadricClustering> cluster;
      cluster->SetInputData(out);
      cluster->AutoAdjustNumberOfDivisionsOff();
      cluster->SetNumberOfDivisions(div);
      cluster->UseInputPointsOff();
      cluster->UseFeatureEdgesOff();
      cluster->CopyCellDataOff();
      cluster->Update();
      best = cluster->GetOutput();
      const vtkIdType m = best->GetNumberOfPolys();
      if (m <= target + target / 4 || m == 0)
      {
        break;
      }
      h *= std::sqrt(double(m) / double(target));
    }
    if (best && best->GetNumberOfPolys() > 0 && best->GetNumberOfPolys() < n)
    {
      out = best;
    }
  }
  // The normals the view computes for the full mesh (cw::MakePartActor).
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(out);
  normals->SetFeatureAngle(40.0);
  normals->SplittingOn();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->Update();
  vtkSmartPointer<vtkPolyData> result = normals->GetOutput();
  result->GetCellData()->Initialize();
  return result;
}

} // namespace cw

qCwStudioLod::qCwStudioLod(QObject* parent)
  : QObject(parent)
{
  this->Worker = std::thread([this]() { this->run(); });
}

qCwStudioLod::~qCwStudioLod()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Stop = true;
    this->Jobs.clear();
  }
  this->Wake.notify_all();
  this->Worker.join();
}

qCwStudioLod::Key qCwStudioLod::KeyOf(vtkPolyData* mesh, vtkIdType target)
{
  vtkMTimeType t = mesh->GetPoints() ? mesh->GetPoints()->GetMTime() : 0;
  for (vtkCellArray* cells : { mesh->GetPolys(), mesh->GetStrips() })
  {
    t = std::max(t, cells ? cells->GetMTime() : 0);
  }
  return Key{ mesh->GetPoints(), mesh->GetPolys(), mesh->GetStrips(), t, target };
}

vtkPolyData* qCwStudioLod::copyOf(vtkPolyData* mesh, vtkIdType target, bool request)
{
  if (!mesh)
  {
    return nullptr;
  }
  const Key k = KeyOf(mesh, target);
  const auto found = this->Index.find(k);
  if (found != this->Index.end())
  {
    this->Ready.splice(this->Ready.begin(), this->Ready, found->second);
    return found->second->second.Lod;
  }
  if (request)
  {
    this->request(mesh, target);
  }
  return nullptr;
}

void qCwStudioLod::request(vtkPolyData* mesh, vtkIdType target)
{
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    return;
  }
  const Key k = KeyOf(mesh, target);
  if (this->Index.count(k) || this->Queued.count(k))
  {
    return;
  }
  // The worker's own copy of the arrays: the GUI thread keeps drawing (and caching bounds and
  // ranges in) the original while the copy is decimated.
  Job job;
  job.K = k;
  job.Target = target;
  job.Copy = vtkSmartPointer<vtkPolyData>::New();
  if (!mesh->GetPoints())
  {
    return;
  }
  vtkNew<vtkPoints> points;
  points->DeepCopy(mesh->GetPoints());
  job.Copy->SetPoints(points);
  vtkNew<vtkCellArray> polys, strips;
  if (mesh->GetPolys())
  {
    polys->DeepCopy(mesh->GetPolys());
  }
  if (mesh->GetStrips())
  {
    strips->DeepCopy(mesh->GetStrips());
  }
  job.Copy->SetPolys(polys);
  job.Copy->SetStrips(strips);
  this->Queued[k] = mesh;
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Jobs.push_back(std::move(job));
  }
  this->Wake.notify_one();
}

void qCwStudioLod::cancelPending()
{
  std::deque<Job> dropped;
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    dropped.swap(this->Jobs);
  }
  for (const Job& j : dropped)
  {
    this->Queued.erase(j.K);
  }
}

int qCwStudioLod::pending() const
{
  return int(this->Queued.size());
}

void qCwStudioLod::waitForIdle()
{
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Idle.wait(lock, [this]() { return this->Jobs.empty() && this->Busy == 0; });
  }
  this->deliver();
}

void qCwStudioLod::run()
{
  // Below the GUI thread: copies are made in the background of a session.
  ::setpriority(PRIO_PROCESS, pid_t(::syscall(SYS_gettid)), 10);
  for (;;)
  {
    Job job;
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Wake.wait(lock, [this]() { return this->Stop || !this->Jobs.empty(); });
      if (this->Stop)
      {
        return;
      }
      job = std::move(this->Jobs.front());
      this->Jobs.pop_front();
      ++this->Busy;
    }
    vtkSmartPointer<vtkPolyData> lod;
    try
    {
      lod = cw::DecimateForLod(job.Copy, job.Target);
    }
    catch (const std::exception&)
    {
      lod = nullptr; // no copy: the full mesh is drawn
    }
    job.Copy = nullptr;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Done.emplace_back(job.K, lod);
      --this->Busy;
    }
    this->Idle.notify_all();
    QMetaObject::invokeMethod(
      this, [this]() { this->deliver(); }, Qt::QueuedConnection);
  }
}

void qCwStudioLod::deliver()
{
  std::vector<std::pair<Key, vtkSmartPointer<vtkPolyData>>> done;
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    done.swap(this->Done);
  }
  if (done.empty())
  {
    return;
  }
  for (auto& [k, lod] : done)
  {
    const auto q = this->Queued.find(k);
    if (q == this->Queued.end())
    {
      continue;
    }
    this->Ready.emplace_front(k, Entry{ q->second, lod });
    this->Index[k] = this->Ready.begin();
    this->Queued.erase(q);
  }
  while (this->Ready.size() > this->Capacity)
  {
    this->Index.erase(this->Ready.back().first);
    this->Ready.pop_back();
  }
  emit this->ready();
}
