# app/pipeline: the filter registry and the runner of pipeline files (io/cwPipeline.h), shared
# by the studio's pipeline browser and `cutaway pipeline run`. No Qt.
add_library(cwpipeline cwFilterRegistry.cxx cwPipelineView.cxx)
generate_export_header(cwpipeline BASE_NAME cwpipeline
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwpipeline_export.h)
target_include_directories(cwpipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwpipeline
  PUBLIC cwio cwrender cwcutting VTK::CommonCore VTK::CommonDataModel
  PRIVATE cwinset VTK::FiltersCore VTK::FiltersGeneral VTK::CommonExecutionModel)
