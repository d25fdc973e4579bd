# widgets/render: offscreen and on-screen scene rendering (no Qt). Everything that touches
# VTK's rendering modules lives here, so io/ and filters/ stay free of them.

# The VTK-free arithmetic of illustrative rendering (shadow falloff, label layout, names),
# unit-tested without a display.
add_library(cwillustration
  cwIllustrationMath.cxx
  cwIllustrationStyle.cxx
  cwLegibility.cxx
  )
generate_export_header(cwillustration BASE_NAME cwillustration
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwillustration_export.h)
target_include_directories(cwillustration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})

# Xlib: EnsureDisplay checks that DISPLAY answers before trusting it. OpenGL: the render
# pass calls GL directly (glGetError in VTK's debug-build error checks).
find_package(X11 REQUIRED)
find_package(OpenGL REQUIRED)
add_library(cwrender
  cwDisplay.cxx
  cwImageCompare.cxx
  cwIllustrationRenderer.cxx
  cwModelRenderer.cxx
  vtkCwIllustrationPass.cxx
  )
generate_export_header(cwrender BASE_NAME cwrender
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwrender_export.h)
target_include_directories(cwrender PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwrender
  PUBLIC
    cwio cwillustration VTK::CommonCore VTK::CommonDataModel VTK::RenderingOpenGL2
  PRIVATE
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersCore VTK::IOImage VTK::ImagingCore
    VTK::InteractionStyle VTK::RenderingFreeType X11::X11 OpenGL::GL)
# The factory overrides (vtkOpenGLRenderer for vtkRenderer, ...) must be registered in the
# library that creates render windows, or the first render crashes.
vtk_module_autoinit(TARGETS cwrender MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType)
target_sources(cwrender PRIVATE cwRigRenderer.cxx) # rig overlays (issue 3)
# ID renders for visibility layers and the occlusion graph (issue 5).
target_sources(cwrender PRIVATE cwVisibilityRenderer.cxx)
target_link_libraries(cwrender PUBLIC cwocclusion)
# The evaluation plots (eval-retrieval's precision-recall, eval-align's Fig. 14 curves): vtkChartXY.
target_sources(cwrender PRIVATE cwChartPlot.cxx)
target_link_libraries(cwrender PRIVATE VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D
  VTK::RenderingContextOpenGL2)
vtk_module_autoinit(TARGETS cwrender MODULES VTK::RenderingContextOpenGL2)
