# filters/occlusion: visibility layers, the occlusion graph and view selection (Li et al. 2007,
# section 5.2). VTK-free kernel; the pixels come through cw::VisibilityMeasurement, which
# widgets/render implements with ID renders. Links no Qt and no rendering module.
add_library(cwocclusion
  cwFragmentBuffer.cxx
  cwModelFragments.cxx
  cwOcclusionGraph.cxx
  )
generate_export_header(cwocclusion BASE_NAME cwocclusion
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwocclusion_export.h)
target_include_directories(cwocclusion PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
find_package(Threads REQUIRED)
target_link_libraries(cwocclusion PUBLIC cwio VTK::CommonCore VTK::CommonDataModel PRIVATE Threads::Threads)
