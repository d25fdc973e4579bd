// Tests of Cutaway's Qt widgets (widgets/qt) on their own, without the studio's window: each
// is built from a small generated model or a made-up filter list, and its rows and the signals
// a user's edit emits are checked. Also qCwRecentFiles (app/studio). Label gui (a QApplication
// under the private Xvfb, from the shared fixture).
#include "cwGuiTestFixture.h"
#include "cwModel.h"
#include "cwPartNames.h"
#include "qCwPartTreeWidget.h"
#include "qCwPipelineBrowserWidget.h"
#include "qCwRecentFiles.h"
#include "qCwSavedViewsWidget.h"
#include "qCwSearchResultGrid.h"
#include "qCwTargetListWidget.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTest>

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace
{

/// A tetrahedron (a closed part).
vtkSmartPointer<vtkPolyData> Tetrahedron(double x)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(x, 0, 0);
  points->InsertNextPoint(x + 1, 0, 0);
  points->InsertNextPoint(x, 1, 0);
  points->InsertNextPoint(x, 0, 1);
  vtkNew<vtkCellArray> polys;
  for (const auto& t :
    { std::array<vtkIdType, 3>{ 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 0, 3, 2 } })
  {
    polys->InsertNextCell(3, t.data());
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Five parts: two femurs under Body/Legs/Left and Body/Legs/Right, a skull under Body, a
/// heart with a display name of its own and a lone part at the root.
vtkSmartPointer<vtkPartitionedDataSetCollection> SmallAtlas()
{
  std::vector<cw::RawPart> parts(5);
  const char* names[] = { "Model_1_left_femur", "Model_2_right_femur", "skull", "heart", "lone" };
  const std::vector<std::string> groups[] = { { "Body", "Legs", "Left" },
    { "Body", "Legs", "Right" }, { "Body" }, {}, {} };
  for (int i = 0; i < 5; ++i)
  {
    parts[i].Name = names[i];
    parts[i].Groups = groups[i];
    parts[i].Mesh = Tetrahedron(2.0 * i);
  }
  parts[3].DisplayName = "Heart (cardiac)";
  return cw::BuildModel(parts);
}

int PartRows(QTreeWidget* tree)
{
  int n = 0;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
  {
    n += (*it)->data(0, qCwPartTreeWidget::PartIndexRole).isValid() ? 1 : 0;
  }
  return n;
}

QTreeWidgetItem* GroupItem(QTreeWidget* tree, const QString& path)
{
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
  {
    if ((*it)->data(0, qCwPartTreeWidget::GroupPathRole).toString() == path)
    {
      return *it;
    }
  }
  return nullptr;
}

} // namespace

TEST(PartTreeWidget, RowsFollowTheModelsGroups)
{
  auto model = SmallAtlas();
  ASSERT_EQ(cw::GetNumberOfParts(model), 5u);
  qCwPartTreeWidget tree;
  EXPECT_EQ(tree.objectName().toStdString(), "partTree"); // the GUI tests find it by name
  tree.setModel(model);
  EXPECT_EQ(PartRows(&tree), 5);
  // Body (with Legs and the skull), the heart and the lone part at the root.
  ASSERT_EQ(tree.topLevelItemCount(), 3);
  EXPECT_EQ(tree.topLevelItem(0)->text(0).toStdString(), "Body");
  ASSERT_NE(GroupItem(&tree, "Body/Legs/Left"), nullptr);
  ASSERT_NE(GroupItem(&tree, "Body/Legs/Right"), nullptr);
  EXPECT_EQ(GroupItem(&tree, "Body/Legs")->childCount(), 2);
  EXPECT_EQ(GroupItem(&tree, "Body")->childCount(), 2) << "Legs and the skull";
  QTreeWidgetItem* femur = tree.partItem(0);
  ASSERT_NE(femur, nullptr);
  EXPECT_EQ(femur->parent(), GroupItem(&tree, "Body/Legs/Left"));
  EXPECT_EQ(femur->toolTip(0).toStdString(), "Model_1_left_femur");
  EXPECT_EQ(
    femur->data(0, qCwPartTreeWidget::PartNameRole).toString().toStdString(), "Model_1_left_femur");
  EXPECT_EQ(femur->text(0).toStdString(), cw::PartDisplayName(model, 0));
  EXPECT_EQ(tree.partItem(3)->text(0).toStdString(), "Heart (cardiac)");
  EXPECT_EQ(tree.partItem(3)->parent(), nullptr);
  EXPECT_EQ(tree.partItem(5), nullptr);
  for (unsigned int i = 0; i < 5; ++i)
  {
    EXPECT_EQ(tree.partItem(i)->checkState(0), Qt::Checked) << i;
  }
  // A model without groups: every part at the root; no model: no rows.
  std::vector<cw::RawPart> flat(2);
  flat[0].Name = "a";
  flat[0].Mesh = Tetrahedron(0);
  flat[1].Name = "b";
  flat[1].Mesh = Tetrahedron(3);
  tree.setModel(cw::BuildModel(flat));
  EXPECT_EQ(tree.topLevelItemCount(), 2);
  tree.setModel(nullptr);
  EXPECT_EQ(tree.topLevelItemCount(), 0);
  EXPECT_EQ(tree.currentPart(), -1);
}

TEST(PartTreeWidget, CheckBoxToggleEmitsTheVisibilityOfThatPartOnly)
{
  auto model = SmallAtlas();
  qCwPartTreeWidget tree;
  QSignalSpy spy(&tree, &qCwPartTreeWidget::partVisibilityToggled);
  tree.setModel(model);
  tree.setPartState(2, false, { { 1.0, 0.0, 0.0 } });
  tree.setPartType(2, "shell", "0.75");
  EXPECT_EQ(spy.count(), 0) << "setters emit no edit";
  EXPECT_EQ(tree.partItem(2)->checkState(0), Qt::Unchecked);
  EXPECT_EQ(tree.partItem(2)->text(1).toStdString(), "shell");
  EXPECT_EQ(tree.partItem(2)->text(2).toStdString(), "0.75");
  EXPECT_EQ(
    tree.partItem(2)->data(0, qCwPartTreeWidget::PartColorRole).value<QColor>(), QColor(Qt::red));
  // The user unchecks the right femur, then checks the skull again.
  tree.partItem(1)->setCheckState(0, Qt::Unchecked);
  tree.partItem(2)->setCheckState(0, Qt::Checked);
  ASSERT_EQ(spy.count(), 2);
  EXPECT_EQ(spy.at(0).at(0).toUInt(), 1u);
  EXPECT_FALSE(spy.at(0).at(1).toBool());
  EXPECT_EQ(spy.at(1).at(0).toUInt(), 2u);
  EXPECT_TRUE(spy.at(1).at(1).toBool());
  // Renaming a row (column 0 data other than the check) or a group row emits nothing.
  GroupItem(&tree, "Body")->setCheckState(0, Qt::Unchecked);
  tree.partItem(0)->setText(1, "box");
  EXPECT_EQ(spy.count(), 2);
}

TEST(PartTreeWidget, SelectionNamesPartsAndGroups)
{
  auto model = SmallAtlas();
  qCwPartTreeWidget tree;
  tree.setModel(model);
  ASSERT_TRUE(tree.selectPart(2));
  EXPECT_EQ(tree.currentPart(), 2);
  EXPECT_EQ(tree.currentGroup(), -1);
  ASSERT_TRUE(tree.selectPart(0, true)); // Ctrl-click: added to the selection
  EXPECT_EQ(tree.selectedParts(), (std::vector<unsigned int>{ 0, 2 })) << "in the tree's order";
  ASSERT_TRUE(tree.selectPart(2, true)); // and taken out again
  EXPECT_EQ(tree.selectedParts(), (std::vector<unsigned int>{ 0 }));
  EXPECT_FALSE(tree.selectPart(9));
  tree.setCurrentItem(GroupItem(&tree, "Body/Legs"));
  EXPECT_EQ(tree.currentPart(), -1);
  const int legs = tree.currentGroup();
  ASSERT_GE(legs, 0);
  EXPECT_EQ(cw::GroupPath(model, legs), "Body/Legs");
  EXPECT_EQ(cw::GroupParts(model, legs), (std::vector<int>{ 0, 1 }));
  EXPECT_TRUE(tree.selectedParts().empty()) << "a group row is no part";
}

namespace
{

std::vector<qCwPipelineBrowserWidget::Filter> TwoFilters()
{
  using P = qCwPipelineBrowserWidget::Parameter;
  qCwPipelineBrowserWidget::Filter smooth{ "smooth", "Smooth", "vtkWindowedSincPolyDataFilter",
    "smooths", false, {} };
  smooth.Parameters.push_back(
    { "iterations", P::Kind::Int, cw::PipelineValue::FromNumber(20), 0, 100, {}, "passes" });
  smooth.Parameters.push_back(
    { "passband", P::Kind::Double, cw::PipelineValue::FromNumber(0.1), 0.001, 1.0, {}, "band" });
  smooth.Parameters.push_back(
    { "boundary", P::Kind::Bool, cw::PipelineValue::FromBool(true), 0, 0, {}, "edges too" });
  smooth.Parameters.push_back({ "mode", P::Kind::Choice, cw::PipelineValue::FromString("b"), 0, 0,
    { "a", "b", "c" }, "how" });
  qCwPipelineBrowserWidget::Filter cut{ "cut", "Cut", "vtkCwCutFilter", "cuts", true, {} };
  cut.Parameters.push_back({ "origin", P::Kind::Vector,
    cw::PipelineValue::FromVector({ { 1, 2, 3 } }), 0, 0, {}, "a point" });
  return { smooth, cut };
}

std::vector<cw::PipelineStep> TwoSteps()
{
  std::vector<cw::PipelineStep> steps(2);
  steps[0].Type = "smooth";
  steps[0].Parts = { "x", "y" };
  steps[0].Parameters["iterations"] = cw::PipelineValue::FromNumber(5);
  steps[1].Type = "cut";
  steps[1].Enabled = false;
  return steps;
}

} // namespace

TEST(PipelineBrowserWidget, StepsAndThePropertiesPanelShowTheDescriptions)
{
  qCwPipelineBrowserWidget browser;
  browser.setFilters(TwoFilters());
  ASSERT_EQ(browser.filterChooser()->count(), 2);
  EXPECT_EQ(browser.filterChooser()->itemData(1).toString().toStdString(), "cut");
  QSignalSpy enabled(&browser, &qCwPipelineBrowserWidget::stepEnabledChanged);
  browser.setSteps(TwoSteps());
  EXPECT_EQ(enabled.count(), 0) << "setSteps emits no edit";
  ASSERT_EQ(browser.stepList()->count(), 2);
  EXPECT_EQ(browser.stepList()->item(0)->text().toStdString(), "Smooth (2 parts)");
  EXPECT_EQ(browser.stepList()->item(1)->text().toStdString(), "Cut");
  EXPECT_EQ(browser.stepList()->item(0)->checkState(), Qt::Checked);
  EXPECT_EQ(browser.stepList()->item(1)->checkState(), Qt::Unchecked);

  browser.setCurrentStep(0);
  QWidget* panel = browser.propertiesPanel();
  auto* iterations = panel->findChild<QSpinBox*>("iterations");
  ASSERT_NE(iterations, nullptr);
  EXPECT_EQ(iterations->value(), 5) << "the step's value";
  EXPECT_EQ(iterations->maximum(), 100);
  auto* passband = panel->findChild<QDoubleSpinBox*>("passband");
  ASSERT_NE(passband, nullptr);
  EXPECT_DOUBLE_EQ(passband->value(), 0.1) << "the default where the step sets none";
  EXPECT_TRUE(passband->toolTip().contains("default 0.1"));
  auto* mode = panel->findChild<QComboBox*>("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->currentText().toStdString(), "b");
  auto* parts = panel->findChild<QLineEdit*>("parts");
  ASSERT_NE(parts, nullptr);
  EXPECT_EQ(parts->text().toStdString(), "x, y");

  // The cut step's panel: its vector editor, no smooth editors left behind.
  browser.setCurrentStep(1);
  EXPECT_EQ(panel->findChild<QSpinBox*>("iterations"), nullptr);
  QWidget* origin = panel->findChild<QWidget*>("origin");
  ASSERT_NE(origin, nullptr);
  const auto spins = origin->findChildren<QDoubleSpinBox*>();
  ASSERT_EQ(spins.size(), 3);
  EXPECT_DOUBLE_EQ(spins[2]->value(), 3.0);

  // Fewer steps: the current row moves to the last one.
  browser.setSteps({ TwoSteps()[0] });
  EXPECT_EQ(browser.currentStep(), 0);
  browser.setSteps({});
  EXPECT_EQ(browser.currentStep(), -1);
  EXPECT_EQ(panel->findChild<QLineEdit*>("parts"), nullptr);
}

TEST(PipelineBrowserWidget, EditsAreSignalsNotChanges)
{
  qCwPipelineBrowserWidget browser;
  browser.setFilters(TwoFilters());
  browser.setSteps(TwoSteps());
  browser.setCurrentStep(0);
  QSignalSpy parameter(&browser, &qCwPipelineBrowserWidget::stepParameterChanged);
  QSignalSpy parts(&browser, &qCwPipelineBrowserWidget::stepPartsChanged);
  QSignalSpy enabled(&browser, &qCwPipelineBrowserWidget::stepEnabledChanged);
  QSignalSpy add(&browser, &qCwPipelineBrowserWidget::addStepRequested);
  QSignalSpy move(&browser, &qCwPipelineBrowserWidget::moveStepRequested);
  QSignalSpy remove(&browser, &qCwPipelineBrowserWidget::removeStepRequested);

  auto* iterations = browser.propertiesPanel()->findChild<QSpinBox*>("iterations");
  ASSERT_NE(iterations, nullptr);
  iterations->setValue(7);
  emit iterations->editingFinished();
  ASSERT_EQ(parameter.count(), 1);
  EXPECT_EQ(parameter.at(0).at(0).toInt(), 0);
  EXPECT_EQ(parameter.at(0).at(1).toString().toStdString(), "iterations");
  const auto value = parameter.at(0).at(2).value<cw::PipelineValue>();
  EXPECT_EQ(value.Type, cw::PipelineValue::Kind::Number);
  EXPECT_EQ(value.Number, 7.0);
  // A choice is a string, a check box a bool.
  auto* mode = browser.propertiesPanel()->findChild<QComboBox*>("mode");
  ASSERT_NE(mode, nullptr);
  emit mode->textActivated("c");
  auto* boundary = browser.propertiesPanel()->findChild<QCheckBox*>("boundary");
  ASSERT_NE(boundary, nullptr);
  EXPECT_TRUE(boundary->isChecked()) << "its default";
  boundary->setChecked(false);
  ASSERT_EQ(parameter.count(), 3);
  EXPECT_EQ(parameter.at(1).at(2).value<cw::PipelineValue>().String, "c");
  EXPECT_EQ(parameter.at(2).at(1).toString().toStdString(), "boundary");
  EXPECT_FALSE(parameter.at(2).at(2).value<cw::PipelineValue>().Bool);
  auto* lineEdit = browser.propertiesPanel()->findChild<QLineEdit*>("parts");
  lineEdit->setText(" a , b,,");
  emit lineEdit->editingFinished();
  ASSERT_EQ(parts.count(), 1);
  EXPECT_EQ(parts.at(0).at(1).toStringList(), (QStringList{ "a", "b" }));

  browser.stepList()->item(1)->setCheckState(Qt::Checked);
  ASSERT_EQ(enabled.count(), 1);
  EXPECT_EQ(enabled.at(0).at(0).toInt(), 1);
  EXPECT_TRUE(enabled.at(0).at(1).toBool());
  EXPECT_EQ(browser.stepList()->item(0)->text().toStdString(), "Smooth (2 parts)")
    << "the widget shows the document's steps until setSteps";

  browser.filterChooser()->setCurrentIndex(1); // Cut, which needs the rig
  QTest::mouseClick(browser.addStepButton(), Qt::LeftButton);
  ASSERT_EQ(add.count(), 1);
  EXPECT_EQ(add.at(0).at(0).toString().toStdString(), "cut");
  EXPECT_EQ(add.at(0).at(1).toInt(), 1) << "after the current step";
  EXPECT_TRUE(add.at(0).at(2).toBool());
  QTest::mouseClick(browser.findChild<QPushButton*>("stepDown"), Qt::LeftButton);
  QTest::mouseClick(browser.findChild<QPushButton*>("removeStep"), Qt::LeftButton);
  ASSERT_EQ(move.count(), 1);
  EXPECT_EQ(move.at(0).at(0).toInt(), 0);
  EXPECT_EQ(move.at(0).at(1).toInt(), 1);
  ASSERT_EQ(remove.count(), 1);
  EXPECT_EQ(remove.at(0).at(0).toInt(), 0);
  EXPECT_EQ(browser.stepList()->count(), 2) << "nothing was removed by the widget itself";
}

TEST(TargetListWidget, FilterAndChecksNameIdentifiers)
{
  auto model = SmallAtlas();
  qCwTargetListWidget targets;
  QSignalSpy changed(&targets, &qCwTargetListWidget::targetsChanged);
  targets.setTargets(model, { "skull" });
  EXPECT_EQ(changed.count(), 0);
  ASSERT_EQ(targets.targetList()->count(), 5);
  EXPECT_EQ(targets.checkedTargets(), QStringList{ "skull" });
  EXPECT_EQ(targets.targetList()->item(3)->text().toStdString(), "Heart (cardiac)");
  // The filter matches identifiers ("Model_") as well as display names ("cardiac").
  targets.targetFilter()->setText("model_");
  int shown = 0;
  for (int k = 0; k < 5; ++k)
  {
    shown += targets.targetList()->item(k)->isHidden() ? 0 : 1;
  }
  EXPECT_EQ(shown, 2);
  targets.targetFilter()->setText("CARDIAC");
  EXPECT_FALSE(targets.targetList()->item(3)->isHidden());
  EXPECT_TRUE(targets.targetList()->item(2)->isHidden());
  targets.targetList()->item(0)->setCheckState(Qt::Checked);
  ASSERT_EQ(changed.count(), 1);
  EXPECT_EQ(changed.at(0).at(0).toStringList(), (QStringList{ "Model_1_left_femur", "skull" }));
  // The document's targets win again at the next setTargets.
  targets.setTargets(model, {});
  EXPECT_TRUE(targets.checkedTargets().isEmpty());
  EXPECT_EQ(changed.count(), 1);
}

TEST(SavedViewsWidget, SaveAndShowAreRequests)
{
  qCwSavedViewsWidget views;
  views.setViews({ "front", "side" });
  ASSERT_EQ(views.viewList()->count(), 2);
  QSignalSpy save(&views, &qCwSavedViewsWidget::saveViewRequested);
  QSignalSpy show(&views, &qCwSavedViewsWidget::viewActivated);
  views.viewNameEdit()->setText("top");
  QTest::mouseClick(views.saveViewButton(), Qt::LeftButton);
  ASSERT_EQ(save.count(), 1);
  EXPECT_EQ(save.at(0).at(0).toString().toStdString(), "top");
  EXPECT_EQ(views.viewNameEdit()->text().toStdString(), "top") << "cleared only when saved";
  emit views.viewList()->itemDoubleClicked(views.viewList()->item(1));
  ASSERT_EQ(show.count(), 1);
  EXPECT_EQ(show.at(0).at(0).toInt(), 1);
}

TEST(SearchResultGrid, RowsInRankOrderAndTheirRankOut)
{
  // A thumbnail of its own: a 12x9 image file.
  const QString thumb = QString::fromStdString(cwtest::GuiOutputDir() + "/widgets-thumb.png");
  std::filesystem::create_directories(cwtest::GuiOutputDir());
  QImage image(12, 9, QImage::Format_RGB888);
  image.fill(Qt::blue);
  ASSERT_TRUE(image.save(thumb));
  qCwSearchResultGrid grid;
  EXPECT_EQ(grid.objectName().toStdString(), "searchResults");
  EXPECT_EQ(grid.currentResult(), -1);
  QSignalSpy current(&grid, &qCwSearchResultGrid::currentResultChanged);
  QSignalSpy activated(&grid, &qCwSearchResultGrid::resultActivated);
  grid.setResults({ { "/db/DeskLamp.glb", thumb, 0.25 }, { "/db/chair.v2.obj", "", 0.5 } });
  ASSERT_EQ(grid.count(), 2);
  EXPECT_EQ(grid.item(0)->text().toStdString(), "DeskLamp");
  EXPECT_EQ(grid.item(1)->text().toStdString(), "chair.v2") << "the complete base name";
  EXPECT_FALSE(grid.item(0)->icon().isNull());
  EXPECT_TRUE(grid.item(1)->icon().isNull());
  EXPECT_TRUE(grid.item(1)->toolTip().contains("/db/chair.v2.obj"));
  EXPECT_TRUE(grid.item(1)->toolTip().contains("0.5"));
  grid.setCurrentRow(1);
  EXPECT_EQ(grid.currentResult(), 1);
  ASSERT_GE(current.count(), 1);
  EXPECT_EQ(current.last().at(0).toInt(), 1);
  emit grid.itemDoubleClicked(grid.item(0));
  ASSERT_EQ(activated.count(), 1);
  EXPECT_EQ(activated.at(0).at(0).toInt(), 0);
  grid.setResults({});
  EXPECT_EQ(grid.count(), 0);
  EXPECT_EQ(grid.currentResult(), -1);
  EXPECT_EQ(current.last().at(0).toInt(), -1) << "no current row any more";
}

TEST(RecentFiles, NewestFirstOnceAndAtMostEight)
{
  QMenu menu;
  qCwRecentFiles recent(&menu);
  EXPECT_TRUE(recent.files().isEmpty());
  EXPECT_FALSE(menu.isEnabled());
  for (int k = 0; k < 10; ++k)
  {
    recent.add(QString("/models/m%1.glb").arg(k));
  }
  recent.add("/models/m5.glb");
  const QStringList files = recent.files();
  ASSERT_EQ(files.size(), qCwRecentFiles::MaxFiles);
  EXPECT_EQ(files.front().toStdString(), "/models/m5.glb");
  EXPECT_EQ(files.count("/models/m5.glb"), 1);
  EXPECT_EQ(files.at(1).toStdString(), "/models/m9.glb");
  EXPECT_FALSE(files.contains("/models/m1.glb")) << "the oldest went";
  ASSERT_EQ(menu.actions().size(), qCwRecentFiles::MaxFiles);
  EXPECT_EQ(menu.actions().front()->text().toStdString(), "m5.glb");
  EXPECT_EQ(menu.actions().front()->toolTip().toStdString(), "/models/m5.glb");
  // Remembered: another menu reads the same list; choosing an entry asks to open it.
  QMenu other;
  qCwRecentFiles again(&other);
  EXPECT_EQ(again.files(), files);
  QSignalSpy open(&again, &qCwRecentFiles::openRequested);
  other.actions().at(1)->trigger();
  ASSERT_EQ(open.count(), 1);
  EXPECT_EQ(open.at(0).at(0).toString().toStdString(), "/models/m9.glb");
}

CW_GUI_TEST_MAIN("test_widgets", "WidgetsGuiTest", "gui-widgets")
