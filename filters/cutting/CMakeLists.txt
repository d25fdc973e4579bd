# filters/cutting: cutting volumes and capped cuts (Li et al. 2007, sections 5.1, 7.1): the
# VTK-free kernels cw::CuttingVolume (box, transverse tube, wedge volumes from a part's mapping
# and a normalized parameter range; freeform windows; bevel), cw::CutPart (exact: CGAL
# corefinement, generalized winding numbers for open parts) and cw::InteractiveCutter (convex
# clipping, fast winding numbers), their VTK adaptors vtkCwCutFilter and vtkCwWindowCutVolume,
# and cw::CutModel. Links no Qt and no rendering module.
find_package(CGAL REQUIRED)

add_library(cwcutting
  cwCut.cxx
  cwBevel.cxx
  cwCutModel.cxx
  cwCuttingVolume.cxx
  cwCuttingVolumeData.cxx
  cwFastWindingNumber.cxx
  cwFourSidedWindow.cxx
  cwInteractiveCut.cxx
  cwRigWindow.cxx
  cwSurfaceWindow.cxx
  cwWindowCut.cxx
  cwWindowSketch.cxx
  vtkCwCutFilter.cxx
  vtkCwWindowCutVolume.cxx
  )
generate_export_header(cwcutting BASE_NAME cwcutting
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwcutting_export.h)
target_include_directories(cwcutting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwcutting
  PUBLIC
    cwrigging cwio Eigen3::Eigen
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    cwscissors CGAL::CGAL)
