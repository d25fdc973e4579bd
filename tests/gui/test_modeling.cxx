// GUI tests of the modeling-by-example session in Cutaway Studio (Funkhouser et al. 2004,
// Fig. 2; issues 8, 9, 10): the real main window under the private Xvfb, driven with
// synthesized mouse and key events (QTest). No sleeps: events are processed until a
// condition holds, with a timeout that fails the test. Screenshots go to
// build/test-output/gui/; the time of each session step is printed (and recorded as a test
// property) for the session figures.
#include "cwCancelPoll.h"
#include "cwDisplay.h"
#include "cwGuiTestFixture.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwModelWriter.h"
#include "cwResourceLimits.h"
#include "cwScissorShapes.h"
#include "cwShapeIndex.h"
#include "cwTestUtil.h"
#include "qCwModelingPanel.h"
#include "qCwStudioController.h"
#include "qCwStudioProgress.h"
#include "qCwStudioWindow.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QSurfaceFormat>
#include <QTest>
#include <QTreeWidget>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAppendPolyData.h>
#include <vtkBoxRepresentation.h>
#include <vtkCellArray.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkIdList.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <thread>
#include <unistd.h>

namespace
{

using cwtest::Sanitized;

const std::string OutputDir = std::string(CUTAWAY_BINARY_DIR) + "/test-output/gui";

bool WaitFor(const std::function<bool()>& done, int timeoutMs = 60000)
{
  return cwtest::WaitFor(done, timeoutMs);
}

using cwtest::Screenshot;

void Step(const char* name, double seconds)
{
  std::cout << "modeling step " << name << ": " << seconds << " s\n";
  ::testing::Test::RecordProperty(std::string("seconds_") + name, std::to_string(seconds));
}

vtkSmartPointer<vtkPolyData> Triangles(vtkAlgorithm* source, vtkTransform* t = nullptr)
{
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkTransformPolyDataFilter> move;
  vtkNew<vtkTransform> identity;
  move->SetTransform(t ? t : identity.Get());
  move->SetInputConnection(tri->GetOutputPort());
  move->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(move->GetOutput());
  return pd;
}

/// An open tube (no caps) along y: its two rims are the open boundaries a join needs.
vtkSmartPointer<vtkPolyData> OpenTube(double radius, double height, vtkTransform* t = nullptr)
{
  vtkNew<vtkCylinderSource> c;
  c->SetRadius(radius);
  c->SetHeight(height);
  c->SetResolution(32);
  c->CappingOff();
  return Triangles(c, t);
}

void WriteParts(const std::string& path,
  const std::vector<std::pair<std::string, vtkSmartPointer<vtkPolyData>>>& parts)
{
  std::vector<cw::RawPart> raw;
  for (const auto& p : parts)
  {
    cw::RawPart r;
    r.Name = p.first;
    r.Mesh = p.second;
    raw.push_back(r);
  }
  cw::WriteModel(cw::BuildModel(raw), path);
}

Eigen::Vector3d Centroid(vtkPolyData* mesh)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    c += Eigen::Vector3d(p[0], p[1], p[2]);
  }
  return c / double(mesh->GetNumberOfPoints());
}

/// The unit principal axis of the points (largest variance).
Eigen::Vector3d PrincipalAxis(vtkPolyData* mesh)
{
  const Eigen::Vector3d c = Centroid(mesh);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  return eig.eigenvectors().col(2);
}

/// A tube along y of radius r from y0 to y1, `rings` segments along and `around` around,
/// outward triangles, each end closed by a flat fan cap when asked (an open end is a boundary
/// loop for a join).
vtkSmartPointer<vtkPolyData> RingTube(double radius, double y0, double y1, int rings, int around,
  bool capBottom, bool capTop, double x = 0.0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i <= rings; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const double t = 2 * M_PI * j / around;
      points->InsertNextPoint(
        x + radius * std::cos(t), y0 + (y1 - y0) * i / rings, radius * std::sin(t));
    }
  }
  auto id = [around](int i, int j) { return vtkIdType(i * around + (j % around)); };
  vtkNew<vtkCellArray> polys;
  for (int i = 0; i < rings; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      const vtkIdType a[3] = { id(i, j), id(i + 1, j), id(i, j + 1) };
      const vtkIdType b[3] = { id(i + 1, j), id(i + 1, j + 1), id(i, j + 1) };
      polys->InsertNextCell(3, a);
      polys->InsertNextCell(3, b);
    }
  }
  for (int end = 0; end < 2; ++end)
  {
    if (end == 0 ? !capBottom : !capTop)
    {
      continue;
    }
    const vtkIdType c = points->InsertNextPoint(x, end == 0 ? y0 : y1, 0);
    const int i = end == 0 ? 0 : rings;
    for (int j = 0; j < around; ++j)
    {
      const vtkIdType t[3] = { c, end == 0 ? id(i, j) : id(i, j + 1),
        end == 0 ? id(i, j + 1) : id(i, j) };
      polys->InsertNextCell(3, t);
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  return pd;
}

vtkSmartPointer<vtkPolyData> Box(
  const std::array<double, 3>& centre, const std::array<double, 3>& size)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetCenter(centre[0], centre[1], centre[2]);
  cube->SetXLength(size[0]);
  cube->SetYLength(size[1]);
  cube->SetZLength(size[2]);
  return Triangles(cube);
}

/// A model's geometry exactly: per part its name, point coordinates and triangles' ids.
struct ModelSnapshot
{
  std::vector<std::string> Names;
  std::vector<std::vector<double>> Points;
  std::vector<std::vector<vtkIdType>> Cells;
  bool operator==(const ModelSnapshot& o) const
  {
    return this->Names == o.Names && this->Points == o.Points && this->Cells == o.Cells;
  }
};

ModelSnapshot Snap(vtkPartitionedDataSetCollection* model)
{
  ModelSnapshot s;
  for (unsigned int i = 0; i < cw::GetNumberOfParts(model); ++i)
  {
    vtkPolyData* m = cw::GetPartMesh(model, i);
    s.Names.push_back(cw::GetPartName(model, i));
    s.Points.emplace_back();
    for (vtkIdType p = 0; p < m->GetNumberOfPoints(); ++p)
    {
      double x[3];
      m->GetPoint(p, x);
      s.Points.back().insert(s.Points.back().end(), x, x + 3);
    }
    s.Cells.emplace_back();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkCellArray* polys = m->GetPolys();
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
    {
      s.Cells.back().push_back(n);
      s.Cells.back().insert(s.Cells.back().end(), ids, ids + n);
    }
  }
  return s;
}

/// Edges of a triangle mesh: every undirected edge used by exactly two triangles, once in each
/// direction (closed and consistently oriented), or the first problem.
std::string WatertightProblem(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++directed[{ ids[k], ids[(k + 1) % n] }];
    }
  }
  for (const auto& [e, count] : directed)
  {
    const auto back = directed.find({ e.second, e.first });
    if (count != 1 || back == directed.end() || back->second != 1)
    {
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " used " +
        std::to_string(count) + " time(s) this way, " +
        std::to_string(back == directed.end() ? 0 : back->second) + " the other";
    }
  }
  return {};
}

/// The largest dihedral angle (degrees, between the two triangles' normals) over the edges
/// whose midpoint's y lies in [y0, y1].
double MaxDihedral(vtkPolyData* mesh, double y0, double y1)
{
  std::map<std::pair<vtkIdType, vtkIdType>, std::vector<Eigen::Vector3d>> faces;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  vtkCellArray* polys = mesh->GetPolys();
  auto P = [mesh](vtkIdType i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    const Eigen::Vector3d normal =
      (P(ids[1]) - P(ids[0])).cross(P(ids[2]) - P(ids[0])).normalized();
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      faces[{ std::min(a, b), std::max(a, b) }].push_back(normal);
    }
  }
  double worst = 0;
  for (const auto& [e, normals] : faces)
  {
    const double y = 0.5 * (P(e.first).y() + P(e.second).y());
    if (normals.size() == 2 && y >= y0 && y <= y1)
    {
      worst =
        std::max(worst, std::acos(std::clamp(normals[0].dot(normals[1]), -1.0, 1.0)) * 180 / M_PI);
    }
  }
  return worst;
}

