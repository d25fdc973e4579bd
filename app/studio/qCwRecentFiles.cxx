#include "qCwRecentFiles.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

qCwRecentFiles::qCwRecentFiles(QMenu* menu, QObject* parent)
  : QObject(parent)
  , Menu(menu)
{
  this->refreshMenu();
}

QStringList qCwRecentFiles::files() const
{
  return QSettings().value("recentFiles").toStringList();
}

void qCwRecentFiles::add(const QString& path)
{
  QStringList list = this->files();
  list.removeAll(path);
  list.prepend(path);
  while (list.size() > MaxFiles)
  {
    list.removeLast();
  }
  QSettings().setValue("recentFiles", list);
  this->refreshMenu();
}

void qCwRecentFiles::refreshMenu()
{
  this->Menu->clear();
  for (const QString& path : this->files())
  {
    QAction* a = this->Menu->addAction(QFileInfo(path).fileName());
    a->setToolTip(path);
    connect(a, &QAction::triggered, this, [this, path]() { emit this->openRequested(path); });
  }
  this->Menu->setEnabled(!this->Menu->isEmpty());
}
