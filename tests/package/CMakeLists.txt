# tests/package: the installed tree and the .deb (issue 20 item 4), label `package`.
#   package_downstream  cmake --install into a temporary prefix, tests/downstream built against
#                       it with find_package(Cutaway), its cut part's volume checked
#   package_deb         cpack's cutaway_<version>_<arch>.deb unpacked (dpkg-deb -x) into a
#                       temporary root; its cutaway, cutaway-studio and Python module run there
# ./dev package runs both, and so does ./dev test (~15 s together; CUTAWAY_SKIP_PACKAGE=1
# leaves them out). package_deb packages what the build made: run it after a build.
# Not in the sanitizer build (an instrumented library does not link into a plain program).
add_test(NAME package_downstream
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CUTAWAY_TESTS_DIR}/downstream
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream.cmake)
# With CUTAWAY_PARAVIEW, package_deb also checks the second package, cutaway-paraview (the
# plugin loaded in pvpython from the unpacked root).
set(_cw_package_paraview)
if(CUTAWAY_PARAVIEW)
  set(_cw_package_paraview paraview)
endif()
add_test(NAME package_deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_VERSION}
    ${CMAKE_CURRENT_BINARY_DIR}/deb ${_cw_package_paraview})
set_tests_properties(package_downstream package_deb PROPERTIES LABELS package TIMEOUT 600)
if(CUTAWAY_PARAVIEW_ROOT)
  # python3-paraview unpacked, not installed (cmake/CutawayParaView.cmake): its pvpython, with
  # its dist-packages first (python3-vtk9's vtkmodules is /usr's).
  set_tests_properties(package_deb PROPERTIES ENVIRONMENT
    "CUTAWAY_PVPYTHON=${CUTAWAY_PARAVIEW_ROOT}/usr/bin/pvpython;CUTAWAY_PARAVIEW_PYTHONPATH=${CUTAWAY_PARAVIEW_PYTHONPATH}")
endif()
