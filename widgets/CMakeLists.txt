add_subdirectory(render)
add_subdirectory(qt)
add_subdirectory(vtk)
