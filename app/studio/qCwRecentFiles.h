// File > Open recent of Cutaway Studio: the last files opened, newest first, at most
// MaxFiles, remembered in QSettings ("recentFiles"), one action a file in the menu it fills
// (its text the file name, its tooltip the path). Choosing one emits openRequested.
#ifndef qCwRecentFiles_h
#define qCwRecentFiles_h

#include <QObject>
#include <QStringList>

class QMenu;

class qCwRecentFiles : public QObject
{
  Q_OBJECT
public:
  static constexpr int MaxFiles = 8;

  /// Fills menu now from the settings (disabled when the list is empty).
  explicit qCwRecentFiles(QMenu* menu, QObject* parent = nullptr);

  /// The remembered paths, newest first.
  QStringList files() const;
  /// path goes first (once: an earlier entry of it is dropped); the oldest beyond MaxFiles go.
  void add(const QString& path);

signals:
  void openRequested(const QString& path);

private:
  void refreshMenu();

  QMenu* Menu;
};

#endif
