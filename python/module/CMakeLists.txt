# python/module: the VTK module Cutaway::Filters (vtk.module). Its wrapped headers are the
# vtkCw filter headers of filters/*; its library is a static one holding vtkCwVersion and
# linking the filter libraries, so the Python extension built from it (python/CMakeLists.txt)
# holds the filters' code. The cw:: kernels are not wrapped: only the headers listed here are.
# The ParaView plugin (paraview/, issue 20 item 3) builds this same module against ParaView's
# VTK, wrapped for ParaView's client-server layer: paths are relative to this file, not to the
# project that includes it.
get_filename_component(_cw_root ${CMAKE_CURRENT_LIST_DIR}/../.. ABSOLUTE)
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
list(TRANSFORM _cw_filter_headers PREPEND ${_cw_root}/filters/)
list(APPEND _cw_filter_headers ${_cw_root}/io/vtkCwModelReader.h)
# The expose session's filters (app/engine's cwexpose): model + rig + targets -> ranked views /
# the cut model, and their base vtkCwExposeInputsAlgorithm (targets, rig, size, last error). They
# link widgets/render (ID renders), hence VTK::RenderingCore in vtk.module.
list(APPEND _cw_filter_headers ${_cw_root}/app/engine/vtkCwExposeInputsAlgorithm.h
  ${_cw_root}/app/engine/vtkCwExposeFilter.h
  ${_cw_root}/app/engine/vtkCwViewSelectionFilter.h)

vtk_module_add_module(Cutaway::Filters FORCE_STATIC
  CLASSES vtkCwVersion
  HEADERS ${_cw_filter_headers})
vtk_module_definitions(Cutaway::Filters PRIVATE CUTAWAY_VERSION="${PROJECT_VERSION}")
vtk_module_link(Cutaway::Filters
  PUBLIC cwalignment cwattach cwcutting cwinset cwrigging cwscissors cwshapesearch cwsmoothing cwio
  cwexpose)
