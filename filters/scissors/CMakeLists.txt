# filters/scissors: intelligent scissors (Funkhouser et al. 2004, section 4): the VTK-free
# kernel cw::IntelligentScissors (edge costs, caps, least-cost closed contour, over-draw,
# laser, split into parts) on cw::ScissorGraph and cw::StrokeView (projection, software depth
# buffer), and its VTK adaptor vtkCwScissorCut. Links no Qt and no rendering module.
find_package(Threads REQUIRED)

cw_add_library(cwscissors
  SOURCES
    cwIntelligentScissors.cxx
    cwScissorGraph.cxx
    cwStrokeFaces.cxx
    cwStrokeView.cxx
    vtkCwScissorCut.cxx
  PUBLIC
    cwio VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    Threads::Threads
)
