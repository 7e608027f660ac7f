# Scenario loader tests: units, the loader (all errors, round trip, --set over
# every key, sweeps), and the malformed-file suite run through `hfdea run`.
hfdea_add_test(test_scenario_units SOURCES test_units.c LABELS scenario)
hfdea_add_test(test_scenario_loader SOURCES test_loader.c LABELS scenario)
target_compile_definitions(test_scenario_loader PRIVATE
  HFDEA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hfdea_add_test(test_scenario_malformed SOURCES test_malformed.c LABELS scenario cli
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR}/malformed)
add_dependencies(test_scenario_malformed hfdea_cli)
