# Installing and packaging Cutaway (issue 20 item 4), included at the end of the top
# CMakeLists.txt:
#
#   cmake --install build --prefix /opt/cutaway        a prefix with everything below
#   ./dev package                                       build/cutaway_<version>_amd64.deb
#
# Components: `runtime` (the CLI, the studio and its desktop entry, the shared libraries when
# CUTAWAY_SHARED_LIBS is on), `python` (the cutaway package, python/), `data` (the knee sample),
# `development` (headers, static libraries or namelinks, the CMake package config). The .deb
# holds all but `development`; `cmake --install` installs all four.
#
# Layout under the prefix (PREFIX/bin, ...; CMAKE_INSTALL_LIBDIR is GNUInstallDirs'):
#   bin/cutaway, bin/cutaway-studio
#   share/applications/cutaway-studio.desktop
#   lib/python3/dist-packages/cutaway/           the module (python3's path on Debian)
#   share/cutaway/knee-sample/                    the bundled sample (resources/knee-sample)
#   share/doc/cutaway/copyright                   COPYING
#   include/cutaway/, <libdir>/libcw*.{a,so*}, <libdir>/cmake/Cutaway/   development
#   lib/<arch>/paraview-5.11/plugins/CutawayParaView/CutawayParaView.so    paraview
#
# With CUTAWAY_PARAVIEW (cmake/CutawayParaView.cmake) the `paraview` component is the plugin,
# in ParaView's own plugin folder (Debian's layout), and cpack makes a second package,
# cutaway-paraview_<version>_<arch>.deb: the plugin links ParaView's libraries, so its
# package depends on paraview (440 MB installed), which the cutaway package must not.
include_guard(GLOBAL)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS cutaway cutaway-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/resources/cutaway-studio.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/COPYING DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/cutaway
  RENAME copyright COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/knee-sample
  DESTINATION ${CMAKE_INSTALL_DATADIR}/cutaway COMPONENT data)
if(TARGET cutawayFiltersPython AND CUTAWAY_SHARED_LIBS)
  # lib/python3/dist-packages/cutaway/ -> the prefix's libdir.
  set_target_properties(cutawayFiltersPython PROPERTIES
    INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}")
endif()

# The package config: find_package(Cutaway) gives Cutaway::cwio, Cutaway::cwcutting, ... (the
# targets of cw_install_library), with the dependencies their link interfaces name.
set(_cw_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Cutaway)
install(EXPORT CutawayTargets NAMESPACE Cutaway:: FILE CutawayTargets.cmake
  DESTINATION ${_cw_cmake_dir} COMPONENT development)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/CutawayConfig.cmake.in
  ${PROJECT_BINARY_DIR}/CutawayConfig.cmake INSTALL_DESTINATION ${_cw_cmake_dir})
# 0.x: a minor release may break the API, as the soname says.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/CutawayConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/CutawayConfig.cmake
  ${PROJECT_BINARY_DIR}/CutawayConfigVersion.cmake
  DESTINATION ${_cw_cmake_dir} COMPONENT development)

if(CUTAWAY_PARAVIEW)
  # The plugin's path and folder are known once its own project has configured: it writes them
  # to plugin-location.txt (its .so, then its folder under ParaView's prefix).
  install(CODE "
    file(STRINGS \"${CUTAWAY_PARAVIEW_BINARY_DIR}/plugin-location.txt\" _cw_pv)
    list(GET _cw_pv 0 _cw_pv_plugin)
    list(GET _cw_pv 2 _cw_pv_dir)
    file(INSTALL \${_cw_pv_plugin} DESTINATION \${CMAKE_INSTALL_PREFIX}/\${_cw_pv_dir})"
    COMPONENT paraview)
endif()

# CPack: one Debian package of the runtime, python and data components (and with
# CUTAWAY_PARAVIEW a second one of the plugin).
set(CPACK_PACKAGE_NAME cutaway)
set(CPACK_PACKAGE_VENDOR "Cutaway")
set(CPACK_PACKAGE_CONTACT "Cutaway developers <cutaway@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Interactive cutaway illustrations and modeling by example on VTK")
set(CPACK_PACKAGE_DESCRIPTION "Cutaway rigs, cuts and exposes the parts of 3D models \
(Li et al. 2007) and builds models from parts of others (Funkhouser et al. 2004). \
The package holds the cutaway command line, the Cutaway Studio, the cutaway Python \
module for python3-vtk9 and a sample knee model.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/COPYING)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL runtime data)
if(CUTAWAY_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # cutaway_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON) # dpkg-shlibdeps (dpkg-dev): the libraries' packages
# The Python module imports vtkmodules at run time: no library names it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-vtk9")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://localhost/cutaway")
if(CUTAWAY_PARAVIEW)
  # Two packages, one per group: cutaway (as above) and cutaway-paraview (the plugin). The
  # per-group variables take over from the package-wide ones.
  set(CPACK_COMPONENTS_GROUPING ONE_PER_GROUP)
  list(APPEND CPACK_COMPONENTS_ALL paraview)
  foreach(_cw_component IN LISTS CPACK_COMPONENTS_ALL)
    string(TOUPPER ${_cw_component} _cw_upper)
    set(CPACK_COMPONENT_${_cw_upper}_GROUP main)
  endforeach()
  set(CPACK_COMPONENT_PARAVIEW_GROUP paraview)
  set(CPACK_DEBIAN_MAIN_PACKAGE_NAME cutaway)
  set(CPACK_DEBIAN_MAIN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_MAIN_PACKAGE_DEPENDS "${CPACK_DEBIAN_PACKAGE_DEPENDS}")
  set(CPACK_DEBIAN_PARAVIEW_PACKAGE_NAME cutaway-paraview)
  set(CPACK_DEBIAN_PARAVIEW_FILE_NAME DEB-DEFAULT)
  # pvpython and pvbatch load it; paraview's libraries come from dpkg-shlibdeps.
  set(CPACK_DEBIAN_PARAVIEW_PACKAGE_DEPENDS "python3-paraview")
  set(CPACK_DEBIAN_PARAVIEW_DESCRIPTION "The Cutaway filters in ParaView
 The Cutaway ParaView plugin: the cut, cutting volume, rig, smoothing, scissors, SSD
 descriptor, alignment, join, view selection and expose filters and the model reader in
 ParaView's menus and in pvpython / pvbatch (LoadPlugin).")
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "")
endif()
include(CPack)
