add_subdirectory(pipeline)
add_subdirectory(cutaway)
add_subdirectory(studio)
