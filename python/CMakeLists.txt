# python/: the `cutaway` Python package (issue 20): the vtkCw filters wrapped by VTK's own
# Python wrapper (vtkWrapPython-9.1, Debian's python3-vtk9), importable from /usr/bin/python3
# next to Debian's vtk:
#
#   PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 -c "import cutaway"
#
# module/ is the VTK module Cutaway::Filters (vtk_module_scan / vtk_module_build); the
# extension lib/python3/dist-packages/cutaway/cutawayFilters.<SOABI>.so is
# vtk_module_wrap_python's; cutaway/__init__.py re-exports its classes. See README.md.
include(GNUInstallDirs) # the defaults vtk_module_build takes its other destinations from
set(_cw_python_destination lib/python3/dist-packages) # VTK_PYTHONPATH, where vtkmodules is

vtk_module_scan(
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/module/vtk.module
  REQUEST_MODULES Cutaway::Filters
  PROVIDES_MODULES _cw_modules
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${_cw_modules}
  PACKAGE Cutaway
  ENABLE_WRAPPING ON
  INSTALL_HEADERS OFF
  ARCHIVE_DESTINATION lib
  LIBRARY_DESTINATION lib
  RUNTIME_DESTINATION bin
  HEADERS_DESTINATION include/cutaway
  CMAKE_DESTINATION lib/cmake/cutaway
  HIERARCHY_DESTINATION lib/vtk/hierarchy/Cutaway
  LICENSE_DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/licenses/cutaway)

# A shared extension over a static module library is what is wanted here: the filters'
# code lives in the extension and is used from Python only (VTK itself stays Debian's shared
# libraries). BUILD_SHARED_LIBS ON in this directory only keeps vtk_module_wrap_python from
# warning that a static module library has no C++ SDK.
set(BUILD_SHARED_LIBS ON)
vtk_module_wrap_python(
  MODULES ${_cw_modules}
  TARGET Cutaway::Python
  PYTHON_PACKAGE cutaway
  MODULE_DESTINATION ${_cw_python_destination}
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF
  SOABI ${Python3_SOABI})

# The package's pure-Python part, next to the extension in the build tree.
set(_cw_package_dir ${CMAKE_BINARY_DIR}/${_cw_python_destination}/cutaway)
configure_file(cutaway/__init__.py.in ${_cw_package_dir}/__init__.py @ONLY)
install(FILES ${_cw_package_dir}/__init__.py DESTINATION ${_cw_python_destination}/cutaway
  COMPONENT python)

# The path tests and users put on PYTHONPATH.
set(CUTAWAY_PYTHONPATH ${CMAKE_BINARY_DIR}/${_cw_python_destination} PARENT_SCOPE)
