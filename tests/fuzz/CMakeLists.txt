# libFuzzer targets (issue 11). Built only in a clang build with -DCUTAWAY_FUZZ=ON (see
# ./dev fuzz): fuzz_<format> for each model reader, fuzz_<kind> for the project's own formats;
# each target's seed corpus is tests/fuzz/seeds/<format or kind>.
set(CUTAWAY_FUZZ_FORMATS glb gltf obj ply stl off wrl mrml vtk vtp)
foreach(fmt ${CUTAWAY_FUZZ_FORMATS})
  add_executable(fuzz_${fmt} fuzz_reader.cxx)
  target_compile_definitions(fuzz_${fmt} PRIVATE CW_FUZZ_EXT=".${fmt}")
  target_link_libraries(fuzz_${fmt} PRIVATE cwio)
  target_link_options(fuzz_${fmt} PRIVATE -fsanitize=fuzzer)
endforeach()

foreach(kind camera rig stroke shapedb)
  string(TOUPPER ${kind} KIND)
  add_executable(fuzz_${kind} fuzz_parser.cxx)
  target_compile_definitions(fuzz_${kind} PRIVATE CW_FUZZ_${KIND})
  target_link_libraries(fuzz_${kind} PRIVATE cwio)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_shapedb PRIVATE cwshapesearch VTK::FiltersSources VTK::FiltersCore VTK::IOXML)
# Pipeline files (issue 7): the parser on raw bytes, and write-then-read stability.
add_executable(fuzz_pipeline fuzz_pipeline.cxx)
target_link_libraries(fuzz_pipeline PRIVATE cwio)
target_link_options(fuzz_pipeline PRIVATE -fsanitize=fuzzer)
# The files that name and group a folder's meshes (issue 21): atlasStructure.json and .ctbl,
# each the input of a folder read with cw::ReadModel.
foreach(kind atlas ctbl)
  add_executable(fuzz_${kind} fuzz_atlas.cxx)
  target_link_libraries(fuzz_${kind} PRIVATE cwio)
  target_link_options(fuzz_${kind} PRIVATE -fsanitize=fuzzer)
endforeach()
target_compile_definitions(fuzz_atlas PRIVATE CW_FUZZ_FOLDER_FILE="atlasStructure.json")
target_compile_definitions(fuzz_ctbl PRIVATE CW_FUZZ_FOLDER_FILE="colors.ctbl")
