# GUI tests of Cutaway Studio (issue 7): QTest events on the real main window under the private
# Xvfb; screenshots in build/test-output/gui/. Label gui (select with ctest -L gui).

# The shared fixture (cwGuiTestFixture.h): each program's main() (CW_GUI_TEST_MAIN), the
# display and settings set-up, and the helpers the test files share.
add_library(cwguitest STATIC cwGuiTestFixture.cxx)
target_include_directories(cwguitest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwguitest PUBLIC cwrender cwrigging cwio Qt5::Widgets Qt5::Test GTest::gtest
  VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::CommonDataModel)
target_compile_definitions(cwguitest PRIVATE CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_executable(test_studio test_studio.cxx)
target_link_libraries(test_studio PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest VTK::FiltersSources VTK::FiltersCore nlohmann_json::nlohmann_json)
target_include_directories(test_studio PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_TEST_DATA="${CUTAWAY_TEST_DATA}"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_EXE="$<TARGET_FILE:cutaway>")
add_dependencies(test_studio cutaway)
vtk_module_autoinit(TARGETS test_studio MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)

# The modeling-by-example session (issues 8, 9, 10): paste, align to a box, join, undo, save
# .glb; scissors; the search panel. Label gui.
add_executable(test_modeling test_modeling.cxx)
target_link_libraries(test_modeling PRIVATE cwguitest cwstudio Qt5::Test GTest::gtest VTK::FiltersSources
  VTK::FiltersCore VTK::FiltersGeneral)
target_include_directories(test_modeling PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_modeling PRIVATE CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_modeling MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_modeling DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# Crash safety of the studio (issue 11): autosave, recovery of a killed cutaway-studio, failed saves.
add_executable(test_studio_autosave test_studio_autosave.cxx)
target_link_libraries(test_studio_autosave PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest nlohmann_json::nlohmann_json)
target_include_directories(test_studio_autosave PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_autosave PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_STUDIO_EXE="$<TARGET_FILE:cutaway-studio>")
add_dependencies(test_studio_autosave cutaway-studio)
vtk_module_autoinit(TARGETS test_studio_autosave MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio_autosave DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# Live labels in the studio (issue 6): laid out again at every camera move of a drag.
add_executable(test_studio_labels test_studio_labels.cxx)
target_link_libraries(test_studio_labels PRIVATE cwguitest cwstudio Qt5::Test GTest::gtest VTK::FiltersSources)
target_include_directories(test_studio_labels PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_labels PRIVATE
  CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_studio_labels MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio_labels DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# Direct manipulation of cuts and Expose (issue 7, section 7), and the short soak (issue 11).
add_executable(test_studio_cuts test_studio_cuts.cxx)
target_link_libraries(test_studio_cuts PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest VTK::FiltersCore
  nlohmann_json::nlohmann_json)
target_include_directories(test_studio_cuts PRIVATE ${CUTAWAY_TESTS_DIR}/common)
# The studio's Expose is checked against `cutaway expose` (StudioExposeViews.*).
target_compile_definitions(test_studio_cuts PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_EXE="$<TARGET_FILE:cutaway>")
add_dependencies(test_studio_cuts cutaway)
vtk_module_autoinit(TARGETS test_studio_cuts MODULES ${VTK_LIBRARIES})
# The atlas test (StudioCutsAtlas.*) is labelled shared (skipped without ../shared data, and
# under the sanitizers).
gtest_discover_tests(test_studio_cuts DISCOVERY_TIMEOUT 60 TEST_FILTER "StudioCuts.*:StudioExposeViews.*"
  PROPERTIES LABELS gui TIMEOUT 300)
gtest_discover_tests(test_studio_cuts DISCOVERY_TIMEOUT 60 TEST_FILTER "StudioCutsAtlas.*"
  TEST_SUFFIX .shared PROPERTIES LABELS shared TIMEOUT 1500)
# Clicks as far as the inset constraints allow, layer mode below, mappings edited by hand
# (issue 7, sections 6 and 7.1). Label gui.
add_executable(test_studio_author test_studio_author.cxx)
target_link_libraries(test_studio_author PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest)
target_include_directories(test_studio_author PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_author PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_studio_author MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio_author DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# Level of detail while interacting (issue 7): drags and orbits end in the full picture.
add_executable(test_studio_lod test_studio_lod.cxx)
target_link_libraries(test_studio_lod PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest)
target_include_directories(test_studio_lod PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_lod PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_studio_lod MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio_lod DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# Sketched window boundaries (issue 7, section 5.1, Figure 11). Label gui.
add_executable(test_studio_window_sketch test_studio_window_sketch.cxx)
target_link_libraries(test_studio_window_sketch PRIVATE cwguitest cwstudio cwrigging Qt5::Test GTest::gtest)
target_include_directories(test_studio_window_sketch PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_studio_window_sketch PRIVATE
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}")
vtk_module_autoinit(TARGETS test_studio_window_sketch MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_studio_window_sketch DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 300)
# The Qt widgets of widgets/qt (and the studio's recent files) on their own: rows from a small
# generated model, the signals of a user's edits. Label gui.
add_executable(test_widgets test_widgets.cxx)
target_link_libraries(test_widgets PRIVATE cwguitest cwwidgets cwstudio Qt5::Test GTest::gtest)
target_compile_definitions(test_widgets PRIVATE CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_widgets MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_widgets DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 120)
