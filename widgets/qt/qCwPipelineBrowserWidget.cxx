#include "qCwPipelineBrowserWidget.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <array>

namespace
{
QString ValueText(const cw::PipelineValue& v)
{
  switch (v.Type)
  {
    case cw::PipelineValue::Kind::Bool:
      return v.Bool ? "true" : "false";
    case cw::PipelineValue::Kind::String:
      return QString::fromStdString(v.String);
    case cw::PipelineValue::Kind::Vector:
      return QString("%1 %2 %3").arg(v.Vector[0]).arg(v.Vector[1]).arg(v.Vector[2]);
    default:
      return QString::number(v.Number);
  }
}
} // namespace

qCwPipelineBrowserWidget::qCwPipelineBrowserWidget(QWidget* parent)
  : QWidget(parent)
{
  this->setObjectName("pipelineBrowser");
  qRegisterMetaType<cw::PipelineValue>();
  auto* pl = new QVBoxLayout(this);
  this->SourceLabel = new QLabel(tr("Source: (no model)"), this);
  pl->addWidget(this->SourceLabel);
  this->StepList = new QListWidget(this);
  this->StepList->setObjectName("stepList");
  pl->addWidget(this->StepList);
  auto* row = new QHBoxLayout();
  this->FilterChooser = new QComboBox(this);
  this->FilterChooser->setObjectName("filterChooser");
  this->AddStepButton = new QPushButton(tr("Add"), this);
  this->AddStepButton->setObjectName("addStep");
  auto* remove = new QPushButton(tr("Remove"), this);
  remove->setObjectName("removeStep");
  auto* up = new QPushButton(tr("Up"), this);
  up->setObjectName("stepUp");
  auto* down = new QPushButton(tr("Down"), this);
  down->setObjectName("stepDown");
  row->addWidget(this->FilterChooser, 1);
  row->addWidget(this->AddStepButton);
  pl->addLayout(row);
  auto* row2 = new QHBoxLayout();
  row2->addWidget(remove);
  row2->addWidget(up);
  row2->addWidget(down);
  pl->addLayout(row2);
  this->Properties = new QWidget(this);
  this->Properties->setObjectName("properties");
  this->PropertiesLayout = new QFormLayout(this->Properties);
  pl->addWidget(this->Properties);
  pl->addStretch(1);

  connect(this->AddStepButton, &QPushButton::clicked, this,
    [this]()
    {
      const int at = this->currentStep() < 0 ? -1 : this->currentStep() + 1;
      const QString type = this->FilterChooser->currentData().toString();
      const Filter* f = this->findFilter(type.toStdString());
      emit this->addStepRequested(type, at, f && f->NeedsRig);
    });
  connect(remove, &QPushButton::clicked, this,
    [this]() { emit this->removeStepRequested(this->currentStep()); });
  connect(up, &QPushButton::clicked, this,
    [this]()
    {
      const int i = this->currentStep();
      emit this->moveStepRequested(i, i - 1);
    });
  connect(down, &QPushButton::clicked, this,
    [this]()
    {
      const int i = this->currentStep();
      emit this->moveStepRequested(i, i + 1);
    });
  connect(this->StepList, &QListWidget::currentRowChanged, this,
    &qCwPipelineBrowserWidget::refreshProperties);
  connect(this->StepList, &QListWidget::itemChanged, this,
    [this](QListWidgetItem* item)
    {
      if (!this->Refreshing)
      {
        emit this->stepEnabledChanged(this->StepList->row(item), item->checkState() == Qt::Checked);
      }
    });
}

void qCwPipelineBrowserWidget::setFilters(const std::vector<Filter>& filters)
{
  this->Filters = filters;
  this->FilterChooser->clear();
  for (const Filter& f : this->Filters)
  {
    this->FilterChooser->addItem(QString::fromStdString(f.Label), QString::fromStdString(f.Type));
    this->FilterChooser->setItemData(this->FilterChooser->count() - 1,
      QString::fromStdString(f.VtkClass + ": " + f.Help), Qt::ToolTipRole);
  }
}

const qCwPipelineBrowserWidget::Filter* qCwPipelineBrowserWidget::findFilter(
  const std::string& type) const
{
  const auto it = std::find_if(
    this->Filters.begin(), this->Filters.end(), [&](const Filter& f) { return f.Type == type; });
  return it != this->Filters.end() ? &*it : nullptr;
}

void qCwPipelineBrowserWidget::setSourceName(const QString& name)
{
  this->SourceLabel->setText(tr("Source: %1").arg(name));
}

int qCwPipelineBrowserWidget::currentStep() const
{
  return this->StepList->currentRow();
}

void qCwPipelineBrowserWidget::setCurrentStep(int row)
{
  this->StepList->setCurrentRow(row);
}

void qCwPipelineBrowserWidget::setSteps(const std::vector<cw::PipelineStep>& steps)
{
  this->Refreshing = true;
  this->Steps = steps;
  const int current = this->StepList->currentRow();
  this->StepList->clear();
  for (const cw::PipelineStep& s : this->Steps)
  {
    const Filter* f = this->findFilter(s.Type);
    QString text = f ? QString::fromStdString(f->Label) : QString::fromStdString(s.Type);
    if (!s.Parts.empty())
    {
      text += tr(" (%1 parts)").arg(s.Parts.size());
    }
    auto* item = new QListWidgetItem(text, this->StepList);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(s.Enabled ? Qt::Checked : Qt::Unchecked);
  }
  this->StepList->setCurrentRow(std::min(current, this->StepList->count() - 1));
  this->Refreshing = false;
  this->refreshProperties();
}

