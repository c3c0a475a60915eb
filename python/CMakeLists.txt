# The Python module `segwave` (pybind11), built into this folder of the build tree for
# Debian's Python (/usr/bin/python3, with its numpy): PYTHONPATH=build/release/python.
# Its tests (tests/*.py, pytest) run under ctest.
set(SEGWAVE_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for and tested with")
set(Python_EXECUTABLE ${SEGWAVE_PYTHON})
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

file(GLOB segwave_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(segwave_python MODULE NO_EXTRAS ${segwave_python_sources})
set_target_properties(segwave_python PROPERTIES OUTPUT_NAME segwave LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(segwave_python PRIVATE segwave::app segwave::grid segwave::linear segwave::postprocess segwave_options)

# One ctest per test file, run by Debian's pytest (no cache written into the source tree).
file(GLOB segwave_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
foreach(test_file IN LISTS segwave_python_tests)
  get_filename_component(test_name ${test_file} NAME_WE)
  add_test(NAME python.${test_name}
    COMMAND ${SEGWAVE_PYTHON} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.${test_name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SEGWAVE_EXE=$<TARGET_FILE:segwave>;SEGWAVE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEGWAVE_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test_output/python")
endforeach()
