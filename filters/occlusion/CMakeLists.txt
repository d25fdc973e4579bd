# filters/occlusion: visibility layers, the occlusion graph and view selection (Li et al. 2007,
# section 5.2). VTK-free kernel; the pixels come through cw::VisibilityMeasurement, which
# widgets/render implements with ID renders. Links no Qt and no rendering module.
find_package(Threads REQUIRED)
cw_add_library(cwocclusion
  SOURCES
    cwFragmentBuffer.cxx
    cwModelFragments.cxx
    cwOcclusionGraph.cxx
  PUBLIC
    cwio VTK::CommonCore VTK::CommonDataModel
  PRIVATE
    Threads::Threads
)
