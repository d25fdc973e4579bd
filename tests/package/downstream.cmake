# ctest package_downstream (tests/package/CMakeLists.txt): install the build tree into a
# temporary prefix, configure and build tests/downstream against it with find_package(Cutaway),
# run its cut_sphere and check the cut part's volume.
#
#   cmake -DBUILD_DIR=build -DSOURCE_DIR=tests/downstream -DWORK_DIR=/tmp/x -P downstream.cmake
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT ${var})
    message(FATAL_ERROR "downstream.cmake: -D${var}=... is required")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "downstream: ${what} failed (${rc}):\n${out}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

# The libraries, headers and package config only (the development component, and the runtime
# one for shared libraries): no need to copy the executables.
foreach(component development runtime)
  run("cmake --install (${component})" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
    --component ${component})
endforeach()
run("configuring tests/downstream" ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -G Ninja
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
if(NOT out MATCHES "Cutaway ([0-9.]+) from ([^\n]+)")
  message(FATAL_ERROR "downstream: find_package(Cutaway) said nothing:\n${out}")
endif()
set(Cutaway_VERSION "${CMAKE_MATCH_1}")
set(found_dir "${CMAKE_MATCH_2}")
if(NOT found_dir MATCHES "^${prefix}/")
  message(FATAL_ERROR "downstream: Cutaway was found in ${found_dir}, not under ${prefix}")
endif()
run("building tests/downstream" ${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run("running cut_sphere" ${WORK_DIR}/build/cut_sphere)
message("${out}")
if(NOT out MATCHES "sphere volume ([0-9.]+)\ncut volume ([0-9.]+)")
  message(FATAL_ERROR "downstream: no volumes in cut_sphere's output")
endif()
# math() has no floats: the volumes in millionths (cut_sphere prints six decimals).
string(REPLACE "." "" sphere "${CMAKE_MATCH_1}")
string(REPLACE "." "" part "${CMAKE_MATCH_2}")
set(hemisphere 2094395) # 2/3 pi
# The sphere is symmetric about x = 0: the part is half of it within 0.2%, and the hemisphere
# within 1% (the 96 x 64 polyhedron is a little smaller than the sphere).
math(EXPR half_error "2 * ${part} - ${sphere}")
math(EXPR hemisphere_error "${part} - ${hemisphere}")
foreach(error half_error hemisphere_error)
  if(${error} LESS 0)
    math(EXPR ${error} "-${${error}}")
  endif()
endforeach()
math(EXPR half_limit "${sphere} / 500")
math(EXPR hemisphere_limit "${hemisphere} / 100")
if(half_error GREATER half_limit)
  message(FATAL_ERROR "downstream: the cut part is not half the sphere")
endif()
if(hemisphere_error GREATER hemisphere_limit)
  message(FATAL_ERROR "downstream: the cut part is not a hemisphere (2/3 pi)")
endif()
message("downstream: Cutaway ${Cutaway_VERSION} found in ${found_dir}; the cut part checks")
