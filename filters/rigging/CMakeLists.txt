# filters/rigging: per-part mappings (Li et al. 2007, sections 5.1 and 6): box frames (hull
# PCA), skeletal curves of long tubes (Verroust-Lazarus) with frames, cylinder fits of short
# tubes, automatic part typing; the VTK adaptors vtkCwTubeAxisFilter, vtkCwRigFilter (model -> rig)
# and cw::RigModel.
# Links no Qt and no rendering module.
find_package(CGAL REQUIRED)

cw_add_library(cwrigging
  SOURCES
    cwBoxMapping.cxx
    cwCylinderFit.cxx
    cwPartRigging.cxx
    cwPartTyping.cxx
    cwRiggingMesh.cxx
    cwRigModel.cxx
    cwSkeletalCurve.cxx
    vtkCwTubeAxisFilter.cxx
    vtkCwRigFilter.cxx
  PUBLIC
    cwio Eigen3::Eigen VTK::CommonCore VTK::CommonDataModel
    VTK::CommonExecutionModel
  PRIVATE
    CGAL::CGAL
)
