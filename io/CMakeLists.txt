# io: the Model (vtkPartitionedDataSetCollection + vtkDataAssembly), its readers and writers,
# and the JSON file formats (camera, ...). Links no Qt and no rendering module.
add_library(cwio
  cwAlgorithmRun.cxx # issue 19: the vtkCw algorithms' rule for a run that threw
  cwAtlasReader.cxx # issue 21: Open Anatomy atlases, Slicer colour tables
  cwAtlasWriter.cxx
  cwAtomicFile.cxx
  cwCamera.cxx
  cwCutExport.cxx
  cwGltfReader.cxx
  cwGltfWriter.cxx
  cwInputError.cxx
  cwLegacyVtkReader.cxx
  cwMeshCheck.cxx
  cwMeshInfo.cxx
  cwModel.cxx
  cwModelReader.cxx
  vtkCwModelReader.cxx # issue 19: the model as a pipeline source
  cwModelWriter.cxx
  cwMrmlReader.cxx
  cwObjReader.cxx
  cwObjWriter.cxx
  cwOffReader.cxx
  cwParallelJobs.cxx # VTK's global state made before worker threads use it
  cwPartNames.cxx # issue 21: display names, name and group lookup
  cwPipeline.cxx
  cwPlyReader.cxx
  cwResourceLimits.cxx
  cwRig.cxx
  cwStlReader.cxx
  cwStroke.cxx
  cwVrmlReader.cxx
  cwVtpReader.cxx
  cwWindowCurve.cxx # issue 4: window cuts
  )
generate_export_header(cwio BASE_NAME cwio EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/cwio_export.h)
target_include_directories(cwio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# zlib decompresses VTP data (vtkZLibDataCompressor); expat (VTK's, the system one) parses
# the XML structure of VTP files.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED) # cwParallelJobs.h (inline, used by the libraries above io too)
target_link_libraries(cwio
  PUBLIC
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel Threads::Threads
  PRIVATE
    VTK::IOCore VTK::IOLegacy VTK::IOXML VTK::IOXMLParser VTK::IOGeometry VTK::IOPLY
    VTK::expat ZLIB::ZLIB nlohmann_json::nlohmann_json)
