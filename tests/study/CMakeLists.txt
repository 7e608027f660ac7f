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
# Memcheck (flags of tests/valgrind) on a run that writes every new output:
# compare score and overlay, VTK fields with their gradients, the revolved body.
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE AND NOT HFDEA_SANITIZE)
  add_test(NAME valgrind_measured_fields
    COMMAND ${VALGRIND_EXECUTABLE} --error-exitcode=99 --leak-check=full
            --errors-for-leak-kinds=definite,indirect,possible
            --show-leak-kinds=definite,indirect,possible --quiet
            --suppressions=${PROJECT_SOURCE_DIR}/tests/output/valgrind.supp
            $<TARGET_FILE:hfdea_cli> run ${PROJECT_SOURCE_DIR}/scenarios/fiber1-measured.yaml
            --quiet --set mesh.axial_elements=2 --set mesh.radial_elements=2
            --set output.revolve=4 --set output.fields=[steps]
            -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind-measured)
  set_tests_properties(valgrind_measured_fields PROPERTIES LABELS "study;valgrind")
endif()
# validate refuses what run refuses: every tagged exit-2 site of the study
# layer and the data readers has a bad input here, run through both.
hfdea_add_test(study_inputs SOURCES test_inputs.c LABELS study input
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
add_dependencies(study_inputs hfdea_cli)
# The capability table against runs: keys it says the analytic / long-fiber
# static run uses change steady.csv, keys it says they do not use leave it
# identical (so refusing them at validation refuses exactly what was ignored).
hfdea_add_test(study_capability_runs SOURCES test_capability_runs.c LABELS study scenario verification)
# Step response, loop area, source work and phase lag of synthetic tables
# with closed-form answers (study/response.c).
hfdea_add_test(study_response SOURCES test_response.c LABELS study verification)
# The viscoelastic plots and summary members keep the run directory's
# contract: listed in the manifest, deleted by the next run, a plot that
# cannot be written a counted warning.
hfdea_add_test(study_visco_outputs SOURCES test_visco_outputs.c LABELS study output
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/tests/scenarios)
add_dependencies(study_visco_outputs hfdea_cli)
# Thin free tube (B/A = 1.01): the pull-in of V(Q) is the equibiaxial membrane's
# (neo-Hookean, Arruda-Boyce, Ogden), analytic and long-fiber models.
hfdea_add_test(study_membrane_pullin SOURCES test_membrane_pullin.c LABELS study verification)
# steady.csv's settled column: the measure's closed form, short dwells
# flagged and warned about, long dwells and the main job settled.
hfdea_add_test(study_settle SOURCES test_settle.c LABELS study transient
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenarios)
add_dependencies(study_settle hfdea_cli)
if(HFDEA_SANITIZE)
  target_compile_definitions(study_settle PRIVATE HFDEA_TEST_SANITIZE=1)
endif()
# The default output.history_interval per protocol, through validate and a
# run, and the warning for a history over 100 MB.
hfdea_add_test(study_history_interval SOURCES test_history_interval.c LABELS study output
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(study_history_interval hfdea_cli)
# What section.png draws: positions against a hand computation, the
# electrode rows, clamps and zooms of a clamped, partly covered fiber, the
# scale lowered where it would invert the wall; then the command draws one.
hfdea_add_test(study_section_view SOURCES test_section_view.c LABELS study output
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios/fiber1-staircase.yaml)
add_dependencies(study_section_view hfdea_cli)
# Design studies: a grid's pull-in voltages located to sweep.pullin_tolerance
# against the long tube's own peak (analytic and long-fiber), statuses as
# data (ok, pullin, breakdown; exit 0), exit 3 when no point reaches a level,
# the maps of scenarios/fiber-design-map.yaml.
hfdea_add_test(study_sweep_design SOURCES test_sweep_design.c LABELS study verification
  ARGS $<TARGET_FILE:hfdea_cli> ${PROJECT_SOURCE_DIR}/scenarios)
add_dependencies(study_sweep_design hfdea_cli)
# study calibrate: exact recovery of eps_r and C10 from long-tube data made
# here, the coverage of its 95 % intervals over noisy seeds, an unidentifiable
# pair flagged, a transient (creep) calibration, and its bad inputs.
hfdea_add_test(study_calibrate SOURCES test_calibrate.c LABELS study verification
  ARGS $<TARGET_FILE:hfdea_cli>)
add_dependencies(study_calibrate hfdea_cli)
# study optimize: an optimum on a bound, exactly; one where a field
# constraint is active, against the long tube's own bisection; bad inputs.
hfdea_add_test(study_optimize SOURCES test_optimize.c LABELS study verification
  ARGS $<TARGET_FILE:hfdea_cli>)
add_dependencies(study_optimize hfdea_cli)
# The rate-dependent pull-in of a viscoelastic wall (transient ramps): fast
# ramps reach the instantaneous modulus's elastic pull-in, slow ones the
# relaxed one (the exact long tube's fold), rates between lie between,
# monotonically; the axisymmetric model and an inertial wall once.
hfdea_add_test(study_dynamic_pullin SOURCES test_dynamic_pullin.c LABELS study verification transient)
if(HFDEA_SANITIZE)
  target_compile_definitions(study_dynamic_pullin PRIVATE HFDEA_TEST_SANITIZE=1)
endif()
# An elastic long fiber ramped past pull-in (review F18): the rate-dependent
# pull-in at the first history row past the fold, the last stable row as the
# final state, the collapse's rows marked; the located voltage above the
# static pull-in and falling toward it as the ramp slows.
hfdea_add_test(study_ramp_collapse SOURCES test_ramp_collapse.c LABELS study verification transient
  ARGS $<TARGET_FILE:hfdea_cli> ${CMAKE_CURRENT_SOURCE_DIR}/ramp-collapse.yaml)
add_dependencies(study_ramp_collapse hfdea_cli)
