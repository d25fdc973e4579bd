# cw_add_library(): one call per capability library instead of the same add_library /
# export-header / include block in every folder (issue 19 item 6; VTK's vtk_module_add_module
# is the model).
#
#   cw_add_library(<name> [INTERNAL]
#     SOURCES <file>...          the library's .cxx files
#     [PUBLIC <target>...]       link interface (what its headers need)
#     [PRIVATE <target>...])     implementation-only links
#   INTERNAL: not in the C++ package (app/engine's cwexpose links widgets/render, which is not):
#   no headers, no export; only its shared object is installed when CUTAWAY_SHARED_LIBS is on.
#
# The library is built from its folder: <name>_export.h (generate_export_header, macro
# <NAME>_EXPORT) is generated in the folder's binary directory, and both the folder and that
# directory are public include directories. The code is position independent, so the same
# objects go into the executables and into the shared Python extension (python/, issue 20);
# building every configuration the same way also keeps one copy of each object in ccache.
#
# Static by default; shared with CUTAWAY_SHARED_LIBS (issue 20 item 4): a versioned soname
# (libcwcutting.so.<major>.<minor>, see CUTAWAY_SOVERSION). Either way cw_install_library()
# installs it with its headers into the export set CutawayTargets (find_package(Cutaway),
# cmake/CutawayInstall.cmake).
include_guard(GLOBAL)
include(GenerateExportHeader)
include(GNUInstallDirs)

# cw_install_library(<name>): a library's install rules and its public headers (every .h of
# its source folder and the generated export header, flat under include/cutaway), its
# include directories made relocatable. For cw_add_library()'s libraries and for cwio.
# CUTAWAY_NO_INSTALL: a project that compiles these folders only to link them into something
# else (the ParaView plugin, paraview/) installs none of them.
function(cw_install_library name)
  cmake_parse_arguments(PARSE_ARGV 1 _cwi "INTERNAL" "" "")
  if(CUTAWAY_NO_INSTALL)
    return()
  endif()
  if(_cwi_INTERNAL)
    # Not part of the C++ package (it links libraries that are not, e.g. widgets/render): only
    # the shared object the installed programs and the Python extension load.
    if(CUTAWAY_SHARED_LIBS)
      set_target_properties(${name} PROPERTIES
        VERSION ${PROJECT_VERSION} SOVERSION ${CUTAWAY_SOVERSION} DEFINE_SYMBOL "")
      install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        NAMELINK_SKIP)
    endif()
    return()
  endif()
  get_target_property(_source_dir ${name} SOURCE_DIR)
  get_target_property(_binary_dir ${name} BINARY_DIR)
  get_target_property(_includes ${name} INTERFACE_INCLUDE_DIRECTORIES)
  list(TRANSFORM _includes REPLACE "^(/.+)$" "$<BUILD_INTERFACE:\\1>")
  list(APPEND _includes "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/cutaway>")
  set_target_properties(${name} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_includes}")
  if(CUTAWAY_SHARED_LIBS)
    # No -D<name>_EXPORTS: on ELF both branches of <NAME>_EXPORT are visibility("default"),
    # and without the define the objects' command lines are the static build's, so switching
    # CUTAWAY_SHARED_LIBS recompiles nothing (ccache hits) and only relinks.
    set_target_properties(${name} PROPERTIES
      VERSION ${PROJECT_VERSION} SOVERSION ${CUTAWAY_SOVERSION} DEFINE_SYMBOL "")
  endif()
  install(TARGETS ${name} EXPORT CutawayTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
      NAMELINK_COMPONENT development
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  file(GLOB _headers ${_source_dir}/*.h)
  install(FILES ${_headers} ${_binary_dir}/${name}_export.h
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cutaway COMPONENT development)
endfunction()

function(cw_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 _cw "INTERNAL" "" "SOURCES;PUBLIC;PRIVATE")
  if(_cw_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cw_add_library(${name}): unknown arguments ${_cw_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT _cw_SOURCES)
    message(FATAL_ERROR "cw_add_library(${name}): no SOURCES")
  endif()
  if(CUTAWAY_SHARED_LIBS)
    add_library(${name} SHARED ${_cw_SOURCES})
  else()
    add_library(${name} STATIC ${_cw_SOURCES})
  endif()
  generate_export_header(${name} BASE_NAME ${name}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/${name}_export.h)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${name} PUBLIC ${_cw_PUBLIC} PRIVATE ${_cw_PRIVATE})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(_cw_INTERNAL)
    cw_install_library(${name} INTERNAL)
  else()
    cw_install_library(${name})
  endif()
endfunction()
