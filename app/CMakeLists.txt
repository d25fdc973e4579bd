add_subdirectory(cutaway)
