# Tests: unit/ (kernels and readers, no rendering), render/ (offscreen image regression under
# Xvfb), bench/ (Google Benchmark programs, not run by ctest).
find_package(GTest REQUIRED)

set(CUTAWAY_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(CUTAWAY_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(CUTAWAY_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)
set(CUTAWAY_ASSIMP_MODELS /usr/share/assimp/models)

# cw_add_gtest(NAME SOURCES... [LIBS libs...]) — one GoogleTest program, its tests registered
# with ctest individually.
function(cw_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CUTAWAY_TESTS_DIR}/common)
  target_compile_definitions(${name} PRIVATE
    CUTAWAY_TEST_DATA="${CUTAWAY_TEST_DATA}"
    CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
    CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}"
    CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
    CUTAWAY_BASELINES="${CUTAWAY_TESTS_DIR}/baselines"
    CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

include(GoogleTest)
add_subdirectory(unit)
add_subdirectory(cli)
if(TARGET cwrender)
  add_subdirectory(render)
endif()
if(TARGET cwstudio)
  add_subdirectory(gui)
endif()
if(CUTAWAY_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(NOT CUTAWAY_SANITIZE)
  add_subdirectory(package) # label package: the installed tree and the .deb
endif()
