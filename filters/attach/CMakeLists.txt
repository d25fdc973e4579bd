# filters/attach: part attachment (Funkhouser et al. 2004, section 6.2): boundary contours,
# closest pair, 10% orientation test, greedy correspondence, fillet, blending near the seam
# (cw::JoinParts) and its VTK adaptor vtkCwJoinParts. Links no Qt and no rendering module.
add_library(cwattach
  cwJoinParts.cxx
  vtkCwJoinParts.cxx
  )
generate_export_header(cwattach BASE_NAME cwattach
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwattach_export.h)
target_include_directories(cwattach PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwattach
  PUBLIC
    cwscissors
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    VTK::FiltersCore)
