# GUI tests of Cutaway Studio (issue 7): QTest events on the real main window under the private
# Xvfb; screenshots in build/test-output/gui/. Label gui (select with ctest -L gui).
add_executable(test_studio test_studio.cxx)
target_link_libraries(test_studio PRIVATE cwstudio cwrigging Qt5::Test GTest::gtest VTK::FiltersSources VTK::FiltersCore)
target_include_directories(test_studio PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_EXE="$<TARGET_FILE:cutaway>")
add_dependencies(test_studio cutaway)
vtk_module_autoinit(TARGETS test_studio MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)

# Direct manipulation of cuts and Expose (issue 7, section 7), and the short soak (issue 11).
add_executable(test_studio_cuts test_studio_cuts.cxx)
target_link_libraries(test_studio_cuts PRIVATE cwstudio cwrigging Qt5::Test GTest::gtest VTK::FiltersCore)
target_include_directories(test_studio_cuts PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_cuts PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_studio_cuts MODULES ${VTK_LIBRARIES})
# The atlas test (StudioCutsAtlas.*) is labelled shared (skipped without ../shared data, and
# under the sanitizers).
gtest_discover_tests(test_studio_cuts DISCOVERY_TIMEOUT 60 TEST_FILTER "StudioCuts.*"
  PROPERTIES LABELS gui TIMEOUT 300)
gtest_discover_tests(test_studio_cuts DISCOVERY_TIMEOUT 60 TEST_FILTER "StudioCutsAtlas.*"
  TEST_SUFFIX .shared PROPERTIES LABELS shared TIMEOUT 1500)
