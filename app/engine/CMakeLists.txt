# app/engine: the cutaway engine (issue 19), the Qt-free layer under the CLI (app/cutaway) and the
# studio (app/studio), like 3D Slicer's Logic: the expose session (cwExpose.h), the study guide
# (cwGuide.h), the picture options every drawing front end shares (cwPictureOptions.h) and
# the names a user types (cwRequest.h). No Qt, no CLI11: the front ends adapt it.
# The expose session: `cutaway expose`, `cutaway eval-expose`, the studio's Expose.
# With it, the session as VTK filters on the main road (issue 19, item 5): vtkCwViewSelectionFilter
# (model + rig -> ranked views) and vtkCwExposeFilter (model + rig -> cut model), and the JSON
# of an exposure they and `cutaway expose --json` write (cwExposeReport.h). They live here, not
# in filters/, because the session measures through widgets/render when asked to (ID renders).
add_library(cwexpose STATIC cwExpose.cxx cwExposeReport.cxx cwExposeFilterInputs.cxx
  vtkCwViewSelectionFilter.cxx vtkCwExposeFilter.cxx)
generate_export_header(cwexpose BASE_NAME cwexpose
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwexpose_export.h)
target_include_directories(cwexpose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwexpose PUBLIC cwinset cwocclusion cwrender cwio nlohmann_json::nlohmann_json
  VTK::CommonExecutionModel VTK::RenderingCore)
# The study-guide engine (issue 21): `cutaway guide` and the studio's File > Study guide; with it
# the picture options and the part look-up they use, so both draw the same pictures.
# cwRequest.h: part and group names as a user types them (every front end reads them so).
add_library(cwguide STATIC cwGuide.cxx cwPictureOptions.cxx cwRequest.cxx)
target_include_directories(cwguide PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwguide PUBLIC cwexpose cwrender cwio
  PRIVATE cwrigging VTK::ImagingCore nlohmann_json::nlohmann_json)