void qCwPipelineBrowserWidget::refreshProperties()
{
  // Deferred deletion: this runs from the editingFinished of one of these editors.
  while (this->PropertiesLayout->rowCount() > 0)
  {
    const QFormLayout::TakeRowResult row = this->PropertiesLayout->takeRow(0);
    for (QLayoutItem* item : { row.labelItem, row.fieldItem })
    {
      if (item && item->widget())
      {
        item->widget()->hide();
        item->widget()->setParent(nullptr); // out of findChild's reach at once
        item->widget()->deleteLater();
      }
      delete item;
    }
  }
  const int index = this->currentStep();
  if (index < 0 || index >= int(this->Steps.size()))
  {
    return;
  }
  const cw::PipelineStep& step = this->Steps[size_t(index)];
  const Filter* f = this->findFilter(step.Type);
  if (!f)
  {
    return;
  }
  auto* title =
    new QLabel(QString("<b>%1</b> (%2)")
                 .arg(QString::fromStdString(f->Label), QString::fromStdString(f->VtkClass)));
  title->setToolTip(QString::fromStdString(f->Help));
  this->PropertiesLayout->addRow(title);
  for (const Parameter& p : f->Parameters)
  {
    const auto given = step.Parameters.find(p.Name);
    const cw::PipelineValue v = given != step.Parameters.end() ? given->second : p.Default;
    const QString name = QString::fromStdString(p.Name);
    QWidget* editor = nullptr;
    using K = Parameter::Kind;
    switch (p.Type)
    {
      case K::Bool:
      {
        auto* box = new QCheckBox();
        box->setChecked(v.Bool);
        connect(box, &QCheckBox::toggled, this,
          [this, index, name](bool on)
          { emit this->stepParameterChanged(index, name, cw::PipelineValue::FromBool(on)); });
        editor = box;
        break;
      }
      case K::Int:
      {
        auto* spin = new QSpinBox();
        spin->setRange(int(p.Min), int(p.Max));
        spin->setValue(int(v.Number));
        spin->setKeyboardTracking(false);
        connect(spin, &QSpinBox::editingFinished, this,
          [this, index, name, spin]() {
            emit this->stepParameterChanged(
              index, name, cw::PipelineValue::FromNumber(spin->value()));
          });
        editor = spin;
        break;
      }
      case K::Double:
      {
        auto* spin = new QDoubleSpinBox();
        spin->setDecimals(4);
        spin->setRange(p.Min, p.Max);
        spin->setSingleStep((p.Max - p.Min) / 100.0);
        spin->setValue(v.Number);
        spin->setKeyboardTracking(false);
        connect(spin, &QDoubleSpinBox::editingFinished, this,
          [this, index, name, spin]() {
            emit this->stepParameterChanged(
              index, name, cw::PipelineValue::FromNumber(spin->value()));
          });
        editor = spin;
        break;
      }
      case K::Vector:
      {
        auto* w = new QWidget();
        auto* h = new QHBoxLayout(w);
        h->setContentsMargins(0, 0, 0, 0);
        std::array<QDoubleSpinBox*, 3> spins{};
        for (int k = 0; k < 3; ++k)
        {
          spins[k] = new QDoubleSpinBox(w);
          spins[k]->setDecimals(3);
          spins[k]->setRange(-1e6, 1e6);
          spins[k]->setValue(v.Vector[k]);
          spins[k]->setKeyboardTracking(false);
          h->addWidget(spins[k]);
        }
        for (int k = 0; k < 3; ++k)
        {
          connect(spins[k], &QDoubleSpinBox::editingFinished, this,
            [this, index, name, spins]()
            {
              emit this->stepParameterChanged(index, name,
                cw::PipelineValue::FromVector(
                  { { spins[0]->value(), spins[1]->value(), spins[2]->value() } }));
            });
        }
        editor = w;
        break;
      }
      case K::Choice:
      {
        auto* combo = new QComboBox();
        for (const std::string& choice : p.Choices)
        {
          combo->addItem(QString::fromStdString(choice));
        }
        combo->setCurrentText(QString::fromStdString(v.String));
        connect(combo, &QComboBox::textActivated, this,
          [this, index, name](const QString& t) {
            emit this->stepParameterChanged(
              index, name, cw::PipelineValue::FromString(t.toStdString()));
          });
        editor = combo;
        break;
      }
    }
    editor->setObjectName(name);
    editor->setToolTip(
      QString::fromStdString(p.Help) + tr(" (default %1)").arg(ValueText(p.Default)));
    this->PropertiesLayout->addRow(name, editor);
  }
  auto* partsEdit = new QLineEdit();
  partsEdit->setObjectName("parts");
  QStringList names;
  for (const std::string& s : step.Parts)
  {
    names << QString::fromStdString(s);
  }
  partsEdit->setText(names.join(", "));
  partsEdit->setPlaceholderText(tr("all parts"));
  partsEdit->setToolTip(tr("Comma-separated part names the step applies to; empty = all"));
  connect(partsEdit, &QLineEdit::editingFinished, this,
    [this, index, partsEdit]()
    {
      QStringList list;
      for (const QString& s : partsEdit->text().split(',', Qt::SkipEmptyParts))
      {
        list << s.trimmed();
      }
      emit this->stepPartsChanged(index, list);
    });
  this->PropertiesLayout->addRow(tr("parts"), partsEdit);
}
