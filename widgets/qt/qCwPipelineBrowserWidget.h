// The Pipeline browser of Cutaway Studio: the source, the steps between the model and the view
// (checked = enabled; add, remove, reorder) and a properties panel generated from the current
// step's filter description (ParaView's properties panel from its server-manager XML: one
// editor per declared parameter, with its range, default and help). A Qt widget in the
// qSlicer*Widget manner: the filters and the steps come in by setters, every edit goes out as a
// signal; it edits nothing itself, so the steps it shows are always the document's.
//
// The filter descriptions are its own plain copy (Filter, Parameter) of the registry's
// (app/pipeline/cwFilterRegistry.h), so that widgets/ depends on io/ only; the studio converts.
#ifndef qCwPipelineBrowserWidget_h
#define qCwPipelineBrowserWidget_h

#include "cwPipeline.h"
#include "cwwidgets_export.h"

#include <QMetaType>
#include <QStringList>
#include <QWidget>

#include <string>
#include <vector>

class QComboBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QPushButton;

class CWWIDGETS_EXPORT qCwPipelineBrowserWidget : public QWidget
{
  Q_OBJECT
public:
  /// One parameter of a filter, as the properties panel edits it.
  struct Parameter
  {
    enum class Kind
    {
      Bool,   ///< a check box
      Int,    ///< a spin box over [Min, Max]
      Double, ///< a spin box over [Min, Max], 4 decimals, steps of a hundredth of the range
      Vector, ///< three spin boxes
      Choice  ///< a combo box of Choices
    };
    std::string Name; ///< the editor's objectName and the row's label
    Kind Type = Kind::Double;
    cw::PipelineValue Default; ///< shown when the step does not set it
    double Min = 0.0, Max = 0.0;
    std::vector<std::string> Choices;
    std::string Help;
  };
  /// One filter a step may run.
  struct Filter
  {
    std::string Type;     ///< the step's "type"
    std::string Label;    ///< the chooser's and the step list's text
    std::string VtkClass; ///< shown beside the label in the panel's title
    std::string Help;
    bool NeedsRig = false; ///< a new step of it starts on the selected part (addStepRequested)
    std::vector<Parameter> Parameters;
  };

  explicit qCwPipelineBrowserWidget(QWidget* parent = nullptr);

  /// The filters the chooser offers, in menu order (also what names the steps).
  void setFilters(const std::vector<Filter>& filters);
  const Filter* findFilter(const std::string& type) const;
  /// The steps shown (the current row stays where it was, or on the last step); the
  /// properties panel is made again for the current one. Emits no edit signal.
  void setSteps(const std::vector<cw::PipelineStep>& steps);
  /// "Source: name".
  void setSourceName(const QString& name);

  int currentStep() const;
  void setCurrentStep(int row);

  QListWidget* stepList() { return this->StepList; }
  QComboBox* filterChooser() { return this->FilterChooser; }
  QPushButton* addStepButton() { return this->AddStepButton; }
  /// The properties panel (its editors are named after the parameters; "parts" for the parts).
  QWidget* propertiesPanel() { return this->Properties; }

signals:
  /// Add: a step of type at row at (-1: at the end); needsRig as the filter's NeedsRig.
  void addStepRequested(const QString& type, int at, bool needsRig);
  void removeStepRequested(int step);
  /// Up or Down: step from moves to row to.
  void moveStepRequested(int from, int to);
  void stepEnabledChanged(int step, bool enabled);
  void stepParameterChanged(int step, const QString& name, const cw::PipelineValue& value);
  /// The parts box, split at commas and trimmed (empty: every part).
  void stepPartsChanged(int step, const QStringList& parts);

private:
  void refreshProperties();

  std::vector<Filter> Filters;
  std::vector<cw::PipelineStep> Steps;
  QLabel* SourceLabel = nullptr;
  QListWidget* StepList = nullptr;
  QComboBox* FilterChooser = nullptr;
  QPushButton* AddStepButton = nullptr;
  QWidget* Properties = nullptr;
  QFormLayout* PropertiesLayout = nullptr;
  bool Refreshing = false;
};

// A step parameter's value travels in signals (queued connections, QSignalSpy).
Q_DECLARE_METATYPE(cw::PipelineValue)

#endif