int LeafCount(QTreeWidget* tree)
{
  int n = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
  {
    n += (*it)->data(0, Qt::UserRole + 1).isValid() ? 1 : 0;
  }
  return n;
}

class Modeling : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->Window = std::make_unique<qCwStudioWindow>();
    ASSERT_TRUE(cwtest::ShowActive(this->Window.get(), 1200, 760));
    this->Panel = this->Window->findChild<qCwModelingPanel*>();
    ASSERT_NE(this->Panel, nullptr);
    if (Sanitized)
    {
      // Unoptimized, instrumented builds: a coarser correlation (the same kernel) keeps the test
      // within the CI budget; the tests' checks hold at either setting.
      cw::AlignmentParameters coarse;
      coarse.GridSize = 32;
      coarse.Bandwidth = 8;
      coarse.IcpSamples = 1000;
      this->M()->setAlignmentParameters(coarse);
    }
  }
  void TearDown() override
  {
    this->Window->close();
    this->Window.reset();
    QCoreApplication::processEvents();
  }
  qCwStudioController* C() { return this->Window->controller(); }
  qCwModelingController* M() { return this->Panel->modeling(); }
  QPushButton* Button(const char* name)
  {
    auto* b = this->Window->findChild<QPushButton*>(name);
    EXPECT_NE(b, nullptr) << name;
    return b;
  }
  void Select(unsigned int part)
  {
    QTreeWidgetItem* item = this->Window->partItem(part);
    ASSERT_NE(item, nullptr);
    this->Window->partTree()->setCurrentItem(item);
  }
  /// The widget pixel of a world point in the view (for clicks and strokes).
  QPoint ToWidget(const Eigen::Vector3d& p)
  {
    vtkRenderer* ren = this->Window->renderer();
    ren->SetWorldPoint(p.x(), p.y(), p.z(), 1);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    const int h = this->Window->renderWindow()->GetSize()[1];
    return QPoint(int(std::lround(d[0])), h - 1 - int(std::lround(d[1])));
  }
  void Stroke(const std::vector<QPoint>& stroke, Qt::KeyboardModifiers mods = Qt::NoModifier)
  {
    QWidget* view = this->Window->view();
    QTest::mousePress(view, Qt::LeftButton, mods, stroke.front());
    for (const QPoint& p : stroke)
    {
      QMouseEvent move(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, mods);
      QCoreApplication::sendEvent(view, &move);
    }
    QTest::mouseRelease(view, Qt::LeftButton, mods, stroke.back());
  }
  void Undo() { QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier); }
  void Redo()
  {
    QTest::keyClick(this->Window.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  }

  std::unique_ptr<qCwStudioWindow> Window;
  qCwModelingPanel* Panel = nullptr;
  cwtest::TempDir Tmp;
};

} // namespace

// Fig. 2 (b)-(f) on a small model: paste a part copied from another model, insert a box,
// align the part to the box, join it to the body, undo, redo, save .glb, reload.
TEST_F(Modeling, PasteAlignToBoxJoinUndoSaveReload)
{
  const std::string body = this->Tmp.File("body.glb");
  WriteParts(body, { { "body", OpenTube(0.5, 2.0) } });
  // The part to copy: a tube twice the size, turned and moved off in its own model.
  vtkNew<vtkTransform> away;
  away->Translate(5, -3, 2);
  away->RotateWXYZ(50, 1, 0.3, 0.2);
  const std::string donor = this->Tmp.File("donor.glb");
  WriteParts(donor, { { "leg", OpenTube(1.0, 4.0, away) }, { "foot", OpenTube(0.2, 0.3) } });

  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(body)));
  ASSERT_TRUE(this->M()->copyPartFromFile(QString::fromStdString(donor), "leg"));
  QTest::mouseClick(this->Button("pastePart"), Qt::LeftButton);
  ASSERT_EQ(this->C()->partCount(), 2u) << this->C()->lastError().toStdString();
  EXPECT_EQ(this->C()->partName(1), "leg");
  EXPECT_EQ(LeafCount(this->Window->partTree()), 2);
  EXPECT_TRUE(this->C()->isModelEdited());
  const Eigen::Vector3d pastedAt = Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1));

  // A box above the body: x 0.5..-0.5, y 1..3, z -0.5..0.5.
  const std::array<double, 3> centre{ { 0, 2, 0 } }, size{ { 1, 2, 1 } };
  ASSERT_EQ(this->M()->insertBox(centre, size), 2);
  ASSERT_EQ(this->C()->partName(2), "box");

  // Align (GUI): select the leg, choose the box, click; the worker reports.
  this->Select(1);
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(2);
  QTest::mouseClick(this->Button("alignPart"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  Step("align_to_box", this->M()->lastSeconds());
  vtkPolyData* leg = cw::GetPartMesh(this->C()->sourceModel(), 1);
  ASSERT_EQ(this->C()->partName(1), "leg") << this->C()->lastError().toStdString();
  const Eigen::Vector3d c = Centroid(leg);
  EXPECT_LT((c - Eigen::Vector3d(centre[0], centre[1], centre[2])).norm(), 0.05) << c.transpose();
  const Eigen::Vector3d axis = PrincipalAxis(leg);
  EXPECT_GT(std::abs(axis.y()), std::cos(5.0 * M_PI / 180)) << axis.transpose();
  double b[6];
  leg->GetBounds(b);
  // A tube scaled to the box's spread: its long extent matches the box's within 25%, its
  // cross-section stays inside the box's, give or take the same.
  EXPECT_NEAR(b[3] - b[2], size[1], 0.25 * size[1]);
  EXPECT_NEAR(b[1] - b[0], size[0], 0.25 * size[0]);
  EXPECT_NEAR(b[5] - b[4], size[2], 0.25 * size[2]);
  this->C()->moveCamera(cw::DefaultCamera(this->C()->sourceModel()));
  Screenshot(this->Window.get(), "10-modeling-aligned");

  // Remove the box, then join the leg onto the body (GUI).
  ASSERT_TRUE(this->M()->removePart(2));
  const vtkIdType bodyTris = cw::GetPartMesh(this->C()->sourceModel(), 0)->GetNumberOfPolys();
  const vtkIdType legTris = cw::GetPartMesh(this->C()->sourceModel(), 1)->GetNumberOfPolys();
  this->Select(0);
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);
  QTest::mouseClick(this->Button("joinParts"), Qt::LeftButton); // a preview first
  EXPECT_EQ(this->C()->partCount(), 2u);
  QTest::mouseClick(this->Button("acceptJoin"), Qt::LeftButton);
  ASSERT_EQ(this->C()->partCount(), 1u) << this->C()->lastError().toStdString();
  Step("join", this->M()->lastSeconds());
  EXPECT_EQ(this->C()->partName(0), "body");
  const vtkIdType joined = cw::GetPartMesh(this->C()->sourceModel(), 0)->GetNumberOfPolys();
  EXPECT_GT(joined, bodyTris + legTris); // fillet triangles between the two rims
  EXPECT_EQ(LeafCount(this->Window->partTree()), 1);
  this->C()->moveCamera(cw::DefaultCamera(this->C()->sourceModel()));
  Screenshot(this->Window.get(), "11-modeling-joined");

  // Undo the join, the removal, the alignment: the leg is where it was pasted.
  this->Undo();
  EXPECT_EQ(this->C()->partCount(), 2u);
  EXPECT_EQ(LeafCount(this->Window->partTree()), 2);
  this->Undo();
  EXPECT_EQ(this->C()->partCount(), 3u);
  this->Undo();
  EXPECT_LT((Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1)) - pastedAt).norm(), 1e-9);
  // Redo all three: joined again, the same triangles.
  this->Redo();
  this->Redo();
  this->Redo();
  ASSERT_EQ(this->C()->partCount(), 1u);
  EXPECT_EQ(cw::GetPartMesh(this->C()->sourceModel(), 0)->GetNumberOfPolys(), joined);

  // Save as a multi-part .glb with the pasted box too, reload, compare names and triangles.
  ASSERT_GE(this->M()->insertBox({ { 3, 0, 0 } }, { { 1, 1, 1 } }, "crate"), 0);
  const std::string saved = this->Tmp.File("result.glb");
  ASSERT_TRUE(this->M()->saveGlb(QString::fromStdString(saved)));
  auto back = cw::ReadModel(saved);
  ASSERT_EQ(cw::GetNumberOfParts(back), this->C()->partCount());
  for (unsigned int i = 0; i < this->C()->partCount(); ++i)
  {
    EXPECT_EQ(cw::GetPartName(back, i), this->C()->partName(i).toStdString());
    EXPECT_EQ(cw::GetPartMesh(back, i)->GetNumberOfPolys(),
      cw::GetPartMesh(this->C()->sourceModel(), i)->GetNumberOfPolys());
  }
  // A pipeline saved now names the edited model, written beside it as .glb.
  const std::string pipeline = this->Tmp.File("session.json");
  ASSERT_TRUE(this->Window->savePipelineTo(QString::fromStdString(pipeline)));
  ASSERT_TRUE(std::filesystem::exists(pipeline + ".model.glb"));
  EXPECT_EQ(cw::GetNumberOfParts(cw::ReadModel(pipeline + ".model.glb")), 2u);
  {
    qCwStudioWindow other;
    ASSERT_TRUE(other.openFile(QString::fromStdString(pipeline)))
      << other.controller()->lastError().toStdString();
    EXPECT_EQ(other.controller()->partCount(), 2u);
    EXPECT_EQ(other.controller()->partName(1), "crate");
  }

  // A join the parts cannot make (closed boxes: no open boundary) is refused, nothing changes.
  QString error;
  QObject::connect(this->M(), &qCwModelingController::errorOccurred,
    [&](const QString&, const QString& m) { error = m; });
  ASSERT_GE(this->M()->insertBox({ { 6, 0, 0 } }, { { 1, 1, 1 } }, "lid"), 0);
  const int undoSteps = this->C()->undoStack()->count();
  EXPECT_FALSE(this->M()->joinParts(1, 2));
  EXPECT_TRUE(error.contains("crate")) << error.toStdString();
  EXPECT_EQ(this->C()->partCount(), 3u);
  EXPECT_EQ(this->C()->undoStack()->count(), undoSteps);

  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(saved)));
  EXPECT_EQ(LeafCount(this->Window->partTree()), 2);
  EXPECT_FALSE(this->C()->isModelEdited());
}

