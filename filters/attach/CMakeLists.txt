# filters/attach: part attachment (Funkhouser et al. 2004, section 6.2): boundary contours,
# closest pair, 10% orientation test, greedy correspondence, fillet, blending near the seam
# (cw::JoinParts) and its VTK adaptor vtkCwJoinParts. Links no Qt and no rendering module.
cw_add_library(cwattach
  SOURCES
    cwJoinParts.cxx
    vtkCwJoinParts.cxx
  PUBLIC
    cwscissors VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    VTK::FiltersCore
)
