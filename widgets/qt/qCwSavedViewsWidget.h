// The Views panel of Cutaway Studio: the rig's saved views by name (a double-click shows one)
// and a name box with Save view. A Qt widget in the qSlicer*Widget manner: the names come in
// by setViews, the user's requests go out by signals.
#ifndef qCwSavedViewsWidget_h
#define qCwSavedViewsWidget_h

#include "cwwidgets_export.h"

#include <QStringList>
#include <QWidget>

class QLineEdit;
class QListWidget;
class QPushButton;

class CWWIDGETS_EXPORT qCwSavedViewsWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qCwSavedViewsWidget(QWidget* parent = nullptr);

  /// The rows, in order (no signal).
  void setViews(const QStringList& names);
  /// Empties the name box (after a view was saved under it).
  void clearName();

  QListWidget* viewList() { return this->List; }
  QLineEdit* viewNameEdit() { return this->Name; }
  QPushButton* saveViewButton() { return this->Save; }

signals:
  /// Save view was clicked with the name box's text (possibly empty).
  void saveViewRequested(const QString& name);
  /// The row was double-clicked.
  void viewActivated(int row);

private:
  QListWidget* List = nullptr;
  QLineEdit* Name = nullptr;
  QPushButton* Save = nullptr;
};

#endif
