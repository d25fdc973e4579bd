# widgets/qt: Cutaway's Qt widgets (the Parts tree, the Pipeline browser with its properties
# panel, the Targets list, the saved Views, the search result grid). Plain QWidget subclasses in the qSlicer*Widget
# manner: data in by setters, edits out by signals, no knowledge of the studio's window or
# controller. They depend on Qt and io/ only.
add_library(cwwidgets
  qCwPartTreeWidget.cxx
  qCwPipelineBrowserWidget.cxx
  qCwSavedViewsWidget.cxx
  qCwSearchResultGrid.cxx
  qCwTargetListWidget.cxx
  )
set_target_properties(cwwidgets PROPERTIES AUTOMOC ON)
generate_export_header(cwwidgets BASE_NAME cwwidgets
  EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwwidgets_export.h)
target_include_directories(cwwidgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(cwwidgets PUBLIC cwio Qt5::Widgets VTK::CommonDataModel)
