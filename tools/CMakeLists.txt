# Developer tools, not part of the product.
add_executable(make_knee_sample make_knee_sample.cxx)
target_link_libraries(make_knee_sample PRIVATE cwio VTK::FiltersCore)
