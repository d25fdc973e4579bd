// The Targets panel of Cutaway Studio (Li et al. 2007, section 7.2: the parts to expose): every
// part of the model by its display name with a check box (checked = target), a filter box that
// hides the rows matching neither the display name nor the identifier, and the Expose button.
// A Qt widget in the qSlicer*Widget manner: the model and the targets come in by setters, the
// user's choice goes out by signals.
#ifndef qCwTargetListWidget_h
#define qCwTargetListWidget_h

#include "cwwidgets_export.h"

#include <QStringList>
#include <QWidget>

#include <string>
#include <vector>

#include <vtkPartitionedDataSetCollection.h>

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QPushButton;

class CWWIDGETS_EXPORT qCwTargetListWidget : public QWidget
{
  Q_OBJECT
public:
  explicit qCwTargetListWidget(QWidget* parent = nullptr);

  /// Rows for model's parts (display name; the identifier in Qt::UserRole and the tooltip),
  /// made again only when the number of parts changed or after clearParts(); then the rows
  /// named in targets are checked, the others not. Emits no targetsChanged.
  void setTargets(vtkPartitionedDataSetCollection* model, const std::vector<std::string>& targets);
  /// Drops the rows (a new model: the next setTargets makes them again).
  void clearParts();
  /// The identifiers of the checked rows, in the model's order.
  QStringList checkedTargets() const;
  /// Whether the filter text matches a row (its display name or identifier, any case).
  static bool matches(const QListWidgetItem* item, const QString& text);

  QListWidget* targetList() { return this->List; }
  QLineEdit* targetFilter() { return this->Filter; }
  QPushButton* exposeButton() { return this->Expose; }

signals:
  /// The user checked or unchecked a row: the checked identifiers.
  void targetsChanged(const QStringList& targets);
  void exposeRequested();

private:
  QLineEdit* Filter = nullptr;
  QListWidget* List = nullptr;
  QPushButton* Expose = nullptr;
  bool Refreshing = false;
};

#endif
