add_subdirectory(pipeline)
add_subdirectory(engine)
add_subdirectory(cutaway)
add_subdirectory(studio)
