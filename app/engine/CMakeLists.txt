# app/engine: the cutaway engine (issue 19), the Qt-free layer under the CLI (app/cutaway) and the
# studio (app/studio), like 3D Slicer's Logic: the expose session (cwExpose.h), the study guide
# (cwGuide.h), the picture options every drawing front end shares (cwPictureOptions.h) and
# the names a user types (cwRequest.h). No Qt, no CLI11: the front ends adapt it.
# The expose session: `cutaway expose`, `cutaway eval-expose`, the studio's Expose.
add_library(cwexpose STATIC cwExpose.cxx)
target_include_directories(cwexpose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwexpose PUBLIC cwinset cwocclusion cwrender cwio)
# The study-guide engine (issue 21): `cutaway guide` and the studio's File > Study guide; with it
# the picture options and the part look-up they use, so both draw the same pictures.
# cwRequest.h: part and group names as a user types them (every front end reads them so).
add_library(cwguide STATIC cwGuide.cxx cwPictureOptions.cxx cwRequest.cxx)
target_include_directories(cwguide PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cwguide PUBLIC cwexpose cwrender cwio
  PRIVATE cwrigging VTK::ImagingCore nlohmann_json::nlohmann_json)
