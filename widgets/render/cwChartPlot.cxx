#include "cwChartPlot.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <stdexcept>

namespace cw
{
namespace
{
// Ticks every 0.1 (the grid), labelled at 0, 0.5 and 1.
void SetUpAxis(vtkAxis* axis, const std::string& title, const std::array<std::string, 3>& labels)
{
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(0.0, 1.0);
  axis->SetTitle(title);
  axis->GetTitleProperties()->SetFontSize(16);
  axis->GetTitleProperties()->BoldOn();
  axis->GetLabelProperties()->SetFontSize(14);
  vtkNew<vtkDoubleArray> positions;
  vtkNew<vtkStringArray> names;
  for (int i = 0; i <= 10; ++i)
  {
    positions->InsertNextValue(i / 10.0);
    names->InsertNextValue(i % 5 == 0 ? labels[i / 5] : std::string());
  }
  axis->SetCustomTickPositions(positions, names);
  axis->SetGridVisible(true);
  axis->GetGridPen()->SetColor(215, 215, 215, 255);
}
}

vtkSmartPointer<vtkImageData> RenderCurvePlot(
  const std::vector<PlotCurve>& curves, const PlotAxes& axes, int width, int height)
{
  width = std::max(200, width);
  height = std::max(150, height);
  vtkNew<vtkContextView> view;
  vtkRenderWindow* window = view->GetRenderWindow();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  SetUpAxis(chart->GetAxis(vtkAxis::BOTTOM), axes.XTitle, axes.XTicks);
  SetUpAxis(chart->GetAxis(vtkAxis::LEFT), axes.YTitle, axes.YTicks);
  for (const PlotCurve& curve : curves)
  {
    if (curve.X.size() != curve.Y.size())
    {
      throw std::runtime_error("plot curve '" + curve.Name +
        "': " + std::to_string(curve.X.size()) + " x values but " + std::to_string(curve.Y.size()) +
        " y values");
    }
    vtkNew<vtkTable> table;
    vtkNew<vtkDoubleArray> x, y;
    x->SetName("x");
    y->SetName(curve.Name.empty() ? " " : curve.Name.c_str()); // the legend shows the y name
    for (size_t i = 0; i < curve.X.size(); ++i)
    {
      if (!(curve.X[i] >= 0.0 && curve.X[i] <= 1.0 && curve.Y[i] >= 0.0 && curve.Y[i] <= 1.0))
      {
        throw std::runtime_error(
          "plot curve '" + curve.Name + "': point " + std::to_string(i) + " leaves [0, 1]");
      }
      x->InsertNextValue(curve.X[i]);
      y->InsertNextValue(curve.Y[i]);
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(curve.Color[0], curve.Color[1], curve.Color[2], 255);
    line->SetWidth(3.0);
  }
  chart->SetShowLegend(!curves.empty());
  vtkChartLegend* legend = chart->GetLegend();
  legend->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  legend->SetVerticalAlignment(axes.LegendAtBottom ? vtkChartLegend::BOTTOM : vtkChartLegend::TOP);
  legend->SetLabelSize(14);

  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

} // namespace cw
