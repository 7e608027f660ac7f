# hfdea check: the regression suite in tests/scenarios through the command, and
# the checker itself (lookups, interpolation, tolerances, verdicts, exit codes),
# all through the real command.
set(HFDEA_CHECK_COMMAND $<TARGET_FILE:hfdea_cli>)
set(HFDEA_CHECK_TARGET hfdea_cli)

# The project's regression suite must pass through the real command.
add_test(NAME check_regression_suite
         COMMAND ${HFDEA_CHECK_COMMAND} check ${PROJECT_SOURCE_DIR}/tests/scenarios
                 --work ${CMAKE_CURRENT_BINARY_DIR}/suite-runs
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(check_regression_suite PROPERTIES LABELS "check;regression")

# Lookups, interpolation and tolerance rules on hand-written output files.
hfdea_add_test(check_lookup SOURCES test_lookup.c LABELS check
  ARGS ${CMAKE_CURRENT_BINARY_DIR})

# Verdicts, lines, counts and exit codes of the command on small scenarios.
hfdea_add_test(check_command SOURCES test_command.c LABELS check
  ARGS ${HFDEA_CHECK_COMMAND} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(check_command ${HFDEA_CHECK_TARGET})
if(HFDEA_SANITIZE)
  set(HFDEA_CHECK_SANITIZER_ENV
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp:print_suppressions=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  set_tests_properties(check_regression_suite PROPERTIES ENVIRONMENT
                       "${HFDEA_CHECK_SANITIZER_ENV}")
endif()

# Trend expectations (steady levels, sweep runs) and their load errors.
hfdea_add_test(check_trend SOURCES test_trend.c LABELS check
  ARGS ${HFDEA_CHECK_COMMAND} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(check_trend ${HFDEA_CHECK_TARGET})

# Units of expect values and absolute tolerances (the quantity's own dimension).
hfdea_add_test(check_units SOURCES test_units.c LABELS check
  ARGS ${HFDEA_CHECK_COMMAND} ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(check_units ${HFDEA_CHECK_TARGET})
