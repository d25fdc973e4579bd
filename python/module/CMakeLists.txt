# python/module: the VTK module Cutaway::Filters (vtk.module). Its wrapped headers are the
# vtkCw filter headers of filters/*; its library is a static one holding vtkCwVersion and
# linking the filter libraries, so the Python extension built from it (python/CMakeLists.txt)
# holds the filters' code. The cw:: kernels are not wrapped: only the headers listed here are.
set(_cw_filter_headers
  alignment/vtkCwOptimalAligner.h
  attach/vtkCwJoinParts.h
  cutting/vtkCwCutFilter.h
  cutting/vtkCwCutModelFilter.h
  cutting/vtkCwCuttingVolumeSource.h
  cutting/vtkCwWindowCutVolume.h
  inset/vtkCwInsetSolver.h
  rigging/vtkCwRigFilter.h
  rigging/vtkCwTubeAxisFilter.h
  scissors/vtkCwScissorCut.h
  shape_search/vtkCwSsdDescriptor.h
  smoothing/vtkCwSmoothModelFilter.h)
list(TRANSFORM _cw_filter_headers PREPEND ${PROJECT_SOURCE_DIR}/filters/)
list(APPEND _cw_filter_headers ${PROJECT_SOURCE_DIR}/io/vtkCwModelReader.h)
# The expose session's filters (app/engine's cwexpose): model + rig + targets -> ranked views /
# the cut model, and their base vtkCwExposeInputsAlgorithm (targets, rig, size, last error). They
# link widgets/render (ID renders), hence VTK::RenderingCore in vtk.module.
list(APPEND _cw_filter_headers ${PROJECT_SOURCE_DIR}/app/engine/vtkCwExposeInputsAlgorithm.h
  ${PROJECT_SOURCE_DIR}/app/engine/vtkCwExposeFilter.h
  ${PROJECT_SOURCE_DIR}/app/engine/vtkCwViewSelectionFilter.h)

vtk_module_add_module(Cutaway::Filters FORCE_STATIC
  CLASSES vtkCwVersion
  HEADERS ${_cw_filter_headers})
vtk_module_definitions(Cutaway::Filters PRIVATE CUTAWAY_VERSION="${PROJECT_VERSION}")
vtk_module_link(Cutaway::Filters
  PUBLIC cwalignment cwattach cwcutting cwinset cwrigging cwscissors cwshapesearch cwsmoothing cwio
  cwexpose)
