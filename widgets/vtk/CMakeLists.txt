# widgets/vtk: VTK 3D interaction widgets, in widget + representation pairs (vtkBoxWidget2 /
# vtkBoxRepresentation's shape), and the Qt-free arithmetic they use (unit-tested without a
# display). No Qt: the studio adapts them (app/studio/qCwStudioCutTool).
find_package(VTK 9.1 REQUIRED COMPONENTS InteractionWidgets RenderingCore)
# INTERNAL: like widgets/render, rendering and interaction modules are not in the C++ package.
cw_add_library(cwvtkwidgets INTERNAL
  SOURCES
    cwCutDrag.cxx
    cwCutDragger.cxx
    vtkCwCutRepresentation.cxx
    vtkCwCutWidget.cxx
  PUBLIC
    cwinset cwio Eigen3::Eigen VTK::CommonCore VTK::CommonDataModel VTK::InteractionWidgets
    VTK::RenderingCore
)
