# filters/smoothing: windowed-sinc smoothing of segmentation-derived parts on load (issue 18),
# as 3D Slicer's model maker does. Links no Qt and no rendering module.
add_library(cwsmoothing cwSmoothModel.cxx vtkCwSmoothModelFilter.cxx)
generate_export_header(cwsmoothing BASE_NAME cwsmoothing
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwsmoothing_export.h)
target_include_directories(cwsmoothing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwsmoothing
  PUBLIC
    cwio VTK::CommonCore VTK::CommonDataModel
  PRIVATE
    VTK::FiltersCore)
