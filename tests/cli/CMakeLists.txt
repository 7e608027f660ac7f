# The hfdea command: help, version, validate exit codes and output, option errors.
hfdea_add_test(test_cli SOURCES test_cli.c LABELS cli
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios)
add_dependencies(test_cli hfdea_cli)
target_compile_definitions(test_cli PRIVATE HFDEA_EXPECTED_VERSION="${PROJECT_VERSION}")
