# examples/python: Python examples that are tests (issue 20 item 2), run by ctest with the
# Python the module was built for (/usr/bin/python3 on Debian) and the build tree's module on
# PYTHONPATH. Plain scripts with asserts: each exits non-zero on a failed check; no pytest
# needed. Not defined in the sanitizer and fuzz builds (no Python module there).
set(_cw_python_examples
  cut_sphere        # stock VTK + vtkCwCutFilter: the hemisphere's volume
  scissors_stroke   # vtkCwScissorCut from stroke JSON: two parts along the crease
  align_rotation    # vtkCwOptimalAligner: a known rotation back, as a vtkMatrix4x4
  shape_search      # vtkCwSsdDescriptor: a ranking whose first hit is the query's shape
  bad_input         # broken meshes, empty inputs, unknown parts: errors, no crash
  expose_knee       # reader -> rig -> expose (the knee sample's ACL) -> PNG; view selection
  cut_model         # reader -> rig -> vtkCwCutModelFilter: `cutaway cut` as a pipeline
  engine_bad_input) # the reader's and the expose filters' bad input: errors, no crash
foreach(example IN LISTS _cw_python_examples)
  add_test(NAME python_${example}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${example}.py)
endforeach()
add_test(NAME python_readme_quickstart
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_quickstart.py
    ${PROJECT_SOURCE_DIR}/README.md)
list(TRANSFORM _cw_python_examples PREPEND python_)
set_tests_properties(${_cw_python_examples} python_readme_quickstart PROPERTIES
  LABELS python
  TIMEOUT 120
  ENVIRONMENT "PYTHONPATH=${CUTAWAY_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
