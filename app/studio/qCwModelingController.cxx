#include "qCwModelingController.h"

#include "cwAlignmentEvaluation.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwPartNames.h"
#include "cwShapeSearchModel.h"
#include "cwSsdDescriptor.h"
#include "cwStrokeFaces.h"
#include "cwStrokeView.h"
#include "cwVtkErrorCapture.h"
#include "qCwStudioController.h"
#include "vtkCwJoinParts.h"
#include "vtkCwScissorCut.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <Eigen/Dense>
#include <vtkAppendPolyData.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>

namespace
{

double Since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The triangles labelled `part`, with their points compacted; the source's colour kept.
vtkSmartPointer<vtkPolyData> PieceMesh(
  const cw::IndexedMesh& mesh, const std::vector<int>& labels, int part, vtkPolyData* source)
{
  vtkSmartPointer<vtkPolyData> pd = vtkCwScissorCut::PartMesh(mesh, labels, part);
  if (vtkAbstractArray* color = source->GetFieldData()->GetAbstractArray("Color"))
  {
    pd->GetFieldData()->AddArray(color);
  }
  return pd;
}

vtkSmartPointer<vtkPolyData> ToPolyData(const cw::SurfaceMesh& s)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : s.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : s.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

/// Triangles of the mesh's polygons fanned in cell order (as cw::SurfaceFromModel counts a
/// part's faces; vtkCwScissorCut::ToIndexedMesh lists them first, strips after).
std::size_t PolyTriangleCount(vtkPolyData* mesh)
{
  std::size_t n = 0;
  vtkCellArray* polys = mesh ? mesh->GetPolys() : nullptr;
  if (!polys)
  {
    return 0;
  }
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(npts, pts);)
  {
    n += npts >= 3 ? std::size_t(npts - 2) : 0;
  }
  return n;
}

