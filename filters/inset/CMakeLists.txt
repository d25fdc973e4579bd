# filters/inset: inset constraints, their two-way propagation and the automatic cutaway (Li et
# al. 2007, sections 5.3, 7.1, 7.2), solved on view rays; the exact cut model with cut-loose
# components removed; vtkCwInsetSolver. Links no Qt and no rendering module.
find_package(CGAL REQUIRED)
cw_add_library(cwinset
  SOURCES
    cwAutomaticWindow.cxx
    cwCutawayModel.cxx
    cwInsetSolver.cxx
    cwPartMapping.cxx
    cwViewRays.cxx
    vtkCwInsetSolver.cxx
  PUBLIC
    cwocclusion cwcutting cwrigging cwio
    Eigen3::Eigen VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  PRIVATE
    VTK::FiltersCore CGAL::CGAL
)
