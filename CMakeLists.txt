# Cutaway — interactive cutaway illustrations (Li et al. 2007) and modeling by example
# (Funkhouser et al. 2004) on VTK 9.1. See README.md.
cmake_minimum_required(VERSION 3.20)
# C is required: Debian's VTK::mpi needs MPI::MPI_C.
project(Cutaway VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CUTAWAY_BUILD_TESTS "Build the test suite" ON)
option(CUTAWAY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CUTAWAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CUTAWAY_FUZZ "Build only io/, the shape database and the libFuzzer targets of tests/fuzz (clang)" OFF)

if(CUTAWAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CUTAWAY_FUZZ needs clang: CC=clang CXX=clang++ cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CUTAWAY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Before VTK: VTK::GUISupportQt's link interface names Qt5::OpenGL (the studio, issue 7).
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore FiltersGeneral FiltersSources
  IOCore IOLegacy IOXML IOXMLParser IOGeometry IOPLY IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle
  ImagingCore
  ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2) # the evaluation plots
# NO_MODULE: VTK ships its own FindEigen3 that would otherwise shadow Eigen's config.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

include(GenerateExportHeader)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(CutawayLibrary) # cw_add_library()

add_subdirectory(io)
# Position independent like the filter libraries (cw_add_library): linked into the Python
# extension too.
set_target_properties(cwio PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CUTAWAY_FUZZ)
  add_subdirectory(filters/shape_search)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(filters)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(tools)

if(CUTAWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
