# Offscreen image regression tests: fixed size, fixed camera, no multisampling, Mesa llvmpipe
# under a private Xvfb (started by the test itself when there is no DISPLAY).
add_executable(test_render test_render.cxx)
target_link_libraries(test_render PRIVATE cwio cwrender GTest::gtest)
target_include_directories(test_render PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_render PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_TEST_DATA="${CUTAWAY_TEST_DATA}"
  CUTAWAY_BASELINES="${CUTAWAY_TESTS_DIR}/baselines"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_render MODULES ${VTK_LIBRARIES})
# Discovery runs the binary too: it starts its own Xvfb, so no display is needed for that.
gtest_discover_tests(test_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# Illustrative style (edge shadows, edge shading, depth cueing, emphasis, labels): same pattern.
add_executable(test_illustration test_illustration.cxx)
target_link_libraries(test_illustration PRIVATE cwio cwrender VTK::FiltersSources GTest::gtest)
target_include_directories(test_illustration PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_illustration PRIVATE
  CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}"
  CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}"
  CUTAWAY_TEST_DATA="${CUTAWAY_TEST_DATA}"
  CUTAWAY_BASELINES="${CUTAWAY_TESTS_DIR}/baselines"
  CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_illustration MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_illustration DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# Rig overlays (issue 3): the knee sample's mappings drawn over its translucent parts.
add_executable(test_rig_render test_rig_render.cxx)
target_link_libraries(test_rig_render PRIVATE cwio cwrender cwrigging GTest::gtest)
target_include_directories(test_rig_render PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_rig_render PRIVATE CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources" CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}" CUTAWAY_BASELINES="${CUTAWAY_TESTS_DIR}/baselines" CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_rig_render MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_rig_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# Cuts (issue 4): engine and knee with cut surfaces coloured; interactive vs exact picture.
add_executable(test_cut_render test_cut_render.cxx)
target_link_libraries(test_cut_render PRIVATE cwio cwrender cwrigging cwcutting VTK::FiltersSources VTK::FiltersGeneral GTest::gtest)
target_compile_definitions(test_cut_render PRIVATE CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources" CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}" CUTAWAY_BASELINES="${CUTAWAY_TESTS_DIR}/baselines" CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_cut_render MODULES ${VTK_LIBRARIES})
target_link_libraries(test_cut_render PRIVATE cwinset) # issue 4: automatic window curve
gtest_discover_tests(test_cut_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# The occlusion graph's fragment measurement against the GPU one (issue 5): same layers, edges.
add_executable(test_fragment_agreement test_fragment_agreement.cxx)
target_link_libraries(test_fragment_agreement PRIVATE cwio cwocclusion cwrender VTK::FiltersSources GTest::gtest)
target_compile_definitions(test_fragment_agreement PRIVATE CUTAWAY_RESOURCES="${PROJECT_SOURCE_DIR}/resources" CUTAWAY_ASSIMP_MODELS="${CUTAWAY_ASSIMP_MODELS}")
vtk_module_autoinit(TARGETS test_fragment_agreement MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_fragment_agreement DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
# The same on the real knee atlas (../shared/data; label shared; renders under its own Xvfb).
add_executable(test_fragment_agreement_shared test_fragment_agreement_shared.cxx)
target_link_libraries(test_fragment_agreement_shared PRIVATE cwio cwocclusion cwrender GTest::gtest)
target_include_directories(test_fragment_agreement_shared PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_fragment_agreement_shared PRIVATE CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}" CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_fragment_agreement_shared MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_fragment_agreement_shared DISCOVERY_TIMEOUT 60 PROPERTIES LABELS shared)

# Legible cutaways (issue 18): emphasis contrast, framing, callouts, labels off the target.
add_executable(test_legibility_render test_legibility_render.cxx)
target_link_libraries(test_legibility_render PRIVATE cwio cwrender VTK::FiltersSources VTK::FiltersCore GTest::gtest)
vtk_module_autoinit(TARGETS test_legibility_render MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_legibility_render DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
# Clean lines on scanned data (issue 18): a marching-cubes ball draws no stair-step strokes;
# FXAA. The knee atlas's figures in test_clean_lines_shared (label shared).
add_executable(test_clean_lines test_clean_lines.cxx)
target_link_libraries(test_clean_lines PRIVATE cwio cwrender cwsmoothing VTK::FiltersCore VTK::ImagingCore GTest::gtest)
target_compile_definitions(test_clean_lines PRIVATE CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_clean_lines MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_clean_lines DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
add_executable(test_clean_lines_shared test_clean_lines_shared.cxx)
target_link_libraries(test_clean_lines_shared PRIVATE cwio cwrender GTest::gtest)
target_include_directories(test_clean_lines_shared PRIVATE ${CUTAWAY_TESTS_DIR}/common)
target_compile_definitions(test_clean_lines_shared PRIVATE CUTAWAY_SHARED_DATA="${CUTAWAY_SHARED_DATA}" CUTAWAY_BINARY_DIR="${CMAKE_BINARY_DIR}")
vtk_module_autoinit(TARGETS test_clean_lines_shared MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_clean_lines_shared DISCOVERY_TIMEOUT 60 PROPERTIES LABELS shared)

# The evaluation plots (eval-retrieval, eval-align's Fig. 14) drawn with vtkChartXY.
add_executable(test_chart_plot test_chart_plot.cxx)
target_link_libraries(test_chart_plot PRIVATE cwrender GTest::gtest)
vtk_module_autoinit(TARGETS test_chart_plot MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_chart_plot DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# The Cut tool's widget pair (widgets/vtk, issue 19 item 6) driven by synthetic interactor
# events on an offscreen render window: a drag of N pixels changes a box part's cut as predicted.
add_executable(test_cut_widget test_cut_widget.cxx)
target_link_libraries(test_cut_widget PRIVATE cwvtkwidgets cwrender VTK::FiltersSources
  VTK::FiltersCore VTK::InteractionStyle VTK::RenderingOpenGL2 GTest::gtest)
vtk_module_autoinit(TARGETS test_cut_widget MODULES ${VTK_LIBRARIES})
gtest_discover_tests(test_cut_widget DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)
