# Robustness through the real command: checkpoint/resume bit-identity, kill
# safety of the outputs, run-to-run determinism, and every failure path
# (exit code, message, outputs kept), a killed sweep resumed.
foreach(t checkpoint kill determinism failures regressions sweep_resume)
  hfdea_add_test(robustness_${t} SOURCES test_${t}.c LABELS robustness
    ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(robustness_${t} hfdea_cli)
endforeach()
if(HFDEA_SANITIZE)
  target_compile_definitions(robustness_failures PRIVATE HFDEA_TEST_SANITIZE=1)
endif()
