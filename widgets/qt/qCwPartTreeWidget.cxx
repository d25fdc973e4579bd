#include "qCwPartTreeWidget.h"

#include "cwModel.h"
#include "cwPartNames.h"

#include <QColorDialog>
#include <QHeaderView>
#include <QMenu>

#include <map>

namespace
{
QIcon Swatch(const std::array<double, 3>& rgb)
{
  QPixmap pm(14, 14);
  pm.fill(QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
  return QIcon(pm);
}
} // namespace

qCwPartTreeWidget::qCwPartTreeWidget(QWidget* parent)
  : QTreeWidget(parent)
{
  this->setObjectName("partTree");
  this->setHeaderLabels({ tr("Part"), tr("Type"), tr("Confidence") });
  this->setContextMenuPolicy(Qt::CustomContextMenu);
  // Several parts may be selected (Ctrl/Shift-click): the studio's bevel slider sets their cuts.
  this->setSelectionMode(QAbstractItemView::ExtendedSelection);
  this->header()->setStretchLastSection(false);
  this->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  this->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  this->header()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  connect(this, &QTreeWidget::itemChanged, this, &qCwPartTreeWidget::onItemChanged);
  connect(this, &QWidget::customContextMenuRequested, this, &qCwPartTreeWidget::onContextMenu);
}

void qCwPartTreeWidget::setModel(vtkPartitionedDataSetCollection* model)
{
  this->Refreshing = true;
  this->clear();
  this->Model = model;
  std::map<QString, QTreeWidgetItem*> groups;
  for (unsigned int i = 0; model && i < cw::GetNumberOfParts(model); ++i)
  {
    QTreeWidgetItem* parent = nullptr;
    QString key;
    for (const std::string& g : cw::GetPartGroups(model, i))
    {
      key += "/" + QString::fromStdString(g);
      auto found = groups.find(key);
      if (found == groups.end())
      {
        auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
        item->setText(0, QString::fromStdString(g));
        item->setData(0, GroupPathRole, key.mid(1));
        item->setToolTip(0, tr("Group %1 (right-click: Expose group)").arg(key.mid(1)));
        item->setExpanded(true);
        found = groups.emplace(key, item).first;
      }
      parent = found->second;
    }
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    // The display name (the atlas's annotation, else the readable file name); the identifier
    // stays in the data and the tooltip.
    const QString name = QString::fromStdString(cw::GetPartName(model, i));
    item->setText(0, QString::fromStdString(cw::PartDisplayName(model, i)));
    item->setToolTip(0, name);
    item->setData(0, PartIndexRole, i);
    item->setData(0, PartNameRole, name);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(0, Qt::Checked);
  }
  this->expandAll();
  this->Refreshing = false;
}

void qCwPartTreeWidget::setPartState(unsigned int i, bool visible, const std::array<double, 3>& rgb)
{
  QTreeWidgetItem* item = this->partItem(i);
  if (!item)
  {
    return;
  }
  this->Refreshing = true;
  item->setCheckState(0, visible ? Qt::Checked : Qt::Unchecked);
  item->setIcon(0, Swatch(rgb));
  item->setData(0, PartColorRole, QColor::fromRgbF(rgb[0], rgb[1], rgb[2]));
  this->Refreshing = false;
}

void qCwPartTreeWidget::setPartType(unsigned int i, const QString& type, const QString& confidence)
{
  if (QTreeWidgetItem* item = this->partItem(i))
  {
    this->Refreshing = true;
    item->setText(1, type);
    item->setText(2, confidence);
    this->Refreshing = false;
  }
}

QTreeWidgetItem* qCwPartTreeWidget::partItem(unsigned int i) const
{
  for (QTreeWidgetItemIterator it(const_cast<qCwPartTreeWidget*>(this)); *it; ++it)
  {
    if ((*it)->data(0, PartIndexRole).isValid() && (*it)->data(0, PartIndexRole).toUInt() == i)
    {
      return *it;
    }
  }
  return nullptr;
}

int qCwPartTreeWidget::currentPart() const
{
  const QTreeWidgetItem* item = this->currentItem();
  return item && item->data(0, PartIndexRole).isValid() ? item->data(0, PartIndexRole).toInt() : -1;
}

std::vector<unsigned int> qCwPartTreeWidget::selectedParts() const
{
  std::vector<unsigned int> out;
  for (QTreeWidgetItemIterator it(
         const_cast<qCwPartTreeWidget*>(this), QTreeWidgetItemIterator::Selected);
       *it; ++it)
  {
    const QVariant i = (*it)->data(0, PartIndexRole);
    if (i.isValid())
    {
      out.push_back(i.toUInt());
    }
  }
  return out;
}

int qCwPartTreeWidget::currentGroup() const
{
  const QTreeWidgetItem* item = this->currentItem();
  if (!item || !this->Model || !item->data(0, GroupPathRole).isValid())
  {
    return -1;
  }
  const std::string path = item->data(0, GroupPathRole).toString().toStdString();
  for (int node : cw::FindGroups(this->Model, item->text(0).toStdString()))
  {
    if (cw::GroupPath(this->Model, node) == path)
    {
      return node;
    }
  }
  return -1;
}

bool qCwPartTreeWidget::selectPart(unsigned int i, bool toggle)
{
  QTreeWidgetItem* item = this->partItem(i);
  if (!item)
  {
    return false;
  }
  if (toggle)
  {
    this->setCurrentItem(item, 0, QItemSelectionModel::Toggle);
  }
  else
  {
    this->setCurrentItem(item);
  }
  this->scrollToItem(item);
  return true;
}

void qCwPartTreeWidget::onItemChanged(QTreeWidgetItem* item, int column)
{
  if (this->Refreshing || column != 0 || !item->data(0, PartIndexRole).isValid())
  {
    return;
  }
  emit this->partVisibilityToggled(
    item->data(0, PartIndexRole).toUInt(), item->checkState(0) == Qt::Checked);
}

void qCwPartTreeWidget::onContextMenu(const QPoint& pos)
{
  QTreeWidgetItem* item = this->itemAt(pos);
  if (item && item->data(0, GroupPathRole).isValid())
  {
    this->setCurrentItem(item);
    QMenu menu(this);
    QAction* expose = menu.addAction(tr("Expose group"));
    expose->setObjectName("actionExposeGroup");
    if (menu.exec(this->viewport()->mapToGlobal(pos)) == expose)
    {
      emit this->exposeGroupRequested();
    }
    return;
  }
  if (!item || !item->data(0, PartIndexRole).isValid())
  {
    return;
  }
  const unsigned int i = item->data(0, PartIndexRole).toUInt();
  QMenu menu(this);
  QAction* color = menu.addAction(tr("Colour..."));
  QMenu* type = menu.addMenu(tr("Type"));
  for (const char* t : { "box", "long_tube", "short_tube", "shell", "auto" })
  {
    QAction* a = type->addAction(QString::fromLatin1(t));
    connect(a, &QAction::triggered, this,
      [this, i, t]() { emit this->partTypeChosen(i, QString::fromLatin1(t)); });
  }
  type->setEnabled(this->TypesEditable);
  QAction* chosen = menu.exec(this->viewport()->mapToGlobal(pos));
  if (chosen == color)
  {
    const QColor q = QColorDialog::getColor(item->data(0, PartColorRole).value<QColor>(), this);
    if (q.isValid())
    {
      emit this->partColorChosen(i, q);
    }
  }
}