// Fig. 2 (d): a copy of a part, pasted and moved away (turned, shifted, scaled), aligned back
// onto the selected original: apex and centroid come back to the original's.
TEST_F(Modeling, PastedCopyAlignedToASelectedPartRecoversItsPose)
{
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(32);
  cone->SetHeight(2.0);
  cone->SetRadius(0.6);
  cone->SetCenter(0.3, -0.2, 0.1);
  const std::string file = this->Tmp.File("cone.glb");
  WriteParts(file, { { "cone", Triangles(cone) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  this->Select(0);
  QTest::mouseClick(this->Button("copyPart"), Qt::LeftButton);
  QTest::mouseClick(this->Button("pastePart"), Qt::LeftButton);
  ASSERT_EQ(this->C()->partCount(), 2u);
  EXPECT_EQ(this->Panel->selectedPart(), 1); // the pasted copy is selected
  const Eigen::Matrix3d R =
    Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  std::array<double, 16> m{};
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[4 * r + c] = 1.7 * R(r, c);
    }
  }
  m[3] = 4;
  m[7] = -2;
  m[11] = 1;
  m[15] = 1;
  ASSERT_TRUE(this->M()->transformPart(1, m));
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(0);
  this->Select(1);
  QTest::mouseClick(this->Button("alignPart"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  vtkPolyData* original = cw::GetPartMesh(this->C()->sourceModel(), 0);
  vtkPolyData* aligned = cw::GetPartMesh(this->C()->sourceModel(), 1);
  double a[3], b[3];
  original->GetPoint(0, a); // vtkConeSource's point 0 is the apex
  aligned->GetPoint(0, b);
  EXPECT_LT((Eigen::Vector3d(a[0], a[1], a[2]) - Eigen::Vector3d(b[0], b[1], b[2])).norm(), 0.06);
  EXPECT_LT((Centroid(original) - Centroid(aligned)).norm(), 0.03);
  EXPECT_NEAR(this->M()->lastAlignment().Scale, 1 / 1.7, 0.02);
  // (Mirror may be either: a cone is its own mirror image in any plane through its axis.)
  this->Undo(); // the alignment
  EXPECT_GT(
    (Centroid(original) - Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1))).norm(), 3);
}

// The affine gizmo: a drag of the box widget's centre handle moves the selected part when the
// mouse is released (one undoable edit); undo puts it back.
TEST_F(Modeling, GizmoDragMovesThePartOnReleaseAndUndoPutsItBack)
{
  const std::string file = this->Tmp.File("two.glb");
  vtkNew<vtkTransform> left;
  left->Translate(-1.5, 0, 0);
  WriteParts(file, { { "a", OpenTube(0.5, 1.0, left) }, { "b", OpenTube(0.5, 1.0) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  // An oblique view: seen along an axis, a face handle would cover the centre handle.
  cw::CameraParameters cam;
  cam.Position = { { 3, 2.5, 7 } };
  this->C()->moveCamera(cam);
  this->Select(1);
  QTest::mouseClick(this->Panel->gizmoButton(), Qt::LeftButton);
  ASSERT_TRUE(this->Panel->gizmo()->GetEnabled());
  const Eigen::Vector3d before = Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1));
  // The centre handle sits at the centre of the part's bounds (0, 0, 0).
  vtkRenderer* ren = this->Window->renderer();
  const int h = this->Window->renderWindow()->GetSize()[1];
  ren->SetWorldPoint(0, 0, 0, 1);
  ren->WorldToDisplay();
  double d[3];
  ren->GetDisplayPoint(d);
  const QPoint from(int(std::lround(d[0])), h - 1 - int(std::lround(d[1])));
  // Where 60 px to the right at the handle's depth is in the world: the expected move.
  ren->SetDisplayPoint(std::lround(d[0]) + 60, std::lround(d[1]), d[2]);
  ren->DisplayToWorld();
  double w[4];
  ren->GetWorldPoint(w);
  ren->SetDisplayPoint(std::lround(d[0]), std::lround(d[1]), d[2]);
  ren->DisplayToWorld();
  double w0[4];
  ren->GetWorldPoint(w0);
  const Eigen::Vector3d expected(
    w[0] / w[3] - w0[0] / w0[3], w[1] / w[3] - w0[1] / w0[3], w[2] / w[3] - w0[2] / w0[3]);
  const QPoint to = from + QPoint(60, 0);
  QWidget* view = this->Window->view();
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, from);
  for (int k = 1; k <= 6; ++k)
  {
    QMouseEvent move(
      QEvent::MouseMove, from + QPoint(10 * k, 0), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, to);
  const Eigen::Vector3d after = Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1));
  // Moved 60 px to the right in the view plane, at the part's depth.
  EXPECT_LT((after - before - expected).norm(), 0.15 * expected.norm())
    << (after - before).transpose() << " vs " << expected.transpose();
  EXPECT_EQ(Centroid(cw::GetPartMesh(this->C()->sourceModel(), 0)),
    Centroid(cw::GetPartMesh(cw::ReadModel(file), 0)));
  EXPECT_TRUE(this->Panel->gizmo()->GetEnabled()); // on the moved part, still selected
  EXPECT_EQ(this->Panel->selectedPart(), 1);
  Screenshot(this->Window.get(), "15-gizmo-moved");
  this->Undo();
  EXPECT_LT((Centroid(cw::GetPartMesh(this->C()->sourceModel(), 1)) - before).norm(), 1e-9);
}