/// Pixel distance from (x, y) to the segment a-b.
double SegmentDistance(const cw::ProjectedPoint& a, const cw::ProjectedPoint& b, double x, double y)
{
  const double dx = b.X - a.X, dy = b.Y - a.Y;
  const double l2 = dx * dx + dy * dy;
  const double t = l2 > 0 ? std::clamp(((x - a.X) * dx + (y - a.Y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(a.X + t * dx - x, a.Y + t * dy - y);
}

} // namespace

qCwModelingController::qCwModelingController(qCwStudioController* studio, QObject* parent)
  : QObject(parent)
  , Studio(studio)
{
  // A model edit, its undo or a new model invalidates a scissors session on the old mesh.
  auto drop = [this]()
  {
    if (this->ScissorPart >= 0 &&
      (!this->Studio->hasModel() || unsigned(this->ScissorPart) >= this->Studio->partCount() ||
        cw::GetPartMesh(this->Studio->sourceModel(), this->ScissorPart) != this->ScissorSource))
    {
      this->cancelCut();
    }
    if (this->JoinPreview && this->JoinModel != this->Studio->sourceModel())
    {
      this->cancelJoin();
    }
    // Brushed faces stay with the meshes they were painted on.
    bool facesDropped = false;
    for (auto it = this->Faces.begin(); it != this->Faces.end();)
    {
      const int i =
        this->Studio->hasModel() ? cw::FindPart(this->Studio->sourceModel(), it->first) : -1;
      if (i < 0 || cw::GetPartMesh(this->Studio->sourceModel(), unsigned(i)) != it->second.first)
      {
        it = this->Faces.erase(it);
        facesDropped = true;
      }
      else
      {
        ++it;
      }
    }
    if (facesDropped)
    {
      emit this->faceSelectionChanged();
    }
  };
  connect(studio, &qCwStudioController::partsChanged, this, drop);
  connect(studio, &qCwStudioController::modelChanged, this, drop);
}

qCwModelingController::~qCwModelingController()
{
  if (this->Worker)
  {
    this->AlignCancel->Cancel(); // nobody waits for the result
    this->Worker->join();
  }
}

void qCwModelingController::fail(const QString& title, const QString& message)
{
  emit this->errorOccurred(title, message);
}

bool qCwModelingController::validPart(unsigned int part, const QString& title)
{
  if (!this->Studio->hasModel())
  {
    this->fail(title, tr("Open a model first."));
    return false;
  }
  if (part >= this->Studio->partCount())
  {
    this->fail(title, tr("Select a part first."));
    return false;
  }
  vtkPolyData* mesh = cw::GetPartMesh(this->Studio->sourceModel(), part);
  if (!mesh || mesh->GetNumberOfPolys() == 0)
  {
    this->fail(title, tr("Part '%1' has no triangles.").arg(this->Studio->partName(part)));
    return false;
  }
  return true;
}

// --- shape database -----------------------------------------------------------------------

bool qCwModelingController::openDatabase(const QString& dir)
{
  try
  {
    this->Index = std::make_unique<cw::ShapeIndex>(dir.toStdString());
  }
  catch (const std::exception& e)
  {
    this->fail(tr("Cannot open the shape database"), QString::fromStdString(e.what()));
    return false;
  }
  this->Results.clear();
  emit this->resultsChanged();
  emit this->statusMessage(tr("Shape database %1: %2 models").arg(dir).arg(this->Index->Size()));
  return true;
}

bool qCwModelingController::searchText(const QString& text, int top)
{
  if (!this->Index)
  {
    this->fail(tr("Search"), tr("Open a shape database first (cutaway index makes one)."));
    return false;
  }
  const auto start = std::chrono::steady_clock::now();
  this->Results = this->Index->SearchText(text.toStdString(), top);
  this->LastSeconds = Since(start);
  emit this->resultsChanged();
  emit this->statusMessage(tr("%1 models match '%2'").arg(this->Results.size()).arg(text));
  return true;
}

bool qCwModelingController::searchSimilarToPart(unsigned int part, double weight, int top)
{
  if (!this->validPart(part, tr("Search for similar parts")))
  {
    return false;
  }
  return this->searchSimilarToSelection({ part }, weight, top);
}

bool qCwModelingController::searchSimilarToSelection(
  const std::vector<unsigned int>& parts, double weight, int top)
{
  const QString title = tr("Search for similar parts");
  if (!this->Index)
  {
    this->fail(title, tr("Open a shape database first (cutaway index makes one)."));
    return false;
  }
  if (!this->Studio->hasModel())
  {
    this->fail(title, tr("Open a model first."));
    return false;
  }
  for (unsigned int part : parts)
  {
    if (!this->validPart(part, title))
    {
      return false;
    }
  }
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  // Brushed faces as indices over all parts' triangles (cw::SurfaceFromModel's numbering).
  std::vector<std::int64_t> faces;
  std::int64_t offset = 0;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    const std::vector<std::uint8_t> flags = this->selectedFaces(i);
    const std::size_t n = PolyTriangleCount(cw::GetPartMesh(model, i));
    for (std::size_t t = 0; t < std::min(n, flags.size()); ++t)
    {
      if (flags[t])
      {
        faces.push_back(offset + std::int64_t(t));
      }
    }
    offset += std::int64_t(n);
  }
  if (parts.empty() && faces.empty())
  {
    this->fail(title,
      tr("Select the parts (Ctrl-click in the view or the Parts tree) or paint the faces "
         "(Select faces) the models should have."));
    return false;
  }
  std::vector<std::string> names;
  QStringList shown;
  for (unsigned int part : parts)
  {
    names.push_back(cw::GetPartName(model, part));
    shown << this->Studio->partName(part);
  }
  const auto start = std::chrono::steady_clock::now();
  try
  {
    const cw::SurfaceMesh mesh = cw::SurfaceFromModel(model, names, faces);
    cw::SsdParameters p;
    p.GridSize = this->Index->GridSize();
    p.Weight = std::max(1.0, weight);
    const cw::SsdNormalization n = cw::ComputeSsdNormalization(mesh, p);
    const cw::SsdGrid grid = cw::ComputeSsdGrid(cw::RasterizeSurface(mesh, n, p), p.Weight);
    this->Results = this->Index->SearchShape(grid, top);
  }
  catch (const std::exception& e)
  {
    this->fail(title, QString::fromStdString(e.what()));
    return false;
  }
  this->LastSeconds = Since(start);
  emit this->resultsChanged();
  if (!faces.empty())
  {
    shown << tr("%1 painted faces").arg(faces.size());
  }
  emit this->statusMessage(tr("Models with parts like %1 (weight %2): %3 s")
                             .arg(shown.join(", "))
                             .arg(weight)
                             .arg(this->LastSeconds, 0, 'f', 2));
  return true;
}

// --- face selection -----------------------------------------------------------------------

int qCwModelingController::brushFaces(const cw::Stroke& stroke, bool erase)
{
  const QString title = tr("Select faces");
  if (!this->Studio->hasModel())
  {
    this->fail(title, tr("Open a model first."));
    return -1;
  }
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  const unsigned int n = cw::GetNumberOfParts(model);
  std::vector<cw::IndexedMesh> meshes(n);
  std::vector<unsigned char> hidden(n, 0);
  for (unsigned int i = 0; i < n; ++i)
  {
    if (!this->Studio->isPartVisible(i))
    {
      hidden[i] = 1; // neither painted nor hiding what is behind it
      continue;
    }
    meshes[i] = vtkCwScissorCut::ToIndexedMesh(cw::GetPartMesh(model, i));
  }
  std::vector<std::vector<std::uint8_t>> under;
  try
  {
    under = cw::FacesUnderStroke(meshes, stroke);
  }
  catch (const std::exception& e)
  {
    this->fail(title, QString::fromStdString(e.what()));
    return -1;
  }
  int changed = 0;
  for (unsigned int i = 0; i < n; ++i)
  {
    vtkPolyData* mesh = cw::GetPartMesh(model, i);
    const std::size_t tris = PolyTriangleCount(mesh);
    const std::string name = cw::GetPartName(model, i);
    auto it = this->Faces.find(name);
    if (it == this->Faces.end() || it->second.first != mesh)
    {
      if (erase || hidden[i])
      {
        continue;
      }
      it =
        this->Faces.insert_or_assign(name, std::make_pair(mesh, std::vector<std::uint8_t>(tris, 0)))
          .first;
    }
    std::vector<std::uint8_t>& flags = it->second.second;
    for (std::size_t t = 0; t < std::min(tris, under[i].size()); ++t)
    {
      if (under[i][t] && flags[t] != (erase ? 0 : 1))
      {
        flags[t] = erase ? 0 : 1;
        ++changed;
      }
    }
  }
  emit this->faceSelectionChanged();
  emit this->statusMessage(tr("%1 faces selected (%2 %3)")
                             .arg(this->selectedFaceCount())
                             .arg(changed)
                             .arg(erase ? tr("cleared") : tr("added")));
  return changed;
}

void qCwModelingController::clearFaceSelection()
{
  if (!this->Faces.empty())
  {
    this->Faces.clear();
    emit this->faceSelectionChanged();
  }
}

std::size_t qCwModelingController::selectedFaceCount() const
{
  std::size_t n = 0;
  for (const auto& f : this->Faces)
  {
    n += std::size_t(std::count(f.second.second.begin(), f.second.second.end(), 1));
  }
  return n;
}

std::vector<std::uint8_t> qCwModelingController::selectedFaces(unsigned int part) const
{
  if (!this->Studio->hasModel() || part >= this->Studio->partCount())
  {
    return {};
  }
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  auto it = this->Faces.find(cw::GetPartName(model, part));
  if (it == this->Faces.end() || it->second.first != cw::GetPartMesh(model, part))
  {
    return {};
  }
  return it->second.second;
}

QString qCwModelingController::resultModelPath(std::size_t r) const
{
  if (!this->Index || r >= this->Results.size())
  {
    return QString();
  }
  const cw::ShapeIndexEntry& e = this->Index->Entries()[this->Results[r].Index];
  return QDir(QString::fromStdString(this->Index->Root()))
    .absoluteFilePath(QString::fromStdString(e.Model));
}

QString qCwModelingController::resultThumbnail(std::size_t r) const
{
  if (!this->Index || r >= this->Results.size())
  {
    return QString();
  }
  return QString::fromStdString(this->Index->ThumbnailPath(this->Results[r].Index));
}

bool qCwModelingController::openResult(std::size_t r)
{
  const QString path = this->resultModelPath(r);
  if (path.isEmpty())
  {
    this->fail(tr("Open result"), tr("No such search result."));
    return false;
  }
  return this->Studio->openModel(path);
}

// --- clipboard ----------------------------------------------------------------------------

bool qCwModelingController::copyPart(unsigned int part)
{
  if (!this->validPart(part, tr("Copy part")))
  {
    return false;
  }
  this->Clipboard = vtkSmartPointer<vtkPolyData>::New();
  this->Clipboard->DeepCopy(cw::GetPartMesh(this->Studio->sourceModel(), part));
  this->ClipboardName = this->Studio->partName(part);
  emit this->clipboardChanged();
  emit this->statusMessage(tr("Copied %1").arg(this->ClipboardName));
  return true;
}

bool qCwModelingController::copyPartFromFile(const QString& path, const QString& partName)
{
  const QString title = tr("Copy part");
  vtkSmartPointer<vtkPartitionedDataSetCollection> model;
  try
  {
    model = cw::ReadModel(path.toStdString());
  }
  catch (const std::exception& e)
  {
    this->fail(title, QString::fromStdString(e.what()));
    return false;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  if (!partName.isEmpty())
  {
    const int i = cw::FindPart(model, partName.toStdString());
    if (i < 0)
    {
      this->fail(title, tr("%1 has no part named '%2'.").arg(path, partName));
      return false;
    }
    copy->DeepCopy(cw::GetPartMesh(model, i));
    this->ClipboardName = partName;
  }
  else
  {
    vtkNew<vtkAppendPolyData> append;
    for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
    {
      append->AddInputData(cw::GetPartMesh(model, i));
    }
    append->Update();
    copy->DeepCopy(append->GetOutput());
    this->ClipboardName = QFileInfo(path).completeBaseName();
  }
  this->Clipboard = copy;
  emit this->clipboardChanged();
  emit this->statusMessage(tr("Copied %1").arg(this->ClipboardName));
  return true;
}

int qCwModelingController::pastePart()
{
  if (!this->Clipboard)
  {
    this->fail(tr("Paste part"), tr("Copy a part first."));
    return -1;
  }
  if (!this->Studio->hasModel())
  {
    this->fail(tr("Paste part"), tr("Open a model first."));
    return -1;
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(this->Clipboard);
  auto model = this->EditedModel({}, { { this->ClipboardName.toStdString(), mesh } });
  if (!this->Studio->commitModel(tr("Paste %1").arg(this->ClipboardName), model))
  {
    return -1;
  }
  return int(this->Studio->partCount()) - 1;
}

// --- model edits --------------------------------------------------------------------------

vtkSmartPointer<vtkPartitionedDataSetCollection> qCwModelingController::EditedModel(
  const std::vector<std::pair<unsigned int, vtkSmartPointer<vtkPolyData>>>& replace,
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& append) const
{
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  std::vector<cw::RawPart> parts;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    cw::RawPart p;
    p.Name = cw::GetPartName(model, i);
    p.DisplayName = cw::GetStoredDisplayName(model, i);
    p.Groups = cw::GetPartGroups(model, i);
    // Unchanged meshes are shared with the previous model (never modified: snapshots share
    // them); HasColor stays false so BuildModel leaves their field data alone.
    p.Mesh = cw::GetPartMesh(model, i);
    bool removed = false;
    for (const auto& r : replace)
    {
      if (r.first == i)
      {
        p.Mesh = r.second;
        removed = !r.second;
      }
    }
    if (!removed)
    {
      parts.push_back(p);
    }
  }
  for (const auto& a : append)
  {
    cw::RawPart p;
    p.Name = a.first;
    p.Mesh = a.second;
    parts.push_back(p);
  }
  return cw::BuildModel(parts);
}

int qCwModelingController::insertBox(
  const std::array<double, 3>& centre, const std::array<double, 3>& size, const QString& name)
{
  if (!this->Studio->hasModel())
  {
    this->fail(tr("Insert box"), tr("Open a model first."));
    return -1;
  }
  if (!(size[0] > 0 && size[1] > 0 && size[2] > 0))
  {
    this->fail(tr("Insert box"), tr("The box needs a positive size along each axis."));
    return -1;
  }
  auto model =
    this->EditedModel({}, { { name.toStdString(), ToPolyData(cw::BoxSurface(centre, size)) } });
  if (!this->Studio->commitModel(tr("Insert %1").arg(name), model))
  {
    return -1;
  }
  return int(this->Studio->partCount()) - 1;
}

bool qCwModelingController::transformPart(
  unsigned int part, const std::array<double, 16>& m, const QString& text)
{
  if (!this->validPart(part, tr("Transform part")))
  {
    return false;
  }
  vtkPolyData* source = cw::GetPartMesh(this->Studio->sourceModel(), part);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(source);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(source->GetNumberOfPoints());
  for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    source->GetPoint(i, p);
    for (int r = 0; r < 3; ++r)
    {
      q[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
    }
    points->SetPoint(i, q);
  }
  mesh->SetPoints(points);
  // Normals of the old pose are wrong now; the actor recomputes them.
  mesh->GetPointData()->SetNormals(nullptr);
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
    m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (det < 0)
  {
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIdList> ids;
    for (vtkIdType c = 0; c < source->GetPolys()->GetNumberOfCells(); ++c)
    {
      source->GetPolys()->GetCellAtId(c, ids);
      std::vector<vtkIdType> r(ids->GetNumberOfIds());
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        r[k] = ids->GetId(ids->GetNumberOfIds() - 1 - k);
      }
      polys->InsertNextCell(vtkIdType(r.size()), r.data());
    }
    mesh->SetPolys(polys);
  }
  return this->Studio->commitModel(
    text.isEmpty() ? tr("Transform %1").arg(this->Studio->partName(part)) : text,
    this->EditedModel({ { part, mesh } }, {}));
}

bool qCwModelingController::startAlign(unsigned int part, unsigned int target)
{
  const QString title = tr("Align");
  if (this->Worker)
  {
    this->fail(title, tr("An alignment is running."));
    return false;
  }
  if (!this->validPart(part, title) || !this->validPart(target, title))
  {
    return false;
  }
  if (part == target)
  {
    this->fail(title, tr("Select another part (or an inserted box) to align to."));
    return false;
  }
  // Plain copies of the two surfaces: the worker touches no VTK object.
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  auto source =
    std::make_shared<cw::SurfaceMesh>(cw::SurfaceFromPolyData(cw::GetPartMesh(model, part)));
  auto goal =
    std::make_shared<cw::SurfaceMesh>(cw::SurfaceFromPolyData(cw::GetPartMesh(model, target)));
  emit this->statusMessage(
    tr("Aligning %1 to %2...").arg(this->Studio->partName(part), this->Studio->partName(target)));
  return this->launchAlign(part, target, source, goal, false);
}

bool qCwModelingController::canNextAlignment() const
{
  return !this->Worker && this->Aligned.Source && this->Aligned.Model &&
    this->Aligned.Model.GetPointer() == this->Studio->sourceModel();
}

bool qCwModelingController::startNextAlignment()
{
  const QString title = tr("Next alignment");
  if (this->Worker)
  {
    this->fail(title, tr("An alignment is running."));
    return false;
  }
  if (!this->Aligned.Source)
  {
    this->fail(title, tr("Align a part first: the next alignment is another placement of it."));
    return false;
  }
  if (!this->canNextAlignment())
  {
    this->fail(title,
      tr("The model changed since %1 was aligned; align it again.")
        .arg(this->Studio->partName(this->Aligned.Part)));
    return false;
  }
  if (!this->Aligned.Alternatives.empty())
  {
    const int n = int(this->Aligned.Alternatives.size());
    const bool ok = this->applyAlternative((this->Aligned.Index + 1) % n);
    emit this->alignmentFinished(ok);
    return ok;
  }
  emit this->statusMessage(tr("Finding the other placements of %1 on %2...")
                             .arg(this->Studio->partName(this->Aligned.Part),
                               this->Studio->partName(this->Aligned.Target)));
  return this->launchAlign(
    this->Aligned.Part, this->Aligned.Target, this->Aligned.Source, this->Aligned.Goal, true);
}

bool qCwModelingController::nextAlignment()
{
  bool ok = false;
  bool done = false;
  auto c = connect(this, &qCwModelingController::alignmentFinished, this,
    [&](bool success)
    {
      ok = success;
      done = true;
    });
  if (this->startNextAlignment())
  {
    while (!done)
    {
      QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
    }
  }
  disconnect(c);
  return ok;
}

bool qCwModelingController::launchAlign(unsigned int part, unsigned int target,
  std::shared_ptr<const cw::SurfaceMesh> source, std::shared_ptr<const cw::SurfaceMesh> goal,
  bool alternatives)
{
  vtkSmartPointer<vtkPartitionedDataSetCollection> keep = this->Studio->sourceModel();
  const auto start = std::chrono::steady_clock::now();
  auto cancel = std::make_shared<cw::CancelFlag>();
  this->AlignCancel = cancel;
  cw::AlignmentParameters parameters = this->AlignParameters;
  parameters.Cancel = cancel.get(); // the worker owns a reference: the flag outlives it
  // The stages to the window's progress display (queued; at most one per percent or stage).
  auto last = std::make_shared<std::pair<int, std::string>>(-1, std::string());
  parameters.Progress = [this, last](const std::string& step, double fraction)
  {
    const int percent = int(fraction * 100.0);
    if (percent == last->first && step == last->second)
    {
      return;
    }
    *last = { percent, step };
    const QString text = QString::fromStdString(step);
    QMetaObject::invokeMethod(
      this, [this, fraction, text]() { emit this->alignmentProgress(fraction, text); },
      Qt::QueuedConnection);
  };
  emit this->alignmentStarted(
    (alternatives ? tr("Next alignment of %1") : tr("Align %1")).arg(this->Studio->partName(part)));
  this->Worker = std::make_unique<std::thread>(
    [this, source, goal, part, target, keep, start, parameters, cancel, alternatives]()
    {
      auto results = std::make_shared<std::vector<cw::AlignmentResult>>();
      QString error;
      try
      {
        if (alternatives)
        {
          *results = cw::AlignAlternatives(*source, *goal, AlternativesWanted, parameters);
        }
        else
        {
          results->push_back(cw::AlignOptimal(*source, *goal, parameters));
        }
      }
      catch (const cw::Cancelled&)
      {
        error = tr("Alignment cancelled."); // finishAlign sees the flag and drops it quietly
      }
      catch (const std::exception& e)
      {
        error = QString::fromStdString(e.what());
      }
      const double seconds = Since(start);
      QMetaObject::invokeMethod(
        this,
        [this, part, target, source, goal, results, error, keep, seconds, alternatives]()
        {
          this->LastSeconds = seconds;
          AlignedPart aligned;
          aligned.Part = part;
          aligned.Target = target;
          aligned.Source = source;
          aligned.Goal = goal;
          this->finishAlign(std::move(aligned), results, error, keep, alternatives);
        },
        Qt::QueuedConnection);
    });
  return true;
}

bool qCwModelingController::applyAlternative(int index)
{
  AlignedPart& a = this->Aligned;
  const cw::AlignmentResult& next = a.Alternatives[size_t(index)];
  // The part now is Applied(source); Next(source) = Next * Applied^-1 (part now).
  using RowMajor = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
  const RowMajor step = Eigen::Map<const RowMajor>(next.Matrix.data()) *
    Eigen::Map<const RowMajor>(a.Applied.data()).inverse();
  std::array<double, 16> move;
  Eigen::Map<RowMajor>(move.data()) = step;
  const int n = int(a.Alternatives.size());
  if (!this->transformPart(a.Part, move,
        tr("Next alignment of %1 (%2 of %3)")
          .arg(this->Studio->partName(a.Part))
          .arg(index + 1)
          .arg(n)))
  {
    return false;
  }
  a.Applied = next.Matrix;
  a.Index = index;
  a.Model = this->Studio->sourceModel();
  this->LastAlignment = next;
  emit this->statusMessage(tr("Placement %1 of %2 of %3: SSD distance %4%5")
                             .arg(index + 1)
                             .arg(n)
                             .arg(this->Studio->partName(a.Part))
                             .arg(next.Distance, 0, 'g', 3)
                             .arg(next.Mirror ? tr(", mirrored") : QString()));
  return true;
}

void qCwModelingController::finishAlign(AlignedPart aligned,
  std::shared_ptr<std::vector<cw::AlignmentResult>> results, const QString& error,
  vtkPartitionedDataSetCollection* model, bool alternatives)
{
  const unsigned int part = aligned.Part;
  this->Worker->join();
  this->Worker.reset();
  const bool cancelled = this->AlignCancel->IsCancelled();
  this->AlignCancel.reset();
  const QString title = alternatives ? tr("Next alignment") : tr("Align");
  bool ok = error.isEmpty();
  if (cancelled)
  {
    // Cancelled: whatever the worker finished with (stopped at a poll, or done just before the
    // click) is dropped; the model is the one before the alignment.
    ok = false;
    emit this->statusMessage(tr("Alignment of %1 cancelled").arg(this->Studio->partName(part)));
    emit this->alignmentCancelled();
  }
  else if (!ok)
  {
    this->fail(title, error);
  }
  else if (model != this->Studio->sourceModel())
  {
    this->fail(title, tr("The model changed while aligning; align again."));
    ok = false;
  }
  else if (alternatives)
  {
    // The placement applied now is one of the alternatives (within their distinctness) or, if
    // none is near it, goes first; the part moves to the one after it.
    AlignedPart& a = this->Aligned;
    a.Alternatives = *results;
    int current = -1;
    double nearest = 0.05; // cw::AlignAlternatives' default distinctness, RMS radii
    for (size_t k = 0; k < a.Alternatives.size(); ++k)
    {
      const double e = cw::PlacementError(*a.Source, a.Alternatives[k].Matrix, a.Applied);
      if (e < nearest)
      {
        nearest = e;
        current = int(k);
      }
    }
    if (current < 0)
    {
      cw::AlignmentResult applied = this->LastAlignment;
      applied.Matrix = a.Applied;
      a.Alternatives.insert(a.Alternatives.begin(), applied);
      current = 0;
    }
    a.Index = current;
    if (a.Alternatives.size() < 2)
    {
      emit this->statusMessage(
        tr("%1 has no other distinct placement on %2")
          .arg(this->Studio->partName(a.Part), this->Studio->partName(a.Target)));
      ok = false;
    }
    else
    {
      ok = this->applyAlternative((current + 1) % int(a.Alternatives.size()));
    }
  }
  else
  {
    const cw::AlignmentResult& result = results->front();
    this->LastAlignment = result;
    ok = this->transformPart(part, result.Matrix,
      tr("Align %1 (distance %2)").arg(this->Studio->partName(part)).arg(result.Distance));
    if (ok)
    {
      // What Next alignment starts from.
      this->Aligned = std::move(aligned);
      this->Aligned.Applied = result.Matrix;
      this->Aligned.Model = this->Studio->sourceModel();
      emit this->statusMessage(tr("Aligned %1: SSD distance %2, scale %3%4, %5 s")
                                 .arg(this->Studio->partName(part))
                                 .arg(result.Distance, 0, 'g', 3)
                                 .arg(result.Scale, 0, 'g', 3)
                                 .arg(result.Mirror ? tr(", mirrored") : QString())
                                 .arg(this->LastSeconds, 0, 'f', 2));
    }
  }
  emit this->alignmentFinished(ok);
}

void qCwModelingController::cancelAlign()
{
  if (this->Worker && this->AlignCancel)
  {
    this->AlignCancel->Cancel();
    emit this->alignmentCancelling();
    emit this->statusMessage(tr("Cancelling the alignment..."));
  }
}

bool qCwModelingController::alignPart(unsigned int part, unsigned int target)
{
  bool ok = false;
  bool done = false;
  auto c = connect(this, &qCwModelingController::alignmentFinished, this,
    [&](bool success)
    {
      ok = success;
      done = true;
    });
  if (this->startAlign(part, target))
  {
    while (!done)
    {
      QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 50);
    }
  }
  disconnect(c);
  return ok;
}

