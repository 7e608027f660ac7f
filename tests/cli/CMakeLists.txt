# The hfdea command: help, version, validate exit codes and output, option errors.
hfdea_add_test(test_cli SOURCES test_cli.c LABELS cli
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios)
add_dependencies(test_cli hfdea_cli)
target_compile_definitions(test_cli PRIVATE HFDEA_EXPECTED_VERSION="${PROJECT_VERSION}")
# What `hfdea run` prints (batch log, summary, --quiet, traces only with
# --debug, the progress bar on a pseudo-terminal) and what it leaves in its
# output directory (two runs into one, a foreign directory, the manifest).
hfdea_add_test(test_console SOURCES test_console.c LABELS cli output
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR})
add_dependencies(test_console hfdea_cli)
# Settings a model cannot honour are refused through the real command (issue 13).
hfdea_add_test(test_capability_cli SOURCES test_capability_cli.c LABELS cli scenario
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios)
add_dependencies(test_capability_cli hfdea_cli)
# The README walkthrough's validate printout and typos against the real
# command (the Python interpreter of python/CMakeLists.txt).
if(DEFINED HFDEA_PYTHON)
  add_test(NAME cli_readme_walkthrough
    COMMAND ${HFDEA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/readme_walkthrough.py
            ${CMAKE_CURRENT_BINARY_DIR}/work/cli_readme_walkthrough $<TARGET_FILE:hfdea_cli>
            ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(cli_readme_walkthrough PROPERTIES LABELS "cli;docs")
endif()
