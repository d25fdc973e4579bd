# tests/downstream: a project outside Cutaway's tree that uses an installed Cutaway through
# its package config (issue 20 item 4). tests/package/downstream.cmake installs the build
# into a temporary prefix, configures this against it and checks what cut_sphere prints.
#
#   cmake --install build --prefix /tmp/cw && cmake -S tests/downstream -B /tmp/ds \
#     -DCMAKE_PREFIX_PATH=/tmp/cw && cmake --build /tmp/ds && /tmp/ds/cut_sphere
cmake_minimum_required(VERSION 3.20)
project(CutawayDownstream LANGUAGES C CXX) # C: Debian's VTK::mpi needs MPI::MPI_C

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Cutaway 0.1 REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS FiltersSources FiltersCore)
message(STATUS "Cutaway ${Cutaway_VERSION} from ${Cutaway_DIR}")

add_executable(cut_sphere cut_sphere.cxx)
target_link_libraries(cut_sphere PRIVATE Cutaway::cwcutting VTK::FiltersSources VTK::FiltersCore)
vtk_module_autoinit(TARGETS cut_sphere MODULES VTK::FiltersSources VTK::FiltersCore)