bool qCwModelingController::joinParts(unsigned int a, unsigned int b, double smoothingDistance)
{
  cw::JoinParameters p;
  p.SmoothingDistance = smoothingDistance;
  return this->joinParts(a, b, p);
}

bool qCwModelingController::joinParts(
  unsigned int a, unsigned int b, const cw::JoinParameters& parameters)
{
  return this->previewJoin(a, b, parameters) && this->acceptJoin();
}

bool qCwModelingController::previewJoin(
  unsigned int a, unsigned int b, const cw::JoinParameters& parameters)
{
  const QString title = tr("Join");
  this->cancelJoin();
  if (!this->validPart(a, title) || !this->validPart(b, title))
  {
    return false;
  }
  if (a == b)
  {
    this->fail(title, tr("Select two different parts."));
    return false;
  }
  vtkPartitionedDataSetCollection* model = this->Studio->sourceModel();
  const auto start = std::chrono::steady_clock::now();
  vtkNew<vtkCwJoinParts> join;
  vtkNew<cw::VtkErrorCapture> errors;
  errors->Watch(join);
  join->SetInputData(cw::GetPartMesh(model, a));
  join->SetPartBData(cw::GetPartMesh(model, b));
  join->SetLoopA(parameters.LoopA);
  join->SetLoopB(parameters.LoopB);
  join->SetSmoothingDistance(parameters.SmoothingDistance);
  join->SetSmoothingWeight(parameters.SmoothingWeight);
  join->SetSmoothingIterations(parameters.SmoothingIterations);
  join->Update();
  if (errors->Errors > 0 || join->GetOutput()->GetNumberOfPolys() == 0)
  {
    this->fail(title,
      tr("Cannot join %1 and %2: %3")
        .arg(this->Studio->partName(a), this->Studio->partName(b),
          QString::fromStdString(
            errors->First.empty() ? std::string("no joined surface") : errors->First)));
    return false;
  }
  auto joined = vtkSmartPointer<vtkPolyData>::New();
  joined->DeepCopy(join->GetOutput());
  if (vtkAbstractArray* color =
        cw::GetPartMesh(model, a)->GetFieldData()->GetAbstractArray("Color"))
  {
    joined->GetFieldData()->AddArray(color);
  }
  this->LastSeconds = Since(start);
  this->JoinPreview = joined;
  this->JoinPreviewResult = join->GetResult();
  this->JoinModel = model;
  this->JoinA = a;
  this->JoinB = b;
  emit this->joinPreviewChanged();
  emit this->statusMessage(
    tr("Join of %1 and %2: %3 fillet triangles, %4 vertices blended; Accept or Cancel")
      .arg(this->Studio->partName(a), this->Studio->partName(b))
      .arg(this->JoinPreviewResult.FilletTriangles)
      .arg(this->JoinPreviewResult.SmoothedVertices));
  return true;
}

