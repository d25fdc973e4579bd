#include "qCwSavedViewsWidget.h"

#include <QHBoxLayout>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

qCwSavedViewsWidget::qCwSavedViewsWidget(QWidget* parent)
  : QWidget(parent)
{
  auto* vl = new QVBoxLayout(this);
  this->List = new QListWidget(this);
  this->List->setObjectName("viewList");
  vl->addWidget(this->List);
  auto* vrow = new QHBoxLayout();
  this->Name = new QLineEdit(this);
  this->Name->setObjectName("viewName");
  this->Name->setPlaceholderText(tr("view name"));
  this->Save = new QPushButton(tr("Save view"), this);
  this->Save->setObjectName("saveView");
  vrow->addWidget(this->Name, 1);
  vrow->addWidget(this->Save);
  vl->addLayout(vrow);
  connect(this->Save, &QPushButton::clicked, this,
    [this]() { emit this->saveViewRequested(this->Name->text()); });
  connect(this->List, &QListWidget::itemDoubleClicked, this,
    [this](QListWidgetItem* item) { emit this->viewActivated(this->List->row(item)); });
}

void qCwSavedViewsWidget::setViews(const QStringList& names)
{
  this->List->clear();
  this->List->addItems(names);
}

void qCwSavedViewsWidget::clearName()
{
  this->Name->clear();
}
