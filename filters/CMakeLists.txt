# filters/: one folder per capability (Li 2007: rigging, cutting, occlusion, inset;
# Funkhouser 2004: scissors, shape_search, alignment, attach). Each holds VTK-free kernels and
# their vtkCw* filters; none links Qt or a rendering module. smoothing: issue 18.
foreach(capability rigging cutting occlusion inset scissors shape_search alignment attach
    smoothing)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${capability}/CMakeLists.txt)
    add_subdirectory(${capability})
  endif()
endforeach()