bool qCwModelingController::acceptJoin()
{
  const QString title = tr("Join");
  if (!this->JoinPreview || this->JoinModel != this->Studio->sourceModel())
  {
    this->cancelJoin();
    this->fail(title, tr("Preview a join first (Join with)."));
    return false;
  }
  const unsigned int a = this->JoinA, b = this->JoinB;
  vtkSmartPointer<vtkPolyData> joined = this->JoinPreview;
  const QString text =
    tr("Join %1 and %2").arg(this->Studio->partName(a), this->Studio->partName(b));
  auto model = this->EditedModel({ { a, joined }, { b, nullptr } }, {});
  this->JoinPreview = nullptr; // before the commit's partsChanged
  this->JoinModel = nullptr;
  emit this->joinPreviewChanged();
  return this->Studio->commitModel(text, model);
}

void qCwModelingController::cancelJoin()
{
  if (this->JoinPreview)
  {
    this->JoinPreview = nullptr;
    this->JoinModel = nullptr;
    emit this->joinPreviewChanged();
  }
}

std::vector<std::vector<std::array<double, 3>>> qCwModelingController::boundaryLoops(
  unsigned int part) const
{
  std::vector<std::vector<std::array<double, 3>>> out;
  if (!this->Studio->hasModel() || part >= this->Studio->partCount())
  {
    return out;
  }
  try
  {
    const cw::IndexedMesh m =
      vtkCwJoinParts::ToTriangleMesh(cw::GetPartMesh(this->Studio->sourceModel(), part));
    for (const cw::BoundaryLoop& loop : cw::BoundaryLoops(m))
    {
      out.emplace_back();
      for (int v : loop)
      {
        out.back().push_back(m.Points[std::size_t(v)]);
      }
    }
  }
  catch (const std::exception&)
  {
    out.clear(); // not simple loops: the join says why
  }
  return out;
}

