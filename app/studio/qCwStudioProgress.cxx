#include "qCwStudioProgress.h"

#include <QLabel>
#include <QMainWindow>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>

#include <algorithm>

namespace
{
const int Steps = 1000; // the bar's range when the fraction is known
}

qCwStudioProgress::qCwStudioProgress(QMainWindow* window)
  : QObject(window)
  , Window(window)
{
  this->Label = new QLabel(window);
  this->Label->setObjectName("taskProgressText");
  this->Label->hide();
  this->Bar = new QProgressBar(window);
  this->Bar->setObjectName("taskProgress");
  this->Bar->setMaximumWidth(200);
  this->Bar->hide();
  this->Button = new QPushButton(tr("Cancel"), window);
  this->Button->setObjectName("cancelTask");
  this->Button->hide();
  window->statusBar()->addPermanentWidget(this->Label);
  window->statusBar()->addPermanentWidget(this->Bar);
  window->statusBar()->addPermanentWidget(this->Button);
  connect(this->Button, &QPushButton::clicked, this, &qCwStudioProgress::cancelShown);
}

qCwStudioProgress::~qCwStudioProgress()
{
  delete this->Dialog;
}

qCwStudioProgress::Task* qCwStudioProgress::find(int id)
{
  auto it = std::find_if(
    this->Tasks.begin(), this->Tasks.end(), [id](const Task& t) { return t.Id == id; });
  return it == this->Tasks.end() ? nullptr : &*it;
}

const qCwStudioProgress::Task* qCwStudioProgress::shown() const
{
  for (auto it = this->Tasks.rbegin(); it != this->Tasks.rend(); ++it)
  {
    if (it->DelayMs <= 0 || it->Since.elapsed() >= it->DelayMs)
    {
      return &*it;
    }
  }
  return nullptr;
}

int qCwStudioProgress::begin(const QString& title, std::function<void()> cancel, Style style,
  const QString& dialogName, int delayMs)
{
  Task t;
  t.Since.start();
  t.DelayMs = delayMs;
  if (delayMs > 0)
  {
    QTimer::singleShot(delayMs + 1, this, [this]() { this->refresh(); });
  }
  t.Id = this->Next++;
  t.Title = title;
  t.Cancel = std::move(cancel);
  t.Kind = style;
  t.DialogName = dialogName;
  this->Tasks.push_back(std::move(t));
  this->refresh();
  return this->Tasks.back().Id;
}

void qCwStudioProgress::report(int task, double fraction, const QString& step)
{
  Task* t = this->find(task);
  if (!t)
  {
    return;
  }
  t->Fraction = fraction < 0 ? -1.0 : std::min(fraction, 1.0);
  if (!step.isEmpty())
  {
    t->Step = step;
  }
  if (t == this->shown())
  {
    this->refresh();
  }
}

void qCwStudioProgress::end(int task)
{
  auto it = std::find_if(
    this->Tasks.begin(), this->Tasks.end(), [task](const Task& t) { return t.Id == task; });
  if (it == this->Tasks.end())
  {
    return;
  }
  this->Tasks.erase(it);
  this->refresh();
}

bool qCwStudioProgress::isRunning(int task) const
{
  return std::any_of(
    this->Tasks.begin(), this->Tasks.end(), [task](const Task& t) { return t.Id == task; });
}

QProgressDialog* qCwStudioProgress::dialog() const
{
  return this->Dialog;
}

QProgressBar* qCwStudioProgress::dialogBar() const
{
  return this->DialogBar;
}

int qCwStudioProgress::shownTask() const
{
  return this->shown() ? this->shown()->Id : 0;
}

QString qCwStudioProgress::title() const
{
  return this->shown() ? this->shown()->Title : QString();
}

QString qCwStudioProgress::step() const
{
  return this->shown() ? this->shown()->Step : QString();
}

double qCwStudioProgress::fraction() const
{
  return this->shown() ? this->shown()->Fraction : -1.0;
}

void qCwStudioProgress::cancelShown()
{
  if (const Task* t = this->shown())
  {
    this->cancel(t->Id);
  }
}

void qCwStudioProgress::cancel(int task)
{
  Task* t = this->find(task);
  if (!t || !t->Cancel || t->Cancelling)
  {
    return;
  }
  t->Cancelling = true;
  // The task's owner ends it when its worker has stopped; until then it says so.
  const std::function<void()> cancel = t->Cancel;
  this->InCancel = true;
  this->refresh();
  cancel();
  this->InCancel = false;
}

void qCwStudioProgress::refresh()
{
  const Task* t = this->shown();
  const bool modal = t && t->Kind == Style::Modal;
  // The dialog belongs to one modal task: it goes when that task is no longer shown.
  if (this->Dialog && (!modal || this->DialogTask != t->Id))
  {
    if (this->InCancel)
    {
      // Later: this runs inside the dialog's own Cancel handler.
      this->Dialog->hide();
      this->Dialog->setObjectName(QString());
      this->Dialog->deleteLater();
    }
    else
    {
      delete this->Dialog;
    }
    this->Dialog = nullptr;
    this->DialogBar = nullptr;
    this->DialogTask = 0;
  }
  const bool bar = t && !modal;
  this->Label->setVisible(bar);
  this->Bar->setVisible(bar);
  this->Button->setVisible(bar && t->Cancel);
  if (!t)
  {
    emit this->changed();
    return;
  }
  QString text = t->Step.isEmpty() ? t->Title : t->Title + QStringLiteral(": ") + t->Step;
  if (t->Cancelling)
  {
    text += tr(" (cancelling)");
  }
  const int value = t->Fraction < 0 ? 0 : int(t->Fraction * Steps + 0.5);
  if (modal)
  {
    if (!this->Dialog)
    {
      // Window-modal: the window repaints (its event loop turns) but takes no input.
      auto* dialog =
        new QProgressDialog(text, t->Cancel ? tr("Cancel") : QString(), 0, 0, this->Window);
      dialog->setObjectName(t->DialogName);
      dialog->setWindowModality(Qt::WindowModal);
      dialog->setMinimumDuration(this->MinimumDurationMs);
      dialog->setAutoClose(false);
      dialog->setAutoReset(false);
      const int id = t->Id;
      connect(dialog, &QProgressDialog::canceled, this, [this, id]() { this->cancel(id); });
      // The dialog's value is set on its own bar: QProgressDialog::setValue of a modal dialog
      // processes events, and a report arriving in there could end the task under it.
      this->DialogBar = new QProgressBar(dialog);
      dialog->setBar(this->DialogBar);
      this->Dialog = dialog;
      this->DialogTask = id;
    }
    this->Dialog->setLabelText(text);
    this->DialogBar->setRange(0, t->Fraction < 0 ? 0 : Steps);
    this->DialogBar->setValue(value);
  }
  else
  {
    this->Label->setText(text);
    this->Bar->setRange(0, t->Fraction < 0 ? 0 : Steps); // (0, 0): busy
    this->Bar->setValue(value);
    this->Button->setEnabled(!t->Cancelling);
  }
  emit this->changed();
}
