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
# CUTAWAY_PYTHON (the `cutaway` Python module, python/) is declared below, once VTK's
# wrapping tools and Python have been looked for.
# The capability libraries (cw_add_library's and cwio) as shared libraries with a
# versioned soname (issue 20 item 4). Off: the executables, the tests and the Python extension
# link them statically, the .deb ships no private library. See cmake/CutawayInstall.cmake.
option(CUTAWAY_SHARED_LIBS "Build the cw* libraries as shared libraries (versioned sonames)" OFF)
# Pre-1.0 every minor release may break the ABI: the soname carries major.minor.
set(CUTAWAY_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
include(GNUInstallDirs)
if(CUTAWAY_SHARED_LIBS)
  # The build tree runs with its own RPATH (CMake's default); installed executables find the
  # libraries next door, so an unpacked .deb or any prefix works without LD_LIBRARY_PATH.
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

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
# The Python module (issue 20) is built for the python3 Debian's python3-vtk9 belongs to:
# /usr/bin/python3. A pyenv shim or a venv's python3 first on PATH has no vtk, so it is not
# looked for there (-DPython3_EXECUTABLE=... picks another). The sanitizer and fuzz builds have
# no Python module: an instrumented extension cannot load into an uninstrumented python3.
set(_cw_vtk_python_components)
if(NOT CUTAWAY_SANITIZE AND NOT CUTAWAY_FUZZ)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the cutaway module is built for")
  endif()
  # That python3's vtkmodules must be Debian's VTK 9.1 (python3-vtk9). Debian's python3-paraview
  # conflicts with python3-vtk9 and puts ParaView's VTK 9.2 there instead; VTK 9.1's CMake
  # config then fails on its Python targets' missing files, with a message that does not say
  # why (paraview/README.md: the plugin is built on a machine of its own).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c
      "import vtkmodules.vtkCommonCore as c; print(c.vtkVersion.GetVTKVersion())"
    OUTPUT_VARIABLE _cw_python_vtk_version OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE _cw_python_vtk_found ERROR_QUIET)
  if(_cw_python_vtk_found EQUAL 0 AND NOT _cw_python_vtk_version MATCHES "^9\\.1\\.")
    message(FATAL_ERROR "${Python3_EXECUTABLE}'s vtkmodules is VTK ${_cw_python_vtk_version}, "
      "not Debian's 9.1: python3-paraview has replaced python3-vtk9 (Debian 12 cannot have both; "
      "libvtk9-dev needs python3-vtk9). Reinstall libvtk9-dev python3-vtk9, and build the "
      "ParaView plugin on a machine of its own (paraview/README.md).")
  endif()
  set(_cw_vtk_python_components OPTIONAL_COMPONENTS Python WrappingPythonCore)
endif()
find_package(VTK 9.1 REQUIRED ${_cw_vtk_python_components} COMPONENTS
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

# The Python module: on by default where VTK's wrapping tools, VTK's Python support and a
# python3 that imports vtkmodules are all present (Debian: python3-vtk9, python3-dev).
set(_cw_python_default OFF)
if(_cw_vtk_python_components AND VTK_WRAP_PYTHON AND TARGET VTK::WrapPython
    AND TARGET VTK::WrappingPythonCore AND TARGET Python3::Module AND Python3_EXECUTABLE)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import vtkmodules.vtkCommonCore"
    RESULT_VARIABLE _cw_python_vtk OUTPUT_QUIET ERROR_QUIET)
  if(_cw_python_vtk EQUAL 0)
    set(_cw_python_default ON)
  endif()
endif()
option(CUTAWAY_PYTHON "Build the cutaway Python module (VTK wrapping of the vtkCw filters)"
  ${_cw_python_default})
if(CUTAWAY_PYTHON AND NOT _cw_python_default AND (CUTAWAY_SANITIZE OR CUTAWAY_FUZZ))
  message(STATUS "CUTAWAY_PYTHON: not built in the sanitizer or fuzz builds")
  set(CUTAWAY_PYTHON OFF)
elseif(CUTAWAY_PYTHON AND NOT _cw_python_default)
  message(FATAL_ERROR "CUTAWAY_PYTHON needs VTK's Python wrapping (python3-vtk9), Python 3 "
    "headers (python3-dev) and a python3 that imports vtkmodules (${Python3_EXECUTABLE})")
endif()

set(BUILD_SHARED_LIBS ${CUTAWAY_SHARED_LIBS}) # io/CMakeLists.txt names no library type
add_subdirectory(io)
unset(BUILD_SHARED_LIBS) # app/'s untyped libraries (cwpipeline) stay static
# Position independent like the filter libraries (cw_add_library): linked into the Python
# extension too.
set_target_properties(cwio PROPERTIES POSITION_INDEPENDENT_CODE ON)
cw_install_library(cwio) # versioned, installed with its headers (cmake/CutawayLibrary.cmake)
if(CUTAWAY_FUZZ)
  add_subdirectory(filters/shape_search)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(filters)
add_subdirectory(widgets)
add_subdirectory(app)
add_subdirectory(tools)
if(CUTAWAY_PYTHON)
  add_subdirectory(python)
endif()

# The ParaView plugin (paraview/, its own CMake project: ParaView's VTK is not this one),
# built as an ExternalProject with -DCUTAWAY_PARAVIEW=ON (`./dev paraview`), its test.
include(CutawayParaView)

# install() rules, the CMake package config (find_package(Cutaway)) and CPack's .deb.
include(CutawayInstall)

if(CUTAWAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(CUTAWAY_PYTHON)
    add_subdirectory(examples/python)
  endif()
endif()
