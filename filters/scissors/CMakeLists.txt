# filters/scissors: intelligent scissors (Funkhouser et al. 2004, section 4): the VTK-free
# kernel cw::IntelligentScissors (edge costs, caps, least-cost closed contour, over-draw,
# laser, split into parts) on cw::ScissorGraph and cw::StrokeView (projection, software depth
# buffer), and its VTK adaptor vtkCwScissorCut. Links no Qt and no rendering module.
find_package(Threads REQUIRED)

add_library(cwscissors
  cwIntelligentScissors.cxx
  cwScissorGraph.cxx
  cwStrokeFaces.cxx
  cwStrokeView.cxx
  vtkCwScissorCut.cxx
  )
generate_export_header(cwscissors BASE_NAME cwscissors
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwscissors_export.h)
target_include_directories(cwscissors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwscissors
  PUBLIC
    cwio
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    Threads::Threads)
