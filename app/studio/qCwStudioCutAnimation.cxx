#include "qCwStudioCutAnimation.h"

#include "qCwStudioController.h"
#include "qCwStudioCutEditor.h"

#include <QEasingCurve>
#include <QVariantAnimation>

#include <utility>
#include <vector>

qCwStudioCutAnimation::qCwStudioCutAnimation(
  qCwStudioController* controller, qCwStudioCutEditor* editor, QObject* parent)
  : QObject(parent)
  , Controller(controller)
  , Editor(editor)
{
}

void qCwStudioCutAnimation::start(const std::map<unsigned int, cw::PartCut>& from,
  const std::map<unsigned int, cw::PartCut>& to, int ms, std::function<void()> done)
{
  this->stop();
  this->From = from;
  this->To = to;
  this->Done = std::move(done);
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
  if (auto preview = this->Editor->previewModel(cuts, false))
  {
    this->Controller->showPreview(preview);
  }
}
