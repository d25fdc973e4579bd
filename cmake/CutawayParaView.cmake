# CUTAWAY_PARAVIEW (issue 20 item 3): the ParaView plugin, paraview/. ParaView carries its own
# VTK, which one CMake project cannot find next to the system VTK this project is built on, so
# the plugin is a CMake project of its own, built here as an ExternalProject into
# ${CMAKE_BINARY_DIR}/paraview (its own cache; the same sources compiled a second time against
# ParaView's VTK). This file adds that build (part of `all`), the test `paraview_plugin`
# (label paraview: the plugin project's ctest, pvbatch) and, through cmake/CutawayInstall.cmake,
# the plugin's package (cutaway-paraview). Off by default (its build costs what
# paraview/README.md says); `./dev paraview` turns it on. Debian 12 cannot install
# python3-paraview next to python3-vtk9 (below): it is unpacked into a private prefix instead.
option(CUTAWAY_PARAVIEW "Build the ParaView plugin (paraview/; Debian's paraview-dev)" OFF)
if(NOT CUTAWAY_PARAVIEW)
  return()
endif()
if(CUTAWAY_SANITIZE OR CUTAWAY_FUZZ)
  message(STATUS "CUTAWAY_PARAVIEW: not built in the sanitizer or fuzz builds")
  set(CUTAWAY_PARAVIEW OFF)
  return()
endif()
find_file(CUTAWAY_PARAVIEW_PLUGIN_CMAKE ParaViewPlugin.cmake
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake PATH_SUFFIXES paraview-5.11 NO_DEFAULT_PATH)
find_program(CUTAWAY_PVBATCH pvbatch)
if(NOT CUTAWAY_PVBATCH OR NOT CUTAWAY_PARAVIEW_PLUGIN_CMAKE)
  message(FATAL_ERROR "CUTAWAY_PARAVIEW needs ParaView 5.11's development files and pvbatch "
    "(Debian: apt-get install --no-install-recommends paraview-dev; python3-paraview is "
    "downloaded, not installed, where python3-vtk9 is: paraview/private-root.sh)")
endif()

# This project needs python3-vtk9 (libvtk9-dev depends on it), and Debian's python3-paraview
# conflicts with it (both ship /usr/lib/python3/dist-packages/vtkmodules). Where it is not
# installed, paraview/private-root.sh unpacks its .deb (apt's cache or apt-get download; the
# installed paraview's version exactly) into ${CMAKE_BINARY_DIR}/paraview-root, a private
# ParaView prefix (its Python files, a copy of paraview-dev's CMake config, links to /usr's
# files); the plugin project is configured with that prefix's ParaView_DIR, and its test and
# package_deb run pvbatch / pvpython with that prefix's dist-packages first on PYTHONPATH.
set(CUTAWAY_PARAVIEW_ROOT "")
set(CUTAWAY_PARAVIEW_PYTHONPATH "")
set(_cw_pv_dir_arg)
if(NOT EXISTS /usr/lib/python3/dist-packages/paraview/simple.py)
  set(CUTAWAY_PARAVIEW_ROOT ${CMAKE_BINARY_DIR}/paraview-root)
  execute_process(COMMAND dpkg-query -W -f=\${Version} paraview
    OUTPUT_VARIABLE _cw_pv_version OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_cw_pv_stamp ${CUTAWAY_PARAVIEW_ROOT}.version)
  set(_cw_pv_made "")
  if(EXISTS ${_cw_pv_stamp})
    file(READ ${_cw_pv_stamp} _cw_pv_made)
  endif()
  if(NOT _cw_pv_made STREQUAL "${_cw_pv_version}" OR _cw_pv_version STREQUAL "")
    message(STATUS "CUTAWAY_PARAVIEW: python3-paraview is not installed (python3-vtk9 is): "
      "unpacking it into ${CUTAWAY_PARAVIEW_ROOT}")
    file(REMOVE ${_cw_pv_stamp})
    execute_process(COMMAND ${PROJECT_SOURCE_DIR}/paraview/private-root.sh ${CUTAWAY_PARAVIEW_ROOT}
      RESULT_VARIABLE _cw_pv_result)
    if(NOT _cw_pv_result EQUAL 0)
      message(FATAL_ERROR "CUTAWAY_PARAVIEW: paraview/private-root.sh failed (above)")
    endif()
    file(WRITE ${_cw_pv_stamp} "${_cw_pv_version}")
  endif()
  set(_cw_pv_dir_arg
    -DParaView_DIR:PATH=${CUTAWAY_PARAVIEW_ROOT}/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11)
  set(CUTAWAY_PARAVIEW_PYTHONPATH ${CUTAWAY_PARAVIEW_ROOT}/usr/lib/python3/dist-packages)
endif()

include(ExternalProject)
set(CUTAWAY_PARAVIEW_BINARY_DIR ${CMAKE_BINARY_DIR}/paraview)
set(_cw_pv_args -DCMAKE_BUILD_TYPE:STRING=${CMAKE_BUILD_TYPE}
  -DCMAKE_C_COMPILER:FILEPATH=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER:FILEPATH=${CMAKE_CXX_COMPILER}
  ${_cw_pv_dir_arg})
foreach(_cw_var CMAKE_C_COMPILER_LAUNCHER CMAKE_CXX_COMPILER_LAUNCHER)
  if(${_cw_var})
    list(APPEND _cw_pv_args -D${_cw_var}:STRING=${${_cw_var}})
  endif()
endforeach()
ExternalProject_Add(cutaway_paraview
  SOURCE_DIR ${PROJECT_SOURCE_DIR}/paraview
  BINARY_DIR ${CUTAWAY_PARAVIEW_BINARY_DIR}
  CMAKE_GENERATOR ${CMAKE_GENERATOR}
  CMAKE_CACHE_ARGS ${_cw_pv_args}
  BUILD_ALWAYS ON # its sources are this tree's: let its own build decide what is out of date
  INSTALL_COMMAND ""
  USES_TERMINAL_CONFIGURE ON
  USES_TERMINAL_BUILD ON)

if(CUTAWAY_BUILD_TESTS)
  # The plugin's own test (paraview/tests: the knee sample read, rigged, cut, exposed and
  # rendered in pvbatch against a baseline), run through the plugin project's ctest so that
  # it is defined once.
  enable_testing()
  add_test(NAME paraview_plugin
    COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${CUTAWAY_PARAVIEW_BINARY_DIR} --output-on-failure
      -L paraview --no-tests=error)
  set_tests_properties(paraview_plugin PROPERTIES LABELS paraview TIMEOUT 600)
endif()