int qCwModelingController::nearestLoop(unsigned int part, const cw::CameraParameters& camera, int w,
  int h, double x, double y, double maxPixels, double* pixels) const
{
  cw::Stroke s;
  s.Camera = camera;
  s.Width = w;
  s.Height = h;
  s.Points = { { { x, y } } };
  s.Radius = 1.0;
  int best = -1;
  double bestDistance = std::numeric_limits<double>::infinity();
  try
  {
    const cw::StrokeView view(s);
    const auto loops = this->boundaryLoops(part);
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      for (std::size_t k = 0; k < loops[l].size(); ++k)
      {
        const cw::ProjectedPoint a = view.Project(loops[l][k]);
        const cw::ProjectedPoint b = view.Project(loops[l][(k + 1) % loops[l].size()]);
        if (!a.Valid || !b.Valid)
        {
          continue;
        }
        const double d = SegmentDistance(a, b, x, y);
        if (d < bestDistance)
        {
          bestDistance = d;
          best = int(l);
        }
      }
    }
  }
  catch (const std::exception&)
  {
    return -1; // an empty view
  }
  if (pixels)
  {
    *pixels = bestDistance;
  }
  return bestDistance <= maxPixels ? best : -1;
}

bool qCwModelingController::removePart(unsigned int part)
{
  if (!this->validPart(part, tr("Remove part")))
  {
    return false;
  }
  if (this->Studio->partCount() == 1)
  {
    this->fail(tr("Remove part"), tr("A model keeps at least one part."));
    return false;
  }
  return this->Studio->commitModel(tr("Remove %1").arg(this->Studio->partName(part)),
    this->EditedModel({ { part, nullptr } }, {}));
}

