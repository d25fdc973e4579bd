#include "qCwSearchResultGrid.h"

#include <QFileInfo>
#include <QIcon>

qCwSearchResultGrid::qCwSearchResultGrid(QWidget* parent)
  : QListWidget(parent)
{
  this->setObjectName("searchResults");
  this->setViewMode(QListView::IconMode);
  this->setIconSize(QSize(120, 90));
  this->setGridSize(QSize(132, 116));
  this->setResizeMode(QListView::Adjust);
  this->setMovement(QListView::Static);
  this->setMinimumHeight(260);
  connect(this, &QListWidget::itemDoubleClicked, this,
    [this](QListWidgetItem* item) { emit this->resultActivated(item->data(ResultRole).toInt()); });
  connect(this, &QListWidget::currentItemChanged, this,
    [this](QListWidgetItem* item)
    { emit this->currentResultChanged(item ? item->data(ResultRole).toInt() : -1); });
}

void qCwSearchResultGrid::setResults(const std::vector<Result>& results)
{
  this->clear();
  for (std::size_t r = 0; r < results.size(); ++r)
  {
    auto* item = new QListWidgetItem(QFileInfo(results[r].ModelPath).completeBaseName(), this);
    if (!results[r].Thumbnail.isEmpty())
    {
      item->setIcon(QIcon(results[r].Thumbnail));
    }
    item->setToolTip(tr("%1\ndistance %2").arg(results[r].ModelPath).arg(results[r].Distance));
    item->setData(ResultRole, int(r));
  }
}

int qCwSearchResultGrid::currentResult() const
{
  const QListWidgetItem* item = this->currentItem();
  return item ? item->data(ResultRole).toInt() : -1;
}
