# filters/inset: inset constraints, their two-way propagation and the automatic cutaway (Li et
# al. 2007, sections 5.3, 7.1, 7.2), solved on view rays; the exact cut model with cut-loose
# components removed; vtkCwInsetSolver. Links no Qt and no rendering module.
find_package(CGAL REQUIRED)
add_library(cwinset
  cwAutomaticWindow.cxx
  cwCutawayModel.cxx
  cwInsetSolver.cxx
  cwPartMapping.cxx
  cwViewRays.cxx
  vtkCwInsetSolver.cxx
  )
generate_export_header(cwinset BASE_NAME cwinset
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwinset_export.h)
target_include_directories(cwinset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwinset
  PUBLIC
    cwocclusion cwcutting cwrigging cwio Eigen3::Eigen
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    VTK::FiltersCore CGAL::CGAL)
