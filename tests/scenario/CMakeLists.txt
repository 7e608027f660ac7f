# Scenario loader tests: the loader (all errors, round trip, --set over
# every key, sweeps), and the malformed-file suite run through `hfdea run`.
hfdea_add_test(test_scenario_loader SOURCES test_loader.c LABELS scenario)
hfdea_add_test(test_scenario_capability SOURCES test_capability.c LABELS scenario)
target_compile_definitions(test_scenario_loader PRIVATE
  HFDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hfdea_add_test(test_scenario_malformed SOURCES test_malformed.c LABELS scenario cli
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR}/malformed)
add_dependencies(test_scenario_malformed hfdea_cli)
# the committed reference is the output of `hfdea keys` (generated from the key table)
add_test(NAME scenario_reference
         COMMAND ${CMAKE_COMMAND} -DHFDEA=$<TARGET_FILE:hfdea_cli>
                 -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/scenario-reference.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenario-reference.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_up_to_date.cmake)
set_tests_properties(scenario_reference PROPERTIES LABELS "scenario;cli")
