# filters/smoothing: windowed-sinc smoothing of segmentation-derived parts on load (issue 18),
# as 3D Slicer's model maker does. Links no Qt and no rendering module.
cw_add_library(cwsmoothing
  SOURCES
    cwSmoothModel.cxx
    vtkCwSmoothModelFilter.cxx
  PUBLIC
    cwio VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    VTK::FiltersCore
)