bool qCwModelingController::saveGlb(const QString& path)
{
  if (!this->Studio->hasModel())
  {
    this->fail(tr("Save model"), tr("Open a model first."));
    return false;
  }
  try
  {
    cw::WriteGlb(this->Studio->sourceModel(), path.toStdString());
  }
  catch (const std::exception& e)
  {
    this->fail(tr("Cannot save the model"), QString::fromStdString(e.what()));
    return false;
  }
  emit this->statusMessage(tr("Model saved to %1").arg(path));
  return true;
}

// --- scissors -----------------------------------------------------------------------------

bool qCwModelingController::scissorStroke(unsigned int part, const cw::Stroke& stroke)
{
  const QString title = tr("Scissors");
  if (!this->validPart(part, title))
  {
    return false;
  }
  vtkPolyData* mesh = cw::GetPartMesh(this->Studio->sourceModel(), part);
  const auto start = std::chrono::steady_clock::now();
  try
  {
    const bool same =
      this->Scissors && this->ScissorPart == int(part) && this->ScissorSource == mesh;
    if (!same)
    {
      this->ScissorMesh = vtkCwScissorCut::ToIndexedMesh(mesh);
      this->Scissors =
        std::make_unique<cw::IntelligentScissors>(this->ScissorMesh, this->ScissorSettings);
      this->ScissorPart = int(part);
      this->ScissorSource = mesh;
      this->Strokes = 0;
      this->LaserLines.clear();
    }
    if (this->Laser)
    {
      this->Scissors->Laser(stroke);
    }
    else if (this->Scissors->GetContour().empty())
    {
      this->Scissors->Cut(stroke);
    }
    else
    {
      this->Scissors->OverDraw(stroke);
    }
    ++this->Strokes;
    if (this->Laser)
    {
      // The laser cuts as the split traces them (the scissors loop, if any, comes first).
      const cw::ScissorResult r = this->Scissors->Split();
      this->LaserLines.clear();
      for (std::size_t c = this->Scissors->GetContour().empty() ? 0 : 1; c < r.Contours.size(); ++c)
      {
        this->LaserLines.push_back(r.Contours[c]);
        if (r.ContourClosed[c] && !r.Contours[c].empty())
        {
          this->LaserLines.back().push_back(r.Contours[c].front()); // drawn closed
        }
      }
    }
  }
  catch (const std::exception& e)
  {
    this->fail(title, QString::fromStdString(e.what()));
    return false;
  }
  this->ProposedCut.clear();
  const cw::ScissorGraph& g = this->Scissors->GetGraph();
  for (int v : this->Scissors->GetContour())
  {
    this->ProposedCut.push_back(g.Points[v]);
  }
  this->LastSeconds = Since(start);
  emit this->scissorsChanged();
  emit this->statusMessage(tr("Proposed cut: %1 vertices (%2 s); Accept, or draw over it")
                             .arg(this->ProposedCut.size())
                             .arg(this->LastSeconds, 0, 'f', 2));
  return true;
}

