# The Python package's tests (pytest), with the package of the build tree,
# the hfdea command to compare with, the API's scenarios, and every file
# they write under the build tree (headless matplotlib: Agg).
execute_process(COMMAND ${HFDEA_PYTHON} -c "import numpy, pytest"
                RESULT_VARIABLE python_modules_rc OUTPUT_QUIET ERROR_QUIET)
if(python_modules_rc)
  message(WARNING "hfdea: ${HFDEA_PYTHON} lacks numpy or pytest (apt-get install python3-numpy "
                  "python3-pytest): the Python tests are not registered")
  return()
endif()
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${work})
add_test(NAME python_package
  COMMAND ${HFDEA_PYTHON} -m pytest -q -p no:cacheprovider --basetemp=${work}/pytest
          --rootdir=${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_package PROPERTIES LABELS "python"
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;HFDEA_CLI=$<TARGET_FILE:hfdea_cli>;HFDEA_SOURCE_DIR=${PROJECT_SOURCE_DIR};HFDEA_TEST_WORK=${work}")