// Issue 8 item 5: a stroke painted across the crease of two overlapping spheres proposes a
// cut there (drawn on the mesh); Accept splits the part into two in the tree; undo restores one.
TEST_F(Modeling, ScissorsStrokeAcrossTwoSpheresSplitsThemUndoRestores)
{
  const cw::IndexedMesh spheres = cwtest::TwoSpheres(0.7, 16, 40);
  vtkNew<vtkPoints> points;
  for (const auto& p : spheres.Points)
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& t : spheres.Triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  const std::string file = this->Tmp.File("spheres.glb");
  WriteParts(file, { { "spheres", mesh } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  cw::CameraParameters cam;
  cam.Position = { { 0, 0, 6 } };
  this->C()->moveCamera(cam);
  QCoreApplication::processEvents();

  QTest::mouseClick(this->Panel->scissorsButton(), Qt::LeftButton);
  ASSERT_TRUE(this->Panel->scissorsButton()->isChecked());
  // A sloppy stroke 4 px off the front crease (x = 0), from its top to its bottom.
  QWidget* view = this->Window->view();
  vtkRenderer* ren = this->Window->renderer();
  const int h = this->Window->renderWindow()->GetSize()[1];
  auto toWidget = [&](double y, double z)
  {
    ren->SetWorldPoint(0, y, z, 1);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    return QPoint(int(std::lround(d[0])) + 4, h - 1 - int(std::lround(d[1])));
  };
  const double r = std::sqrt(1 - 0.7 * 0.7);
  std::vector<QPoint> stroke;
  for (int i = 0; i <= 30; ++i)
  {
    const double y = 0.97 * r - 1.94 * r * i / 30.0;
    const double z = std::sqrt(std::max(0.0, r * r - y * y));
    stroke.push_back(toWidget(y, z));
  }
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, stroke.front());
  for (const QPoint& p : stroke)
  {
    QMouseEvent move(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &move);
  }
  QString error;
  QObject::connect(this->M(), &qCwModelingController::errorOccurred,
    [&](const QString&, const QString& m) { error = m; });
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, stroke.back());
  ASSERT_TRUE(this->M()->hasProposedCut())
    << error.toStdString() << " (" << this->Panel->lastStroke().Points.size() << " points)";
  Step("scissors_stroke", this->M()->lastSeconds());
  EXPECT_EQ(this->Panel->lastStroke().Points.size(), stroke.size());
  // The proposal runs on the crease (within about an edge length: 40 segments of radius r).
  const double edge = 2 * M_PI * r / 40;
  for (const auto& p : this->M()->proposedCut())
  {
    EXPECT_LT(std::abs(p[0]), edge);
    EXPECT_NEAR(std::hypot(p[1], p[2]), r, edge);
  }
  EXPECT_EQ(this->M()->strokeCount(), 1);
  // Over-draw (4.3): a second stroke over the lower half of the contour, on the crease this
  // time; the contour is spliced, still closed and on the crease.
  const std::vector<std::array<double, 3>> first = this->M()->proposedCut();
  std::vector<QPoint> over;
  for (int i = 0; i <= 12; ++i)
  {
    const double y = -0.2 * r - 0.7 * r * i / 12.0;
    over.push_back(toWidget(y, std::sqrt(std::max(0.0, r * r - y * y))) - QPoint(4, 0));
  }
  QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, over.front());
  for (const QPoint& p : over)
  {
    QMouseEvent move(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QCoreApplication::sendEvent(view, &move);
  }
  QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, over.back());
  ASSERT_EQ(this->M()->strokeCount(), 2) << error.toStdString();
  ASSERT_GE(this->M()->proposedCut().size(), 3u);
  for (const auto& p : this->M()->proposedCut())
  {
    EXPECT_LT(std::abs(p[0]), edge);
    EXPECT_NEAR(std::hypot(p[1], p[2]), r, edge);
  }
  // The part of the contour above the over-draw (y > 0) is kept as it was.
  for (const auto& p : first)
  {
    if (p[1] > 0.1 * r && p[2] > 0)
    {
      EXPECT_TRUE(std::any_of(this->M()->proposedCut().begin(), this->M()->proposedCut().end(),
        [&](const std::array<double, 3>& q) { return q == p; }));
    }
  }
  Screenshot(this->Window.get(), "12-scissors-proposed");
  QTest::mouseClick(this->Panel->acceptCutButton(), Qt::LeftButton);
  ASSERT_EQ(this->C()->partCount(), 2u) << this->C()->lastError().toStdString();
  EXPECT_EQ(LeafCount(this->Window->partTree()), 2);
  EXPECT_EQ(this->C()->partName(0), "spheres.1");
  EXPECT_EQ(this->C()->partName(1), "spheres.2");
  EXPECT_EQ(cw::GetPartMesh(this->C()->sourceModel(), 0)->GetNumberOfPolys() +
      cw::GetPartMesh(this->C()->sourceModel(), 1)->GetNumberOfPolys(),
    mesh->GetNumberOfPolys());
  EXPECT_FALSE(this->M()->hasProposedCut());
  EXPECT_TRUE(this->M()->hasClipboard()); // a cut piece is ready to paste
  Screenshot(this->Window.get(), "13-scissors-split");
  this->Undo();
  EXPECT_EQ(this->C()->partCount(), 1u);
  EXPECT_EQ(LeafCount(this->Window->partTree()), 1);
  EXPECT_EQ(this->C()->partName(0), "spheres");
}

// Issue 9 item 6: a small database built here with the library; a text query shows the
// expected model's thumbnail first; double-clicking it opens it; a part-in-whole search from a
// part of the open model ranks the model itself first.
TEST_F(Modeling, SearchPanelTextQueryShowsThumbnailsAndOpensAResult)
{
  const std::filesystem::path root = this->Tmp.Path / "models";
  std::filesystem::create_directories(root);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkCubeSource> cube;
  cube->SetXLength(2);
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(24);
  WriteParts((root / "RoundBall.glb").string(), { { "ball", Triangles(sphere) } });
  WriteParts((root / "WoodenCrate.glb").string(), { { "crate", Triangles(cube) } });
  WriteParts((root / "PartyHat.glb").string(), { { "hat", Triangles(cone) } });
  WriteParts((root / "DeskLamp.glb").string(),
    { { "shade", Triangles(cone) }, { "stem", OpenTube(0.1, 2.0) } });
  cw::ShapeIndexOptions o;
  o.Root = root.string();
  o.Database = (this->Tmp.Path / "db").string();
  o.Dimensions = 3;
  o.Thumbnail = [](vtkPartitionedDataSetCollection* model, const std::string& path)
  {
    cw::RenderOptions r;
    r.Width = 160;
    r.Height = 120;
    cw::WritePng(cw::RenderModel(model, r), path);
  };
  const cw::ShapeIndexReport report = cw::BuildShapeIndex(o);
  ASSERT_EQ(report.Computed, 4u);
  ASSERT_EQ(report.ThumbnailFailures, 0u);

  ASSERT_TRUE(this->M()->openDatabase(QString::fromStdString(o.Database)));
  QTest::keyClicks(this->Panel->searchEdit(), "lamp");
  QTest::mouseClick(this->Button("searchButton"), Qt::LeftButton);
  QListWidget* grid = this->Panel->resultGrid();
  ASSERT_GE(grid->count(), 1);
  EXPECT_EQ(grid->item(0)->text(), "DeskLamp");
  EXPECT_FALSE(grid->item(0)->icon().isNull());
  EXPECT_EQ(grid->item(0)->icon().pixmap(120, 90).width(), 120);
  Screenshot(this->Window.get(), "14-search-lamp");

  const QPoint at = grid->visualItemRect(grid->item(0)).center();
  QTest::mouseClick(grid->viewport(), Qt::LeftButton, Qt::NoModifier, at);
  QTest::mouseDClick(grid->viewport(), Qt::LeftButton, Qt::NoModifier, at);
  ASSERT_TRUE(this->C()->hasModel());
  EXPECT_EQ(QFileInfo(this->C()->modelPath()).fileName(), "DeskLamp.glb");
  EXPECT_EQ(LeafCount(this->Window->partTree()), 2);

  // Part-in-whole: the lamp's shade, weighted; the lamp itself is at distance 0, first.
  this->Select(0);
  QTest::mouseClick(this->Button("similarParts"), Qt::LeftButton);
  ASSERT_GE(grid->count(), 1);
  Step("part_in_whole_search", this->M()->lastSeconds());
  EXPECT_EQ(grid->item(0)->text(), "DeskLamp");
  EXPECT_NEAR(this->M()->results()[0].Distance, 0.0, 1e-6);
  // Copy a part of a result and paste it into the open model.
  grid->setCurrentRow(grid->count() - 1);
  QComboBox* parts = this->Window->findChild<QComboBox*>("resultParts");
  ASSERT_GE(parts->count(), 1);
  QTest::mouseClick(this->Button("copyResultPart"), Qt::LeftButton);
  ASSERT_TRUE(this->M()->hasClipboard());
  QTest::mouseClick(this->Button("pastePart"), Qt::LeftButton);
  EXPECT_EQ(this->C()->partCount(), 3u);
  EXPECT_EQ(this->C()->partName(2), parts->currentText());
}

