# Studies through the real command: pull-in with exit 3 and the charge-controlled peak.
hfdea_add_test(study_pullin SOURCES test_pullin.c LABELS study verification
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_pullin hfdea_cli)
hfdea_add_test(study_inner_diameter SOURCES test_inner_diameter.c LABELS study paper
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_inner_diameter hfdea_cli)
hfdea_add_test(study_transient_cli SOURCES test_transient_cli.c LABELS study transient
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_transient_cli hfdea_cli)
hfdea_add_test(study_fields SOURCES test_fields.c LABELS study output
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_fields hfdea_cli)
# compare: hand-computed scores of a synthetic case, the scores of real runs
# (static and transient), bad measured files refused before anything is written.
hfdea_add_test(study_compare SOURCES test_compare.c LABELS study output
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_compare hfdea_cli)
# Blocked force at fixed length = the gap between the force-stroke lines.
hfdea_add_test(study_holding_force SOURCES test_holding_force.c LABELS study paper
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(study_holding_force hfdea_cli)
