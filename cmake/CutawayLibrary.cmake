# cw_add_library(): one call per capability library instead of the same add_library /
# export-header / include block in every folder (issue 19 item 6; VTK's vtk_module_add_module
# is the model).
#
#   cw_add_library(<name>
#     SOURCES <file>...          the library's .cxx files
#     [PUBLIC <target>...]       link interface (what its headers need)
#     [PRIVATE <target>...])     implementation-only links
#
# The library is built from its folder: <name>_export.h (generate_export_header, macro
# <NAME>_EXPORT) is generated in the folder's binary directory, and both the folder and that
# directory are public include directories. The code is position independent, so the same
# objects go into the executables and into the shared Python extension (python/, issue 20);
# building every configuration the same way also keeps one copy of each object in ccache.
include_guard(GLOBAL)
include(GenerateExportHeader)

function(cw_add_library name)
  cmake_parse_arguments(PARSE_ARGV 1 _cw "" "" "SOURCES;PUBLIC;PRIVATE")
  if(_cw_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "cw_add_library(${name}): unknown arguments ${_cw_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT _cw_SOURCES)
    message(FATAL_ERROR "cw_add_library(${name}): no SOURCES")
  endif()
  add_library(${name} ${_cw_SOURCES})
  generate_export_header(${name} BASE_NAME ${name}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/${name}_export.h)
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${name} PUBLIC ${_cw_PUBLIC} PRIVATE ${_cw_PRIVATE})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