// Align's Cancel (issue 7): the worker is held at the aligner's first cancellation poll until the
// Cancel button is clicked; it stops there, the buttons come back, the part's points are
// byte-identical, nothing was committed, and no result arrives after the worker is gone.
TEST_F(Modeling, AlignCancelLeavesThePartAndAppliesNoLateResult)
{
  vtkNew<vtkTransform> turned;
  turned->Translate(2, 0.5, -1);
  turned->RotateWXYZ(35, 0.2, 1, 0.4);
  const std::string file = this->Tmp.File("two.glb");
  WriteParts(file, { { "body", OpenTube(0.5, 2.0) }, { "leg", OpenTube(0.3, 1.5, turned) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  vtkPartitionedDataSetCollection* before = this->C()->sourceModel();
  vtkPolyData* leg = cw::GetPartMesh(before, 1);
  vtkDataArray* pts = leg->GetPoints()->GetData();
  const std::string bytes(static_cast<const char*>(pts->GetVoidPointer(0)),
    std::size_t(pts->GetNumberOfValues()) * std::size_t(pts->GetDataTypeSize()));
  const int undoSteps = this->C()->undoStack()->count();

  // The hook runs on the worker at every poll: the first "align" poll waits for the click.
  std::atomic<int> polls{ 0 };
  std::atomic<bool> polledAfterCancel{ false };
  struct Unhook
  {
    ~Unhook() { cw::SetCancelPollHook(nullptr); } // also when an assertion returns early
  } unhook;
  cw::SetCancelPollHook(
    [&](const char* what, const cw::CancelFlag& flag)
    {
      if (std::string(what) != "align")
      {
        return;
      }
      if (polls++ == 0)
      {
        for (int i = 0; i < 3000 && !flag.IsCancelled(); ++i)
        {
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      }
      else
      {
        polledAfterCancel = true; // the aligner went on past a poll that saw the flag
      }
    });
  int cancelled = 0, finished = 0;
  bool finishedOk = true;
  QObject::connect(this->M(), &qCwModelingController::alignmentCancelled, [&]() { ++cancelled; });
  QObject::connect(this->M(), &qCwModelingController::alignmentFinished,
    [&](bool ok)
    {
      ++finished;
      finishedOk = ok;
    });

  this->Select(1);
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(0);
  QPushButton* align = this->Button("alignPart");
  QPushButton* cancel = this->Button("cancelAlign");
  EXPECT_FALSE(cancel->isEnabled());
  QTest::mouseClick(align, Qt::LeftButton);
  ASSERT_TRUE(this->M()->isAligning());
  ASSERT_TRUE(WaitFor([&]() { return polls.load() > 0; }));
  EXPECT_FALSE(align->isEnabled());
  EXPECT_TRUE(cancel->isEnabled());
  for (QWidget* w = this->Panel; w; w = w->parentWidget())
  {
    if (auto* dock = qobject_cast<QDockWidget*>(w))
    {
      dock->raise(); // the Modeling tab in front for the pictures
    }
  }
  this->C()->moveCamera(cw::DefaultCamera(this->C()->sourceModel()));
  Screenshot(this->Window.get(), "12-modeling-aligning-cancel");
  // The alignment is the task the window's progress display shows; its Cancel (the status
  // bar's button, the same as the panel's Cancel align) stops it.
  qCwStudioProgress* progress = this->Window->progress();
  EXPECT_EQ(progress->title(), "Align leg");
  ASSERT_TRUE(this->Window->cancelButton()->isVisible());
  QTest::mouseClick(this->Window->cancelButton(), Qt::LeftButton);
  EXPECT_FALSE(cancel->isEnabled());
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  // The worker is joined; give any queued call time to arrive.
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < 300)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  cw::SetCancelPollHook(nullptr);
  EXPECT_FALSE(polledAfterCancel.load());
  EXPECT_EQ(cancelled, 1);
  EXPECT_EQ(finished, 1);
  EXPECT_FALSE(finishedOk);
  EXPECT_TRUE(align->isEnabled());
  EXPECT_FALSE(cancel->isEnabled());
  EXPECT_EQ(this->C()->undoStack()->count(), undoSteps);
  EXPECT_EQ(this->C()->sourceModel(), before);
  vtkPolyData* now = cw::GetPartMesh(this->C()->sourceModel(), 1);
  vtkDataArray* nowPts = now->GetPoints()->GetData();
  ASSERT_EQ(nowPts->GetNumberOfValues(), pts->GetNumberOfValues());
  EXPECT_EQ(std::string(static_cast<const char*>(nowPts->GetVoidPointer(0)), bytes.size()), bytes);
  Screenshot(this->Window.get(), "13-modeling-align-cancelled");

  EXPECT_EQ(progress->runningCount(), 0);
  EXPECT_FALSE(this->Window->cancelButton()->isVisible());

  // Aligning again afterwards runs to the end and is applied (the flag is per alignment); the
  // aligner's stages reach the progress display with rising fractions.
  std::vector<std::pair<double, QString>> seen;
  QObject::connect(progress, &qCwStudioProgress::changed,
    [&]()
    {
      if (progress->title() == "Align leg")
      {
        seen.emplace_back(progress->fraction(), progress->step());
      }
    });
  QTest::mouseClick(align, Qt::LeftButton);
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  EXPECT_TRUE(finishedOk);
  EXPECT_EQ(this->C()->undoStack()->count(), undoSteps + 1);
  QStringList steps;
  for (size_t i = 0; i < seen.size(); ++i)
  {
    if (i > 0 && seen[i - 1].first >= 0)
    {
      EXPECT_GE(seen[i].first, seen[i - 1].first) << i;
    }
    if (!seen[i].second.isEmpty() && !steps.contains(seen[i].second))
    {
      steps << seen[i].second;
    }
  }
  EXPECT_GE(steps.size(), 3) << steps.join(", ").toStdString();
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(),
    [](const std::pair<double, QString>& s) { return s.first > 0 && s.first < 1; }));
  EXPECT_EQ(progress->runningCount(), 0);
}

// Issue 23 item 4, Fig. 2 (b): two parts selected (the first in the Parts tree, the second by
// a Ctrl-click in the view) and a part-in-whole query over both (weight 10, section 7.2): the
// model holding both boxes comes first, ahead of one that shares box A and the unselected cone
// exactly but has a ball of box B's area in its place. That one wins when the cone is selected
// instead, and for the whole model unweighted: the selection decides the order. The face
// brush paints the faces under a stroke, only visible ones of the part under it.
TEST_F(Modeling, PartInWholeQueryFromTwoSelectedPartsFindsTheModelWithBoth)
{
  const std::filesystem::path root = this->Tmp.Path / "models";
  std::filesystem::create_directories(root);
  const std::array<double, 3> aAt{ { -2, 0, 0 } }, aSize{ { 1.6, 0.5, 0.5 } };
  const std::array<double, 3> bAt{ { 0, 0, 0 } }, bSize{ { 0.6, 1.6, 0.6 } };
  vtkNew<vtkConeSource> cone;
  cone->SetResolution(24);
  cone->SetHeight(1.2);
  cone->SetRadius(0.5);
  cone->SetCenter(2, 0, 0);
  cone->SetDirection(0, 1, 0);
  vtkNew<vtkSphereSource> ball;
  ball->SetThetaResolution(24);
  ball->SetPhiResolution(16);
  ball->SetRadius(0.55);
  ball->SetCenter(2, 0, 0);
  vtkNew<vtkCylinderSource> rod;
  rod->SetResolution(24);
  rod->SetRadius(0.3);
  rod->SetHeight(1.6);
  WriteParts((root / "BenchWithBall.glb").string(),
    { { "a", Box(aAt, aSize) }, { "b", Box(bAt, bSize) }, { "ball", Triangles(ball) } });
  vtkNew<vtkSphereSource> round; // in place of box B, its area and centre
  round->SetThetaResolution(24);
  round->SetPhiResolution(16);
  round->SetRadius(0.6);
  WriteParts((root / "BarRoundCone.glb").string(),
    { { "a", Box(aAt, aSize) }, { "round", Triangles(round) }, { "cone", Triangles(cone) } });
  WriteParts((root / "Ball.glb").string(), { { "ball", Triangles(ball) } });
  WriteParts((root / "Cone.glb").string(), { { "cone", Triangles(cone) } });
  vtkNew<vtkTransform> up;
  up->Translate(0, 1.5, 0);
  WriteParts(
    (root / "Tower.glb").string(), { { "b", Box(bAt, bSize) }, { "rod", Triangles(rod, up) } });
  cw::ShapeIndexOptions o;
  o.Root = root.string();
  o.Database = (this->Tmp.Path / "db").string();
  o.Dimensions = 3;
  ASSERT_EQ(cw::BuildShapeIndex(o).Computed, 5u);
  ASSERT_TRUE(this->M()->openDatabase(QString::fromStdString(o.Database)));

  // The query: box A, box B and a cone (not in the database as such).
  const std::string query = this->Tmp.File("query.glb");
  WriteParts(query,
    { { "boxA", Box(aAt, aSize) }, { "boxB", Box(bAt, bSize) }, { "cone", Triangles(cone) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(query)));
  cw::CameraParameters cam;
  cam.Position = { { 0, 0, 25 } }; // the whole model in the narrow view
  this->C()->moveCamera(cam);
  QCoreApplication::processEvents();
  this->Select(0);
  // Ctrl-click on box B in the view adds it to the selection.
  QTest::mouseClick(this->Window->view(), Qt::LeftButton, Qt::ControlModifier,
    this->ToWidget(Eigen::Vector3d(0, 0.4, 0.3)));
  ASSERT_EQ(this->Panel->selectedParts(), (std::vector<unsigned int>{ 0, 1 }));
  QTest::mouseClick(this->Button("similarParts"), Qt::LeftButton);
  QListWidget* grid = this->Panel->resultGrid();
  ASSERT_GE(grid->count(), 2) << this->C()->lastError().toStdString();
  Step("part_in_whole_two_parts", this->M()->lastSeconds());
  auto rank = [grid](const char* name)
  {
    for (int i = 0; i < grid->count(); ++i)
    {
      if (grid->item(i)->text() == name)
      {
        return i;
      }
    }
    return 1000;
  };
  EXPECT_EQ(grid->item(0)->text(), "BenchWithBall");
  std::cout << "two boxes selected:";
  for (std::size_t r = 0; r < this->M()->results().size(); ++r)
  {
    std::cout << " " << grid->item(int(r))->text().toStdString() << " "
              << this->M()->results()[r].Distance;
  }
  std::cout << "\n";
  Screenshot(this->Window.get(), "16-part-in-whole-two-parts");

  // The cone alone selected (a plain click clears the selection): the model with that cone
  // wins over the one with the two boxes.
  this->Select(0);
  QTest::mouseClick(this->Window->view(), Qt::LeftButton, Qt::NoModifier,
    this->ToWidget(Eigen::Vector3d(2, -0.2, 0.3)));
  ASSERT_EQ(this->Panel->selectedParts(), (std::vector<unsigned int>{ 2 }));
  QTest::mouseClick(this->Button("similarParts"), Qt::LeftButton);
  EXPECT_LT(rank("BarRoundCone"), rank("BenchWithBall"));
  // And so does the whole model unweighted: the two boxes' weight put BenchWithBall first.
  ASSERT_TRUE(this->M()->searchSimilarToSelection({ 0, 1 }, 1.0));
  EXPECT_LT(rank("BarRoundCone"), rank("BenchWithBall"));

  // Face brush: a stroke across the front of box B paints only B's faces that face the eye.
  QTest::mouseClick(this->Panel->faceBrushButton(), Qt::LeftButton);
  ASSERT_TRUE(this->Panel->faceBrushButton()->isChecked());
  this->Panel->brushRadius()->setValue(6);
  std::vector<QPoint> stroke;
  for (int i = 0; i <= 10; ++i)
  {
    stroke.push_back(this->ToWidget(Eigen::Vector3d(0, -0.5 + 0.1 * i, 0.3)));
  }
  this->Stroke(stroke);
  ASSERT_GT(this->M()->selectedFaceCount(), 0u) << this->C()->lastError().toStdString();
  for (unsigned int other : { 0u, 2u })
  {
    const std::vector<std::uint8_t> flags = this->M()->selectedFaces(other);
    EXPECT_EQ(std::count(flags.begin(), flags.end(), 1), 0) << "part " << other;
  }
  {
    vtkPolyData* b = cw::GetPartMesh(this->C()->sourceModel(), 1);
    const std::vector<std::uint8_t> flags = this->M()->selectedFaces(1);
    ASSERT_EQ(flags.size(), std::size_t(b->GetNumberOfPolys()));
    for (vtkIdType t = 0; t < b->GetNumberOfPolys(); ++t)
    {
      if (flags[std::size_t(t)])
      {
        vtkNew<vtkIdList> ids;
        b->GetCellPoints(t, ids);
        double p[3][3];
        for (int k = 0; k < 3; ++k)
        {
          b->GetPoint(ids->GetId(k), p[k]);
        }
        EXPECT_NEAR(p[0][2], 0.3, 1e-6); // the front face, z = 0.3
        EXPECT_NEAR(p[1][2], 0.3, 1e-6);
        EXPECT_NEAR(p[2][2], 0.3, 1e-6);
      }
    }
  }
  Screenshot(this->Window.get(), "17-face-brush");
  // Shift-paint clears them again.
  this->Stroke(stroke, Qt::ShiftModifier);
  EXPECT_EQ(this->M()->selectedFaceCount(), 0u);
}

// Issue 23 item 4, section 6.2: a narrow leg joined to a wide body with blending. Join with
// previews (the model is unchanged; Cancel leaves it so), Accept commits the previewed surface.
// The result is watertight (every edge in two triangles, once each way) and its seam smooth:
// across the band y in [0.3, 2.0] (the fillet, the blended rings either side and two rings
// beyond) the largest dihedral angle is below 15 degrees: the tubes' own facets bend
// 360 / 32 = 11.25 degrees around, so the bound leaves under 4 degrees of bend to the seam,
// against more than 30 unblended (the fillet's cone meets the tubes at atan(0.2 / 0.3) =
// 33.7 degrees). Undo returns the two parts exactly.
TEST_F(Modeling, JoinWithBlendingPreviewsThenGivesAWatertightSmoothSeam)
{
  const std::string file = this->Tmp.File("body-leg.glb");
  WriteParts(file,
    { { "body", RingTube(0.5, -1.0, 1.0, 20, 32, true, false) },
      { "leg", RingTube(0.3, 1.3, 2.5, 12, 32, false, true) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  const ModelSnapshot before = Snap(this->C()->sourceModel());
  vtkPartitionedDataSetCollection* model = this->C()->sourceModel();
  const int steps = this->C()->undoStack()->count();
  this->Select(0);
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);

  // Unblended preview: a crease where the fillet meets the tubes.
  this->Window->findChild<QDoubleSpinBox*>("blendDistance")->setValue(0.0);
  QTest::mouseClick(this->Button("joinParts"), Qt::LeftButton);
  ASSERT_TRUE(this->M()->hasJoinPreview()) << this->C()->lastError().toStdString();
  EXPECT_EQ(this->C()->sourceModel(), model);
  EXPECT_EQ(this->C()->undoStack()->count(), steps);
  EXPECT_TRUE(this->Button("acceptJoin")->isEnabled());
  const double sharp = MaxDihedral(this->M()->joinPreview(), 0.3, 2.0);
  EXPECT_GT(sharp, 30.0);
  QTest::mouseClick(this->Button("cancelJoin"), Qt::LeftButton);
  EXPECT_FALSE(this->M()->hasJoinPreview());
  EXPECT_FALSE(this->Button("acceptJoin")->isEnabled());
  EXPECT_EQ(this->C()->sourceModel(), model);
  EXPECT_EQ(Snap(this->C()->sourceModel()), before);

  // Blended over 0.5 (five rings of the body, five of the leg), weight 0.5, 10 steps.
  this->Window->findChild<QDoubleSpinBox*>("blendDistance")->setValue(0.5);
  this->Window->findChild<QDoubleSpinBox*>("blendWeight")->setValue(0.5);
  this->Window->findChild<QSpinBox*>("blendIterations")->setValue(10);
  QTest::mouseClick(this->Button("joinParts"), Qt::LeftButton);
  ASSERT_TRUE(this->M()->hasJoinPreview()) << this->C()->lastError().toStdString();
  EXPECT_GT(this->M()->joinPreviewResult().SmoothedVertices, 0);
  vtkSmartPointer<vtkPolyData> preview = this->M()->joinPreview();
  this->C()->moveCamera(cw::DefaultCamera(this->C()->sourceModel()));
  Screenshot(this->Window.get(), "18-join-preview");
  QTest::mouseClick(this->Button("acceptJoin"), Qt::LeftButton);
  ASSERT_EQ(this->C()->partCount(), 1u) << this->C()->lastError().toStdString();
  EXPECT_FALSE(this->M()->hasJoinPreview());
  EXPECT_EQ(this->C()->undoStack()->count(), steps + 1);
  vtkPolyData* joined = cw::GetPartMesh(this->C()->sourceModel(), 0);
  ASSERT_EQ(joined->GetNumberOfPoints(), preview->GetNumberOfPoints());
  ASSERT_EQ(joined->GetNumberOfPolys(), preview->GetNumberOfPolys());
  for (vtkIdType i = 0; i < joined->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    joined->GetPoint(i, p);
    preview->GetPoint(i, q);
    ASSERT_TRUE(p[0] == q[0] && p[1] == q[1] && p[2] == q[2]) << "point " << i;
  }
  EXPECT_EQ(WatertightProblem(joined), "");
  const double smooth = MaxDihedral(joined, 0.3, 2.0);
  std::cout << "seam max dihedral: unblended " << sharp << " deg, blended " << smooth << " deg\n";
  ::testing::Test::RecordProperty("seam_dihedral_unblended", std::to_string(sharp));
  ::testing::Test::RecordProperty("seam_dihedral_blended", std::to_string(smooth));
  EXPECT_LT(smooth, 15.0);
  this->C()->moveCamera(cw::DefaultCamera(this->C()->sourceModel()));
  Screenshot(this->Window.get(), "19-join-blended");

  this->Undo();
  EXPECT_EQ(Snap(this->C()->sourceModel()), before);
}

// Issue 23 item 4: a part with two open loops (a tube open at both ends) joins along the loop
// the user clicks (Choose loops), not the closest one.
TEST_F(Modeling, JoinAlongTheLoopChosenByClick)
{
  const std::string file = this->Tmp.File("pipe-cap.glb");
  WriteParts(file,
    { { "pipe", RingTube(0.5, -1.0, 1.0, 10, 24, false, false) },
      { "cap", RingTube(0.5, 1.2, 1.8, 3, 24, false, true) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  cw::CameraParameters cam;
  cam.Position = { { 0, 0.4, 7 } };
  cam.FocalPoint = { { 0, 0.4, 0 } };
  this->C()->moveCamera(cam);
  QCoreApplication::processEvents();
  this->Select(0);
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);
  ASSERT_EQ(this->M()->boundaryLoops(0).size(), 2u);
  int bottom = -1;
  for (std::size_t l = 0; l < 2; ++l)
  {
    if (this->M()->boundaryLoops(0)[l][0][1] < 0)
    {
      bottom = int(l);
    }
  }
  ASSERT_GE(bottom, 0);
  QTest::mouseClick(this->Panel->pickLoopsButton(), Qt::LeftButton);
  // A click a few pixels off the front of the bottom rim.
  QTest::mouseClick(this->Window->view(), Qt::LeftButton, Qt::NoModifier,
    this->ToWidget(Eigen::Vector3d(0.1, -1.0, 0.5)) + QPoint(0, 3));
  EXPECT_EQ(this->Panel->chosenLoopA(), bottom);
  EXPECT_EQ(this->Panel->chosenLoopB(), -1);
  Screenshot(this->Window.get(), "20-join-loop-chosen");
  QTest::mouseClick(this->Button("joinParts"), Qt::LeftButton);
  ASSERT_TRUE(this->M()->hasJoinPreview()) << this->C()->lastError().toStdString();
  // The fillet's vertices from the pipe lie on its bottom rim.
  const cw::JoinResult& r = this->M()->joinPreviewResult();
  int fromPipe = 0;
  for (std::size_t t = 0; t < r.Mesh.Triangles.size(); ++t)
  {
    if (r.Origin[t] != 2)
    {
      continue;
    }
    for (int v : r.Mesh.Triangles[t])
    {
      if (r.Mesh.Points[std::size_t(v)][1] < 1.1)
      {
        EXPECT_NEAR(r.Mesh.Points[std::size_t(v)][1], -1.0, 1e-9);
        ++fromPipe;
      }
    }
  }
  EXPECT_GT(fromPipe, 0);
  QTest::mouseClick(this->Button("cancelJoin"), Qt::LeftButton);
  // Without a chosen loop the closest pair is joined: the top rim.
  QTest::mouseClick(this->Panel->pickLoopsButton(), Qt::LeftButton);
  this->Select(1);
  this->Select(0); // another part selected and back: the choice is kept for the same pair
  EXPECT_EQ(this->Panel->joinParameters().LoopA, bottom);
}

// Issue 23 item 4: every modeling step is one undo step, and undoing it returns the model
// before it (same parts, points and triangles); redo goes forward again. The mirror toggle and
// the scissors' weights reach the controller; a laser stroke cuts a tube in two.
TEST_F(Modeling, EveryModelingStepUndoesToThePreviousModel)
{
  const std::string file = this->Tmp.File("steps.glb");
  WriteParts(file,
    { { "body", RingTube(0.5, -1.0, 1.0, 20, 24, true, false) },
      { "leg", RingTube(0.3, 1.3, 2.3, 10, 24, false, true, 0.1) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  cw::CameraParameters cam;
  cam.Position = { { 0, 0.5, 8 } };
  cam.FocalPoint = { { 0, 0.5, 0 } };
  this->C()->moveCamera(cam);
  QCoreApplication::processEvents();

  auto step = [this](const char* name, const std::function<bool()>& run)
  {
    SCOPED_TRACE(name);
    const ModelSnapshot before = Snap(this->C()->sourceModel());
    const int steps = this->C()->undoStack()->count();
    ASSERT_TRUE(run()) << this->C()->lastError().toStdString();
    const ModelSnapshot after = Snap(this->C()->sourceModel());
    ASSERT_FALSE(after == before);
    EXPECT_EQ(this->C()->undoStack()->count(), steps + 1);
    this->Undo();
    EXPECT_EQ(Snap(this->C()->sourceModel()), before);
    this->Redo();
    EXPECT_EQ(Snap(this->C()->sourceModel()), after);
  };

  // Mirror off: the alignment of a copy then is a rotation.
  QCheckBox* mirror = this->Panel->mirrorBox();
  ASSERT_TRUE(mirror->isChecked());
  mirror->click();
  EXPECT_FALSE(this->M()->allowMirror());
  // Scissors weights from the panel.
  this->Window->findChild<QDoubleSpinBox*>("scissorAlpha")->setValue(2.0);
  this->Window->findChild<QDoubleSpinBox*>("scissorDelta")->setValue(0.5);
  EXPECT_EQ(this->M()->scissorParameters().Alpha, 2.0);
  EXPECT_EQ(this->M()->scissorParameters().Delta, 0.5);

  step("copy and paste",
    [this]()
    {
      this->Select(1);
      QTest::mouseClick(this->Button("copyPart"), Qt::LeftButton);
      QTest::mouseClick(this->Button("pastePart"), Qt::LeftButton);
      return this->C()->partCount() == 3;
    });
  step("transform",
    [this]()
    {
      std::array<double, 16> m{ { 0, -1, 0, 3, 1, 0, 0, 0, 0, 0, 1, 0.5, 0, 0, 0, 1 } };
      return this->M()->transformPart(2, m);
    });
  step("insert box",
    [this]() {
      return this->M()->insertBox({ { 3, 3, 0 } }, { { 1, 1, 1 } }) == 3;
    });
  step("align",
    [this]()
    {
      this->Select(2);
      this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);
      QTest::mouseClick(this->Button("alignPart"), Qt::LeftButton);
      return WaitFor([this]() { return !this->M()->isAligning(); }) &&
        !this->M()->lastAlignment().Mirror;
    });
  step("remove", [this]() { return this->M()->removePart(3); });
  step("remove the pasted leg", [this]() { return this->M()->removePart(2); });
  ASSERT_EQ(this->C()->partCount(), 2u);
  step("join with blending",
    [this]()
    {
      this->Select(0);
      this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);
      this->Window->findChild<QDoubleSpinBox*>("blendDistance")->setValue(0.3);
      QTest::mouseClick(this->Button("joinParts"), Qt::LeftButton);
      QTest::mouseClick(this->Button("acceptJoin"), Qt::LeftButton);
      return this->C()->partCount() == 1;
    });
  QString error;
  QObject::connect(this->M(), &qCwModelingController::errorOccurred,
    [&](const QString&, const QString& m) { error = m; });
  step("laser cut",
    [this, &error]()
    {
      this->Select(0);
      // The eye at the stroke's height: the front and the back of the tube project to the
      // same rows, so the laser cuts both between the same rings.
      cw::CameraParameters level;
      level.Position = { { 0, -0.05, 8 } };
      level.FocalPoint = { { 0, -0.05, 0 } };
      this->C()->moveCamera(level);
      QCoreApplication::processEvents();
      this->Panel->laserBox()->setChecked(true);
      QTest::mouseClick(this->Panel->scissorsButton(), Qt::LeftButton);
      std::vector<QPoint> stroke;
      for (int i = 0; i <= 20; ++i)
      {
        stroke.push_back(this->ToWidget(Eigen::Vector3d(-0.9 + 0.09 * i, -0.05, 0.5)));
      }
      this->Stroke(stroke);
      if (!this->M()->hasProposedCut() || this->M()->proposedLaser().empty())
      {
        ADD_FAILURE() << "no laser cut: " << error.toStdString();
        return false;
      }
      Screenshot(this->Window.get(), "21-laser-proposed");
      QTest::mouseClick(this->Panel->acceptCutButton(), Qt::LeftButton);
      QTest::mouseClick(this->Panel->scissorsButton(), Qt::LeftButton);
      EXPECT_EQ(this->C()->partCount(), 2u) << error.toStdString();
      return this->C()->partCount() == 2;
    });
}

// Issue 23, "next alignment": a slab with a cube on one corner aligned into a box of twice its
// size. The box's symmetries give several equally good placements (the cube in different
// corners); Next moves the part to each in turn, wrapping round, every move undoable; after an
// undo the old alternatives no longer apply and Next is off.
TEST_F(Modeling, NextAlignmentStepsThroughTheDistinctPlacementsInABox)
{
  vtkNew<vtkAppendPolyData> piece;
  piece->AddInputData(Box({ { 0, 0, 0 } }, { { 3, 2, 1 } }));
  piece->AddInputData(Box({ { 1.2, 0.7, 0.7 } }, { { 0.6, 0.6, 0.6 } }));
  piece->Update();
  auto part = vtkSmartPointer<vtkPolyData>::New();
  part->DeepCopy(piece->GetOutput());
  const std::string file = this->Tmp.File("slab-and-box.glb");
  WriteParts(file, { { "slab", part }, { "box", Box({ { 10, 0, 0 } }, { { 6, 4, 2 } }) } });
  ASSERT_TRUE(this->Window->openFile(QString::fromStdString(file)));
  QPushButton* next = this->Button("nextAlignment");
  EXPECT_FALSE(next->isEnabled()); // nothing aligned yet
  this->Window->findChild<QComboBox*>("otherPart")->setCurrentIndex(1);
  this->Select(0);
  QTest::mouseClick(this->Button("alignPart"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  EXPECT_TRUE(next->isEnabled());
  auto points = [this]()
  {
    vtkPolyData* m = cw::GetPartMesh(this->C()->sourceModel(), 0);
    std::vector<Eigen::Vector3d> p(size_t(m->GetNumberOfPoints()));
    for (vtkIdType i = 0; i < m->GetNumberOfPoints(); ++i)
    {
      m->GetPoint(i, p[size_t(i)].data());
    }
    return p;
  };
  auto rms = [](const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b)
  {
    double s = 0.0;
    for (size_t i = 0; i < a.size(); ++i)
    {
      s += (a[i] - b[i]).squaredNorm();
    }
    return std::sqrt(s / double(a.size()));
  };
  // In the box: centred on it, its long sides along the box's (axis-aligned, about twice the size).
  auto inTheBox = [this]()
  {
    vtkPolyData* m = cw::GetPartMesh(this->C()->sourceModel(), 0);
    double b[6];
    m->GetBounds(b);
    std::array<double, 3> e = { { b[1] - b[0], b[3] - b[2], b[5] - b[4] } };
    const Eigen::Vector3d centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
    EXPECT_LT((centre - Eigen::Vector3d(10, 0, 0)).norm(), 0.6);
    EXPECT_NEAR(e[0], 6.0, 0.6);
    EXPECT_NEAR(e[1], 4.0, 0.6);
    EXPECT_NEAR(e[2], 2.0 + 0.4, 0.6); // the cube stands 0.2 x 2 above the slab
  };
  inTheBox();
  const auto first = points();
  const ModelSnapshot aligned = Snap(this->C()->sourceModel());

  QTest::mouseClick(next, Qt::LeftButton); // computes the alternatives on the worker
  ASSERT_TRUE(WaitFor([this]() { return !this->M()->isAligning(); }));
  const int n = this->M()->alternativeCount();
  ASSERT_GE(n, 3) << "a box has several distinct placements of an asymmetric part";
  inTheBox();
  std::vector<std::vector<Eigen::Vector3d>> seen = { first, points() };
  const double radius = 2.0; // about the placed part's RMS radius
  EXPECT_GT(rms(seen[0], seen[1]), 0.25 * radius) << "a different placement";
  const ModelSnapshot second = Snap(this->C()->sourceModel());

  for (int k = 2; k < n; ++k) // the others, each a new placement
  {
    QTest::mouseClick(next, Qt::LeftButton);
    ASSERT_FALSE(this->M()->isAligning()); // computed once
    inTheBox();
    seen.push_back(points());
    for (size_t j = 0; j + 1 < seen.size(); ++j)
    {
      EXPECT_GT(rms(seen.back(), seen[j]), 0.25 * radius) << k << " vs " << j;
    }
  }
  QTest::mouseClick(next, Qt::LeftButton); // round to the first again
  EXPECT_LT(rms(points(), first), 0.1 * radius);

  // Each move is an edit: undo back to the second placement's model, then to the first.
  for (int k = 2; k <= n; ++k)
  {
    this->Undo();
  }
  EXPECT_TRUE(Snap(this->C()->sourceModel()) == second);
  EXPECT_FALSE(next->isEnabled()); // the model is no longer the one the alternatives were for
  this->Undo();
  EXPECT_TRUE(Snap(this->C()->sourceModel()) == aligned);
  EXPECT_FALSE(this->M()->startNextAlignment()); // refused, with the reason
}

CW_GUI_TEST_MAIN("test_modeling", "ModelingGuiTest", "gui")
