#include "qCwTargetListWidget.h"

#include "cwModel.h"
#include "cwPartNames.h"

#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

qCwTargetListWidget::qCwTargetListWidget(QWidget* parent)
  : QWidget(parent)
{
  auto* tl = new QVBoxLayout(this);
  this->Filter = new QLineEdit(this);
  this->Filter->setObjectName("targetFilter");
  this->Filter->setPlaceholderText(tr("filter parts"));
  this->Filter->setClearButtonEnabled(true);
  tl->addWidget(this->Filter);
  this->List = new QListWidget(this);
  this->List->setObjectName("targetList");
  tl->addWidget(this->List);
  this->Expose = new QPushButton(tr("Expose"), this);
  this->Expose->setObjectName("expose");
  this->Expose->setToolTip(tr("Cut away what hides the checked targets (section 7.2), from the "
                              "best view or this view (View > Expose from); undo returns to the "
                              "cuts before"));
  tl->addWidget(this->Expose);
  connect(this->Expose, &QPushButton::clicked, this, &qCwTargetListWidget::exposeRequested);
  connect(this->Filter, &QLineEdit::textChanged, this,
    [this](const QString& text)
    {
      for (int k = 0; k < this->List->count(); ++k)
      {
        QListWidgetItem* item = this->List->item(k);
        item->setHidden(!matches(item, text));
      }
    });
  connect(this->List, &QListWidget::itemChanged, this,
    [this](QListWidgetItem*)
    {
      if (!this->Refreshing)
      {
        emit this->targetsChanged(this->checkedTargets());
      }
    });
}

bool qCwTargetListWidget::matches(const QListWidgetItem* item, const QString& text)
{
  return item->text().contains(text, Qt::CaseInsensitive) ||
    item->data(Qt::UserRole).toString().contains(text, Qt::CaseInsensitive);
}

void qCwTargetListWidget::clearParts()
{
  this->Refreshing = true;
  this->List->clear();
  this->Refreshing = false;
}

void qCwTargetListWidget::setTargets(
  vtkPartitionedDataSetCollection* model, const std::vector<std::string>& targets)
{
  this->Refreshing = true;
  const unsigned int n = model ? cw::GetNumberOfParts(model) : 0;
  if (this->List->count() != int(n))
  {
    this->List->clear();
    for (unsigned int i = 0; i < n; ++i)
    {
      const QString name = QString::fromStdString(cw::GetPartName(model, i));
      auto* item =
        new QListWidgetItem(QString::fromStdString(cw::PartDisplayName(model, i)), this->List);
      item->setData(Qt::UserRole, name); // the identifier the pipeline names
      item->setToolTip(name);
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(Qt::Unchecked);
      item->setHidden(!matches(item, this->Filter->text()));
    }
  }
  for (int k = 0; k < this->List->count(); ++k)
  {
    QListWidgetItem* item = this->List->item(k);
    const bool on = std::find(targets.begin(), targets.end(),
                      item->data(Qt::UserRole).toString().toStdString()) != targets.end();
    item->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
  this->Refreshing = false;
}

QStringList qCwTargetListWidget::checkedTargets() const
{
  QStringList names;
  for (int k = 0; k < this->List->count(); ++k)
  {
    if (this->List->item(k)->checkState() == Qt::Checked)
    {
      names << this->List->item(k)->data(Qt::UserRole).toString();
    }
  }
  return names;
}
