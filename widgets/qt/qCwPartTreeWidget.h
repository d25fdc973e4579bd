// The Parts tree of Cutaway Studio (Li et al. 2007, section 7: the authoring workflow): one row
// per part of a model under its assembly groups (an atlas's hierarchy), with a check box for
// visibility, a colour swatch, and the rig's type with its confidence. A Qt widget in the
// qSlicer*Widget manner: the model and the parts' state come in by setters, the user's edits go
// out by signals; it knows no window and no controller, so it can be built and tested alone.
#ifndef qCwPartTreeWidget_h
#define qCwPartTreeWidget_h

#include "cwwidgets_export.h"

#include <QColor>
#include <QTreeWidget>

#include <vtkPartitionedDataSetCollection.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

class CWWIDGETS_EXPORT qCwPartTreeWidget : public QTreeWidget
{
  Q_OBJECT
public:
  /// Item data (column 0): a part row's index in the model, its identifier (the row's text is
  /// the display name), a group row's path ("Body/Legs/Left").
  static constexpr int PartIndexRole = Qt::UserRole + 1;
  static constexpr int PartNameRole = Qt::UserRole + 2;
  static constexpr int GroupPathRole = Qt::UserRole + 3;
  static constexpr int PartColorRole = Qt::UserRole + 4; ///< a part row's colour (QColor)

  explicit qCwPartTreeWidget(QWidget* parent = nullptr);

  /// Rows for every part of model (null: none), under its groups (cw::GetPartGroups), named by
  /// cw::PartDisplayName with the identifier in the tooltip; all checked, no type. Emits no
  /// partVisibilityToggled.
  void setModel(vtkPartitionedDataSetCollection* model);
  vtkPartitionedDataSetCollection* model() const { return this->Model; }
  /// Part i's check box and colour swatch (no signal).
  void setPartState(unsigned int i, bool visible, const std::array<double, 3>& rgb);
  /// Part i's Type and Confidence columns (empty strings clear them).
  void setPartType(unsigned int i, const QString& type, const QString& confidence);
  /// Whether the context menu offers Type (a rig is loaded).
  void setTypesEditable(bool on) { this->TypesEditable = on; }

  /// The row of part i, or null.
  QTreeWidgetItem* partItem(unsigned int i) const;
  /// The current row's part, or -1 (no current row, or a group row).
  int currentPart() const;
  /// The parts of the selected rows (group rows left out), in the tree's order.
  std::vector<unsigned int> selectedParts() const;
  /// The assembly node of the current row when it is a group (cw::FindGroups and
  /// cw::GroupPath agree), else -1.
  int currentGroup() const;
  /// Makes part i's row current (toggle: adds it to the selection or takes it out, as a
  /// Ctrl-click does) and scrolls to it. False when there is no such row.
  bool selectPart(unsigned int i, bool toggle = false);

signals:
  /// The user checked or unchecked part i's box.
  void partVisibilityToggled(unsigned int part, bool visible);
  /// The user picked a colour for part i (context menu, Colour...).
  void partColorChosen(unsigned int part, const QColor& color);
  /// The user picked a type for part i (context menu, Type; "auto" gives it back to the rigger).
  void partTypeChosen(unsigned int part, const QString& type);
  /// The user asked to expose the current group (a group row's context menu).
  void exposeGroupRequested();

private:
  void onItemChanged(QTreeWidgetItem* item, int column);
  void onContextMenu(const QPoint& pos);

  vtkSmartPointer<vtkPartitionedDataSetCollection> Model;
  bool Refreshing = false;
  bool TypesEditable = false;
};

#endif
