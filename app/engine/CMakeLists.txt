# app/engine: the cutaway engine (issue 19), the Qt-free layer under the CLI (app/cutaway) and the
# studio (app/studio), like 3D Slicer's Logic: the expose session (cwExpose.h), the study guide
# (cwGuide.h), the picture options every drawing front end shares (cwPictureOptions.h) and
# the names a user types (cwRequest.h). No Qt, no CLI11: the front ends adapt it.
# The expose session: `cutaway expose`, `cutaway eval-expose`, the studio's Expose.
# With it, the session as VTK filters on the main road (issue 19, item 5): vtkCwViewSelectionFilter
# (model + rig -> ranked views) and vtkCwExposeFilter (model + rig -> cut model), and the JSON
# of an exposure they and `cutaway expose --json` write (cwExposeReport.h). They live here, not
# in filters/, because the session measures through widgets/render when asked to (ID renders).
# cw_add_library: position independent, because the two filters are also wrapped into the
# cutaway Python extension (python/module, issue 20); so are the static libraries it links from
# widgets/render (the filters' ID renders), set here so widgets/ stays untouched.
cw_add_library(cwexpose INTERNAL
  SOURCES cwExpose.cxx cwExposeReport.cxx cwExposeFilterInputs.cxx
    vtkCwExposeInputsAlgorithm.cxx vtkCwViewSelectionFilter.cxx vtkCwExposeFilter.cxx
  PUBLIC cwinset cwocclusion cwrender cwio nlohmann_json::nlohmann_json
    VTK::CommonExecutionModel VTK::RenderingCore)
set_target_properties(cwrender cwillustration PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The study-guide engine (issue 21): `cutaway guide` and the studio's File > Study guide; with it
# the picture options and the part look-up they use, so both draw the same pictures.
# cwRequest.h: part and group names as a user types them (every front end reads them so).
add_library(cwguide STATIC cwGuide.cxx cwPictureOptions.cxx cwRequest.cxx)
target_include_directories(cwguide PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwguide PUBLIC cwexpose cwrender cwio
  PRIVATE cwrigging VTK::ImagingCore nlohmann_json::nlohmann_json)
# The engine's document (issue 19, item 1): model, rig, cuts and saved views, load and save, the
# one path to every cut's volume and the cut pipeline (-> vtkCwCutModelFilter). `cutaway cut`
# adapts it; no Qt, no CLI11.
add_library(cwdocument STATIC cwDocument.cxx)
target_include_directories(cwdocument PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwdocument PUBLIC cwcutting cwio)