bool qCwModelingController::acceptCut()
{
  const QString title = tr("Accept cut");
  if (!this->Scissors || !this->hasProposedCut() || !this->validPart(this->ScissorPart, title))
  {
    this->fail(title, tr("Draw a stroke across a part first."));
    return false;
  }
  const cw::ScissorResult r = this->Scissors->Split();
  const std::string refusal = cw::SplitRefusal(r);
  if (!refusal.empty())
  {
    this->fail(title, tr("Not cut: %1.").arg(QString::fromStdString(refusal)));
    return false;
  }
  const unsigned int part = unsigned(this->ScissorPart);
  const std::string name = this->Studio->partName(part).toStdString();
  std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>> pieces;
  for (int k = 0; k < r.NumberOfParts; ++k)
  {
    pieces.emplace_back(name + "." + std::to_string(k + 1),
      PieceMesh(this->ScissorMesh, r.TriangleParts, k, this->ScissorSource));
  }
  auto clip = vtkSmartPointer<vtkPolyData>::New();
  clip->DeepCopy(pieces.front().second);
  const QString clipName = QString::fromStdString(pieces.front().first);
  auto model = this->EditedModel({ { part, nullptr } }, pieces);
  if (!this->Studio->commitModel(
        tr("Scissors: %1 into %2 parts").arg(QString::fromStdString(name)).arg(r.NumberOfParts),
        model))
  {
    return false;
  }
  this->cancelCut();
  this->Clipboard = clip;
  this->ClipboardName = clipName;
  emit this->clipboardChanged();
  emit this->statusMessage(tr("%1 cut into %2 parts (%3 copied)")
                             .arg(QString::fromStdString(name))
                             .arg(r.NumberOfParts)
                             .arg(clipName));
  return true;
}

void qCwModelingController::cancelCut()
{
  const bool had = this->Scissors != nullptr;
  this->Scissors.reset();
  this->ScissorMesh = cw::IndexedMesh();
  this->ScissorSource = nullptr;
  this->ScissorPart = -1;
  this->Strokes = 0;
  this->ProposedCut.clear();
  this->LaserLines.clear();
  if (had)
  {
    emit this->scissorsChanged();
  }
}
