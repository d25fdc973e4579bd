add_executable(cutaway main.cxx)
target_link_libraries(cutaway PRIVATE cwio cwrender nlohmann_json::nlohmann_json CLI11::CLI11)
vtk_module_autoinit(TARGETS cutaway MODULES ${VTK_LIBRARIES})
