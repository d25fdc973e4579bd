#include "qCwStudioCutAnimation.h"

#include "qCwStudioController.h"
#include "qCwStudioCutEditor.h"

#include <QEasingCurve>
#include <QVariantAnimation>

#include <vtkCamera.h>
#include <vtkCameraInterpolator.h>
#include <vtkNew.h>

#include <Eigen/Geometry>

#include <cmath>
#include <utility>
#include <vector>

namespace
{
Eigen::Vector3d V(const std::array<double, 3>& a)
{
  return Eigen::Vector3d(a[0], a[1], a[2]);
}

std::array<double, 3> A(const Eigen::Vector3d& v)
{
  return { { v[0], v[1], v[2] } };
}

/// The camera path from a to b (keys at 0, 1 and, for a wide swing, 0.5). Null when a is b.
vtkSmartPointer<vtkCameraInterpolator> MakeCameraPath(
  const cw::CameraParameters& a, const cw::CameraParameters& b)
{
  if (a.Position == b.Position && a.FocalPoint == b.FocalPoint && a.ViewUp == b.ViewUp &&
    a.ViewAngle == b.ViewAngle)
  {
    return nullptr;
  }
  auto path = vtkSmartPointer<vtkCameraInterpolator>::New();
  auto add = [&path](double t, const cw::CameraParameters& c)
  {
    vtkNew<vtkCamera> camera;
    camera->SetPosition(c.Position.data());
    camera->SetFocalPoint(c.FocalPoint.data());
    camera->SetViewUp(c.ViewUp.data());
    camera->SetViewAngle(c.ViewAngle);
    path->AddCamera(t, camera);
  };
  add(0.0, a);
  path->SetInterpolationTypeToLinear();
  const Eigen::Vector3d da = V(a.Position) - V(a.FocalPoint), db = V(b.Position) - V(b.FocalPoint);
  if (da.norm() > 0 && db.norm() > 0 &&
    da.normalized().dot(db.normalized()) < std::cos(30.0 * M_PI / 180.0))
  {
    // Half the rotation taking one viewing direction to the other (about the first view's up
    // when they are opposite: the camera goes round, not over the top), the distance and the
    // focal point halfway.
    Eigen::Quaterniond half;
    if (da.normalized().dot(db.normalized()) < -0.999)
    {
      Eigen::Vector3d up = V(a.ViewUp) - V(a.ViewUp).dot(da.normalized()) * da.normalized();
      up = up.norm() > 1e-9 ? up.normalized() : da.unitOrthogonal();
      half = Eigen::AngleAxisd(M_PI / 2, up);
    }
    else
    {
      half = Eigen::Quaterniond::Identity().slerp(0.5, Eigen::Quaterniond::FromTwoVectors(da, db));
    }
    cw::CameraParameters mid;
    const Eigen::Vector3d focal = 0.5 * (V(a.FocalPoint) + V(b.FocalPoint));
    mid.FocalPoint = A(focal);
    mid.Position = A(focal + (half * da.normalized()) * 0.5 * (da.norm() + db.norm()));
    mid.ViewUp = A(half * V(a.ViewUp));
    mid.ViewAngle = 0.5 * (a.ViewAngle + b.ViewAngle);
    add(0.5, mid);
    path->SetInterpolationTypeToSpline();
  }
  add(1.0, b);
  return path;
}
} // namespace

qCwStudioCutAnimation::qCwStudioCutAnimation(
  qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , Editor(editor)
{
}

void qCwStudioCutAnimation::start(const std::map<unsigned int, cw::PartCut>& from,
  const std::map<unsigned int, cw::PartCut>& to, int ms, std::function<void()> done,
  const std::optional<cw::CameraParameters>& camera)
{
  this->stop();
  this->From = from;
  this->To = to;
  this->Done = std::move(done);
  this->CameraTo = camera;
  this->CameraPath = camera ? MakeCameraPath(this->Controller->camera(), *camera) : nullptr;
  this->CameraAtEnd = false;
  if (ms <= 0)
  {
    this->finishNow();
    return;
  }
  if (!this->Animation)
  {
    this->Animation = new QVariantAnimation(this);
    this->Animation->setStartValue(0.0);
    this->Animation->setEndValue(1.0);
    this->Animation->setEasingCurve(QEasingCurve::InOutQuad);
    connect(this->Animation, &QVariantAnimation::valueChanged, this,
      [this](const QVariant& v)
      {
        if (this->Running)
        {
          this->frame(v.toDouble());
        }
      });
    connect(this->Animation, &QVariantAnimation::finished, this,
      [this]()
      {
        if (this->Running)
        {
          this->finishNow();
        }
      });
  }
  this->Animation->setDuration(ms);
  this->Running = true;
  this->Animation->start();
}

void qCwStudioCutAnimation::stop()
{
  if (this->Running && this->Animation)
  {
    this->Animation->stop();
  }
  this->Running = false;
}

void qCwStudioCutAnimation::finishNow()
{
  this->stop();
  std::function<void()> done = std::move(this->Done);
  this->Done = nullptr;
  this->From.clear();
  this->To.clear();
  if (this->CameraPath && this->CameraTo && !this->CameraAtEnd)
  {
    this->Controller->moveCamera(*this->CameraTo); // no animation, or stopped short of the end
  }
  this->CameraPath = nullptr;
  this->CameraTo.reset();
  if (done)
  {
    done();
  }
}

void qCwStudioCutAnimation::frame(double t)
{
  std::vector<std::pair<unsigned int, cw::PartCut>> cuts;
  for (const auto& [i, to] : this->To)
  {
    const auto f = this->From.find(i);
    cuts.emplace_back(
      i, cw::InterpolateCut(f != this->From.end() ? f->second : cw::PartCut(), to, t));
  }
  auto preview = this->Editor->previewModel(cuts, false);
  if (this->CameraPath && this->CameraTo)
  {
    cw::CameraParameters camera = *this->CameraTo; // the last frame: exactly the view
    this->CameraAtEnd = t >= 1.0;
    if (!this->CameraAtEnd)
    {
      vtkNew<vtkCamera> c;
      this->CameraPath->InterpolateCamera(t, c);
      c->GetPosition(camera.Position.data());
      c->GetFocalPoint(camera.FocalPoint.data());
      c->GetViewUp(camera.ViewUp.data());
      camera.ViewAngle = c->GetViewAngle();
    }
    this->Controller->showPreview(preview, camera); // one scene rebuild for both
  }
  else if (preview)
  {
    this->Controller->showPreview(preview);
  }
}
