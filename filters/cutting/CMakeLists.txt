# filters/cutting: cutting volumes and capped cuts (Li et al. 2007, sections 5.1, 7.1): the
# VTK-free kernels cw::CuttingVolume (box, transverse tube, wedge volumes from a part's mapping
# and a normalized parameter range; freeform windows; bevel), cw::CutPart (exact: CGAL
# corefinement, generalized winding numbers for open parts) and cw::InteractiveCutter (convex
# clipping, fast winding numbers), their VTK adaptors vtkCwCutFilter and vtkCwWindowCutVolume,
# and cw::CutModel. Links no Qt and no rendering module.
find_package(CGAL REQUIRED)

cw_add_library(cwcutting
  SOURCES
    cwCut.cxx
    cwBevel.cxx
    cwCappedCut.cxx
    cwCutModel.cxx
    cwCuttingVolume.cxx
    cwCuttingVolumeData.cxx
    cwFastWindingNumber.cxx
    cwFourSidedWindow.cxx
    cwInteractiveCut.cxx
    cwPartCuttingVolume.cxx
    cwRigWindow.cxx
    cwSurfaceWindow.cxx
    cwWindowCut.cxx
    cwWindowSketch.cxx
    vtkCwCutFilter.cxx
    vtkCwCutModelFilter.cxx
    vtkCwCuttingVolumeSource.cxx
    vtkCwWindowCutVolume.cxx
  PUBLIC
    cwrigging cwio Eigen3::Eigen VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    cwscissors CGAL::CGAL nlohmann_json::nlohmann_json
)
# The exact geodesics (CGAL::Surface_mesh_shortest_path, surface and four-sided windows, window
# sketching) without CGAL's debug assertions in every build type: on an inexact kernel (Epick)
# its cone-expansion checks (t within [0, 1] +- 1e-5, function_objects.h) trip on rounding and
# throw in Debug, where CGAL's own code goes on past them (the failing intersection is handled
# just below each check). Release builds never had them (NDEBUG); the sanitizer build now
# computes what users get.
set_source_files_properties(cwSurfaceWindow.cxx cwFourSidedWindow.cxx cwWindowSketch.cxx
  PROPERTIES COMPILE_DEFINITIONS CGAL_NDEBUG)
# The sanitizer build (`./dev test`'s ASan + UBSan stage): cwBevel.cxx and cwCut.cxx are mostly
# CGAL's corefinement on exact constructions, instantiated; UBSan's instrumentation of those
# templates nearly doubles their compile time (measured -O1 -g1, one core: cwBevel 77 s plain,
# 141 s with ASan, 257 s with ASan + UBSan; cwCut 58 s with ASan, 96 s with both), the longest
# pole of CI's sanitizer build. ASan stays on for them; UBSan checks every other file.
if(CUTAWAY_SANITIZE)
  set_source_files_properties(cwBevel.cxx cwCut.cxx PROPERTIES COMPILE_OPTIONS -fno-sanitize=undefined)
endif()
